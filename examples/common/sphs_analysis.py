"""Shared functions of the examples' plot.py scripts.

Snapshot reading (GADGET/SWIFT HDF5 layout of conventions.md) and independent
numpy/scipy implementations of the analytic solutions of physics.md sections 8
and 10 (the C++ versions in this folder are the ones the tests use; these are a
cross-check written separately).
"""
import argparse
import glob
import math
import os
import sys

import h5py
import numpy as np


# ---------------------------------------------------------------- snapshots
def last_snapshot(directory="output"):
    """The newest <basename>_NNNN.hdf5 in `directory` (sorted by name)."""
    files = sorted(glob.glob(os.path.join(directory, "*_[0-9][0-9][0-9][0-9].hdf5")))
    if not files:
        sys.exit(f"plot.py: no snapshot *_NNNN.hdf5 in {directory}/ (run sphs first)")
    return files[-1]


def pick_snapshot(argument):
    """The snapshot named on the command line: a file, a folder (its last
    snapshot) or nothing (the last one in ./output)."""
    if argument and os.path.isdir(argument):
        return last_snapshot(argument)
    return argument or last_snapshot()


def pick_snapshots(argument):
    """All snapshots of a folder (default ./output), or the one file given."""
    if argument and not os.path.isdir(argument):
        return [argument]
    return all_snapshots(argument or "output")


def read_snapshot(path):
    """Dict with the gas arrays (Coordinates, Velocities, Masses, Density,
    Pressure, InternalEnergy, SmoothingLength, ...), 'time', 'box', 'dimension'
    and 'parameters' (Parameters group attributes, 'Section:key' -> value)."""
    data = {}
    with h5py.File(path, "r") as f:
        header = f["Header"].attrs
        data["time"] = float(np.ravel(header["Time"])[0])
        data["box"] = np.ravel(np.array(header["BoxSize"], dtype=float))
        if data["box"].size == 1:
            data["box"] = np.repeat(data["box"], 3)
        data["dimension"] = int(np.ravel(header.get("Dimension", [3]))[0])
        gas = f["PartType0"]
        for name in gas:
            data[name] = np.array(gas[name])
        # SWIFT's plural names, so SWIFT snapshots can be plotted too.
        for plural, singular in (("Densities", "Density"), ("Pressures", "Pressure"),
                                 ("InternalEnergies", "InternalEnergy"),
                                 ("SmoothingLengths", "SmoothingLength")):
            if plural in data and singular not in data:
                data[singular] = data[plural]
        params = {}
        if "Parameters" in f:
            for key, value in f["Parameters"].attrs.items():
                if isinstance(value, bytes):
                    value = value.decode()
                params[key] = value
        data["parameters"] = params
    return data


def parameter(data, key, default):
    """A used parameter 'Section:key' from the snapshot, converted like default."""
    value = data["parameters"].get(key, default)
    try:
        if isinstance(default, bool):
            return str(value).lower() in ("1", "true", "yes")
        return type(default)(np.ravel([value])[0] if not isinstance(value, str) else value)
    except (TypeError, ValueError):
        return default


def run_label(data):
    """'scheme / kernel' of the run that wrote the snapshot (the legend of the plots)."""
    return f"{parameter(data, 'SPH:scheme', 'sphs')} / {parameter(data, 'SPH:kernel', 'hoct4')}"


def standard_arguments(description, png_name):
    """The command line every plot.py shares."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("snapshot", nargs="?",
                   help="snapshot file or output folder (default: ./output)")
    p.add_argument("--output", default=png_name, help="PNG to write")
    p.add_argument("--check", action="store_true",
                   help="exit 1 if a measured error exceeds its threshold (validation runs)")
    return p


def finish(errors, thresholds, check):
    """Print 'name: value' lines and, with --check, fail on thresholds."""
    failed = False
    for name, value in errors.items():
        limit = thresholds.get(name)
        flag = ""
        if limit is not None and not (value <= limit):
            flag = f"  (> {limit}: FAIL)"
            failed = True
        print(f"{name}: {value:.6g}{flag}")
    if check and failed:
        sys.exit(1)


# ------------------------------------------------ exact Riemann (physics.md 10.1, Toro ch. 4)
def riemann_star(left, right, gamma):
    """p*, u* for states (rho, v, P)."""
    rl, ul, pl = left
    rr, ur, pr = right
    cl, cr = math.sqrt(gamma * pl / rl), math.sqrt(gamma * pr / rr)

    def f(p, r, pk, c):
        if p > pk:
            a, b = 2.0 / ((gamma + 1) * r), (gamma - 1) / (gamma + 1) * pk
            q = math.sqrt(a / (p + b))
            return (p - pk) * q, q * (1 - 0.5 * (p - pk) / (b + p))
        return (2 * c / (gamma - 1) * ((p / pk) ** ((gamma - 1) / (2 * gamma)) - 1),
                (p / pk) ** (-(gamma + 1) / (2 * gamma)) / (r * c))

    p = 0.5 * (pl + pr)
    for _ in range(200):
        fl, dl = f(p, rl, pl, cl)
        fr, dr = f(p, rr, pr, cr)
        pn = max(p - (fl + fr + ur - ul) / (dl + dr), 1e-3 * p)
        done = abs(pn - p) < 1e-14 * pn
        p = pn
        if done:
            break
    fl, _ = f(p, rl, pl, cl)
    fr, _ = f(p, rr, pr, cr)
    return p, 0.5 * (ul + ur) + 0.5 * (fr - fl)


def riemann_sample(xi, left, right, gamma):
    """Arrays rho, v, P at xi = (x - x0)/t."""
    rl, ul, pl = left
    rr, ur, pr = right
    g = gamma
    cl, cr = math.sqrt(g * pl / rl), math.sqrt(g * pr / rr)
    ps, us = riemann_star(left, right, gamma)
    xi = np.asarray(xi, dtype=float)
    rho, v, p = np.empty_like(xi), np.empty_like(xi), np.empty_like(xi)
    g6 = (g - 1) / (g + 1)
    for side in ("left", "right"):
        if side == "left":
            r0, u0, p0, c0, sgn, mask = rl, ul, pl, cl, -1.0, xi <= us
        else:
            r0, u0, p0, c0, sgn, mask = rr, ur, pr, cr, 1.0, xi > us
        if ps > p0:  # shock
            s = u0 + sgn * c0 * math.sqrt((g + 1) / (2 * g) * ps / p0 + (g - 1) / (2 * g))
            rs = r0 * (ps / p0 + g6) / (g6 * ps / p0 + 1)
            outer = mask & (sgn * (xi - s) > 0)
            star = mask & ~outer
            fan = np.zeros_like(mask)
        else:  # rarefaction
            head = u0 + sgn * c0
            tail = us + sgn * c0 * (ps / p0) ** ((g - 1) / (2 * g))
            rs = r0 * (ps / p0) ** (1 / g)
            outer = mask & (sgn * (xi - head) > 0)
            star = mask & (sgn * (xi - tail) <= 0)
            fan = mask & ~outer & ~star
        rho[outer], v[outer], p[outer] = r0, u0, p0
        rho[star], v[star], p[star] = rs, us, ps
        if fan.any():
            bracket = 2 / (g + 1) - sgn * (g - 1) / ((g + 1) * c0) * (u0 - xi[fan])
            rho[fan] = r0 * bracket ** (2 / (g - 1))
            v[fan] = 2 / (g + 1) * (-sgn * c0 + 0.5 * (g - 1) * u0 + xi[fan])
            p[fan] = p0 * bracket ** (2 * g / (g - 1))
    return rho, v, p


# ---------------------------------------------- Sedov-Taylor (physics.md 10.2)
def sedov_profiles(nu, gamma, n=20000, lambda_min=1e-6):
    """(xi0, lam, G, V, Pi), lam decreasing from 1: RK4 in ln(lambda) of the
    similarity ODEs of physics.md 10.2, energy integral for xi0."""
    k = -nu / 2.0

    def rhs(s, y):
        lam = math.exp(s)
        G, V, P = y
        a = V - lam
        dV = (-k * V * a + (P / G) * (gamma * (nu - 1) * V / lam + 2 * k)) / (a * a - gamma * P / G)
        dG = (-(nu - 1) * G * V / lam - G * dV) / a
        dP = P * (gamma * dG / G - 2 * k / a)
        return np.array([dG, dV, dP]) * lam

    h = math.log(lambda_min) / n
    y = np.array([(gamma + 1) / (gamma - 1), 2 / (gamma + 1), 2 / (gamma + 1)])
    out = np.empty((n + 1, 3))
    s = 0.0
    for i in range(n + 1):
        out[i] = y
        if i == n:
            break
        k1 = rhs(s, y)
        k2 = rhs(s + h / 2, y + h / 2 * k1)
        k3 = rhs(s + h / 2, y + h / 2 * k2)
        k4 = rhs(s + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        s += h
    lam = np.exp(h * np.arange(n + 1))
    G, V, P = out.T
    integrand = (0.5 * G * V**2 + P / (gamma - 1)) * lam**nu  # d(ln lambda) measure
    integral = -np.trapz(integrand, np.log(lam))
    S = {1: 2.0, 2: 2 * math.pi, 3: 4 * math.pi}[nu]
    delta = 2.0 / (nu + 2)
    xi0 = (1.0 / (S * delta**2 * integral)) ** (1.0 / (nu + 2))
    return xi0, lam, G, V, P


def sedov_solution(r, t, nu, gamma, energy=1.0, rho0=1.0, p_ambient=0.0):
    """rho, v_r, P at radii r and the shock radius."""
    xi0, lam, G, V, P = sedov_profiles(nu, gamma)
    R = xi0 * (energy * t * t / rho0) ** (1.0 / (nu + 2))
    Rdot = 2.0 / (nu + 2) * R / t
    x = np.asarray(r, dtype=float) / R
    inside = x < 1
    rho = np.full_like(x, rho0)
    v = np.zeros_like(x)
    p = np.full_like(x, p_ambient)
    order = np.argsort(lam)
    rho[inside] = rho0 * np.interp(x[inside], lam[order], G[order], left=0.0)
    v[inside] = Rdot * np.interp(x[inside], lam[order], V[order], left=0.0)
    p[inside] = rho0 * Rdot**2 * np.interp(x[inside], lam[order], P[order]) + p_ambient
    return rho, v, p, R


# ----------------------------------------------------- Noh (physics.md 8.6)
def noh_solution(r, t, nu, gamma=5 / 3, speed=1.0, rho0=1.0):
    r = np.asarray(r, dtype=float)
    vs = 0.5 * (gamma - 1) * speed
    inside = r < vs * t
    with np.errstate(divide="ignore"):
        rho = np.where(inside, rho0 * ((gamma + 1) / (gamma - 1)) ** nu,
                       rho0 * (1 + speed * t / np.maximum(r, 1e-300)) ** (nu - 1))
    v = np.where(inside, 0.0, -speed)
    p = np.where(inside, (gamma - 1) * rho * 0.5 * speed**2, 0.0)
    return rho, v, p


# -------------------------------------------------- Gresho (physics.md 8.3)
def gresho_solution(R):
    R = np.asarray(R, dtype=float)
    v = np.where(R < 0.2, 5 * R, np.where(R < 0.4, 2 - 5 * R, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.where(R < 0.2, 5 + 12.5 * R**2,
                     np.where(R < 0.4, 9 + 12.5 * R**2 - 20 * R + 4 * np.log(np.maximum(5 * R, 1e-300)),
                              3 + 4 * math.log(2)))
    return v, p


# ---------------------------------- McNally et al. (2012) KH mode amplitude
def kh_mode_envelope(y):
    """The weight d(y) of McNally et al.'s mode amplitude (kelvin_helmholtz.hpp)."""
    return np.where(y < 0.5, np.exp(-4 * np.pi * np.abs(y - 0.25)),
                    np.exp(-4 * np.pi * np.abs((1 - y) - 0.25)))


def kh_mode_amplitude(x, y, vy, weight):
    """McNally et al. 2012 eqs. 10-13 (unit box), see kelvin_helmholtz.hpp."""
    d = kh_mode_envelope(y)
    s = np.sum(weight * vy * np.sin(4 * np.pi * x) * d)
    c = np.sum(weight * vy * np.cos(4 * np.pi * x) * d)
    D = np.sum(weight * d)
    return 2 * math.sqrt((s / D) ** 2 + (c / D) ** 2)


# ---------------------------------------------------------------- errors
def l1(values, exact):
    return float(np.mean(np.abs(np.asarray(values) - np.asarray(exact))))


def binned_mean(coordinate, values, lo, hi, bins):
    """Bin centres and mean values of the non-empty bins."""
    edges = np.linspace(lo, hi, bins + 1)
    idx = np.clip(np.digitize(coordinate, edges) - 1, 0, bins - 1)
    inside = (coordinate >= lo) & (coordinate < hi)
    total = np.bincount(idx[inside], weights=values[inside], minlength=bins)
    count = np.bincount(idx[inside], minlength=bins)
    centres = 0.5 * (edges[1:] + edges[:-1])
    keep = count > 0
    return centres[keep], total[keep] / count[keep]


# ------------------------------------------------------------ common pieces
def setup_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def all_snapshots(directory="output"):
    files = sorted(glob.glob(os.path.join(directory, "*_[0-9][0-9][0-9][0-9].hdf5")))
    if not files:
        sys.exit(f"plot.py: no snapshot *_NNNN.hdf5 in {directory}/ (run sphs first)")
    return files


def sod_fold(x, v, length=2.0):
    """The sod scenes' periodic [0, 2) tube: standard interface at 1, mirrored
    one at 0 (= 2). Returns s = x - x_interface in [-0.5, 0.5] for the standard
    orientation and the velocity in that orientation."""
    x = np.mod(x, length)
    s = np.where((x >= 0.5) & (x < 1.5), x - 1.0, np.where(x < 0.5, -x, length - x))
    vs = np.where((x >= 0.5) & (x < 1.5), v, -v)
    return s, vs


def radii(data, centre):
    dim = data["dimension"]
    dx = data["Coordinates"][:, :dim] - np.asarray(centre)[:dim]
    return np.sqrt(np.sum(dx**2, axis=1)), dx


def radial_velocity(data, centre):
    r, dx = radii(data, centre)
    dim = data["dimension"]
    v = data["Velocities"][:, :dim]
    with np.errstate(invalid="ignore", divide="ignore"):
        vr = np.where(r > 0, np.sum(v * dx, axis=1) / np.maximum(r, 1e-300), 0.0)
    return r, vr


def kh_linear_growth_rate(rho1=1.0, rho2=2.0, u1=0.5, u2=-0.5, L=0.025, k=4 * math.pi):
    """Incompressible linear growth rate of the McNally layer at y = 1/4
    (Rayleigh's equation with variable density; see kelvin_helmholtz.hpp),
    computed independently with scipy's ODE solver and a secant iteration."""
    from scipy.integrate import solve_ivp
    rm, um = 0.5 * (rho1 - rho2), 0.5 * (u1 - u2)

    def rho(y):
        return rho1 - rm * math.exp((y - 0.25) / L) if y < 0.25 else rho2 + rm * math.exp((0.25 - y) / L)

    def U(y):
        return u1 - um * math.exp((y - 0.25) / L) if y < 0.25 else u2 + um * math.exp((0.25 - y) / L)

    def dU(y):
        return -um / L * math.exp(-abs(y - 0.25) / L)

    def shoot(c, y0, y1):
        slope = k if y1 > y0 else -k
        q0 = rho(y0) * ((U(y0) - c) * slope - dU(y0))

        def f(y, z):
            phi, q = z
            return [(q / rho(y) + dU(y) * phi) / (U(y) - c), k * k * rho(y) * (U(y) - c) * phi]
        sol = solve_ivp(f, (y0, y1), [1.0 + 0j, q0 + 0j], rtol=1e-10, atol=1e-12)
        return sol.y[0, -1], sol.y[1, -1]

    def mismatch(c):
        pa, qa = shoot(c, 0.0, 0.25)
        pb, qb = shoot(c, 0.5, 0.25)
        return (pa * qb - pb * qa) / (pa * pb)

    cr = (rho1 * u1 + rho2 * u2) / (rho1 + rho2)
    ci = math.sqrt(rho1 * rho2) * abs(u1 - u2) / (rho1 + rho2)
    c0, c1 = complex(cr, ci), complex(cr, 0.9 * ci)
    f0, f1 = mismatch(c0), mismatch(c1)
    for _ in range(50):
        step = f1 * (c1 - c0) / (f1 - f0)
        c0, f0 = c1, f1
        c1 = c1 - step
        if abs(step) < 1e-10:
            break
        f1 = mismatch(c1)
    return k * c1.imag


def kh_linear_amplitude(times, rho1=1.0, rho2=2.0, u1=0.5, u2=-0.5, L=0.025, pressure=2.5,
                        gamma=5 / 3, amplitude=0.01, k=4 * math.pi, cells=512):
    """M(t) of the linear initial-value problem of the McNally et al. (2012)
    set-up (kelvin_helmholtz_linear.hpp): compressible Euler linearised about
    rho0(y), U(y), uniform P0, perturbations (u, v, p)(y, t) e^{ikx},
      du/dt = -ikU u - U' v - ik p/rho0,  dv/dt = -ikU v - p_y/rho0,
      dp/dt = -ikU p - gamma P0 (ik u + v_y),
    from v = -i A, u = p = 0; M = |int v d dy| / int d dy. Computed
    independently of the C++ (fourth-order differences there): Fourier
    pseudo-spectral d/dy on the periodic y grid, RK4 at 0.7 of the acoustic
    stability bound. times: increasing or not, t >= 0."""
    times = np.asarray(times, dtype=float)
    y = (np.arange(cells) + 0.5) / cells
    rm, um = 0.5 * (rho1 - rho2), 0.5 * (u1 - u2)
    # exp(-|y - y_i|/L) to the nearer interface y_i = 1/4 or 3/4 (McNally eqs. 1-3)
    e = np.exp(-np.minimum(np.abs(y - 0.25), np.abs(y - 0.75)) / L)
    outer = (y < 0.25) | (y >= 0.75)
    rho = np.where(outer, rho1 - rm * e, rho2 + rm * e)
    U = np.where(outer, u1 - um * e, u2 + um * e)
    dU = np.where(y < 0.5, -1.0, 1.0) * um / L * e
    ky = 2 * np.pi * np.fft.fftfreq(cells, 1.0 / cells)
    stiffness = gamma * pressure

    def rhs(u, v, p):
        dp, dv = np.fft.ifft(1j * ky * np.fft.fft(np.stack([p, v]), axis=1), axis=1)
        return (-1j * k * U * u - dU * v - 1j * k * p / rho,
                -1j * k * U * v - dp / rho,
                -1j * k * U * p - stiffness * (1j * k * u + dv))

    # Largest |eigenvalue| of the semi-discrete system; RK4 is stable up to 2 sqrt 2.
    lam = (k * np.max(np.abs(U)) + math.sqrt(stiffness / rho.min()) * math.hypot(k, np.abs(ky).max())
           + np.abs(dU).max())
    dt_max = 0.7 * 2 * math.sqrt(2) / lam
    d = kh_mode_envelope(y)
    u = np.zeros(cells, complex)
    v = np.full(cells, -1j * amplitude)
    p = np.zeros(cells, complex)
    t, out = 0.0, np.empty(len(times))
    for i in np.argsort(times):
        n = int(math.ceil((times[i] - t) / dt_max))
        if n > 0:
            h = (times[i] - t) / n
            for _ in range(n):
                a = rhs(u, v, p)
                b = rhs(u + 0.5 * h * a[0], v + 0.5 * h * a[1], p + 0.5 * h * a[2])
                c = rhs(u + 0.5 * h * b[0], v + 0.5 * h * b[1], p + 0.5 * h * b[2])
                f = rhs(u + h * c[0], v + h * c[1], p + h * c[2])
                u = u + h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + f[0])
                v = v + h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + f[1])
                p = p + h / 6 * (a[2] + 2 * b[2] + 2 * c[2] + f[2])
            t = times[i]
        out[i] = abs(np.sum(v * d)) / np.sum(d)
    return out


def l1_binned(coordinate, values, lo, hi, bins, exact, samples_per_bin=16):
    """As solutions::l1_binned (error_norms.hpp): mean value per non-empty bin
    against the exact solution averaged over the bin, weighted by bin width."""
    width = (hi - lo) / bins
    inside = (coordinate >= lo) & (coordinate < hi)
    idx = np.minimum(((coordinate[inside] - lo) / width).astype(int), bins - 1)
    total = np.bincount(idx, weights=values[inside], minlength=bins)
    count = np.bincount(idx, minlength=bins)
    keep = count > 0
    offsets = (np.arange(samples_per_bin) + 0.5) / samples_per_bin
    points = lo + (np.arange(bins)[:, None] + offsets[None, :]) * width
    exact_mean = np.asarray(exact(points.ravel())).reshape(bins, samples_per_bin).mean(axis=1)
    return float(np.mean(np.abs(total[keep] / count[keep] - exact_mean[keep])))


# ------------------------------------------------ self-gravity scenes (docs/gravity.md)
def read_species(path, group="PartType1"):
    """Dict with the arrays of one particle group of a snapshot (PartType1: dark
    matter, PartType0: gas) and 'time'; empty arrays when the group is absent."""
    data = {}
    with h5py.File(path, "r") as f:
        data["time"] = float(np.ravel(f["Header"].attrs["Time"])[0])
        if group in f:
            for name in f[group]:
                data[name] = np.array(f[group][name])
    return data


def read_statistics(path="statistics.txt"):
    """statistics.txt (engine/log/statistics.cpp) as a dict of columns by the names of
    its third header line: time, E_kin, E_int, E_pot, E_tot, p_x, p_y, p_z, L_x, L_y,
    L_z, mass, then E_rad with cooling and a, z in comoving runs."""
    with open(path) as f:
        header = [next(f) for _ in range(3)]
    names = header[2].lstrip("#").split()
    table = np.atleast_2d(np.loadtxt(path, comments="#"))
    return {name: table[:, k] for k, name in enumerate(names)}


def energy_error(stats, t_max=None):
    """|E_tot(t) - E_tot(0)| / |E_tot(0)| for t <= t_max (all lines by default)."""
    keep = np.ones_like(stats["time"], dtype=bool) if t_max is None else \
        stats["time"] <= t_max * (1 + 1e-12)
    return np.abs(stats["E_tot"][keep] - stats["E_tot"][0]) / abs(stats["E_tot"][0])


def lagrangian_radii(coordinates, masses, fractions):
    """Radii about the centre of mass enclosing the given fractions of the mass
    (the radius of the particle at which the cumulative mass reaches the fraction,
    interpolated linearly between neighbouring particles)."""
    centre = np.sum(masses[:, None] * coordinates, axis=0) / np.sum(masses)
    r = np.linalg.norm(coordinates - centre, axis=1)
    order = np.argsort(r)
    cumulative = np.cumsum(masses[order]) / np.sum(masses)
    return np.interp(fractions, cumulative, r[order])


def assert_all(failures, passed_line):
    """Validation checks: exit 1 with one line per failed check on stderr (the first
    line names the first failure), else print passed_line."""
    if failures:
        for line in failures:
            print(f"FAIL: {line}", file=sys.stderr)
        sys.exit(1)
    print(passed_line)


def snapshot_parameters(path):
    """The used parameters of a snapshot's /Parameters group, 'Section:key' -> value."""
    params = {}
    with h5py.File(path, "r") as f:
        if "Parameters" in f:
            for key, value in f["Parameters"].attrs.items():
                if isinstance(value, bytes):
                    value = value.decode()
                params[key] = np.ravel([value])[0] if not isinstance(value, str) else value
    return params


def newton_g(params):
    """Newton's G in the internal units of a run's parameters (G_cgs = 6.67430e-8,
    CODATA 2018, as the scenes use): G_cgs UnitMass UnitTime^2 / UnitLength^3."""
    mass = float(params.get("InternalUnitSystem:UnitMass_in_cgs", 1.0))
    length = float(params.get("InternalUnitSystem:UnitLength_in_cgs", 1.0))
    velocity = float(params.get("InternalUnitSystem:UnitVelocity_in_cgs", 1.0))
    time = length / velocity
    return 6.67430e-8 * mass * time**2 / length**3


def momentum_and_mass_drift(stats):
    """max |p(t) - p(0)| / sqrt(2 M max E_kin) and max |M(t) - M(0)| / M(0), the
    measures of `sphs_validate conservation`."""
    p = np.stack([stats["p_x"], stats["p_y"], stats["p_z"]], axis=1)
    scale = math.sqrt(2 * stats["mass"][0] * max(float(np.max(stats["E_kin"])), 1e-300))
    momentum = float(np.max(np.linalg.norm(p - p[0], axis=1)) / scale)
    mass = float(np.max(np.abs(stats["mass"] - stats["mass"][0])) / stats["mass"][0])
    return momentum, mass
