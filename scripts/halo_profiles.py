"""The computations of scripts/sphs_halo.py: an sphs snapshot in physical units, the
halo centre, R_200 and M_200, and spherically averaged profiles.

Working units (physical, not comoving): Mpc, M_sun, km/s; specific energies in
cm^2 s^-2, temperatures in K. Lengths carry no h (SWIFT's and sphs's convention,
docs/cosmology.md "Background").

Also the Python home of the cgs constants and of the stored-to-physical conversion
(read_units, physical) for the other scripts, examples and tests that need them.
"""
from dataclasses import dataclass

import h5py
import numpy as np

# cgs constants as engine/units/physical_constants_cgs.hpp (CODATA 2018, IAU 2015).
NEWTON_G = 6.67430e-8
BOLTZMANN_K = 1.380649e-16
HYDROGEN_MASS = 1.00782503223 * 1.66053906660e-24
GM_SUN = 1.3271244e26  # nominal solar mass parameter, cm^3 s^-2 (IAU 2015 B3)
MSUN = GM_SUN / NEWTON_G
MPC = 648000.0 / np.pi * 1.495978707e13 * 1e6
KM_S = 1e5
KEV = 1.602176634e-9
G_MPC = NEWTON_G * MSUN / (MPC * KM_S**2)  # G in Mpc (km/s)^2 / M_sun
SHRINK = 0.025  # Power et al. (2003, MNRAS 338, 14): 2.5% per step
N_INNER = 100  # particles in the last shrinking sphere, and the fewest R_200 may hold


class HaloError(Exception):
    """A snapshot that cannot be analysed; the message is one line."""


@dataclass
class Species:
    """One particle type in physical units: x in [0, box) Mpc, peculiar v km/s,
    m M_sun, u cm^2 s^-2 (gas only)."""
    x: np.ndarray
    v: np.ndarray
    m: np.ndarray
    u: np.ndarray = None


@dataclass
class Snapshot:
    path: str
    a: float
    box: np.ndarray  # physical Mpc, a BoxSize
    periodic: bool
    cosmology: dict  # h, Omega_m, Omega_b, Omega_cdm, Omega_lambda, Omega_r, w_0, w_a
    gamma: float
    hydrogen_fraction: float  # /HydroScheme's, or None
    dm: Species
    gas: Species  # None in a dark-matter-only run

    @property
    def z(self):
        return 1.0 / self.a - 1.0


def scalar(attrs, key, default=None):
    """A 1-element array or scalar attribute as float (SWIFT writes both forms)."""
    if key not in attrs:
        if default is None:
            raise HaloError(f"no attribute {key}")
        return default
    return float(np.ravel(attrs[key])[0])


def cgs_factor(dataset, units):
    """The cgs value of one stored unit without the factors of a and h: the /Units base
    factors to the dataset's U_* exponents (SWIFT's unit attributes)."""
    names = (("U_M", "mass"), ("U_L", "length"), ("U_t", "time"), ("U_I", "current"),
             ("U_T", "temperature"))
    factor = 1.0
    for symbol, base in names:
        key = f"{symbol} exponent"
        if key not in dataset.attrs:
            raise HaloError(f"{dataset.name} has no '{key}' attribute (not an sphs/SWIFT snapshot)")
        factor *= units[base] ** scalar(dataset.attrs, key)
    return factor


def physical(dataset, units, a, h):
    """Stored values in physical cgs: stored x cgs factor x a^(a-scale exponent)
    x h^(h-scale exponent) (SWIFT's convention; positions and densities are comoving,
    a^1 and a^-3; velocities peculiar, a^0)."""
    factor = cgs_factor(dataset, units)
    factor *= a ** scalar(dataset.attrs, "a-scale exponent", 0.0)
    factor *= h ** scalar(dataset.attrs, "h-scale exponent", 0.0)
    return np.asarray(dataset[...], dtype=float) * factor


def read_units(f):
    if "Units" not in f:
        raise HaloError("no /Units group (not an sphs/SWIFT snapshot)")
    u = f["Units"].attrs
    return {"mass": scalar(u, "Unit mass in cgs (U_M)"),
            "length": scalar(u, "Unit length in cgs (U_L)"),
            "time": scalar(u, "Unit time in cgs (U_t)"),
            "current": scalar(u, "Unit current in cgs (U_I)", 1.0),
            "temperature": scalar(u, "Unit temperature in cgs (U_T)", 1.0)}


def read_cosmology(f):
    """The background of /Cosmology (sphs's engine/runner/comoving_outputs.cpp)."""
    if "Cosmology" not in f or not scalar(f["Cosmology"].attrs, "Cosmological run", 0.0):
        raise HaloError("no /Cosmology group (not a comoving run)")
    c = f["Cosmology"].attrs
    defaults = {"Omega_cdm": 0.0, "Omega_b": 0.0, "Omega_lambda": 0.0, "Omega_r": 0.0,
                "w_0": -1.0, "w_a": 0.0}
    out = {key: scalar(c, key, value) for key, value in defaults.items()}
    out["h"] = scalar(c, "h")
    out["Omega_m"] = scalar(c, "Omega_m", out["Omega_cdm"] + out["Omega_b"])
    return out


def read_species(group, units, a, h, box, mass_table, need_u):
    """Coordinates, Velocities, Masses (or the Header's MassTable) and, for gas,
    InternalEnergies of one PartType group, physical, positions wrapped into the box."""
    for name in ("Coordinates", "Velocities") + (("InternalEnergies",) if need_u else ()):
        if name not in group:
            raise HaloError(f"{group.name} has no {name}")
    x = physical(group["Coordinates"], units, a, h) / MPC
    v = physical(group["Velocities"], units, a, h) / KM_S
    if "Masses" in group:
        m = physical(group["Masses"], units, a, h) / MSUN
    else:
        m = np.full(len(x), mass_table * units["mass"] / MSUN)
    u = physical(group["InternalEnergies"], units, a, h) if need_u else None
    return Species(wrap(x, box), v, m, u)


def read_snapshot(path):
    """The snapshot at `path` in physical units (Snapshot); HaloError if it is none."""
    try:
        f = h5py.File(path, "r")
    except FileNotFoundError:
        raise HaloError("no such file")
    except OSError:
        raise HaloError("not an HDF5 file")
    with f:
        if "Header" not in f or "BoxSize" not in f["Header"].attrs:
            raise HaloError("no /Header with BoxSize (not an sphs/SWIFT snapshot)")
        hd = f["Header"].attrs
        units = read_units(f)
        cosmo = read_cosmology(f)
        a = scalar(hd, "Scale-factor")
        box = np.resize(np.ravel(hd["BoxSize"]).astype(float), 3) * units["length"] * a / MPC
        periodic = bool(scalar(f["RuntimePars"].attrs, "PeriodicBoundariesOn", 1.0)
                        if "RuntimePars" in f else True)
        table = np.resize(np.ravel(hd.get("MassTable", np.zeros(6))), 6)
        hydro = f["HydroScheme"].attrs if "HydroScheme" in f else {}
        if "PartType1" not in f or "Coordinates" not in f["PartType1"] or \
                f["PartType1/Coordinates"].shape[0] == 0:
            raise HaloError("no dark matter (/PartType1)")
        dm = read_species(f["PartType1"], units, a, cosmo["h"], box, table[1], False)
        gas = None
        if "PartType0" in f and "Coordinates" in f["PartType0"] and \
                f["PartType0/Coordinates"].shape[0] > 0:
            gas = read_species(f["PartType0"], units, a, cosmo["h"], box, table[0], True)
        return Snapshot(str(path), a, box, periodic, cosmo,
                        scalar(hydro, "Adiabatic index", 5.0 / 3.0),
                        scalar(hydro, "Hydrogen mass fraction", 0.0) or None,
                        dm, gas)


# ------------------------------------------------------------------ background
def hubble(a, c):
    """H(a) in km/s/Mpc: H0 = 100 h, E(a)^2 = Omega_r a^-4 + Omega_m a^-3 + Omega_k a^-2
    + Omega_lambda exp(3 w~(a)), CPL dark energy, Omega_k from closure
    (docs/cosmology.md "Background"); Einstein-de Sitter when Omega_m = 1."""
    omega_k = 1.0 - c["Omega_m"] - c["Omega_r"] - c["Omega_lambda"]
    w_tilde = -(1.0 + c["w_0"] + c["w_a"]) * np.log(a) - c["w_a"] * (1.0 - a)
    e2 = (c["Omega_r"] * a**-4 + c["Omega_m"] * a**-3 + omega_k * a**-2
          + c["Omega_lambda"] * np.exp(3.0 * w_tilde))
    return 100.0 * c["h"] * np.sqrt(e2)


def critical_density(a, c):
    """rho_crit(a) = 3 H(a)^2 / (8 pi G) in M_sun/Mpc^3 (physical)."""
    return 3.0 * hubble(a, c) ** 2 / (8.0 * np.pi * G_MPC)


def mean_molecular_weight(X):
    """mu of fully ionised hydrogen and helium of hydrogen mass fraction X:
    1/mu = 2X + 3(1-X)/4, i.e. 4/(8 - 5(1-X)) (0.588 for X = 0.76)."""
    return 4.0 / (8.0 - 5.0 * (1.0 - X))


def temperature(u, gamma, mu):
    """T = (gamma - 1) u mu m_H / k_B in K, u in cm^2 s^-2, mu the mean molecular weight."""
    return (gamma - 1.0) * u * mu * HYDROGEN_MASS / BOLTZMANN_K


def electron_density(rho, X):
    """n_e in cm^-3 of fully ionised gas of density rho (M_sun/Mpc^3): (1+X)/2 rho/m_H."""
    return 0.5 * (1.0 + X) * rho * MSUN / MPC**3 / HYDROGEN_MASS


# ------------------------------------------------------------------ geometry
def wrap(x, box):
    """Positions into [0, box)."""
    x = x - box * np.floor(x / box)
    return np.where(x >= box, 0.0, x)


def offsets(x, centre, box, periodic):
    """x - centre, the nearest periodic image."""
    d = x - centre
    return d - box * np.round(d / box) if periodic else d


def circular_mean(x, m, box):
    """Mass-weighted mean position in a periodic box, each axis as an angle
    (Bai & Breen 2008, J. Graphics Tools 13, 53)."""
    theta = 2.0 * np.pi * x / box
    s, c = (m[:, None] * np.sin(theta)).sum(0), (m[:, None] * np.cos(theta)).sum(0)
    return wrap(box * np.arctan2(s, c) / (2.0 * np.pi), box)


def densest_cell(x, m, box):
    """(centre, half-width) of the densest cubic region: the mass on a grid of ~2
    particles per cell per axis summed over 3x3x3 cells (periodic), the best cell's centre
    and two cell widths."""
    n = int(np.clip(round(len(x) ** (1.0 / 3.0) / 2.0), 4, 32))
    idx = np.minimum((x / box * n).astype(int), n - 1)
    grid = np.zeros((n, n, n))
    np.add.at(grid, (idx[:, 0], idx[:, 1], idx[:, 2]), m)
    shifts = [(i - 1, j - 1, k - 1) for i, j, k in np.ndindex(3, 3, 3)]
    smooth = sum(np.roll(grid, s, axis=(0, 1, 2)) for s in shifts)
    best = np.array(np.unravel_index(np.argmax(smooth), smooth.shape))
    return (best + 0.5) * box / n, 2.0 * box.max() / n


# ------------------------------------------------------------------ centres
def shrinking_sphere(x, m, box, periodic, start="densest", n_min=N_INNER):
    """The halo centre by shrinking spheres (Power et al. 2003): the centre of
    mass of the particles inside a sphere becomes the next centre, the radius shrinks by
    2.5%, and the next sphere takes its particles from the last one, until fewer than
    n_min remain. Start: the whole box (its circular mean, radius half the diagonal) or
    the densest cell (densest_cell). Returns (centre, description)."""
    if start == "box":
        centre, radius = circular_mean(x, m, box), 0.5 * np.sqrt((box**2).sum())
    else:
        centre, radius = densest_cell(x, m, box)
    sel, steps = np.arange(len(x)), 0
    while True:
        d = offsets(x[sel], centre, box, periodic)
        inside = (d**2).sum(1) < radius**2
        if inside.sum() < n_min:
            break
        w = m[sel][inside]
        centre = wrap(centre + (w[:, None] * d[inside]).sum(0) / w.sum(), box)
        sel, radius, steps = sel[inside], radius * (1.0 - SHRINK), steps + 1
    if steps == 0:
        raise HaloError(f"halo not found (fewer than {n_min} dark-matter particles "
                        "in the starting sphere)")
    what = "the whole box" if start == "box" else "the densest cell"
    return centre, (f"shrinking spheres (Power et al. 2003) on dark matter from {what}, "
                    f"{steps} steps of 2.5%, {len(sel)} particles in the last sphere")


def fof_labels(x, box, periodic, b=0.2, link=None):
    """Friends-of-friends groups (Davis et al. 1985) of linking length b times the mean
    separation in the box, or `link` when given: (labels, linking length)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    if link is None:
        link = b * (np.prod(box) / len(x)) ** (1.0 / 3.0)
    tree = cKDTree(x, boxsize=box if periodic else None)
    pairs = tree.query_pairs(link, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(x),) * 2)
    return connected_components(graph, directed=False)[1], link


def fof_centre(x, m, box, periodic, b=0.2):
    """The centre of mass of the most massive FoF group of the dark matter (positions
    relative to one member, nearest image). Returns (centre, description)."""
    labels, link = fof_labels(x, box, periodic, b)
    group = labels == np.argmax(np.bincount(labels, weights=m))
    if group.sum() < N_INNER:
        raise HaloError(f"halo not found (the largest FoF group has {group.sum()} particles)")
    d = offsets(x[group], x[group][0], box, periodic)
    centre = wrap(x[group][0] + (m[group][:, None] * d).sum(0) / m[group].sum(), box)
    return centre, (f"centre of mass of the largest friends-of-friends group of dark matter "
                    f"(b = {b:g}, linking length {link:.4g} Mpc, {group.sum()} particles)")


# ------------------------------------------------------------------ R_200
def spherical_overdensity(r, m, rho_crit, delta=200.0, n_min=N_INNER):
    """(R_delta, M_delta): the first radius going outward where the mean enclosed
    density falls to delta rho_crit. Between the k-th and (k+1)-th particle the enclosed
    mass M_k is constant, so the crossing is at R = (3 M_k / (4 pi delta rho_crit))^(1/3)
    when that is below r_(k+1). The innermost n_min particles are not searched."""
    order = np.argsort(r)
    r, mass = r[order], np.cumsum(m[order])
    r_star = np.cbrt(3.0 * mass / (4.0 * np.pi * delta * rho_crit))
    if len(r) <= n_min or r_star[n_min - 1] < r[n_min - 1]:
        raise HaloError(f"halo not found (mean density below {delta:g} rho_crit "
                        f"within the {n_min} innermost particles)")
    crossed = np.nonzero(r_star[n_min - 1:-1] < r[n_min:])[0]
    if len(crossed) == 0:
        raise HaloError(f"halo not found (no radius where the mean density is {delta:g} rho_crit)")
    k = n_min - 1 + crossed[0]
    return r_star[k], mass[k]


# ------------------------------------------------------------------ profiles
def shell_sums(r, weights, edges):
    """Sums of each weight array over the shells [edges_i, edges_i+1)."""
    return [np.histogram(r, bins=edges, weights=w)[0] for w in weights]


def radial_velocity(d, w):
    """(w . d)/|d| (km/s): d the offset from the centre, w the velocity there."""
    r = np.sqrt((d**2).sum(1))
    return (w * d).sum(1) / np.where(r > 0, r, 1.0)


def ratio(num, den):
    """num/den, NaN where den = 0."""
    num, den = np.asarray(num, float), np.asarray(den, float)
    return np.divide(num, den, out=np.full(np.shape(num), np.nan), where=den != 0)


def species_profile(d, w, m, edges):
    """Shell masses, counts, densities and mass-weighted radial velocity of one species
    (d offsets from the centre, w velocities relative to it), and the mass inside each
    outer radius."""
    r = np.sqrt((d**2).sum(1))
    mass, count, mv = shell_sums(r, [m, np.ones_like(m), m * radial_velocity(d, w)], edges)
    inside = np.cumsum(mass) + m[r < edges[0]].sum()
    return {"mass": mass, "count": count, "density": mass / shell_volumes(edges),
            "v_r": ratio(mv, mass), "mass_inside": inside}


def shell_volumes(edges):
    return 4.0 * np.pi / 3.0 * np.diff(edges**3)


def gas_columns(p, mass_T, dm, X):
    """The gas's own columns from its shell sums p and sum(m T): mass-weighted T, entropy
    s = T / rho_gas^(2/3) (K, M_sun/Mpc^3; Frenk et al. 1999 plot ln s), K = k_B T /
    n_e^(2/3) in keV cm^2, and the gas fraction of each shell and inside its outer radius."""
    T = ratio(mass_T, p["mass"])
    return {"T": T, "ln_s": np.log(T / p["density"] ** (2.0 / 3.0)),
            "K_keV_cm2": BOLTZMANN_K * T / KEV / electron_density(p["density"], X) ** (2 / 3),
            "f_gas": ratio(p["mass"], p["mass"] + dm["mass"]),
            "f_gas_inside": ratio(p["mass_inside"], p["mass_inside"] + dm["mass_inside"])}


def relative(snap, species, centre, v_centre):
    """(d, w): offsets from the centre (physical Mpc, nearest image) and physical
    velocities relative to v_centre: peculiar + Hubble flow H(a) d (km/s)."""
    d = offsets(species.x, centre, snap.box, snap.periodic)
    return d, species.v + hubble(snap.a, snap.cosmology) * d - v_centre


def profiles(snap, centre, v_centre, edges, X):
    """Spherically averaged profiles in the shells `edges` (physical Mpc) about `centre`:
    a dict of arrays, suffix _dm or _gas per species, NaN in shells that are empty or reach
    beyond half the periodic box (no longer spheres)."""
    out = {"r_inner": edges[:-1], "r_outer": edges[1:], "r_mid": np.sqrt(edges[:-1] * edges[1:])}
    dm = species_profile(*relative(snap, snap.dm, centre, v_centre), snap.dm.m, edges)
    out.update({f"{k}_dm": v for k, v in dm.items()})
    total = dm["mass_inside"]
    if snap.gas is not None:
        d, w = relative(snap, snap.gas, centre, v_centre)
        gas = species_profile(d, w, snap.gas.m, edges)
        out.update({f"{k}_gas": v for k, v in gas.items()})
        T = temperature(snap.gas.u, snap.gamma, mean_molecular_weight(X))
        (mass_T,) = shell_sums(np.sqrt((d**2).sum(1)), [snap.gas.m * T], edges)
        out.update(gas_columns(gas, mass_T, dm, X))
        total = total + gas["mass_inside"]
    out["mean_density_inside"] = total / (4.0 * np.pi / 3.0 * edges[1:] ** 3)
    if snap.periodic:
        beyond = edges[1:] > 0.5 * snap.box.min()
        for key in out:
            if not key.startswith("r_") and not key.startswith("count"):
                out[key] = np.where(beyond, np.nan, out[key])
    return out


# ------------------------------------------------------------------ inside R_200
def within(snap, species, centre, v_centre, radius):
    """(m, w, mask) of the particles of a species within `radius`: masses and velocities
    relative to v_centre (peculiar + Hubble flow)."""
    d, w = relative(snap, species, centre, v_centre)
    mask = (d**2).sum(1) < radius**2
    return species.m[mask], w[mask], mask


def halo_velocity(snap, centre, radius):
    """The centre-of-mass velocity (peculiar + Hubble flow, km/s) of all matter within
    `radius` of `centre`."""
    momentum, mass = np.zeros(3), 0.0
    for s in (snap.dm, snap.gas):
        if s is not None:
            m, w, _ = within(snap, s, centre, np.zeros(3), radius)
            momentum += (m[:, None] * w).sum(0)
            mass += m.sum()
    return momentum / mass


def gas_inside(snap, centre, v_centre, r200, m200, X):
    """Gas numbers within R_200: f_gas = M_gas/M_200 and its ratio to Omega_b/Omega_m, the
    mass-weighted T, and E_kin/E_th = sum m |w|^2/2 / sum m u, w the physical velocity
    (peculiar + H(a) a x, x the comoving offset) in the halo's centre-of-mass frame, u the
    physical internal energy."""
    m, w, mask = within(snap, snap.gas, centre, v_centre, r200)
    u = snap.gas.u[mask]
    T = temperature(u, snap.gamma, mean_molecular_weight(X))
    c = snap.cosmology
    f_gas = m.sum() / m200
    e_kin = 0.5 * (m * (w**2).sum(1)).sum() * KM_S**2
    return {"N_gas": int(mask.sum()), "M_gas": float(m.sum()), "f_gas": f_gas,
            "f_gas_over_universal": f_gas / (c["Omega_b"] / c["Omega_m"]) if c["Omega_b"] > 0
            else float("nan"),
            "T_mass_weighted": float((m * T).sum() / m.sum()) if len(m) else float("nan"),
            "kinetic_over_thermal": e_kin / (m * u).sum() if len(m) else float("nan")}


def find_centre(snap, method="shrinking", start="densest", b=0.2):
    """(centre, description) of the halo, from the dark matter."""
    dm = snap.dm
    if method == "fof":
        return fof_centre(dm.x, dm.m, snap.box, snap.periodic, b)
    return shrinking_sphere(dm.x, dm.m, snap.box, snap.periodic, start)


def all_radii_and_masses(snap, centre):
    parts = [s for s in (snap.dm, snap.gas) if s is not None]
    r = np.concatenate([np.sqrt((offsets(s.x, centre, snap.box, snap.periodic) ** 2).sum(1))
                        for s in parts])
    return r, np.concatenate([s.m for s in parts])


def analyse(snap, method="shrinking", start="densest", edges=None, X=None, b=0.2):
    """The halo of a Snapshot: {"centre", "global", "profiles"} (see sphs_halo.py)."""
    if X is None:
        X = snap.hydrogen_fraction or 0.76
    if edges is None:
        edges = np.logspace(-2.0, 1.0, 26)
    centre, how = find_centre(snap, method, start, b)
    rho_crit = critical_density(snap.a, snap.cosmology)
    r200, m200 = spherical_overdensity(*all_radii_and_masses(snap, centre), rho_crit)
    v_centre = halo_velocity(snap, centre, r200)
    m_dm, _, mask = within(snap, snap.dm, centre, v_centre, r200)
    numbers = {"M_200": m200, "R_200": r200, "rho_crit": rho_crit, "N_dm": int(mask.sum()),
               "M_dm": float(m_dm.sum()), "H": hubble(snap.a, snap.cosmology),
               "v_centre": v_centre.tolist()}
    if snap.gas is not None:
        numbers.update(gas_inside(snap, centre, v_centre, r200, m200, X))
    return {"centre": {"method": method, "description": how, "physical_Mpc": centre.tolist(),
                       "comoving_Mpc": (centre / snap.a).tolist()},
            "hydrogen_fraction": X, "global": numbers,
            "profiles": profiles(snap, centre, v_centre, edges, X)}
