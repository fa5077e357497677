#!/usr/bin/python3
"""Opens a pbxshock XDMF sidecar with ParaView's XDMF (Xdmf2) reader and checks that every
field arrives with the same range as in the HDF5 file (read independently with h5py).
Exit 0 when they agree, 1 when not. Needs Debian's python3-paraview.

usage: check_xdmf_paraview.py fields_NNNNNN.xmf
"""
import os
import sys

import numpy as np
from paraview.simple import XDMFReader, servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pbx_fields import read_fields  # noqa: E402

xmf = sys.argv[1]
reader = XDMFReader(FileNames=[xmf])
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
ranges, cells = {}, 0
it = data.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    block = it.GetCurrentDataObject()
    cells += block.GetNumberOfCells()
    cd = block.GetCellData()
    for a in range(cd.GetNumberOfArrays()):
        lo, hi = cd.GetArray(a).GetRange()
        name = cd.GetArrayName(a)
        old = ranges.get(name, (np.inf, -np.inf))
        ranges[name] = (min(old[0], lo), max(old[1], hi))
    it.GoToNextItem()
fields, _ = read_fields(os.path.splitext(xmf)[0] + ".h5")
ok = cells == next(iter(fields.values())).size and set(ranges) == set(fields)
print(f"ParaView read {cells} cells, fields {sorted(ranges)}")
for name, v in fields.items():
    got = ranges.get(name, (np.nan, np.nan))
    match = np.allclose(got, (v.min(), v.max()), rtol=1e-12, atol=0)
    ok = ok and match
    print(f"  {name:26s} ParaView [{got[0]:.10g}, {got[1]:.10g}]  HDF5 [{v.min():.10g}, {v.max():.10g}]  {'ok' if match else 'DIFFER'}")
print("MATCH" if ok else "DIFFER")
sys.exit(0 if ok else 1)
