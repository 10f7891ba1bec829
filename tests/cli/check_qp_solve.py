#!/usr/bin/env python3
"""Conformance check of `steepwalk qp solve` (stdlib only).

Runs the CLI on each .qp file (a directory means every *.qp in it), parses its JSON lines and checks every problem:
status == "solved", kkt <= 1e-9, obj_err <= 1e-7, x_err <= 1e-6 (skipped for the problems whose optimal point is not
known to be unique), the problem count and order equal the file's, every documented field is present, and
warm_started matches the mode. Independently of the C++ code, it also reads each file with its own small parser
and recomputes, from the printed answer x, the objective ½xᵀHx + gᵀx + c0, the errors against xstar (which must meet
the same tolerances) and the primal feasibility (scaled violation <= 1e-9), and checks that the printed objective and
x_err agree with them. Prints one line per failure, naming file and problem, and a summary; exit 1 on any failure.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys

KKT_TOL = 1e-9
OBJ_TOL = 1e-7
X_TOL = 1e-6

# Field -> accepted JSON types (None = null, allowed for non-finite numbers only where noted).
REQUIRED = {
    "name": (str,), "status": (str,), "objective": (float, int, type(None)), "kkt": (float, int, type(None)),
    "stationarity": (float, int, type(None)), "primal": (float, int, type(None)),
    "dual_sign": (float, int, type(None)), "complementarity": (float, int, type(None)), "iterations": (int,),
    "outer_iterations": (int,), "active": (int,), "warm_started": (bool,), "solve_ns": (int,), "n": (int,),
    "m": (int,), "obj_err": (float, int, type(None)), "x_err": (float, int, type(None)), "x": (list,),
}
PRIMAL_TOL = 1e-9

PROBLEM_RE = re.compile(r"^[ \t]*problem[ \t]+(\S+)", re.M)
N_RE = re.compile(r"^[ \t]*n[ \t]+(\d+)", re.M)
M_RE = re.compile(r"^[ \t]*m[ \t]+(\d+)", re.M)


def file_problems(path):
    """Names and (n, m) of the problems in a .qp file, read independently of the C++ reader."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    names = PROBLEM_RE.findall(text)
    ns = [int(v) for v in N_RE.findall(text)]
    ms = [int(v) for v in M_RE.findall(text)]
    return names, ns, ms


def parse_qp(path):
    """The problems of a .qp file (FORMAT.md) as dicts of lists, by a parser independent of src/qp/qp_file.cpp."""
    with open(path, encoding="utf-8") as f:
        toks = re.sub(r"#[^\n]*", " ", f.read()).split()
    problems, i = [], 0

    def floats(k):
        nonlocal i
        v = [float(t) for t in toks[i:i + k]]
        i += k
        return v

    while i < len(toks):
        assert toks[i] == "problem", "%s: token %d is %r" % (path, i, toks[i])
        p = {"name": toks[i + 1], "c0": 0.0}
        i += 2
        while True:
            key = toks[i]
            i += 1
            if key == "end":
                break
            if key in ("n", "m"):
                p[key] = int(toks[i])
                i += 1
            elif key == "H":
                p["H"] = floats(p["n"] * p["n"])
            elif key == "C":
                p["C"] = floats(p["m"] * p["n"])
            elif key in ("lo", "hi"):
                p[key] = floats(p["m"])
            elif key in ("g", "xlo", "xhi", "xstar"):
                p[key] = floats(p["n"])
            elif key in ("c0", "fstar"):
                p[key] = floats(1)[0]
            elif key == "seq":
                i += 3
            else:
                raise ValueError("%s: unknown key %r" % (path, key))
        p.setdefault("C", [])
        p.setdefault("lo", [])
        p.setdefault("hi", [])
        problems.append(p)
    return problems


def objective(p, x):
    """½ xᵀHx + gᵀx + c0 (math.fsum) and the sum of the magnitudes of its terms (the scale of its rounding error)."""
    n = p["n"]
    terms = [0.5 * x[i] * p["H"][i * n + j] * x[j] for i in range(n) for j in range(n)]
    terms += [p["g"][i] * x[i] for i in range(n)] + [p["c0"]]
    return math.fsum(terms), math.fsum(abs(t) for t in terms)


def primal_violation(p, x):
    """max violation of lo_k <= C_k x <= hi_k over 1 + max(|x|, (|C||x|)_k), and of xlo_j <= x_j <= xhi_j over 1 + |x_j|
    (certificate.hpp's definition: each row against its own scale)."""
    n, m = p["n"], p["m"]
    x_norm = max(abs(v) for v in x) if x else 0.0
    viol = 0.0
    for i in range(m):
        cx = math.fsum(p["C"][i * n + j] * x[j] for j in range(n))
        cx_abs = math.fsum(abs(p["C"][i * n + j] * x[j]) for j in range(n))
        viol = max(viol, (p["lo"][i] - cx) / (1.0 + max(x_norm, cx_abs)), (cx - p["hi"][i]) / (1.0 + max(x_norm, cx_abs)))
    for v, lo, hi in zip(x, p["xlo"], p["xhi"]):
        viol = max(viol, (lo - v) / (1.0 + abs(v)), (v - hi) / (1.0 + abs(v)))
    return max(viol, 0.0)


def independent_checks(p, r, x_unique, fail, where):
    """Recomputes the figures of one JSON record from the file's data and the printed x."""
    x = r.get("x")
    if not isinstance(x, list) or len(x) != p["n"] or not all(isinstance(v, (int, float)) for v in x):
        fail(where, "x is not a list of %d numbers" % p["n"])
        return
    x = [float(v) for v in x]
    f, scale = objective(p, x)
    # Rounding of ½xᵀHx + gᵀx + c0 in the C++ code is far below 1e-12 of the magnitude of its terms; a wrong
    # formula (no ½, no c0) is off by a whole term.
    if not isinstance(r.get("objective"), (int, float)) or abs(r["objective"] - f) > 1e-12 * (1.0 + scale):
        fail(where, "objective %s, recomputed %.17g" % (fmt(r.get("objective")), f))
    prim = primal_violation(p, x)
    if prim > PRIMAL_TOL:
        fail(where, "recomputed primal violation %.3e > %.0e" % (prim, PRIMAL_TOL))
    if "xstar" in p:
        fref, _ = objective(p, p["xstar"])
        obj_err = abs(f - fref) / (1.0 + abs(fref))
        if obj_err > OBJ_TOL:
            fail(where, "recomputed obj_err %.3e > %.0e" % (obj_err, OBJ_TOL))
        xs = p["xstar"]
        x_err = max(abs(a - b) for a, b in zip(x, xs)) / (1.0 + max(abs(v) for v in xs))
        if x_unique and x_err > X_TOL:
            fail(where, "recomputed x_err %.3e > %.0e" % (x_err, X_TOL))
        # x_err is printed with 4 significant digits.
        if not isinstance(r.get("x_err"), (int, float)) or abs(r["x_err"] - x_err) > 1e-3 * x_err + 1e-300:
            fail(where, "x_err %s, recomputed %.3e" % (fmt(r.get("x_err")), x_err))


def fmt(v):
    return "null" if v is None else ("%.3e" % v if isinstance(v, float) else str(v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steepwalk", required=True)
    ap.add_argument("--warm", action="store_true")
    ap.add_argument("--solver", default=None, help="passed as --solver to the CLI")
    ap.add_argument("--expect-problems", type=int, default=None, help="total number of problems over all files")
    ap.add_argument("--expect-files", type=int, default=None)
    ap.add_argument("--x-not-unique", default="", help="comma-separated names: skip the x_err check")
    ap.add_argument("paths", nargs="+")
    args = ap.parse_args()

    files = []
    for p in args.paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".qp"))
        else:
            files.append(p)
    x_skip = {s for s in args.x_not_unique.split(",") if s}
    mode = "warm" if args.warm else "cold"

    failures = []
    total = 0
    worst = {"kkt": (0.0, ""), "obj_err": (0.0, ""), "x_err": (0.0, "")}

    def fail(where, what):
        failures.append("FAIL %s: %s" % (where, what))
        print(failures[-1], flush=True)

    if args.expect_files is not None and len(files) != args.expect_files:
        fail("files", "found %d .qp files, expected %d" % (len(files), args.expect_files))

    for path in files:
        base = os.path.basename(path)
        names, ns, ms = file_problems(path)
        data = parse_qp(path)
        if [p["name"] for p in data] != names:
            fail(base, "the independent parser and the problem lines disagree on the problem names")
        cmd = [args.steepwalk, "qp", "solve", path] + (["--warm"] if args.warm else [])
        if args.solver:
            cmd += ["--solver", args.solver]
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        summary = proc.stderr.strip().splitlines()
        if summary:
            print("  " + summary[-1])
        if proc.returncode != 0:
            fail(base, "exit status %d: %s" % (proc.returncode, proc.stderr.strip()[-500:]))
            continue
        lines = [l for l in proc.stdout.splitlines() if l.strip()]
        routes_seen = set()
        if len(lines) != len(names):
            fail(base, "%d JSON lines for %d problems in the file" % (len(lines), len(names)))
        for i, line in enumerate(lines):
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                fail("%s line %d" % (base, i + 1), "not JSON (%s): %s" % (e, line[:200]))
                continue
            total += 1
            name = r.get("name", "?")
            where = "%s:%s" % (base, name)
            for key, types in REQUIRED.items():
                if key not in r:
                    fail(where, "field '%s' missing" % key)
                elif not isinstance(r[key], types) or (bool in types) != isinstance(r[key], bool):
                    fail(where, "field '%s' has type %s" % (key, type(r[key]).__name__))
            if i < len(names) and name != names[i]:
                fail(where, "problem %d of the file is '%s'" % (i + 1, names[i]))
            if i < len(ns) and (r.get("n"), r.get("m")) != (ns[i], ms[i]):
                fail(where, "n, m = %s, %s; the file says %d, %d" % (r.get("n"), r.get("m"), ns[i], ms[i]))
            info = "(status %s, kkt %s, iterations %s, outer %s, active %s%s)" % (
                r.get("status"), fmt(r.get("kkt")), r.get("iterations"), r.get("outer_iterations"),
                r.get("active"), ", message: " + r["message"] if "message" in r else "")
            if r.get("status") != "solved":
                fail(where, "status '%s' %s" % (r.get("status"), info))
            checks = [("kkt", KKT_TOL), ("obj_err", OBJ_TOL)]
            if name not in x_skip:
                checks.append(("x_err", X_TOL))
            for key, tol in checks:
                v = r.get(key)
                bad = not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) or v > tol
                if bad:
                    fail(where, "%s %s > %.0e %s" % (key, fmt(v), tol, info))
                    worst[key] = (math.inf, where)
                elif v > worst[key][0]:
                    worst[key] = (v, where)
            if i < len(data) and data[i]["name"] == name:
                independent_checks(data[i], r, name not in x_skip, fail, where)
            # The first problem a solver sees in a warm run has no previous active set: either answer is honest
            # there. With --solver fixed, 9x15-sized problems go to Solver<9, 15>, the others to Solver<12, 20>.
            route = "dense"
            if args.solver == "fixed":
                route = "3" if (r.get("n", 0) <= 9 and r.get("m", 0) <= 15) else "4"
            first_on_solver = route not in routes_seen
            routes_seen.add(route)
            if not (args.warm and first_on_solver) and r.get("warm_started") is not args.warm:
                fail(where, "warm_started is %s in %s mode" % (r.get("warm_started"), mode))

    if args.expect_problems is not None and total != args.expect_problems:
        fail("total", "%d problems checked, expected %d" % (total, args.expect_problems))
    print("checked %d problems in %d files (%s): %d failures; worst kkt %s (%s), obj_err %s (%s), x_err %s (%s)" % (
        total, len(files), mode, len(failures), fmt(worst["kkt"][0]), worst["kkt"][1], fmt(worst["obj_err"][0]),
        worst["obj_err"][1], fmt(worst["x_err"][0]), worst["x_err"][1]))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
