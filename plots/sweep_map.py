#!/usr/bin/env python3
"""Maps of a sweep (`tbeam collect DIR`, `tbeam sweep`): results.csv over two of
its case keys. map_status.png: each point's status; map_error.png: the worst
gated error / tolerance (log colour scale; > 1 fails the gate). Other keys of
the sweep give one panel per combination of their values (at most 12; beyond,
a cell shows the worst point over them).
Usage: sweep_map.py results.csv XKEY YKEY OUTDIR. Only numpy and matplotlib."""
import csv
import itertools
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap, LogNorm  # noqa: E402
from plot_io import save  # noqa: E402

# Worst last: a cell holding several points shows the worst.
STATUS = [
    ("pass", "#2e9e44"), ("ok", "#2e9e44"), ("not_run", "#ffffff"), ("over_budget", "#d9d9d9"),
    ("bad_input", "#9e9e9e"), ("cannot_judge", "#f0a030"), ("numerical_error", "#a0522d"),
    ("timed_out", "#8e44ad"), ("io_error", "#555555"), ("crashed", "#000000"), ("fail", "#d62728"),
]
RANK = {s: i for i, (s, _) in enumerate(STATUS)}
MAX_PANELS = 12


def ordered(values):
    """Distinct values in numeric order when all are numbers, else as first seen."""
    distinct = list(dict.fromkeys(values))
    try:
        return sorted(distinct, key=float)
    except ValueError:
        return distinct


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def panels(rows, x, y):
    others = [k for k in rows[0] if k not in (x, y) and "." in k]
    others = [k for k in others if len({r[k] for r in rows}) > 1]
    combos = list(itertools.product(*[ordered([r[k] for r in rows]) for k in others]))
    if not others or len(combos) > MAX_PANELS:
        return [("all points" if others else "", rows)]
    out = []
    for c in combos:
        sel = [r for r in rows if all(r[k] == v for k, v in zip(others, c))]
        if sel:
            out.append((", ".join(f"{k} = {v}" for k, v in zip(others, c)), sel))
    return out


def grid(rows, x, y, xs, ys, value, worse):
    g = np.full((len(ys), len(xs)), np.nan)
    row_of, col_of = {v: i for i, v in enumerate(ys)}, {v: j for j, v in enumerate(xs)}
    for r in rows:
        i, j = row_of[r[y]], col_of[r[x]]
        v = value(r)
        if not math.isnan(v) and (math.isnan(g[i, j]) or worse(v, g[i, j])):
            g[i, j] = v
    return g


# A map is readable, and cheap to draw, up to this many cells a side with a
# label in each; larger grids are drawn as colours with thinned tick labels
# at a bounded figure size, so that drawing stays bounded at 10 000 points
# (docs/sweeps.md gives the time).
MAX_LABELLED_CELLS = 30
MAX_TICKS = 25
MAX_FIGURE_INCHES = 24.0


def ticks(ax_set, values, **kw):
    step = max(1, math.ceil(len(values) / MAX_TICKS))
    at = range(0, len(values), step)
    ax_set(list(at), [values[k] for k in at], **kw)


def draw(rows, x, y, out, name, value, worse, cmap, norm, label, text):
    xs, ys = ordered([r[x] for r in rows]), ordered([r[y] for r in rows])
    ps = panels(rows, x, y)
    labelled = len(xs) <= MAX_LABELLED_CELLS and len(ys) <= MAX_LABELLED_CELLS
    width = min(MAX_FIGURE_INCHES, 1.2 + 0.9 * min(len(xs), MAX_LABELLED_CELLS) * len(ps) + 1.5)
    height = min(MAX_FIGURE_INCHES, 1.2 + 0.55 * min(len(ys), MAX_LABELLED_CELLS) + 1)
    fig, axes = plt.subplots(1, len(ps), figsize=(width, height), squeeze=False)
    fig.subplots_adjust(left=0.9 / width, right=1 - 1.4 / width, bottom=0.25, top=0.88, wspace=0.25)
    for ax, (title, sel) in zip(axes[0], ps):
        g = grid(sel, x, y, xs, ys, value, worse)
        im = ax.imshow(np.ma.masked_invalid(g), cmap=cmap, norm=norm, origin="lower", aspect="auto")
        for i in range(len(ys) if labelled else 0):
            for j in range(len(xs)):
                if not math.isnan(g[i, j]):
                    ax.text(j, i, text(g[i, j]), ha="center", va="center", fontsize=7)
        ticks(ax.set_xticks, xs, rotation=45, fontsize=8)
        ticks(ax.set_yticks, ys, fontsize=8)
        ax.set_xlabel(x)
        ax.set_ylabel(y)
        ax.set_title(title, fontsize=9)
    if label:
        fig.colorbar(im, cax=fig.add_axes([1 - 1.1 / width, 0.25, 0.2 / width, 0.63]), label=label)
    save(fig, out, name, tight=False)


def main(path, x, y, out):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    cmap = ListedColormap([c for _, c in STATUS])
    draw(rows, x, y, out, "map_status.png", lambda r: RANK.get(r["status"], RANK["crashed"]),
         lambda a, b: a > b, cmap, matplotlib.colors.Normalize(-0.5, len(STATUS) - 0.5), None,
         lambda v: STATUS[int(v)][0].replace("_", "\n"))
    ratio = lambda r: number(r["worst_ratio"]) if r["status"] in ("pass", "fail") else math.nan  # noqa: E731
    draw(rows, x, y, out, "map_error.png", ratio, lambda a, b: a > b, "RdYlGn_r", LogNorm(1e-2, 1e1),
         "worst gated error / tolerance (> 1 fails)", lambda v: f"{v:.2g}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
