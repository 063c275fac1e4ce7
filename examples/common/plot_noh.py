#!/usr/bin/python3
"""Noh implosion (noh_2d / noh_3d): density and radial velocity against r for
the last snapshot, with the exact solution (physics.md 8.6, Noh 1987).
Prints the relative error of the median post-shock density in
0.5 r_s < r < 0.9 r_s (outside the wall-heating core) against
rho0 ((gamma+1)/(gamma-1))^nu (16 in 2D, 64 in 3D), and the NaN count."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

# The problem folder that ran this script (runpy sets PROBLEM; see ../<problem>/plot.py).
name = globals().get("PROBLEM") or os.path.basename(os.path.dirname(os.path.abspath(__file__)))
parser = sa.standard_arguments(__doc__, f"{name}.png")
parser.add_argument("--max-density-error", type=float, default=0.15,
                    help="--check threshold on the post-shock density error "
                    "(validation suite: 15%%)")
args = parser.parse_args()
plt = sa.setup_matplotlib()

snap = sa.read_snapshot(sa.pick_snapshot(args.snapshot))
t, nu = snap["time"], snap["dimension"]
gamma = sa.parameter(snap, "EoS:gamma", 5.0 / 3.0)
rho0 = sa.parameter(snap, "Scene:density", 1.0)
speed = sa.parameter(snap, "Scene:speed", 1.0)
L = sa.parameter(snap, "Scene:box_size", 2.0)
r, vr = sa.radial_velocity(snap, [0.5 * L] * 3)
rho = snap["Density"]
rs = 0.5 * (gamma - 1) * speed * t
post = rho0 * ((gamma + 1) / (gamma - 1)) ** nu
shell = (r > 0.5 * rs) & (r < 0.9 * rs)
measured = float(np.median(rho[shell])) if shell.any() else float("nan")
nans = int(sum(np.count_nonzero(~np.isfinite(snap[k])) for k in
               ("Coordinates", "Velocities", "Density", "Pressure", "InternalEnergy") if k in snap))
errors = {"post_shock_density": measured, "post_shock_density_error": abs(measured / post - 1),
          "nan_count": nans}

fine = np.linspace(1e-4, 0.5 * L, 2000)
rho_f, v_f, _ = sa.noh_solution(fine, t, nu, gamma, speed, rho0)
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
axes[0].plot(r, rho, ".", ms=1.5, alpha=0.5, label="sphs", rasterized=True)
axes[0].plot(fine, rho_f, "k-", lw=1, label="exact")
axes[0].set_ylabel(r"$\rho$")
axes[1].plot(r, vr, ".", ms=1.5, alpha=0.5, rasterized=True)
axes[1].plot(fine, v_f, "k-", lw=1)
axes[1].set_ylabel(r"$v_r$")
for ax in axes:
    ax.set_xlabel("r")
    ax.set_xlim(0, 0.5 * L)
    ax.axvspan(0.5 * rs, 0.9 * rs, color="0.9")
axes[0].legend()
fig.suptitle(f"{name}: t = {t:.3f}, N = {len(r)}, post-shock rho = {measured:.2f} "
             f"(exact {post:.0f})")
fig.tight_layout()
fig.savefig(args.output, dpi=100)
print(f"wrote {args.output}")
sa.finish(errors, {"post_shock_density_error": args.max_density_error, "nan_count": 0}, args.check)
