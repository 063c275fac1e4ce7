#!/usr/bin/python3
"""Snapshots:map through the real `sphs` executable:

1. a short Sedov 2D run with Snapshots:map=true writes <snapshot>.png beside every
   snapshot: a PNG that reads back, not blank, and at the last snapshot the brightest
   pixels of the map lie at the radius of the densest particles (the shock ring), the
   pixel positions taken from the PNG's "sphs:axes" and "sphs:extent" text chunks;
2. a run without the key writes no PNG;
3. matplotlib that does not import (a fake one first on PYTHONPATH): `sphs check` and
   `sphs run` each print one warning line, the run exits 0 and writes no PNG;
4. a script that fails at the first snapshot (a fake h5py): one warning line naming the
   snapshot, no more maps, the run exits 0;
5. scripts/sphs_map.py on a file that is no snapshot: exit status 1, one line on stderr.

usage: snapshot_map.py SPHS EXAMPLES_DIR SCRIPTS_DIR SCRATCH_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import zlib
from pathlib import Path

import h5py
import matplotlib.image
import numpy as np

sphs, examples, scripts, scratch = (sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]),
                                    Path(sys.argv[4]))
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
params = str(examples / "sedov_2d" / "params.yml")
SIDE = 32
T_END = 0.02
base = ["-P", f"Scene:particles_per_side={SIDE}", "-P", f"TimeIntegration:time_end={T_END}",
        "-P", "Snapshots:delta_time=0.01", "-P", "Statistics:delta_time=0.01",
        "--threads", "2"]
map_on = base + ["-P", "Snapshots:map=true"]
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def sphs_cmd(folder, args, env=None):
    folder.mkdir(parents=True, exist_ok=True)
    return subprocess.run([sphs] + args, cwd=folder, capture_output=True, text=True,
                          timeout=600, env=env)


def broken(module):
    """An environment in which `import module` raises ImportError('MODULE is broken here')."""
    fake = scratch / f"fake_{module}"
    fake.mkdir()
    (fake / f"{module}.py").write_text(f"raise ImportError('{module} is broken here')\n")
    return dict(os.environ, PYTHONPATH=str(fake))


def warnings(out):
    return [line for line in (out.stdout + out.stderr).splitlines()
            if "warning" in line and "Snapshots:map" in line]


def png_text(path):
    """The tEXt chunks of a PNG."""
    data = Path(path).read_bytes()
    pos, text = 8, {}
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            text[key.decode("latin-1")] = value.decode("latin-1")
        elif kind == b"zTXt":
            key, _, rest = body.partition(b"\0")
            text[key.decode("latin-1")] = zlib.decompress(rest[1:]).decode("latin-1")
        pos += 12 + n
    return text


# 1. maps beside the snapshots
run_dir = scratch / "map"
out = sphs_cmd(run_dir, ["run", params] + map_on)
check(out.returncode == 0, f"sphs run with Snapshots:map=true exits 0 ({out.returncode})")
if out.returncode != 0:
    sys.exit(f"{out.stdout}\n{out.stderr}")
check(not warnings(out), "no map warning when matplotlib works")
snaps = sorted((run_dir / "output").glob("*.hdf5"))
check(len(snaps) >= 2, f"at least two snapshots ({len(snaps)})")
for snap in snaps:
    png = snap.with_suffix(".png")
    if not png.is_file():
        check(False, f"{png.name} beside {snap.name}")
        continue
    image = matplotlib.image.imread(png)
    check(image.ndim == 3 and image.shape[0] > 100 and float(image[..., :3].var()) > 0,
          f"{png.name}: a non-blank image {image.shape}")

last = snaps[-1]
with h5py.File(last, "r") as f:
    x = np.asarray(f["PartType0/Coordinates"])[:, :2]
    rho = np.asarray(f["PartType0/Density"])
    box = float(np.atleast_1d(f["Header"].attrs["BoxSize"])[0])
png = last.with_suffix(".png")
text = png_text(png)
check("sphs:axes" in text and "sphs:extent" in text, f"{png.name}: the axes and extent chunks")
if "sphs:axes" in text and "sphs:extent" in text:
    left, top, right, bottom = (float(v) for v in text["sphs:axes"].split())
    xmin, xmax, ymin, ymax = (float(v) for v in text["sphs:extent"].split())
    image = matplotlib.image.imread(png)[..., :3]
    # Inside the axes' frame (a pixel in from the spines).
    r0, r1, c0, c1 = int(top) + 2, int(bottom) - 2, int(left) + 2, int(right) - 2
    lum = image[r0:r1, c0:c1] @ np.array([0.299, 0.587, 0.114])
    rows, cols = np.nonzero(lum >= lum.max() - 0.02 * (lum.max() - lum.min()))
    px = xmin + (c0 + cols + 0.5 - left) / (right - left) * (xmax - xmin)
    py = ymax - (r0 + rows + 0.5 - top) / (bottom - top) * (ymax - ymin)
    centre = 0.5 * box
    r_bright = np.hypot(px - centre, py - centre)
    r_part = np.hypot(x[:, 0] - centre, x[:, 1] - centre)
    r_peak = np.median(r_part[rho >= 0.95 * rho.max()])
    pixel = (xmax - xmin) / (right - left)
    spacing = box / SIDE
    tol = max(4 * pixel, 0.75 * spacing)
    check(r_peak > 2 * spacing, f"the density peak is a ring (r = {r_peak:.4f})")
    check(abs(np.median(r_bright) - r_peak) <= tol,
          f"brightest pixels at r = {np.median(r_bright):.4f}, density peak at r = "
          f"{r_peak:.4f} (tolerance {tol:.4f})")
    check(np.percentile(np.abs(r_bright - r_peak), 90) <= 2 * tol,
          "90% of the brightest pixels within twice that of the ring")

# 2. off by default
off_dir = scratch / "off"
out = sphs_cmd(off_dir, ["run", params] + base)
check(out.returncode == 0 and not list((off_dir / "output").glob("*.png")),
      "no PNG without Snapshots:map")

# 3. matplotlib that does not import
env = broken("matplotlib")
out = sphs_cmd(scratch / "no_matplotlib", ["check", params] + map_on, env=env)
w = warnings(out)
check(out.returncode == 0 and len(w) == 1 and "matplotlib is broken here" in w[0],
      f"sphs check: exit 0 and one warning line ({out.returncode}, {w})")
out = sphs_cmd(scratch / "no_matplotlib", ["run", params] + map_on, env=env)
w = warnings(out)
check(out.returncode == 0, f"sphs run without matplotlib exits 0 ({out.returncode})")
check(len(w) == 1 and "matplotlib is broken here" in w[0], f"one warning line ({w})")
check(not list((scratch / "no_matplotlib" / "output").glob("*.png")), "no PNG")

# 4. the script fails at the first snapshot
out = sphs_cmd(scratch / "no_h5py", ["run", params] + map_on, env=broken("h5py"))
w = warnings(out)
n_snaps = len(list((scratch / "no_h5py" / "output").glob("*.hdf5")))
check(out.returncode == 0, f"sphs run with a failing map script exits 0 ({out.returncode})")
check(len(w) == 1 and "h5py is broken here" in w[0] and re.search(r"_0000\.hdf5", w[0]),
      f"one warning line naming the first snapshot and the reason ({w})")
check(n_snaps >= 2 and not list((scratch / "no_h5py" / "output").glob("*.png")),
      f"all {n_snaps} snapshots written, no PNG")

# 5. the script on a bad file
bad = scratch / "bad.hdf5"
bad.write_text("not a snapshot\n")
out = subprocess.run(["/usr/bin/python3", str(scripts / "sphs_map.py"), str(bad)],
                     capture_output=True, text=True, timeout=120)
check(out.returncode != 0 and len(out.stderr.strip().splitlines()) == 1
      and not bad.with_suffix(".png").exists(),
      f"sphs_map.py on a bad file: non-zero exit, one stderr line ({out.returncode}, "
      f"{out.stderr.strip()!r})")

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
