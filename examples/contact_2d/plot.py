#!/usr/bin/python3
"""Square contact in pressure equilibrium (contact_2d; Saitoh & Makino 2013's
square test at a 1:1000 density ratio): reads every snapshot in output/,
plots the last one's particles coloured by log10(rho), P/P0 against the
signed distance from the square's edge (negative inside), and the
volume-weighted mean and 99th percentile of |P/P0 - 1| against time.
The exact solution is static with P = P0 everywhere. Prints the two pressure
errors of the last snapshot and the largest Mach number."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

parser = sa.standard_arguments(__doc__, "contact_2d.png")
parser.add_argument("--max-mean-pressure-error", type=float, default=0.05,
                    help="--check threshold on the volume-weighted mean |P/P0 - 1|")
parser.add_argument("--max-p99-pressure-error", type=float, default=0.1,
                    help="--check threshold on the 99th percentile of |P/P0 - 1|")
args = parser.parse_args()
plt = sa.setup_matplotlib()


def pressure_errors(s):
    P0 = sa.parameter(s, "Scene:pressure", 1.0)
    error = np.abs(s["Pressure"] / P0 - 1)
    volume = s["Masses"] / s["Density"]
    return float(np.sum(volume * error) / np.sum(volume)), float(np.percentile(error, 99))


files = sa.pick_snapshots(args.snapshot)
times, means, p99s = [], [], []
for f in files:
    s = sa.read_snapshot(f)
    mean, p99 = pressure_errors(s)
    times.append(s["time"])
    means.append(mean)
    p99s.append(p99)
last = s
P0 = sa.parameter(last, "Scene:pressure", 1.0)
gamma = sa.parameter(last, "EoS:gamma", 5 / 3)
S = sa.parameter(last, "Scene:square_size", 0.5)
x, y = last["Coordinates"][:, 0], last["Coordinates"][:, 1]
edge = np.maximum(np.abs(x - 0.5), np.abs(y - 0.5)) - 0.5 * S  # Chebyshev distance to the edge
speed = np.linalg.norm(last["Velocities"], axis=1)
mach = speed / np.sqrt(gamma * last["Pressure"] / last["Density"])

fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
sc = axes[0].scatter(x, y, c=np.log10(last["Density"]), s=1, cmap="viridis", rasterized=True)
fig.colorbar(sc, ax=axes[0], label=r"$\log_{10}\rho$")
axes[0].set_aspect("equal")
axes[0].set_title(f"t = {last['time']:.2f}")
axes[1].semilogy(edge, last["Pressure"] / P0, ".", ms=2, alpha=0.5, rasterized=True)
axes[1].axhline(1.0, color="k", lw=1)
axes[1].set_xlabel("distance from the square's edge (< 0 inside)")
axes[1].set_ylabel(r"$P/P_0$")
axes[2].semilogy(times, means, "o-", ms=3, label="volume-weighted mean")
axes[2].semilogy(times, p99s, "s-", ms=3, label="99th percentile")
axes[2].axhline(args.max_mean_pressure_error, color="C0", ls="--", lw=1)
axes[2].axhline(args.max_p99_pressure_error, color="C1", ls="--", lw=1)
axes[2].set_xlabel("t")
axes[2].set_ylabel(r"$|P/P_0 - 1|$")
axes[2].legend()
contrast = sa.parameter(last, "Scene:density_contrast", 1000.0)
fig.suptitle(f"contact_2d: 1:{contrast:g}, {sa.parameter(last, 'SPH:scheme', 'sphs')}, "
             f"N = {len(x)}")
fig.tight_layout()
fig.savefig(args.output, dpi=100)
print(f"wrote {args.output}")
errors = {"mean_pressure_error": means[-1], "p99_pressure_error": p99s[-1],
          "max_mach": float(np.max(mach))}
sa.finish(errors, {"mean_pressure_error": args.max_mean_pressure_error,
                   "p99_pressure_error": args.max_p99_pressure_error}, args.check)
