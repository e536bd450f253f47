"""CSV reading and atomic PNG saving shared by the plot scripts (numpy, matplotlib)."""
import os

import numpy as np


def read_csv(path):
    """A tbeam CSV (one header row) as {column: array}; empty cells become NaN."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    return {h: data[:, i] for i, h in enumerate(header)}


def save(fig, out, name, dpi=110, tight=True):
    """tight_layout (unless the caller placed the axes), write to a temp file, rename into place, close."""
    import matplotlib.pyplot as plt

    if tight:
        fig.tight_layout()
    tmp = os.path.join(out, name + ".tmp.png")
    fig.savefig(tmp, dpi=dpi)
    os.replace(tmp, os.path.join(out, name))
    plt.close(fig)
