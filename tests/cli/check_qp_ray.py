#!/usr/bin/env python3
"""`steepwalk qp solve` prints the unbounded ray as "direction", and that ray is a certificate one can check.

Writes three small problems (../shared/qp/FORMAT.md) into --work-dir, solves them with the dense and the fixed-size
solvers, and checks each record independently of the C++ code: an unbounded problem gets a "direction" d with
|d|inf = 1, H d = 0, g'd < 0 and d in the recession cone of the constraints; a solved problem gets no "direction".
"""
import argparse
import json
import math
import os
import subprocess
import sys

INF = math.inf

# name, H (rows), g, C (rows), lo, hi, xlo, xhi, expected status
PROBLEMS = [
    # min -x1 + x0^2/2 with x1 >= 0 and x0 - x1 <= 3: unbounded along (0, 1).
    ("semidefinite_ray", [[1, 0], [0, 0]], [0, -1], [[1, -1]], [-INF], [3], [-INF, 0], [INF, INF], "unbounded"),
    # LP: min -x0 - x2 with x0 + x1 = 1, x1 <= 0 free below, x2 in [0, 5]: unbounded along x0 up, x1 down.
    ("lp_ray", [[0, 0, 0], [0, 0, 0], [0, 0, 0]], [-1, 0, -1], [[1, 1, 0]], [1], [1], [-INF, -INF, 0],
     [INF, 0, 5], "unbounded"),
    # A bounded neighbour: the same LP with x0 <= 2.
    ("lp_bounded", [[0, 0, 0], [0, 0, 0], [0, 0, 0]], [-1, 0, -1], [[1, 1, 0]], [1], [1], [-INF, -INF, 0],
     [2, 0, 5], "solved"),
]


def num(v):
    return "inf" if v == INF else "-inf" if v == -INF else repr(float(v))


def write_file(path):
    with open(path, "w", encoding="utf-8") as f:
        for name, H, g, C, lo, hi, xlo, xhi, _ in PROBLEMS:
            f.write("problem %s\nn %d\nm %d\nH\n" % (name, len(g), len(C)))
            for row in H:
                f.write(" ".join(num(v) for v in row) + "\n")
            f.write("g " + " ".join(num(v) for v in g) + "\nC\n")
            for row in C:
                f.write(" ".join(num(v) for v in row) + "\n")
            for key, vec in (("lo", lo), ("hi", hi), ("xlo", xlo), ("xhi", xhi)):
                f.write(key + " " + " ".join(num(v) for v in vec) + "\n")
            f.write("c0 0\nend\n")


def check_ray(problem, d, fail):
    name, H, g, C, lo, hi, xlo, xhi, _ = problem
    n = len(g)
    if not isinstance(d, list) or len(d) != n or not all(isinstance(v, (int, float)) for v in d):
        fail(name, "direction is not a list of %d numbers: %r" % (n, d))
        return
    tol = 1e-9
    dn = max(abs(v) for v in d)
    if abs(dn - 1.0) > 1e-12:
        fail(name, "direction has |d|inf = %r, not 1" % dn)
        return
    for i in range(n):
        hd = math.fsum(H[i][j] * d[j] for j in range(n))
        if abs(hd) > tol:
            fail(name, "(H d)_%d = %r" % (i, hd))
    gd = math.fsum(g[i] * d[i] for i in range(n))
    if not gd < -tol:
        fail(name, "g'd = %r is not a descent" % gd)
    rows = [(math.fsum(C[k][j] * d[j] for j in range(n)), lo[k], hi[k]) for k in range(len(C))]
    rows += [(d[j], xlo[j], xhi[j]) for j in range(n)]
    for k, (v, l, h) in enumerate(rows):
        if (h != INF and v > tol) or (l != -INF and v < -tol):
            fail(name, "direction leaves the recession cone in constraint %d (value %r, bounds %r, %r)" % (k, v, l, h))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steepwalk", required=True)
    ap.add_argument("--work-dir", required=True)
    a = ap.parse_args()
    os.makedirs(a.work_dir, exist_ok=True)
    path = os.path.join(a.work_dir, "rays.qp")
    write_file(path)
    failures = []

    def fail(where, what):
        failures.append("%s: %s" % (where, what))

    for solver in ("dense", "fixed"):
        out = subprocess.run([a.steepwalk, "qp", "solve", path, "--solver", solver], capture_output=True, text=True,
                             check=False)
        if out.returncode != 0:
            fail(solver, "exit %d: %s" % (out.returncode, out.stderr.strip()))
            continue
        records = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
        if len(records) != len(PROBLEMS):
            fail(solver, "%d records for %d problems" % (len(records), len(PROBLEMS)))
            continue
        for problem, r in zip(PROBLEMS, records):
            where = "%s/%s" % (solver, problem[0])
            if r.get("status") != problem[8]:
                fail(where, "status %r, expected %r (%s)" % (r.get("status"), problem[8], r.get("message")))
                continue
            if problem[8] == "unbounded":
                check_ray(problem, r.get("direction"), lambda _, what, w=where: fail(w, what))
            elif "direction" in r:
                fail(where, "a %s record carries a direction" % problem[8])
    for f in failures:
        print("FAIL " + f)
    print("check_qp_ray: %d problems x 2 solvers, %d failures" % (len(PROBLEMS), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
