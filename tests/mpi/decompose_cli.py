#!/usr/bin/python3
"""`sphs decompose` on one process (docs/mpi.md "sphs decompose"), on the uniform box at
32^3 (5 x 5 x 5 top cells):

- the report: one row per rank, the ranks' cells add up to the top cells and their
  particles to the particle count, the imbalance line, the edge-cut line;
- --method sfc and metis (and DomainDecomposition:initial_type) each balance the
  uniform box within 1.05;
- the same report on every invocation and on 1 and 2 threads; -o writes the table;
- errors are one line and exit 1: more ranks than top cells, a bad initial_type, SWIFT's
  trigger between 1 and 2, SWIFT's ParMETIS keys; a bad --method exits 2.

Built without METIS (last argument "no-metis"), the METIS methods are one line and exit 1.

usage: decompose_cli.py SPHS EXAMPLES_DIR SCRATCH_DIR [metis|no-metis]
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

sphs, examples, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
with_metis = len(sys.argv) < 5 or sys.argv[4] != "no-metis"
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
params = str(examples / "uniform_box" / "params.yml")
size = ["-P", "Scene:particles_per_side=32"]
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def decompose(*args):
    return subprocess.run([sphs, "decompose", params, *size, *args], cwd=scratch, env=env,
                          capture_output=True, text=True, timeout=120)


def rows(stdout):
    return [tuple(int(x) for x in m.groups()) for m in
            re.finditer(r"^\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)$", stdout, re.M)]


def one_error_line(out, pattern, what, rc=1):
    lines = out.stderr.splitlines()
    check(out.returncode == rc and len(lines) == 1 and re.search(pattern, lines[0]) is not None,
          f"{what}: exit {rc}, one line matching '{pattern}' (exit {out.returncode}, "
          f"stderr {out.stderr!r})")


metis_methods = ("metis", "region", "memory")
if not with_metis:
    for method in metis_methods:
        one_error_line(decompose("--method", method), r"needs METIS, and this sphs was built "
                       r"without it", f"{method} without METIS")
for method in ("sfc", "metis") if with_metis else ("sfc",):
    out = decompose("--ranks", "3", "--method", method)
    check(out.returncode == 0 and out.stderr == "", f"{method}: exit 0, nothing on stderr "
          f"({out.returncode}, {out.stderr!r})")
    r = rows(out.stdout)
    check([k[0] for k in r] == [0, 1, 2], f"{method}: one row per rank ({r})")
    check(sum(k[1] for k in r) == 125 and "top cells: 5 x 5 x 5 = 125" in out.stdout,
          f"{method}: the ranks' cells add up to 125")
    check(sum(k[2] for k in r) == 32768 and "particles: 32768" in out.stdout,
          f"{method}: the ranks' particles add up to 32768")
    m = re.search(r"^imbalance: ([0-9.]+) \(max/mean weight; whole top cells allow no less than "
                  r"1\.\d+\), [0-9.]+ \(max/mean particles\)$", out.stdout, re.M)
    check(m is not None and float(m.group(1)) <= 1.05,
          f"{method}: imbalance <= 1.05 ({m.group(1) if m else 'missing'})")
    check(re.search(r"^edge cut: \d+ of \d+ edges, weight \d+ of \d+ \(", out.stdout, re.M)
          is not None, f"{method}: the edge-cut line")
    print(out.stdout)

# The parameter picks the method; --method overrides it.
a = decompose("--ranks", "4", "-P", "DomainDecomposition:initial_type=sfc")
b = decompose("--ranks", "4", "--method", "sfc", "-P", "DomainDecomposition:initial_type=region")
check(a.returncode == 0 and a.stdout == b.stdout and "method: sfc" in a.stdout,
      "initial_type sfc == --method sfc over initial_type metis")

# Deterministic: twice, and on 1 and 2 threads; the table file.
for method in ("sfc", *metis_methods) if with_metis else ("sfc",):
    first = decompose("--ranks", "4", "--method", method, "--threads", "1")
    again = decompose("--ranks", "4", "--method", method, "--threads", "2", "-o",
                      f"table_{method}.txt")
    check(first.returncode == 0 and first.stdout == again.stdout.replace(
        f"table: table_{method}.txt\n", ""), f"{method}: the same report on 1 and 2 threads")
    table = scratch / f"table_{method}.txt"
    data = [line.split() for line in table.read_text().splitlines()
            if not line.startswith("#")] if table.exists() else []
    check(len(data) == 4 and [int(d[0]) for d in data] == [0, 1, 2, 3]
          and sum(int(d[1]) for d in data) == 125, f"{method}: -o wrote 4 rows of 125 cells")

one_error_line(decompose("--ranks", "126"),
               r"^sphs: error: cannot give each of 126 ranks a top-level cell: the space has "
               r"125 \(5 x 5 x 5\); use at most 125 ranks$", "126 ranks on 125 cells")
one_error_line(decompose("-P", "DomainDecomposition:initial_type=grid"),
               r"DomainDecomposition:initial_type: 'grid' is not an allowed value", "grid")
one_error_line(decompose("-P", "DomainDecomposition:trigger=1.5"),
               r"DomainDecomposition:trigger: 1\.5 is neither a fraction", "trigger 1.5")
one_error_line(decompose("-P", "DomainDecomposition:usemetis=1"),
               r"DomainDecomposition:usemetis: not supported by sphs", "usemetis")
out = decompose("--method", "grid")
check(out.returncode == 2 and "--method" in out.stderr, f"--method grid: exit 2 ({out.returncode})")
check(not any(scratch.glob("*.yml")) and not (scratch / "output").exists(),
      "decompose writes nothing but the -o tables")

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
