#!/usr/bin/env python3
"""The certification report generator (SW-CERT-001) on an invented run, rendered in a real browser.

1. A complete invented run (two requirements, one a known limitation; both builds' JUnit; the traceability verdict;
   fuzz, coverage, static-analysis and worst-case-tick inputs; two acceptance summaries): the generator exits 0,
   report.md has every section and says CERTIFIED, and report.html renders in headless chromium with every section
   in the DOM and no console error.
2. The same run with one evidence test failed in the debug build: exit 1, NOT CERTIFIED, the requirement listed as
   unverified with the test's outcome.
3. The complete run without its coverage summary: exit 1, the missing section named.
usage: check_certification_report.py --generator make_certification.py [--chromium PATH]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

SECTIONS = ["Configuration", "Requirements → evidence", "Tests → requirements", "Test results", "Property tests",
            "Fuzzing", "Coverage", "Static analysis", "Exact geometry and collisions", "Worst-case tick",
            "Acceptance walks", "Statistical claim", "Known limitations"]


def junit(cases):
    rows = []
    for name, outcome, out in cases:
        status = {"passed": "run", "failed": "fail"}[outcome]
        fail = '<failure message="Failed"/>' if outcome == "failed" else ""
        rows.append(f'<testcase name="{name}" classname="{name}" time="1.5" status="{status}">{fail}'
                    f"<system-out>{out}</system-out></testcase>")
    return f'<?xml version="1.0"?><testsuite tests="{len(cases)}">' + "".join(rows) + "</testsuite>"


def make_run(root, debug_outcome="passed", coverage=True):
    repo = os.path.join(root, "repo")
    out = os.path.join(root, "out")
    for d in ("spec", "build/release", "build/debug", "fuzz/corpus/fuzz_qp", "fuzz/corpus/fuzz_abi", "fuzz/open/fuzz_qp",
              "build/release/tests/harness/acceptance/acceptance-out/groove50-seed1",
              "build/release/tests/harness/acceptance/acceptance-out/groove50-lever"):
        os.makedirs(os.path.join(repo, d), exist_ok=True)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(repo, "spec", "requirements.yaml"), "w", encoding="utf-8") as f:
        f.write("requirements:\n"
                "  - {id: SW-X-001, statement: 'the walk passes', source: s, verification: v, tests: [walk, unit]}\n"
                "  - {id: SW-X-002, statement: 'a known failure', source: s, verification: v, tests: [known],"
                " limitation: true}\n")
    open(os.path.join(repo, "fuzz", "corpus", "fuzz_qp", "seed1"), "w").close()
    rel = [("walk", "passed", ""), ("unit", "passed", "rapidcheck: seed=7 max_success=100 max_size=100"),
           ("known", "passed", ""), ("verification_acceptance_exact", "passed",
                                     "forces: 10 certified forces of 2 walks rechecked exactly, 0 beyond")]
    with open(os.path.join(repo, "build", "release", "junit.xml"), "w", encoding="utf-8") as f:
        f.write(junit(rel))
    with open(os.path.join(repo, "build", "debug", "junit.xml"), "w", encoding="utf-8") as f:
        f.write(junit([("unit", debug_outcome, "rapidcheck: seed=7 max_success=100 max_size=100")]))
    ok1 = debug_outcome == "passed"
    trace = {"SW-X-001": {"verified": ok1, "tests": [{"name": "walk", "outcome": "passed"},
                                                     {"name": "unit", "outcome": debug_outcome}]},
             "SW-X-002": {"verified": True, "tests": [{"name": "known", "outcome": "passed"}]}}
    with open(os.path.join(repo, "build", "traceability.json"), "w", encoding="utf-8") as f:
        json.dump(trace, f)
    inventory = {"tests": [{"name": n, "properties": [{"name": "LABELS", "value": labels}]}
                           for n, labels in (("walk", ["SW-X-001"]), ("unit", ["SW-X-001"]), ("known", ["SW-X-002"]),
                                             ("verification_acceptance_exact", []))]}
    with open(os.path.join(root, "inventory.json"), "w", encoding="utf-8") as f:
        json.dump(inventory, f)
    with open(os.path.join(out, "test.log"), "w", encoding="utf-8") as f:
        f.write("fuzz_qp: ok, 3000 executions (120/s), coverage 6498 edges, 23900 features, corpus 600/448Kb\n"
                "fuzz_abi: ok, 400 executions (100/s), coverage 7132 edges, 25734 features, corpus 187/25Kb\n")
    if coverage:
        with open(os.path.join(out, "coverage.json"), "w", encoding="utf-8") as f:
            json.dump({"files": [{"filename": "src/qp/solver.cpp", "line_covered": 95, "line_total": 100,
                                  "branch_covered": 70, "branch_total": 100}]}, f)
    open(os.path.join(out, "clang-tidy.log"), "w").close()
    open(os.path.join(out, "cppcheck.log"), "w").close()
    with open(os.path.join(out, "callgrind-walk.json"), "w", encoding="utf-8") as f:
        f.write(json.dumps({"ticks": 100, "median": 38000, "mean": 39000, "p99": 60000, "max": 110000,
                            "max_tick": 42, "max_over_median": 2.9}) + "\n")
    acc = os.path.join(repo, "build/release/tests/harness/acceptance/acceptance-out")
    for name, passed in (("groove50-seed1", True), ("groove50-lever", False)):
        with open(os.path.join(acc, name, "summary.json"), "w", encoding="utf-8") as f:
            json.dump({"pass": passed, "distance_m": 2.5, "max_stance_slip_m": 0.008, "ok_fraction": 1.0,
                       "fell": False}, f)
    return repo, out, os.path.join(root, "inventory.json")


def generate(generator, repo, out, inventory):
    r = subprocess.run([sys.executable, generator, "--out", out, "--repo", repo, "--inventory", inventory],
                       capture_output=True, text=True, check=False)
    md = open(os.path.join(out, "report.md"), encoding="utf-8").read() if os.path.exists(
        os.path.join(out, "report.md")) else ""
    return r.returncode, r.stdout + r.stderr, md


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--generator", required=True)
    ap.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    args = ap.parse_args()
    errors = []

    def check(cond, what):
        if not cond:
            errors.append(what)
        print(("ok   " if cond else "FAIL ") + what)

    with tempfile.TemporaryDirectory() as root:
        repo, out, inv = make_run(os.path.join(root, "complete"))
        rc, log, md = generate(args.generator, repo, out, inv)
        check(rc == 0, f"a complete run certifies (exit {rc}): {log.strip()[:300]}")
        check("**CERTIFIED" in md, "report.md says CERTIFIED")
        for s in SECTIONS:
            check(f"## {s}" in md, f"report.md has the section '{s}'")
        check("SW-X-002 | verified (known limitation)" in md, "the known limitation is marked")
        # A real browser: the DOM after load, and the console.
        page = os.path.join(out, "report.html")
        br = subprocess.run([args.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                             "--enable-logging=stderr", "--v=0", "--virtual-time-budget=3000",
                             f"--user-data-dir={os.path.join(root, 'chromium-profile')}", "--dump-dom",
                             "file://" + page], capture_output=True, text=True, timeout=120, check=False)
        check(br.returncode == 0, f"chromium rendered the report (exit {br.returncode})")
        dom = br.stdout
        check('id="verdict"' in dom and "CERTIFIED" in dom, "the rendered DOM has the verdict")
        for s in SECTIONS:
            check(s.replace("→", "&#8594;") in dom or s in dom, f"the rendered DOM has the section '{s}'")
        console = [l for l in br.stderr.splitlines() if "CONSOLE" in l or "Uncaught" in l]
        check(not console, f"no console message ({console[:3]})")

        repo2, out2, inv2 = make_run(os.path.join(root, "failed"), debug_outcome="failed")
        rc, log, md = generate(args.generator, repo2, out2, inv2)
        check(rc == 1, f"a failed evidence test fails the report (exit {rc})")
        check("NOT CERTIFIED" in md, "report.md says NOT CERTIFIED")
        check("SW-X-001 unverified: walk (passed), unit (failed)" in md, "the unverified requirement is listed with "
                                                                         "its test's outcome")

        repo3, out3, inv3 = make_run(os.path.join(root, "partial"), coverage=False)
        rc, log, md = generate(args.generator, repo3, out3, inv3)
        check(rc == 1, f"a missing section fails the report (exit {rc})")
        check("no coverage summary" in md, "the missing coverage summary is named")
    print(f"{len(errors)} failures")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
