"""Zel'dovich pancake: density, velocity and temperature of the gas against the exact
solution before the caustic (docs/cosmology.md "Zel'dovich pancake").

    /usr/bin/python3 plot.py [SNAPSHOT ...] [--check-l1 0.05]

Without arguments: every output/zeldovich_*.hdf5 before the caustic; writes
zeldovich.png. Prints, per snapshot, L1 = mean |rho/rho_bar - rho_exact/rho_bar| (the
error in units of the mean density) and the same relative to mean |rho_exact/rho_bar - 1|;
--check-l1 X exits 1 if any L1 is above X.
"""
import argparse
import glob
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import halo_profiles as hp  # noqa: E402  (cgs constants, SWIFT's unit attributes to physical)
import sphs_analysis as sa  # noqa: E402


def lagrangian(x, growth, k, L):
    """q of x = q - growth sin(kq)/k (Newton; unique before the caustic, growth < 1)."""
    q = x.copy()
    for _ in range(60):
        q -= (q - growth * np.sin(k * q) / k - x) / (1.0 - growth * np.cos(k * q))
    return np.mod(q, L)


def analyse(path):
    params = sa.snapshot_parameters(path)

    def par(key, default):
        return float(params.get(key, default))

    z_c = par("Scene:caustic_redshift", 1.0)
    a_begin = par("Cosmology:a_begin", 0.00990099)
    T_i = par("Scene:initial_temperature", 100.0)
    X = par("Scene:hydrogen_mass_fraction", 0.76)
    gamma = par("EoS:gamma", 5.0 / 3.0)
    h = par("Cosmology:h", 1.0)
    with h5py.File(path, "r") as f:
        header = f["Header"].attrs
        units = hp.read_units(f)
        a = hp.scalar(header, "Scale-factor")
        L = hp.scalar(header, "BoxSize")
        gas = f["PartType0"]
        x = gas["Coordinates"][:, 0]
        v = gas["Velocities"][:, 0]
        rho = gas["Densities"][:]
        u = hp.physical(gas["InternalEnergies"], units, a, h)  # cm^2 s^-2, physical
        m = gas["Masses"][:]
    z = 1.0 / a - 1.0
    growth = (1.0 + z_c) / (1.0 + z)
    k = 2.0 * np.pi / L
    rho_bar = m.sum() / L**3
    q = lagrangian(x, growth, k, L)
    delta_exact = 1.0 / (1.0 - growth * np.cos(k * q)) - 1.0
    delta = rho / rho_bar - 1.0
    l1 = np.mean(np.abs(delta - delta_exact))
    l1_relative = l1 / np.mean(np.abs(delta_exact))
    H0 = 100.0 * h * hp.KM_S / hp.MPC * units["time"]  # internal units
    v_exact = -H0 * (1.0 + z_c) / np.sqrt(1.0 + z) * np.sin(k * q) / k
    T = hp.temperature(u, gamma, 4.0 / (1.0 + 3.0 * X))  # neutral, as scene.cpp
    T_exact = T_i * (((1.0 + z) * a_begin) ** 3 * (delta_exact + 1.0)) ** (2.0 / 3.0)
    return dict(path=path, z=z, growth=growth, x=x, delta=delta, delta_exact=delta_exact,
                v=v, v_exact=v_exact, T=T, T_exact=T_exact, l1=l1, l1_relative=l1_relative,
                l1_velocity=np.mean(np.abs(v - v_exact)) / np.mean(np.abs(v_exact)),
                l1_temperature=np.mean(np.abs(T / T_exact - 1.0)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("snapshots", nargs="*")
    parser.add_argument("--check-l1", type=float, default=None)
    parser.add_argument("--output", default="zeldovich.png")
    args = parser.parse_args()
    paths = args.snapshots or sorted(glob.glob("output/zeldovich_*.hdf5"))
    if not paths:
        sys.exit("plot.py: no snapshots (run sphs run params.yml first)")
    results = []
    for p in paths:
        try:
            r = analyse(p)
        except (OSError, KeyError, hp.HaloError) as e:
            sys.exit(f"plot.py: {p}: {e}")
        if r["growth"] >= 1.0:
            continue  # past the caustic: no exact solution
        results.append(r)
        print(f"{p}: z = {r['z']:.3f}  L1(rho/rho_bar) = {r['l1']:.4f} "
              f"({r['l1_relative']:.3f} of mean |delta|)  L1(v) = {r['l1_velocity']:.4f}  "
              f"mean |T/T_exact - 1| = {r['l1_temperature']:.4f}")
    if not results:
        sys.exit("plot.py: every snapshot is past the caustic")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for r in results:
        order = np.argsort(r["x"])
        lab = f"z = {r['z']:.2f}"
        axes[0].plot(r["x"], r["delta"] + 1, ".", ms=1.5, label=lab)
        axes[0].plot(r["x"][order], r["delta_exact"][order] + 1, "k-", lw=0.7)
        axes[1].plot(r["x"], r["v"], ".", ms=1.5)
        axes[1].plot(r["x"][order], r["v_exact"][order], "k-", lw=0.7)
        axes[2].semilogy(r["x"], r["T"], ".", ms=1.5)
        axes[2].semilogy(r["x"][order], r["T_exact"][order], "k-", lw=0.7)
    axes[0].set_ylabel(r"$\rho/\bar\rho$")
    axes[1].set_ylabel("peculiar $v_x$ [km/s]")
    axes[2].set_ylabel("T [K]")
    for ax in axes:
        ax.set_xlabel("x [Mpc]")
    axes[0].legend(markerscale=6)
    fig.suptitle("Zel'dovich pancake: sphs (points) and the exact solution (lines)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"wrote {args.output}")
    if args.check_l1 is not None and max(r["l1"] for r in results) > args.check_l1:
        sys.exit(f"plot.py: L1(rho/rho_bar) {max(r['l1'] for r in results):.4f} above {args.check_l1}")


if __name__ == "__main__":
    main()
