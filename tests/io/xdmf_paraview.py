#!/usr/bin/python3
"""ParaView opens a snapshot through its XDMF sidecar: for short runs of gas in 1D, 2D
and 3D, of gas with self-gravity, of dark matter alone and of gas with dark matter in
one file, every .xmf written passes check_xdmf.check (one Polyvertex grid per particle
group, every DataItem an existing dataset with the stated dimensions, number type and
precision, every dataset reachable), and holds the fields the run has.

ParaView itself is not used: Debian's package needs about 700 MB more here (Qt,
OpenMPI, GDAL), so the sidecar is checked against the XDMF model its reader follows.

usage: xdmf_paraview.py SPHS WORK_DIR REPO_DIR"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check_xdmf  # noqa: E402

SPHS, WORK, REPO = (Path(a).resolve() for a in sys.argv[1:4])
GAS = {"Coordinates", "Velocities", "Masses", "ParticleIDs", "SmoothingLength",
       "SmoothingLengths", "InternalEnergy", "Density", "Pressure", "Entropy", "TimeBin"}
GRAVITY = {"Potential", "GravitationalAcceleration"}
DARK_MATTER = {"Coordinates", "Velocities", "Masses", "ParticleIDs", "TimeBin"}

MIXED_PARAMS = """InternalUnitSystem:
  UnitMass_in_cgs: 1.4982844642883897e7   # G = 1 with unit lengths and velocities
  UnitLength_in_cgs: 1
  UnitVelocity_in_cgs: 1
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
InitialConditions:
  file_name: mixed.hdf5
  periodic: 0
SPH:
  scheme: classic
  kernel: cubic
Gravity:
  max_physical_DM_softening: 0.05
  max_physical_baryon_softening: 0.05
TimeIntegration:
  time_end: 0.002
  dt_max: 0.001
Snapshots:
  basename: mixed
"""


def run(folder, *args):
    p = subprocess.run([SPHS, *args], cwd=folder, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, f"sphs {' '.join(args)}: {p.stderr}"


def example(folder, name, *overrides):
    """A few steps of examples/NAME, snapshots at the start and the end in `folder`."""
    args = ["run", str(REPO / "examples" / name / "params.yml"), "--threads", "1",
            "-P", "Snapshots:subdir=.", "-P", "Snapshots:delta_time=0"]
    for o in overrides:
        args += ["-P", o]
    run(folder, *args)


def write_mixed_ic(path, side=5):
    """Gas and dark matter on two interleaved lattices in a closed unit box."""
    q = (np.arange(side) + 0.5) / side
    lattice = np.stack(np.meshgrid(q, q, q, indexing="ij"), -1).reshape(-1, 3)
    n = len(lattice)
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        h.attrs["BoxSize"] = [1.0, 1.0, 1.0]
        h.attrs["Dimension"] = 3
        h.attrs["NumPart_ThisFile"] = [n, n, 0, 0, 0, 0]
        h.attrs["NumPart_Total"] = [n, n, 0, 0, 0, 0]
        h.attrs["MassTable"] = [0.0, 1.0 / n, 0, 0, 0, 0]
        gas, dm = f.create_group("PartType0"), f.create_group("PartType1")
        gas["Coordinates"], dm["Coordinates"] = lattice, lattice + 0.25 / side
        gas["Velocities"], dm["Velocities"] = np.zeros((n, 3)), np.zeros((n, 3))
        gas["Masses"] = np.full(n, 1.0 / n)
        gas["InternalEnergy"] = np.full(n, 0.1)
        gas["ParticleIDs"], dm["ParticleIDs"] = np.arange(1, n + 1), np.arange(n + 1, 2 * n + 1)


CASES = {
    "sod_1d": (lambda d: example(d, "sod_1d", "Scene:particles_per_side=40",
                                 "TimeIntegration:time_end=0.004"), 1, {"PartType0": GAS}),
    "sedov_2d": (lambda d: example(d, "sedov_2d", "Scene:particles_per_side=12",
                                   "TimeIntegration:time_end=5e-4"), 2, {"PartType0": GAS}),
    "sedov_3d": (lambda d: example(d, "sedov_3d", "Scene:particles_per_side=8",
                                   "TimeIntegration:time_end=5e-4"), 3, {"PartType0": GAS}),
    "evrard_3d": (lambda d: example(d, "evrard_3d", "Scene:particles=300",
                                    "TimeIntegration:time_end=0.02"), 3,
                  {"PartType0": GAS | GRAVITY}),
    "plummer_3d": (lambda d: example(d, "plummer_3d", "Scene:particles=300",
                                     "TimeIntegration:time_end=0.02"), 3,
                   {"PartType1": DARK_MATTER | GRAVITY}),
    "gas_and_dark_matter": (lambda d: (write_mixed_ic(d / "mixed.hdf5"),
                                       (d / "mixed.yml").write_text(MIXED_PARAMS),
                                       run(d, "run", "mixed.yml", "--threads", "1")), 3,
                            {"PartType0": GAS | GRAVITY, "PartType1": DARK_MATTER | GRAVITY}),
}


def check_case(name, make, dimension, fields):
    folder = WORK / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    make(folder)
    sidecars = sorted(folder.glob("*.xmf"))
    snapshots = sorted(p for p in folder.glob("*_[0-9][0-9][0-9][0-9].hdf5"))
    errors = [] if len(sidecars) >= 2 and len(sidecars) == len(snapshots) else \
        [f"{len(sidecars)} .xmf files for {len(snapshots)} snapshots"]
    for xmf in sidecars:
        problems, _ = check_xdmf.check(str(xmf))
        errors += [f"{xmf.name}: {p}" for p in problems]
        with h5py.File(xmf.with_suffix(".hdf5"), "r") as f:
            if int(f["Header"].attrs["Dimension"][0]) != dimension:
                errors.append(f"{xmf.name}: Header/Dimension is not {dimension}")
            for group, wanted in fields.items():
                missing = wanted - set(f[group]) if group in f else {group}
                if missing:
                    errors.append(f"{xmf.name}: {group} lacks {sorted(missing)}")
    print(f"{name}: {len(sidecars)} sidecars, {'ok' if not errors else 'FAILED'}")
    return errors


def check_the_checker(xmf):
    """Each defect ParaView would trip on, written into a copy of a good sidecar, is found."""
    good = xmf.read_text()
    defects = {
        "number type": ('NumberType="Int" Precision="8"', 'NumberType="Float" Precision="8"'),
        "precision": ('NumberType="Char" Precision="1"', 'NumberType="Char" Precision="4"'),
        "dimensions": (f'Dimensions="{125} 3"', f'Dimensions="{124} 3"'),
        "missing dataset": ("/PartType1/Masses<", "/PartType1/Mass<"),
        "missing grid": ('<Grid Name="PartType1"', '<Grid Name="PartType7"'),
        "centre": ('"Density" AttributeType="Scalar" Center="Node"',
                   '"Density" AttributeType="Scalar" Center="Cell"'),
        "dataset left out": (re.search(r' *<Attribute Name="Density".*?</Attribute>\n', good,
                                       re.S).group(0), ""),
    }
    errors = []
    for what, (old, new) in defects.items():
        assert old in good, f"{what}: {old} not in {xmf.name}"
        bad = xmf.with_name("defect.xmf")
        bad.write_text(good.replace(old, new, 1))
        if not check_xdmf.check(str(bad))[0]:
            errors.append(f"check_xdmf misses a defect: {what}")
        bad.unlink()
    return errors


failures = []
for case, (make, dimension, fields) in CASES.items():
    failures += [f"{case}: {e}" for e in check_case(case, make, dimension, fields)]
failures += check_the_checker(WORK / "gas_and_dark_matter" / "mixed_0001.xmf")
if failures:
    print("\n".join(failures))
    sys.exit(1)
