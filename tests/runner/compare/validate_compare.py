#!/usr/bin/env python3
"""Validates compare.json files against reports/schema/compare.schema.json, and checks that the
schema rejects a broken copy of the first one (an unknown verdict, a missing key), so that a schema
accepting anything fails.

Usage: validate_compare.py SCHEMA COMPARE_JSON... ; exit 0 when everything holds.
Needs python3-jsonschema (>= 4: draft 2020-12).
"""
import copy
import json
import sys

import jsonschema


def main():
    schema_path, files = sys.argv[1], sys.argv[2:]
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    validator = cls(schema)
    failures = []
    docs = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        docs.append(doc)
        for e in sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))[:5]:
            failures.append(f"{path}: at {'/'.join(map(str, e.absolute_path)) or '(root)'}: {e.message}")
    if docs:
        broken = copy.deepcopy(docs[0])
        del broken["totals"]
        if validator.is_valid(broken):
            failures.append("the schema accepts a compare.json without totals")
        broken = copy.deepcopy(docs[0])
        metrics = [m for e in broken["entries"] for m in e["metrics"]]
        if metrics:
            metrics[0]["verdict"] = "maybe"
            if validator.is_valid(broken):
                failures.append("the schema accepts the verdict 'maybe'")
    for f in failures:
        print(f)
    print(f"validate_compare: {len(files)} file(s), {len(failures)} problem(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
