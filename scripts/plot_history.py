#!/usr/bin/python3
"""Plots a run's time series (history.csv): F(t) = integral of rho Y4 dA, the mass of final
gaseous products, and the largest cell temperature, as a PNG.

usage: plot_history.py RUN_DIR [--log-time] [-o out.png]
"""
import argparse
import os

import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_deck import save_figure  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--log-time", action="store_true")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    path = os.path.join(a.run_dir, "history.csv")
    h = np.genfromtxt(path, delimiter=",", names=True)
    t = h["time"] * 1e9
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax1.plot(t, h["final_gas_mass"], "b-")
    ax1.set_ylabel("F(t) = $\\int \\rho Y_4\\, dA$ [kg/m]")
    ax2.plot(t, h["max_temperature"], "r-")
    ax2.set_ylabel("max T [K]")
    ax2.set_xlabel("t [ns]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        if a.log_time:
            ax.set_xscale("log")
    ax1.set_title(os.path.basename(os.path.normpath(a.run_dir)))
    save_figure(fig, a.output, a.run_dir, "history.png", "plot_history")


if __name__ == "__main__":
    main()
