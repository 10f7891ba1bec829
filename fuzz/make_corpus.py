#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets (fuzz/corpus/<target>/), deterministically.

The seeds are starting points for libFuzzer and the inputs that the replay ctests (tests/fuzz/) feed through the
same invariant checks with g++. Byte layouts: docs/fuzzing.md (and the comments at the top of fuzz_qp.cpp and
fuzz_abi.cpp). Usage: fuzz/make_corpus.py [output-dir]   (default: fuzz/corpus next to this script)
"""
import os
import random
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def write(directory, name, data):
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, name), "wb") as f:
        f.write(bytes(data))


# ---- fuzz_qp ---------------------------------------------------------------------------------------------------
# Header: n-1, m, structure (bits 0-2 H mode, 8 GRF, 16 around x0, 32 bad entries, 64 bad bounds, 128 variable
# bounds), solver (bits 0-1 kind, 2-3 tolerance, 4-5 max_iterations, 64 no fast path, 128 perturbed warm solve),
# H scale exponent + 4, scale exponent + 4; then entries. Entry bytes: a selector (< 150: moderate value from the
# next two bytes) and its payload.
def moderate(rng, count):
    """count entries, each selector < 150 followed by two value bytes."""
    out = []
    for _ in range(count):
        out += [rng.randrange(150), rng.randrange(256), rng.randrange(256)]
    return out


def qp_seeds(directory):
    rng = random.Random(20261214)
    seeds = {
        # small strictly convex box-and-row QP around a feasible point
        "pd_box_n3_m2": [2, 2, 0 | 16 | 128, 0, 4, 4],
        # the GRF structure on the fast path (Solver<12, 20>), then the same on the dynamic solver
        "grf_fastpath": [11, 20, 8, 1 | 128, 4, 4],
        "grf_dynamic": [11, 20, 8, 0, 4, 4],
        # GRF sizes on Solver<9, 15>: must be rejected as too large
        "grf_too_big_for_9x15": [11, 20, 8, 2, 4, 4],
        # low-rank PSD H (semidefinite path), rows without a point: often infeasible
        "psd_lowrank_n6_m8": [5, 8, 1 | 128, 0, 4, 4],
        # LP (H = 0 diagonal mode) with bounds around x0
        "lp_diag_n5_m5": [4, 5, 3 | 16 | 128, 0, 4, 4],
        # arbitrary symmetric H: non-convex
        "indefinite_n4_m3": [3, 3, 2, 0, 4, 4],
        # ill-conditioned diagonal, tolerance 1e-12
        "illcond_n8_m6": [7, 6, 6 | 16, 2 << 2, 4, 4],
        # asymmetric perturbation of a PD H
        "asym_n5_m4": [4, 4, 4 | 16, 0, 4, 4],
        # borderline convexity (negative rank-one dip)
        "dip_n6_m4": [5, 4, 5 | 16, 0, 4, 4],
        # NaN/inf/huge entries and NaN / crossed bounds allowed
        "bad_entries_n4_m4": [3, 4, 0 | 32 | 64 | 128, 0, 4, 4],
        # iteration limit 3 on Solver<12,20> with full sizes
        "maxiter_n12_m20": [11, 20, 0 | 16 | 128, 1 | (2 << 4), 4, 4],
        # 9 x 15 on Solver<9, 15>, strictly convex around x0, perturbed warm re-solve
        "fixed9x15": [8, 15, 0 | 16 | 128, 2 | 128, 4, 4],
        # no constraints at all
        "unconstrained_n7": [6, 0, 0, 0, 4, 4],
        # independent entries (asymmetric H almost surely)
        "raw_entries_n3_m2": [2, 2, 7, 0, 4, 4],
        # large scales (1e4) and small ones (1e-4)
        "scaled_big": [5, 6, 0 | 16 | 128, 0, 8, 8],
        "scaled_small": [5, 6, 0 | 16 | 128, 0, 0, 0],
    }
    for name, header in sorted(seeds.items()):
        write(directory, name, header + moderate(rng, 700))
    # entry streams with the whole selector range (zeros, integers, wide magnitudes, specials when allowed)
    for k in range(4):
        header = [rng.randrange(12), rng.randrange(21), rng.randrange(256), rng.randrange(256), 4, 4]
        write(directory, f"mixed_{k}", header + [rng.randrange(256) for _ in range(1500)])


# ---- fuzz_abi --------------------------------------------------------------------------------------------------
# First byte: creation flags (1: also try a missing config file, 2: no error buffer, 4: start at t = 1000 s).
# Then operations (opcode % 14) with their argument bytes:
OP_TERRAIN, OP_WALK, OP_BURST, OP_MUTATE, OP_TIME, OP_ESTOP, OP_CLEAR, OP_TELEMETRY, OP_TELEMETRY_EXT, \
    OP_COUNTERS, OP_NULL_STEP, OP_NAMES, OP_RESTORE, OP_TILT = range(14)


def u16(v):
    return list(struct.pack("<H", v))


def terrain(mode, mu_sel=0, mu_arg=0x8000, args=(), pointers=0):
    """mode 0 flat, 1 tilted (roll, pitch as u16), 2 per-leg, 3 zero, 4 non-unit, 5 NaN, 6 same as 0, 7 NULL.
    mu_sel < 200: mu = 0.1 + 1.4 * mu_arg / 65535; otherwise mu_arg (one byte) picks a special value."""
    mu = [mu_sel] + (u16(mu_arg) if mu_sel < 200 else [mu_arg])
    return [OP_TERRAIN, mode] + mu + list(args) + [pointers]


def burst(n):
    return [OP_BURST, n - 1]


LONG_BURST = [OP_BURST, 0xFF]  # 520 ticks: past the safety monitor's recover_ticks (500)


def counters():
    return [OP_COUNTERS, 5]


def abi_seeds(directory):
    flat = terrain(0)
    seeds = {
        "stand_flat": [0] + flat + burst(64) * 8 + counters() + [OP_TELEMETRY, 3, OP_TELEMETRY_EXT, 3] + counters(),
        "not_ready_first": [1] + burst(10) + [OP_WALK, 0, 0x40, 0x00, 0] + flat + burst(20) + counters(),
        "groove_tilted": [0] + terrain(1, 0, 0x9000, u16(0xC000) + u16(0x8000)) + burst(64) * 4 +
        [OP_TILT] + u16(0x9000) + u16(0x7000) + [20] + [OP_TELEMETRY, 2] + counters(),
        "estop_clear": [0] + flat + burst(16) + [OP_ESTOP, 0] + burst(16) + [OP_CLEAR, 0] + burst(32) + counters(),
        "sensor_nan_then_restore": [0] + flat + burst(8) + [OP_MUTATE, 1, 0, 5, 0, 0, 0, 0] +
        [OP_MUTATE, 0, 1, 38, 0, 4] + [OP_RESTORE] + burst(40) + [OP_CLEAR, 0] + burst(20) + LONG_BURST + counters(),
        "time_faults": [4] + flat + burst(8) + [OP_TIME, 0, 3, OP_TIME, 1, OP_TIME, 2] + u16(2000) +
        [OP_TIME, 3, 1, OP_TIME, 4] + burst(30) + LONG_BURST + counters(),
        "bad_terrains": [0] + terrain(3, 0, 0x8000, [1]) + terrain(5, 0, 0x8000, [2, 1, 1]) + terrain(7) +
        terrain(0, 220, 0) + terrain(0, 220, 2) + terrain(4, 0, 0x8000, [2] + u16(0xFFFF) + [0]) + terrain(0, 0, 0, [], 15) +
        burst(5) + flat + burst(5) + counters(),
        "walk_and_names": [0] + flat + [OP_WALK, 0] + u16(0x8000) + [0] + [OP_WALK, 3, 0, OP_WALK, 4, 1, 0] +
        [OP_WALK, 2] + u16(5) + [0] + burst(64) + [OP_NAMES, 0xFE, 1, 31, OP_NAMES, 2, 0, 0, 8] + counters(),
        "null_pointers": [3] + [OP_NULL_STEP, 0, OP_NULL_STEP, 1, OP_NULL_STEP, 2, OP_NULL_STEP, 3] + flat +
        [OP_NULL_STEP, 0, OP_NULL_STEP, 1, OP_NULL_STEP, 2, OP_NULL_STEP, 3, OP_TELEMETRY, 0, OP_TELEMETRY, 1,
         OP_TELEMETRY_EXT, 0, OP_TELEMETRY_EXT, 1, OP_COUNTERS, 0, OP_COUNTERS, 1, OP_ESTOP, 15, OP_CLEAR, 15,
         OP_WALK, 0, 0, 0, 15] + counters(),
        "attitude_fault": [0] + flat + burst(10) + [OP_TILT] + u16(0xFFFF) + u16(0xFFFF) + [31] + [OP_RESTORE] +
        burst(20) + [OP_CLEAR, 0] + burst(20) + LONG_BURST + [OP_CLEAR, 0] + burst(20) + counters(),
        "torque_spikes": [0] + flat + burst(5) + [OP_MUTATE, 2, 1, 26, 3, 27, 4, 28, 9] + u16(0xFFFF) + [15] +
        [OP_RESTORE] + burst(30) + counters(),
    }
    for name, data in sorted(seeds.items()):
        write(directory, name, data)
    rng = random.Random(20261214)
    for k in range(3):
        write(directory, f"random_ops_{k}", [0] + flat + [rng.randrange(256) for _ in range(400)])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "corpus")
    qp_seeds(os.path.join(out, "fuzz_qp"))
    abi_seeds(os.path.join(out, "fuzz_abi"))


if __name__ == "__main__":
    main()
