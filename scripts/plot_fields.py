#!/usr/bin/python3
"""Plots a 2D field from a pbxshock HDF5 dump as a PNG (colour map plus contour lines), or
numerical schlieren (exp(-k |grad rho| / max |grad rho|)) with --schlieren.

usage: plot_fields.py FIELDS.h5 [--field density] [--schlieren] [-o out.png]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_fields import read_fields  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--field", default="density")
    ap.add_argument("--schlieren", action="store_true", help="plot numerical schlieren of density")
    ap.add_argument("--contours", type=int, default=30, help="number of contour lines (0: none)")
    ap.add_argument("-o", "--output", help="PNG path (default: beside the input)")
    a = ap.parse_args()
    fields, info = read_fields(a.file)
    if a.field not in fields:
        sys.exit(f"plot_fields: no field '{a.field}' in {a.file}; it has {', '.join(sorted(fields))}")
    v = fields[a.field][0]
    x, y = info["x"], info["y"]
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    extent = [x[0] - 0.5 * (x[1] - x[0]), x[-1] + 0.5 * (x[1] - x[0]), y[0] - 0.5 * (y[1] - y[0]), y[-1] + 0.5 * (y[1] - y[0])]
    if a.schlieren:
        gy, gx = np.gradient(fields["density"][0], y, x)
        g = np.hypot(gx, gy)
        img = np.exp(-15.0 * g / max(g.max(), 1e-300))
        ax.imshow(img, origin="lower", extent=extent, cmap="gray", vmin=0, vmax=1)
        title = "numerical schlieren of density"
    else:
        im = ax.imshow(v, origin="lower", extent=extent, cmap="viridis")
        fig.colorbar(im, ax=ax, label=a.field)
        if a.contours > 0:
            ax.contour(x, y, v, a.contours, colors="k", linewidths=0.4)
        title = a.field
    ax.set_title(f"{title}, t = {info['time']:.4g} s (step {info['step']})")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    out = a.output or os.path.splitext(a.file)[0] + ("_schlieren" if a.schlieren else "_" + a.field) + ".png"
    fig.savefig(out, dpi=110, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
