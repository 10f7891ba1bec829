#!/usr/bin/env python3
"""SW-PERF-001: the tick (sw_step, HyQ standing in the 50° groove, bench_abi_tick's dithered frames) takes at most
35 000 instructions, counted by callgrind around the measured loop only (scripts/callgrind-tick). Instruction counts
are exact and repeatable, so this is an assertion on the work, not on time. A count below 20 000 would mean the
collection was (partly) off."""
import argparse
import json
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--script", required=True)
ap.add_argument("--bench", required=True)
ap.add_argument("--ticks", default="2000")
ap.add_argument("--limit", type=int, default=35000)
args = ap.parse_args()

cmd = [args.script, "--bench", args.bench, args.ticks]
p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
print("$ " + " ".join(cmd) + "\n" + p.stdout + p.stderr)
if p.returncode != 0:
    sys.exit(f"FAIL callgrind-tick exit status {p.returncode}")
per_tick = json.loads(p.stdout.strip().splitlines()[-1])["instructions_per_tick"]
print(f"instructions per tick: {per_tick} (limit {args.limit})")
if per_tick < 20000:
    sys.exit(f"FAIL {per_tick} instructions per tick is below any real tick: collection was not on")
if per_tick > args.limit:
    sys.exit(f"FAIL {per_tick} instructions per tick > {args.limit}")
