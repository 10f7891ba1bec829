#!/usr/bin/env python3
"""Checks `steepwalk groove` (src/cli/groove_command.cpp, sim/harness, scripts/report/make_report.py).

  usage   --help lists every option; bad options/values exit 2; a run that fails its criteria exits 1
  schema  a short stand writes summary.json with the documented keys and types, and sim.csv / controller.csv with
          their headers at 100 Hz
  report  a short stand with the report: report.html is self-contained (no external references) and embeds the
          four figures as PNG data URIs
  script  scripts/run-groove, statically (running it would build build/release): bash syntax, the steps it must
          take (install-deps, the release preset, only the CLI target, the groove command with "$@") and that its
          exit status is the command's
Stdlib only; runs the built program itself.
"""
import argparse
import base64
import csv
import json
import os
import re
import shutil
import subprocess
import sys

OPTIONS = ["--angle", "--mu-sim", "--mu-ctrl", "--torque-limits", "--noise", "--seed", "--distance", "--terrain",
           "--variant", "--normal-error", "--max-time", "--out", "--no-report", "--quiet"]
LEGS = ["LF", "RF", "LH", "RH"]

# key -> type (or tuple of types); None values are allowed for numbers that may be non-finite.
SUMMARY_KEYS = {
    "pass": bool, "end_reason": str, "distance_m": (int, float), "distance_est_m": (int, float),
    "max_stance_slip_m": (int, float), "slip_per_foot_m": dict, "fell": bool, "min_cone_margin_N": (int, float),
    "min_cone_margin_des_N": (int, float), "feedback_ratio": (int, float), "realtime_factor": (int, float),
    "wall_s": (int, float), "sim_s": (int, float), "qp": dict, "saturation_s": dict, "faults": dict,
    "options": dict, "criteria": list, "statuses": dict, "stances": list, "link_contact": bool, "safe_stop": bool,
    "ok_fraction": (int, float),
}
CRITERIA = ["distance", "no_fall", "stance_slip", "no_link_contact", "no_safe_stop", "ok_fraction", "qp_certified"]
QP_KEYS = ["samples", "uncertified", "status_counts", "iterations_mean", "iterations_max", "kkt_max",
           "wrench_residual_mean", "wrench_residual_max", "tick_time_us"]
OPTION_KEYS = ["terrain", "angle_deg", "mu_sim", "mu_ctrl", "torque_limits", "sensor_noise", "seed", "distance_m",
               "max_time_s", "variant", "normal_error_deg", "truth", "log_rate_hz"]


def controller_header():
    h = ("t_s,status,phase,swing_leg,faults,qp_status,qp_iterations,qp_kkt,wrench_residual,distance_est_m,"
         "com_des_x,com_des_y,com_des_z,com_est_x,com_est_y,com_est_z,com_true_x,com_true_y,com_true_z,"
         "base_est_x,base_est_y,base_est_z,base_true_x,base_true_y,base_true_z,"
         "rpy_est_r,rpy_est_p,rpy_est_y,rpy_true_r,rpy_true_p,rpy_true_y").split(",")
    for leg in LEGS:
        for what in ("grf_des_", "grf_est_", "f_sim_"):
            h += [f"{what}{leg}_{a}" for a in "xyz"]
        h += [f"{w}{leg}" for w in ("fn_sim_", "ft_sim_", "fn_des_", "ft_des_", "stance_", "contact_est_",
                                    "contact_sim_", "f_max_", "slip_")]
    h += [f"tau_pd_{i}" for i in range(12)] + [f"tau_{i}" for i in range(12)]
    return h


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    print(p.stdout[-3000:], end="")
    print(p.stderr[-3000:], end="", file=sys.stderr)
    return p


class Checker:
    def __init__(self):
        self.errors = []

    def check(self, cond, what):
        print(("ok   " if cond else "FAIL ") + what)
        if not cond:
            self.errors.append(what)


def check_usage(exe, work, c):
    p = run([exe, "groove", "--help"])
    c.check(p.returncode == 0, "--help exits 0")
    for opt in OPTIONS:
        c.check(opt in p.stdout, f"--help lists {opt}")
    for bad in (["--bogus"], ["--angle"], ["--angle", "abc"], ["--torque-limits", "maybe"], ["--noise", "yes"],
                ["--variant", "fast"], ["--terrain", "moon"], ["--distance", "-1"], ["--angle", "80"]):
        p = run([exe, "groove", "--quiet", "--no-report", "--out", os.path.join(work, "bad"), *bad])
        c.check(p.returncode == 2, f"{' '.join(bad)} exits 2 (got {p.returncode})")
        c.check("usage: steepwalk groove" in p.stderr, f"{' '.join(bad)} prints the usage on stderr")
    # A walk that cannot be completed in 1 s of sim time fails its distance criterion: exit 1.
    out = os.path.join(work, "fail")
    p = run([exe, "groove", "--terrain", "flat", "--distance", "0.3", "--max-time", "1", "--no-report", "--out", out])
    c.check(p.returncode == 1, f"an unfinished walk exits 1 (got {p.returncode})")
    c.check("FAIL" in p.stdout, "the failure is printed")
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    c.check(s["pass"] is False, "its summary says pass = false")
    # Progress: not a tty here, so one line per 10 % on stderr.
    c.check(re.search(r"groove: +\d+%", p.stderr) is not None, "progress lines on stderr when it is not a tty")


def stand(exe, out, seconds, report):
    cmd = [exe, "groove", "--distance", "0", "--max-time", str(seconds), "--out", out, "--seed", "7"]
    if not report:
        cmd.append("--no-report")
    return run(cmd)


def check_schema(exe, work, c):
    out = os.path.join(work, "schema")
    seconds = 2.0
    p = stand(exe, out, seconds, report=False)
    c.check(p.returncode == 0, f"the 2 s groove stand passes (exit {p.returncode})")
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    for key, typ in SUMMARY_KEYS.items():
        c.check(key in s, f"summary.json has {key}")
        if key in s and s[key] is not None:
            v = s[key]
            c.check(isinstance(v, typ) and (typ is bool or not isinstance(v, bool)), f"summary.json {key} is {typ}")
    c.check(sorted(s["slip_per_foot_m"]) == sorted(LEGS), "slip_per_foot_m has the four feet")
    c.check([x["name"] for x in s["criteria"]] == CRITERIA, "criteria are the seven of the acceptance judge (SW-HARN-002 ... 006)")
    for x in s["criteria"]:
        c.check(set(x) >= {"name", "value", "relation", "threshold", "pass", "detail"}, f"criterion {x['name']} complete")
    c.check(s["pass"] == all(x["pass"] for x in s["criteria"]), "pass is the conjunction of the criteria")
    for k in QP_KEYS:
        c.check(k in s["qp"], f"qp.{k}")
    c.check(len(s["saturation_s"]) == 12, "saturation_s has 12 joints")
    c.check(len(s["faults"]) == 20, "faults has the 20 fault bits")
    for k in OPTION_KEYS:
        c.check(k in s["options"], f"options.{k}")
    c.check(abs(s["sim_s"] - seconds) < 1e-6, "sim_s is the run's length")
    c.check(s["statuses"]["ticks"] >= seconds * 1000 - 1, "every tick is counted")

    expected = controller_header()
    with open(os.path.join(out, "controller.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    c.check(rows[0] == expected, "controller.csv header as documented")
    n = len(rows) - 1
    c.check(abs(n - seconds * 100) <= 2, f"controller.csv at 100 Hz ({n} rows for {seconds} s)")
    c.check(all(len(r) == len(expected) for r in rows[1:]), "every controller.csv row is complete")
    t = [float(r[0]) for r in rows[1:]]
    c.check(all(abs((b - a) - 0.01) < 1e-6 for a, b in zip(t, t[1:])), "controller.csv rows 10 ms apart")
    with open(os.path.join(out, "sim.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    for col in ["t_s", "p_x", "p_z", "quat_w", "q_0", "tau_cmd_11", "tau_applied_0", "f_LF_z", "slip_RH"]:
        c.check(col in header, f"sim.csv has {col}")
    c.check(abs((len(rows) - 1) - seconds * 100) <= 2, "sim.csv at 100 Hz")


def check_report(exe, work, c, python):
    out = os.path.join(work, "report")
    p = stand(exe, out, 2.0, report=True)
    c.check(p.returncode == 0, f"stand with report exits 0 (got {p.returncode})")
    path = os.path.join(out, "report.html")
    c.check(os.path.exists(path), "report.html written by the CLI")
    # The script alone, too.
    os.remove(path)
    q = run([python, os.path.join(os.environ.get("STEEPWALK_SOURCE_DIR", "."), "scripts/report/make_report.py"), out])
    c.check(q.returncode == 0, "make_report.py exits 0")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    imgs = re.findall(r'<img [^>]*src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    c.check(text.count('src="data:image/png;base64') == 4, "four embedded PNG figures")
    for i, b in enumerate(imgs):
        c.check(base64.b64decode(b)[:8] == b"\x89PNG\r\n\x1a\n", f"figure {i + 1} is a PNG")
    c.check(re.search(r'(src|href)="(?!data:)', text) is None, "no external src/href (self-contained)")
    c.check("<link" not in text and "<script" not in text, "no stylesheets or scripts to fetch")
    for fig in ("Fig. 6", "Fig. 7", "Fig. 8", "Fig. 9"):
        c.check(fig in text, f"{fig} present")
    for name in ("distance", "stance_slip", "no_fall", "feedback ratio", "real-time factor", "min cone margin"):
        c.check(name in text, f"table shows {name}")
    # The header names the requirements of the criteria and shows the options as a table, not one raw JSON line.
    for rid in ("SW-HARN-002", "SW-HARN-003", "SW-HARN-004", "SW-HARN-005", "SW-HARN-006"):
        c.check(f"<td>{rid}</td>" in text, f"criteria table names {rid}")
    c.check("<h2>Run options</h2>" in text and "<tr><th>terrain</th><td>" in text, "options table")
    c.check("Options: {" not in text, "no raw JSON options line")
    # The slowest sw_step: its tick, and how to tell the tick from the machine.
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        tick = json.load(f)["qp"]["tick_time_us"]
    c.check(isinstance(tick.get("max_tick"), int) and 0 <= tick["max_tick"] < tick["samples"],
            f"summary names the slowest tick (max_tick {tick.get('max_tick')} of {tick.get('samples')})")
    c.check(f"at tick {tick['max_tick']} " in text and "callgrind-walk --ticks-out" in text,
            "report names the slowest tick and the command that counts it")
    # With per-tick instruction counts beside the run, the report names the cause from that tick's count.
    counts = [1000] * tick["samples"]
    counts[tick["max_tick"]] = 1500
    with open(os.path.join(out, "tick_instructions.txt"), "w", encoding="utf-8") as f:
        f.write("\n".join(str(v) for v in counts) + "\n")
    q = run([python, os.path.join(os.environ.get("STEEPWALK_SOURCE_DIR", "."), "scripts/report/make_report.py"), out])
    with open(path, encoding="utf-8") as f:
        text = f.read()
    c.check(q.returncode == 0 and "That tick executed 1500 instructions, 1.50x the median tick's 1000" in text,
            "report reads the slowest tick's instruction count")
    expected = "the machine" if tick["max"] / tick["p50"] > 3.0 else "the tick:"
    c.check(expected in text, f"report's verdict is {expected!r} (max/median wall {tick['max'] / tick['p50']:.2f})")
    # A broken output directory is reported, not a traceback.
    q = run([python, os.path.join(os.environ.get("STEEPWALK_SOURCE_DIR", "."), "scripts/report/make_report.py"),
             os.path.join(work, "does-not-exist")])
    c.check(q.returncode == 1 and "Traceback" not in q.stderr, "a missing directory exits 1 with a message")


def check_script(source_dir, c):
    path = os.path.join(source_dir, "scripts", "run-groove")
    c.check(os.access(path, os.X_OK), "scripts/run-groove is executable")
    p = run(["bash", "-n", path])
    c.check(p.returncode == 0, "bash -n accepts it")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = [l.strip() for l in text.splitlines() if l.strip() and not l.strip().startswith("#")]
    body = "\n".join(lines)
    c.check("set -euo pipefail" in body, "strict mode")
    c.check(re.search(r"^scripts/install-deps$", body, re.M) is not None, "installs missing packages first")
    c.check("cmake --preset release" in body, "configures the release preset")
    c.check(re.search(r"cmake --build --preset release --target steepwalk_cli", body) is not None,
            "builds only the CLI target")
    c.check('build/release/src/cli/steepwalk groove "$@"' in body, "runs steepwalk groove with the arguments")
    c.check("report.html" in body, "prints where the report is")
    c.check(re.search(r'^exit "\$rc"$', body, re.M) is not None and "rc=$?" in body,
            "exits with the command's status")
    order = [body.find(x) for x in ("scripts/install-deps", "cmake --preset release", "cmake --build",
                                    'steepwalk groove "$@"')]
    c.check(all(a < b for a, b in zip(order, order[1:])) and min(order) >= 0, "in that order")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["usage", "schema", "report", "script"])
    ap.add_argument("--steepwalk", default="")
    ap.add_argument("--source-dir", default=os.environ.get("STEEPWALK_SOURCE_DIR", "."))
    ap.add_argument("--work-dir", required=True)
    ap.add_argument("--python", default=sys.executable)
    args = ap.parse_args()
    work = os.path.join(args.work_dir, args.mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    c = Checker()
    if args.mode == "usage":
        check_usage(args.steepwalk, work, c)
    elif args.mode == "script":
        check_script(args.source_dir, c)
    elif args.mode == "schema":
        check_schema(args.steepwalk, work, c)
    else:
        check_report(args.steepwalk, work, c, args.python)
    print(f"{len(c.errors)} failures")
    return 1 if c.errors else 0


if __name__ == "__main__":
    sys.exit(main())
