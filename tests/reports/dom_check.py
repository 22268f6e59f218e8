#!/usr/bin/env python3
"""Checks a DOM dumped by `chromium --headless --dump-dom` for expected elements.

  dom_check.py DOM.html SELECTOR[:min=N][:rows=N][:shapes=N] ...

SELECTOR is tag, #id, .class or a combination (table#thresholds, section.frame, #hash-check.ok).
min=N: at least N matching elements (default 1). rows=N: the first match holds at least N
<tr> in a <tbody>. shapes=N: the first match holds at least N SVG shapes (rect, line,
polyline, circle, path, text). "!SELECTOR" means: no element matches.
Exit 0 when every check holds; each failed check is printed.
"""
import re
import sys
from html.parser import HTMLParser

SHAPES = {"rect", "line", "polyline", "polygon", "circle", "path", "text"}
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


class Element:
    def __init__(self, tag, attrs, parent):
        self.tag = tag
        self.id = attrs.get("id", "")
        self.classes = set((attrs.get("class") or "").split())
        self.attrs = attrs
        self.parent = parent
        self.children = []

    def descendants(self):
        for c in self.children:
            yield c
            yield from c.descendants()


class Builder(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.root = Element("#root", {}, None)
        self.cur = self.root
        self.all = []

    def handle_starttag(self, tag, attrs):
        e = Element(tag, dict(attrs), self.cur)
        self.cur.children.append(e)
        self.all.append(e)
        if tag not in VOID:
            self.cur = e

    def handle_startendtag(self, tag, attrs):
        e = Element(tag, dict(attrs), self.cur)
        self.cur.children.append(e)
        self.all.append(e)

    def handle_endtag(self, tag):
        e = self.cur
        while e is not self.root and e.tag != tag:
            e = e.parent
        if e is not self.root:
            self.cur = e.parent


def matches(e, selector):
    m = re.fullmatch(r"([a-zA-Z0-9]*)((?:[#.][A-Za-z0-9_-]+)*)", selector)
    if not m:
        raise ValueError(f"bad selector {selector!r}")
    tag, rest = m.group(1), m.group(2)
    if tag and e.tag != tag.lower():
        return False
    for kind, name in re.findall(r"([#.])([A-Za-z0-9_-]+)", rest):
        if kind == "#" and e.id != name:
            return False
        if kind == "." and name not in e.classes:
            return False
    return True


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    b = Builder()
    with open(argv[1], encoding="utf-8", errors="replace") as f:
        b.feed(f.read())
    failures = []
    for spec in argv[2:]:
        negate = spec.startswith("!")
        parts = spec.lstrip("!").split(":")
        selector, opts = parts[0], dict(p.split("=", 1) for p in parts[1:])
        found = [e for e in b.all if matches(e, selector)]
        if negate:
            if found:
                failures.append(f"{selector}: expected none, found {len(found)}")
            continue
        need = int(opts.get("min", 1))
        if len(found) < need:
            failures.append(f"{selector}: found {len(found)} element(s), expected >= {need}")
            continue
        first = found[0]
        if "rows" in opts:
            rows = [d for d in first.descendants() if d.tag == "tr" and d.parent is not None and d.parent.tag == "tbody"]
            if len(rows) < int(opts["rows"]):
                failures.append(f"{selector}: {len(rows)} body row(s), expected >= {opts['rows']}")
        if "shapes" in opts:
            shapes = [d for d in first.descendants() if d.tag in SHAPES]
            if len(shapes) < int(opts["shapes"]):
                failures.append(f"{selector}: {len(shapes)} SVG shape(s), expected >= {opts['shapes']}")
        print(f"ok   {spec} ({len(found)} found)")
    for f in failures:
        print(f"FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
