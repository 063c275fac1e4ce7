#!/usr/bin/python3
"""cooling_box: the temperature of the box against the exact isochoric cooling curve.

The box is uniform and at rest, so every particle cools at the constant density of the
first snapshot: T(t) solves du/dt = -Lambda n_H^2 / rho. The exact curve is, for
Cooling:model primordial_cie, the ODE solved from the KWH96 rates in numpy/scipy
(examples/common/kwh96.py, written separately from the C++), and for constant_lambda
the closed form u = max(u0 - Lambda n_H^2 t / rho, u_min). The run's T comes from the
mean u of each statistics.txt line. Writes cooling_box.png and prints the largest
relative difference; --check exits 1 when it exceeds 1e-3.

usage: plot.py [OUTPUT_FOLDER] [--statistics statistics.txt] [--check]
"""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import kwh96  # noqa: E402
import sphs_analysis as sa  # noqa: E402

MYR = 3.15576e13  # s

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("output", nargs="?", default="output")
parser.add_argument("--statistics", default="statistics.txt")
parser.add_argument("--check", action="store_true")
args = parser.parse_args()

first = sa.all_snapshots(args.output)[0]
par = sa.snapshot_parameters(first)
with h5py.File(first, "r") as f:
    units = {k: float(np.ravel(f["Units"].attrs[k])[0]) for k in f["Units"].attrs}
    rho_internal = float(np.mean(f["PartType0/Density"][:]))
u_L, u_M = units["Unit length in cgs (U_L)"], units["Unit mass in cgs (U_M)"]
u_t = units["Unit time in cgs (U_t)"]
model = par["Cooling:model"].strip('"')
X = float(par["Cooling:H_mass_fraction"])
T_min = float(par["Cooling:minimum_temperature"])
gamma = float(par["EoS:gamma"])
rho = rho_internal * u_M / u_L**3  # g cm^-3
n_H = X * rho / kwh96.M_P

stats = sa.read_statistics(args.statistics)
t = stats["time"] * u_t  # s
u = stats["E_int"] / stats["mass"] * (u_L / u_t) ** 2  # erg / g


dense = np.linspace(0.0, t[-1], 600)
if model == "primordial_cie":
    T_run = np.array([kwh96.temperature(x, X, gamma) for x in u])
    both = kwh96.isochoric_cooling(T_run[0], n_H, np.concatenate([t, dense]), T_min, X, gamma)
    T_exact, curve = both[: len(t)], both[len(t):]
    label = "primordial gas (KWH96)"
elif model == "constant_lambda":
    lam = float(par["Cooling:lambda_nH2_cgs"])
    u_min = kwh96.constant_lambda_energy(T_min, X, gamma)
    T_run = kwh96.constant_lambda_temperature(u, X, gamma)
    T_exact = kwh96.constant_lambda_temperature(np.maximum(u[0] - lam * n_H**2 / rho * t, u_min),
                                                X, gamma)
    curve = kwh96.constant_lambda_temperature(np.maximum(u[0] - lam * n_H**2 / rho * dense, u_min),
                                              X, gamma)
    label = f"constant Lambda / n_H^2 = {lam:g}"
else:
    sys.exit(f"plot.py: Cooling:model is {model}: nothing cools")

error = np.abs(T_run / T_exact - 1.0)
print(f"n_H = {n_H:.4g} cm^-3, T0 = {T_run[0]:.4g} K, {len(t) - 1} steps: largest relative "
      f"difference in T {error.max():.2e} (at t = {t[np.argmax(error)] / MYR:.1f} Myr)")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
top.plot(dense / MYR, curve, "k-", lw=1,
         label="exact (isochoric ODE)" if model == "primordial_cie" else "exact (closed form)")
top.plot(t / MYR, T_run, "o", ms=3, mfc="none", color="C0", label="sphs, end of each step")
top.set_yscale("log")
top.set_ylabel("T [K]")
top.set_title(f"cooling_box: {label}\nat n_H = {n_H:.3g} cm$^{{-3}}$", fontsize=10)
top.legend()
bottom.semilogy(t / MYR, np.maximum(error, 1e-17), ".", color="C0")
bottom.set_xlabel("t [Myr]")
bottom.set_ylabel("|T / T_exact - 1|")
fig.tight_layout()
fig.savefig("cooling_box.png", dpi=120)
print(os.path.abspath("cooling_box.png"))
if args.check and not error.max() < 1e-3:
    sys.exit(1)
