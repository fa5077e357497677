#!/usr/bin/env python3
"""The numbers of a void-collapse run (inputs/verification/void_collapse.xml): when the shock
reaches the void, how fast its upstream surface moves, when the void closes, the peak
temperature and the hotspot volumes, and the drift of the material's mass.

- Arrival: when the incident shock front reaches the void's initial top pole, extrapolated
  from the front's path above it. The front is the lowest axis point above the pole with a
  pressure above half the largest the probe has seen by then; its positions while it runs
  from 2 D to D/2 above the pole (a steady shock, out of reach of the void's release) are
  fitted by a line. (Timing the pressure at the cell just above the pole, as before, failed at
  100 cells per D: the void's release arrives there before the shock's rise is complete, and
  the pressure never reached half the shocked one.)
- Upstream surface: the highest void cell on the mirror axis (probe `material` 0); its speed is
  a least-squares slope over the first 40 % of the time between arrival and closure.
- Closure on the axis: the first sample with no void cell left on the axis. Collapse: the
  first history row with void_volume below 1 % of its initial value.
- Mass drift: the piston adds mass at a constant rate while the shock has not reached the
  void (the interface is at rest); that rate is fitted there, and the drift is the mass left
  over at the end: m(t) - m(0) - rate t. Its bound: one cell of the shocked density along the
  void's initial surface (half a circle: pi D / 2), the ghost-fluid method's stated bound.

Writes void_collapse.csv and void_collapse.png (unless --no-plot) into the run directory.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_deck import read_deck, save_figure  # noqa: E402


def finest_cell_size(deck):
    """The cell size along x on the finest level: the void's surface is there on a refined
    mesh (the levelset band refines to Mesh/max_level), so it sets the cells per D."""
    width = deck("Mesh/x_max") - deck("Mesh/x_min")
    return width / (deck("Mesh/cells_x") * 2 ** deck("Mesh/max_level"))


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def read_axis(path):
    samples = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            samples.setdefault(float(row["time"]), []).append(
                (float(row["y"]), float(row["pressure"]), float(row["material"])))
    return {t: sorted(v) for t, v in sorted(samples.items())}


def slope(ts, ys):
    n = len(ts)
    mt, my = sum(ts) / n, sum(ys) / n
    stt = sum((t - mt) ** 2 for t in ts)
    return sum((t - mt) * (y - my) for t, y in zip(ts, ys)) / stt


def shock_arrival(axis, y_pole, diameter):
    """The time the incident shock front reaches y_pole (module docstring), or None."""
    front_t, front_y, p_seen = [], [], 0.0
    for t, cells in axis.items():
        p_seen = max([p_seen] + [p for _, p, _ in cells])
        if p_seen <= 0:
            continue
        shocked = [y for y, p, _ in cells if y > y_pole and p > 0.5 * p_seen]
        if not shocked:
            continue
        y = min(shocked)
        if y < y_pole + 0.5 * diameter:
            break
        if y <= y_pole + 2 * diameter:
            front_t.append(t)
            front_y.append(y)
    if len(front_t) < 3:
        return None
    speed = slope(front_t, front_y)  # negative: the front runs down
    mt, my = sum(front_t) / len(front_t), sum(front_y) / len(front_y)
    return mt + (y_pole - my) / speed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="run directory (history.csv, probe_axis.csv, deck_defaulted.xml)")
    ap.add_argument("--material", default="hmx", help="the material around the void")
    ap.add_argument("--pore", default="pore", help="the Geometry circle that is the void")
    ap.add_argument("--no-plot", action="store_true")
    a = ap.parse_args()
    deck = read_deck(os.path.join(a.run, "deck_defaulted.xml"))
    radius = deck(f"Geometry/{a.pore}/radius")
    y_centre = deck(f"Geometry/{a.pore}/y")
    width = deck("Mesh/x_max") - deck("Mesh/x_min")
    dx = finest_cell_size(deck)  # also the drift bound's
    up = deck("Boundary/piston_speed")
    h = read_history(os.path.join(a.run, "history.csv"))
    axis = read_axis(os.path.join(a.run, "probe_axis.csv"))

    y_pole = y_centre + radius
    t_arrive = shock_arrival(axis, y_pole, 2 * radius)
    t_axis_closed = next((t for t, cells in axis.items() if t_arrive and t > t_arrive
                          and not any(m == 0 for _, _, m in cells)), None)
    v0 = h["void_volume"][0]
    t_collapse = next((t for t, v in zip(h["time"], h["void_volume"]) if v < 0.01 * v0), None)
    if t_arrive is None:
        raise SystemExit("the shock never reached the void in this run")

    end = t_axis_closed or max(axis)
    pole_t, pole_y = [], []
    for t, cells in axis.items():
        if t_arrive <= t <= t_arrive + 0.4 * (end - t_arrive):
            voids = [y for y, _, m in cells if m == 0]
            if voids:
                pole_t.append(t)
                pole_y.append(max(voids))
    pole_speed = -slope(pole_t, pole_y) if len(pole_t) >= 3 else float("nan")

    mass = h[f"mass_{a.material}"]
    early = [(t, m) for t, m in zip(h["time"], mass) if 0 < t < 0.9 * t_arrive]
    rate = slope([t for t, _ in early], [m for _, m in early]) if len(early) >= 3 else 0.0
    drift = mass[-1] - mass[0] - rate * h["time"][-1]
    rho0 = deck(f"Materials/{a.material}/Initial Condition/Uniform/density")
    rho_inflow = rate / (up * width)  # the mass flux through the piston side is rho_1 Up
    bound = rho_inflow * dx * math.pi * radius

    peak = max(h["max_temperature"])
    t_peak = h["time"][h["max_temperature"].index(peak)]
    hot = [k for k in h if k.startswith("hotspot_volume_")]
    ns = 1e-9
    rows = [
        ("void diameter (m)", 2 * radius),
        ("cells per diameter", 2 * radius / dx),
        ("piston speed (m/s)", up),
        ("shock arrival at the top pole (s)", t_arrive),
        ("upstream surface speed on the axis (m/s)", pole_speed),
        ("closure on the axis, after arrival (s)", (t_axis_closed - t_arrive) if t_axis_closed else float("nan")),
        ("collapse (void_volume < 1 %), after arrival (s)", (t_collapse - t_arrive) if t_collapse else float("nan")),
        ("D / (2 Up), the kinematic scale (s)", 2 * radius / (2 * up)),
        ("peak temperature (K)", peak),
        ("time of the peak (s)", t_peak),
        ("inflow density from the fitted rate (kg/m^3)", rho_inflow),
        ("initial density (kg/m^3)", rho0),
        (f"mass drift of {a.material} at the end (kg/m)", drift),
        ("drift bound, rho_1 dx pi D / 2 (kg/m)", bound),
    ] + [(f"{k} at the end (m^2)", h[k][-1]) for k in hot] + [(f"largest {k} (m^2)", max(h[k])) for k in hot]
    with open(os.path.join(a.run, "void_collapse.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "value"])
        for name, value in rows:
            w.writerow([name, repr(value)])
            print(f"{name:52s} {value:.6g}")
    print(f"drift within its bound: {'yes' if abs(drift) <= bound else 'NO'}")
    if a.no_plot:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    t = [x / ns for x in h["time"]]
    ax[0].plot(t, [v / v0 for v in h["void_volume"]], "k-")
    ax[0].set(xlabel="t (ns)", ylabel="void volume / initial", title="void")
    ax[0].axvline(t_arrive / ns, color="gray", ls=":", label="shock at the pole")
    ax[0].legend()
    ax[1].plot(t, h["max_temperature"], "r-")
    ax[1].set(xlabel="t (ns)", ylabel="K", title="hottest cell")
    for k in hot:
        ax[2].plot(t, [v * 1e12 for v in h[k]], label=k.replace("hotspot_volume_", "T > "))
    ax[2].set(xlabel="t (ns)", ylabel="um^2 (per unit depth, half the void)", title="hotspot area")
    if hot:
        ax[2].legend()
    save_figure(fig, None, a.run, "void_collapse.png", "void_collapse_summary")


if __name__ == "__main__":
    main()
