#!/usr/bin/python3
"""Sod shock tube (sod_1d / sod_3d): density, velocity, pressure and internal
energy of the last snapshot against the exact Riemann solution (physics.md
10.1, Toro 2009 ch. 4). Both interfaces of the periodic [0, 2) tube are folded
onto s = x - x_interface in [-0.5, 0.5]. Prints the L1 errors, per particle
(1/N sum |q_i - q(s_i)|) and binned (100 bins, volume-weighted), for rho, v, P."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

# The problem folder that ran this script (runpy sets PROBLEM; see ../<problem>/plot.py).
name = globals().get("PROBLEM") or os.path.basename(os.path.dirname(os.path.abspath(__file__)))
parser = sa.standard_arguments(__doc__, f"{name}.png")
parser.add_argument("--max-l1-density", type=float, default=0.01,
                    help="--check threshold on the per-particle L1 of rho (validation suite: 0.01)")
args = parser.parse_args()
plt = sa.setup_matplotlib()

snap = sa.read_snapshot(sa.pick_snapshot(args.snapshot))
t = snap["time"]
gamma = sa.parameter(snap, "EoS:gamma", 5.0 / 3.0)
left = (sa.parameter(snap, "Scene:left_density", 1.0), 0.0,
        sa.parameter(snap, "Scene:left_pressure", 1.0))
right = (sa.parameter(snap, "Scene:right_density", 0.125), 0.0,
         sa.parameter(snap, "Scene:right_pressure", 0.1))
s, v = sa.sod_fold(snap["Coordinates"][:, 0], snap["Velocities"][:, 0])
rho, P, u = snap["Density"], snap["Pressure"], snap["InternalEnergy"]

if t <= 0:
    sys.exit("plot.py: the snapshot is at t = 0; pass a later one")
exact = lambda q: sa.riemann_sample(q / t, left, right, gamma)  # noqa: E731
rho_e, v_e, P_e = exact(s)
errors = {"L1_density": sa.l1(rho, rho_e), "L1_velocity": sa.l1(v, v_e),
          "L1_pressure": sa.l1(P, P_e)}
fine = np.linspace(-0.5, 0.5, 2001)
rho_f, v_f, P_f = exact(fine)
for k, (key, values) in enumerate((("density", rho), ("velocity", v), ("pressure", P))):
    errors[f"L1_binned_{key}"] = sa.l1_binned(s, values, -0.5, 0.5, 100,
                                              lambda q, k=k: exact(q)[k])

fig, axes = plt.subplots(2, 2, figsize=(9, 7), sharex=True)
panels = ((rho, rho_f, r"$\rho$"), (v, v_f, r"$v_x$"), (P, P_f, r"$P$"),
          (u, P_f / ((gamma - 1) * rho_f), r"$u$"))
for ax, (sim, ex, label) in zip(axes.flat, panels):
    ax.plot(s, sim, ".", ms=2, color="C0", label="sphs", rasterized=True)
    ax.plot(fine, ex, "-", color="k", lw=1, label="exact")
    ax.set_ylabel(label)
for ax in axes[1]:
    ax.set_xlabel(r"$x - x_0$")
axes[0, 0].legend()
fig.suptitle(f"{name}: t = {t:.3f}, N = {len(s)}, "
             f"L1($\\rho$) = {errors['L1_density']:.4f}")
fig.tight_layout()
fig.savefig(args.output, dpi=100)
print(f"wrote {args.output}")
sa.finish(errors, {"L1_density": args.max_l1_density}, args.check)
