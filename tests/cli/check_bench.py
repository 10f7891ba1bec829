#!/usr/bin/env python3
"""Output contract of `steepwalk qp bench` (stdlib only): one JSON line with solves = R x problems, failures,
median_ns <= p99_ns, and per-class figures that add up; classes by (n, m) and, with --warm, by whether the tick
continues the previous problem's sequence."""
import argparse
import json
import re
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--steepwalk", required=True)
ap.add_argument("--file", required=True)
args = ap.parse_args()

# The file's problems, read independently: (n, m, seq, step) in file order.
problems = []
cur = None
with open(args.file, encoding="utf-8") as f:
    for line in f:
        tok = line.split("#", 1)[0].split()
        if not tok:
            continue
        if tok[0] == "problem":
            cur = {"n": None, "m": None, "seq": -1, "step": -1}
            problems.append(cur)
        elif tok[0] in ("n", "m") and len(tok) == 2:
            cur[tok[0]] = int(tok[1])
        elif tok[0] == "seq":
            cur["seq"], cur["step"] = int(tok[1]), int(tok[3])

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("FAIL " + what)


def bench(extra):
    cmd = [args.steepwalk, "qp", "bench", args.file] + extra
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print("$ " + " ".join(cmd) + "\n  " + p.stderr.strip())
    check(p.returncode == 0, "%s: exit status %d" % (extra, p.returncode))
    lines = p.stdout.strip().splitlines()
    check(len(lines) == 1, "%s: %d stdout lines, expected one JSON line" % (extra, len(lines)))
    return json.loads(lines[-1])


def expected_classes(selected, warm):
    counts = {}
    for i, p in enumerate(selected):
        group = "cold"
        if warm:
            prev = selected[i - 1] if i > 0 else None
            cont = prev is not None and p["seq"] >= 0 and prev["seq"] == p["seq"] and p["step"] == prev["step"] + 1
            group = "warm" if cont else "warm-other"
        key = (p["n"], p["m"], group)
        counts[key] = counts.get(key, 0) + 1
    return counts


for extra, filter_n, warm in ((["--reps", "3"], None, False),
                              (["--warm", "--reps", "2", "--filter-n", "9"], 9, True),
                              (["--warm", "--reps", "2", "--solver", "fixed"], None, True),
                              (["--reps", "1", "--no-timing"], None, False)):
    r = bench(extra)
    reps = int(extra[extra.index("--reps") + 1])
    selected = [p for p in problems if filter_n is None or p["n"] == filter_n]
    timed = "--no-timing" not in extra
    check(r["problems"] == len(selected), "%s: problems %s != %d" % (extra, r["problems"], len(selected)))
    check(r["solves"] == reps * len(selected), "%s: solves %s != %d" % (extra, r["solves"], reps * len(selected)))
    check(r["reps"] == reps, "%s: reps" % extra)
    check(r["mode"] == ("warm" if warm else "cold"), "%s: mode %s" % (extra, r["mode"]))
    check(r["failures"] == 0, "%s: %s solves not solved" % (extra, r["failures"]))
    check(r["timed"] is timed, "%s: timed" % extra)
    if timed:
        check(0 < r["median_ns"] <= r["p99_ns"] <= r["max_ns"], "%s: median/p99/max out of order" % extra)
    else:
        check(r["median_ns"] is None and r["p99_ns"] is None, "%s: untimed run reports times" % extra)
    want = expected_classes(selected, warm)
    got = {(c["n"], c["m"], c["group"]): c for c in r["classes"]}
    check(set(got) == set(want), "%s: classes %s, expected %s" % (extra, sorted(got), sorted(want)))
    for key, count in want.items():
        c = got.get(key)
        if c is None:
            continue
        check(c["solves"] == reps * count, "%s: class %s solves %s != %d" % (extra, key, c["solves"], reps * count))
        if timed:
            check(0 < c["median_ns"] <= c["p99_ns"], "%s: class %s median/p99" % (extra, key))
    check(sum(c["solves"] for c in r["classes"]) == r["solves"], "%s: class solves do not add up" % extra)
    check(sum(c["failures"] for c in r["classes"]) == r["failures"], "%s: class failures do not add up" % extra)

print("cli_bench: %d checks failed" % failures)
sys.exit(1 if failures else 0)
