#!/usr/bin/python3
"""The cost line of the run summary: `sphs run` ends with

  cost: U particle updates, I interactions (C candidates) in W s of steps on T threads:
        X us per update (Y core-us), Z ns per interaction (Q core-ns)

Checks on a short Sod 1D run: the line is there once, every number is positive,
U equals the sum of the step log's `active` column, C >= I, and the per-update
and per-interaction figures are W/U and W/I (and T times that per core).

usage: run_cost.py SPHS EXAMPLES_DIR SCRATCH_DIR
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

sphs, examples, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
out = subprocess.run([sphs, "run", str(examples / "sod_1d" / "params.yml"), "--threads", "2",
                      "--steps", "12", "-P", "Scene:particles_per_side=64",
                      "-P", "Snapshots:enable=false"],
                     cwd=scratch, capture_output=True, text=True, timeout=300)
failures = []
if out.returncode != 0:
    sys.exit(f"sphs run failed ({out.returncode}):\n{out.stdout}\n{out.stderr}")
pattern = re.compile(
    r"^cost: (\d+) particle updates, (\d+) interactions \((\d+) candidates\) in ([0-9.eE+-]+) s "
    r"of steps on (\d+) threads: ([0-9.eE+-]+) us per update \(([0-9.eE+-]+) core-us\), "
    r"([0-9.eE+-]+) ns per interaction \(([0-9.eE+-]+) core-ns\)$", re.M)
matches = pattern.findall(out.stdout)
if len(matches) != 1:
    sys.exit(f"expected one cost line, found {len(matches)}:\n{out.stdout}")
U, I, C, W, T, us, core_us, ns, core_ns = (float(x) for x in matches[0])

# Step lines: step, time, dt, bmin, bmax, active, wall[ms] (engine/log/step_log.cpp).
active = [int(m.group(1)) for m in re.finditer(
    r"^\s*\d+\s+\S+\s+\S+\s+-?\d+\s+-?\d+\s+(\d+)\s+[0-9.]+\s*$", out.stdout, re.M)]


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


check(len(active) == 12, f"12 step lines in the log (found {len(active)})")
check(all(v > 0 for v in (U, I, C, W, us, core_us, ns, core_ns)), "every number is positive")
check(int(U) == sum(active), f"updates {int(U)} == sum of active per step {sum(active)}")
check(T == 2, "threads 2")
check(C >= I, f"candidates {int(C)} >= interactions {int(I)}")
close = lambda a, b: abs(a - b) <= 2e-3 * abs(b) + 1e-12  # noqa: E731 (4 printed digits)
check(close(us, 1e6 * W / U), f"us per update {us} == 1e6 W/U {1e6 * W / U:.4g}")
check(close(ns, 1e9 * W / I), f"ns per interaction {ns} == 1e9 W/I {1e9 * W / I:.4g}")
check(close(core_us, T * us) and close(core_ns, T * ns), "per core = threads x per wall")
print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
