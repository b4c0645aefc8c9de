"""Run by pvpython (paraview_open.sh): opens a state's XDMF sidecar headless, as ParaView does,
and checks that it comes in as N points with the particle arrays of the state.

    pvpython paraview_open.py STATE.xdmf STATE.h5
"""
import sys

import h5py
from paraview import servermanager
from paraview.simple import OpenDataFile

sidecar, state = sys.argv[1], sys.argv[2]
with h5py.File(state, "r") as f:
    radius = f["particles/radius"][:]
reader = OpenDataFile(sidecar)
if reader is None:
    sys.exit(f"paraview_open: ParaView has no reader for {sidecar}")
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
while data.IsA("vtkMultiBlockDataSet"):
    data = data.GetBlock(0)
problems = []
if data.GetNumberOfPoints() != len(radius):
    problems.append(f"{data.GetNumberOfPoints()} points, expected {len(radius)}")
points = data.GetPointData()
for name, components in (("radius", 1), ("velocity", 3), ("contacts", 1), ("stress", 9)):
    array = points.GetArray(name)
    if array is None:
        problems.append(f"no point array {name!r}")
    elif array.GetNumberOfComponents() != components:
        problems.append(f"{name}: {array.GetNumberOfComponents()} components, expected {components}")
array = points.GetArray("radius")
if array is not None and any(array.GetValue(i) != radius[i] for i in range(len(radius))):
    problems.append("radius differs from the state's /particles/radius")
for p in problems:
    print(f"paraview_open: {sidecar}: {p}", file=sys.stderr)
sys.exit(1 if problems else 0)
