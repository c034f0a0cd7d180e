#!/usr/bin/python3
"""plots.py RESULTS_DIR: thesis-style plots (figs. 6.2-6.7) of one odori run.

For each joint in summary.json's report.plot_joints, one PNG plots/<joint>.png
with four panels against time: angle, velocity, acceleration and torque.
Original retargeted motion red, optimized reference blue, simulated actual
dotted magenta (the thesis's colours, ch. 6.2); the limits the experiment
imposed as dashed black lines, the model's own limits (when the experiment
turned a limit off) as dashed grey. Matplotlib with the Agg backend, fixed
size and dpi, no timestamp metadata: the same run gives the same bytes.

Inputs (written by odori run): summary.json, reference_raw.csv,
reference.csv, dynamics.csv, replay.csv. Exit status 0 on success, 1 with a
message on stderr naming the file when an input is missing or malformed.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RAW_COLOUR = "red"
OPT_COLOUR = "blue"
ACT_COLOUR = "magenta"
DPI = 100
FIG_SIZE = (8.0, 9.0)  # inches


def read_csv(path):
    """Header names and a float array (rows x columns) of an odori CSV."""
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        raise SystemExit(f"plots.py: cannot read {path}: {e}")
    if data.size and data.shape[1] != len(header):
        raise SystemExit(f"plots.py: {path}: {data.shape[1]} columns, header has {len(header)}")
    return {name: data[:, i] if data.size else np.zeros(0) for i, name in enumerate(header)}


def derivative(values, dt):
    if len(values) < 2:
        return np.zeros_like(values)
    return np.gradient(values, dt)


def limit_lines(ax, lower, upper, imposed):
    style = dict(color="black" if imposed else "0.6", linestyle="--", linewidth=1.0)
    for v in (lower, upper):
        if v is not None and np.isfinite(v):
            ax.axhline(v, **style)


def plot_joint(out_path, joint, summary, raw, ref, dyn, rep):
    cert = summary["certificate"]["joints"].get(joint, {})
    model = summary["model"]["joints"].get(joint, {})
    t_raw = raw["time_s"]
    t_rep = rep["time_s"]
    dt = 1.0 / summary["motion"]["rate_hz"]
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=FIG_SIZE)
    name = summary.get("name", "")
    fig.suptitle(f"{name}: {joint} (verdict {summary.get('verdict', '?')})")

    # angle: buffered range imposed (black), the model's range (grey)
    ax = axes[0]
    ax.plot(t_raw, raw[joint], color=RAW_COLOUR, linewidth=1.0, label="retargeted")
    ax.plot(t_raw, ref[joint], color=OPT_COLOUR, linewidth=1.0, label="optimized")
    if f"{joint}_act" in rep:
        ax.plot(t_rep, rep[f"{joint}_act"], color=ACT_COLOUR, linestyle=":", linewidth=1.5, label="simulated")
    lo, hi = model.get("range_rad", [None, None])
    limit_lines(ax, lo, hi, False)
    angle = cert.get("angle")
    if angle:
        mid = 0.5 * (lo + hi)
        limit_lines(ax, mid - angle["limit"], mid + angle["limit"], True)
    ax.set_ylabel("angle [rad]")
    ax.legend(loc="upper right", fontsize="small")

    # velocity, acceleration, torque: symmetric limits
    panels = [
        ("vel", "velocity", "velocity [rad/s]", model.get("velocity_limit_rad_s")),
        ("acc", "acceleration", "acceleration [rad/s²]", None),
        ("tau", "torque", "torque [N m]", model.get("effort_limit_nm")),
    ]
    for ax, (suffix, kind, label, model_limit) in zip(axes[1:], panels):
        ax.plot(t_raw, dyn[f"{joint}_{suffix}_raw"], color=RAW_COLOUR, linewidth=1.0)
        ax.plot(t_raw, dyn[f"{joint}_{suffix}"], color=OPT_COLOUR, linewidth=1.0)
        if f"{joint}_act" in rep:
            if suffix == "tau":
                actual = rep[f"{joint}_tau"]
            else:
                actual = derivative(rep[f"{joint}_act"], dt)
                if suffix == "acc":
                    actual = derivative(actual, dt)
            ax.plot(t_rep, actual, color=ACT_COLOUR, linestyle=":", linewidth=1.5)
        check = cert.get(kind)
        if check:
            limit_lines(ax, -check["limit"], check["limit"], True)
        elif model_limit:
            limit_lines(ax, -model_limit, model_limit, False)
        ax.set_ylabel(label)
    stop = summary["replay"].get("stop")
    for ax in axes:
        ax.grid(True, linewidth=0.3)
        if stop:
            ax.axvline(stop["time_s"], color="orange", linewidth=1.0)
    axes[-1].set_xlabel("time [s]")
    # fixed margins: tight_layout measured every tick label and took a third
    # of the plot time (0.18 s of 0.5 s per joint)
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.06, top=0.95, hspace=0.12)
    fig.savefig(out_path, dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: plots.py RESULTS_DIR\n")
        return 1
    results = argv[1]
    try:
        with open(os.path.join(results, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        raise SystemExit(f"plots.py: cannot read {os.path.join(results, 'summary.json')}: {e}")
    raw = read_csv(os.path.join(results, "reference_raw.csv"))
    ref = read_csv(os.path.join(results, "reference.csv"))
    dyn = read_csv(os.path.join(results, "dynamics.csv"))
    rep = read_csv(os.path.join(results, "replay.csv"))
    joints = summary.get("report", {}).get("plot_joints", [])
    os.makedirs(os.path.join(results, "plots"), exist_ok=True)
    for joint in joints:
        if joint not in raw:
            raise SystemExit(f"plots.py: joint {joint} (report.plot_joints) is not in reference_raw.csv")
        plot_joint(os.path.join(results, "plots", f"{joint}.png"), joint, summary, raw, ref, dyn, rep)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
