#!/usr/bin/python3
"""Plots the final density, pressure and velocity of a Hugoniot run (inputs/verification/
hugoniot_*.xml) against the exact Rankine-Hugoniot step of the same EOS, as a PNG.

usage: plot_hugoniot.py RUN_DIR [-o out.png]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_deck import last_fields, read_deck, save_figure  # noqa: E402
from pbx_eos import piston_shock  # noqa: E402
from pbx_fields import read_fields  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    deck = read_deck(os.path.join(a.run_dir, "deck_defaulted.xml"))
    fields, info = read_fields(last_fields(a.run_dir))
    x, t = info["x"], info["time"]
    rho0, p0, up = deck("Initial Condition/Uniform/density"), deck("Initial Condition/Uniform/pressure"), deck("Boundary/piston_speed")
    us, rho1, p1 = piston_shock(deck, rho0, p0, up)
    front = us * t
    exact = {"density": (rho1, rho0, "kg/m$^3$"), "pressure": (p1, p0, "Pa"), "velocity_x": (up, 0.0, "m/s")}
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for ax, (name, (behind, ahead, unit)) in zip(axes, exact.items()):
        ax.plot(x * 1e6, fields[name][0, 0], "b.-", ms=2, lw=0.6, label="pbxshock")
        ax.plot([0, front * 1e6, front * 1e6, x[-1] * 1e6], [behind, behind, ahead, ahead], "k--", lw=1, label="Rankine-Hugoniot")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[0].set_title(f"{deck('Material/eos')}: Up = {up:g} m/s, t = {t * 1e9:.1f} ns, Us(RH) = {us:.1f} m/s", fontsize=10)
    axes[-1].set_xlabel("x [um]")
    save_figure(fig, a.output, a.run_dir, "hugoniot.png", "plot_hugoniot")


if __name__ == "__main__":
    main()
