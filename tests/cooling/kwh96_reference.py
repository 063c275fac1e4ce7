#!/usr/bin/python3
"""The cooling function of primordial gas against Katz, Weinberg & Hernquist (1996,
ApJS 105, 19) evaluated independently in numpy (examples/common/kwh96.py: their Table 2
rates, equations 33-38 for the abundances without a UV background, Table 1 for the
cooling, Compton cooling off the CMB from the physical constants). The code's values
come from the cooling_table tool (tests/cooling/cooling_table.cpp). Checks, each with
its tolerance:
  * every process and the total agree with the code at 1e4-1e8 K (1e-12 relative:
    the same formulas in double precision), at three densities and two redshifts;
  * the abundances sum to one (per element), charge balance; the hydrogen-only gas
    (X = 1) has the analytic H ionisation x = Gamma_eH0 / (alpha_H+ + Gamma_eH0);
  * z = 0 stands for no Compton cooling (a run that is not comoving);
  * the shape: the H peak between 1.2e4 and 3e4 K, the He+ peak between 6e4 and 2e5 K,
    the free-free tail at 1e8 K: free-free 95% of the total, going as T^1/2 times the
    Gaunt factor (1e-4), the total as T^1/2 within 0.05;
  * the table the thermal update integrates follows the rates to 2e-4;
  * the Compton coefficient is KWH96's 5.41e-36 (1+z)^4 rescaled from their T_0 = 2.7 K.
usage: kwh96_reference.py COOLING_TABLE
"""
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples" / "common"))
import kwh96  # noqa: E402  (the independent evaluation: numpy, from the paper)

TOOL = None
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def code_table(X, n_H, z, lo, hi, n):
    out = subprocess.run([TOOL, str(X), str(n_H), str(z), str(lo), str(hi), str(n)],
                         capture_output=True, text=True, check=True).stdout
    return np.atleast_1d(np.genfromtxt(out.splitlines(), delimiter=",", names=True))


def relative(a, b):
    scale = np.maximum(np.abs(a), np.abs(b))
    return np.where(scale > 0.0, np.abs(a - b) / np.where(scale > 0.0, scale, 1.0), 0.0)


def main():
    global TOOL
    TOOL = sys.argv[1]
    X = 0.76
    # 1. Every process, 1e4-1e8 K.
    for n_H in (1e-3, 1.0, 1e4):
        for z in (0.0, 2.0):
            c = code_table(X, n_H, z, 4.0, 8.0, 401)
            r = kwh96.evaluate(c["T"], X, n_H, z)
            for name in ("H0", "H_plus", "He0", "He_plus", "He_plus_plus", "electrons", "u",
                         "excitation", "ionisation", "recombination", "free_free", "compton",
                         "total"):
                worst = relative(c[name], r[name]).max()
                check(worst < 1e-12, f"n_H {n_H:g}, z {z:g}: {name} within {worst:.1e} of KWH96 (tolerance 1e-12)")
            # 4. The table the update integrates, between its nodes (1/1000 dex apart).
            c = code_table(X, n_H, z, 4.10037, 7.99913, 389)
            r = kwh96.evaluate(c["T"], X, n_H, z)
            worst = relative(c["table"], r["total"]).max()
            check(worst < 2e-4, f"n_H {n_H:g}, z {z:g}: tabulated Lambda within {worst:.1e} of the rates (tolerance 2e-4)")
    # 2. Abundances.
    c = code_table(X, 1.0, 0.0, 3.0, 9.0, 601)
    y = (1.0 - X) / (4.0 * X)
    e_H = np.abs(c["H0"] + c["H_plus"] - 1.0).max()
    e_He = np.abs((c["He0"] + c["He_plus"] + c["He_plus_plus"]) / y - 1.0).max()
    e_q = relative(c["electrons"], c["H_plus"] + c["He_plus"] + 2.0 * c["He_plus_plus"]).max()
    check(e_H < 1e-14 and e_He < 1e-14, f"H and He abundances sum to one ({e_H:.1e}, {e_He:.1e}; tolerance 1e-14)")
    check(e_q < 1e-15, f"charge balance n_e = n_H+ + n_He+ + 2 n_He++ ({e_q:.1e})")
    h = code_table(1.0, 1.0, 0.0, 3.0, 9.0, 601)
    r = kwh96.evaluate(h["T"], 1.0, 1.0, 0.0)
    x = r["ionisation_H0"] / (r["recombination_H_plus"] + r["ionisation_H0"])
    e_x = relative(h["H_plus"], x).max()
    no_he = max(np.abs(h[k]).max() for k in ("He0", "He_plus", "He_plus_plus"))
    check(e_x < 1e-12 and no_he == 0.0 and relative(h["electrons"], h["H_plus"]).max() == 0.0,
          f"X = 1: x_H+ = Gamma_eH0 / (alpha_H+ + Gamma_eH0) within {e_x:.1e}, no helium, n_e = n_H+")
    half = h["T"][np.argmin(np.abs(h["H_plus"] - 0.5))]
    check(1.0e4 < half < 2.0e4, f"hydrogen half ionised at {half:.3g} K (1e4-2e4 K)")
    # 3. Shape: the peaks and the free-free tail.
    c = code_table(X, 1.0, 0.0, 4.0, 6.0, 2001)
    L, T = c["total"], c["T"]
    peaks = T[1:-1][(L[1:-1] > L[:-2]) & (L[1:-1] > L[2:])]
    print("local maxima of Lambda(T) [K]:", " ".join(f"{p:.4g}" for p in peaks),
          " values:", " ".join(f"{v:.3e}" for v in L[1:-1][(L[1:-1] > L[:-2]) & (L[1:-1] > L[2:])]))
    check(any(1.2e4 < p < 3e4 for p in peaks), "the H peak between 1.2e4 and 3e4 K")
    check(any(6e4 < p < 2e5 for p in peaks), "the He+ peak between 6e4 and 2e5 K")
    c = code_table(X, 1.0, 0.0, 7.99, 8.01, 3)
    dlnT = np.log(c["T"][2] / c["T"][0])
    slope = np.log(c["total"][2] / c["total"][0]) / dlnT
    slope_ff = np.log(c["free_free"][2] / c["free_free"][0]) / dlnT
    # d ln g_ff / d ln T at 1e8 K: g_ff = 1.1 + 0.34 exp(-q^2 / 3), q = 5.5 - log10 T = -2.5
    q, g = -2.5, 1.1 + 0.34 * np.exp(-(2.5 ** 2) / 3.0)
    gaunt_slope = 0.34 * np.exp(-q * q / 3.0) * (2.0 * q / 3.0) / (g * np.log(10.0))
    check(abs(slope_ff - (0.5 + gaunt_slope)) < 1e-4,
          f"free-free at 1e8 K: d ln / d ln T = {slope_ff:.5f} = 1/2 + the Gaunt factor's {gaunt_slope:.5f} (tolerance 1e-4)")
    check(abs(slope - 0.5) < 0.05,
          f"the tail at 1e8 K goes as T^{slope:.3f} (1/2 within 0.05: the Gaunt factor and 2% recombination)")
    share = c["free_free"][1] / c["total"][1]
    check(share > 0.95, f"free-free is {100 * share:.1f}% of Lambda at 1e8 K (> 95%)")
    # 5. Compton: KWH96's coefficient for T_0 = 2.7 K, (T_0 / 2.7)^4 for ours.
    z = 3.0
    c = code_table(X, 1e-4, z, 6.0, 6.0, 2)
    coefficient = c["compton"][0] * 1e-4 / (c["electrons"][0] * (c["T"][0] - kwh96.T0_CMB * (1 + z)) * (1 + z) ** 4)
    kwh = 5.41e-36 * (kwh96.T0_CMB / 2.7) ** 4
    check(abs(coefficient / kwh - 1.0) < 1e-3,
          f"Compton coefficient {coefficient:.4e} = KWH96's 5.41e-36 (T_0/2.7 K)^4 = {kwh:.4e} (tolerance 1e-3)")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
