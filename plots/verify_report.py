#!/usr/bin/env python3
"""Plots for `tbeam verify --out DIR` (reads fe.csv, corrected.csv, paper.csv) and
`tbeam converge --out DIR` (reads convergence.csv, with --convergence).
Only numpy and matplotlib (Debian: python3-numpy, python3-matplotlib)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_io import read_csv, save  # noqa: E402

Q = [("Phi", "deflection Φ [m]"), ("Psi", "rotation Ψ [-]"), ("M", "bending moment M [N m]"), ("V", "shear force V [N]")]
SYMBOL = {"Phi": "|Φ| [m]", "Psi": "|Ψ| [-]", "M": "|M| [N m]", "V": "|V| [N]"}




def z(d, q):
    return d[f"{q}_re"] + 1j * d[f"{q}_im"]


def verify(out):
    fe, c, p = (read_csv(os.path.join(out, n)) for n in ("fe.csv", "corrected.csv", "paper.csv"))
    x = c["x1"]
    present = [q for q, _ in Q if not np.all(np.isnan(fe[f"{q}_re"]))]
    fig, ax = plt.subplots(2, len(present), figsize=(4.2 * len(present), 6.5), sharex=True, squeeze=False)
    for j, q in enumerate(present):
        label = dict(Q)[q]
        for row, part in ((0, "re"), (1, "im")):
            a = ax[row, j]
            a.plot(x, c[f"{q}_{part}"], "C0", lw=1.4, label="closed form (corrected)")
            a.plot(x, p[f"{q}_{part}"], "C1", lw=0.9, ls="--", label="closed form (printed K)")
            a.plot(x, fe[f"{q}_{part}"], "k:", lw=1.2, label="FE")
            a.set_ylabel(f"{'Re' if part == 're' else 'Im'} {label}")
            a.grid(True, alpha=0.3)
        ax[1, j].set_xlabel("x1 [m]")
    ax[0, 0].legend(fontsize=7)
    fig.suptitle("FE vs closed form: real and imaginary parts", fontsize=11)
    save(fig, out, "response.png", dpi=100)

    fig, ax = plt.subplots(2, len(present), figsize=(4.2 * len(present), 6.5), sharex=True, squeeze=False)
    for j, q in enumerate(present):
        label = dict(Q)[q]
        zc, zp, zf = z(c, q), z(p, q), z(fe, q)
        ax[0, j].plot(x, np.abs(zc), "C0", lw=1.4, label="corrected")
        ax[0, j].plot(x, np.abs(zp), "C1", lw=0.9, ls="--", label="printed K")
        ax[0, j].plot(x, np.abs(zf), "k:", lw=1.2, label="FE")
        ax[0, j].set_ylabel(SYMBOL[q])
        ax[0, j].set_title(label, fontsize=9)
        ph = np.degrees(np.angle(zc))
        ph[1:][np.abs(np.diff(ph)) > 180] = np.nan
        phf = np.degrees(np.angle(zf))
        phf[1:][np.abs(np.diff(phf)) > 180] = np.nan
        # phase is meaningless where the amplitude is negligible: draw it only
        # where |reference| >= 1 % of its maximum
        small = np.abs(zc) < 0.01 * np.nanmax(np.abs(zc))
        ph[small] = np.nan
        phf[small] = np.nan
        ax[1, j].plot(x, ph, "C0", lw=1.4)
        ax[1, j].plot(x, phf, "k:", lw=1.2)
        ax[1, j].set_ylabel("phase [deg] (where |ref| ≥ 1 % of max)")
        ax[1, j].set_xlabel("x1 [m]")
        for a in ax[:, j]:
            a.grid(True, alpha=0.3)
    ax[0, 0].legend(fontsize=7)
    fig.suptitle("amplitude and phase", fontsize=11)
    save(fig, out, "amplitude_phase.png", dpi=100)

    fig, a = plt.subplots(figsize=(8, 4.2))
    for q in present:
        zc = z(c, q)
        a.semilogy(x, np.abs(z(fe, q) - zc) / np.nanmax(np.abs(zc)) + 1e-16, lw=1, label=f"{q}: FE vs corrected")
    zc = z(c, "Phi")
    a.semilogy(x, np.abs(z(fe, "Phi") - z(p, "Phi")) / np.nanmax(np.abs(zc)) + 1e-16, "k--", lw=0.8,
               label="Phi: FE vs printed K")
    a.set(xlabel="x1 [m]", ylabel="|error| / max|reference|", title="error along x1")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=7)
    save(fig, out, "error.png", dpi=100)


def convergence(out):
    d = read_csv(os.path.join(out, "convergence.csv"))
    param = list(d.keys())[0]
    h = d[param]
    fig, a = plt.subplots(figsize=(6.5, 4.8))
    for q in ("Phi_away", "Psi_away", "M_away", "V_away", "Phi_full"):
        if q in d and not np.all(np.isnan(d[q])):
            a.loglog(h, d[q], "o-", ms=4, lw=1, label=q.replace("_", " "))
    ref = np.nanmax([np.nanmax(d[q]) for q in ("Phi_away", "Phi_full") if q in d])
    for p, ls in ((1, ":"), (2, "--"), (4, "-.")):
        a.loglog(h, ref * (h / h.max()) ** p, "k", ls=ls, lw=0.7, label=f"slope {p}")
    a.set(xlabel=param, ylabel="rel_max error vs closed form", title="convergence")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=7)
    save(fig, out, "convergence.png", dpi=100)


if __name__ == "__main__":
    out = sys.argv[1]
    if "--convergence" in sys.argv:
        convergence(out)
    else:
        verify(out)
