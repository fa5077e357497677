#!/usr/bin/python3
"""Plots a 2D field from a pbxshock HDF5 dump as a PNG (colour map plus contour lines), or
numerical schlieren (exp(-k |grad rho| / max |grad rho|)) with --schlieren. `--field speed`
is |V| from the velocity components. With several materials, every levelset's zero contour
(the interfaces) is drawn in red; NaN cells (a per-material field outside its material) and
void stay blank.

usage: plot_fields.py FIELDS.h5 [--field density] [--schlieren] [--no-interfaces] [-o out.png]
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
    ap.add_argument("--no-interfaces", action="store_true", help="do not draw the levelsets' zero contours")
    ap.add_argument("-o", "--output", help="PNG path (default: beside the input)")
    a = ap.parse_args()
    fields, info = read_fields(a.file)
    if a.field == "speed" and "speed" not in fields and "velocity_x" in fields:
        vy = fields.get("velocity_y", np.zeros_like(fields["velocity_x"]))
        fields["speed"] = np.hypot(fields["velocity_x"], vy)
    void = fields["material"][0] == 0 if "material" in fields else None
    if a.field not in fields:
        sys.exit(f"plot_fields: no field '{a.field}' in {a.file}; it has {', '.join(sorted(fields))}")
    v = np.array(fields[a.field][0])
    if void is not None:
        v[void] = np.nan  # void has no value to show
    # Axes in um or mm for grain-scale and laboratory-scale domains, so the ticks stay readable.
    span = max(info["x"][-1] - info["x"][0], info["y"][-1] - info["y"][0])
    scale, unit = (1e6, "um") if span < 1e-3 else (1e3, "mm") if span < 1 else (1.0, "m")
    x, y = info["x"] * scale, info["y"] * scale
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    extent = [x[0] - 0.5 * (x[1] - x[0]), x[-1] + 0.5 * (x[1] - x[0]), y[0] - 0.5 * (y[1] - y[0]), y[-1] + 0.5 * (y[1] - y[0])]
    if a.schlieren:
        rho = np.array(fields["density"][0])
        gy, gx = np.gradient(rho, info["y"], info["x"])
        g = np.hypot(gx, gy)
        if void is not None:
            # The jump into void is not a wave: leave it out of the scaling.
            g[void | np.roll(void, 1, 0) | np.roll(void, -1, 0) | np.roll(void, 1, 1) | np.roll(void, -1, 1)] = 0
        img = np.exp(-15.0 * g / max(g.max(), 1e-300))
        ax.imshow(img, origin="lower", extent=extent, cmap="gray", vmin=0, vmax=1)
        title = "numerical schlieren of density"
    else:
        im = ax.imshow(v, origin="lower", extent=extent, cmap="viridis")
        fig.colorbar(im, ax=ax, label=a.field)
        if a.contours > 0 and np.isfinite(v).any() and np.nanmax(v) > np.nanmin(v):
            ax.contour(x, y, np.ma.masked_invalid(v), a.contours, colors="k", linewidths=0.4)
        title = a.field
    if not a.no_interfaces:
        for name in sorted(fields):
            if name.startswith("levelset_"):
                phi = fields[name][0]
                if phi.min() < 0 < phi.max():
                    ax.contour(x, y, phi, [0.0], colors="r", linewidths=1.0)
    ax.set_title(f"{title}, t = {info['time']:.4g} s (step {info['step']})")
    ax.set_xlabel(f"x ({unit})")
    ax.set_ylabel(f"y ({unit})")
    out = a.output or os.path.splitext(a.file)[0] + ("_schlieren" if a.schlieren else "_" + a.field) + ".png"
    fig.savefig(out, dpi=110, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
