"""Primordial H/He gas in collisional ionisation equilibrium after Katz, Weinberg &
Hernquist (1996, ApJS 105, 19; KWH96), in numpy, written separately from the C++ of
physics/cooling (docs/cooling.md): the Table 2 rates, equations 33-38 for the abundances
without a UV background, the Table 1 cooling rates, Compton cooling off the CMB from the
physical constants; and the isochoric cooling of such a gas, du/dt = -Lambda n_H^2 / rho,
solved with scipy; and the temperature convention of SWIFT's constant-Lambda model. cgs
throughout. Used by examples/cooling_box/plot.py, tests/cooling/cooling_runs.py and, as the
independent evaluation, by tests/cooling/kwh96_reference.py.
"""
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

# CODATA 2018 (cgs)
K_B = 1.380649e-16
M_P = 1.67262192369e-24
M_E = 9.1093837015e-28
C_LIGHT = 2.99792458e10
SIGMA_T = 6.6524587321e-25
SIGMA_SB = 5.670374419e-5
T0_CMB = 2.7255  # K (Fixsen 2009)


def evaluate(T, X=0.76, n_H=1.0, z=0.0, gamma=5.0 / 3.0):
    """Abundances per n_H, u [erg/g] and Lambda / n_H^2 by process [erg cm^3 s^-1] at the
    temperatures T (array) of a gas of hydrogen mass fraction X and density n_H [cm^-3]
    at redshift z (z = 0: no Compton cooling, a run that is not comoving)."""
    T = np.asarray(T, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        T3, T5, T6 = T / 1e3, T / 1e5, T / 1e6
        cen = 1.0 / (1.0 + np.sqrt(T5))
        # Table 2 [cm^3 s^-1]
        a_Hp = 8.40e-11 / np.sqrt(T) * T3 ** -0.2 / (1.0 + T6 ** 0.7)
        a_Hep = 1.50e-10 * T ** -0.6353
        a_d = 1.9e-3 * T ** -1.5 * np.exp(-470000.0 / T) * (1.0 + 0.3 * np.exp(-94000.0 / T))
        a_Hepp = 3.36e-10 / np.sqrt(T) * T3 ** -0.2 / (1.0 + T6 ** 0.7)
        g_H0 = 5.85e-11 * np.sqrt(T) * np.exp(-157809.1 / T) * cen
        g_He0 = 2.38e-11 * np.sqrt(T) * np.exp(-285335.4 / T) * cen
        g_Hep = 5.68e-12 * np.sqrt(T) * np.exp(-631515.0 / T) * cen
        # eqs. 33-38 with Gamma_gamma = 0, per n_H; y = Y / (4 - 4Y)
        y = (1.0 - X) / (4.0 * X)
        H0 = a_Hp / (a_Hp + g_H0)
        Hp = 1.0 - H0
        Hep = y / (1.0 + (a_Hep + a_d) / g_He0 + g_Hep / a_Hepp)
        He0 = Hep * (a_Hep + a_d) / g_He0
        Hepp = Hep * g_Hep / a_Hepp
        cold = g_He0 == 0.0  # eq. 36 divides by the ionisation rate: all He neutral
        He0 = np.where(cold, y, He0)
        Hep, Hepp = np.where(cold, 0.0, Hep), np.where(cold, 0.0, Hepp)
        ne = Hp + Hep + 2.0 * Hepp
        # Table 1 [erg cm^3 s^-1] per n_H^2; the He(2^3S) terms n_e^2 n_He+ = n_H^3 (...)
        exc = (7.50e-19 * cen * np.exp(-118348.0 / T) * ne * H0
               + 9.10e-27 * T ** -0.1687 * cen * np.exp(-13179.0 / T) * ne ** 2 * Hep * n_H
               + 5.54e-17 * T ** -0.397 * cen * np.exp(-473638.0 / T) * ne * Hep)
        ion = (1.27e-21 * np.sqrt(T) * cen * np.exp(-157809.1 / T) * ne * H0
               + 9.38e-22 * np.sqrt(T) * cen * np.exp(-285335.4 / T) * ne * He0
               + 4.95e-22 * np.sqrt(T) * cen * np.exp(-631515.0 / T) * ne * Hep
               + 5.01e-27 * T ** -0.1687 * cen * np.exp(-55338.0 / T) * ne ** 2 * Hep * n_H)
        dielectronic = (1.24e-13 * T ** -1.5 * np.exp(-470000.0 / T)
                        * (1.0 + 0.3 * np.exp(-94000.0 / T)))
        rec = (8.70e-27 * np.sqrt(T) * T3 ** -0.2 / (1.0 + T6 ** 0.7) * ne * Hp
               + (1.55e-26 * T ** 0.3647 + dielectronic) * ne * Hep
               + 3.48e-26 * np.sqrt(T) * T3 ** -0.2 / (1.0 + T6 ** 0.7) * ne * Hepp)
        gaunt = 1.1 + 0.34 * np.exp(-(5.5 - np.log10(T)) ** 2 / 3.0)
        ff = 1.42e-27 * gaunt * np.sqrt(T) * ne * (Hp + Hep + 4.0 * Hepp)
        compton = np.zeros_like(T)
        if z > 0.0:
            T_cmb = T0_CMB * (1.0 + z)
            a_rad = 4.0 * SIGMA_SB / C_LIGHT
            compton = (4.0 * SIGMA_T * a_rad * K_B * T_cmb ** 4 / (M_E * C_LIGHT)
                       * ne * (T - T_cmb) / n_H)
        mu = 1.0 / (X * (1.0 + y + ne))
        u = K_B * T / ((gamma - 1.0) * mu * M_P)
    return dict(H0=H0, H_plus=Hp, He0=He0, He_plus=Hep, He_plus_plus=Hepp, electrons=ne, u=u,
                excitation=exc, ionisation=ion, recombination=rec, free_free=ff, compton=compton,
                total=exc + ion + rec + ff + compton, ionisation_H0=g_H0, recombination_H_plus=a_Hp)


def internal_energy(T, X=0.76, gamma=5.0 / 3.0):
    return float(evaluate(np.array([T]), X, gamma=gamma)["u"][0])


def temperature(u, X=0.76, gamma=5.0 / 3.0):
    """The T [K] of specific energy u [erg/g] (u(T) increases with T)."""
    return float(np.exp(brentq(lambda lT: internal_energy(np.exp(lT), X, gamma) - u,
                               np.log(1.0), np.log(1e11), xtol=1e-14, rtol=1e-14)))


def temperatures(u, X=0.76, gamma=5.0 / 3.0):
    """T [K] of an array of specific energies u [erg/g]: u(T) tabulated on 1401 points from 1e2
    to 1e9 K and inverted by interpolation in log-log (at most 7e-5 from temperature(), near
    the hydrogen ionisation at 1.3e4 K); for snapshots of many particles."""
    T = np.logspace(2.0, 9.0, 1401)
    return np.exp(np.interp(np.log(u), np.log(evaluate(T, X, gamma=gamma)["u"]), np.log(T)))


def isochoric_cooling(T0, n_H, times, T_min, X=0.76, gamma=5.0 / 3.0):
    """T(t) [K] at `times` [s] of a gas at fixed n_H [cm^-3] cooling from T0 [K] by
    du/dt = -Lambda n_H^2 / rho, never below T_min: integrated in ln T,
    d ln T / dt = -Lambda n_H^2 / (rho T du/dT) (du/dT by central differences), with
    LSODA to 1e-9 relative."""
    rho = n_H * M_P / X
    times = np.asarray(times, dtype=float)

    def rate(_, s):
        T = np.exp(s[0])
        if T <= T_min:
            return [0.0]
        e = evaluate(np.array([T, T * (1 + 1e-6), T * (1 - 1e-6)]), X, n_H, 0.0, gamma)
        du_dT = (e["u"][1] - e["u"][2]) / (2e-6 * T)
        return [-e["total"][0] * n_H * n_H / (rho * T * du_dT)]

    floor = lambda _, s: s[0] - np.log(T_min)  # noqa: E731 (an event of solve_ivp)
    floor.terminal = True
    sol = solve_ivp(rate, (0.0, times.max()), [np.log(T0)], method="LSODA", rtol=1e-9,
                    atol=1e-12, dense_output=True, events=floor if T_min > 0 else None)
    T = np.exp(sol.sol(np.minimum(times, sol.t[-1]))[0])
    if sol.status == 1:  # reached the floor: it stays there
        T[times >= sol.t[-1]] = T_min
    return T


# SWIFT's constant-Lambda model (physics/cooling/cooling_model.cpp): mu = 4 / (1 + 3X)
# neutral below the ionisation temperature 1e4 K, 4 / (3 + 5X) fully ionised above.
def constant_lambda_energy(T, X=0.76, gamma=5.0 / 3.0):
    """The u [erg/g] of T [K] in SWIFT's constant-Lambda convention."""
    mu = 4.0 / (1.0 + 3.0 * X) if T < 1e4 else 4.0 / (3.0 + 5.0 * X)
    return K_B * T / ((gamma - 1.0) * mu * M_P)


def constant_lambda_temperature(u, X=0.76, gamma=5.0 / 3.0):
    """The T [K] of u [erg/g] (array) in SWIFT's constant-Lambda convention: 1e4 K where
    the gas is between neutral and ionised."""
    T_over_mu = (gamma - 1.0) * u * M_P / K_B
    mu_i, mu_n = 4.0 / (3.0 + 5.0 * X), 4.0 / (1.0 + 3.0 * X)
    return np.where(T_over_mu * mu_i >= 1e4, T_over_mu * mu_i,
                    np.where(T_over_mu * mu_n < 1e4, T_over_mu * mu_n, 1e4))
