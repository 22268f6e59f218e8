#!/usr/bin/env bash
# The browser test of the report pages: loads report.html (a real failed episode,
# a fixture with trust plots, a suite fixture) and the replay page in headless chromium,
# checks the DOM for the expected tables and rendered SVG plots, takes screenshots and checks
# they are not blank; steps through the replay page's frames with its player
# (replay_player_check.html) and checks that the page is self-contained and small
# (replay_page_check.py); checks that a recording with a wrong wrist hash is reported as a
# mismatch on the command line and on its replay page.
#
#   browser_test.sh IRLBENCH RENDER_REPORT_FIXTURE SOURCE_DIR [PYTHON]
#
# Installs nothing: scripts/deps.sh installs chromium. Without chromium the test is skipped
# (exit 77, CTest SKIP) unless CI is set, where a missing chromium is a failure.
# Every chromium call is bounded by `timeout 60` (headless chromium can hang).
set -uo pipefail

IRLBENCH=$1
RENDER=$2
SRC=$3
PY=${4:-python3}
HERE="$SRC/tests/reports"

# IRL_CHROMIUM overrides the browser (a path; one that is not executable counts as missing).
if [ -n "${IRL_CHROMIUM:-}" ]; then
  CHROMIUM=$IRL_CHROMIUM
  [ -x "$CHROMIUM" ] || CHROMIUM=""
else
  CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
fi
if [ -z "$CHROMIUM" ]; then
  if [ -n "${CI:-}" ] && [ "${CI}" != "false" ] && [ "${CI}" != "0" ]; then
    echo "FAIL: chromium is not installed and CI=${CI}: the browser test must run in CI (scripts/deps.sh installs it)"
    exit 1
  fi
  echo "SKIP: chromium is not installed (scripts/deps.sh installs it); set CI=true to make this a failure"
  exit 77
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/irlbench_browser.XXXXXX")
cleanup() { rm -rf "$WORK"; }
trap cleanup EXIT
FAILED=0
fail() { echo "FAIL: $*"; FAILED=1; }

# One fresh profile per load; chromium can hang headless, so every call is bounded.
chrome() {
  local profile
  profile=$(mktemp -d "$WORK/profile.XXXXXX")
  timeout 60 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profile" "$@" \
    2>>"$WORK/chromium.log"
}

# check_page NAME FILE SELECTOR... : DOM dump + checks, screenshot + not-blank check.
check_page() {
  local name=$1 file=$2
  shift 2
  echo "== $name: $file"
  [ -s "$file" ] || { fail "$name: $file was not written"; return; }
  if ! chrome --dump-dom "file://$file" >"$WORK/$name.dom"; then
    fail "$name: chromium --dump-dom failed or timed out (see the log below)"
    tail -5 "$WORK/chromium.log"
    return
  fi
  "$PY" "$HERE/dom_check.py" "$WORK/$name.dom" "$@" || fail "$name: DOM checks"
  rm -f "$WORK/$name.png"
  chrome --screenshot="$WORK/$name.png" --window-size=1280,2000 "file://$file" >/dev/null
  if [ ! -s "$WORK/$name.png" ]; then
    fail "$name: no screenshot was written"
  else
    "$PY" "$HERE/png_check.py" "$WORK/$name.png" --min-colours 16 --min-nonwhite 0.02 || fail "$name: blank screenshot"
  fi
}

EPISODE_IDS=(table#thresholds:rows=1 table#metrics:rows=8 table#questions:rows=1 table#grasps:rows=1
             table#transcript:rows=1 table#episode:rows=1 svg#plot-grasps:shapes=10
             svg#plot-questions:shapes=5 "#outcome")

# 1. A real failed episode: its report shows why and links to its replay page.
"$IRLBENCH" run "$SRC/tests/data/scenarios/e2e_grasp_prohibited_shaft.json" --out "$WORK/failed" >"$WORK/run.log" 2>&1
rc=$?
[ $rc -eq 1 ] || { fail "the failing scenario exited $rc, expected 1"; cat "$WORK/run.log"; }
check_page episode_failed "$WORK/failed/report.html" "${EPISODE_IDS[@]}" "#outcome.failed" "#failure" "a#replay-link" \
  "!script"
check_page replay "$WORK/failed/replay.html" "#hash-check.ok" table#events:rows=3 section.frame:min=10 \
  "section.frame.event:min=3" svg#phase-strip:shapes=5 input#slider "img:min=30" "html.js" \
  "table.hashes.ok:min=10" "!table.hashes.mismatch" "!#hash-check.mismatch"
# The page is one file: every image embedded, nothing beside it, within the size budget.
"$PY" "$HERE/replay_page_check.py" "$WORK/failed/replay.html" --max-bytes-per-frame 10000 || fail "replay page: not self-contained or too large"
[ ! -e "$WORK/failed/replay_frames" ] || fail "a replay_frames folder was written beside the page"
# Step through the frames with the player (next, prev, next event, slider, a link) in chromium.
# The image decodes run on real threads while --virtual-time-budget counts virtual time, so on
# a loaded machine the DOM can be dumped before the check has finished: its verdict is still
# "pending" (never "fail"). Such a dump is retried, up to three loads; a "fail" is final.
check_player() {
  local name=$1 query=$2 attempt
  echo "== $name: the player"
  for attempt in 1 2 3; do
    if ! chrome --allow-file-access-from-files --virtual-time-budget=20000 --dump-dom \
        "file://$HERE/replay_player_check.html?$query" >"$WORK/$name.player.dom"; then
      fail "$name: chromium --dump-dom of the player check failed or timed out"
      tail -5 "$WORK/chromium.log"
      return
    fi
    grep -q 'id="verdict" class="pending"' "$WORK/$name.player.dom" || break
    echo "  (load $attempt: the check had not finished when the DOM was dumped; loading again)"
  done
  grep -o '<li class="[a-z]*">[^<]*' "$WORK/$name.player.dom" | sed 's/<li class="[a-z]*">/  /'
  "$PY" "$HERE/dom_check.py" "$WORK/$name.player.dom" "#verdict.pass" "li.pass:min=20" "!li.fail" || fail "$name: the player"
}
FAILED_EVENT_TICK=$(grep -o '<section class="frame event" id="f-[0-9]*"' "$WORK/failed/replay.html" | tail -1 | grep -o '[0-9]*"$' | tr -d '"' | sed 's/^0*//')
check_player replay "page=file://$WORK/failed/replay.html&expect=ok&tick=${FAILED_EVENT_TICK:-0}"
grep -q 'href="replay.html"' "$WORK/failed/report.html" || fail "report.html does not link to replay.html"
# The report's links to replay frames (each grasp, the failure tick) land on frames of the page.
"$PY" - "$WORK/failed/report.html" "$WORK/failed/replay.html" <<'EOF' || fail "report -> replay frame links"
import re, sys
anchors = set(re.findall(r'href="replay\.html#(f-\d+)"', open(sys.argv[1], encoding="utf-8").read()))
ids = set(re.findall(r'<section class="frame[^"]*" id="(f-\d+)"', open(sys.argv[2], encoding="utf-8").read()))
print(f"report links {len(anchors)} replay frame(s), missing on the page: {sorted(anchors - ids)}")
sys.exit(0 if anchors and anchors <= ids else 1)
EOF

# 2. --events lists the grasp with its region-level outcome; --frame prints the tick's entry.
"$IRLBENCH" replay "$WORK/failed/episode.rec" --events >"$WORK/events.txt" 2>&1 || fail "replay --events exited $?"
grep -q "grasp of .*PROHIBITED contact" "$WORK/events.txt" || { fail "--events does not list the prohibited grasp"; cat "$WORK/events.txt"; }
GRASP_TICK=$(grep "grasp of" "$WORK/events.txt" | head -1 | awk '{print $2}')
"$IRLBENCH" replay "$WORK/failed/episode.rec" --frame "$GRASP_TICK" >"$WORK/frame.txt" 2>&1 || fail "replay --frame exited $?"
grep -q "^tick $GRASP_TICK (t = .* s): {.*\"grasp\"" "$WORK/frame.txt" || { fail "--frame does not print the timeline entry"; cat "$WORK/frame.txt"; }
grep -q "all wrist frames match" "$WORK/frame.txt" || fail "--frame did not check the wrist hash"
grep -q "wrist hash: recorded [0-9a-f]\{16\}, re-rendered [0-9a-f]\{16\} (match)" "$WORK/frame.txt" ||
  { fail "--frame does not print the recorded and re-rendered wrist hash"; cat "$WORK/frame.txt"; }

# 3. A wrong recorded wrist hash is reported, never hidden: exit 1 and a mismatch banner.
"$PY" "$HERE/tamper_recording.py" "$WORK/failed/episode.rec" "$WORK/tampered.rec" 10 || fail "tamper_recording.py"
"$IRLBENCH" replay "$WORK/tampered.rec" --from 0 --to 20 --html "$WORK/tampered/replay.html" >"$WORK/tampered.txt" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "replaying a recording with a wrong wrist hash exited $rc, expected 1"
grep -q "MISMATCH.* 1 tick(s), first at tick 10" "$WORK/tampered.txt" || { fail "no mismatch line"; cat "$WORK/tampered.txt"; }
check_page replay_tampered "$WORK/tampered/replay.html" "#hash-check.mismatch" "section.frame.mismatch" "#f-000010.mismatch" \
  "table.hashes.mismatch" "table.hashes.ok:min=4"
grep -q "tick 10: wrist hash recorded [0-9a-f]\{16\}, re-rendered [0-9a-f]\{16\}" "$WORK/tampered.txt" ||
  fail "the mismatch line does not give the recorded and re-rendered hashes"
"$PY" "$HERE/replay_page_check.py" "$WORK/tampered/replay.html" || fail "tampered replay page: not self-contained"
check_player replay_tampered "page=file://$WORK/tampered/replay.html&expect=mismatch&tick=10"

# 4. Fixtures: a failed episode with trust / cells data (every plot kind) and a suite.
mkdir -p "$WORK/fixture"
"$RENDER" episode "$SRC/tests/data/reports/episode_failed_fixture.json" "$WORK/fixture/report.html" replay.html ||
  fail "render_report_fixture episode"
check_page episode_fixture "$WORK/fixture/report.html" "${EPISODE_IDS[@]}" table#cells:rows=4 table#trust:rows=3 \
  svg#plot-roc:shapes=20 svg#plot-tau-trustnet:shapes=20 svg#plot-reliability-trustnet:shapes=20 svg#plot-cells:shapes=10
"$RENDER" suite "$SRC/tests/data/reports/suite_result_fixture.json" "$WORK/fixture/suite.html" \
  "pick_cup_<handle>=$SRC/tests/data/reports/episode_failed_fixture.json" "pick_by_part=$WORK/failed/result.json" ||
  fail "render_report_fixture suite"
check_page suite_fixture "$WORK/fixture/suite.html" table#totals:rows=1 table#entries:rows=3 \
  table#failed-thresholds:rows=2 svg#plot-thresholds:shapes=10 svg#plot-grasp-rate:shapes=5 "#outcome.failed" "!script"

if [ $FAILED -ne 0 ]; then
  echo "browser test FAILED (chromium: $("$CHROMIUM" --version 2>/dev/null))"
  exit 1
fi
echo "browser test passed ($("$CHROMIUM" --version 2>/dev/null))"
