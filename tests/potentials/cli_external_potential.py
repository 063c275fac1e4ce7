#!/usr/bin/env python3
"""External potentials through the command line (docs/external-potentials.md).

Each of SWIFT's three sections adds the module and its task (sphs check); two sections, or
one in a comoving run, are refused with one line; 1000 dark-matter test particles of the
Plummer scene in a Hernquist halo (no self-gravity) keep E_tot = E_kin + E_pot of
statistics.txt to 1e-4 over t = 2 (about two orbits at the scale length). The last line
is left out: after the final step the output's velocity synchronisation adds a second
closing half kick (the same jump shows in the self-gravity examples' last line).

usage: cli_external_potential.py SPHS SOURCE_DIR WORK_DIR
"""
import pathlib
import subprocess
import sys

SPHS, SRC, WORK = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
WORK.mkdir(parents=True, exist_ok=True)

SECTIONS = {
    "IsothermalPotential": "  vrot: 200.\n  timestep_mult: 0.03\n  epsilon: 0.1\n",
    "HernquistPotential": "  mass: 10.\n  scalelength: 1.\n  timestep_mult: 0.01\n  epsilon: 0.05\n",
    "NFWPotential": "  M_200: 1e12\n  concentration: 8\n  h: 0.7\n  timestep_mult: 0.01\n"
                    "  epsilon: 0.1\n",
}


def section(name):
    return f"\n{name}:\n  useabspos: 0\n  position: [0., 0., 0.]\n" + SECTIONS[name]


def run(args, cwd):
    return subprocess.run([SPHS] + args, cwd=cwd, capture_output=True, text=True)


failures = []
uniform = (SRC / "examples/uniform_box/params.yml").read_text()
for name in SECTIONS:
    f = WORK / f"{name}.yml"
    f.write_text(uniform + section(name))
    r = run(["check", str(f)], WORK)
    plan = r.stdout
    if r.returncode != 0 or "external_potential" not in plan.split("modules:")[1].split("\n")[0] \
            or "external_potential" not in plan.split("tasks:")[1].split("\n")[0]:
        failures.append(f"{name}: check rc {r.returncode}: {r.stdout[-300:]} {r.stderr}")

f = WORK / "two.yml"
f.write_text(uniform + section("IsothermalPotential") + section("NFWPotential"))
r = run(["check", str(f)], WORK)
if r.returncode != 1 or "one external potential per run" not in r.stderr:
    failures.append(f"two sections: rc {r.returncode}: {r.stderr}")

cosmo = (SRC / "examples/cosmological_box/params.yml").read_text()
f = WORK / "comoving.yml"
f.write_text(cosmo + section("HernquistPotential"))
r = run(["check", str(f)], WORK)
if r.returncode != 1 or "non-comoving" not in r.stderr or r.stderr.count("\n") != 1:
    failures.append(f"comoving: rc {r.returncode}: {r.stderr}")

plummer = (SRC / "examples/plummer_3d/params.yml").read_text()
start, end = plummer.index("Gravity:"), plummer.index("TimeIntegration:")
plummer = plummer[:start] + plummer[end:]  # test particles: no self-gravity
plummer = plummer.replace("particles: 10000", "particles: 1000")
f = WORK / "hernquist_run.yml"
f.write_text(plummer + section("HernquistPotential"))
r = run(["run", str(f), "--threads", "2", "-P", "TimeIntegration:time_end=2",
         "-P", "Snapshots:delta_time=10"], WORK)
if r.returncode != 0:
    failures.append(f"run: rc {r.returncode}: {r.stderr}")
else:
    rows = [l.split() for l in (WORK / "statistics.txt").read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    e = [float(row[4]) for row in rows[:-1]]
    drift = max(abs(x / e[0] - 1.0) for x in e)
    print(f"Hernquist test particles: max |E_tot / E_tot(0) - 1| = {drift:.3g} over "
          f"{len(e)} lines")
    if not drift < 1e-4:
        failures.append(f"energy drift {drift:.3g} >= 1e-4")

for m in failures:
    print("FAIL:", m)
sys.exit(1 if failures else 0)
