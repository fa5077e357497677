#!/usr/bin/env python3
"""Void-collapse runs at several resolutions side by side (inputs/verification/void_collapse.xml
with other cell counts, or refined): the hottest cell and the hotspot areas against time, one
line per run, and per run a table of the peak, the late hottest cell and the areas.

The late hottest cell is the mean of the history's max_temperature over the last `--late`
seconds: after the jet's strike the hotspot cools and spreads, and that value says more about
it than the strike's spike of a few cells. The cells per D take the finest level of a refined
run (Mesh/max_level), where the void's surface is.

    python3 scripts/void_collapse_resolution.py RUN_DIR [RUN_DIR ...] -o out.png
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_deck import read_deck, save_figure  # noqa: E402
from void_collapse_summary import finest_cell_size, read_history  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories (history.csv, deck_defaulted.xml)")
    ap.add_argument("--pore", default="pore", help="the Geometry circle that is the void")
    ap.add_argument("--late", type=float, default=0.1e-9, help="the late window at the end (s)")
    ap.add_argument("-o", "--output", help="the PNG (default: void_collapse_resolution.png in the first run)")
    ap.add_argument("--no-plot", action="store_true")
    a = ap.parse_args()
    runs = []
    for d in a.runs:
        h = read_history(os.path.join(d, "history.csv"))
        deck = read_deck(os.path.join(d, "deck_defaulted.xml"))
        n = 2 * deck(f"Geometry/{a.pore}/radius") / finest_cell_size(deck)
        runs.append((n, d, h))
    runs.sort(key=lambda r: r[0])
    hot = [k for k in runs[0][2] if k.startswith("hotspot_volume_")]
    print(f"{'cells/D':>8} {'peak K':>8} {'at ns':>6} {'late K':>8} " +
          " ".join(f"{k.replace('hotspot_volume_', 'max>')+' um2':>14} {'end um2':>9}" for k in hot))
    for n, d, h in runs:
        t_end = h["time"][-1]
        late = [T for t, T in zip(h["time"], h["max_temperature"]) if t >= t_end - a.late]
        peak = max(h["max_temperature"])
        at = h["time"][h["max_temperature"].index(peak)]
        cols = " ".join(f"{max(h[k]) * 1e12:14.5f} {h[k][-1] * 1e12:9.5f}" for k in hot)
        print(f"{n:8.0f} {peak:8.0f} {at * 1e9:6.3f} {sum(late) / len(late):8.0f} {cols}")
    if a.no_plot:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    t_end = max(h["time"][-1] for _, _, h in runs) * 1e9
    # The two lowest thresholds only: the higher ones hold a few cells for a few ps.
    shown = hot[:2]
    for n, d, h in runs:
        t = [x * 1e9 for x in h["time"]]
        line, = ax[0].plot(t, h["max_temperature"], lw=1, label=f"{n:.0f} cells per D")
        for k, style in zip(shown, ["-", "--"]):
            ax[1].plot(t, [v * 1e12 for v in h[k]], style, color=line.get_color(), lw=1,
                       label=f"{n:.0f} cells per D" if style == "-" else None)
    ax[0].set(xlabel="t (ns)", ylabel="K", title="hottest cell", xlim=(0.85, t_end))
    ax[0].legend()
    names = ", ".join(f"{style} {k.replace('hotspot_volume_', 'above ')}" for k, style in zip(shown, ["solid", "dashed"]))
    ax[1].set(xlabel="t (ns)", ylabel="um^2 (per unit depth, half the void)", title=f"hotspot area ({names})",
              xlim=(0.85, t_end))
    ax[1].legend()
    save_figure(fig, a.output, runs[0][1], "void_collapse_resolution.png", "void_collapse_resolution")


if __name__ == "__main__":
    main()
