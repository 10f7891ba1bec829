#!/usr/bin/env python3
"""Checks the module dependency graph of docs/architecture.md (SW-BUILD-003, SW-BUILD-004) twice:

1. on the targets CMake configured: <build>/module_graph.txt (written by steepwalk_write_module_graph():
   "target|LINK_LIBRARIES|INTERFACE_LINK_LIBRARIES" per module library) — a module links only the modules it may;
2. on the sources: every #include line of every module's headers and sources (include/steepwalk/<module>/,
   src/<module>/, sim/) — a module includes only headers of the modules it may, the C ABI's header
   steepwalk/steepwalk.h only where the ABI's types are allowed (the ABI, the simulator, the harness, the CLI), the
   plain-C fault bits steepwalk/faults.h anywhere, and no core module a CGAL, FCL or MuJoCo header.
It also checks the model's immutability (SW-MODEL-020): no `mutable` member in include/steepwalk/model/.

A module library that these rules do not know is an error, so that a new module must state its place in the graph.
`--self-test` runs the include checker on a small invented tree with known violations and fails if one is missed.
"""
import argparse
import os
import re
import sys
import tempfile

# Allowed steepwalk dependencies of each module library (direct links and includes). Third-party libraries other
# than the forbidden ones below are not restricted here.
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

# Where each module's files live (relative to the source dir), for the include check. "steepwalk" is the C ABI.
MODULE_DIRS = {
    "steepwalk_base": ["include/steepwalk/base", "src/base"],
    "steepwalk_qp": ["include/steepwalk/qp", "src/qp"],
    "steepwalk_model": ["include/steepwalk/model", "src/model"],
    "steepwalk_estimation": ["include/steepwalk/estimation", "src/estimation"],
    "steepwalk_safety": ["include/steepwalk/safety", "src/safety"],
    "steepwalk_control": ["include/steepwalk/control", "src/control"],
    "steepwalk_gait": ["include/steepwalk/gait", "src/gait"],
    "steepwalk_tick": ["include/steepwalk/tick", "src/tick"],
    "steepwalk": ["src/abi"],
    "steepwalk_sim": ["sim/include/steepwalk/sim", "sim/src"],
    "steepwalk_harness": ["sim/harness/include/steepwalk/harness", "sim/harness/src"],
}
# The C ABI's header (its types) is allowed here only; the fault bits' plain-C header everywhere.
ABI_HEADER = "steepwalk/steepwalk.h"
FAULTS_HEADER = "steepwalk/faults.h"
ABI_HEADER_ALLOWED = {"steepwalk", "steepwalk_sim", "steepwalk_harness"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".c")


def module_of(lib):
    m = re.fullmatch(r"(?:steepwalk::|steepwalk_)(\w+)", lib.strip())
    if m:
        return m.group(1)
    return None


def check_links(graph_path, errors):
    seen = 0
    with open(graph_path, encoding="utf-8") as f:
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
        errors.append(f"{graph_path}: no module libraries listed")
    return seen


def included_module(path):
    """The module library an include path belongs to, 'faults', 'abi-header', or None (third party, local)."""
    if path == FAULTS_HEADER:
        return "faults"
    if path == ABI_HEADER:
        return "abi-header"
    m = re.match(r"steepwalk/(\w+)/", path)
    if m:
        return "steepwalk_" + m.group(1)
    return None


def check_includes(source_dir, errors, module_dirs=MODULE_DIRS):
    files = 0
    for module, dirs in module_dirs.items():
        allowed = {f"steepwalk_{m}" if m != "steepwalk" else "steepwalk" for m in ALLOWED[module]} | {module}
        for d in dirs:
            root = os.path.join(source_dir, d)
            for dirpath, _, names in os.walk(root):
                for name in sorted(names):
                    if not name.endswith(SOURCE_SUFFIXES):
                        continue
                    files += 1
                    path = os.path.join(dirpath, name)
                    rel = os.path.relpath(path, source_dir)
                    with open(path, encoding="utf-8", errors="replace") as f:
                        for lineno, line in enumerate(f, 1):
                            m = INCLUDE.match(line)
                            if not m:
                                continue
                            inc = m.group(1)
                            where = f"{rel}:{lineno}: #include <{inc}>"
                            target = included_module(inc)
                            if module in CORE and FORBIDDEN_IN_CORE.search(inc.split("/")[0]):
                                errors.append(f"{where}: a core module includes CGAL/FCL/MuJoCo")
                            if module == "steepwalk_sim" and FORBIDDEN_IN_SIM.search(inc.split("/")[0]):
                                errors.append(f"{where}: the simulator includes CGAL/FCL/MuJoCo")
                            if target is None or target == "faults":
                                continue
                            if target == "abi-header":
                                if module not in ABI_HEADER_ALLOWED:
                                    errors.append(f"{where}: only the ABI, the simulator and the harness use the C ABI's "
                                                  f"header; the fault bits are in {FAULTS_HEADER}")
                                continue
                            if target not in allowed:
                                errors.append(f"{where}: {module} may not include {target} (module graph)")
    # The model is immutable (SW-MODEL-020): no member may change under a const query.
    model_dir = os.path.join(source_dir, "include/steepwalk/model")
    if os.path.isdir(model_dir):
        for name in sorted(os.listdir(model_dir)):
            with open(os.path.join(model_dir, name), encoding="utf-8") as f:
                for lineno, line in enumerate(f, 1):
                    code = line.split("//")[0]
                    if re.search(r"\bmutable\b", code):
                        errors.append(f"include/steepwalk/model/{name}:{lineno}: a mutable member in the immutable model")
    return files


def self_test():
    """The include checker finds every kind of violation in an invented tree, and passes a clean one."""
    with tempfile.TemporaryDirectory() as tmp:
        def write(rel, text):
            os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
            with open(os.path.join(tmp, rel), "w", encoding="utf-8") as f:
                f.write(text)
        dirs = {"steepwalk_safety": ["src/safety"], "steepwalk_control": ["src/control"],
                "steepwalk_model": ["include/steepwalk/model"], "steepwalk_sim": ["sim/src"]}
        write("src/safety/a.cpp", "#include <steepwalk/faults.h>\n#include <steepwalk/model/hyq_model.hpp>\n")
        write("src/control/b.cpp", "#include <Eigen/Core>\n#include \"local.hpp\"\n")
        write("include/steepwalk/model/m.hpp", "// mutable in a comment is fine\n")
        write("sim/src/s.cpp", "#include <steepwalk/steepwalk.h>\n")
        clean = []
        check_includes(tmp, clean, dirs)
        if clean:
            print("self-test: a clean tree was reported:", clean)
            return 1
        write("src/safety/c.cpp", "#include <steepwalk/steepwalk.h>\n")              # the ABI's header in safety
        write("src/control/d.cpp", "#  include \"steepwalk/gait/static_walk.hpp\"\n")  # control -> gait
        write("src/control/e.cpp", "#include <CGAL/Gmpq.h>\n")                        # CGAL in the core
        write("include/steepwalk/model/n.hpp", "struct A { mutable int memo; };\n")  # mutable model state
        found = []
        check_includes(tmp, found, dirs)
        expected = ["c.cpp:1", "d.cpp:1", "e.cpp:1", "n.hpp:1"]
        missed = [e for e in expected if not any(e in f for f in found)]
        for f in found:
            print("self-test found:", f)
        if missed or len(found) != len(expected):
            print("self-test: missed", missed, "or reported extra ones")
            return 1
    print("self-test: 4 of 4 violations found, the clean tree passed")
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("graph", nargs="?")
    ap.add_argument("--source-dir")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    errors = []
    seen = check_links(args.graph, errors)
    files = check_includes(args.source_dir, errors) if args.source_dir else 0
    for e in errors:
        print("ERROR:", e)
    print(f"{seen} module libraries, {files} source files' includes, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
