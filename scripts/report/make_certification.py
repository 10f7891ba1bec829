#!/usr/bin/env python3
"""The certification report (SW-CERT-001): report.md and a self-contained report.html from the artefacts of one run
of scripts/certify. Every section is filled from that run's files; a section whose input is missing says so and
makes the report fail, and so does any unverified requirement (exit status 1).

Inputs (all paths relative to the repository unless given):
  build/release/junit.xml, build/debug/junit.xml   ctest results of scripts/test (both builds)
  build/traceability.json                          the verdict of every requirement over those results
  build/release (ctest --show-only=json-v1)        the tests' labels: the matrix's other direction
  OUT/test.log                                     scripts/test's output (fuzz statistics, timings)
  OUT/coverage.json                                gcovr --json-summary of the coverage preset
  OUT/clang-tidy.log, OUT/cppcheck.log             static analysis (scripts/lint, cppcheck)
  OUT/callgrind-walk.json                          the last JSON line of scripts/callgrind-walk (worst-case tick)
  build/release/tests/harness/acceptance/acceptance-out/*/summary.json   the acceptance walks
usage: make_certification.py --out OUT [--repo DIR] [--inventory FILE]
"""
import argparse
import base64
import datetime
import glob
import html
import io
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

CORE_MODULES = ["model", "qp", "control", "estimation", "safety", "gait", "tick", "base"]
COVERAGE_GOAL = {"model": 90.0, "qp": 90.0, "control": 90.0, "estimation": 90.0, "safety": 90.0, "gait": 90.0}
DEPENDENCIES = ["g++", "clang-14", "cmake", "libeigen3-dev", "libcgal-dev", "libfcl-dev", "libboost-test-dev",
                "librapidcheck-dev", "libyaml-cpp-dev", "liburdfdom-dev", "libmujoco-dev", "libgmp-dev", "libmpfr-dev",
                "valgrind", "gcovr", "cppcheck", "clang-tidy-14", "chromium", "python3-matplotlib"]


class Report:
    def __init__(self):
        self.sections = []  # (title, markdown lines, html string)
        self.problems = []  # what makes the report fail

    def section(self, title, *parts):
        """A section made of parts, each a (markdown lines, html) pair from para() or table()."""
        self.sections.append((title, [l for md, _ in parts for l in md], "".join(h for _, h in parts)))

    def fail(self, what):
        self.problems.append(what)


def sh(cmd, cwd=None):
    try:
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        return ""


def read(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read()
    except OSError:
        return None


def table(headers, rows, bad=lambda row: False):
    """(markdown lines, html) of a table; rows for which bad(row) holds are marked in the html."""
    md = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for r in rows:
        md.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
    h = ["<table><thead><tr>" + "".join(f"<th>{html.escape(str(c))}</th>" for c in headers) + "</tr></thead><tbody>"]
    for r in rows:
        cls = ' class="bad"' if bad(r) else ""
        h.append(f"<tr{cls}>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>")
    h.append("</tbody></table>")
    return md, "".join(h)


def para(text):
    return [text, ""], f"<p>{html.escape(text)}</p>"


def junit(path):
    """test name -> (outcome, time_s, system_out)."""
    out = {}
    if not path or not os.path.exists(path):
        return None
    for case in ET.parse(path).getroot().iter("testcase"):
        status = case.get("status", "run")
        if case.find("failure") is not None or status == "fail":
            outcome = "failed"
        elif status != "run":
            outcome = "not run"
        else:
            outcome = "passed"
        so = case.find("system-out")
        out[case.get("name")] = (outcome, float(case.get("time", "0") or 0), so.text if so is not None and so.text else "")
    return out


def ctest_labels(build_dir, inventory=None):
    text = read(inventory) if inventory else sh(["ctest", "--show-only=json-v1"], cwd=build_dir)
    labels = {}
    try:
        for t in json.loads(text).get("tests", []):
            for p in t.get("properties", []):
                if p.get("name") == "LABELS":
                    labels[t["name"]] = [v for v in p.get("value", []) if v.startswith("SW-")]
            labels.setdefault(t["name"], [])
    except (json.JSONDecodeError, ValueError):
        return None
    return labels


def identification(rep, repo):
    commit = sh(["git", "rev-parse", "HEAD"], cwd=repo) or "unknown"
    dirty = sh(["git", "status", "--porcelain", "--untracked-files=no"], cwd=repo)
    rows = [("commit", commit + (" (uncommitted changes)" if dirty else "")),
            ("date", datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")),
            ("machine", sh(["uname", "-srm"]) + f", {os.cpu_count()} cores")]
    for preset in ("release", "debug", "coverage"):
        cache = read(os.path.join(repo, "build", preset, "CMakeCache.txt")) or ""
        comp = re.search(r"^CMAKE_CXX_COMPILER:\w+=(.*)$", cache, re.M)
        btype = re.search(r"^CMAKE_BUILD_TYPE:\w+=(.*)$", cache, re.M)
        flags = ""
        if btype:
            f = re.search(rf"^CMAKE_CXX_FLAGS_{btype.group(1).upper()}:\w+=(.*)$", cache, re.M)
            flags = f.group(1) if f else ""
        extra = [k for k in ("STEEPWALK_SANITIZE", "STEEPWALK_COVERAGE") if re.search(rf"^{k}:\w+=ON$", cache, re.M)]
        if comp:
            version = sh([comp.group(1), "--version"]).splitlines()[:1]
            rows.append((f"{preset} build", f"{version[0] if version else comp.group(1)}; {btype.group(1) if btype else ''} "
                                            f"{flags} {' '.join(extra)}".strip()))
    for p in DEPENDENCIES:
        v = sh(["dpkg-query", "-W", "-f=${Version}", p])
        rows.append((p, v or "not installed"))
    rep.section("Configuration", table(["item", "value"], rows))
    return commit


def requirements(rep, repo, trace, labels, results):
    spec = yaml.safe_load(read(os.path.join(repo, "spec", "requirements.yaml")) or "{}") or {}
    reqs = spec.get("requirements", [])
    if trace is None:
        rep.fail("no traceability verdict (build/traceability.json): run scripts/test")
        trace = {}
    rows = []
    unverified = 0
    for r in reqs:
        rid = r.get("id")
        v = trace.get(rid)
        if v is None:
            verdict, detail = "UNVERIFIED", "no verdict in this run"
        else:
            verdict = "verified" if v["verified"] else "UNVERIFIED"
            detail = ", ".join(f"{t['name']} ({t['outcome']})" for t in v["tests"])
        if verdict != "verified":
            unverified += 1
            rep.fail(f"{rid} unverified: {detail}")
        rows.append((rid, verdict + (" (known limitation)" if r.get("limitation") else ""), detail,
                     " ".join(str(r.get("statement", "")).split())[:160]))
    summary = para(f"{len(reqs)} requirements, {len(reqs) - unverified} verified by this run's results, "
                   f"{unverified} unverified. A requirement is verified only when every test that is its evidence ran "
                   f"and passed in this run (SW-SPEC-002).")
    rep.section("Requirements → evidence", summary,
                table(["requirement", "verdict", "evidence (outcome in this run)", "statement"], rows,
                      bad=lambda r: not r[1].startswith("verified")))
    # The other direction: every test and the requirements it is evidence for.
    back = []
    for name in sorted((labels or {}).keys()):
        seen = [res[name][0] for res in results if res and name in res]
        outcome = "did not run" if not seen else next((o for o in seen if o != "passed"), "passed")
        back.append((name, outcome, " ".join(labels[name]) or "(none: not evidence)"))
    if labels is None:
        rep.fail("no ctest inventory (build/release)")
    rep.section("Tests → requirements",
                table(["test", "outcome", "requirements"], back, bad=lambda r: r[1] != "passed"))
    return reqs


def ctest_results(rep, results):
    rows = []
    for label, res in zip(("release", "debug"), results):
        if res is None:
            rep.fail(f"no ctest results of the {label} build (build/{label}/junit.xml)")
            continue
        n = len(res)
        failed = [k for k, v in res.items() if v[0] != "passed"]
        t = sum(v[1] for v in res.values())
        rows.append((label, n, n - len(failed), ", ".join(failed) or "none", f"{t:.0f} s"))
        for k in failed:
            rep.fail(f"ctest {label}: {k} {res[k][0]}")
    rep.section("Test results", table(["build", "tests", "passed", "failed", "test time (sum)"], rows,
                                      bad=lambda r: r[3] != "none"))


def properties(rep, results):
    rows = []
    for label, res in zip(("release", "debug"), results):
        for name, (outcome, _, out) in sorted((res or {}).items()):
            for m in re.finditer(r"rapidcheck: seed=(\d+) max_success=(\d+)", out or ""):
                rows.append((name, label, m.group(1), m.group(2), outcome))
                break
    rows = sorted(set(rows))
    if not rows:
        rep.fail("no property test printed its RapidCheck configuration")
    intro = para("Every RapidCheck property test states its seed and its case count per property "
                   "(RC_PARAMS in ctest; a failure replays with RC_PARAMS=\"seed=<seed>\").")
    rep.section("Property tests", intro, table(["test", "build", "seed", "cases per property", "outcome"], rows,
                                               bad=lambda r: r[4] != "passed"))


def fuzzing(rep, repo, test_log):
    rows = []
    for m in re.finditer(r"^(fuzz_\w+): (ok|FAILED)[^\n]*?(\d+) executions \(([\d.]+)/s\), coverage (\d+) edges, "
                         r"(\d+) features, corpus (\d+)/(\S+)", test_log or "", re.M):
        rows.append((m.group(1), m.group(2), m.group(3), m.group(5), m.group(7)))
        if m.group(2) != "ok":
            rep.fail(f"{m.group(1)} campaign failed")
    if not rows:
        rep.fail("no fuzz campaign statistics in test.log")
    seeds = {t: len(glob.glob(os.path.join(repo, "fuzz", "corpus", t, "*"))) for t in ("fuzz_qp", "fuzz_abi")}
    open_findings = [os.path.relpath(p, os.path.join(repo, "fuzz", "open"))
                     for p in glob.glob(os.path.join(repo, "fuzz", "open", "*", "*"))]
    campaigns = table(["target", "result", "inputs run", "coverage (edges)", "corpus after"], rows,
                      bad=lambda r: r[1] != "ok")
    corpora = para(f"Seed corpora (replayed by the fuzz-regression ctests, including every fixed finding): "
                   f"fuzz_qp {seeds['fuzz_qp']} inputs, fuzz_abi {seeds['fuzz_abi']}. Open findings (fuzz/open/): "
                   f"{', '.join(open_findings) or 'none'}. Fixed findings and what they showed: docs/fuzzing.md.")
    rep.section("Fuzzing", campaigns, corpora)


def coverage(rep, path):
    data = json.loads(read(path)) if read(path) else None
    if data is None:
        rep.fail("no coverage summary (gcovr of the coverage preset)")
        rep.section("Coverage", para("missing"))
        return
    agg = {}
    for f in data.get("files", []):
        name = f["filename"]
        m = re.match(r"(?:src|include/steepwalk)/(\w+)/", name)
        if not m or m.group(1) not in CORE_MODULES:
            continue
        a = agg.setdefault(m.group(1), [0, 0, 0, 0])
        a[0] += f.get("line_covered", 0)
        a[1] += f.get("line_total", 0)
        a[2] += f.get("branch_covered", 0)
        a[3] += f.get("branch_total", 0)
    rows = []
    for mod in CORE_MODULES:
        if mod not in agg:
            continue
        lc, lt, bc, bt = agg[mod]
        lines = 100.0 * lc / lt if lt else 100.0
        branches = 100.0 * bc / bt if bt else 100.0
        goal = COVERAGE_GOAL.get(mod)
        verdict = "" if goal is None else ("meets the goal" if lines >= goal else f"below the {goal:.0f} % goal")
        rows.append((mod, f"{lines:.1f} % ({lc}/{lt})", f"{branches:.1f} % ({bc}/{bt})", verdict))
    intro = para("Line and branch coverage of the core from the coverage preset (gcc --coverage, every ctest but the "
                   "acceptance walks, benchmarks and release-only tests), by module (src/<module>/ and "
                   "include/steepwalk/<module>/). Goal: 90 % of lines for model, qp, control, estimation, safety, "
                   "gait.")
    rep.section("Coverage", intro, table(["module", "lines", "branches", "goal"], rows,
                                         bad=lambda r: r[3].startswith("below")))


def static_analysis(rep, out):
    rows = []
    tidy = read(os.path.join(out, "clang-tidy.log"))
    cpp = read(os.path.join(out, "cppcheck.log"))
    if tidy is None:
        rep.fail("no clang-tidy log")
    else:
        findings = re.findall(r"^(\S+:\d+:\d+): (warning|error): (.*)$", tidy, re.M)
        rows.append(("clang-tidy 14 (scripts/lint: .clang-tidy's checks over src/ and include/)", len(findings),
                     "; ".join(f"{a} {c}" for a, _, c in findings[:10]) or "none"))
        if findings:
            rep.fail(f"{len(findings)} clang-tidy findings")
    if cpp is None:
        rep.fail("no cppcheck log")
    else:
        findings = [l for l in cpp.splitlines() if re.match(r"^\S+:\d+:\d+: (warning|error|style|performance|portability)", l)]
        rows.append(("cppcheck 2.10 (warning, performance, portability; inline suppressions with reasons)", len(findings),
                     "; ".join(findings[:10]) or "none"))
        if findings:
            rep.fail(f"{len(findings)} cppcheck findings")
    rep.section("Static analysis",
                para("Zero unexplained findings is the bar: every suppression is in the code or .clang-tidy with its "
                     "reason."),
                table(["tool", "findings", "first findings"], rows, bad=lambda r: r[1] != 0))


def verification(rep, results):
    rel = results[0] or {}
    rows = []
    for name in sorted(rel):
        if not name.startswith("verification_"):
            continue
        outcome, t, out = rel[name]
        lines = [l for l in (out or "").splitlines()
                 if re.search(r"(^targets:|^forces:|walks, \d+ swings|largest \|double|[Mm]aros|rapidcheck: seed|"
                              r"OK, passed|^step-\w+ walk:)", l)]
        rows.append((name, outcome, f"{t:.0f} s", " / ".join(lines[:8]) or "(see the test's output)"))
    if not rows:
        rep.fail("no verification/ test ran")
    intro = para("Exact arithmetic (CGAL) and collision (FCL) checks of this run (docs/verification.md): the QP "
                   "solver against CGAL's exact QP solver; the support geometry on exact numbers; every move-CoM "
                   "target and every certified force of the acceptance walks rechecked exactly from their logs; every "
                   "planned swing checked with FCL's continuous collision.")
    rep.section("Exact geometry and collisions", intro,
                table(["check", "outcome", "time", "figures"], rows, bad=lambda r: r[1] != "passed"))


def worst_tick(rep, out):
    text = read(os.path.join(out, "callgrind-walk.json"))
    if text is None:
        rep.fail("no worst-case tick measurement (scripts/callgrind-walk)")
        rep.section("Worst-case tick", para("missing"))
        return
    d = json.loads(text.strip().splitlines()[-1])
    rows = [("ticks measured (the default 50° walk, every sw_step)", d.get("ticks")),
            ("median instructions", f"{d.get('median', 0):.0f}"),
            ("99th percentile", d.get("p99")),
            ("largest", f"{d.get('max')} at tick {d.get('max_tick')} (t ≈ {d.get('max_tick', 0) / 1000:.3f} s)"),
            ("largest / median", f"{d.get('max', 0) / max(d.get('median', 1), 1):.2f}")]
    figures = table(["figure", "value"], rows)
    bound = para("Measured with callgrind (instructions inside sw_step, --toggle-collect; the sandbox allows no "
                   "hardware counters). The bound argued from the code: the GRF QP's active-set iterations are capped "
                   "(qp::Settings::max_iterations, automatic cap from the problem size: 3 stages, ≤ 20 + 32 rows), the "
                   "support-region projection solves at most one LP per tick (≤ 24 vertices, phase 1 once per region), "
                   "height searches are 4 IK heights per tick, IK is closed-form, the planner runs only in ticks whose "
                   "QP did not need its torque-row stage, and no tick allocates (the malloc-guard tests). The largest "
                   "measured tick is the GRF QP's torque-row stage at a touchdown (docs/performance.md).")
    rep.section("Worst-case tick", figures, bound)


def acceptance(rep, repo):
    root = os.path.join(repo, "build", "release", "tests", "harness", "acceptance", "acceptance-out")
    rows, seeds = [], []
    figs = []
    for p in sorted(glob.glob(os.path.join(root, "*", "summary.json"))):
        try:
            s = json.load(open(p, encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            continue
        name = os.path.basename(os.path.dirname(p))
        rows.append((name, "pass" if s.get("pass") else "FAIL (see its test)", f"{s.get('distance_m', 0):.3f}",
                     f"{100 * (s.get('max_stance_slip_m') or 0):.2f}", f"{100 * (s.get('ok_fraction') or 0):.2f}",
                     "yes" if s.get("fell") else "no"))
        figs.append((name, s.get("distance_m") or 0.0, 100 * (s.get("max_stance_slip_m") or 0.0)))
        if re.match(r"groove50-seed\d+$", name):
            seeds.append(bool(s.get("pass")))
    if not rows:
        rep.fail("no acceptance walk summaries")
    intro = para("The acceptance walks of this run (ctest -L acceptance; their ctests assert each verdict: a pass, "
                   "or a registered known failure with its cause). FAIL rows are the registered known failures and "
                   "the baselines, which must fail.")
    # Not marked: a failing walk here is the verdict its test asserts (a baseline or a registered known failure).
    walks = table(["walk", "verdict", "true travel (m)", "largest stance slip (cm)", "SW_OK ticks (%)", "fell"], rows)
    img = figure(figs)
    fig = ((["(figure in report.html)", ""],
            f'<img alt="travel and slip of every acceptance walk" src="data:image/png;base64,{img}"/>') if img
           else ([], ""))
    rep.section("Acceptance walks", intro, walks, fig)
    # The statistical claim of the randomized (seeded) trials.
    n = len(seeds)
    k = n - sum(seeds)
    if n:
        bound = 1.0 - 0.05 ** (1.0 / n) if k == 0 else float("nan")
        text = (f"{n} randomized 50° walks (seeds 1–{n}: mass ±5 %, CoM ±1 cm, wall μ 0.8–1.2, torque lag 2–10 ms, "
                f"0–2 ms sensor delay), {n - k} passed. " +
                (f"With no failure in {n} independent trials the per-walk failure probability is below "
                 f"1 − 0.05^(1/{n}) = {100 * bound:.1f} % at 95 % confidence (≈ 3/n); a claim of 10⁻³ at 95 % needs "
                 f"≈ 3 000 failure-free trials (the robustness campaign), which this run does not support."
                 if k == 0 else f"{k} failed: no failure-rate bound is claimed."))
    else:
        text = "No randomized trial ran."
        rep.fail("no randomized acceptance trial")
    rep.section("Statistical claim", para(text))


def figure(figs):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    if not figs:
        return None
    fig, ax = plt.subplots(1, 2, figsize=(11, 0.25 * len(figs) + 1.2))
    names = [f[0] for f in figs]
    ax[0].barh(names, [f[1] for f in figs], color="#4a7")
    ax[0].axvline(2.45, color="k", lw=0.8)
    ax[0].set_xlabel("true travel (m); line: 2.45 m")
    ax[1].barh(names, [f[2] for f in figs], color="#c84")
    ax[1].axvline(2.0, color="k", lw=0.8)
    ax[1].set_xlabel("largest stance slip (cm); line: 2 cm")
    ax[1].set_yticklabels([])
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=80)
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode()


def limitations(rep, reqs, trace):
    rows = []
    for r in reqs:
        if not r.get("limitation"):
            continue
        v = (trace or {}).get(r["id"], {})
        rows.append((r["id"], " ".join(str(r.get("statement", "")).split()), ", ".join(r.get("tests", [])),
                     "asserted by this run" if v.get("verified") else "UNVERIFIED"))
    intro = para("Known limitations, each a registered test that asserts the failure and its cause with numbers (a "
                   "fix or a regression both turn it red).")
    rep.section("Known limitations", intro, table(["requirement", "limitation", "registered tests", "this run"], rows,
                                                  bad=lambda r: r[3] != "asserted by this run"))


CSS = """body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}table{border-collapse:collapse;margin:0.5em 0 1.5em}
td,th{border:1px solid #bbb;padding:2px 6px;font-size:12px;vertical-align:top;text-align:left}th{background:#eee}
tr.bad td{background:#fdd}h1{font-size:22px}h2{font-size:18px;margin-top:1.5em;border-bottom:1px solid #ccc}
.verdict{font-size:18px;padding:0.5em;border:2px solid}.ok{border-color:#4a7}.notok{border-color:#c44}"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--repo", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    ap.add_argument("--inventory", help="the ctest inventory as `ctest --show-only=json-v1` printed it (default: ask "
                    "ctest in build/release)")
    args = ap.parse_args()
    repo = os.path.abspath(args.repo)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    rep = Report()
    commit = identification(rep, repo)
    results = [junit(os.path.join(repo, "build", p, "junit.xml")) for p in ("release", "debug")]
    trace_text = read(os.path.join(repo, "build", "traceability.json"))
    trace = json.loads(trace_text) if trace_text else None
    labels = ctest_labels(os.path.join(repo, "build", "release"), args.inventory)
    test_log = read(os.path.join(out, "test.log"))
    if test_log is None:
        rep.fail("no scripts/test log (OUT/test.log)")
    reqs = requirements(rep, repo, trace, labels, results)
    ctest_results(rep, results)
    properties(rep, results)
    fuzzing(rep, repo, test_log)
    coverage(rep, os.path.join(out, "coverage.json"))
    static_analysis(rep, out)
    verification(rep, results)
    worst_tick(rep, out)
    acceptance(rep, repo)
    limitations(rep, reqs, trace)

    ok = not rep.problems
    verdict = ("CERTIFIED: every requirement verified by this run, every section filled from it" if ok else
               f"NOT CERTIFIED: {len(rep.problems)} problem(s)")
    md = [f"# steepwalk certification report", "", f"Commit {commit}. **{verdict}**", ""]
    if rep.problems:
        md += ["Problems:", ""] + [f"- {p}" for p in rep.problems[:200]] + [""]
    for title, lines, _ in rep.sections:
        md += [f"## {title}", ""] + lines + [""]
    with open(os.path.join(out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(md))
    body = [f"<h1>steepwalk certification report</h1><p>Commit {html.escape(commit)}</p>",
            f'<div class="verdict {"ok" if ok else "notok"}" id="verdict">{html.escape(verdict)}</div>']
    if rep.problems:
        body.append("<ul>" + "".join(f"<li>{html.escape(p)}</li>" for p in rep.problems[:200]) + "</ul>")
    body.append("<nav><ul>" + "".join(f'<li><a href="#s{i}">{html.escape(t)}</a></li>'
                                      for i, (t, _, _) in enumerate(rep.sections)) + "</ul></nav>")
    for i, (title, _, h) in enumerate(rep.sections):
        body.append(f'<section id="s{i}"><h2>{html.escape(title)}</h2>{h}</section>')
    page = (f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>steepwalk certification "
            f"{html.escape(commit[:12])}</title><style>{CSS}</style></head><body>{''.join(body)}</body></html>")
    with open(os.path.join(out, "report.html"), "w", encoding="utf-8") as f:
        f.write(page)
    print(f"certification: {verdict}; {os.path.join(out, 'report.html')}, report.md")
    for p in rep.problems[:20]:
        print("  " + p)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
