#!/usr/bin/python3
"""Plots the elastic-plastic piston run (inputs/verification/ep_piston.xml) against the exact
ExactPack solution in unit_tests/data/ep_piston_up100_t1.2us.csv, as a PNG.

usage: plot_ep_piston.py RUN_DIR [--reference CSV] [-o out.png]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_deck import last_fields, save_figure  # noqa: E402
from pbx_fields import read_fields  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--reference", default=os.path.join(HERE, "..", "unit_tests", "data", "ep_piston_up100_t1.2us.csv"))
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    fields, info = read_fields(last_fields(a.run_dir))
    ref = np.loadtxt(a.reference, delimiter=",", comments="#", skiprows=3)
    x = info["x"]
    panels = [("density", 1, "kg/m$^3$"), ("pressure", 2, "Pa"), ("velocity_x", 3, "m/s"), ("stress_dev_xx", 5, "Pa")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 9), sharex=True)
    for ax, (name, col, unit) in zip(axes, panels):
        ax.plot(ref[:, 0] * 1e3, ref[:, col], "k-", lw=1.2, label="ExactPack ep_piston (exact)")
        ax.plot(x * 1e3, fields[name][0, 0], "r.", ms=1.5, label="pbxshock")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="lower left")
    axes[0].set_title(f"elastic-plastic piston, Up = 100 m/s, t = {info['time'] * 1e6:.2f} us")
    axes[-1].set_xlabel("x [mm]")
    save_figure(fig, a.output, a.run_dir, "ep_piston.png", "plot_ep_piston")


if __name__ == "__main__":
    main()
