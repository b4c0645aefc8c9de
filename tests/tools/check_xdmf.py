#!/usr/bin/env python3
"""Checks the XDMF sidecar of a packing state (docs/format.md, "XDMF sidecar") without a viewer:
the XML parses, the grid is the particles of the state (a Polyvertex topology with one vertex per
particle, XYZ geometry), and every DataItem names a dataset of the state that exists with the
stated shape and number type. With --fields, the contact count and per-particle stress must be
there too. Prints one line per problem and exits 1 if there is any.

    check_xdmf.py STATE.xdmf [--fields]
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

EXPECTED = {  # attribute name -> (dataset, AttributeType, components per particle)
    "radius": ("/particles/radius", "Scalar", None),
    "mass": ("/particles/mass", "Scalar", None),
    "id": ("/particles/id", "Scalar", None),
    "velocity": ("/particles/velocity", "Vector", 3),
    "contacts": ("/particles/contacts", "Scalar", None),
    "stress": ("/particles/stress", "Tensor", 9),
}
FIELDS = ("contacts", "stress")


def problems_of(sidecar, need_fields=False):
    problems = []
    try:
        root = ET.parse(sidecar).getroot()
    except (ET.ParseError, OSError) as e:
        return [f"{sidecar}: not readable XML: {e}"]
    grids = root.findall("./Domain/Grid")
    if root.tag != "Xdmf" or len(grids) != 1:
        return [f"{sidecar}: expected <Xdmf><Domain> with one <Grid>, found {len(grids)}"]
    grid = grids[0]
    folder = os.path.dirname(os.path.abspath(sidecar))
    n = None

    def dataset_of(item, where):
        """The h5py dataset an HDF DataItem names, after checking its shape and type."""
        nonlocal n
        if item.get("Format") != "HDF":
            problems.append(f"{sidecar}: {where}: Format {item.get('Format')!r}, expected 'HDF' "
                            "(the sidecar copies no data)")
            return None
        file_name, _, dataset = item.text.strip().partition(":")
        path = os.path.join(folder, file_name)
        if not os.path.exists(path):
            problems.append(f"{sidecar}: {where}: the file {file_name!r} does not exist")
            return None
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") not in ("packing-state", b"packing-state"):
                problems.append(f"{sidecar}: {where}: {file_name} is not a packing state")
                return None
            if dataset not in f:
                problems.append(f"{sidecar}: {where}: {file_name} has no dataset {dataset}")
                return None
            d = f[dataset]
            n = f["particles/radius"].shape[0]
            stated = tuple(int(x) for x in item.get("Dimensions", "").split())
            if stated != d.shape:
                problems.append(f"{sidecar}: {where}: Dimensions {stated}, but {dataset} has "
                                f"shape {d.shape}")
            kind = {"Float": "f", "Int": "i"}.get(item.get("NumberType"))
            if kind != d.dtype.kind or int(item.get("Precision", "4")) != d.dtype.itemsize:
                problems.append(f"{sidecar}: {where}: NumberType {item.get('NumberType')} "
                                f"Precision {item.get('Precision')}, but {dataset} is {d.dtype}")
            return d.shape

    topology = grid.find("Topology")
    geometry = grid.find("Geometry")
    if topology is None or topology.get("TopologyType") != "Polyvertex":
        problems.append(f"{sidecar}: expected a Polyvertex Topology")
    if geometry is None or geometry.get("GeometryType") != "XYZ" or geometry.find("DataItem") is None:
        problems.append(f"{sidecar}: expected an XYZ Geometry with one DataItem")
    else:
        shape = dataset_of(geometry.find("DataItem"), "Geometry")
        if shape is not None and shape != (n, 3):
            problems.append(f"{sidecar}: Geometry: shape {shape}, expected ({n}, 3)")
    if topology is not None:
        if topology.get("NumberOfElements") != str(n) or topology.get("NodesPerElement") != "1":
            problems.append(f"{sidecar}: Topology: NumberOfElements {topology.get('NumberOfElements')}"
                            f" NodesPerElement {topology.get('NodesPerElement')}, expected {n} 1")
        item = topology.find("DataItem")
        if item is not None and dataset_of(item, "Topology") not in ((n,), None):
            problems.append(f"{sidecar}: Topology: expected one vertex per particle")
    found = {}
    for attribute in grid.findall("Attribute"):
        name = attribute.get("Name")
        where = f"Attribute {name!r}"
        if name not in EXPECTED:
            problems.append(f"{sidecar}: unexpected {where}")
            continue
        dataset, kind, components = EXPECTED[name]
        item = attribute.find("DataItem")
        if attribute.get("AttributeType") != kind or attribute.get("Center") != "Node":
            problems.append(f"{sidecar}: {where}: expected AttributeType {kind}, Center Node")
        if item is None or item.text.strip().partition(":")[2] != dataset:
            problems.append(f"{sidecar}: {where}: expected a DataItem pointing at {dataset}")
            continue
        shape = dataset_of(item, where)
        expected = (n,) if components is None else (n, components)
        if shape is not None and shape != expected:
            problems.append(f"{sidecar}: {where}: shape {shape}, expected {expected}")
        found[name] = shape
    required = [a for a in EXPECTED if a not in FIELDS or need_fields]
    for name in required:
        if name not in found:
            problems.append(f"{sidecar}: no Attribute {name!r}")
    return problems


def main():
    args = [a for a in sys.argv[1:] if a != "--fields"]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    problems = problems_of(args[0], "--fields" in sys.argv[1:])
    for p in problems:
        print("check_xdmf:", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
