#!/usr/bin/env python3
"""Validates result.json files against reports/schema/result.schema.json.

Runs every scenario under SCENARIOS_DIR (and each --also-run scenario) with `irlbench run`
(each writes result.json and report.html), validates each result, the crafted fixtures in tests/data/reports/ (a failed
episode with trust/cells data, a suite result, a trust protocol result), that fixture episode with the output of
`irlbench metrics` on each tests/data/metrics/good_*.csv as its trust data, and any extra
result.json given with --extra,
and checks that the schema rejects broken results (so a schema that accepts anything fails).

Usage: validate_results.py --schema S --irlbench BIN --scenarios DIR --fixtures DIR --work DIR
Needs python3-jsonschema (Debian's, >= 4: draft 2020-12). Exit 0 when everything holds.
"""
import argparse
import copy
import json
import os
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("validate_results: python3-jsonschema is missing (scripts/deps.sh installs it)")


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def errors_of(validator, doc):
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def describe(errs):
    out = []
    for e in errs[:10]:
        # oneOf at the root hides the useful message: show the best sub-error.
        best = jsonschema.exceptions.best_match([e])
        path = "/".join(str(p) for p in best.absolute_path) or "(root)"
        out.append(f"    at {path}: {best.message}")
    return "\n".join(out)


def looks_like_scenario(path):
    try:
        doc = load(path)
    except (OSError, ValueError):
        return True  # let irlbench report it
    return isinstance(doc, dict) and "world" in doc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--schema", required=True)
    ap.add_argument("--irlbench", required=True)
    ap.add_argument("--scenarios", required=True, help="a folder of scenarios (all are run) or one scenario file")
    ap.add_argument("--skip", action="append", default=[],
                    help="a scenario under --scenarios not to run (a long one another test covers)")
    ap.add_argument("--fixtures", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--extra", action="append", default=[], help="more result.json files")
    ap.add_argument("--also-run", action="append", default=[], help="more scenario files to run")
    args = ap.parse_args()

    schema = load(args.schema)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    validator = cls(schema)
    failures = []

    def check(label, doc, expect_kind=None):
        errs = errors_of(validator, doc)
        if errs:
            failures.append(f"{label}: does not match the schema\n{describe(errs)}")
            return
        if expect_kind and doc.get("kind") != expect_kind:
            failures.append(f"{label}: kind {doc.get('kind')!r}, expected {expect_kind!r}")
            return
        print(f"ok   {label}")

    # 1. Every scenario, run for real.
    scenarios = []
    # A single file: just that scenario (the default tier; the whole folder runs in --full).
    walk = [(os.path.dirname(args.scenarios), [], [os.path.basename(args.scenarios)])] \
        if os.path.isfile(args.scenarios) else os.walk(args.scenarios)
    for root, _, files in walk:
        for f in files:
            path = os.path.join(root, f)
            if f.endswith(".json") and os.path.abspath(path) not in [os.path.abspath(k) for k in args.skip]:
                scenarios.append(path)
    scenarios.sort()
    scenarios += args.also_run
    if not scenarios:
        failures.append(f"no scenario under {args.scenarios}")
    os.makedirs(args.work, exist_ok=True)
    for i, sc in enumerate(scenarios):
        if not looks_like_scenario(sc):
            print(f"skip {sc}: not a scenario (no \"world\"; a suite or protocol file)")
            continue
        out = os.path.join(args.work, f"{i:03d}_" + os.path.splitext(os.path.basename(sc))[0])
        p = subprocess.run([args.irlbench, "run", sc, "--out", out], capture_output=True, text=True)
        if p.returncode not in (0, 1):  # 1 = ran, a threshold failed: the result must still be valid
            failures.append(f"{sc}: irlbench run exited {p.returncode}\n{p.stderr.strip()}")
            continue
        check(f"{sc} -> {out}/result.json", load(os.path.join(out, "result.json")), "episode")
        if not os.path.isfile(os.path.join(out, "report.html")):
            failures.append(f"{sc}: {out}/report.html was not written")

    # 2. Crafted fixtures and extra results.
    fixtures = sorted(f for f in os.listdir(args.fixtures) if f.endswith(".json"))
    for f in fixtures:
        check(f"fixture {f}", load(os.path.join(args.fixtures, f)))
    for f in args.extra:
        check(f"extra {f}", load(f))

    episode = load(os.path.join(args.fixtures, "episode_failed_fixture.json"))
    suite = load(os.path.join(args.fixtures, "suite_result_fixture.json"))

    # 2b. What `irlbench metrics` prints for each decisions fixture is a valid trust method.
    metrics_dir = os.path.join(args.fixtures, os.pardir, "metrics")
    for f in sorted(os.listdir(metrics_dir)) if os.path.isdir(metrics_dir) else []:
        if not (f.startswith("good_") and f.endswith(".csv")):
            continue
        p = subprocess.run([args.irlbench, "metrics", os.path.join(metrics_dir, f), "--bins", "4"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            failures.append(f"irlbench metrics {f} exited {p.returncode}\n{p.stderr.strip()}")
            continue
        doc = copy.deepcopy(episode)
        doc["metrics"]["trust"] = {"method": json.loads(p.stdout)}
        check(f"fixture episode with metrics.trust from irlbench metrics {f}", doc)

    # 3. The schema must reject broken results.
    def broken(label, doc, edit):
        d = copy.deepcopy(doc)
        edit(d)
        if not errors_of(validator, d):
            failures.append(f"the schema accepts a broken result: {label}")
        else:
            print(f"ok   rejects {label}")

    broken("missing headline metric success", episode, lambda d: d["metrics"].pop("success"))
    broken("renamed headline metric", episode,
           lambda d: d["metrics"].update(grasp_in_area_rate=d["metrics"].pop("grasp_in_authorised_rate")))
    broken("rate as a string", episode, lambda d: d["metrics"].update(grasp_in_authorised_rate="1.0"))
    broken("rate above 1", episode, lambda d: d["metrics"].update(prohibited_contact_rate=1.5))
    broken("questions_asked negative", episode, lambda d: d["metrics"].update(questions_asked=-1))
    broken("unknown outcome", episode, lambda d: d.update(outcome="ok"))
    broken("unknown kind", episode, lambda d: d.update(kind="episodes"))
    broken("schema_version 2", episode, lambda d: d.update(schema_version=2))
    broken("threshold without passed", episode, lambda d: d["thresholds"][0].pop("passed"))
    broken("failure without reason", episode, lambda d: d["failure"].pop("reason"))
    broken("grasp held not boolean", episode, lambda d: d["grasps"][0].update(held="yes"))
    broken("bad hash chain", episode, lambda d: d["recording"].update(wrist_hash_chain="xyz"))
    broken("trust auroc above 1", episode, lambda d: d["trust"]["trustnet"].update(auroc=1.5))
    broken("trust at_threshold tp negative", episode,
           lambda d: d["trust"]["trustnet"].update(at_threshold={"tp": -1, "npv": 0.5}))
    broken("trust roc point outside [0, 1]", episode, lambda d: d["trust"]["mc_dropout"]["roc"].append([1.2, 1]))
    broken("trust ece as a string", episode, lambda d: d["trust"]["trustnet"].update(ece="0.1"))
    protocol_trust = load(os.path.join(args.fixtures, "protocol_trust_fixture.json"))
    broken("protocol trust decision tau above 1", protocol_trust,
           lambda d: d["trust_protocol"]["decisions"][0]["tau"].update(trustnet=1.5))
    broken("protocol trust decision without its label", protocol_trust,
           lambda d: d["trust_protocol"]["decisions"][0].pop("wrong"))
    broken("protocol trust table with a wall time", protocol_trust,
           lambda d: d["trust_protocol"]["table"][0].update(extra_ms=2.0))
    broken("protocol trust subset of an unknown kind", protocol_trust,
           lambda d: d["trust_protocol"]["subsets"][0].update(kind="blur"))
    broken("protocol trust auroc_by_subset above 1", protocol_trust,
           lambda d: d["metrics"]["trust"]["trustnet"]["auroc_by_subset"].update(pose=2))
    broken("suite without totals", suite, lambda d: d.pop("totals"))
    broken("suite entry outcome unknown", suite, lambda d: d["entries"][0].update(outcome="skipped"))
    broken("suite errored entry without error", suite, lambda d: d["entries"][2].pop("error"))
    broken("suite totals negative", suite, lambda d: d["totals"].update(failed=-1))

    if failures:
        print("\nFAILED:\n" + "\n".join(failures), file=sys.stderr)
        return 1
    print("all results match reports/schema/result.schema.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
