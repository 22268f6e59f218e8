#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed irlbench on its own: it finds
# the assets under <prefix>/share/irlbench/assets (not the checkout's), and the smoke scenario
# runs from there and meets its thresholds.
#
#   install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
src="$2"
prefix=$(mktemp -d "${TMPDIR:-/tmp}/irlbench_install.XXXXXX")
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
bin="$prefix/bin/irlbench"
for f in "$bin" "$prefix/share/irlbench/assets/robot/ur10e_2f85.xml" "$prefix/share/doc/irlbench/README.md"; do
  [ -e "$f" ] || { echo "FAIL: $f was not installed"; exit 1; }
done
# The default --assets is the installed folder.
if ! "$bin" --help | grep -q -- "--assets TEXT=$prefix/share/irlbench/assets"; then
  echo "FAIL: the installed binary does not default to its installed assets:"
  "$bin" --help | grep -A1 -- "--assets"
  exit 1
fi
env -u IRLBENCH_ASSETS "$bin" run "$src/scenarios/smoke/pick_by_part.json" --out "$prefix/run" --render-threads 1 > /dev/null
grep -q '"success": true' "$prefix/run/result.json" || { echo "FAIL: the smoke scenario did not succeed"; exit 1; }
echo "installed irlbench runs the smoke scenario from $prefix"
