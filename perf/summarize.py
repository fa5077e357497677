#!/usr/bin/python3
"""Prints a Markdown table of benchmark medians from perf/results/*.json (one column per
configuration, the median over rounds of each round's median)."""
import glob
import json
import os
import statistics
import sys

d = sys.argv[1] if len(sys.argv) > 1 else "perf/results"
configs = {}
for path in sorted(glob.glob(os.path.join(d, "*_round*.json"))):
    cfg = os.path.basename(path).split("_round")[0]
    with open(path) as f:
        data = json.load(f)
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        rate = b.get("cell_steps_per_s", b.get("cells_per_s"))
        configs.setdefault(cfg, {}).setdefault(b["run_name"], []).append(rate)
names = sorted({n for c in configs.values() for n in c})
cols = [c for c in ("serial", "openmp1", "openmp2") if c in configs]
print("| benchmark | " + " | ".join(cols) + " |")
print("|---|" + "---|" * len(cols))
for n in names:
    cells = []
    for c in cols:
        v = configs[c].get(n)
        cells.append(f"{statistics.median(v) / 1e6:.2f}e6" if v else "-")
    print(f"| {n} | " + " | ".join(cells) + " |")
