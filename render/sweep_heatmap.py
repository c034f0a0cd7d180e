#!/usr/bin/python3
"""sweep_heatmap.py SWEEP_CSV OUT_PNG [AXIS_KEY ...]: verdict and RMS over a sweep's grid.

One panel per experiment. Columns are the values of the last grid axis, rows
the combinations of the others (one row when the grid has a single axis).
A cell's colour is its RMS error [rad] on one scale for the whole figure;
its text is the verdict and the RMS, and its border green for pass, red for
fail. Cells that did not reach a verdict (error, pending, stale) are grey
with their status. Matplotlib with the Agg backend, fixed dpi, no timestamp
metadata: the same sweep.csv gives the same bytes.

Exit status 0 on success, 1 with a message on stderr naming the file when
the CSV is missing or lacks a column.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import colors  # noqa: E402

DPI = 100
VERDICT_EDGE = {"pass": "#1a9641", "fail": "#d7191c"}


def read_rows(path, axes):
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise SystemExit(f"sweep_heatmap.py: cannot read {path}: {e}")
    for column in ["experiment", "status", "rms_error_rad"] + axes:
        if rows and column not in rows[0]:
            raise SystemExit(f"sweep_heatmap.py: {path}: no column {column}")
    return rows


def ordered(values):
    """Distinct values in first-seen order (the sweep file's order)."""
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def main(argv):
    if len(argv) < 3:
        raise SystemExit("usage: sweep_heatmap.py SWEEP_CSV OUT_PNG [AXIS_KEY ...]")
    csv_path, out_path, axes = argv[1], argv[2], argv[3:]
    rows = read_rows(csv_path, axes)
    experiments = ordered(r["experiment"] for r in rows)
    col_axis = axes[-1] if axes else None
    row_axes = axes[:-1]
    columns = ordered(r[col_axis] for r in rows) if col_axis else [""]
    row_keys = ordered(tuple(r[a] for a in row_axes) for r in rows)

    rms = [float(r["rms_error_rad"]) for r in rows if r["rms_error_rad"] and r["status"] in ("pass", "fail")]
    norm = colors.Normalize(vmin=min(rms) if rms else 0.0, vmax=max(rms) if rms else 1.0)
    if norm.vmin == norm.vmax:
        norm = colors.Normalize(vmin=norm.vmin * 0.9, vmax=norm.vmax * 1.1 + 1e-9)
    cmap = plt.get_cmap("viridis")

    width = 1.6 + 1.3 * len(columns)
    height = 1.2 + (0.55 * len(row_keys) + 0.9) * len(experiments)
    fig, panels = plt.subplots(len(experiments), 1, figsize=(width, height), squeeze=False, layout="constrained")
    for panel, experiment in zip(panels[:, 0], experiments):
        for i, key in enumerate(row_keys):
            for j, column in enumerate(columns):
                cell = [r for r in rows if r["experiment"] == experiment and tuple(r[a] for a in row_axes) == key
                        and (not col_axis or r[col_axis] == column)]
                if not cell:
                    continue
                r = cell[0]
                has_rms = r["status"] in ("pass", "fail") and r["rms_error_rad"]
                face = cmap(norm(float(r["rms_error_rad"]))) if has_rms else "#bdbdbd"
                edge = VERDICT_EDGE.get(r["status"], "#636363")
                panel.add_patch(plt.Rectangle((j + 0.04, i + 0.04), 0.92, 0.92, facecolor=face, edgecolor=edge, linewidth=3))
                text = f"{r['status']}\n{float(r['rms_error_rad']):.4f}" if has_rms else r["status"]
                shade = norm(float(r["rms_error_rad"])) if has_rms else 1.0
                panel.text(j + 0.5, i + 0.5, text, ha="center", va="center", fontsize=8,
                           color="white" if shade < 0.6 else "black")
        panel.set_xlim(0, len(columns))
        panel.set_ylim(len(row_keys), 0)
        panel.set_xticks([j + 0.5 for j in range(len(columns))])
        panel.set_xticklabels(columns, fontsize=8)
        panel.set_yticks([i + 0.5 for i in range(len(row_keys))])
        panel.set_yticklabels([", ".join(k) if k else "" for k in row_keys], fontsize=8)
        if col_axis:
            panel.set_xlabel(col_axis, fontsize=8)
        if row_axes:
            panel.set_ylabel(", ".join(row_axes), fontsize=8)
        panel.set_title(experiment, fontsize=9)
    mappable = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(mappable, ax=panels[:, 0].tolist(), label="RMS error [rad]", shrink=0.8)
    fig.savefig(out_path, dpi=DPI, metadata={"Software": None})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
