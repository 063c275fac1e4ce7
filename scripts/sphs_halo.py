#!/usr/bin/python3
"""Halo profiles of cosmological sphs snapshots (the Santa Barbara cluster comparison of
Frenk et al. 1999, ApJ 525, 554):

    /usr/bin/python3 scripts/sphs_halo.py SNAP [SNAP ...] [--labels A B ...]
        [--plot out.png] [--json out.json] [--centre shrinking|fof]

For each snapshot: the halo centre from the dark matter (shrinking spheres, Power et al.
2003, or the largest friends-of-friends group), R_200 and M_200 of all matter relative to
200 rho_crit(z) (rho_crit = 3 H(a)^2 / 8 pi G from the /Cosmology group), and profiles in
logarithmic shells of physical radius (default 0.01-10 Mpc, 25 shells, as SWIFT's Santa
Barbara script): gas and dark-matter density, mass-weighted temperature
T = (gamma-1) u mu m_H / k_B (fully ionised, mu = 4/(8-5(1-X))), the entropy
s = T/rho_gas^(2/3) (K, M_sun/Mpc^3; written as ln s) and K = k_B T/n_e^(2/3) (keV cm^2),
the gas fraction of each shell and inside it, and the radial velocities. Within R_200:
M_200, R_200, f_gas and f_gas/(Omega_b/Omega_m), the mass-weighted T, the particle counts,
and the gas's E_kin/E_th, the kinetic energy in the halo's centre-of-mass frame with the
physical velocity (peculiar + Hubble flow H a x).

Units: the datasets' SWIFT attributes (U_* exponents with /Units, a-scale exponent) give
physical cgs, then Mpc, M_sun, km/s, K. A dark-matter-only snapshot has no gas columns.
A file that is missing or no snapshot, without dark matter or without a halo: one line
on stderr, exit status 1.

As a module: sphs_halo.analyse_file(path) returns the dict the JSON holds for one file.
"""
import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import halo_profiles as hp  # noqa: E402
import numpy as np  # noqa: E402

HaloError = hp.HaloError

# (key, header, format) of the printed profile table; gas columns only with gas.
COLUMNS = [("r_mid", "r[Mpc]", "{:8.4f}"), ("count_dm", "N_dm", "{:7.0f}"),
           ("count_gas", "N_gas", "{:7.0f}"), ("density_dm", "rho_dm", "{:10.3e}"),
           ("density_gas", "rho_gas", "{:10.3e}"), ("T", "T[K]", "{:10.3e}"),
           ("ln_s", "ln s", "{:7.3f}"), ("K_keV_cm2", "K[keVcm2]", "{:10.3e}"),
           ("f_gas", "f_gas", "{:7.4f}"), ("f_gas_inside", "f(<r)", "{:7.4f}"),
           ("v_r_dm", "vr_dm", "{:8.1f}"), ("v_r_gas", "vr_gas", "{:8.1f}")]


def analyse_file(path, centre="shrinking", start="densest", r_min=0.01, r_max=10.0, bins=25,
                 X=None, b=0.2):
    """Everything about the halo of one snapshot, JSON-ready (NaN as None)."""
    snap = hp.read_snapshot(path)
    edges = np.logspace(math.log10(r_min), math.log10(r_max), bins + 1)
    result = hp.analyse(snap, centre, start, edges, X, b)
    result.update({"file": str(path), "scale_factor": snap.a, "redshift": snap.z,
                   "box_physical_Mpc": snap.box.tolist(), "cosmology": snap.cosmology,
                   "gamma": snap.gamma, "has_gas": snap.gas is not None,
                   "units": {"length": "Mpc (physical)", "mass": "M_sun", "velocity": "km/s",
                             "density": "M_sun/Mpc^3 (physical)", "temperature": "K",
                             "ln_s": "ln(K Mpc^2 M_sun^-2/3)", "K": "keV cm^2"}})
    return jsonable(result)


def jsonable(value):
    """Arrays to lists and NaN to None, recursively."""
    if isinstance(value, dict):
        return {k: jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return None if not math.isfinite(value) else float(value)
    if isinstance(value, np.integer):
        return int(value)
    return value


def number(value, fmt="{:.4g}"):
    return "-" if value is None else fmt.format(value)


def summary_lines(result, label):
    """The readable block of one snapshot: header, centre, the numbers within R_200."""
    g, c = result["global"], result["centre"]
    lines = [f"== {label}: {result['file']}  a = {result['scale_factor']:.4f}  "
             f"z = {result['redshift']:.4f}",
             f"centre: {c['description']}",
             "  at (" + ", ".join(f"{v:.4f}" for v in c["comoving_Mpc"]) + ") Mpc comoving",
             f"R_200 = {number(g['R_200'])} Mpc (physical)   M_200 = {number(g['M_200'])} M_sun"
             f"   rho_crit(z) = {number(g['rho_crit'])} M_sun/Mpc^3"
             f"   H = {number(g['H'])} km/s/Mpc",
             f"inside R_200: N_dm = {g['N_dm']}   M_dm = {number(g['M_dm'])} M_sun"]
    if result["has_gas"]:
        lines += [f"  N_gas = {g['N_gas']}   M_gas = {number(g['M_gas'])} M_sun   "
                  f"f_gas = {number(g['f_gas'])} = {number(g['f_gas_over_universal'])} "
                  "Omega_b/Omega_m",
                  f"  T (mass-weighted; X = {result['hydrogen_fraction']:g}, mu = "
                  f"{hp.mean_molecular_weight(result['hydrogen_fraction']):.4f}) = "
                  f"{number(g['T_mass_weighted'])} K   "
                  f"E_kin/E_th (gas) = {number(g['kinetic_over_thermal'])}"]
    return lines


def table_lines(result):
    """The profile table, one shell per line ('-' where a shell has no value)."""
    p = result["profiles"]
    cols = [col for col in COLUMNS if col[0] in p]
    width = [len(fmt.format(1.0)) for _, _, fmt in cols]
    lines = [" ".join(h.rjust(w) for (_, h, _), w in zip(cols, width))]
    for i in range(len(p["r_mid"])):
        lines.append(" ".join(("-" if p[k][i] is None else fmt.format(p[k][i])).rjust(w)
                              for (k, _, fmt), w in zip(cols, width)))
    return lines


def column(p, key, scale=1.0, log=False):
    """A profile column as floats (None: NaN; on a log axis also values <= 0)."""
    v = np.array([np.nan if v is None else v * scale for v in p[key]], dtype=float)
    return np.where(v > 0, v, np.nan) if log else v


def plot(results, labels, path):
    """Six panels, the snapshots overlaid, R_200 dotted: densities (gas, and dark matter
    x Omega_b/Omega_cdm, which lies on the gas where gas traces the dark matter), T,
    ln s, the gas fractions, the radial velocities, the mean enclosed density."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 3, figsize=(14, 8), sharex=True)
    ax = ax.ravel()
    for k, (res, label) in enumerate(zip(results, labels)):
        colour, p, c = f"C{k}", res["profiles"], res["cosmology"]
        r = np.array(p["r_mid"])
        scale = c["Omega_b"] / c["Omega_cdm"] if res["has_gas"] and c["Omega_b"] > 0 else 1.0
        dm_label = f"{label}: DM" + (r" $\times\Omega_b/\Omega_{cdm}$" if scale != 1 else "")
        ax[0].loglog(r, column(p, "density_dm", scale, True), "--", color=colour, label=dm_label)
        ax[4].semilogx(r, column(p, "v_r_dm"), "--", color=colour, label=f"{label}: DM")
        ax[5].loglog(r, column(p, "mean_density_inside", 1 / res["global"]["rho_crit"], True),
                     color=colour, label=label)
        if res["has_gas"]:
            ax[0].loglog(r, column(p, "density_gas", log=True), color=colour, label=f"{label}: gas")
            ax[1].loglog(r, column(p, "T", log=True), color=colour, label=label)
            ax[2].semilogx(r, column(p, "ln_s"), color=colour, label=label)
            ax[3].semilogx(r, column(p, "f_gas"), color=colour, label=f"{label}: shell")
            ax[3].semilogx(r, column(p, "f_gas_inside"), ":", color=colour,
                           label=f"{label}: inside r")
            ax[3].axhline(c["Omega_b"] / c["Omega_m"], color="grey", lw=0.8)
            ax[4].semilogx(r, column(p, "v_r_gas"), color=colour, label=f"{label}: gas")
        for a in ax:
            a.axvline(res["global"]["R_200"], color=colour, ls=":", lw=0.8)
    ax[5].axhline(200.0, color="grey", lw=0.8)
    ax[0].set_xlim(results[0]["profiles"]["r_inner"][0], results[0]["profiles"]["r_outer"][-1])
    names = [r"$\rho$ [M$_\odot$ Mpc$^{-3}$]", "T [K]",
             r"ln s = ln(T/$\rho_{gas}^{2/3}$) [K, M$_\odot$ Mpc$^{-3}$]",
             r"f$_{gas}$ (grey: $\Omega_b/\Omega_m$)", r"v$_r$ [km/s]",
             r"$\bar\rho(<r)/\rho_{crit}$ (grey: 200)"]
    for a, name in zip(ax, names):
        a.set_ylabel(name)
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=7)
        else:
            a.text(0.5, 0.5, "no gas", transform=a.transAxes, ha="center", color="grey")
    for a in ax[3:]:
        a.set_xlabel("r [Mpc, physical]  (dotted: R$_{200}$)")
    fig.suptitle("halo profiles, z = " + ", ".join(f"{res['redshift']:.3g}" for res in results))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def arguments(argv):
    p = argparse.ArgumentParser(prog="sphs_halo.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("snapshots", nargs="+", metavar="SNAP")
    p.add_argument("--labels", nargs="+", help="one label per snapshot (default: file names)")
    p.add_argument("--plot", metavar="PNG", help="write the profile panels here")
    p.add_argument("--json", metavar="FILE", help="write profiles and numbers here")
    p.add_argument("--centre", choices=["shrinking", "fof"], default="shrinking")
    p.add_argument("--start", choices=["densest", "box"], default="densest",
                   help="shrinking spheres: start from the densest cell or the whole box")
    p.add_argument("--fof-b", type=float, default=0.2, help="FoF linking length / mean separation")
    p.add_argument("--r-min", type=float, default=0.01, help="inner shell radius, Mpc (physical)")
    p.add_argument("--r-max", type=float, default=10.0, help="outer shell radius, Mpc (physical)")
    p.add_argument("--bins", type=int, default=25)
    p.add_argument("--hydrogen-fraction", type=float, default=None, metavar="X",
                   help="hydrogen mass fraction (default: /HydroScheme's, else 0.76)")
    args = p.parse_args(argv)
    if args.labels and len(args.labels) != len(args.snapshots):
        p.error(f"{len(args.labels)} labels for {len(args.snapshots)} snapshots")
    if not 0 < args.r_min < args.r_max or args.bins < 1:
        p.error("need 0 < --r-min < --r-max and --bins >= 1")
    return args


def main(argv=None):
    args = arguments(sys.argv[1:] if argv is None else argv)
    labels = args.labels or [Path(s).stem for s in args.snapshots]
    results = []
    for path, label in zip(args.snapshots, labels):
        try:
            res = analyse_file(path, args.centre, args.start, args.r_min, args.r_max, args.bins,
                               args.hydrogen_fraction, args.fof_b)
        except HaloError as e:
            return fail(f"{path}: {e}")
        except (OSError, KeyError, ValueError) as e:  # a damaged file: still one line
            return fail(f"{path}: cannot read ({type(e).__name__}: {e})")
        res["label"] = label
        results.append(res)
        print("\n".join(summary_lines(res, label) + table_lines(res)) + "\n")
    try:
        if args.json:
            Path(args.json).write_text(json.dumps({"snapshots": results}, indent=1) + "\n")
        if args.plot:
            plot(results, labels, args.plot)
    except ImportError as e:
        return fail(f"--plot: matplotlib is not available ({e})")
    except OSError as e:
        return fail(f"cannot write {e.filename or args.plot}: {e.strerror or e}")
    return 0


def fail(message):
    print(f"sphs_halo.py: error: {message}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
