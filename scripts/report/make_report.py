#!/usr/bin/python3
"""Makes report.html of one `steepwalk groove` run from its output directory (docs/groove.md).

Reads DIR/summary.json and DIR/controller.csv (100 Hz) and writes DIR/report.html: the paper's figures made from
the run (Focchi et al., Sec. 4.2.2) -- Fig. 6 CoM tracking, Fig. 7 base orientation, Fig. 8 desired vs estimated
GRFs of the LF foot, Fig. 9 all GRFs against their friction-cone bounds for mu 0.5 and 1.0 -- and the headline
numbers with the pass/fail of each criterion. The PNGs are embedded as base64, so the file is self-contained.

Usage: /usr/bin/python3 scripts/report/make_report.py DIR [--quiet]
Needs numpy and matplotlib (Debian python3-matplotlib).
"""
import argparse
import base64
import csv
import html
import io
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LEGS = ["LF", "RF", "LH", "RH"]
PHASES = ["stand", "move_com", "unload", "swing", "load", "safe"]


def read_csv(path):
    """Columns of a CSV file as float arrays, by header name."""
    with open(path, newline="", encoding="utf-8") as f:
        header = next(csv.reader(f))
        data = np.loadtxt(f, delimiter=",", ndmin=2)  # numpy's C parser: a 500 s walk has 50 000 rows
    if data.size == 0:
        data = np.zeros((0, len(header)))
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {data.shape[1]} columns, header has {len(header)}")
    return {name: data[:, i] for i, name in enumerate(header)}


def png_base64(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def shade_phases(ax, t, phase):
    """Light background bands for the swing phases, so the figures read against the gait."""
    if len(t) == 0:
        return
    swinging = phase == 3
    start = None
    for i, s in enumerate(swinging):
        if s and start is None:
            start = t[i]
        if (not s or i == len(t) - 1) and start is not None:
            ax.axvspan(start, t[i], color="0.92", zorder=0)
            start = None


def fig_com(c):
    t = c["t_s"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 6.5), sharex=True)
    for ax, k in zip(axes, "xyz"):
        shade_phases(ax, t, c["phase"])
        ax.plot(t, c[f"com_des_{k}"], "r-", lw=1.2, label="desired")
        ax.plot(t, c[f"com_est_{k}"], "b-", lw=1.0, label="estimated")
        # The controller's odometry frame is not the simulator's world frame (its origin comes from the feet at the
        # start), so the truth is drawn shifted by its offset from the estimate at the first sample.
        true = c[f"com_true_{k}"]
        offset = (c[f"com_est_{k}"][0] - true[0]) if len(t) else 0.0
        ax.plot(t, true + offset, "k--", lw=0.8, label="true (simulator, shifted to the estimate at t = 0)")
        ax.set_ylabel(f"CoM {k} [m]")
        ax.grid(True, lw=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s] (grey: swing phases)")
    fig.suptitle("Fig. 6 - tracking of the centre of mass")
    fig.tight_layout()
    return png_base64(fig)


def fig_orientation(c):
    t = c["t_s"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 6.5), sharex=True)
    for ax, k, name in zip(axes, "rpy", ["roll", "pitch", "yaw"]):
        shade_phases(ax, t, c["phase"])
        ax.plot(t, np.degrees(c[f"rpy_est_{k}"]), "b-", lw=1.0, label="estimated")
        ax.plot(t, np.degrees(c[f"rpy_true_{k}"]), "k--", lw=0.8, label="true (simulator)")
        if k != "y":
            ax.axhline(0.0, color="r", lw=1.0, label="desired (horizontal)")
        else:
            ax.axhline(np.degrees(c["rpy_true_y"][0]) if len(t) else 0.0, color="r", lw=1.0, label="heading at start")
        ax.set_ylabel(f"{name} [deg]")
        ax.grid(True, lw=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s] (grey: swing phases)")
    fig.suptitle("Fig. 7 - tracking of the base orientation")
    fig.tight_layout()
    return png_base64(fig)


def fig_grf_lf(c):
    t = c["t_s"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 6.5), sharex=True)
    for ax, k in zip(axes, "xyz"):
        shade_phases(ax, t, c["phase"])
        ax.plot(t, c[f"grf_des_LF_{k}"], "r-", lw=1.2, label="desired (optimizer)")
        ax.plot(t, c[f"grf_est_LF_{k}"], "b-", lw=1.0, label="estimated from joint torques")
        ax.plot(t, c[f"f_sim_LF_{k}"], "k:", lw=0.8, label="simulated contact force")
        ax.set_ylabel(f"LF force {k} [N]")
        ax.grid(True, lw=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s] (grey: swing phases)")
    fig.suptitle("Fig. 8 - contact forces of the left-front foot (world frame)")
    fig.tight_layout()
    return png_base64(fig)


def fig_cones(c):
    fig, axes = plt.subplots(2, 2, figsize=(9, 7.5))
    for ax, leg in zip(axes.ravel(), LEGS):
        stance = (c[f"contact_sim_{leg}"] > 0.5) & (c[f"stance_{leg}"] > 0.5)
        fn = c[f"fn_sim_{leg}"][stance]
        ft = c[f"ft_sim_{leg}"][stance]
        fnd = c[f"fn_des_{leg}"][stance]
        ftd = c[f"ft_des_{leg}"][stance]
        step = max(1, len(fn) // 20000)  # at most 20 000 points per series: the cloud looks the same, renders faster
        fn, ft, fnd, ftd = fn[::step], ft[::step], fnd[::step], ftd[::step]
        ax.plot(ftd, fnd, ".", ms=2, color="orange", alpha=0.5, label="desired (assumed normal)")
        ax.plot(ft, fn, ".", ms=2, color="b", alpha=0.6, label="simulated (true normal)")
        top = max([1.0] + [float(np.max(a)) for a in (fn, fnd, ft, ftd) if len(a)])
        xs = np.array([0.0, top])
        ax.plot(xs, xs / 1.0, "g-", lw=1.2, label="cone mu = 1.0")
        ax.plot(xs, xs / 0.5, "r-", lw=1.2, label="cone mu = 0.5")
        ax.set_xlim(0.0, top * 1.05)
        ax.set_ylim(0.0, top * 1.05)
        ax.set_xlabel("|f_t| [N]")
        ax.set_ylabel("f_n [N]")
        ax.set_title(leg)
        ax.grid(True, lw=0.3)
    axes[0, 0].legend(loc="lower right", fontsize=7)
    fig.suptitle("Fig. 9 - contact forces against the friction-cone bounds (inside: above the line)")
    fig.tight_layout()
    return png_base64(fig)


def fmt(v, digits=4):
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        if isinstance(v, float) and (math.isnan(v) or math.isinf(v)):
            return "n/a"
        return f"{v:.{digits}g}"
    return html.escape(str(v))


# The judge's criteria and the requirements that define them (spec/requirements.yaml).
CRITERION_REQUIREMENTS = {
    "distance": "SW-HARN-002",
    "no_fall": "SW-HARN-003",
    "stance_slip": "SW-HARN-004",
    "no_link_contact": "SW-HARN-005",
    "no_safe_stop": "SW-HARN-006",
    "ok_fraction": "SW-HARN-006",
    "qp_certified": "SW-HARN-006",
}


def read_tick_instructions(out_dir):
    """Per-tick instruction counts written by `scripts/callgrind-walk --ticks-out <out>/tick_instructions.txt`."""
    path = os.path.join(out_dir, "tick_instructions.txt")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return [int(line) for line in f if line.strip()]


def slowest_tick_text(s, out_dir):
    """Whether the largest sw_step wall time was the controller's work or the machine (SW-HARN-009)."""
    tick = s.get("qp", {}).get("tick_time_us", {})
    k = tick.get("max_tick", -1)
    p50 = tick.get("p50") or 0.0
    mx = tick.get("max") or 0.0
    if k is None or k < 0 or not p50:
        return "n/a"
    wall_ratio = mx / p50
    text = (f"{fmt(mx, 3)} us at tick {k} (t = {fmt(tick.get('max_time_s'), 6)} s), {fmt(wall_ratio, 3)}x the "
            f"median wall time. ")
    counts = read_tick_instructions(out_dir)
    if counts and k < len(counts):
        median = sorted(counts)[len(counts) // 2]
        ratio = counts[k] / median
        largest = max(counts)
        verdict = ("the machine (preemption, page or cache misses): the tick's own work was "
                   if wall_ratio > 2.0 * ratio else "the tick: its work was ")
        text += (f"That tick executed {counts[k]} instructions, {ratio:.2f}x the median tick's {median} (callgrind, "
                 f"tick_instructions.txt; the largest tick of the walk: {largest}, {largest / median:.2f}x): "
                 f"{verdict}{ratio:.2f}x an ordinary tick's.")
    else:
        text += ("Its instruction count tells the tick from the machine: scripts/callgrind-walk --ticks-out "
                 "&lt;out&gt;/tick_instructions.txt with this run's options counts every tick of the same walk (about "
                 "15 minutes), and this report then names the cause. The default walk's largest tick is under 3x "
                 "its median in instructions (SW-GAIT-022, docs/performance.md), so a maximum far above 3x the "
                 "median wall time is the machine.")
    return text


def options_table(o):
    rows = []
    for key, value in o.items():
        if isinstance(value, dict):
            value = ", ".join(f"{k} {json.dumps(v)}" for k, v in value.items())
        elif isinstance(value, str):
            value = value or "(none)"
        rows.append(f"<tr><th>{html.escape(str(key))}</th><td>{html.escape(str(value))}</td></tr>")
    return "<table>" + "".join(rows) + "</table>"


def headline_rows(s, out_dir):
    qp = s.get("qp", {})
    tick = qp.get("tick_time_us", {})
    slip = s.get("slip_per_foot_m", {})
    rows = [
        ("verdict", "PASS" if s.get("pass") else "FAIL"),
        ("end of run", s.get("end_reason", "")),
        ("distance, true (base x)", f"{fmt(s.get('distance_m'))} m of {fmt(s.get('distance_target_m'))} m"),
        ("distance, estimated by the controller", f"{fmt(s.get('distance_est_m'))} m"),
        ("sim time / wall time", f"{fmt(s.get('sim_s'))} s / {fmt(s.get('wall_s'))} s"),
        ("real-time factor", f"{fmt(s.get('realtime_factor'), 3)}x"),
        ("max foot slip during one stance", f"{fmt(s.get('max_stance_slip_m'))} m"),
        ("slip per foot (max over stances)", ", ".join(f"{k} {fmt(v)} m" for k, v in slip.items())),
        ("fell", f"{fmt(s.get('fell'))} {html.escape(s.get('fall_reason', ''))}"),
        ("min cone margin, simulated forces (true cone, mu_sim)", f"{fmt(s.get('min_cone_margin_N'))} N"),
        ("min cone margin, desired forces (controller's cone, mu_ctrl)", f"{fmt(s.get('min_cone_margin_des_N'))} N"),
        ("feedback ratio int|tau_PD|dt / int|tau|dt (paper: 0.18)", fmt(s.get("feedback_ratio"), 3)),
        ("QP status counts", html.escape(json.dumps(qp.get("status_counts", {})))),
        ("QP iterations mean / max", f"{fmt(qp.get('iterations_mean'), 3)} / {fmt(qp.get('iterations_max'))}"),
        ("QP KKT residual max", fmt(qp.get("kkt_max"), 3)),
        ("wrench residual mean / max", f"{fmt(qp.get('wrench_residual_mean'), 3)} / {fmt(qp.get('wrench_residual_max'), 3)}"),
        ("sw_step wall time median / mean / p99 / max", f"{fmt(tick.get('p50'), 3)} / {fmt(tick.get('mean'), 3)} / "
                                                         f"{fmt(tick.get('p99'), 3)} / {fmt(tick.get('max'), 3)} us"),
        ("the slowest sw_step: the tick or the machine?", slowest_tick_text(s, out_dir)),
        ("torque saturation time per joint",
         ", ".join(f"{k} {fmt(v, 3)} s" for k, v in s.get("saturation_s", {}).items() if v) or "none"),
        ("safety events (ticks per fault bit)",
         ", ".join(f"{k} {v}" for k, v in s.get("faults", {}).items() if v) or "none"),
        ("link contact (shin, thigh, trunk)", ", ".join(s.get("link_contact_spheres", [])) or "none"),
    ]
    return rows


def make_report(out_dir, quiet=False):
    summary_path = os.path.join(out_dir, "summary.json")
    with open(summary_path, encoding="utf-8") as f:
        s = json.load(f)
    c = read_csv(os.path.join(out_dir, "controller.csv"))
    figures = [
        ("Fig. 6 - CoM tracking", fig_com(c)),
        ("Fig. 7 - base orientation", fig_orientation(c)),
        ("Fig. 8 - LF desired vs estimated GRFs", fig_grf_lf(c)),
        ("Fig. 9 - GRFs against the friction cones (mu 0.5 and 1.0)", fig_cones(c)),
    ]
    o = s.get("options", {})
    title = (f"steepwalk groove: {html.escape(str(o.get('terrain')))} {fmt(o.get('angle_deg'))} deg, "
             f"variant {html.escape(str(o.get('variant')))} - {'PASS' if s.get('pass') else 'FAIL'}")
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{title}</title>",
        "<style>body{font-family:sans-serif;max-width:1000px;margin:1em auto;padding:0 1em}"
        "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}"
        ".pass{color:#060;font-weight:bold}.fail{color:#b00;font-weight:bold}img{max-width:100%}</style>",
        "</head><body>",
        f"<h1>{title}</h1>",
        "<p>Judged from the simulator's ground truth and the controller's statuses only (requirements SW-HARN-002 ... "
        "006 of spec/requirements.yaml, one per criterion below); the controller was driven through its C ABI "
        "(SW-HARN-001).</p>",
        "<h2>Run options</h2>",
        options_table(o),
        "<h2>Criteria</h2>",
        "<table><tr><th>criterion</th><th>requirement</th><th>value</th><th>required</th><th>result</th>"
        "<th>detail</th></tr>",
    ]
    for crit in s.get("criteria", []):
        ok = crit.get("pass")
        parts.append(
            f"<tr><td>{html.escape(crit.get('name', ''))}</td>"
            f"<td>{CRITERION_REQUIREMENTS.get(crit.get('name', ''), '')}</td><td>{fmt(crit.get('value'))}</td>"
            f"<td>{html.escape(crit.get('relation', ''))} {fmt(crit.get('threshold'))}</td>"
            f"<td class=\"{'pass' if ok else 'fail'}\">{'pass' if ok else 'FAIL'}</td>"
            f"<td>{html.escape(crit.get('detail', ''))}</td></tr>")
    parts.append("</table><h2>Headline numbers</h2><table>")
    for name, value in headline_rows(s, out_dir):
        parts.append(f"<tr><th>{html.escape(name)}</th><td>{value}</td></tr>")
    parts.append("</table>")
    for caption, b64 in figures:
        parts.append(f"<h2>{html.escape(caption)}</h2>")
        parts.append(f'<img alt="{html.escape(caption)}" src="data:image/png;base64,{b64}">')
    parts.append("</body></html>")
    path = os.path.join(out_dir, "report.html")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")
    if not quiet:
        print(f"make_report: wrote {path} ({len(c.get('t_s', []))} samples, {len(figures)} figures)")
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir", help="output directory of `steepwalk groove` (summary.json, controller.csv)")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    try:
        make_report(args.out_dir, args.quiet)
    except (OSError, ValueError, KeyError, StopIteration) as e:
        print(f"make_report: {args.out_dir}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
