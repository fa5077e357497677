#!/usr/bin/env python3
"""Compares two field dumps (fields_*.h5) cell by cell on the finest grid.

Each dump is read through pbx_fields.read_fields, so a refined dump is resampled onto its
finest level's grid and can be compared with a uniform one at that spacing (a run refined
everywhere against the uniform fine run, say). Both must hold the same fields on the same
grid at the same time. NaN (a per-material field outside its material) equals NaN. The
`level` field of a refined dump is left out.

Usage: compare_fields.py A.h5 B.h5 [--tolerance T]   (T relative to each field's largest
magnitude; 0, the default, asks for equality bit for bit). Exit 1 on any difference beyond T,
listing each field that differs and by how much.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pbx_fields  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--tolerance", type=float, default=0.0)
    args = parser.parse_args()
    fa, ia = pbx_fields.read_fields(args.a)
    fb, ib = pbx_fields.read_fields(args.b)
    for f in (fa, fb):  # the patches' level is the mesh's, not the solution's
        f.pop("level", None)
    if ia["time"] != ib["time"]:
        raise SystemExit(f"the dumps are at different times: {ia['time']} and {ib['time']} s")
    if sorted(fa) != sorted(fb):
        raise SystemExit(f"the dumps hold different fields: {sorted(set(fa) ^ set(fb))}")
    differ = []
    for name in sorted(fa):
        a, b = fa[name], fb[name]
        if a.shape != b.shape:
            raise SystemExit(f"{name}: grids of {a.shape} and {b.shape} cells")
        nan_a, nan_b = np.isnan(a), np.isnan(b)
        if np.any(nan_a != nan_b):
            differ.append(f"{name}: defined on different cells ({int(np.sum(nan_a != nan_b))} of them)")
            continue
        scale = float(np.max(np.abs(np.where(nan_a, 0, a)), initial=0))
        gap = float(np.max(np.abs(np.where(nan_a, 0, a - b)), initial=0))
        if gap > args.tolerance * scale:
            differ.append(f"{name}: largest difference {gap:.3e} (largest value {scale:.3e})")
    cells = next(iter(fa.values())).size
    if differ:
        print("\n".join(differ))
        raise SystemExit(f"{len(differ)} of {len(fa)} fields differ beyond {args.tolerance}")
    print(f"{len(fa)} fields on {cells} cells at t = {ia['time']} s agree"
          + (" bit for bit" if args.tolerance == 0 else f" within {args.tolerance}"))


if __name__ == "__main__":
    main()
