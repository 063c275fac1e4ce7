#!/usr/bin/python3
"""The XDMF sidecar parses (xml.etree) and every DataItem references an
existing dataset of the HDF5 file with the declared dimensions.

usage: check_xdmf.py SNAPSHOT.xmf"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

xmf = sys.argv[1]
root = ET.parse(xmf).getroot()  # raises on malformed XML
errors = []
if root.tag != "Xdmf" or root.get("Version") != "3.0":
    errors.append(f"root is {root.tag} version {root.get('Version')}")
grids = root.findall("Domain/Grid")
if not grids:
    errors.append("no Grid")
count = 0
for grid in grids:  # one per particle type
    topology = grid.find("Topology")
    if topology is None or topology.get("TopologyType") != "Polyvertex":
        errors.append(f"{grid.get('Name')}: no Polyvertex topology")
        continue
    if grid.find("Geometry/DataItem") is None:
        errors.append(f"{grid.get('Name')}: no Geometry DataItem")
    n = int(topology.get("NumberOfElements"))
    for item in grid.iter("DataItem"):
        count += 1
        file_name, path = item.text.strip().split(":", 1)
        h5 = os.path.join(os.path.dirname(xmf), file_name)
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        with h5py.File(h5, "r") as f:
            if path not in f:
                errors.append(f"{path} missing from {file_name}")
            elif f[path].shape != dims:
                errors.append(f"{path}: shape {f[path].shape} but XDMF says {dims}")
            elif dims[0] != n:
                errors.append(f"{path}: {dims[0]} rows but {n} elements")
if count < 5:
    errors.append(f"only {count} DataItems")
if errors:
    print("\n".join(errors))
    sys.exit(1)
print(f"{xmf}: {count} DataItems, all present")
