#!/usr/bin/python3
"""Cooling halo (cooling_halo): for each run given (output folders; default ./output),
against time: the number and the total mass of the cold clumps (friends-of-friends groups of
gas below 1e5 K with at least 32 particles, centred outside 0.1 R_200) and the cold gas
mass inside 0.1 R_200 (the disc); the gas density and temperature profiles at the first and
last snapshots; and, in a second figure (--maps), projected gas density and mass-weighted
temperature edge-on at the first, middle and last snapshots. Prints one line per snapshot:
time, clumps, their mass, the disc's cold mass, and the largest change of the density and
temperature profiles from the first snapshot between --radii R0 R1 (in R_200).

--check-equilibrium TOL exits 1 if a profile changes by more than TOL in any shell between
R0 and R1 in any snapshot (the halo without cooling must stay as it started);
--time-end T requires every run to reach T Gyr."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import halo_gas as hg  # noqa: E402  (puts examples/common and scripts on the path)
import sphs_analysis as sa  # noqa: E402

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
p.add_argument("runs", nargs="*", default=["output"], help="output folders of the runs")
p.add_argument("--labels", nargs="*", help="legend of each run (default: scheme / kernel)")
p.add_argument("--output", default="cooling_halo.png")
p.add_argument("--maps", default="cooling_halo_maps.png", help="PNG of the maps ('' for none)")
p.add_argument("--radii", type=float, nargs=2, default=(0.05, 0.5),
               help="shells compared with the first snapshot, in R_200 (default 0.05 0.5)")
p.add_argument("--shells", type=int, default=8, help="log-spaced shells between the radii")
p.add_argument("--check-equilibrium", type=float, default=None, metavar="TOL")
p.add_argument("--time-end", type=float, default=None, metavar="GYR")
args = p.parse_args()
plt = sa.setup_matplotlib()

failures = []
series = []
for k, folder in enumerate(args.runs):
    files = sa.all_snapshots(folder)
    first = hg.Snapshot(files[0])
    label = args.labels[k] if args.labels and k < len(args.labels) else \
        sa.run_label(sa.read_snapshot(files[0]))
    link = hg.linking_length(first)
    edges = first.R200 * np.geomspace(args.radii[0], args.radii[1], args.shells + 1)
    rho0, T0 = hg.profiles(first, edges)
    rows, snaps = [], []
    print(f"{label} ({folder}): R_200 = {first.R200:.4g} kpc, {len(first.m)} gas particles, "
          f"linking length {link:.3g} kpc")
    print("   t/Gyr  clumps  M_clumps/Msun  M_disc,cold/Msun  max|drho/rho|  max|dT/T|")
    for path in files:
        s = hg.Snapshot(path)
        masses, _ = hg.cold_clumps(s, link)
        rho, T = hg.profiles(s, edges)
        d_rho, d_T = np.nanmax(np.abs(rho / rho0 - 1)), np.nanmax(np.abs(T / T0 - 1))
        rows.append((s.t, len(masses), masses.sum(), hg.central_cold_mass(s), d_rho, d_T))
        print("  %6.3f  %6d  %13.4g  %16.4g  %13.4f  %9.4f" % rows[-1])
        snaps.append(s)
    rows = np.array(rows)
    if args.check_equilibrium is not None:
        worst = rows[:, 4:].max(0)
        if not (worst.max() <= args.check_equilibrium):
            failures.append(f"{label}: profiles changed by {worst[0]:.4f} (density) and "
                            f"{worst[1]:.4f} (temperature), more than {args.check_equilibrium}")
    if args.time_end is not None and not (rows[-1, 0] >= args.time_end * (1 - 1e-6)):
        failures.append(f"{label}: the run ends at {rows[-1, 0]:.4g} Gyr, before {args.time_end}")
    series.append((label, rows, snaps))

fig, ax = plt.subplots(2, 3, figsize=(15, 8.5))
for label, rows, snaps in series:
    t = rows[:, 0]
    ax[0, 0].plot(t, rows[:, 1], "o-", label=label)
    ax[0, 1].plot(t, rows[:, 2], "o-", label=label)
    ax[0, 2].plot(t, rows[:, 3], "o-", label=label)
    for s, style in ((snaps[0], ":"), (snaps[-1], "-")):
        edges = s.R200 * np.geomspace(0.01, 1.0, 25)
        centres = np.sqrt(edges[1:] * edges[:-1])
        rho, T = hg.profiles(s, edges)
        ax[1, 0].loglog(centres, rho, style, label=f"{label}, {s.t:.2f} Gyr")
        ax[1, 1].loglog(centres, T, style, label=f"{label}, {s.t:.2f} Gyr")
    cold = snaps[-1].T < hg.T_COLD
    ax[1, 2].scatter(snaps[-1].r[~cold], snaps[-1].T[~cold], s=1, alpha=0.3)
    ax[1, 2].scatter(snaps[-1].r[cold], snaps[-1].T[cold], s=2, label=f"{label}: T < 1e5 K")
for a, title in zip(ax[0], ("cold clumps (FoF, >= 32 particles, r > 0.1 R_200)",
                            "mass in cold clumps [M_sun]", "cold gas inside 0.1 R_200 [M_sun]")):
    a.set_title(title, fontsize=10)
    a.set_xlabel("t [Gyr]")
    a.legend(fontsize=8)
ax[1, 0].set_ylabel("gas density [M_sun / kpc^3]")
ax[1, 1].set_ylabel("mass-weighted T [K]")
ax[1, 2].set_xscale("log")
ax[1, 2].set_yscale("log")
ax[1, 2].set_ylabel("T [K] (last snapshot)")
for a in ax[1]:
    a.set_xlabel("r [kpc]")
    a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(args.output, dpi=110)
print(f"wrote {args.output}")

if args.maps:
    picks = lambda snaps: [snaps[0], snaps[len(snaps) // 2], snaps[-1]]  # noqa: E731
    fig, ax = plt.subplots(2 * len(series), 3, figsize=(12, 8 * len(series)), squeeze=False)
    for k, (label, rows, snaps) in enumerate(series):
        for j, s in enumerate(picks(snaps)):
            # 0.6 R_200 (123 kpc) across at 2 kpc per pixel, about the gas's mean separation there.
            half = 0.3 * s.R200
            bins = np.linspace(-half, half, 62)
            sigma = np.histogram2d(s.x[:, 0], s.x[:, 2], (bins, bins), weights=s.m)[0]
            heat = np.histogram2d(s.x[:, 0], s.x[:, 2], (bins, bins), weights=s.m * s.T)[0]
            with np.errstate(invalid="ignore", divide="ignore"):
                images = (np.log10(sigma.T / np.diff(bins)[0] ** 2), np.log10(heat.T / sigma.T))
            for row, (image, name) in enumerate(zip(images, ("log Sigma [M_sun/kpc^2]",
                                                             "log T [K]"))):
                a = ax[2 * k + row, j]
                im = a.imshow(image, origin="lower", extent=(-half, half, -half, half),
                              cmap="viridis" if row == 0 else "inferno")
                a.set_title(f"{label}, {s.t:.2f} Gyr: {name}", fontsize=9)
                a.set_xlabel("x [kpc]")
                a.set_ylabel("z [kpc]")
                fig.colorbar(im, ax=a, shrink=0.8)
    fig.tight_layout()
    fig.savefig(args.maps, dpi=90)
    print(f"wrote {args.maps}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
