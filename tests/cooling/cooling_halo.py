#!/usr/bin/python3
"""The cooling halo end to end (examples/cooling_halo, docs/cooling-halo.md):

1. clumps: examples/cooling_halo/halo_gas.py on a synthetic snapshot in the writer's layout —
   hot gas filling R_200 at random, three tight cold groups of 40 particles at 60 kpc, one of
   20 (below the 32 a clump needs), 50 cold particles at the centre (the disc) — finds exactly
   the three clumps with their masses and the disc's cold mass;
2. run: `sphs run` of the example's params.yml at 3000 particles (classic/cubic-48, 0.2 Gyr):
   the gas radiates (E_rad > 0 in statistics.txt, E_kin + E_int + E_pot + E_rad conserved to
   1%), cold gas collects at the centre, and plot.py reads the snapshots and writes its PNGs.

usage: cooling_halo.py SPHS SOURCE_DIR SCRATCH_DIR
"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sphs, source, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
example = source / "examples" / "cooling_halo"
sys.path.insert(0, str(example))
import halo_gas as hg  # noqa: E402

shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


# 1. The clump finder on a snapshot whose clumps are known.
KPC_CM, MSUN_G, KMS = hg.KPC, hg.hp.MSUN, 1e5
units = {"mass": 1e10 * MSUN_G, "length": KPC_CM, "velocity": KMS}
M200, h = 100.0, 0.704
R200 = (hg.hp.NEWTON_G * M200 * units["mass"] / (100 * (100 * h * KMS / hg.hp.MPC) ** 2)) \
    ** (1 / 3) / KPC_CM
rng = np.random.default_rng(3)
hot = rng.uniform(-1, 1, (20000, 3)) * R200
hot = hot[np.linalg.norm(hot, axis=1) < R200][:5000]
groups, sizes = [], (40, 40, 40, 20)
for k, n in enumerate(sizes):
    phi = 2 * np.pi * k / len(sizes)
    centre = 60.0 * np.array([np.cos(phi), np.sin(phi), 0.3])
    groups.append(centre + rng.normal(0, 0.2, (n, 3)))
disc = rng.normal(0, 0.3, (50, 3))
x = np.vstack([hot, *groups, disc])
m_particle = 2e-4  # 1e10 Msun
T_hot = np.full(len(hot), 1e6)
T = np.concatenate([T_hot, np.full(sum(sizes) + len(disc), 1e4)])
u = np.array([hg.kwh96.internal_energy(t) for t in (1e6, 1e4)])
u_particle = np.where(T > 1e5, u[0], u[1]) / KMS ** 2
box = 10 * R200
path = scratch / "clumps.hdf5"
with h5py.File(path, "w") as f:
    hd = f.create_group("Header")
    hd.attrs["BoxSize"] = [box] * 3
    hd.attrs["Time"] = 0.5 * hg.GYR / (units["length"] / units["velocity"])
    un = f.create_group("Units")
    un.attrs["Unit mass in cgs (U_M)"] = units["mass"]
    un.attrs["Unit length in cgs (U_L)"] = units["length"]
    un.attrs["Unit time in cgs (U_t)"] = units["length"] / units["velocity"]
    pa = f.create_group("Parameters")
    pa.attrs["NFWPotential:M_200"] = str(M200).encode()
    pa.attrs["NFWPotential:h"] = str(h).encode()
    pa.attrs["Cooling:H_mass_fraction"] = b"0.76"
    g = f.create_group("PartType0")
    g.create_dataset("Coordinates", data=x + 0.5 * box)
    g.create_dataset("Velocities", data=np.zeros_like(x))
    g.create_dataset("Masses", data=np.full(len(x), m_particle))
    g.create_dataset("InternalEnergies", data=u_particle)
    g.create_dataset("Densities", data=np.ones(len(x)))
s = hg.Snapshot(path)
check(abs(s.R200 / R200 - 1) < 1e-12, f"R_200 from the parameters: {s.R200} vs {R200}")
check(abs(s.t - 0.5) < 1e-12, f"time in Gyr: {s.t}")
check(np.allclose(s.T, T, rtol=1e-3), "temperatures from u through KWH96's mu(T)")
masses, centres = hg.cold_clumps(s, hg.linking_length(s))
check(len(masses) == 3, f"three clumps of >= 32 particles outside 0.1 R_200: {len(masses)}")
check(np.allclose(np.sort(masses), 40 * m_particle * 1e10), f"clump masses {masses}")
check(abs(hg.central_cold_mass(s) / (50 * m_particle * 1e10) - 1) < 1e-12,
      f"the disc's cold mass {hg.central_cold_mass(s)}")

# 2. The example at low resolution.
run = scratch / "run"
run.mkdir()
args = [sphs, "run", str(example / "params.yml"), "--threads", "2",
        "-P", "Scene:particles=3000", "-P", "SPH:scheme=classic", "-P", "SPH:kernel=cubic",
        "-P", "SPH:neighbours=48", "-P", "TimeIntegration:time_end=0.2045",
        "-P", "Snapshots:delta_time=0.10227"]
p = subprocess.run(args, cwd=run, capture_output=True, text=True, timeout=600)
check(p.returncode == 0, f"sphs run: {p.stderr.strip()[-400:]}")
stats_file = run / "statistics.txt"
if stats_file.exists():
    names = next(l for l in stats_file.read_text().splitlines()
                 if l.startswith("#") and "E_kin" in l).split()[1:]
    stats = np.atleast_2d(np.loadtxt(stats_file))
    col = {n: k for k, n in enumerate(names)}
    e_rad = stats[:, col["E_rad"]]
    check(e_rad[-1] > 0, f"the gas radiates: E_rad {e_rad[-1]}")
    total = stats[:, col["E_tot"]] + e_rad
    drift = np.max(np.abs(total - total[0])) / abs(total[0])
    check(drift < 0.01, f"E_tot + E_rad conserved to 1%: {drift:.3g}")
    print(f"E_rad at the end / |E_tot(0)|: {e_rad[-1] / abs(total[0]):.4g}; drift {drift:.3g}")
snaps = sorted((run / "output").glob("cooling_halo_*.hdf5"))
check(len(snaps) == 3, f"three snapshots: {[q.name for q in snaps]}")
if len(snaps) == 3:
    first, last = hg.Snapshot(snaps[0]), hg.Snapshot(snaps[-1])
    check(hg.central_cold_mass(last) > hg.central_cold_mass(first),
          f"cold gas collects at the centre: {hg.central_cold_mass(first):.3g} -> "
          f"{hg.central_cold_mass(last):.3g} Msun")
    p = subprocess.run(["/usr/bin/python3", str(example / "plot.py"), "output"], cwd=run,
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, f"plot.py: {p.stderr.strip()[-300:]}")
    for png in ("cooling_halo.png", "cooling_halo_maps.png"):
        check((run / png).exists(), f"plot.py wrote {png}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("cooling halo: all checks passed")
