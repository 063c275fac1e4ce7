#!/usr/bin/python3
"""Glass relaxation through the real `sphs run examples/glass/params.yml`:
the example's velocity damping (TimeIntegration:velocity_damping_time) must turn
the random start into a glass. On a small, short version of the default run
(32^2 particles instead of 64^2, to t = T instead of the file's time_end) it
checks that std(rho)/rho falls by at least FACTOR from the random start and that
the smallest nearest-neighbour separation (in mean spacings) rises above
MIN_SEPARATION; the same run without damping (tau = 0) must stay noisier, so the
test fails if the damping option stops acting.

usage: glass_relaxation.py SPHS EXAMPLES_DIR SCRATCH_DIR
"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
from scipy.spatial import cKDTree

FACTOR = 10.0         # std(rho)/rho at the end <= start / FACTOR (measured: ~34)
MIN_SEPARATION = 0.5  # smallest neighbour distance / mean spacing at the end
SIDE, T_END = 32, 1.0

sphs, examples, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])


def run(name, extra):
    work = scratch / name
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    cmd = [sphs, "run", str(examples / "glass" / "params.yml"), "--threads", "2",
           "-P", f"Scene:particles_per_side={SIDE}", "-P", f"TimeIntegration:time_end={T_END}",
           "-P", "Snapshots:time_first=0", "-P", f"Snapshots:delta_time={T_END}"] + extra
    out = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        sys.exit(f"sphs run failed ({out.returncode}):\n{out.stdout[-3000:]}\n{out.stderr}")
    snaps = sorted((work / "output").glob("glass_[0-9][0-9][0-9][0-9].hdf5"))
    return [measure(s) for s in (snaps[0], snaps[-1])]


def measure(path):
    with h5py.File(path, "r") as f:
        box = float(np.ravel(f["Header"].attrs["BoxSize"])[0])
        x = np.mod(np.array(f["PartType0/Coordinates"])[:, :2], box)
        rho = np.array(f["PartType0/Density"])
        t = float(np.ravel(f["Header"].attrs["Time"])[0])
    spacing = box / np.sqrt(len(x))
    d, _ = cKDTree(x, boxsize=box).query(x, k=2)
    return dict(t=t, scatter=float(np.std(rho) / np.mean(rho)),
                min_sep=float(d[:, 1].min() / spacing))


failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


start, end = run("damped", [])
_, undamped = run("undamped", ["-P", "TimeIntegration:velocity_damping_time=0"])
print(f"start t={start['t']:g}: std(rho)/rho {start['scatter']:.4g}, min sep {start['min_sep']:.3g}")
print(f"end   t={end['t']:g}: std(rho)/rho {end['scatter']:.4g}, min sep {end['min_sep']:.3g}")
print(f"undamped end: std(rho)/rho {undamped['scatter']:.4g}, min sep {undamped['min_sep']:.3g}")
check(end["scatter"] <= start["scatter"] / FACTOR,
      f"std(rho)/rho falls by >= {FACTOR}: {start['scatter']:.4g} -> {end['scatter']:.4g}")
check(end["min_sep"] >= MIN_SEPARATION and end["min_sep"] > start["min_sep"],
      f"min separation rises to >= {MIN_SEPARATION}: {start['min_sep']:.3g} -> "
      f"{end['min_sep']:.3g}")
check(end["scatter"] < undamped["scatter"],
      f"damping relaxes further than none: {end['scatter']:.4g} < {undamped['scatter']:.4g}")
print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
