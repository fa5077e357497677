#!/usr/bin/python3
"""Plots a whole run directory as PNGs beside its outputs: maps of the listed fields for every
field dump (the interfaces drawn as contours), F(t) and the largest temperature from
history.csv, and a space-time diagram of every line probe. pbxshock runs it at the end of a
run when the deck sets Output/plots = true.

usage: plot_run.py RUN_DIR [--maps pressure,temperature,speed,schlieren] [--probe-field pressure]
"""
import argparse
import glob
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(script, *args):
    """Runs one plotting script; returns the PNG paths it printed."""
    r = subprocess.run([sys.executable, os.path.join(HERE, script), *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        raise SystemExit(f"plot_run: {script} {' '.join(args)} failed")
    return [line for line in r.stdout.split() if line.endswith(".png")]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--maps", default="pressure,temperature,speed,schlieren",
                    help="comma-separated fields to map per dump ('schlieren' and 'speed' are derived)")
    ap.add_argument("--probe-field", default="pressure")
    a = ap.parse_args()
    written = []
    for h5 in sorted(glob.glob(os.path.join(a.run_dir, "fields_*.h5"))):
        for field in [f.strip() for f in a.maps.split(",") if f.strip()]:
            if field == "schlieren":
                written += run("plot_fields.py", h5, "--schlieren")
            else:
                written += run("plot_fields.py", h5, "--field", field, "--contours", "0")
    if os.path.exists(os.path.join(a.run_dir, "history.csv")):
        written += run("plot_history.py", a.run_dir)
    for probe in sorted(glob.glob(os.path.join(a.run_dir, "probe_*.csv"))):
        written += run("plot_probe.py", probe, "--field", a.probe_field)
    for w in written:
        print(w)


if __name__ == "__main__":
    main()
