#!/usr/bin/env python3
"""Checks the module dependency graph of docs/architecture.md (SW-BUILD-003) on the targets CMake configured.

Reads <build>/module_graph.txt (written by steepwalk_write_module_graph(): "target|LINK_LIBRARIES|INTERFACE_LINK_LIBRARIES"
per module library) and fails when a module links a steepwalk module it may not, when any core module links CGAL,
FCL, MuJoCo or the simulator, or when a module library exists that these rules do not know (so that a new module
must state its place in the graph).
"""
import argparse
import re
import sys

# Allowed steepwalk dependencies of each module library (direct links). Third-party libraries other than the
# forbidden ones below are not restricted here.
ALLOWED = {
    # the contract idiom and number format: the standard library only; every module may use it
    "steepwalk_base": set(),
    "steepwalk_qp": {"base"},
    "steepwalk_model": {"base"},
    "steepwalk_estimation": {"base", "model"},
    "steepwalk_safety": {"base", "model"},
    "steepwalk_control": {"base", "model", "qp"},
    "steepwalk_gait": {"base", "control", "model", "qp"},
    # the tick composes the modules; the C ABI is marshalling over it
    "steepwalk_tick": {"base", "model", "estimation", "safety", "control", "gait"},
    "steepwalk": {"tick"},
    # the simulator uses the model (and the ABI's plain C types, a header only)
    "steepwalk_sim": {"base", "model"},
    # the groove-walk harness closes the loop: simulator + the controller through its C ABI only
    "steepwalk_harness": {"base", "sim", "model", "steepwalk"},
}
CORE = {"steepwalk_base", "steepwalk_qp", "steepwalk_model", "steepwalk_estimation", "steepwalk_safety",
        "steepwalk_control", "steepwalk_gait", "steepwalk_tick", "steepwalk"}
FORBIDDEN_IN_CORE = re.compile(r"(?i)(cgal|fcl|mujoco|steepwalk(::|_)sim)")
FORBIDDEN_IN_SIM = re.compile(r"(?i)(cgal|fcl|mujoco)")


def module_of(lib):
    m = re.fullmatch(r"(?:steepwalk::|steepwalk_)(\w+)", lib.strip())
    if m:
        return m.group(1)
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("graph")
    args = ap.parse_args()
    errors = []
    seen = 0
    with open(args.graph, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            target, link, iface = (line.split("|") + ["", ""])[:3]
            seen += 1
            libs = [l for l in (link.split(";") + iface.split(";")) if l]
            # generator expressions such as $<LINK_ONLY:x> wrap a name
            libs = [re.sub(r"^\$<LINK_ONLY:(.*)>$", r"\1", l) for l in libs]
            if target not in ALLOWED:
                errors.append(f"{target}: not in the module graph of check_module_graph.py / docs/architecture.md")
                continue
            for lib in libs:
                mod = module_of(lib)
                if mod is not None and mod not in ALLOWED[target] and f"steepwalk_{mod}" != target:
                    errors.append(f"{target} links {lib}, which the module graph does not allow")
                if target in CORE and FORBIDDEN_IN_CORE.search(lib):
                    errors.append(f"{target} (core) links {lib}: CGAL/FCL/MuJoCo belong to verification/, the simulator to sim/")
                if target == "steepwalk_sim" and FORBIDDEN_IN_SIM.search(lib):
                    errors.append(f"{target} links {lib}: CGAL/FCL are for verification/, MuJoCo for cross-check tests only")
            print(f"{target}: {', '.join(libs) or '(nothing)'}")
    if seen == 0:
        errors.append(f"{args.graph}: no module libraries listed")
    for e in errors:
        print("ERROR:", e)
    print(f"{seen} module libraries, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
