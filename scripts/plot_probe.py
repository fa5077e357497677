#!/usr/bin/python3
"""Plots a line probe (probe_<name>.csv): a space-time (s-t) diagram of one field, the kind of
y-t diagram the reference study reads shock and reaction fronts from, plus the last profile.

usage: plot_probe.py probe_NAME.csv [--field pressure] [-o out.png]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--field", default="density")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    data = np.genfromtxt(a.file, delimiter=",", names=True)
    if a.field not in data.dtype.names:
        sys.exit(f"plot_probe: no column '{a.field}' in {a.file}; columns: {', '.join(data.dtype.names)}")
    steps = np.unique(data["step"])
    npts = int(np.sum(data["step"] == steps[0]))
    if len(data) % npts:
        sys.exit(f"plot_probe: {a.file} has an incomplete sample")
    v = data[a.field].reshape(-1, npts)
    t = data["time"].reshape(-1, npts)[:, 0]
    s = data["s"][:npts]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    if len(t) > 1:
        im = ax1.pcolormesh(s, t, v, shading="nearest", cmap="viridis")
        fig.colorbar(im, ax=ax1, label=a.field)
    ax1.set_xlabel("distance along the probe (m)")
    ax1.set_ylabel("t (s)")
    ax1.set_title(f"{a.field}: space-time diagram")
    ax2.plot(s, v[-1], "k-")
    ax2.set_xlabel("distance along the probe (m)")
    ax2.set_ylabel(a.field)
    ax2.set_title(f"last sample, t = {t[-1]:.4g} s")
    out = a.output or os.path.splitext(a.file)[0] + "_" + a.field + ".png"
    fig.savefig(out, dpi=100, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
