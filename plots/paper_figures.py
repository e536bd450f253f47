#!/usr/bin/env python3
"""Render the paper's Figs 5-12 from the CSV files written by `tbeam figures`.

Usage: paper_figures.py OUT_DIR --omega-r W --v V --xi XI --ks KS
Reads OUT_DIR/fig*.csv, writes OUT_DIR/fig5.png ... fig12.png.
Only numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_io import read_csv, save  # noqa: E402


def read_csv_in(out, name):
    return read_csv(os.path.join(out, name))




def fig5(out):
    vc = read_csv_in(out, "fig5_critical_vs_ks.csv")
    wr = read_csv_in(out, "fig5_resonance_vs_ks.csv")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for w in np.unique(vc["omega"]):
        s = vc["omega"] == w
        ax[0].semilogx(vc["ks"][s], vc["vcr"][s], ".", ms=3, label=f"ω = {w:g} rad/s")
    ax[0].set(xlabel="k_s [N/m²]", ylabel="critical velocity v_cr [m/s]", title="Fig 5a: v_cr vs k_s (undamped)")
    ax[0].legend(fontsize=8)
    ax[0].grid(True, which="both", alpha=0.3)
    for v in np.unique(wr["v"]):
        s = wr["v"] == v
        ax[1].loglog(wr["ks"][s], wr["omega_r"][s], ".", ms=3, label=f"v = {v:g} m/s")
    ax[1].set(xlabel="k_s [N/m²]", ylabel="resonant frequency ω_r [rad/s]", title="Fig 5b: ω_r vs k_s (undamped)")
    ax[1].legend(fontsize=8)
    ax[1].grid(True, which="both", alpha=0.3)
    save(fig, out, "fig5.png")


def fig6(out):
    d = read_csv_in(out, "fig6_vcr_vs_omega.csv")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for ks in np.unique(d["ks"]):
        s = d["ks"] == ks
        ax.plot(d["omega"][s], d["vcr"][s], ".", ms=2, label=f"k_s = {ks:.3g} N/m²")
    ax.set(xlabel="resonant frequency ω_r [rad/s]", ylabel="critical velocity v_cr [m/s]",
           title="Fig 6: critical velocity vs resonant frequency (undamped)", ylim=(0, 1400))
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save(fig, out, "fig6.png")


def fig_stiffness(out, number, omega):
    c = read_csv_in(out, f"fig{number}_stiffness_corrected.csv")
    p = read_csv_in(out, f"fig{number}_stiffness_paper.csv")
    names = ["K11", "K12", "K21", "K22", "det"]
    fig, axes = plt.subplots(2, 5, figsize=(17, 6.5), sharex=True)
    xis = np.unique(c["xi"])
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for j, n in enumerate(names):
        # One symlog threshold per column from Re and Im together, so that
        # round-off (Im K at omega = 0 is ~1e-16 of Re K) plots as zero.
        peak = max(np.nanmax(np.abs(c[f"{n}_re"])), np.nanmax(np.abs(c[f"{n}_im"])))
        linthresh = max(1e-4 * peak, 1e-300)
        for part, row in (("re", 0), ("im", 1)):
            ax = axes[row, j]
            for k, xi in enumerate(xis):
                s = c["xi"] == xi
                ax.plot(c["v"][s], c[f"{n}_{part}"][s], color=colors[k % 10], lw=1, label=f"ξ = {xi:g}")
                if n in ("K11", "K12", "K22", "det") and xi in (0.0, 0.1):
                    sp = p["xi"] == xi
                    ax.plot(p["v"][sp], p[f"{n}_{part}"][sp], color=colors[k % 10], lw=0.8, ls="--",
                            label=f"ξ = {xi:g}, paper" if n == "K11" else None)
            ax.set_title(f"{'Re' if part == 're' else 'Im'} {n}", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.set_yscale("symlog", linthresh=linthresh)
            ax.set_ylim(-1.5 * peak, 1.5 * peak)
            if row == 1:
                ax.set_xlabel("v [m/s]")
    axes[0, 0].legend(fontsize=6)
    fig.suptitle(f"Fig {number}: dynamic stiffness matrix, ω = {omega:g} rad/s "
                 "(solid: corrected; dashed: printed eqs 21-22; K21 is the same in both)", fontsize=10)
    save(fig, out, f"fig{number}.png")


def fig9(out, wr, v, xi):
    d = read_csv_in(out, "fig9_shape_functions.csv")
    names = [("phi1", "φ1"), ("phi2", "φ2 [m]"), ("psi1", "ψ1 [1/m]"), ("psi2", "ψ2")]
    fig, axes = plt.subplots(4, 3, figsize=(14, 11), sharex=True)
    pairs = [(0.0, 0.5), (1.0, 1.5), (2.5, 4.0)]
    for i, (n, label) in enumerate(names):
        for j, pair in enumerate(pairs):
            ax = axes[i, j]
            for r, ls in zip(pair, ("-", "--")):
                s = d["ratio"] == r
                ax.plot(d["x1"][s], d[f"{n}_re"][s], "C0", ls=ls, lw=1, label=f"Re, ω/ω_r = {r:g}")
                ax.plot(d["x1"][s], d[f"{n}_im"][s], "C3", ls=ls, lw=1, label=f"Im, ω/ω_r = {r:g}")
            ax.grid(True, alpha=0.3)
            ax.set_ylabel(label)
            if i == 0:
                ax.legend(fontsize=7)
            if i == 3:
                ax.set_xlabel("x1 [m]")
    fig.suptitle(f"Fig 9: shape functions (v = {v:g} m/s, ω_r = {wr:.2f} rad/s, ξ = {xi:g})", fontsize=11)
    save(fig, out, "fig9.png")


def fig_response(out, number, quantities, wr, v, xi):
    c = read_csv_in(out, "fig10_12_response_corrected.csv")
    p = read_csv_in(out, "fig10_12_response_paper.csv")
    pairs = [(0.0, 0.5), (1.0, 1.5), (2.5, 4.0)]
    fig, axes = plt.subplots(2 * len(quantities), 3, figsize=(14, 4.2 * len(quantities)), sharex=True)
    for qi, (q, label) in enumerate(quantities):
        for part, off in (("re", 0), ("im", 1)):
            for j, pair in enumerate(pairs):
                ax = axes[2 * qi + off, j]
                for r, color in zip(pair, ("C0", "C3")):
                    s = c["ratio"] == r
                    ax.plot(c["x1"][s], c[f"{q}_{part}"][s], color=color, lw=1.1, label=f"ω/ω_r = {r:g}")
                    sp = p["ratio"] == r
                    ax.plot(p["x1"][sp], p[f"{q}_{part}"][sp], color=color, lw=0.8, ls=":",
                            label=f"ω/ω_r = {r:g}, paper")
                ax.set_ylabel(f"{'Re' if part == 're' else 'Im'} {label}")
                ax.grid(True, alpha=0.3)
                if qi == 0 and off == 0:
                    ax.legend(fontsize=7)
    for j in range(3):
        axes[-1, j].set_xlabel("x1 [m]")
    what = " and ".join(lbl.split(" ")[0] for _, lbl in quantities)
    fig.suptitle(f"Fig {number}: {what} for F0 e^(iωt), v = {v:g} m/s, ω_r = {wr:.2f} rad/s, ξ = {xi:g} "
                 "(solid: corrected; dotted: printed K)", fontsize=11)
    save(fig, out, f"fig{number}.png")


def fig12(out, wr, v, xi):
    c = read_csv_in(out, "fig10_12_response_corrected.csv")
    p = read_csv_in(out, "fig10_12_response_paper.csv")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for ax, (q, title, symbol, unit) in zip(axes, (("Phi", "deflection", "Φ", "m"),
                                                   ("M", "bending moment", "M", "N m"),
                                                   ("V", "shear force", "V", "N"))):
        s = c["ratio"] == 1.0
        sp = p["ratio"] == 1.0
        z = c[f"{q}_re"][s] + 1j * c[f"{q}_im"][s]
        zp = p[f"{q}_re"][sp] + 1j * p[f"{q}_im"][sp]
        ax.plot(c["x1"][s], np.abs(z), "C0", lw=1.2, label="amplitude (corrected)")
        ax.plot(p["x1"][sp], np.abs(zp), "C0", lw=0.8, ls=":", label="amplitude (printed K)")
        ax.set_xlabel("x1 [m]")
        ax.set_ylabel(f"|{symbol}| [{unit}]")
        ax.set_title(f"{title} {symbol}", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax2 = ax.twinx()
        phase = np.degrees(np.arctan2(z.imag, z.real))
        phase[1:][np.abs(np.diff(phase)) > 180] = np.nan  # break the line at ±180° wraps
        ax2.plot(c["x1"][s], phase, "C1--", lw=0.8, label="phase angle θ = atan2(Im, Re)")
        ax2.set_ylabel("phase angle θ [deg]")
        ax2.set_ylim(-180, 180)
        if q == "Phi":
            h1, l1 = ax.get_legend_handles_labels()
            h2, l2 = ax2.get_legend_handles_labels()
            ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper right")
    fig.suptitle(f"Fig 12: amplitude and phase at resonance (v = {v:g} m/s, ω = ω_r = {wr:.2f} rad/s, ξ = {xi:g})",
                 fontsize=11)
    save(fig, out, "fig12.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out")
    ap.add_argument("--omega-r", type=float, required=True)
    ap.add_argument("--v", type=float, required=True)
    ap.add_argument("--xi", type=float, required=True)
    ap.add_argument("--ks", type=float, required=True)
    a = ap.parse_args()
    fig5(a.out)
    fig6(a.out)
    fig_stiffness(a.out, 7, 0.0)
    fig_stiffness(a.out, 8, 400.0)
    fig9(a.out, a.omega_r, a.v, a.xi)
    fig_response(a.out, 10, [("Phi", "deflection Φ [m]"), ("Psi", "rotation Ψ [-]")], a.omega_r, a.v, a.xi)
    fig_response(a.out, 11, [("M", "moment M [N m]"), ("V", "shear V [N]")], a.omega_r, a.v, a.xi)
    fig12(a.out, a.omega_r, a.v, a.xi)
    return 0


if __name__ == "__main__":
    sys.exit(main())
