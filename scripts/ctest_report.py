#!/usr/bin/env python3
"""Reads CTest's log of the last run (BUILD/Testing/Temporary/LastTest.log).

  ctest_report.py skipped LASTTEST_LOG          every skipped test with the line it printed to say why
  ctest_report.py times LASTTEST_LOG [PREFIX] >> FILE   "seconds<TAB>PREFIXtest" per test (for `slowest`)
  ctest_report.py slowest N FILE...             the N slowest of such lines

A skip reason is GoogleTest's message after "Skipped" (GTEST_SKIP() << why) or a script's
"SKIP: why" line. A skipped test that printed no reason is reported as such: CI output must
say why something did not run.
"""
import re
import sys


def blocks(path):
    """(name, output lines, time s, skipped) per test of a LastTest.log."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    name, out, in_output, t = None, [], False, None
    for line in lines:
        m = re.match(r"^\d+/\d+ Test: (.+)$", line)
        if m:
            name, out, in_output, t = m.group(1), [], False, None
            continue
        if name is None:
            continue
        if line.startswith("Output:"):
            in_output = True
            continue
        if line == "<end of output>":
            in_output = False
            continue
        if in_output:
            out.append(line)
            continue
        m = re.match(r"^Test time =\s+([0-9.]+) sec", line)
        if m:
            t = float(m.group(1))
            continue
        m = re.match(r'^"(.+)" end time:', line)
        if m:
            skipped = any(l.startswith("Test Skipped") for l in [line])
            yield name, out, t, skipped
            name = None
            continue
        if line.startswith("Test Skipped"):
            out.append("\0skipped")


def reason(out):
    for i, line in enumerate(out):
        if re.search(r": Skipped$", line) and i + 1 < len(out) and out[i + 1].strip():
            return out[i + 1].strip()
        m = re.match(r"^SKIP: (.+)$", line)
        if m:
            return m.group(1)
    return None


def case_reason(out, case):
    """The message GTEST_SKIP() printed inside case's [ RUN ] ... [  SKIPPED ] block."""
    inside = False
    for i, line in enumerate(out):
        if line.startswith("[ RUN      ] " + case):
            inside = True
        elif inside and line.startswith("[  SKIPPED ]"):
            return None
        elif inside and re.search(r": Skipped$", line) and i + 1 < len(out) and out[i + 1].strip():
            return out[i + 1].strip()
    return None


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "skipped":
        # A whole test CTest skipped, or a GoogleTest case skipped inside an executable that
        # runs as one CTest test.
        found = []
        for name, out, _, _ in blocks(sys.argv[2]):
            if "\0skipped" in out:
                found.append((name, reason(out) or "(no reason printed)"))
            for i, line in enumerate(out):
                m = re.match(r"^\[  SKIPPED \] (\S+)", line)
                if m and "\0skipped" not in out and not re.search(r"\d+ tests?, listed below", line):
                    found.append((f"{name}: {m.group(1)}", case_reason(out, m.group(1)) or "(no reason printed)"))
        seen = set()
        found = [f for f in found if not (f in seen or seen.add(f))]
        if found:
            print("skipped tests and why:")
            for name, why in found:
                print(f"  {name}: {why}")
        return 0
    if len(sys.argv) >= 3 and sys.argv[1] == "times":
        prefix = sys.argv[3] if len(sys.argv) >= 4 else ""
        for name, _, t, _ in blocks(sys.argv[2]):
            if t is not None:
                print(f"{t:.2f}\t{prefix}{name}")
        return 0
    if len(sys.argv) >= 4 and sys.argv[1] == "slowest":
        rows = []
        for path in sys.argv[3:]:
            try:
                with open(path, encoding="utf-8") as f:
                    for line in f:
                        s, _, name = line.rstrip("\n").partition("\t")
                        rows.append((float(s), name))
            except OSError:
                pass
        for s, name in sorted(rows, key=lambda r: (-r[0], r[1]))[: int(sys.argv[2])]:
            print(f"  {s:8.1f} s  {name}")
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
