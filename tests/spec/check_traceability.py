#!/usr/bin/env python3
"""Checks spec/requirements.yaml against the tests ctest knows (SW-SPEC-001) and, given the results of a run, against
what that run showed (SW-SPEC-002).

Fails when: a requirement lacks a field or has no evidence; a requirement names a test that does not exist; a named
test does not carry the requirement's ID as a ctest label (or in its name); a test carries an SW-* label that no
requirement defines; two requirements share an ID.

With --junit FILE (ctest --output-junit; repeatable, one per build of the run): a requirement is verified only when
every test that is its evidence ran and passed in that run, i.e. appears in at least one of the files and passed in
every file it appears in. Unverified requirements are listed with the test and its outcome, and fail the check;
--verdict-out writes the verdict of every requirement as JSON (for the certification report).
"""
import argparse
import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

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


def junit_outcomes(paths):
    """test name -> list of outcomes ("passed", "failed", "not run") over the given ctest JUnit files."""
    outcomes = {}
    for path in paths:
        root = ET.parse(path).getroot()
        for case in root.iter("testcase"):
            status = case.get("status", "run")
            if case.find("failure") is not None or case.find("error") is not None or status == "fail":
                outcome = "failed"
            elif case.find("skipped") is not None or status != "run":
                outcome = "not run"
            else:
                outcome = "passed"
            outcomes.setdefault(case.get("name"), []).append(outcome)
    return outcomes


def result_verdicts(reqs, outcomes):
    """requirement ID -> (verified, [(test, outcome)]) from the run's outcomes."""
    verdicts = {}
    for r in reqs:
        evidence = []
        for t in r.get("tests") or []:
            seen = outcomes.get(t, [])
            if not seen:
                evidence.append((t, "did not run"))
            elif all(o == "passed" for o in seen):
                evidence.append((t, "passed"))
            else:
                evidence.append((t, next(o for o in seen if o != "passed")))
        verified = bool(evidence) and all(o == "passed" for _, o in evidence)
        verdicts[r["id"]] = (verified, evidence)
    return verdicts


def self_test():
    """The results verdict on invented runs: a test that passed everywhere, one that failed in one build, one that did
    not run, one skipped; the verdicts must be exactly these."""
    import tempfile
    import os
    release = """<testsuite tests="3"><testcase name="a" status="run"/>
      <testcase name="b" status="run"/><testcase name="d" status="notrun"><skipped/></testcase></testsuite>"""
    debug = """<testsuite tests="2"><testcase name="a" status="run"/>
      <testcase name="b" status="fail"><failure message="Failed"/></testcase></testsuite>"""
    reqs = [{"id": "SW-X-001", "tests": ["a"]}, {"id": "SW-X-002", "tests": ["a", "b"]},
            {"id": "SW-X-003", "tests": ["a", "c"]}, {"id": "SW-X-004", "tests": ["d"]}, {"id": "SW-X-005", "tests": []}]
    with tempfile.TemporaryDirectory() as d:
        paths = []
        for name, text in (("release.xml", release), ("debug.xml", debug)):
            paths.append(os.path.join(d, name))
            with open(paths[-1], "w", encoding="utf-8") as f:
                f.write(text)
        v = result_verdicts(reqs, junit_outcomes(paths))
    expected = {"SW-X-001": (True, [("a", "passed")]),
                "SW-X-002": (False, [("a", "passed"), ("b", "failed")]),
                "SW-X-003": (False, [("a", "passed"), ("c", "did not run")]),
                "SW-X-004": (False, [("d", "not run")]),
                "SW-X-005": (False, [])}
    bad = [(k, v.get(k), e) for k, e in expected.items() if v.get(k) != e]
    for k, got, want in bad:
        print(f"self-test: {k}: got {got}, expected {want}")
    print(f"self-test: {len(expected) - len(bad)} of {len(expected)} verdicts as expected")
    return 1 if bad else 0


def main():
    if "--self-test" in sys.argv[1:]:
        return self_test()
    ap = argparse.ArgumentParser()
    ap.add_argument("--spec", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--ctest", default="ctest")
    ap.add_argument("--junit", action="append", default=[], help="ctest --output-junit file of the run (repeatable)")
    ap.add_argument("--verdict-out", help="with --junit: write every requirement's verdict here (JSON)")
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
    if not args.junit:
        return 1 if errors else 0

    verdicts = result_verdicts([r for r in reqs if isinstance(r, dict) and "id" in r], junit_outcomes(args.junit))
    unverified = [(rid, ev) for rid, (ok, ev) in verdicts.items() if not ok]
    for rid, ev in unverified:
        bad = ", ".join(f"{t} ({o})" for t, o in ev if o != "passed") or "no evidence"
        print(f"UNVERIFIED: {rid}: {bad}")
    if args.verdict_out:
        with open(args.verdict_out, "w", encoding="utf-8") as f:
            json.dump({rid: {"verified": ok, "tests": [{"name": t, "outcome": o} for t, o in ev]}
                       for rid, (ok, ev) in verdicts.items()}, f, indent=1, ensure_ascii=False)
    print(f"results of {len(args.junit)} run file(s): {len(verdicts) - len(unverified)} of {len(verdicts)} "
          f"requirements verified, {len(unverified)} unverified")
    return 1 if errors or unverified else 0


if __name__ == "__main__":
    sys.exit(main())
