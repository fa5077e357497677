"""Reading pbxshock patch files (fields_*.h5, checkpoint_*.h5) into global NumPy arrays.

Shared by the plotting scripts. Each patch is placed by its logical location. A refined mesh
(patches on several levels) is resampled onto the uniform grid of its finest level: a coarse
cell fills the 2^(L - level) finer cells per axis it covers with its own value (piecewise
constant, which keeps every integral), so plots and probes read it as a uniform dump.
"""
import h5py
import numpy as np


def read_fields(path):
    """Returns (fields, info): fields maps name -> array (nz, ny, nx) on the finest level's
    grid; info holds time, step, x, y, z (cell centres) and level (the level of each cell's
    patch, same shape as a field)."""
    with h5py.File(path, "r") as f:
        loc = f["patches/logical_location"][...].astype(np.int64)
        x0 = f["patches/x0"][...]
        dx = f["patches/dx"][...]
        level = f["patches/level"][...].astype(np.int64)
        dim = int(f.attrs["dimensions"][0]) if "dimensions" in f.attrs else 3
        n = [int(v) for v in f.attrs["patch_cells"]]
        finest = int(level.max())
        # Per patch and axis: how many finest cells one of its cells spans (1 beyond dim).
        factor = np.ones((len(level), 3), dtype=np.int64)
        for d in range(dim):
            factor[:, d] = 2 ** (finest - level)
        # The finest grid: every patch's upper corner on it, the largest per axis.
        npatch = ((loc + 1) * factor).max(axis=0)
        shape = (npatch[2] * n[2], npatch[1] * n[1], npatch[0] * n[0])

        def place(out, p, values):
            fx, fy, fz = (int(factor[p, d]) for d in range(3))
            i, j, k = (int(loc[p, d]) * n[d] * int(factor[p, d]) for d in range(3))
            block = np.repeat(np.repeat(np.repeat(values, fz, axis=0), fy, axis=1), fx, axis=2)
            out[k:k + block.shape[0], j:j + block.shape[1], i:i + block.shape[2]] = block

        fields = {}
        for name, data in f["fields"].items():
            out = np.empty(shape)
            a = data[...]
            for p in range(a.shape[0]):
                place(out, p, a[p])
            fields[name] = out
        levels = np.empty(shape, dtype=np.int64)
        for p in range(len(level)):
            place(levels, p, np.full((n[2], n[1], n[0]), level[p], dtype=np.int64))
        info = {"time": float(f.attrs["time"]), "step": int(f.attrs["step"]), "level": levels}
        lo = x0.min(axis=0)
        fine = int(np.argmax(level))  # a patch of the finest level gives the finest spacing
        for d, axis in enumerate("xyz"):
            info[axis] = lo[d] + (np.arange(shape[2 - d]) + 0.5) * dx[fine, d]
    return fields, info
