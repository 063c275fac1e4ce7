#!/usr/bin/python3
"""Restarts through the real `sphs run`: a run stopped at a checkpoint
and continued with --restart must end with snapshots and a statistics file that
are bitwise those of the uninterrupted run.

Every case runs a small 2D Sedov blast (individual time steps, the limiter on,
so that the particles sit on different time bins at the checkpoint) once
without interruption ("reference") and once interrupted, in its own folder
under SCRATCH, and compares every /PartType0 dataset of every snapshot (exact
equality of the bytes), the snapshot times and statistics.txt byte for byte.

usage: restart_test.py SPHS SCRATCH CASE      (CASE: one of CASES below, or "all")
"""
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

TIMEOUT = 300


def params_text(scheme, kernel, side, time_end, dim=2, conservative_pairs=False):
    # 12 (2D) or 32 (3D) central particles close the second lattice shell (examples/sedov_*).
    return f"""Scene: {{name: sedov_{dim}d, dimension: {dim}, particles_per_side: {side}, energy: 1.0, energy_particles: {12 if dim == 2 else 32}}}
SPH: {{scheme: {scheme}, kernel: {kernel}}}
EoS: {{gamma: 1.6666666666666667}}
TimeIntegration: {{time_end: {time_end}, dt_max: 1e-2, limiter: true, conservative_pairs: {str(conservative_pairs).lower()}}}
Snapshots: {{basename: sedov, subdir: output, time_first: 0, delta_time: 0.01}}
Statistics: {{delta_time: 5e-4, file_name: statistics.txt}}
Restarts: {{subdir: restart, delta_hours: 1.0}}
"""


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def sphs_run(sphs, folder, *args, rc=0):
    cmd = [sphs, "run", "params.yml"] + [str(a) for a in args]
    r = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=TIMEOUT,
                       stdin=subprocess.DEVNULL)
    if r.returncode != rc:
        raise Failure("cd %s && %s: exit status %d, expected %d\nstdout tail:\n%s\nstderr:\n%s"
                      % (folder, " ".join(cmd), r.returncode, rc, r.stdout[-2000:], r.stderr))
    return r.stdout


def fresh(scratch, name, text):
    folder = scratch / name
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    (folder / "params.yml").write_text(text)
    return folder


# Step lines: step, time, dt, bmin, bmax, active, wall (engine/log/step_log.cpp).
STEP = re.compile(r"^\s*(\d+)\s+\S+\s+\S+\s+(\d+)\s+(\d+)\s+(\d+)\s+\S+\s*$", re.M)


def step_lines(stdout):
    return {int(m.group(1)): (int(m.group(2)), int(m.group(3)), int(m.group(4)))
            for m in STEP.finditer(stdout)}


def compare_outputs(ref, run):
    """Every snapshot and statistics.txt of `run` equal to those of `ref`, bitwise."""
    snaps = sorted(p.name for p in (ref / "output").glob("sedov_*.hdf5"))
    got = sorted(p.name for p in (run / "output").glob("sedov_*.hdf5"))
    check(len(snaps) >= 3, "reference wrote only %d snapshots" % len(snaps))
    check(snaps == got, "snapshots differ: reference %s, restarted %s" % (snaps, got))
    for name in snaps:
        with h5py.File(ref / "output" / name, "r") as a, h5py.File(run / "output" / name, "r") as b:
            check(a["Header"].attrs["Time"] == b["Header"].attrs["Time"],
                  "%s: Header/Time %r vs %r" % (name, a["Header"].attrs["Time"],
                                                b["Header"].attrs["Time"]))
            ga, gb = a["PartType0"], b["PartType0"]
            check(sorted(ga.keys()) == sorted(gb.keys()), "%s: datasets differ" % name)
            check(len(ga.keys()) >= 10, "%s: only %s" % (name, list(ga.keys())))
            for d in ga.keys():
                x, y = np.asarray(ga[d]), np.asarray(gb[d])
                if x.shape != y.shape or x.tobytes() != y.tobytes():
                    diff = np.abs(x.astype(float) - y.astype(float)).max() if x.shape == y.shape else None
                    raise Failure("%s: /PartType0/%s differs from the uninterrupted run (max |diff| %s)"
                                  % (name, d, diff))
    a = (ref / "statistics.txt").read_bytes()
    b = (run / "statistics.txt").read_bytes()
    check(a.count(b"\n") > 10, "reference statistics.txt is nearly empty")
    check(a == b, "statistics.txt differs from the uninterrupted run (%d vs %d bytes)" % (len(a), len(b)))
    return len(snaps)


def reference(sphs, scratch, text, name):
    folder = fresh(scratch, name, text)
    out = sphs_run(sphs, folder, "--threads", "1")
    return folder, out


def assert_mixed_bins(stdout_after, n, first_step):
    """The first step after the checkpoint updates only part of the particles:
    they were on different time bins when the checkpoint was written."""
    lines = step_lines(stdout_after)
    check(first_step in lines, "no log line for step %d after the restart" % first_step)
    bmin, bmax, active = lines[first_step]
    check(active < n, "step %d updates all %d particles: the checkpoint was not taken with "
          "particles on different time bins" % (first_step, n))
    check(any(v[0] != v[1] for v in lines.values()), "every step has one time bin only")


# --- cases ----------------------------------------------------------------------------
def case_steps(sphs, scratch, scheme="classic", kernel="cubic", side=24, time_end=0.04, k=20,
               dim=2, conservative_pairs=False):
    """Checkpoint at --steps K (Restarts:enable), continue with --restart on 2 threads."""
    text = params_text(scheme, kernel, side, time_end, dim, conservative_pairs)
    ref, ref_out = reference(sphs, scratch, text, "%s_%s_reference" % (scheme, kernel))
    total = max(step_lines(ref_out))
    check(total > k + 8, "the reference run has only %d steps" % total)
    run = fresh(scratch, "%s_%s_restarted" % (scheme, kernel), text)
    out1 = sphs_run(sphs, run, "--threads", "1", "--steps", k, "-P", "Restarts:enable=true")
    check("checkpoint at step %d" % k in out1, "no checkpoint written at --steps %d" % k)
    check((run / "restart/sphs.rst").is_file(), "restart/sphs.rst missing")
    out2 = sphs_run(sphs, run, "--threads", "2", "--restart", "restart")
    check("continuing from restart/sphs.rst at step %d" % k in out2, "restart banner missing")
    assert_mixed_bins(out2, side**dim, k + 1)
    nsnap = compare_outputs(ref, run)
    return "%d steps, checkpoint at step %d, %d snapshots identical" % (total, k, nsnap)


def case_sphs_hoct4(sphs, scratch):
    return case_steps(sphs, scratch, "sphs", "hoct4", side=24, time_end=0.06, k=9)


def case_conservative_pairs(sphs, scratch):
    """TimeIntegration:conservative_pairs (the reaction loop and its impulses)."""
    return case_steps(sphs, scratch, "sphs", "hoct4", side=24, time_end=0.06, k=9,
                      conservative_pairs=True)


def case_classic_3d(sphs, scratch):
    return case_steps(sphs, scratch, "classic", "cubic", side=12, time_end=0.04, k=9, dim=3)


def case_previous_checkpoint(sphs, scratch):
    """A checkpoint every step (tiny delta_hours): the one before is kept as .prev, no
    temporary is left; continuing from the .prev one (one step earlier) still gives the
    uninterrupted run, the statistics lines written after it being dropped."""
    text = params_text("classic", "cubic", 24, 0.04)
    ref, _ = reference(sphs, scratch, text, "prev_reference")
    run = fresh(scratch, "prev_restarted", text)
    k = 30
    out1 = sphs_run(sphs, run, "--threads", "1", "--steps", k, "-P", "Restarts:enable=true",
                    "-P", "Restarts:delta_hours=1e-12")
    check(out1.count("checkpoint at step") >= k, "not a checkpoint every step")
    files = sorted(p.name for p in (run / "restart").iterdir())
    check(files == ["sphs.rst", "sphs.rst.prev"], "restart folder holds %s" % files)
    (run / "restart/sphs.rst").unlink()  # only .prev left: used with a warning
    out2 = sphs_run(sphs, run, "--threads", "1", "--restart", "restart")
    check("warning: restart/sphs.rst is missing; continuing from the previous checkpoint" in out2,
          "no warning about continuing from .prev")
    check("continuing from restart/sphs.rst.prev at step %d" % (k - 1) in out2,
          "did not continue from the step before")
    nsnap = compare_outputs(ref, run)
    return "continued from .prev at step %d, %d snapshots identical" % (k - 1, nsnap)


def case_twice(sphs, scratch):
    """Stopped and continued twice, the second leg with a changed (allowed) parameter
    (snapshot cadence unchanged, Statistics:delta_time given again with its value)."""
    text = params_text("classic", "cubic", 24, 0.04)
    ref, _ = reference(sphs, scratch, text, "twice_reference")
    run = fresh(scratch, "twice_restarted", text)
    sphs_run(sphs, run, "--threads", "2", "--steps", 12, "-P", "Restarts:enable=true")
    sphs_run(sphs, run, "--threads", "1", "--steps", 28, "--restart", "restart",
             "-P", "Restarts:enable=true")
    out = sphs_run(sphs, run, "--threads", "1", "--restart", "restart",
                   "-P", "TimeIntegration:dt_min=1e-11")
    check("restart: TimeIntegration:dt_min: 1e-10 -> 1e-11" in out, "changed parameter not logged")
    check((run / "output/used_parameters.step28.yml").is_file(),
          "output/used_parameters.step28.yml missing")
    nsnap = compare_outputs(ref, run)
    return "checkpoints at steps 12 and 28, %d snapshots identical" % nsnap


def case_sigterm(sphs, scratch, sig=signal.SIGTERM):
    """SIGTERM to a running sphs: a checkpoint, exit status 3, the resume command in the
    log; that command continues the run to the uninterrupted result."""
    text = params_text("classic", "cubic", 24, 0.04)
    ref, _ = reference(sphs, scratch, text, "signal_reference")
    run = fresh(scratch, "signal_restarted", text)
    cmd = [sphs, "run", "params.yml", "--threads", "1"]
    p = subprocess.Popen(cmd, cwd=run, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         stdin=subprocess.DEVNULL)
    lines = []
    for line in p.stdout:
        lines.append(line)
        m = STEP.match(line)
        if m and int(m.group(1)) >= 3:
            p.send_signal(sig)
            break
    out, err = p.communicate(timeout=TIMEOUT)
    out = "".join(lines) + out
    check(p.returncode == 3, "exit status %d after %s, expected 3\n%s\n%s"
          % (p.returncode, sig.name, out[-1500:], err))
    check(err == "", "stderr not empty: %r" % err)
    m = re.search(r"%s received: checkpoint written to restart; resume with: (.*)$" % sig.name,
                  out, re.M)
    check(m, "no resume message in the log:\n" + out[-1500:])
    stopped = max(step_lines(out))
    resume = m.group(1).split()
    check(resume[:3] == ["sphs", "run", "params.yml"] and resume[-2:] == ["--restart", "restart"],
          "resume command %r" % m.group(1))
    r = subprocess.run([sphs] + resume[1:] + ["--threads", "1"], cwd=run, capture_output=True,
                       text=True, timeout=TIMEOUT)
    check(r.returncode == 0, "resume failed: %s" % r.stderr)
    nsnap = compare_outputs(ref, run)
    return "stopped at step %d, %d snapshots identical" % (stopped, nsnap)


def case_sigint(sphs, scratch):
    # Restarts:enable is false here as well: a stopped run is checkpointed anyway.
    return case_sigterm(sphs, scratch, signal.SIGINT)


CASES = {"steps": case_steps, "sphs_hoct4": case_sphs_hoct4, "classic_3d": case_classic_3d,
         "conservative_pairs": case_conservative_pairs, "previous": case_previous_checkpoint,
         "twice": case_twice, "sigterm": case_sigterm, "sigint": case_sigint}


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    sphs = str(Path(sys.argv[1]).resolve())
    scratch = Path(sys.argv[2]).resolve()
    names = list(CASES) if sys.argv[3] == "all" else [sys.argv[3]]
    failed = 0
    for name in names:
        try:
            print("PASS %s: %s" % (name, CASES[name](sphs, scratch / name)))
        except Failure as e:
            failed += 1
            print("FAIL %s: %s" % (name, e))
        sys.stdout.flush()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
