#!/usr/bin/python3
"""Opens a pbxshock XDMF sidecar with ParaView's XDMF (Xdmf2) reader and checks that every
field arrives with the same range and the same values as in the HDF5 file (read independently
with h5py), and that it holds every patch's cells at its size (on a refined mesh: every
level's). Values are compared as sorted lists over all cells, because ParaView's block order
need not be the file's patch order.
Exit 0 when they agree, 1 when not. Needs Debian's python3-paraview.

usage: check_xdmf_paraview.py fields_NNNNNN.xmf
"""
import os
import sys

import h5py
import numpy as np
from paraview.simple import XDMFReader, servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_fields import read_fields  # noqa: E402

xmf = sys.argv[1]
reader = XDMFReader(FileNames=[xmf])
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
ranges, values, cells, extents = {}, {}, 0, []
it = data.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    block = it.GetCurrentDataObject()
    cells += block.GetNumberOfCells()
    b = block.GetBounds()
    extents.append([b[1] - b[0], b[3] - b[2], b[5] - b[4]])
    cd = block.GetCellData()
    for a in range(cd.GetNumberOfArrays()):
        lo, hi = cd.GetArray(a).GetRange()
        name = cd.GetArrayName(a)
        old = ranges.get(name, (np.inf, -np.inf))
        ranges[name] = (min(old[0], lo), max(old[1], hi))
        values.setdefault(name, []).append(vtk_to_numpy(cd.GetArray(a)).ravel())
    it.GoToNextItem()
h5 = os.path.splitext(xmf)[0] + ".h5"
fields, _ = read_fields(h5)  # on a refined mesh resampled to its finest grid: same ranges
with h5py.File(h5, "r") as f:
    leaf_cells = next(iter(f["fields"].values())).size  # every patch's interior, every level
    file_values = {name: np.sort(d[...].ravel()) for name, d in f["fields"].items()}
    n = np.array(f.attrs["patch_cells"], dtype=float)
    patch_sizes = f["patches/dx"][...] * n
# Every patch at its level's size: the extents of the grids ParaView built against n * dx per
# patch from the file. ParaView lays a 2D CoRectMesh in its y-z plane, so each patch's nonzero
# extents are compared, sorted, as a list over the patches.
dim = int(np.count_nonzero(n > 1))
def patch_list(sizes):
    return sorted(tuple(np.round(sorted(e for e in row if e > 0), 12)) for row in sizes)
grid_sizes = patch_list(extents)
file_sizes = patch_list(patch_sizes[:, :dim])
sizes_ok = len(grid_sizes) == len(file_sizes) and all(
    len(a) == len(b) and np.allclose(a, b, rtol=1e-9) for a, b in zip(grid_sizes, file_sizes))
print(f"patch sizes {'match' if sizes_ok else 'DIFFER'} ({len(extents)} patches)")
ok = cells == leaf_cells and set(ranges) == set(fields) and sizes_ok
print(f"ParaView read {cells} cells, fields {sorted(ranges)}")
for name, v in fields.items():
    # Per-material fields are NaN outside their material; ParaView's range skips NaN.
    got = ranges.get(name, (np.nan, np.nan))
    lo, hi = np.nanmin(v), np.nanmax(v)
    match = np.allclose(got, (lo, hi), rtol=1e-12, atol=0)
    # Every cell's value (sorted, NaN last in both): the file's own patches, not resampled.
    read = np.sort(np.concatenate(values.get(name, [np.empty(0)])))
    expected = file_values.get(name, np.empty(0))
    same_values = read.shape == expected.shape and np.allclose(read, expected, rtol=1e-12, atol=0, equal_nan=True)
    ok = ok and match and same_values
    print(f"  {name:26s} ParaView [{got[0]:.10g}, {got[1]:.10g}]  HDF5 [{lo:.10g}, {hi:.10g}]  "
          f"{'ok' if match else 'DIFFER'}, {read.size} values {'ok' if same_values else 'DIFFER'}")
print("MATCH" if ok else "DIFFER")
sys.exit(0 if ok else 1)
