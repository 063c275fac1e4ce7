#!/usr/bin/python3
"""Self-gravity through the real `sphs` executable:

1. a dark-matter cold sphere with a Gravity section: `sphs check` lists the gravity
   module and its tasks (and no hydro); without the section neither appears;
2. `sphs run` collapses it: the snapshots hold Potential (also as Potentials) and
   GravitationalAcceleration for /PartType1, the first one those of the initial
   conditions (a = -G M r / R^3 inside a uniform sphere, to the sampling noise),
   statistics.txt has E_pot < 0 and E_tot conserved to 1% while the sphere falls in;
   the last statistics line and snapshot are those of a longer run at the same time;
3. a restart continues bitwise;
4. bad input gets one line naming the key: a periodic box without
   Gravity:mesh_side_length, an odd mesh, an expansion order out of range.

usage: gravity.py SPHS SCRATCH_DIR
"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sphs, scratch = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
failures = []
L = 4.0
N = 2000
# G = 1 in internal units: cgs with UnitMass = 1 / G_cgs grams.
UNITS = """InternalUnitSystem:
  UnitMass_in_cgs: 1.49828e7
  UnitLength_in_cgs: 1
  UnitVelocity_in_cgs: 1
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
"""


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def write_ic(path):
    rng = np.random.default_rng(7)
    r = rng.uniform(0, 1, N) ** (1 / 3)
    mu = rng.uniform(-1, 1, N)
    phi = rng.uniform(0, 2 * np.pi, N)
    s = np.sqrt(1 - mu * mu)
    pos = np.stack([r * s * np.cos(phi), r * s * np.sin(phi), r * mu], axis=1) + 0.5 * L
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        h.attrs["BoxSize"] = [L, L, L]
        h.attrs["Dimension"] = 3
        h.attrs["NumPart_ThisFile"] = [0, N, 0, 0, 0, 0]
        h.attrs["NumPart_Total"] = [0, N, 0, 0, 0, 0]
        h.attrs["MassTable"] = [0.0, 1.0 / N, 0, 0, 0, 0]
        h.attrs["Time"] = 0.0
        d = f.create_group("PartType1")
        d.create_dataset("Coordinates", data=pos)
        d.create_dataset("Velocities", data=np.zeros((N, 3)))
        d.create_dataset("ParticleIDs", data=1 + np.arange(N))
    return pos


def params(folder, gravity=True, periodic=False, extra="", time_end=0.6, time_bins=None):
    bins = f"  time_bins: {time_bins}\n" if time_bins else ""
    grav = f"""Gravity:
  eta: 0.025
  MAC: adaptive
  epsilon_fmm: 0.001
  max_physical_DM_softening: 0.01
  max_physical_baryon_softening: 0.01
{extra}""" if gravity else ""
    (folder / "params.yml").write_text(f"""{UNITS}InitialConditions:
  file_name: ../ic.hdf5
  periodic: {'true' if periodic else 'false'}
TimeIntegration:
  time_end: {time_end}
  dt_max: 0.01
{bins}Snapshots:
  basename: snap
  delta_time: 0.3
  subdir: output
Statistics:
  delta_time: 0.01
{grav}""")
    return folder / "params.yml"


def run(args, cwd):
    return subprocess.run([sphs, *args], cwd=cwd, capture_output=True, text=True, timeout=600)


pos0 = write_ic(scratch / "ic.hdf5")

# 1. The plan.
for gravity in (True, False):
    folder = scratch / ("plan_grav" if gravity else "plan_none")
    folder.mkdir()
    p = run(["check", str(params(folder, gravity=gravity))], folder)
    check(p.returncode == 0, f"sphs check ({gravity}): {p.stderr.strip()}")
    out = p.stdout + p.stderr
    modules = [l for l in out.splitlines() if "modules:" in l]
    tasks = [l for l in out.splitlines() if "tasks:" in l]
    check(modules and ("gravity" in modules[0]) == gravity, f"modules line {modules}")
    check(tasks and ("grav_m2l" in tasks[0]) == gravity, f"tasks line {tasks}")
    check(tasks and "density" not in tasks[0], f"no hydro tasks: {tasks}")

# 2. The collapse.
folder = scratch / "run"
folder.mkdir()
p = run(["run", str(params(folder)), "--threads", "2"], folder)
check(p.returncode == 0, f"sphs run: {p.stderr.strip()[-300:]}")
snaps = sorted((folder / "output").glob("snap_*.hdf5"))
check(len(snaps) == 3, f"three snapshots, got {[s.name for s in snaps]}")
if snaps:
    with h5py.File(snaps[0], "r") as f:
        g = f["PartType1"]
        for name in ("Potential", "Potentials", "GravitationalAcceleration"):
            check(name in g, f"/PartType1/{name} in the first snapshot")
        if "GravitationalAcceleration" in g:
            ids = g["ParticleIDs"][:] - 1
            x = g["Coordinates"][:] - 0.5 * L
            a = g["GravitationalAcceleration"][:]
            r = np.linalg.norm(pos0[ids] - 0.5 * L, axis=1)
            inner = r < 0.8
            # Uniform sphere: a = -G M r / R^3 (radial); sampling noise of N = 2000.
            radial = np.sum(a * x, axis=1) / np.maximum(np.linalg.norm(x, axis=1), 1e-12)
            ratio = np.median(radial[inner] / -r[inner])
            check(abs(ratio - 1.0) < 0.05, f"initial acceleration -G M r / R^3: ratio {ratio}")
            phi = g["Potential"][:]
            check(np.all(phi < 0), "negative potentials")
stats = np.loadtxt(folder / "statistics.txt")
if stats.ndim == 2 and stats.shape[0] > 10:
    e_pot, e_tot = stats[:, 3], stats[:, 4]
    check(e_pot[0] < 0 and abs(e_pot[0] / (-0.6) - 1) < 0.05,
          f"E_pot(0) = -3 G M^2 / 5 R: {e_pot[0]}")
    drift = np.max(np.abs(e_tot - e_tot[0])) / abs(e_tot[0])
    check(drift < 0.01, f"total energy conserved to 1%: {drift}")
    # Homologous collapse of a cold uniform sphere: R(t) = R cos^2(theta) with
    # t = sqrt(R^3 / 2GM) (theta + sin(theta) cos(theta)); E_kin = (3/5) G M^2 (1/R(t) - 1/R).
    t_end = stats[-1, 0]
    lo, hi = 0.0, np.pi / 2
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if np.sqrt(0.5) * (mid + np.sin(mid) * np.cos(mid)) < t_end else (lo, mid)
    expected = 0.6 * (1 / np.cos(lo) ** 2 - 1)
    check(abs(stats[-1, 1] / expected - 1) < 0.15,
          f"the sphere falls as the homologous collapse: E_kin {stats[-1, 1]} vs {expected}")

# 2b. The last output is the synchronised state: a run's final statistics line and
# snapshot are those a longer run writes at that time (steps dt_max / 2^k in both, so
# both take the same steps and every step ends at t = 0.3).
ends = {}
for time_end in (0.3, 0.4):
    folder = scratch / f"end_{time_end}"
    folder.mkdir()
    p = run(["run", str(params(folder, time_end=time_end, time_bins="dt_max"))], folder)
    check(p.returncode == 0, f"run to {time_end}: {p.stderr.strip()[-300:]}")
    ends[time_end] = folder
if all((f / "statistics.txt").exists() for f in ends.values()):
    short, long = (np.loadtxt(ends[t] / "statistics.txt") for t in (0.3, 0.4))
    at = np.flatnonzero(np.isclose(long[:, 0], short[-1, 0], rtol=1e-12, atol=0))
    # To round-off: a closed step against an opened one less its opening kick.
    check(at.size == 1 and np.allclose(long[at[0], 1:], short[-1, 1:], rtol=1e-10, atol=0),
          f"final statistics line as a longer run's: {short[-1, 1:5]} vs "
          f"{long[at, 1:5] if at.size else 'none'}")
    with h5py.File(ends[0.3] / "output/snap_0001.hdf5", "r") as a, \
         h5py.File(ends[0.4] / "output/snap_0001.hdf5", "r") as b:
        same = np.array_equal(a["PartType1/Velocities"][:], b["PartType1/Velocities"][:])
        check(same and a["Header"].attrs["Time"] == b["Header"].attrs["Time"],
              "final snapshot's velocities as a longer run's at the same time")

# 3. Restart bitwise.
folder = scratch / "restart"
folder.mkdir()
params(folder)
p = run(["run", "params.yml", "--threads", "1", "--steps", "25", "-P", "Restarts:enable=true"],
        folder)
check(p.returncode == 0, f"first half: {p.stderr.strip()[-300:]}")
p = run(["run", "params.yml", "--threads", "2", "--restart", "restart"], folder)
check(p.returncode == 0, f"restart: {p.stderr.strip()[-300:]}")
last = sorted((folder / "output").glob("snap_*.hdf5"))
if snaps and last:
    with h5py.File(snaps[-1], "r") as a, h5py.File(last[-1], "r") as b:
        for name in ("Coordinates", "Velocities", "Potential", "GravitationalAcceleration"):
            same = np.array_equal(a["PartType1"][name][:], b["PartType1"][name][:])
            check(same, f"restart bitwise: {name}")

# 4. Bad input.
for extra, periodic, key in (
    ("", True, "Gravity:mesh_side_length"),
    ("  mesh_side_length: 15\n", True, "Gravity:mesh_side_length"),
    ("  multipole_order: 7\n", False, "multipole_order"),
):
    folder = scratch / f"bad_{len(failures)}_{key.replace(':', '_')}_{periodic}_{len(extra)}"
    folder.mkdir()
    p = run(["run", str(params(folder, periodic=periodic, extra=extra))], folder)
    lines = [l for l in p.stderr.strip().splitlines() if l.strip()]
    check(p.returncode != 0 and len(lines) == 1 and key in lines[-1],
          f"one-line error naming {key}: rc {p.returncode}, {lines}")
    check(not (folder / "output").exists() or not any((folder / "output").iterdir()),
          f"no output written for bad input {key}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("gravity CLI: all checks passed")
