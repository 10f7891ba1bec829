#!/usr/bin/env python3
"""Command-line contract of `steepwalk` (stdlib only): bad arguments exit 2 with the usage on stderr and nothing on
stdout; a malformed or missing file exits 1 with FILE:LINE (or the path) on stderr; --help and --version exit 0."""
import argparse
import os
import re
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--steepwalk", required=True)
ap.add_argument("--work-dir", required=True)
ap.add_argument("--good-file", required=True, help="a valid .qp file")
args = ap.parse_args()
os.makedirs(args.work_dir, exist_ok=True)
good = args.good_file

failures = 0


def run(argv):
    p = subprocess.run([args.steepwalk] + argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stdout, p.stderr


def check(cond, what, argv, out):
    global failures
    if not cond:
        failures += 1
        print("FAIL steepwalk %s: %s\n  stdout: %r\n  stderr: %r" % (" ".join(argv), what, out[1][:300], out[2][:600]))


usage_cases = [
    [],
    ["frobnicate"],
    ["qp"],
    ["qp", "frobnicate", good],
    ["qp", "solve"],
    ["qp", "solve", good, good],
    ["qp", "solve", good, "--bogus"],
    ["qp", "solve", good, "--reps", "3"],  # bench-only option
    ["qp", "solve", good, "--solver"],
    ["qp", "solve", good, "--solver", "sparse"],
    ["qp", "bench"],
    ["qp", "bench", good, "--reps"],
    ["qp", "bench", good, "--reps", "0"],
    ["qp", "bench", good, "--reps", "-5"],
    ["qp", "bench", good, "--reps", "ten"],
    ["qp", "bench", good, "--filter-n", "1.5"],
]
for argv in usage_cases:
    out = run(argv)
    check(out[0] == 2, "exit status %d, expected 2" % out[0], argv, out)
    check("usage:" in out[2], "no usage on stderr", argv, out)
    check(out[1] == "", "usage error wrote to stdout", argv, out)

for argv in (["--help"], ["qp", "--help"], ["-h"]):
    out = run(argv)
    check(out[0] == 0 and "usage:" in out[1], "expected exit 0 and usage on stdout", argv, out)
out = run(["--help"])
check("qp" in out[1], "--help does not list the qp command", ["--help"], out)
out = run(["--version"])
check(out[0] == 0 and re.fullmatch(r"steepwalk \d+\.\d+\.\d+\n", out[1]) is not None, "bad --version output",
      ["--version"], out)

# A malformed file: the third line holds a non-number.
bad = os.path.join(args.work_dir, "malformed.qp")
with open(bad, "w") as f:
    f.write("problem broken\nn 2\nm zero\n")
for sub in ("solve", "bench"):
    argv = ["qp", sub, bad]
    out = run(argv)
    check(out[0] == 1, "exit status %d, expected 1" % out[0], argv, out)
    check(bad + ":3: expected a non-negative integer for m, got 'zero'" in out[2], "no FILE:LINE message", argv, out)
    check("usage:" not in out[2], "a file error is not a usage error", argv, out)

missing = os.path.join(args.work_dir, "does-not-exist.qp")
out = run(["qp", "solve", missing])
check(out[0] == 1 and missing in out[2], "missing file: expected exit 1 naming the path", ["qp", "solve", missing], out)

# --filter-n that selects nothing is a data error, not a usage error.
out = run(["qp", "bench", good, "--filter-n", "987654", "--reps", "1"])
check(out[0] == 1 and "n = 987654" in out[2], "empty filter: expected exit 1", ["qp", "bench", good], out)

print("cli_usage: %d checks failed" % failures)
sys.exit(1 if failures else 0)
