#!/usr/bin/env python3
"""Validates a suite output folder against the result schema: DIR/result.json and every
DIR/episodes/*/result.json. Prints one line per error and a count; exit 1 on any error.

Usage: validate_dir.py --schema reports/schema/result.schema.json DIR
Needs Debian's python3-jsonschema (scripts/deps.sh installs it).
"""
import argparse
import glob
import json
import sys

import jsonschema


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--schema", required=True)
    ap.add_argument("dir")
    args = ap.parse_args()
    with open(args.schema, encoding="utf-8") as f:
        schema = json.load(f)
    validator = jsonschema.Draft202012Validator(schema)
    files = [args.dir + "/result.json"] + sorted(glob.glob(args.dir + "/episodes/*/result.json"))
    bad = 0
    for path in files:
        try:
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            bad += 1
            print(f"schema: {path}: {e}")
            continue
        for e in validator.iter_errors(doc):
            bad += 1
            print("schema: %s: %s: %s" % (path, "/".join(map(str, e.absolute_path)), e.message))
    print("schema: %d result file(s) of %s checked, %d error(s)" % (len(files), args.dir, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
