"""A train's moving-frame response against its single reference load's
(docs/theory.md, "Load trains"): Re Φ and |Φ| of both over x1, the loads
marked. Reads two `tbeam response` CSVs (the train's and the single load's,
same x1) and writes OUT/NAME.

    /usr/bin/python3 plots/train_response.py TRAIN.csv SINGLE.csv OUT NAME --loads 0,-2.5,...
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_io import read_csv, save  # noqa: E402


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("train")
    p.add_argument("single")
    p.add_argument("out")
    p.add_argument("name")
    p.add_argument("--loads", default="0", help="the loads' offsets [m], comma-separated")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    t, s = read_csv(a.train), read_csv(a.single)
    if len(t["x1"]) != len(s["x1"]) or not np.array_equal(t["x1"], s["x1"]):
        sys.exit("train_response.py: the two CSVs are not on the same x1")
    loads = [float(v) for v in a.loads.split(",")]
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for cols, label, style in ((t, "train", "-"), (s, "single load", "--")):
        phi = cols["Phi_re"] + 1j * cols["Phi_im"]
        ax[0].plot(cols["x1"], 1e3 * phi.real, style, label=label)
        ax[1].plot(cols["x1"], 1e3 * np.abs(phi), style, label=label)
    for axis in ax:
        for o in loads:
            axis.axvline(o, color="0.6", lw=0.8, zorder=0)
        axis.grid(alpha=0.3)
    ax[0].set_ylabel("Re Φ [mm]")
    ax[1].set_ylabel("|Φ| [mm]")
    ax[1].set_xlabel("x1 = x − vt [m] (loads: grey lines)")
    ax[0].legend()
    if a.title:
        ax[0].set_title(a.title, fontsize=10)
    save(fig, a.out, a.name)


if __name__ == "__main__":
    main(sys.argv[1:])
