#!/usr/bin/env python3
"""Checks that a replay page (irlbench replay --html) is one self-contained file and small.

  replay_page_check.py PAGE [--max-bytes N] [--max-bytes-per-frame N]

Self-contained: every src= is a data: URI, no stylesheet or script is loaded from elsewhere,
no CSS url(), links only to anchors on the page or back to the report (report-link), and no
<page>_frames/ folder beside it. --max-bytes: the page's size bound (bytes);
--max-bytes-per-frame N: at most N bytes per frame on the page plus 200 kB (the events,
phase strip, script and styles). Prints the size, the frames and the bytes of each kind of
image. Exit 0 when every check holds, 1 otherwise.
"""
import argparse
import os
import re
import sys

OVERHEAD_BYTES = 200_000


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("page")
    ap.add_argument("--max-bytes", type=int, default=0)
    ap.add_argument("--max-bytes-per-frame", type=int, default=0)
    a = ap.parse_args()
    try:
        html = open(a.page, encoding="utf-8").read()
    except OSError as e:
        print(f"FAIL {a.page}: {e}")
        return 1
    failures = []
    srcs = re.findall(r'\ssrc="([^"]*)"', html)
    external = [s[:60] for s in srcs if not s.startswith("data:")]
    if external:
        failures.append(f"{len(external)} image(s) not embedded, e.g. {external[:3]}")
    if not srcs:
        failures.append("no image on the page")
    if re.search(r"url\(", html):
        failures.append("a CSS url() reference")
    if re.search(r"<link\b|<script\s[^>]*src=", html):
        failures.append("a stylesheet or script loaded from elsewhere")
    bad_links = [h for h in re.findall(r'<a\s[^>]*href="([^"]*)"', html)
                 if not h.startswith("#")]
    report_links = re.findall(r'<a id="report-link" href="([^"]*)"', html)
    bad_links = [h for h in bad_links if h not in report_links]
    if bad_links:
        failures.append(f"links off the page: {bad_links[:3]}")
    stem = os.path.splitext(a.page)[0]
    if os.path.exists(stem + "_frames"):
        failures.append(f"{stem}_frames exists beside the page")

    size = os.path.getsize(a.page)
    frames = len(re.findall(r'<section class="frame[ "]', html))
    kinds = {}
    for alt, kind in (("wrist camera, RGB", "wrist RGB"), ("wrist camera, depth", "wrist depth"),
                      ("scene camera, RGB", "scene RGB")):
        sizes = [len(m) for m in re.findall(r'<img src="(data:[^"]*)" alt="' + re.escape(alt), html)]
        kinds[kind] = (len(sizes), sum(sizes))
    per_frame = size / frames if frames else float("nan")
    print(f"replay page {a.page}: {size} bytes, {frames} frames, {per_frame:.0f} bytes/frame; "
          + ", ".join(f"{k}: {n} images, {b} bytes (base64)" for k, (n, b) in kinds.items()))
    if a.max_bytes and size > a.max_bytes:
        failures.append(f"{size} bytes > --max-bytes {a.max_bytes}")
    if a.max_bytes_per_frame and size > a.max_bytes_per_frame * frames + OVERHEAD_BYTES:
        failures.append(f"{size} bytes > {a.max_bytes_per_frame} x {frames} frames + {OVERHEAD_BYTES}")
    for f in failures:
        print(f"FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
