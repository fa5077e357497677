#!/usr/bin/python3
"""Measures the post-shock oscillation of the two ENO3 reconstructions (Numerics/reconstruction)
on the 2D Riemann configuration 3 (inputs/perf/riemann2d_config3.xml) at 256 x 256, t = 0.3:
the total variation of density along two lines through the shocked NE quadrant, where the
exact solution is smooth and the slow shocks leave stripes behind them (docs/verification.md).
It runs pbxshock once per reconstruction, and also reports each run's wall time per step.

usage: scripts/compare_reconstructions.py [--exe build/openmp/pbxshock] [--cells 256]
Writes output/compare_reconstructions/{component,characteristic}/ and
output/compare_reconstructions/lines.png.
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_fields import read_fields  # noqa: E402

# The lines: x = 0.9 for y in [0.35, 0.95] crosses the stripes behind the south shock of the NE
# quadrant; y = 0.9 for x in [0.35, 0.95] those behind its west shock. Both start just past the
# shock (at 0.30-0.31 at t = 0.3), so the shock's own jump is not counted.
LINE_START, LINE_END, LINE_AT = 0.35, 0.95, 0.9


def total_variation(v):
    return float(np.sum(np.abs(np.diff(v))))


def run(exe, deck, cells, reconstruction, root):
    out = os.path.join(root, reconstruction)
    cmd = [exe, deck, "-s", f"Mesh/cells_x={cells}", "-s", f"Mesh/cells_y={cells}", "-s",
           f"Numerics/reconstruction={reconstruction}", "-s", f"Output/directory={out}"]
    start = time.time()
    log = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    wall = time.time() - start
    steps = [int(s) for s in re.findall(r"after (\d+) steps", log)]
    files = sorted(glob.glob(os.path.join(out, "fields_*.h5")))
    if not files:
        sys.exit(f"compare_reconstructions: {out} has no fields file")
    fields, info = read_fields(files[-1])
    return fields["density"][0], info, wall, max(steps) if steps else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/openmp/pbxshock")
    ap.add_argument("--deck", default="inputs/perf/riemann2d_config3.xml")
    ap.add_argument("--cells", type=int, default=256)
    ap.add_argument("--root", default="output/compare_reconstructions")
    a = ap.parse_args()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    print("| reconstruction | TV(rho) x = 0.9 | TV(rho) y = 0.9 | steps | wall s | ms per step |")
    print("|---|---|---|---|---|---|")
    for r in ("component", "characteristic"):
        rho, info, wall, steps = run(a.exe, a.deck, a.cells, r, a.root)
        x, y = info["x"], info["y"]
        i = int(np.argmin(np.abs(x - LINE_AT)))
        j = int(np.argmin(np.abs(y - LINE_AT)))
        along_y = (y >= LINE_START) & (y <= LINE_END)
        along_x = (x >= LINE_START) & (x <= LINE_END)
        tv_x, tv_y = total_variation(rho[along_y, i]), total_variation(rho[j, along_x])
        per_step = 1e3 * wall / steps if steps else float("nan")
        print(f"| {r} | {tv_x:.4f} | {tv_y:.4f} | {steps} | {wall:.1f} | {per_step:.1f} |")
        axes[0].plot(y[along_y], rho[along_y, i], label=r)
        axes[1].plot(x[along_x], rho[j, along_x], label=r)
    axes[0].set(xlabel="y", ylabel="density", title=f"x = {LINE_AT}, t = {info['time']:.2f}")
    axes[1].set(xlabel="x", ylabel="density", title=f"y = {LINE_AT}, t = {info['time']:.2f}")
    for ax in axes:
        ax.legend()
    fig.suptitle(f"Riemann configuration 3, {a.cells} x {a.cells}: behind the NE quadrant's slow shocks")
    fig.tight_layout()
    png = os.path.join(a.root, "lines.png")
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
