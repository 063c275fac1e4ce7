#!/usr/bin/python3
"""Sedov-Taylor blast (sedov_2d / sedov_3d): radial profiles of density, radial
velocity and pressure of the last snapshot against the similarity solution
(physics.md 10.2, Sedov 1959; integrated here independently with RK4).
Prints the shock-radius error (measured = where the binned radial velocity
falls through half its post-shock value) relative to R = xi0 (E t^2/rho0)^(1/(nu+2)), the total-energy
error, and the L1 of the binned density profile."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

# The problem folder that ran this script (runpy sets PROBLEM; see ../<problem>/plot.py).
name = globals().get("PROBLEM") or os.path.basename(os.path.dirname(os.path.abspath(__file__)))
parser = sa.standard_arguments(__doc__, f"{name}.png")
parser.add_argument("--max-radius-error", type=float, default=0.03,
                    help="--check threshold on |R_measured/R - 1| (validation suite: 3%%)")
parser.add_argument("--max-energy-error", type=float, default=0.01,
                    help="--check threshold on the relative energy error (validation suite: 1%%)")
args = parser.parse_args()
plt = sa.setup_matplotlib()

snap = sa.read_snapshot(sa.pick_snapshot(args.snapshot))
t, nu = snap["time"], snap["dimension"]
if t <= 0:
    sys.exit("plot.py: the snapshot is at t = 0; pass a later one")
gamma = sa.parameter(snap, "EoS:gamma", 5.0 / 3.0)
E = sa.parameter(snap, "Scene:energy", 1.0)
rho0 = sa.parameter(snap, "Scene:density", 1.0)
P0 = sa.parameter(snap, "Scene:pressure", 1e-6)
L = sa.parameter(snap, "Scene:box_size", 1.0)
r, vr = sa.radial_velocity(snap, [0.5 * L] * 3)
rho, P = snap["Density"], snap["Pressure"]

fine = np.linspace(0, 0.5 * L, 2000)
rho_f, v_f, P_f, R = sa.sedov_solution(fine, t, nu, gamma, E, rho0, P0)
centres, rho_bin = sa.binned_mean(r, rho, 0, 0.5 * L, 60)
# Shock radius: the outermost radius where the binned radial velocity falls through
# half the post-shock value v_s = 2/(gamma+1) * 2R/((nu+2)t): v = 0 ahead of the shock,
# so a symmetric smoothing of the jump keeps its half-height at the shock (the
# density peak lags by ~H/2 and flattens at HOCT4's large H).
v_half = 0.5 * 2 / (gamma + 1) * 2 * R / ((nu + 2) * t)
v_centres, v_bin = sa.binned_mean(r, vr, 0, 0.5 * L, 100)
R_measured = 0.0
for b in range(len(v_centres) - 1, 0, -1):
    if v_bin[b - 1] >= v_half > v_bin[b]:
        f0, f1 = v_bin[b - 1], v_bin[b]
        R_measured = v_centres[b - 1] + (v_centres[b] - v_centres[b - 1]) * (f0 - v_half) / (f0 - f1)
        break
m = snap["Masses"]
v2 = np.sum(snap["Velocities"] ** 2, axis=1)
energy = np.sum(m * (0.5 * v2 + snap["InternalEnergy"]))
energy_expected = E + P0 / (gamma - 1) * L**nu
rho_bin_exact = np.interp(centres, fine, rho_f)
errors = {"shock_radius_error": abs(R_measured / R - 1), "energy_error":
          abs(energy / energy_expected - 1),
          "L1_binned_density": float(np.mean(np.abs(rho_bin - rho_bin_exact)))}

fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, sim, ex, label in ((axes[0], rho, rho_f, r"$\rho$"), (axes[1], vr, v_f, r"$v_r$"),
                           (axes[2], P, P_f, r"$P$")):
    ax.plot(r, sim, ".", ms=1.5, color="C0", alpha=0.5, label="sphs", rasterized=True)
    ax.plot(fine, ex, "-", color="k", lw=1, label="similarity solution")
    ax.axvline(R, color="k", ls=":", lw=0.8)
    ax.set_xlabel("r")
    ax.set_ylabel(label)
    ax.set_xlim(0, min(0.5 * L, 1.5 * R))
axes[0].legend()
fig.suptitle(f"{name}: t = {t:.3f}, N = {len(r)}, R = {R:.4f}, "
             f"R_measured = {R_measured:.4f}")
fig.tight_layout()
fig.savefig(args.output, dpi=100)
print(f"wrote {args.output}")
sa.finish(errors, {"shock_radius_error": args.max_radius_error,
                   "energy_error": args.max_energy_error}, args.check)
