#!/usr/bin/env python3
"""`steepwalk sim` (SW-SIM-050): the stiff-PD stand printed as one JSON object with the documented keys; it holds in
the 50° groove with mu = 1 (foot slip < 1 mm) and slides on a single 50° plane with mu = 1 (slip > 5 cm: no static
contact forces within 45° of a normal 50° from vertical can carry the weight); bad options exit 2."""
import argparse
import json
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--steepwalk", required=True)
ap.add_argument("--seconds", default="2")
args = ap.parse_args()
failures = 0
KEYS = ("max_foot_slip_m", "base_drop_m", "sim_time_s", "wall_s", "steps_per_s")


def stand(terrain, extra=()):
    argv = [args.steepwalk, "sim", "--terrain", terrain, "--angle-deg", "50", "--mu-sim", "1.0", "--pd-stand",
            args.seconds, "--json", "--seed", "3", *extra]
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        print("FAIL", " ".join(argv), "exit", p.returncode, p.stderr[-500:])
        return None
    lines = [l for l in p.stdout.splitlines() if l.strip()]
    if len(lines) != 1:
        print("FAIL", " ".join(argv), "expected one JSON line, got", lines)
        return None
    r = json.loads(lines[0])
    print(terrain, r)
    return r


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("FAIL", what)


for terrain in ("groove", "slope"):
    r = stand(terrain)
    if r is None:
        failures += 1
        continue
    for k in KEYS:
        check(k in r, f"{terrain}: key {k} missing")
    check(abs(r.get("sim_time_s", 0) - float(args.seconds)) < 1e-6, f"{terrain}: sim_time_s != {args.seconds}")
    check(r.get("steps_per_s", 0) > 0, f"{terrain}: steps_per_s must be positive")
    if terrain == "groove":
        check(r.get("max_foot_slip_m", 1) < 1e-3, f"groove: max_foot_slip_m {r.get('max_foot_slip_m')} >= 1 mm")
    else:
        check(r.get("max_foot_slip_m", 0) > 0.05, f"slope: max_foot_slip_m {r.get('max_foot_slip_m')} <= 5 cm (must slide)")

for bad in (["sim"], ["sim", "--terrain", "ice", "--pd-stand", "1"], ["sim", "--terrain", "flat"],
            ["sim", "--terrain", "flat", "--pd-stand", "abc"], ["sim", "--terrain", "flat", "--pd-stand", "1", "--bogus"]):
    p = subprocess.run([args.steepwalk] + bad, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(p.returncode == 2 and "usage: steepwalk sim" in p.stderr and p.stdout == "",
          f"steepwalk {' '.join(bad)}: expected exit 2 with usage, got {p.returncode} {p.stderr[:200]!r}")

print(f"{failures} failures")
sys.exit(1 if failures else 0)
