#!/usr/bin/python3
"""The same `sphs` under `mpirun -np 2` (docs/mpi.md "Processes"):

- `sphs decompose` works: the report printed once, equal to the one-process report of
  --ranks 2, and the assignment broadcast to both processes;
- `sphs run` refuses: one line on stderr, printed once, naming `sphs decompose`; every
  process exits 1, none hangs, nothing is written;
- an error found on rank 0 (too many ranks for the cells) is printed once and every
  process exits 1;
- `mpirun -np 1` runs as one process (the check's plan), and without mpirun a short run
  is the serial run, with nothing on stderr.

Each process's exit status is recorded by a shell wrapper (mpirun itself reports only
one). As root, mpirun needs --allow-run-as-root and the OMPI_ALLOW_RUN_AS_ROOT
variables (set by ctest); --oversubscribe --bind-to none let 2 processes share a small,
busy machine.

usage: mpirun_smoke.py MPIRUN SPHS EXAMPLES_DIR SCRATCH_DIR [metis|no-metis]
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

mpirun, sphs, examples, scratch = sys.argv[1], sys.argv[2], Path(sys.argv[3]), Path(sys.argv[4])
with_metis = len(sys.argv) < 6 or sys.argv[5] != "no-metis"
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
params = str(examples / "uniform_box" / "params.yml")
size = ["-P", "Scene:particles_per_side=24"]
launch = [mpirun, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def under_mpirun(np, args, folder):
    """Runs sphs ARGS as NP processes; returns (mpirun's result, each process's status)."""
    folder.mkdir(parents=True, exist_ok=True)
    wrapper = ('"$0" "$@"; echo $? > "status.${OMPI_COMM_WORLD_RANK:-x}"')
    try:
        out = subprocess.run([*launch, "-np", str(np), "/bin/sh", "-c", wrapper, sphs, *args],
                             cwd=folder, capture_output=True, text=True, timeout=180)
    except subprocess.TimeoutExpired:
        check(False, f"mpirun -np {np} sphs {' '.join(args)} finished within 180 s (hung)")
        return None, []
    status = [(folder / f"status.{r}").read_text().strip() if (folder / f"status.{r}").exists()
              else "missing" for r in range(np)]
    return out, status


def serial(args, folder):
    folder.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
    return subprocess.run([sphs, *args], cwd=folder, env=env, capture_output=True, text=True,
                          timeout=180)


for method in ("sfc", "metis") if with_metis else ("sfc",):
    args = ["decompose", params, *size, "--method", method]
    out, status = under_mpirun(2, args, scratch / f"decompose_{method}")
    if out is None:
        continue
    one = serial([*args, "--ranks", "2"], scratch / f"decompose_{method}_serial")
    check(status == ["0", "0"], f"decompose {method}: both processes exit 0 ({status})")
    check(out.stdout.count("ranks: 2\n") == 1, f"decompose {method}: the report printed once")
    check(re.search(r"^broadcast: the assignment of \d+ cells reached 2 processes$", out.stdout,
                    re.M) is not None, f"decompose {method}: the assignment reached 2 processes")
    report = out.stdout.split("broadcast:")[0]
    check(one.returncode == 0 and report == one.stdout,
          f"decompose {method}: the report is that of one process with --ranks 2")
    print(out.stdout)

out, status = under_mpirun(2, ["run", params, *size], scratch / "run")
if out is not None:
    lines = out.stderr.splitlines()
    errors = [line for line in lines if line.startswith("sphs:")]
    check(status == ["1", "1"], f"run: every process exits 1 ({status})")
    check(len(errors) == 1 and errors[0].startswith(
        "sphs: error: distributed runs are not available yet") and
        "sphs decompose" in errors[0], f"run: one line naming sphs decompose ({out.stderr!r})")
    check(len(lines) == 1, f"run: nothing else on stderr ({out.stderr!r})")
    check(not any(p.name not in ("status.0", "status.1") for p in (scratch / "run").iterdir()),
          "run: nothing written")
    print(out.stderr)

# mpirun's own exit status for a refused run, without the wrapper: 1.
direct = subprocess.run([*launch, "-np", "2", sphs, "run", params, *size], cwd=scratch / "run",
                        capture_output=True, text=True, timeout=180)
check(direct.returncode == 1 and direct.stderr.count("sphs: error:") == 1,
      f"mpirun sphs run: exit 1, the error once ({direct.returncode})")

out, status = under_mpirun(2, ["decompose", params, *size, "--ranks", "1000"],
                           scratch / "too_many")
if out is not None:
    errors = [line for line in out.stderr.splitlines() if line.startswith("sphs:")]
    check(status == ["1", "1"], f"decompose --ranks 1000: every process exits 1 ({status})")
    check(len(errors) == 1 and "cannot give each of 1000 ranks" in errors[0],
          f"decompose --ranks 1000: the error once ({out.stderr!r})")

out, status = under_mpirun(1, ["check", params, *size], scratch / "check_np1")
if out is not None:
    check(status == ["0"] and "particles: 13824" in out.stdout,
          f"mpirun -np 1 sphs check: the plan ({status})")

run = serial(["run", params, *size, "--steps", "2", "-P", "Snapshots:enable=false"],
             scratch / "serial")
check(run.returncode == 0 and run.stderr == "" and "2 steps" in run.stdout,
      f"serial run: exit 0, nothing on stderr ({run.returncode}, {run.stderr!r})")

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
