#!/usr/bin/python3
"""What ParaView's and VisIt's XDMF readers need of a snapshot's sidecar: the file
parses (xml.etree), has one Polyvertex grid per particle group of the HDF5 file, and
every DataItem names an existing dataset of that file with the declared dimensions,
number type and precision; every dataset of a group is reachable from its grid (SWIFT's
plural names are hard links to the same data and need no entry of their own).

XDMF 3 model (xdmf.org, "XDMF Model and Format"): DataItem NumberType Float | Int |
UInt | Char | UChar with Precision in bytes; Format="HDF" text is FILE:/PATH.

usage: check_xdmf.py SNAPSHOT.xmf   (or import it and call check(path))"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

# XDMF NumberType -> numpy dtype kind (Char is a signed byte, UChar an unsigned one).
KINDS = {"Float": "f", "Int": "i", "UInt": "u", "Char": "i", "UChar": "u"}


def target(item):
    """(file name, dataset path) of a DataItem's FILE:/PATH text."""
    return item.text.strip().split(":", 1)


def check_item(item, folder, n_rows, f_name, f):
    """Problems of one DataItem (an empty list when ParaView can read it)."""
    errors = []
    if item.get("Format") != "HDF":
        return [f"DataItem {item.text}: Format {item.get('Format')}, not HDF"]
    file_name, path = target(item)
    if file_name != f_name or not os.path.exists(os.path.join(folder, file_name)):
        return [f"{item.text.strip()}: names {file_name}, not the snapshot {f_name} beside it"]
    if path not in f or not isinstance(f[path], h5py.Dataset):
        return [f"{path} is not a dataset of {file_name}"]
    d = f[path]
    dims = tuple(int(x) for x in item.get("Dimensions").split())
    if d.shape != dims:
        errors.append(f"{path}: shape {d.shape} but XDMF says {dims}")
    if dims[0] != n_rows:
        errors.append(f"{path}: {dims[0]} rows but the grid has {n_rows} elements")
    number_type, precision = item.get("NumberType", "Float"), int(item.get("Precision", "4"))
    if KINDS.get(number_type) != d.dtype.kind or precision != d.dtype.itemsize:
        errors.append(f"{path}: stored as {d.dtype} but XDMF says {number_type} {precision}")
    return errors


def check_grid(grid, folder, f_name, f, header):
    """Problems of one particle group's grid."""
    name = grid.get("Name")
    errors, reached = [], []
    if name not in f or not name.startswith("PartType"):
        return [f"grid {name}: no such particle group in {f_name}"]
    n = int(header.attrs["NumPart_ThisFile"][int(name[len("PartType"):])])
    topology = grid.find("Topology")
    if topology is None or topology.get("TopologyType") != "Polyvertex":
        errors.append(f"{name}: no Polyvertex topology")
    elif int(topology.get("NumberOfElements")) != n:
        errors.append(f"{name}: {topology.get('NumberOfElements')} elements, "
                      f"Header/NumPart_ThisFile says {n}")
    time = grid.find("Time")
    if time is None or float(time.get("Value")) != float(header.attrs["Time"][0]):
        errors.append(f"{name}: Time is not Header/Time")
    geometry = grid.find("Geometry")
    if geometry is None or geometry.get("GeometryType") != "XYZ":
        errors.append(f"{name}: no XYZ Geometry")
    elif geometry.find("DataItem") is None or \
            target(geometry.find("DataItem"))[1] != f"/{name}/Coordinates":
        errors.append(f"{name}: the Geometry is not /{name}/Coordinates")
    for attribute in grid.findall("Attribute"):
        item = attribute.find("DataItem")
        columns = item.get("Dimensions").split()[1:] if item is not None else []
        kind = "Vector" if columns == ["3"] else "Scalar" if not columns else None
        if attribute.get("AttributeType") != kind or attribute.get("Center") != "Node":
            errors.append(f"{name}/{attribute.get('Name')}: {attribute.get('AttributeType')} "
                          f"on {attribute.get('Center')} for {columns or 'one'} column(s)")
    for item in grid.iter("DataItem"):
        problems = check_item(item, folder, n, f_name, f)
        errors += problems
        if not problems:
            reached.append(f[target(item)[1]].id)
    for key, d in f[name].items():
        if isinstance(d, h5py.Dataset) and not any(d.id == r for r in reached):
            errors.append(f"/{name}/{key} is not in the XDMF file (ParaView would not show it)")
    return errors


def check(xmf):
    """(problems, number of DataItems) of the sidecar `xmf` and the snapshot it names."""
    root = ET.parse(xmf).getroot()  # raises on malformed XML
    errors = []
    if root.tag != "Xdmf" or root.get("Version") != "3.0":
        errors.append(f"root is {root.tag} version {root.get('Version')}")
    grids = root.findall("Domain/Grid")
    items = list(root.iter("DataItem"))
    if not items:
        return errors + ["no DataItem"], 0
    folder = os.path.dirname(xmf)
    f_name = target(items[0])[0]
    with h5py.File(os.path.join(folder, f_name), "r") as f:
        header = f["Header"]
        counts = header.attrs["NumPart_ThisFile"]
        expected = {f"PartType{k}" for k in range(len(counts)) if f"PartType{k}" in f}
        if {g.get("Name") for g in grids} != expected or len(grids) != len(expected):
            errors.append(f"grids {[g.get('Name') for g in grids]}, groups {sorted(expected)}")
        for grid in grids:
            errors += check_grid(grid, folder, f_name, f, header)
    return errors, len(items)


if __name__ == "__main__":
    problems, count = check(sys.argv[1])
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print(f"{sys.argv[1]}: {count} DataItems, all present")
