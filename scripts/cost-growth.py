#!/usr/bin/python3
"""FE cost growth before and after a change, from `tbeam sweep` results.

Usage: scripts/cost-growth.py BEFORE_XI AFTER_XI BEFORE_V AFTER_V OUTDIR

Each argument but the last is a sweep's results.csv: the xi series (one point
per foundation.xi) and the v series (one point per load.v). Writes
OUTDIR/cost.csv (the points, both runs side by side), OUTDIR/cost.png (log-log
FE wall time against 1/xi and against v) and prints a Markdown table with the
exponents fitted by least squares in log-log (over the points that passed).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path, key):
    out = {}
    for r in csv.DictReader(open(path)):
        if r["fe_seconds"]:
            out[float(r[key])] = r
    return out


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def series(before, after, key, to_x):
    b, a = rows(before, key), rows(after, key)
    keys = sorted(set(b) & set(a), key=to_x)
    return [(k, to_x(k), b[k], a[k]) for k in keys]


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    bx, ax, bv, av, out = sys.argv[1:]
    xi = series(bx, ax, "foundation.xi", lambda k: 1.0 / k)
    v = series(bv, av, "load.v", lambda k: k)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    table = []
    with open(out + "/cost.csv", "w") as f:
        f.write("series,value,before_status,before_fe_seconds,before_dofs,before_steps,"
                "before_worst_ratio,after_status,after_fe_seconds,after_dofs,after_steps,"
                "after_worst_ratio\n")
        for name, pts, label, axis in (("xi", xi, "1/xi", axes[0]), ("v", v, "v [m/s]", axes[1])):
            for when, idx in (("before", 2), ("after", 3)):
                xs = [p[1] for p in pts]
                ys = [float(p[idx]["fe_seconds"]) for p in pts]
                ok = [(x, y) for x, y, p in zip(xs, ys, pts) if p[idx]["status"] == "pass"]
                k = slope([x for x, _ in ok], [y for _, y in ok]) if len(ok) > 1 else float("nan")
                axis.loglog(xs, ys, "o-" if when == "after" else "s--",
                            label=f"{when}: slope {k:.2f}")
                table.append((name, when, k))
            axis.set_xlabel(label)
            axis.set_ylabel("FE wall time [s]")
            axis.grid(True, which="both", alpha=0.3)
            axis.legend()
            for p in pts:
                b, a = p[2], p[3]
                f.write(",".join([name, repr(p[0])] + [b["status"], b["fe_seconds"], b["dofs"],
                                  b["steps"], b["worst_ratio"], a["status"], a["fe_seconds"],
                                  a["dofs"], a["steps"], a["worst_ratio"]]) + "\n")
    axes[0].set_title("v = 200 m/s, omega = omega_r")
    axes[1].set_title("xi = 0.1, omega = omega_r")
    fig.tight_layout()
    fig.savefig(out + "/cost.png", dpi=110)
    print("| series | run | fitted exponent (log-log, points that pass) |")
    print("| --- | --- | --- |")
    for name, when, k in table:
        print(f"| FE time vs {'1/xi' if name == 'xi' else 'v'} | {when} | {k:.2f} |")


if __name__ == "__main__":
    main()
