#!/usr/bin/env python3
"""Characteristic points of the air-helium shock-bubble run (inputs/verification/shock_bubble.xml).

Reads the axis probe (probe_axis.csv) of a run directory and follows, along the axis of
symmetry, the leading pressure wave (first x, from the left, where the pressure exceeds
`--threshold`, 1.1e5 Pa: the air ahead is at 101325 Pa, behind the incident shock 159060) and the
helium's two ends (the cells whose `material` column is the bubble's). Each velocity is the
least-squares slope of one of those paths over a window of time after the incident shock
reaches the bubble (t_hit, found from the path itself):

  Vs   incident shock      leading wave   t in [10 us, t_hit - 5 us]
  VR   refracted shock     leading wave   t_hit + [5, 40] us   (inside the helium)
  VT   transmitted shock   leading wave   t_hit + [80, 160] us (in air, past the bubble)
  Vui  upstream interface  helium's max x t_hit + [5, 100] us
  Vuf  upstream interface  helium's max x t_hit + [400, 650] us
  Vdi  downstream interface helium's min x t_hit + [70, 160] us

The windows are ours (Quirk & Karni do not give theirs); speeds are positive in -x, m/s.
Writes characteristic_points.csv and characteristic_points.png (x-t paths with the fitted
lines) into the run directory and prints the table beside the reference values of Quirk &
Karni (1996), whose experiment counterparts (Haas & Sturtevant 1987) carry about +-10 %.
A window the run does not reach (fewer than 4 samples) is reported as such. With
`--check Vs,VR,... --tolerance 0.1` the exit status is 1 unless each named point was measured
and lies within the tolerance of Quirk & Karni's value (the ctest verification.shock_bubble).
Exit status 1 also if the probe is missing or the shock never reaches the bubble.
"""
import argparse
import csv
import os
import sys

# Quirk & Karni (JFM 318, 1996), computed velocities of the characteristic points, m/s.
REFERENCE = {"Vs": 422, "VR": 943, "VT": 377, "Vui": 178, "Vuf": 146, "Vdi": 227}
WINDOWS = {  # (path, start, end) in us, relative to t_hit except Vs (absolute start)
    "Vs": ("lead", None, -5),
    "VR": ("lead", 5, 40),
    "VT": ("lead", 80, 160),
    "Vui": ("upstream", 5, 100),
    "Vuf": ("upstream", 400, 650),
    "Vdi": ("downstream", 70, 160),
}


def read_paths(path, threshold, helium_id):
    samples = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["time"])
            samples.setdefault(t, []).append((float(row["x"]), float(row["pressure"]), float(row["material"])))
    times, lead, up, down = [], [], [], []
    for t in sorted(samples):
        cells = sorted(samples[t])
        high = [x for x, p, m in cells if p > threshold]
        helium = [x for x, p, m in cells if m == helium_id]
        if not high or not helium:
            continue
        times.append(t)
        lead.append(high[0])
        up.append(max(helium))
        down.append(min(helium))
    return times, {"lead": lead, "upstream": up, "downstream": down}


def slope(ts, xs):
    n = len(ts)
    mt, mx = sum(ts) / n, sum(xs) / n
    stt = sum((t - mt) ** 2 for t in ts)
    stx = sum((t - mt) * (x - mx) for t, x in zip(ts, xs))
    return stx / stt, mx - stx / stt * mt


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="run directory holding probe_axis.csv")
    ap.add_argument("--threshold", type=float, default=1.1e5, help="pressure of the leading wave, Pa")
    ap.add_argument("--helium-id", type=float, default=1, help="material id of the bubble (1: listed first)")
    ap.add_argument("--bubble-edge", type=float, default=0.175, help="x of the bubble's upstream edge, m")
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--check", default="", help="comma-separated points that must be within --tolerance")
    ap.add_argument("--tolerance", type=float, default=0.1, help="relative, for --check")
    args = ap.parse_args()
    probe = os.path.join(args.run, "probe_axis.csv")
    if not os.path.exists(probe):
        print(f"shock_bubble_points: no {probe}", file=sys.stderr)
        return 1
    times, paths = read_paths(probe, args.threshold, args.helium_id)
    # The incident shock reaches the bubble when the leading wave passes its upstream edge.
    t_hit = next((t for t, x in zip(times, paths["lead"]) if x <= args.bubble_edge), None)
    if t_hit is None:
        print("shock_bubble_points: the shock never reaches the bubble in this run", file=sys.stderr)
        return 1
    us = 1e-6
    fits, rows = {}, []
    for name, (path, a, b) in WINDOWS.items():
        lo = 10 * us if a is None else t_hit + a * us
        hi = t_hit + b * us
        sel = [(t, x) for t, x in zip(times, paths[path]) if lo <= t <= hi]
        if len(sel) < 4:
            print(f"{name}: window [{lo / us:.0f}, {hi / us:.0f}] us not reached ({len(sel)} samples)")
            continue
        v, x0 = slope([t for t, _ in sel], [x for _, x in sel])
        fits[name] = (v, x0, lo, hi)
        ref = REFERENCE[name]
        rows.append((name, -v, ref, -v / ref - 1, lo / us, hi / us))
    print(f"t_hit = {t_hit / us:.1f} us")
    print(f"{'point':5s} {'speed':>8s} {'Q&K':>6s} {'diff':>7s}  window (us)")
    for name, v, ref, d, lo, hi in rows:
        print(f"{name:5s} {v:8.1f} {ref:6d} {100 * d:+6.1f}%  [{lo:.0f}, {hi:.0f}]")
    with open(os.path.join(args.run, "characteristic_points.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "speed_m_per_s", "quirk_karni_m_per_s", "relative_difference", "window_start_s", "window_end_s"])
        for name, v, ref, d, lo, hi in rows:
            w.writerow([name, f"{v:.3f}", ref, f"{d:.4f}", f"{lo * us:.4e}", f"{hi * us:.4e}"])
    status = 0
    measured = {name: d for name, v, ref, d, lo, hi in rows}
    for name in filter(None, (n.strip() for n in args.check.split(","))):
        if name not in measured or abs(measured[name]) > args.tolerance:
            print(f"shock_bubble_points: {name} is not within {100 * args.tolerance:.0f} % of Quirk & Karni", file=sys.stderr)
            status = 1
    if args.no_plot:
        return status
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    t_us = [t / us for t in times]
    styles = {"lead": ("k", "leading wave"), "upstream": ("tab:red", "upstream interface"),
              "downstream": ("tab:blue", "downstream interface")}
    for path, (color, label) in styles.items():
        ax.plot(t_us, [x * 1e3 for x in paths[path]], ".", color=color, ms=2, label=label)
    for name, (v, x0, lo, hi) in fits.items():
        ax.plot([lo / us, hi / us], [(x0 + v * lo) * 1e3, (x0 + v * hi) * 1e3], "-", color="orange", lw=2)
        ax.annotate(f"{name} {-v:.0f}", ((lo + hi) / 2 / us, (x0 + v * (lo + hi) / 2) * 1e3), fontsize=8,
                    xytext=(5, 5), textcoords="offset points")
    ax.set_xlabel("t (us)")
    ax.set_ylabel("x on the axis (mm)")
    ax.set_title("Air-helium shock-bubble: characteristic points (fits in orange)")
    ax.legend(fontsize=8)
    out = os.path.join(args.run, "characteristic_points.png")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(out)
    return status


if __name__ == "__main__":
    sys.exit(main())
