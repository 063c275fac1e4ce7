#!/usr/bin/python3
"""Radiative cooling through the real `sphs` (section Cooling, docs/cooling.md), in the
units of a galaxy (kpc, Msun, km/s) at n_H ~ 0.1 cm^-3. Cases:
  plan          the cooling module and its task are in the plan exactly when the section
                has a model other than none;
  closed_form   a uniform periodic box with constant Lambda (hydro on): the temperature of
                every statistics line against u(t) = max(u0 - Lambda n_H^2 / rho t, u_min),
                to 1e-10 (rounding), at steps of 0.025 and 2 cooling times; E_int + E_rad
                constant to 1e-10 (nothing moves); the snapshot's RadiatedEnergies sum to
                the E_rad column;
  energy        a radiative blast (Sedov, classic SPH): E_kin + E_int + E_rad conserved to
                the hydrodynamics' own tolerance on the blast without cooling (1.1e-2
                measured), and to 1e-3 with cooling_tstep_mult 0.1 (4.2e-4 measured);
  threads       the blast with primordial cooling on 1 and 2 threads: snapshots and
                statistics.txt bitwise identical;
  restart       the blast stopped at a checkpoint with particles on several time bins and
                continued on 2 threads: bitwise the uninterrupted run;
  comoving      a uniform comoving gas with constant Lambda against its exact entropy and
                radiated energy (1e-6; second order in a step's ln a);
  example       examples/cooling_box (primordial gas from 1e7 K, steps up to many cooling
                times): its plot.py --check, T within 1e-3 of the ODE solution from the
                KWH96 rates in numpy (2e-6 measured).
usage: cooling_runs.py SPHS SCRATCH CASE     (CASE: one of CASES below, or "all")
"""
import re
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "restart"))
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples" / "common"))
from restart_test import Failure, check, fresh, step_lines  # noqa: E402
from kwh96 import K_B, M_P, constant_lambda_energy  # noqa: E402
from sphs_analysis import read_statistics  # noqa: E402

TIMEOUT = 120
UNITS = {"UnitMass_in_cgs": 1.98841e33, "UnitLength_in_cgs": 3.0856775814913673e21,
         "UnitVelocity_in_cgs": 1e5, "UnitCurrent_in_cgs": 1, "UnitTemp_in_cgs": 1}
U_TIME = UNITS["UnitLength_in_cgs"] / UNITS["UnitVelocity_in_cgs"]
U_DENSITY = UNITS["UnitMass_in_cgs"] / UNITS["UnitLength_in_cgs"] ** 3
U_ENERGY = UNITS["UnitVelocity_in_cgs"] ** 2  # per unit mass
GAMMA = 5.0 / 3.0


def units_text():
    return "InternalUnitSystem: {%s}\n" % ", ".join(f"{k}: {v!r}" for k, v in UNITS.items())


def box_text(cooling, cfl=0.1, time_end=4e-3):
    """8^3 uniform lattice at rest, n_H = 0.09 cm^-3 (rho = 3e6 Msun/kpc^3), T ~ 1e6 K."""
    return units_text() + f"""Scene: {{name: uniform_box, dimension: 3, particles_per_side: 8, box_size: 1.0, density: 3.0e6, pressure: 4.0e10}}
SPH: {{scheme: sphs, kernel: hoct4, CFL_condition: {cfl}}}
EoS: {{gamma: 1.6666666666666667}}
TimeIntegration: {{time_end: {time_end}, dt_max: 1e-2, time_bins: dt_max}}
{cooling}
Snapshots: {{basename: box, subdir: output, time_first: 0, delta_time: {time_end}}}
Statistics: {{delta_time: 0, file_name: statistics.txt}}
"""


def blast_text(cooling, time_end=0.01):
    """A blast of 5.6e8 (1.1e52 erg) in 1728 particles of the same gas at ~1e4 K: the hot
    centre (~5e5 K) cools in about a step while it expands."""
    return units_text() + f"""Scene: {{name: sedov_3d, dimension: 3, particles_per_side: 12, energy: 5.6e8, density: 3.0e6, pressure: 4.0e8, energy_particles: 32}}
SPH: {{scheme: classic, kernel: cubic}}
EoS: {{gamma: 1.6666666666666667}}
TimeIntegration: {{time_end: {time_end}, dt_max: 1e-3, limiter: true}}
{cooling}
Snapshots: {{basename: blast, subdir: output, time_first: 0, delta_time: 0.0025}}
Statistics: {{delta_time: 2.5e-4, file_name: statistics.txt}}
Restarts: {{subdir: restart, delta_hours: 1.0}}
"""


LAMBDA = "Cooling: {model: constant_lambda, lambda_nH2_cgs: 1.0e-22, minimum_temperature: 2.0e4%s}"
LAMBDA_AT = "Cooling: {model: constant_lambda, lambda_nH2_cgs: %g, minimum_temperature: 2.0e4%s}"
PRIMORDIAL = "Cooling: {model: primordial_cie, minimum_temperature: 1.0e4}"


def sphs(binary, folder, *args, command="run"):
    cmd = [binary, command, "params.yml"] + [str(a) for a in args]
    r = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=TIMEOUT,
                       stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        raise Failure("cd %s && %s: exit status %d\n%s\n%s"
                      % (folder, " ".join(cmd), r.returncode, r.stdout[-2000:], r.stderr))
    return r.stdout


def same_outputs(a, b, pattern):
    """Every /PartType0 dataset of every snapshot and statistics.txt identical bytes."""
    snaps = sorted(p.name for p in (a / "output").glob(pattern))
    check(len(snaps) >= 3 and snaps == sorted(p.name for p in (b / "output").glob(pattern)),
          f"snapshots {snaps}")
    for name in snaps:
        with h5py.File(a / "output" / name, "r") as fa, h5py.File(b / "output" / name, "r") as fb:
            ga, gb = fa["PartType0"], fb["PartType0"]
            check("RadiatedEnergies" in ga and sorted(ga) == sorted(gb), f"{name}: datasets")
            for d in ga:
                check(np.asarray(ga[d]).tobytes() == np.asarray(gb[d]).tobytes(),
                      f"{name}: /PartType0/{d} differs")
    sa, sb = (a / "statistics.txt").read_bytes(), (b / "statistics.txt").read_bytes()
    check(sa.count(b"\n") > 20 and sa == sb, "statistics.txt differs")
    return len(snaps)


# --- cases ------------------------------------------------------------------------------
def case_plan(binary, scratch):
    on = sphs(binary, fresh(scratch, "on", box_text(LAMBDA % "")), command="check")
    check("modules: hydro cooling" in on, "no cooling module in the plan:\n" + on)
    tasks = re.search(r"^tasks: (.*)$", on, re.M).group(1).split()
    check("cooling" in tasks and tasks.index("force") < tasks.index("cooling"),
          f"tasks: {tasks}")
    for name, section in (("none", "Cooling: {model: none}"), ("absent", "")):
        out = sphs(binary, fresh(scratch, name, box_text(section)), command="check")
        check("cooling" not in out, f"Cooling {name}: the plan has cooling:\n{out}")
    return "cooling module and task with a model, none without"


def case_closed_form(binary, scratch):
    X, T_min = 0.76, 2e4
    report = []
    # Steps below 0.05 cooling times (the time-step limit), and the Courant steps alone
    # with a cooling time ten times shorter (the first step is 2 initial cooling times).
    for label, lam, mult, t_end in (("cooling_tstep_mult 0.05", 1e-22, 0.05, 4e-3),
                                    ("Courant steps", 1e-21, 0.0, 4e-3)):
        cooling = LAMBDA_AT % (lam, f", cooling_tstep_mult: {mult}" if mult else "")
        folder = fresh(scratch, label.replace(" ", "_"), box_text(cooling, 0.1, t_end))
        out = sphs(binary, folder, "--threads", "2")
        with h5py.File(folder / "output/box_0000.hdf5", "r") as f:
            rho = f["PartType0/Density"][:] * U_DENSITY
            u0 = f["PartType0/InternalEnergy"][:] * U_ENERGY
        check(np.ptp(rho) <= 1e-12 * rho.mean() and np.ptp(u0) <= 1e-12 * u0.mean(),
              "the lattice is not uniform")
        n_H = X * rho[0] / M_P
        rate = lam * n_H ** 2 / rho[0]  # erg g^-1 s^-1
        t_cool = u0[0] / rate
        s = read_statistics(folder / "statistics.txt")
        u = s["E_int"] / s["mass"] * U_ENERGY
        u_min = constant_lambda_energy(T_min, X, GAMMA)
        exact = np.maximum(u0[0] - rate * s["time"] * U_TIME, u_min)
        mu = 4.0 / (3.0 + 5.0 * X)  # ionised: every T here is >= 2e4 K
        T, T_exact = (GAMMA - 1) * mu * M_P * u / K_B, (GAMMA - 1) * mu * M_P * exact / K_B
        err = np.abs(T / T_exact - 1).max()
        check(err < 1e-10, f"{label}: T against the closed form within {err:.2e} (1e-10)")
        check(T[-1] == T.min() and abs(T[-1] / T_min - 1) < 1e-10,
              f"{label}: ends at {T[-1]:.6g} K, not at the floor")
        drift = np.abs((s["E_int"] + s["E_rad"]) / s["E_int"][0] - 1).max()
        check(drift < 1e-10, f"{label}: E_int + E_rad varies by {drift:.2e} (1e-10)")
        steps = max(step_lines(out))
        hot = np.where(T[:-1] > T_min * (1 + 1e-9))[0]  # steps that start above the floor
        dt = (s["time"][hot + 1] - s["time"][hot]).max() * U_TIME / t_cool
        with h5py.File(folder / "output/box_0001.hdf5", "r") as f:
            E = f["PartType0/RadiatedEnergies"][:].sum()
        check(abs(E / s["E_rad"][-1] - 1) < 1e-12, "RadiatedEnergies do not sum to E_rad")
        report.append(f"{label}: {steps} steps (longest {dt:.3g} t_cool), T within {err:.1e}, "
                      f"E_int + E_rad within {drift:.1e}")
    return "; ".join(report)


def energy_error(folder):
    s = read_statistics(folder / "statistics.txt")
    E = s["E_kin"] + s["E_int"] + s.get("E_rad", 0.0)
    return np.abs(E / E[0] - 1).max(), s


def case_energy(binary, scratch):
    hydro_only = fresh(scratch, "no_cooling", blast_text(""))
    sphs(binary, hydro_only, "--threads", "2", "-P", "Snapshots:enable=false")
    tolerance, _ = energy_error(hydro_only)
    report = [f"hydro alone {tolerance:.2e}"]
    for label, extra, bound in (("no time-step limit", "", tolerance),
                                ("cooling_tstep_mult 0.1", ", cooling_tstep_mult: 0.1", 1e-3)):
        folder = fresh(scratch, label.replace(" ", "_"), blast_text(LAMBDA % extra))
        sphs(binary, folder, "--threads", "2", "-P", "Snapshots:enable=false")
        err, s = energy_error(folder)
        radiated = s["E_rad"][-1] / (s["E_kin"][0] + s["E_int"][0])
        check(radiated > 0.3, f"{label}: only {radiated:.2f} of the energy radiated")
        check(err <= bound, f"{label}: E_kin + E_int + E_rad within {err:.2e}, bound {bound:.2e}")
        report.append(f"{label} {err:.2e} ({100 * radiated:.0f}% radiated)")
    return "energy conserved: " + ", ".join(report)


def case_threads(binary, scratch):
    text = blast_text(PRIMORDIAL)
    one, two = fresh(scratch, "one", text), fresh(scratch, "two", text)
    sphs(binary, one, "--threads", "1")
    sphs(binary, two, "--threads", "2")
    return f"{same_outputs(one, two, 'blast_*.hdf5')} snapshots and statistics bitwise on 1 and 2 threads"


def case_restart(binary, scratch, k=9):
    text = blast_text(LAMBDA % "")
    ref = fresh(scratch, "reference", text)
    total = max(step_lines(sphs(binary, ref, "--threads", "1")))
    run = fresh(scratch, "restarted", text)
    out1 = sphs(binary, run, "--threads", "1", "--steps", k, "-P", "Restarts:enable=true")
    check(f"checkpoint at step {k}" in out1, "no checkpoint")
    out2 = sphs(binary, run, "--threads", "2", "--restart", "restart")
    lines = step_lines(out2)
    check(lines[k + 1][2] < 12 ** 3, f"step {k + 1} updates every particle: one time bin only")
    n = same_outputs(ref, run, "blast_*.hdf5")
    return f"{total} steps, checkpoint at step {k}, {n} snapshots and statistics bitwise"


def case_comoving(binary, scratch):
    """A uniform gas at rest in comoving coordinates (Einstein-de Sitter, h = 1, no gravity)
    from a = 0.5 to 1 with constant Lambda: the physical density is rho'/a^3, so at
    gamma = 5/3 the entropy loses dA/dt = -(2/3) Lambda X^2 rho'^(1/3) / (m_p^2 a), i.e.
    A = A0 - (2/3) Lambda X^2 rho'^(1/3) / m_p^2 * 2 (a^1/2 - a0^1/2) / H0, while the
    adiabatic expansion takes u = 1.5 A rho'^(2/3) / a^2; E_rad = M Lambda X^2 rho' / m_p^2
    (2/3) (a0^-3/2 - a^-3/2) / H0 (physical). Statistics every step (the step ends, where
    every particle has been cooled). The update takes rho' / a^3 with a at the middle of
    the step's ln a: second order in the step (dt_max 2e-3 in ln a; measured 8e-8 on A, and
    the radiated energy is exact there for this background, 4e-14); bounds 1e-6."""
    X, lam, H0 = 0.76, 1e-23, 100.0 * 1e5 / 3.0856775814913673e24  # s^-1
    mpc, msun10 = 3.0856775814913673e24, 1.98841e43
    text = f"""InternalUnitSystem: {{UnitMass_in_cgs: {msun10!r}, UnitLength_in_cgs: {mpc!r}, UnitVelocity_in_cgs: 1e5, UnitCurrent_in_cgs: 1, UnitTemp_in_cgs: 1}}
Cosmology: {{h: 1.0, a_begin: 0.5, a_end: 1.0, Omega_cdm: 0.0, Omega_b: 1.0, Omega_lambda: 0.0}}
Scene: {{name: uniform_box, dimension: 3, particles_per_side: 8, box_size: 64.0, density: 27.7536627, pressure: 3.7e4}}
SPH: {{scheme: classic, kernel: cubic}}
EoS: {{gamma: 1.6666666666666667}}
TimeIntegration: {{dt_max: 0.002}}
Cooling: {{model: constant_lambda, lambda_nH2_cgs: {lam}, minimum_temperature: 0}}
Snapshots: {{basename: box, subdir: output, scale_factor_first: 0.5, delta_time: 2.0}}
Statistics: {{delta_time: 0, file_name: statistics.txt}}
"""
    folder = fresh(scratch, "comoving", text)
    sphs(binary, folder, "--threads", "2")
    s = read_statistics(folder / "statistics.txt")
    a = s["a"]
    with h5py.File(folder / "output/box_0000.hdf5", "r") as f:
        rho_c = float(f["PartType0/Density"][0]) * msun10 / mpc**3  # comoving rho', cgs
    u_c = s["E_int"] / s["mass"] * 1e10  # u' = a^2 u [erg/g]
    A = u_c / (1.5 * rho_c ** (2.0 / 3.0))
    k = (2.0 / 3.0) * lam * X**2 * rho_c ** (1.0 / 3.0) / M_P**2
    A_exact = A[0] - k * 2.0 * (np.sqrt(a) - np.sqrt(a[0])) / H0
    err = np.abs(A / A_exact - 1).max()
    lost = 1 - A[-1] / A[0]
    check(0.2 < lost < 0.8, f"the entropy lost {lost:.2f} of itself")
    check(err < 1e-6, f"A against the exact solution within {err:.2e} (1e-6)")
    E_exact = (s["mass"] * msun10 * lam * X**2 * rho_c / M_P**2 * (2.0 / 3.0)
               * (a[0] ** -1.5 - a ** -1.5) / H0) / (msun10 * 1e10)
    e_rad = np.abs(s["E_rad"][1:] / E_exact[1:] - 1).max()
    check(e_rad < 1e-6, f"E_rad against the exact radiated energy within {e_rad:.2e} (1e-6)")
    # The primordial model there (Compton cooling at the pass's redshift, comparable to
    # free-free at n_H ~ 1e-4 cm^-3): it runs and radiates.
    primordial = fresh(scratch, "primordial", text.replace(
        f"model: constant_lambda, lambda_nH2_cgs: {lam}", "model: primordial_cie"))
    sphs(binary, primordial, "--threads", "2")
    p = read_statistics(primordial / "statistics.txt")
    check(np.all(np.isfinite(p["E_int"])) and p["E_rad"][-1] > 0, "primordial: no radiation")
    return (f"a 0.5 to 1, {100 * lost:.0f}% of the entropy radiated: A within {err:.1e}, "
            f"E_rad within {e_rad:.1e} of the exact solution; primordial radiates "
            f"{p['E_rad'][-1] * p['a'][0] ** 2 / p['E_int'][0]:.2g} of its physical E_int(0)")


def case_example(binary, scratch):
    example = Path(__file__).resolve().parents[2] / "examples" / "cooling_box"
    folder = fresh(scratch, "cooling_box", (example / "params.yml").read_text())
    sphs(binary, folder, "--threads", "2")
    r = subprocess.run(["/usr/bin/python3", str(example / "plot.py"), "--check"], cwd=folder,
                       capture_output=True, text=True, timeout=TIMEOUT)
    check(r.returncode == 0, f"plot.py --check: {r.stdout}{r.stderr}")
    return r.stdout.splitlines()[0]


CASES = {"plan": case_plan, "closed_form": case_closed_form, "energy": case_energy,
         "threads": case_threads, "restart": case_restart, "comoving": case_comoving,
         "example": case_example}


def run(binary, scratch, name):
    try:
        print(f"PASS {name}: {CASES[name](binary, scratch / name)}", flush=True)
        return True
    except Failure as e:
        print(f"FAIL {name}: {e}", flush=True)
        return False


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    binary, scratch = str(Path(sys.argv[1]).resolve()), Path(sys.argv[2]).resolve()
    names = list(CASES) if sys.argv[3] == "all" else [sys.argv[3]]
    return 0 if all([run(binary, scratch, name) for name in names]) else 1


if __name__ == "__main__":
    sys.exit(main())
