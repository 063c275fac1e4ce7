#!/usr/bin/python3
"""The Santa Barbara cluster (Frenk et al. 1999) through the real `sphs` executable:
examples/santa_barbara at 2 x N^3 from z = 49 to 0 with the given scheme, then
scripts/sphs_halo.py on the last snapshot. Asserted: the dominant halo forms within 10 Mpc
(comoving, the peak's smoothing radius) of the box centre, where the initial conditions put
the constrained peak (docs/cosmology.md "Santa Barbara"); M_200 within 25%
of Frenk et al.'s 1.1e15 M_sun; the gas fraction inside R_200 within 10% of the cosmic
value times 0.9-1.0 (0.81-1.1 Omega_b/Omega_m); the total mass kept exactly.

usage: santa_barbara.py SPHS SOURCE_DIR SCRATCH_DIR PARTICLES_PER_SIDE [sphs|classic] [PEAK_HEIGHT]
"""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sphs, source, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
n, scheme = int(sys.argv[4]), sys.argv[5]
peak = sys.argv[6] if len(sys.argv) > 6 else None
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
# params.yml's softenings at 32^3 scaled to N^3, as bench/cosmology/santa_barbara.sh: comoving
# 1/25 of the mean separation 64/N Mpc, the physical cap 0.021 Mpc x 32/N.
soft, phys = 64.0 / n / 25.0, 0.021 * 32.0 / n
args = ["-P", f"Scene:particles_per_side={n}", "-P", f"Gravity:mesh_side_length={2 * n}",
        "-P", f"Gravity:comoving_DM_softening={soft}", "-P", f"Gravity:comoving_baryon_softening={soft}",
        "-P", f"Gravity:max_physical_DM_softening={phys}",
        "-P", f"Gravity:max_physical_baryon_softening={phys}"]
if peak:
    args += ["-P", f"Scene:peak_height={peak}"]
if scheme == "classic":
    args += ["-P", "SPH:scheme=classic", "-P", "SPH:kernel=cubic", "-P", "SPH:neighbours=48"]
r = subprocess.run([sphs, "run", str(source / "examples/santa_barbara/params.yml"), "--threads", "2",
                    *args], cwd=scratch, capture_output=True, text=True)
print(r.stdout[-600:])
if r.returncode != 0:
    sys.exit(f"the run failed: {r.stderr[-800:]}")
snaps = sorted((scratch / "output").glob("santa_barbara_*.hdf5"))
first, last = snaps[0], snaps[-1]
a = subprocess.run(["/usr/bin/python3", str(source / "scripts/sphs_halo.py"), str(last), "--json",
                    str(scratch / "halo.json")], capture_output=True, text=True)
print(a.stdout[:900])
if a.returncode != 0:
    sys.exit(f"sphs_halo.py failed: {a.stderr}")
halo = json.loads((scratch / "halo.json").read_text())["snapshots"][0]
g = halo["global"]
centre = np.array(halo["centre"]["comoving_Mpc"])
offset = centre - 32.0
offset -= 64.0 * np.round(offset / 64.0)
distance = float(np.sqrt((offset**2).sum()))


def total_mass(path):
    with h5py.File(path) as f:
        return sum(f[t]["Masses"][:].sum() for t in ("PartType0", "PartType1"))


failures = []
for ok, what in [
    (halo["scale_factor"] == 1.0, f"the last snapshot is at a = 1 ({halo['scale_factor']})"),
    (distance < 10.0, f"the halo forms {distance:.2f} Mpc from the centre (< 10)"),
    (abs(g["M_200"] / 1.1e15 - 1) < 0.25, f"M_200 = {g['M_200']:.3e} M_sun within 25% of 1.1e15"),
    (0.81 <= g["f_gas_over_universal"] <= 1.1,
     f"f_gas(<R_200) = {g['f_gas_over_universal']:.3f} Omega_b/Omega_m in 0.81-1.1"),
    (total_mass(first) == total_mass(last), "the total mass is kept exactly"),
]:
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)
print(f"{scheme} 2 x {n}^3: R_200 {g['R_200']:.3f} Mpc, T_mw {g['T_mass_weighted']:.3e} K, "
      f"E_kin/E_th {g['kinetic_over_thermal']:.3f}")
sys.exit(f"{len(failures)} failure(s)" if failures else 0)
