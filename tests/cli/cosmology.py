#!/usr/bin/python3
"""A comoving run through the real `sphs` executable, in SWIFT's cosmological units
(Mpc, km/s, 1e10 Msun): an Einstein-de Sitter box of cold dark matter with a plane-wave
perturbation grows as the Zel'dovich solution, x = q + a s(q), exact for a plane wave
until its sheets cross. The ICs hold peculiar velocities v = a^2 H s; the snapshots,
scheduled in scale factor (Snapshots:scale_factor_first, delta_time as a ratio; the
statistics likewise, with a and z columns), hold
comoving positions, peculiar velocities, Header Scale-factor and Redshift, and a
/Cosmology group. The same ICs in GADGET's convention (h^-1 lengths and masses,
u = v / sqrt(a)) with SWIFT's cleanup keys give the same run. Bad input: a Cosmology section that describes no universe, and
--cosmology without one, get one line.

usage: cosmology.py SPHS SCRATCH_DIR
"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
import halo_profiles  # noqa: E402  (the cgs constants)

sphs, scratch = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


# Internal units Mpc, km/s, 1e10 Msun: G and H0 from the cgs constants sphs uses.
MPC = halo_profiles.MPC
G_CGS = halo_profiles.NEWTON_G
UNIT_MASS = 1e10 * halo_profiles.GM_SUN / G_CGS
G = G_CGS * UNIT_MASS / (MPC * 1e5**2)
UNITS = f"""InternalUnitSystem:
  UnitMass_in_cgs: {UNIT_MASS}
  UnitLength_in_cgs: {MPC}
  UnitVelocity_in_cgs: 1e5
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
"""
h = 0.5
H0 = 100.0 * h  # km/s/Mpc = 1 / unit time
L, side = 64.0, 16
N = side**3
a_begin, a_end = 0.02, 0.2
A = 0.03 * L / (2 * np.pi * a_begin)  # 2 pi A a_end / L = 0.3: no shell crossing
mass = 3 * H0**2 / (8 * np.pi * G) * L**3 / N  # Omega_m = 1


def s_of(q):
    return A * np.sin(2 * np.pi * q / L)


i, j, k = np.meshgrid(np.arange(side), np.arange(side), np.arange(side), indexing="ij")
q = (np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1) + 0.5) * L / side
pos = q.copy()
pos[:, 0] += a_begin * s_of(q[:, 0])
vel = np.zeros_like(pos)
vel[:, 0] = s_of(q[:, 0]) * H0 * np.sqrt(a_begin)  # v = a^2 H s, H = H0 a^-3/2
with h5py.File(scratch / "ic.hdf5", "w") as f:
    hd = f.create_group("Header")
    hd.attrs["BoxSize"] = [L, L, L]
    hd.attrs["Dimension"] = 3
    hd.attrs["NumPart_ThisFile"] = [0, N, 0, 0, 0, 0]
    hd.attrs["NumPart_Total"] = [0, N, 0, 0, 0, 0]
    hd.attrs["MassTable"] = [0.0, mass, 0, 0, 0, 0]
    hd.attrs["Time"] = 0.0
    d = f.create_group("PartType1")
    d.create_dataset("Coordinates", data=pos)
    d.create_dataset("Velocities", data=vel)
    d.create_dataset("ParticleIDs", data=1 + np.arange(N))

COSMOLOGY = f"""Cosmology:
  h: {h}
  a_begin: {a_begin}
  a_end: {a_end}
  Omega_cdm: 1.0
  Omega_b: 0.0
  Omega_lambda: 0.0
"""


def params(folder, cosmology=COSMOLOGY):
    (folder / "params.yml").write_text(f"""{UNITS}{cosmology}InitialConditions:
  file_name: ../ic.hdf5
  periodic: true
TimeIntegration:
  dt_max: 0.07
{"" if cosmology else "  time_end: 1.0"}
Snapshots:
  basename: snap
  subdir: output
  scale_factor_first: 0.02
  delta_time: 2.0
Statistics:
  scale_factor_first: 0.02
  delta_time: 1.2
Gravity:
  eta: 0.025
  comoving_DM_softening: {0.004 * L}
  max_physical_DM_softening: 10.0
  max_physical_baryon_softening: 10.0
  mesh_side_length: 64
""")
    return folder / "params.yml"


def run(args, cwd):
    return subprocess.run([sphs, *args], cwd=cwd, capture_output=True, text=True, timeout=600)


folder = scratch / "run"
folder.mkdir()
p = run(["run", str(params(folder)), "--threads", "2"], folder)
check(p.returncode == 0, f"sphs run: {p.stderr.strip()[-400:]}")
snaps = sorted((folder / "output").glob("snap_*.hdf5"))
scale_factors = []
for snap in snaps:
    with h5py.File(snap, "r") as f:
        scale_factors.append(float(np.ravel(f["Header"].attrs["Scale-factor"])[0]))
expected = [0.02, 0.04, 0.08, 0.16, 0.2]
check(len(scale_factors) == 5 and np.allclose(scale_factors, expected, rtol=1e-6),
      f"snapshots at a = {expected}, got {scale_factors}")
if snaps:
    with h5py.File(snaps[-1], "r") as f:
        hd, c = f["Header"].attrs, f["Cosmology"].attrs if "Cosmology" in f else {}
        check(abs(float(np.ravel(hd["Redshift"])[0]) - 4.0) < 1e-6, "Header Redshift 4")
        check(c and int(c["Cosmological run"]) == 1 and abs(c["Omega_cdm"] - 1) < 1e-12,
              "/Cosmology group")
        g = f["PartType1"]
        ids = g["ParticleIDs"][:] - 1
        x, v = g["Coordinates"][:], g["Velocities"][:]
        q0 = q[ids, 0]
        dx = x[:, 0] - (q0 + a_end * s_of(q0))
        dx -= L * np.round(dx / L)
        growth = (a_end - a_begin) * A
        v_peak = A * H0 * np.sqrt(a_end)
        v_err = np.max(np.abs(v[:, 0] - s_of(q0) * H0 * np.sqrt(a_end))) / v_peak
        x_err = np.max(np.abs(dx)) / growth
        print(f"worst x error {x_err:.3g} of the growth, worst peculiar v error {v_err:.3g}")
        # The forces' error (the sheets' discreteness), as in Comoving.PlaneWaveGrowsAsZeldovich.
        check(x_err < 0.02, f"positions as Zel'dovich: {x_err}")
        check(v_err < 0.03, f"peculiar velocities as Zel'dovich: {v_err}")

# The same ICs in GADGET's convention (lengths and masses in h^-1 units, u = v / sqrt(a)),
# read with SWIFT's cleanup keys: the same run.
gadget = scratch / "gadget"
gadget.mkdir()
with h5py.File(scratch / "ic.hdf5", "r") as src, h5py.File(gadget / "ic.hdf5", "w") as f:
    hd = f.create_group("Header")
    for k, v in src["Header"].attrs.items():
        hd.attrs[k] = v
    hd.attrs["BoxSize"] = [L * h] * 3
    hd.attrs["MassTable"] = [0.0, mass * h, 0, 0, 0, 0]
    d = f.create_group("PartType1")
    d.create_dataset("Coordinates", data=src["PartType1/Coordinates"][:] * h)
    d.create_dataset("Velocities", data=src["PartType1/Velocities"][:] / np.sqrt(a_begin))
    d.create_dataset("ParticleIDs", data=src["PartType1/ParticleIDs"][:])
text = params(gadget).read_text().replace("file_name: ../ic.hdf5", "file_name: ic.hdf5\n"
                                          "  cleanup_h_factors: true\n"
                                          "  cleanup_velocity_factors: true")
(gadget / "params.yml").write_text(text)
p = run(["run", str(gadget / "params.yml"), "--threads", "2"], gadget)
check(p.returncode == 0, f"sphs run with cleanup factors: {p.stderr.strip()[-300:]}")
last = sorted((gadget / "output").glob("snap_*.hdf5"))
if snaps and last:
    with h5py.File(snaps[-1], "r") as a, h5py.File(last[-1], "r") as b:
        dx = np.abs(a["PartType1/Coordinates"][:] - b["PartType1/Coordinates"][:]).max()
        dv = np.abs(a["PartType1/Velocities"][:] - b["PartType1/Velocities"][:]).max()
        print(f"GADGET-style ICs: positions differ by {dx:.3g}, velocities by {dv:.3g}")
        check(dx < 1e-9 * L and dv < 1e-9 * v_peak, f"GADGET-style ICs give the same run: {dx}, {dv}")

# statistics.txt: lines at a = 0.02 * 1.2^k up to a_end, with the a and z columns
lines = [l for l in (folder / "statistics.txt").read_text().splitlines()]
names = [l for l in lines if l.startswith("#")][-2].split()
rows = np.array([[float(x) for x in l.split()] for l in lines if not l.startswith("#")])
check(names[-2:] == ["a", "z"], f"statistics columns end with a, z: {names[-3:]}")
if rows.size and names[-2:] == ["a", "z"]:
    expected_a = 0.02 * 1.2 ** np.arange(13)
    check(rows.shape[0] == 13 and np.allclose(rows[:, -2], expected_a, rtol=1e-9),
          f"statistics at a = 0.02 * 1.2^k: {rows[:, -2]}")
    check(np.allclose(rows[:, -1], 1 / rows[:, -2] - 1, rtol=1e-12), "z = 1/a - 1")

# The built-in cosmological_box scene: its largest modes grow as linear theory,
# P(k, a) / P(k, a_begin) = (D(a) / D(a_begin))^2 = (a / a_begin)^2 in Einstein-de Sitter
# (the same modes of one realisation: no cosmic variance in the ratio).
folder = scratch / "scene"
folder.mkdir()
side = 16
(folder / "params.yml").write_text(f"""{UNITS}Cosmology:
  h: 0.5
  a_begin: 0.02
  a_end: 0.1
  Omega_cdm: 1.0
  Omega_b: 0.0
  Omega_lambda: 0.0
Scene:
  name: cosmological_box
  particles_per_side: {side}
  box_size: {L}
  transfer_function: bbks
  bbks_shape: 0.5
TimeIntegration:
  dt_max: 0.05
Snapshots:
  basename: box
  subdir: output
  delta_time: 5.0
Gravity:
  comoving_DM_softening: 0.2
  max_physical_DM_softening: 0.1
  max_physical_baryon_softening: 0.1
  mesh_side_length: 32
""")
p = run(["run", str(folder / "params.yml"), "--threads", "2"], folder)
check(p.returncode == 0, f"sphs run of the scene: {p.stderr.strip()[-400:]}")


def large_scale_power(path):
    """Summed |delta_k|^2 of the 6 modes |n| = 1 and the 12 with |n|^2 = 2 (CIC, 16^3)."""
    with h5py.File(path, "r") as f:
        x = f["PartType1/Coordinates"][:] / L * side
    rho = np.zeros((side,) * 3)
    i0 = np.floor(x - 0.5).astype(int)
    w1 = x - 0.5 - i0
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                w = (np.where(dx, w1[:, 0], 1 - w1[:, 0]) * np.where(dy, w1[:, 1], 1 - w1[:, 1])
                     * np.where(dz, w1[:, 2], 1 - w1[:, 2]))
                np.add.at(rho, ((i0[:, 0] + dx) % side, (i0[:, 1] + dy) % side,
                                (i0[:, 2] + dz) % side), w)
    dk = np.fft.fftn(rho / rho.mean() - 1)
    n = np.fft.fftfreq(side, 1.0 / side)
    n2 = n[:, None, None] ** 2 + n[None, :, None] ** 2 + n[None, None, :] ** 2
    return [float(np.sum(np.abs(dk[n2 == m]) ** 2)) for m in (1, 2)]


snaps = sorted((folder / "output").glob("box_*.hdf5"))
check(len(snaps) == 2, f"snapshots at a = 0.02 and 0.1: {[s.name for s in snaps]}")
if len(snaps) == 2:
    p0, p1 = large_scale_power(snaps[0]), large_scale_power(snaps[-1])
    ratios = [b / a for a, b in zip(p0, p1)]
    print(f"large-scale power grew by {ratios[0]:.4g} and {ratios[1]:.4g} (linear: 25)")
    for r in ratios:
        check(abs(r / 25.0 - 1) < 0.05, f"linear growth of the largest modes: {r} (25)")

# Bad input: one line naming the key.
folder = scratch / "bad"
folder.mkdir()
bad = COSMOLOGY.replace(f"a_end: {a_end}", "a_end: 0.01")
p = run(["check", str(params(folder, bad))], folder)
lines = p.stderr.strip().splitlines()
check(p.returncode == 1 and len(lines) == 1 and "Cosmology:a_end" in p.stderr,
      f"a_end before a_begin: {p.stderr.strip()}")
p = run(["--cosmology", str(params(folder, ""))], folder)
check(p.returncode != 0 and "has no Cosmology section" in p.stderr,
      f"--cosmology without the section: {p.stderr.strip()}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("ok")
