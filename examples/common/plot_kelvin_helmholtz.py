#!/usr/bin/python3
"""Kelvin-Helmholtz (kelvin_helmholtz_2d / kelvin_helmholtz_multimass_2d):
reads every snapshot in output/, plots the density map of the last one, the
seeded mode's amplitude M(t) (McNally et al. 2012 eqs. 10-13, volume weights
m/rho) and a mixing measure: the mass fraction of the initially inner-stripe
gas (1/4 <= y < 3/4 at t = 0, by ParticleIDs) found outside the stripe.
For smooth layers (L > 0) M(t) is overlaid with M_lin(t), the linear
initial-value problem of exactly this set-up (compressible Euler linearised
about the initial profiles, seeded v_y; see
examples/common/kelvin_helmholtz_linear.hpp), computed here independently
(Fourier pseudo-spectral, sphs_analysis.kh_linear_amplitude), and with the
eigenmode growth exp(sigma t) (Rayleigh's equation, for information).
Prints the worst |M/M_lin - 1| over the window (the --check metric of
the validation suite), the fitted slope of ln M there, sigma and the final mixing."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

# The problem folder that ran this script (runpy sets PROBLEM; see ../<problem>/plot.py).
name = globals().get("PROBLEM") or os.path.basename(os.path.dirname(os.path.abspath(__file__)))
parser = sa.standard_arguments(__doc__, f"{name}.png")
parser.add_argument("--fit", type=float, nargs=2, default=(0.3, 1.0), metavar=("T0", "T1"),
                    help="linear-phase window: M/M_lin compared, ln M fitted")
parser.add_argument("--max-linear-amplitude-error", "--max-growth-error", type=float, default=0.25,
                    dest="max_linear_amplitude_error",
                    help="--check threshold on max |M/M_lin - 1| in the window "
                    "(validation suite: 25%%)")
args = parser.parse_args()
plt = sa.setup_matplotlib()

files = sa.pick_snapshots(args.snapshot)
first = sa.read_snapshot(files[0])
rho1 = sa.parameter(first, "Scene:outer_density", 1.0)
rho2 = sa.parameter(first, "Scene:inner_density", 2.0 if "multimass" not in name else 8.0)
u1 = sa.parameter(first, "Scene:outer_velocity", 0.5)
u2 = sa.parameter(first, "Scene:inner_velocity", -0.5)
L = sa.parameter(first, "Scene:transition_length", 0.025 if "multimass" not in name else 0.0)
pressure = sa.parameter(first, "Scene:pressure", 2.5)
seed = sa.parameter(first, "Scene:seed_amplitude", 0.01)
gamma = sa.parameter(first, "EoS:gamma", 5 / 3)
y0 = first["Coordinates"][:, 1]
inner_ids = set(first["ParticleIDs"][(y0 >= 0.25) & (y0 < 0.75)].tolist())

times, amplitude, mixing = [], [], []
for f in files:
    s = sa.read_snapshot(f)
    x, y = s["Coordinates"][:, 0], s["Coordinates"][:, 1]
    w = s["Masses"] / s["Density"]
    times.append(s["time"])
    amplitude.append(sa.kh_mode_amplitude(x, y, s["Velocities"][:, 1], w))
    inner = np.isin(s["ParticleIDs"], list(inner_ids))
    outside = inner & ((y < 0.25) | (y >= 0.75))
    mixing.append(float(np.sum(s["Masses"][outside]) / max(np.sum(s["Masses"][inner]), 1e-300)))
times, amplitude = np.array(times), np.array(amplitude)
last = s

sigma = sa.kh_linear_growth_rate(rho1, rho2, u1, u2, max(L, 1e-4))
window = (times >= args.fit[0]) & (times <= args.fit[1]) & (amplitude > 0)
errors = {"sigma_linear_theory": sigma}
linear = None
if L >= 1e-3:  # the reference needs a resolved layer: L / dy >= 12.5 (M_lin within ~1e-3)
    cells = 512
    while cells * L < 12.5:
        cells *= 2
    # One integration for the snapshot times and a fine curve for the plot.
    curve_t = np.union1d(times, np.linspace(0, times.max(), 81))
    curve = sa.kh_linear_amplitude(curve_t, rho1, rho2, u1, u2, L, pressure, gamma, seed,
                                   cells=cells)
    linear = curve[np.searchsorted(curve_t, times)]
    ratio = amplitude / linear
    for t, a, b, r in zip(times, amplitude, linear, ratio):
        print(f"t: {t:.4f}  amplitude: {a:.6g}  linear: {b:.6g}  ratio: {r:.4f}")
if np.count_nonzero(window) >= 2:
    slope = np.polyfit(times[window], np.log(amplitude[window]), 1)[0]
    errors["sigma_measured"] = slope
    errors["growth_error"] = abs(slope / sigma - 1)
    if linear is not None:
        errors["sigma_linear_reference_fit"] = np.polyfit(times[window], np.log(linear[window]), 1)[0]
        errors["linear_amplitude_error"] = float(np.max(np.abs(ratio[window] - 1)))
errors["final_mixing_fraction"] = mixing[-1]
errors["final_amplitude"] = amplitude[-1]

fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
sc = axes[0].scatter(last["Coordinates"][:, 0], last["Coordinates"][:, 1], c=last["Density"], s=1,
                     cmap="viridis", rasterized=True)
fig.colorbar(sc, ax=axes[0], label=r"$\rho$")
axes[0].set_aspect("equal")
axes[0].set_title(f"t = {last['time']:.2f}")
axes[1].semilogy(times, amplitude, "o-", ms=3, label=sa.run_label(last))
if linear is not None:
    axes[1].semilogy(curve_t, curve, "k-", lw=1.2, label="linear initial-value problem")
    axes[1].axvspan(*args.fit, color="0.9", zorder=0)
if "sigma_measured" in errors:
    tt = np.linspace(0, times.max(), 100)
    # Through M_lin (else the measured M) at the end of the window: where the
    # eigenmode dominates the linear solution.
    reference = linear if linear is not None else amplitude
    end = np.flatnonzero(window)[-1]
    axes[1].semilogy(tt, reference[end] * np.exp(sigma * (tt - times[end])), "k--", lw=0.8,
                     label=fr"incompressible eigenmode, $\sigma$ = {sigma:.3f}")
axes[1].set_xlabel("t")
axes[1].set_ylabel("mode amplitude M")
axes[1].legend()
axes[2].plot(times, mixing, "o-", ms=3)
axes[2].set_xlabel("t")
axes[2].set_ylabel("inner-gas mass fraction outside the stripe")
fig.suptitle(f"{name}: N = {len(last['Density'])}")
fig.tight_layout()
fig.savefig(args.output, dpi=100)
print(f"wrote {args.output}")
thresholds = {"linear_amplitude_error": args.max_linear_amplitude_error} if linear is not None else {}
sa.finish(errors, thresholds, args.check)
if args.check and "multimass" in name and not mixing[-1] > mixing[0]:
    sys.exit("mixing measure did not grow")
