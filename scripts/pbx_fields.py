"""Reading pbxshock patch files (fields_*.h5, checkpoint_*.h5) into global NumPy arrays.

Shared by the plotting scripts. Only base-level (uniform) meshes are assembled here; each
patch is placed by its logical location.
"""
import h5py
import numpy as np


def read_fields(path):
    """Returns (fields, info): fields maps name -> array (nz, ny, nx); info holds time, x, y, z."""
    with h5py.File(path, "r") as f:
        loc = f["patches/logical_location"][...]
        x0 = f["patches/x0"][...]
        dx = f["patches/dx"][...]
        level = f["patches/level"][...]
        if np.any(level != level[0]):
            raise ValueError(f"{path}: several refinement levels; this reader handles one")
        n = [int(v) for v in f.attrs["patch_cells"]]
        npatch = loc.max(axis=0) + 1
        shape = (npatch[2] * n[2], npatch[1] * n[1], npatch[0] * n[0])
        fields = {}
        for name, data in f["fields"].items():
            out = np.empty(shape)
            a = data[...]
            for p in range(a.shape[0]):
                i, j, k = (int(loc[p, d]) * n[d] for d in range(3))
                out[k:k + n[2], j:j + n[1], i:i + n[0]] = a[p]
            fields[name] = out
        info = {"time": float(f.attrs["time"]), "step": int(f.attrs["step"])}
        lo = x0.min(axis=0)
        for d, axis in enumerate("xyz"):
            info[axis] = lo[d] + (np.arange(shape[2 - d]) + 0.5) * dx[0, d]
    return fields, info
