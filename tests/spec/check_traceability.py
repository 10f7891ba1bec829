#!/usr/bin/env python3
"""Checks spec/requirements.yaml against the tests ctest knows (SW-SPEC-001).

Fails when: a requirement lacks a field or has no evidence; a requirement names a test that does not exist; a named
test does not carry the requirement's ID as a ctest label (or in its name); a test carries an SW-* label that no
requirement defines; two requirements share an ID.
"""
import argparse
import json
import re
import subprocess
import sys

import yaml

REQUIRED_FIELDS = ("id", "statement", "source", "verification", "tests")
ID_RE = re.compile(r"^SW-[A-Z]+-\d{3}$")


def ctest_inventory(ctest, build_dir):
    out = subprocess.run([ctest, "--show-only=json-v1"], cwd=build_dir, check=True, capture_output=True, text=True)
    tests = {}
    for t in json.loads(out.stdout).get("tests", []):
        labels = []
        for prop in t.get("properties", []):
            if prop.get("name") == "LABELS":
                labels = prop.get("value", [])
        tests[t["name"]] = set(labels)
    return tests


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--spec", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--ctest", default="ctest")
    args = ap.parse_args()

    with open(args.spec, encoding="utf-8") as f:
        spec = yaml.safe_load(f)
    reqs = spec.get("requirements") if isinstance(spec, dict) else None
    errors = []
    if not isinstance(reqs, list) or not reqs:
        print(f"{args.spec}: expected a non-empty list under 'requirements'")
        return 1
    tests = ctest_inventory(args.ctest, args.build_dir)

    ids = set()
    evidence = 0
    for i, r in enumerate(reqs):
        rid = r.get("id", f"<entry {i}>") if isinstance(r, dict) else f"<entry {i}>"
        if not isinstance(r, dict):
            errors.append(f"{rid}: not a mapping")
            continue
        for field in REQUIRED_FIELDS:
            if not r.get(field):
                errors.append(f"{rid}: missing or empty field '{field}'")
        if not ID_RE.match(str(rid)):
            errors.append(f"{rid}: ID does not match SW-<AREA>-<nnn>")
        if rid in ids:
            errors.append(f"{rid}: duplicate ID")
        ids.add(rid)
        for t in r.get("tests") or []:
            if t not in tests:
                errors.append(f"{rid}: names test '{t}', which ctest does not know")
            elif rid not in tests[t] and rid not in t:
                errors.append(f"{rid}: test '{t}' does not carry the label {rid} (labels: {sorted(tests[t])})")
            else:
                evidence += 1
    for name, labels in sorted(tests.items()):
        for lab in labels:
            if lab.startswith("SW-") and lab not in ids:
                errors.append(f"test '{name}' carries label {lab}, which spec/requirements.yaml does not define")

    for e in errors:
        print("ERROR:", e)
    print(f"{len(reqs)} requirements, {len(tests)} tests, {evidence} evidence links, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
