#!/usr/bin/python3
"""Comoving gas through the real `sphs` executable (docs/cosmology.md "Comoving
hydrodynamics"):
- examples/comoving_sod_1d: the Sod tube in an Einstein-de Sitter universe matches the
  Sod solution at the rescaled time integral dt/a^2 = 0.2 as closely as the ordinary
  tube (examples/sod_1d) does at t = 0.2;
- examples/constant_cosmo_volume without gravity, 8^3: a uniform gas at rest in
  comoving coordinates stays uniform and its physical temperature falls as a^-2 from
  z = 99 to 0 (u' = a^2 u constant, SWIFT's a-scale exponent -2 on the file);
- examples/santa_barbara at 2 x 16^3 for a few steps: the gas of SWIFT's split holds
  Omega_b/Omega_m of the mass, starts at Scene:initial_temperature, and the run keeps
  the mass;
- the Santa Barbara run stopped and continued from its checkpoint on one thread ends
  bitwise as the straight run on two;
- one-line refusals: gamma != 5/3, the isothermal gas, conservative pairs, a comoving
  gas without Gravity:comoving_baryon_softening.

usage: comoving_hydro.py SPHS SPHS_VALIDATE SOURCE_DIR SCRATCH_DIR
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sphs, validate, source, scratch = sys.argv[1], sys.argv[2], Path(sys.argv[3]), Path(sys.argv[4])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
failures = []
sys.path.insert(0, str(source / "scripts"))
import halo_profiles  # noqa: E402  (physical values from SWIFT's attributes, T from u)


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def run(name, params, *extra):
    work = scratch / name
    work.mkdir()
    r = subprocess.run([sphs, "run", str(params), "--threads", "2", *extra], cwd=work,
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
    return work, r


def l1_density(snapshot):
    out = subprocess.run([validate, "sod", str(snapshot)], capture_output=True, text=True).stdout
    found = re.search(r"L1_density: (\S+)", out)
    time = re.search(r"time: (\S+)", out)
    return (float(found.group(1)) if found else float("inf"), float(time.group(1)) if time else 0)


# --- comoving Sod against the ordinary one
work, r = run("comoving_sod", source / "examples/comoving_sod_1d/params.yml")
check(r.returncode == 0, "comoving Sod runs")
comoving, tau = l1_density(work / "output/sod_1d_0001.hdf5")
work, r = run("static_sod", source / "examples/sod_1d/params.yml", "-P",
              "TimeIntegration:conservative_pairs=false")
static, _ = l1_density(work / "output/sod_1d_0002.hdf5")
print(f"comoving Sod at integral dt/a^2 = {tau:.6f}: L1(rho) {comoving:.5f}; static Sod: {static:.5f}")
check(abs(tau - 0.2) < 1e-4, "the comoving tube's rescaled time is 0.2")
# The bound of the validation run sod_1d; the Hubble flow in the viscosity may change
# the error a little (measured: 0.00689 vs 0.00687).
check(comoving < 0.01 and abs(comoving - static) < 0.1 * static,
      "the comoving tube's L1 density is within 10% of the static one's and below 0.01")

# --- a uniform comoving gas, hydrodynamics only
params = (source / "examples/constant_cosmo_volume/params.yml").read_text()
params = re.sub(r"Gravity:\n(  .*\n)+", "", params)
(scratch / "uniform.yml").write_text(params)
work, r = run("uniform", scratch / "uniform.yml", "-P", "Scene:particles_per_side=8", "-P",
              "SPH:scheme=classic", "-P", "SPH:kernel=cubic")
check(r.returncode == 0, "the uniform comoving gas runs")
snaps = sorted((work / "output").glob("box_*.hdf5"))
check(len(snaps) == 11, f"eleven snapshots from a = 0.01 to 1 ({len(snaps)})")
worst_rho = worst_T = 0.0
T0 = None
for s in snaps:
    with h5py.File(s) as f:
        a = f["Header"].attrs["Scale-factor"][0]
        gas = f["PartType0"]
        rho = gas["Densities"][:]
        u = gas["InternalEnergies"][:]
        exponent = gas["InternalEnergies"].attrs["a-scale exponent"][0]
        T = u * a**exponent  # physical u, proportional to T
        if T0 is None:
            T0, a0 = T.mean(), a
        worst_rho = max(worst_rho, np.abs(rho / rho.mean() - 1).max())
        worst_T = max(worst_T, np.abs(T / (T0 * (a0 / a) ** 2) - 1).max())
print(f"uniform comoving gas: max |rho/rho_mean - 1| {worst_rho:.1e}, max |T a^2 / (T0 a0^2) - 1| {worst_T:.1e}")
check(abs(exponent + 2.0) < 1e-6, "InternalEnergies carry SWIFT's a-scale exponent -3(gamma-1)")
# Nothing moves: rounding only (measured 3e-16).
check(worst_rho < 1e-12 and worst_T < 1e-12, "uniform and T proportional to a^-2 to 1e-12")

# --- Santa Barbara, 2 x 16^3, a few steps
params = source / "examples/santa_barbara/params.yml"
sb_args = ["-P", "Scene:particles_per_side=16", "-P", "Gravity:mesh_side_length=32", "-P",
           "SPH:scheme=classic", "-P", "SPH:kernel=cubic", "-P", "SPH:neighbours=48", "-P",
           "Snapshots:scale_factor_first=0.02", "-P", "Cosmology:a_end=0.0205"]
work, r = run("santa_barbara", params, *sb_args)
check(r.returncode == 0, "Santa Barbara 2 x 16^3 runs")
snaps = sorted((work / "output").glob("santa_barbara_*.hdf5"))
with h5py.File(snaps[0]) as f, h5py.File(snaps[-1]) as g:
    a = f["Header"].attrs["Scale-factor"][0]
    X = 0.76
    mu = 4.0 / (1.0 + 3.0 * X)  # neutral below 1e4 K, as examples/cosmological_box/scene.cpp
    u = halo_profiles.physical(f["PartType0/InternalEnergies"], halo_profiles.read_units(f), a,
                               halo_profiles.scalar(f["Cosmology"].attrs, "h"))
    T = halo_profiles.temperature(u, 5.0 / 3.0, mu)
    m_gas0, m_dm0 = f["PartType0/Masses"][:].sum(), f["PartType1/Masses"][:].sum()
    m_gas1, m_dm1 = g["PartType0/Masses"][:].sum(), g["PartType1/Masses"][:].sum()
    n_gas, n_dm = len(f["PartType0/Masses"]), len(f["PartType1/Masses"])
    rho_attrs = f["PartType0/Densities"].attrs
    physical = rho_attrs["Conversion factor to physical CGS (including cosmological corrections)"][0]
    plain = rho_attrs["Conversion factor to CGS (not including cosmological corrections)"][0]
    stored_physical = rho_attrs["Value stored as physical"][0]
print(f"Santa Barbara: {n_gas} gas, {n_dm} dark matter, f_b {m_gas0 / (m_gas0 + m_dm0):.6f}, "
      f"T {T.min():.4f}..{T.max():.4f} K at a = {a}")
check(n_gas == n_dm == 16**3, "one gas and one dark-matter particle per lattice site")
check(abs(m_gas0 / (m_gas0 + m_dm0) - 0.1) < 1e-12, "the gas holds Omega_b/Omega_m = 0.1 of the mass")
check(abs(T.mean() / 100.0 - 1) < 1e-6, "the gas starts at Scene:initial_temperature = 100 K")
check(m_gas1 == m_gas0 and m_dm1 == m_dm0, "the masses are kept")
check(stored_physical == 0 and abs(physical / (plain * a**-3) - 1) < 1e-12,
      "Densities are stored comoving, their physical factor includes a^-3 (SWIFT's attributes)")

# --- the same run, stopped after 2 steps and continued from its checkpoint: bitwise
sb_args += ["-P", "Restarts:enable=true"]
work, r = run("santa_barbara_stopped", params, *sb_args, "--steps", "2")
# continued on one thread: the same bits as the straight run on two
r2 = subprocess.run([sphs, "run", str(params), "--threads", "1", *sb_args, "--restart", "restart"],
                    cwd=work, capture_output=True, text=True)
check(r.returncode == 0 and r2.returncode == 0, "a comoving gas run stops and restarts")
straight = sorted((scratch / "santa_barbara/output").glob("santa_barbara_*.hdf5"))[-1]
resumed = sorted((work / "output").glob("santa_barbara_*.hdf5"))[-1]
same = True
with h5py.File(straight) as f, h5py.File(resumed) as g:
    for group in ("PartType0", "PartType1"):
        for name in ("Coordinates", "Velocities", "InternalEnergies", "Densities"):
            if name in f[group]:
                same = same and np.array_equal(f[group][name][:], g[group][name][:])
check(same, "the restarted comoving gas run (1 thread) ends bitwise as the straight one (2)")

# --- refusals
base = (source / "examples/comoving_sod_1d/params.yml").read_text()
cases = [
    ("gamma", base.replace("gamma: 1.6666666666666667", "gamma: 1.4"), "EoS:gamma"),
    ("isothermal", base.replace("EoS:\n", "EoS:\n  type: isothermal\n  isothermal_internal_energy: 1.0\n"),
     "EoS:type"),
    ("pairs", base.replace("TimeIntegration:\n", "TimeIntegration:\n  conservative_pairs: true\n"),
     "TimeIntegration:conservative_pairs"),
]
sb = (source / "examples/santa_barbara/params.yml").read_text()
cases.append(("softening", re.sub(r"  comoving_baryon_softening: .*\n", "", sb),
              "Gravity:comoving_baryon_softening"))
for name, text, key in cases:
    path = scratch / f"bad_{name}.yml"
    path.write_text(text)
    work = scratch / f"bad_{name}"
    work.mkdir()
    r = subprocess.run([sphs, "run", str(path), "-P", "Scene:particles_per_side=16"] if name == "softening"
                       else [sphs, "run", str(path)], cwd=work, capture_output=True, text=True)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    check(r.returncode == 1 and len(lines) == 1 and key in lines[0],
          f"refused with one line naming {key}: {lines[:2]}")

if failures:
    sys.exit(f"{len(failures)} failure(s)")
print("all comoving hydrodynamics checks passed")
