"""The gas of a cooling_halo snapshot (docs/cooling-halo.md): positions about the halo centre
(the NFWPotential's, the centre of the box), temperatures with the mean molecular weight of
primordial gas in collisional ionisation equilibrium (KWH96, examples/common/kwh96.py),
spherically averaged profiles and the cold clumps: friends-of-friends groups (Davis et al.
1985) of gas below 1e5 K with at least 32 particles, outside the central region where the
disc forms.

Units: kpc, M_sun, Gyr, K.
"""
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import halo_profiles as hp  # noqa: E402
import kwh96  # noqa: E402
import sphs_analysis as sa  # noqa: E402

KPC = hp.MPC / 1e3
GYR = 3.15576e16  # s (Julian years)
T_COLD = 1e5      # K: the cold phase
CLUMP_MIN = 32    # particles in a clump
CENTRAL = 0.1     # the central region, in R_200: its cold gas is the disc's


class Snapshot:
    """One snapshot's gas: x (kpc, about the centre), v (km/s), m (M_sun), u (cm^2 s^-2),
    rho (the SPH density, M_sun/kpc^3), T (K); t (Gyr); R_200 (kpc) of the run's
    NFWPotential."""

    def __init__(self, path):
        with h5py.File(path, "r") as f:
            units = hp.read_units(f)
            box = np.resize(np.ravel(f["Header"].attrs["BoxSize"]).astype(float), 3)
            g = f["PartType0"]
            velocity = units["length"] / units["time"]
            self.x = (np.array(g["Coordinates"]) - 0.5 * box) * units["length"] / KPC
            self.v = np.array(g["Velocities"]) * velocity / hp.KM_S
            self.m = np.array(g["Masses"]) * units["mass"] / hp.MSUN
            self.u = np.array(g["InternalEnergies"]) * velocity ** 2
            self.rho = np.array(g["Densities"]) * units["mass"] / hp.MSUN / \
                (units["length"] / KPC) ** 3
            self.t = float(np.ravel(f["Header"].attrs["Time"])[0]) * units["time"] / GYR
        params = sa.snapshot_parameters(path)
        self.X = float(params.get("Cooling:H_mass_fraction", 0.76))
        self.gamma = float(params.get("EoS:gamma", 5.0 / 3.0))
        self.T = kwh96.temperatures(self.u, self.X, self.gamma)
        self.r = np.linalg.norm(self.x, axis=1)
        # R_200 = (G M_200 / (100 H_0^2))^(1/3) (SWIFT's NFWPotential).
        for key in ("NFWPotential:M_200", "NFWPotential:h"):
            if key not in params:
                raise hp.HaloError(f"{path}: no {key} in /Parameters (not a cooling_halo run)")
        M200 = float(params["NFWPotential:M_200"]) * units["mass"]
        H0 = 100.0 * float(params["NFWPotential:h"]) * hp.KM_S / hp.MPC
        self.R200 = (hp.NEWTON_G * M200 / (100.0 * H0 * H0)) ** (1.0 / 3.0) / KPC


def profiles(s, edges):
    """Gas density (M_sun/kpc^3) and temperature in spherical shells, both mass-weighted means
    of the particles' values: the SPH density, a kernel average, rather than the shell's mass
    over its volume, whose counts jump by several per cent as the initial lattice's spherical
    layers cross the shell edges."""
    mass = np.histogram(s.r, edges, weights=s.m)[0]
    density = np.histogram(s.r, edges, weights=s.m * s.rho)[0]
    heat = np.histogram(s.r, edges, weights=s.m * s.T)[0]
    with np.errstate(invalid="ignore", divide="ignore"):
        return density / mass, heat / mass


def linking_length(s, b=0.2):
    """b times the mean separation of the gas inside R_200 (fixed by the initial halo, so the
    same for every snapshot and scheme of one particle number)."""
    inside = s.r < s.R200
    return b * (4.0 / 3.0 * np.pi * s.R200 ** 3 / max(inside.sum(), 1)) ** (1.0 / 3.0)


def cold_clumps(s, link):
    """(masses, centres) of the friends-of-friends groups of gas below T_COLD with at least
    CLUMP_MIN particles whose centre of mass lies outside CENTRAL R_200."""
    cold = s.T < T_COLD
    if cold.sum() < CLUMP_MIN:
        return np.zeros(0), np.zeros((0, 3))
    x, m = s.x[cold], s.m[cold]
    labels = hp.fof_labels(x, None, False, link=link)[0]
    count = np.bincount(labels)
    masses, centres = [], []
    for g in np.flatnonzero(count >= CLUMP_MIN):
        member = labels == g
        c = (m[member, None] * x[member]).sum(0) / m[member].sum()
        if np.linalg.norm(c) > CENTRAL * s.R200:
            masses.append(m[member].sum())
            centres.append(c)
    return np.array(masses), np.array(centres).reshape(-1, 3)


def central_cold_mass(s):
    """Cold gas inside CENTRAL R_200: the disc."""
    return s.m[(s.T < T_COLD) & (s.r < CENTRAL * s.R200)].sum()
