#!/usr/bin/env python3
"""Checks pbx_fields.read_fields on a refined dump cell by cell against the patches it read.

For every patch cell, the finest-grid cells it covers are found from the cell's physical
bounds (the patch's x0 and dx, not its logical location, which is what read_fields places
by), and each must hold the cell's value exactly, the cell's level, and a centre inside the
cell (checked for all cells of a patch at once, as arrays). Every finest cell must be covered exactly once, and each field's integral (value times
cell volume, over the cells where it is defined: a per-material field is NaN outside its
material) must equal the patches' to round-off (1e-12 relative: a sum of some 1e4 terms
of one sign in double precision).

Usage: check_pbx_fields.py fields_000001.h5 [more dumps]; exit 1 on the first failure.
"""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pbx_fields  # noqa: E402


def check(path):
    fields, info = pbx_fields.read_fields(path)
    with h5py.File(path, "r") as f:
        x0 = f["patches/x0"][...]
        dx = f["patches/dx"][...]
        level = f["patches/level"][...].astype(np.int64)
        dim = int(f.attrs["dimensions"][0]) if "dimensions" in f.attrs else 3
        n = [int(v) for v in f.attrs["patch_cells"]]
        raw = {name: data[...] for name, data in f["fields"].items()}
    fine = dx[int(np.argmax(level))]
    lo = x0.min(axis=0)
    shape = next(iter(fields.values())).shape
    covered = np.zeros(shape, dtype=np.int64)
    cells = 0
    for p in range(len(level)):
        # Per axis: where the patch starts on the finest grid, and how many finest cells one of
        # its cells spans, both from its physical origin and spacing (whole numbers, or fail).
        start, span = [0, 0, 0], [1, 1, 1]
        for d in range(dim):
            a = (x0[p, d] - lo[d]) / fine[d]
            f_ = dx[p, d] / fine[d]
            if abs(a - round(a)) > 1e-6 or abs(f_ - round(f_)) > 1e-6:
                raise SystemExit(f"{path}: patch {p} is not aligned with the finest grid along axis {d}")
            start[d], span[d] = int(round(a)), int(round(f_))
        block = tuple(slice(start[d], start[d] + n[d] * span[d]) for d in (2, 1, 0))
        covered[block] += 1
        cells += n[0] * n[1] * n[2]
        # Each cell's finest cells: one (n_z, f_z, n_y, f_y, n_x, f_x) view of the block.
        def cells_of(a):
            return a[block].reshape(n[2], span[2], n[1], span[1], n[0], span[0])
        if np.any(cells_of(info["level"]) != level[p]):
            raise SystemExit(f"{path}: patch {p}: some cell's level is not {level[p]}")
        for d, axis in enumerate("xyz"[:dim]):
            centres = info[axis][start[d]:start[d] + n[d] * span[d]].reshape(n[d], span[d])
            lo_d = x0[p, d] + np.arange(n[d])[:, None] * dx[p, d]
            if np.any(centres <= lo_d) or np.any(centres >= lo_d + dx[p, d]):
                raise SystemExit(f"{path}: patch {p}: {axis} centres outside their cells")
        for name, values in raw.items():
            got = cells_of(fields[name])
            want = values[p][:, None, :, None, :, None]
            same = (got == want) | (np.isnan(got) & np.isnan(want))
            if not np.all(same):
                k, _, j, _, i, _ = (int(v[0]) for v in np.nonzero(~same))
                raise SystemExit(f"{path}: patch {p} cell {(i, j, k)}: {name} {got[k, :, j, :, i, :].ravel()[:4]} "
                                 f"!= {values[p, k, j, i]}")
    if covered.min() != 1 or covered.max() != 1:
        raise SystemExit(f"{path}: finest cells covered between {covered.min()} and {covered.max()} times")
    fine_volume = np.prod(fine[:dim])
    for name, values in raw.items():
        volume = np.prod(dx[:, :dim], axis=1)
        patches = float(np.sum(np.nansum(values.reshape(len(level), -1), axis=1) * volume))
        resampled = float(np.nansum(fields[name]) * fine_volume)
        scale = float(np.sum(np.nansum(np.abs(values).reshape(len(level), -1), axis=1) * volume))
        if abs(patches - resampled) > 1e-12 * max(scale, 1e-300):
            raise SystemExit(f"{path}: integral of {name}: patches {patches} resampled {resampled}")
    levels = sorted(set(level.tolist()))
    print(f"{path}: {len(level)} patches on levels {levels}, {cells} cells, {len(raw)} fields "
          f"resampled onto {shape[2]} x {shape[1]} x {shape[0]}: every cell and integral matches")
    return len(levels)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    most = max(check(p) for p in sys.argv[1:])
    if most < 2:
        raise SystemExit("no dump given has more than one level: the check would test nothing")
