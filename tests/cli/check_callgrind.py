#!/usr/bin/env python3
"""The callgrind bracketing of `steepwalk qp bench` counts the sweep and nothing else: scripts/callgrind-qp gives
a count per solve that is independent of R (the parse and set-up, which run once, are outside the bracket), and
that count is a plausible solve (not zero, i.e. collection really was switched on)."""
import argparse
import json
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--script", required=True)
ap.add_argument("--steepwalk", required=True)
ap.add_argument("--file", required=True)
ap.add_argument("--filter-n", default="9")
args = ap.parse_args()


def per_solve(reps):
    cmd = [args.script, "--steepwalk", args.steepwalk, args.file, "--reps", str(reps), "--filter-n", args.filter_n]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print("$ " + " ".join(cmd) + "\n" + p.stdout + p.stderr)
    if p.returncode != 0:
        sys.exit("FAIL callgrind-qp exit status %d" % p.returncode)
    r = json.loads(p.stdout.strip().splitlines()[-1])
    if r["solves"] != reps * r["bench"]["problems"]:
        sys.exit("FAIL solves %d != %d x %d" % (r["solves"], reps, r["bench"]["problems"]))
    return r["instructions_per_solve"]


one, three = per_solve(1), per_solve(3)
ratio = abs(one - three) / three
print("instructions per solve: R=1 %.1f, R=3 %.1f, relative difference %.2e" % (one, three, ratio))
failed = False
if ratio > 0.01:
    print("FAIL the per-solve count depends on R: something outside the sweep is counted")
    failed = True
# Fewer instructions than the 9x9 Cholesky floor of ANCHORS.md (3 859) would mean collection was (partly) off.
if three < 3000:
    print("FAIL %.1f instructions per solve is below any real solve: collection was not on" % three)
    failed = True
sys.exit(1 if failed else 0)
