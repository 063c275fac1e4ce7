#!/usr/bin/python3
"""scripts/sphs_halo.py on a synthetic snapshot of known answer, in the layout the real
writer produces: `sphs ic` writes a comoving dark-matter box (examples/cosmological_box,
a = 0.5, Omega_cdm = 0.9, Omega_b = 0.1) and a gas box in the same units; the synthetic
file copies their groups and each dataset's attributes, and holds

- an NFW halo (Navarro, Frenk & White 1997) of known M_200, R_200 (physical, total
  matter, 200 rho_crit(z)) and c, sampled from its cumulative mass out to 2 R_200:
  20000 dark-matter and 10000 gas particles, gas mass fraction F_GAS at every radius,
  centred near a corner of the periodic box so that it wraps across three faces, moving
  with a bulk peculiar velocity; peculiar velocities v = bulk + w - H a x, w isotropic
  Gaussian (the physical velocity relative to the halo is w);
- gas of temperature T(r) = T0 / sqrt(1 + r/r_s);
- a uniform background of dark matter and gas of the same gas fraction.

Asserted (sigma: the sampling noise of each quantity, derived below): the shrinking-sphere
centre within 1% of R_200 and the FoF centre within 2%; M_200 within 4 sigma; f_gas(<R_200)
and the shell and cumulative gas fractions, the mass-weighted T of each shell and inside
R_200, ln s = ln(T/rho_gas^(2/3)), K = k_B T/n_e^(2/3), the dark-matter density and the
radial velocities within 4 sigma of their analytic values; E_kin/E_th of the gas within 1%
of the sample's own; the particle counts exactly those about the tool's centre; H(a) as
the real snapshot's /Cosmology. A dark-matter-only file gives no gas columns; a missing
file, a file without dark matter, a non-HDF5 file, a non-comoving snapshot and a box
without a halo each give one line on stderr and exit status 1.

usage: halo_analysis.py SPHS SOURCE_DIR SCRATCH_DIR
"""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq

sphs, source, scratch = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
tool = source / "scripts" / "sphs_halo.py"
sys.path.insert(0, str(source / "scripts"))
import halo_profiles  # noqa: E402
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


# cgs (halo_profiles's, as engine/units/physical_constants_cgs.hpp)
G, KB, MH = halo_profiles.NEWTON_G, halo_profiles.BOLTZMANN_K, halo_profiles.HYDROGEN_MASS
MSUN, MPC, KEV = halo_profiles.MSUN, halo_profiles.MPC, halo_profiles.KEV
UNITS = ["-P", "InternalUnitSystem:UnitMass_in_cgs=1.98841e43",
         "-P", "InternalUnitSystem:UnitLength_in_cgs=3.08567758e24",
         "-P", "InternalUnitSystem:UnitVelocity_in_cgs=1e5"]


def sphs_ic(params, args, out):
    p = subprocess.run([sphs, "ic", str(params), *args, "-o", str(out)], cwd=scratch,
                       capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        sys.exit(f"sphs ic {params}: {p.stderr.strip()}")
    return out


dm_template = sphs_ic(source / "examples/cosmological_box/params.yml",
                      ["-P", "Scene:particles_per_side=8", "-P", "Gravity:mesh_side_length=16",
                       "-P", "Cosmology:a_begin=0.5", "-P", "Cosmology:Omega_cdm=0.9",
                       "-P", "Cosmology:Omega_b=0.1"], scratch / "template_dm.hdf5")
gas_template = sphs_ic(source / "params/defaults.yml", ["-P", "Scene:particles_per_side=4"] + UNITS,
                       scratch / "template_gas.hdf5")

with h5py.File(dm_template, "r") as f:
    A = float(np.ravel(f["Header"].attrs["Scale-factor"])[0])
    L = float(np.ravel(f["Header"].attrs["BoxSize"])[0])  # comoving Mpc
    cosmo = {k: float(f["Cosmology"].attrs[k]) for k in ("h", "Omega_b", "Omega_m")}
    H_file = float(f["Cosmology"].attrs["H [internal units]"]) / float(
        np.ravel(f["Units"].attrs["Unit time in cgs (U_t)"])[0]) * MPC / 1e5  # km/s/Mpc
H = 100.0 * cosmo["h"] * A**-1.5  # Einstein-de Sitter
RHO_CRIT = 3 * (H * 1e5 / MPC) ** 2 / (8 * np.pi * G) * MPC**3 / MSUN  # M_sun/Mpc^3
LP = A * L  # physical box

# The halo (physical Mpc, M_sun).
M200, C, F_GAS, T0, X, GAMMA = 5e14, 6.0, 0.08, 1e8, 0.76, 5.0 / 3.0
R200 = (3 * M200 / (4 * np.pi * 200 * RHO_CRIT)) ** (1 / 3)
RS = R200 / C
N_DM, N_GAS, N_BG_DM, N_BG_GAS = 20000, 10000, 4000, 2000
CENTRE = np.array([0.6, 63.5, 0.3]) * A  # physical; near the corner (0, L, 0)
BULK = np.array([250.0, -150.0, 80.0])
SIGMA_DM, SIGMA_GAS = 600.0, 250.0
MU_X = 4 / (8 - 5 * (1 - X))


def mu(x):
    return np.log1p(x) - x / (1 + x)


M2 = M200 * mu(2 * C) / mu(C)  # halo mass out to 2 R_200
M_DM, M_GAS = (1 - F_GAS) * M2 / N_DM, F_GAS * M2 / N_GAS
M_BG = N_BG_DM * M_DM + N_BG_GAS * M_GAS
assert abs(N_BG_GAS * M_GAS / M_BG - F_GAS) < 1e-12  # the background's gas fraction too
RHO_BG = M_BG / LP**3


def temperature(r):
    return T0 / np.sqrt(1 + r / RS)


def energy(T):
    return KB * T / ((GAMMA - 1) * MU_X * MH)  # cm^2/s^2


rng = np.random.default_rng(20240601)
x_grid = np.concatenate([[0.0], np.logspace(-7, np.log10(2 * C), 400000)])


def nfw_offsets(n):
    r = RS * np.interp(rng.uniform(0, mu(2 * C), n), mu(x_grid), x_grid)
    n_hat = rng.normal(size=(n, 3))
    return r[:, None] * n_hat / np.linalg.norm(n_hat, axis=1)[:, None]


def species(n_halo, n_bg, sigma):
    """(d, w, v): offsets from the halo centre (physical), physical velocities relative
    to the halo, stored peculiar velocities (the halo's BULK + w - H d; the background's 0)."""
    d = np.concatenate([nfw_offsets(n_halo), rng.uniform(0, LP, (n_bg, 3)) - CENTRE])
    d -= LP * np.round(d / LP)
    w = np.concatenate([rng.normal(scale=sigma, size=(n_halo, 3)), H * d[n_halo:] - BULK])
    v = BULK + w - H * d
    v[n_halo:] = 0.0
    return d, w, v


dm_d, dm_w, dm_v = species(N_DM, N_BG_DM, SIGMA_DM)
gas_d, gas_w, gas_v = species(N_GAS, N_BG_GAS, SIGMA_GAS)
gas_r = np.linalg.norm(gas_d, axis=1)
gas_T = np.where(np.arange(len(gas_d)) < N_GAS, temperature(gas_r), 1e4)
dm_m = np.full(len(dm_d), M_DM)
gas_m = np.full(len(gas_d), M_GAS)


def to_stored(values_cgs, attrs, units):
    """Physical cgs to the stored value, by the dataset's own attributes."""
    factor = A ** float(np.ravel(attrs["a-scale exponent"])[0])
    for sym, base in (("U_M", "mass"), ("U_L", "length"), ("U_t", "time")):
        factor *= units[base] ** float(np.ravel(attrs[f"{sym} exponent"])[0])
    return values_cgs / factor


def write_group(out, name, template, data, units):
    """PartTypeN with the template's attributes on each dataset (GADGET name, SWIFT's
    name a hard link, as the writer does)."""
    g = out.create_group(name)
    for key, (values, link) in data.items():
        if key not in template:
            sys.exit(f"the real writer no longer writes {name}/{key}: update this test")
        ds = g.create_dataset(key, data=to_stored(values, template[key].attrs, units)
                              if key != "ParticleIDs" else values)
        for k, v in template[key].attrs.items():
            ds.attrs[k] = v
        if link:
            g[link] = ds


def write_snapshot(path, with_gas=True, with_dm=True, dm_offsets=None):
    with h5py.File(dm_template, "r") as t_dm, h5py.File(gas_template, "r") as t_gas, \
            h5py.File(path, "w") as out:
        for group in t_dm:
            if not group.startswith("PartType"):
                t_dm.copy(group, out)
        units = {k: float(np.ravel(out["Units"].attrs[f"Unit {k} in cgs ({s})"])[0])
                 for k, s in (("mass", "U_M"), ("length", "U_L"), ("time", "U_t"))}
        n = [len(gas_d) if with_gas else 0, len(dm_d) if with_dm else 0, 0, 0, 0, 0]
        out["Header"].attrs["NumPart_ThisFile"] = np.array(n, dtype=np.int64)
        out["Header"].attrs["NumPart_Total"] = np.array(n, dtype=np.uint32)
        d_dm = dm_d if dm_offsets is None else dm_offsets
        if with_dm:
            x = np.mod(CENTRE + d_dm, LP)
            write_group(out, "PartType1", t_dm["PartType1"],
                        {"Coordinates": (x * MPC, None), "Velocities": (dm_v * 1e5, None),
                         "Masses": (dm_m * MSUN, None),
                         "ParticleIDs": (2 * np.arange(len(x)), None)}, units)
        if with_gas:
            x = np.mod(CENTRE + gas_d, LP)
            u = energy(gas_T)
            rho = np.full(len(x), 1e-28)  # g/cm^3: not used by the tool
            write_group(out, "PartType0", t_gas["PartType0"],
                        {"Coordinates": (x * MPC, None), "Velocities": (gas_v * 1e5, None),
                         "Masses": (gas_m * MSUN, None),
                         "ParticleIDs": (2 * np.arange(len(x)) + 1, None),
                         "InternalEnergy": (u, "InternalEnergies"),
                         "Density": (rho, "Densities"),
                         "Entropy": ((GAMMA - 1) * u * rho ** (1 - GAMMA), "Entropies"),
                         "SmoothingLength": (np.full(len(x), 0.05 * MPC), None)}, units)
    return path


def run_tool(args):
    return subprocess.run(["/usr/bin/python3", str(tool), *map(str, args)], capture_output=True,
                          text=True, timeout=300)


def analyse(path, extra=()):
    out = scratch / (Path(path).stem + "_".join(extra).replace("-", "") + ".json")
    p = run_tool([path, "--json", out, *extra])
    check(p.returncode == 0, f"sphs_halo.py {Path(path).name} {' '.join(extra)} exits 0 "
          f"({p.stderr.strip()[-300:]})")
    return json.loads(out.read_text())["snapshots"][0], p.stdout


# ---------------------------------------------------------------- expectations
def m_halo(r):
    """The halo's mass inside r (truncated at 2 R_200)."""
    return M200 * mu(np.minimum(r, 2 * R200) / RS) / mu(C)


def rho_halo(r):
    return np.where(r < 2 * R200, M200 / (4 * np.pi * RS**3 * mu(C)) / (r / RS * (1 + r / RS) ** 2),
                    0.0)


R200_EXPECTED = brentq(lambda r: m_halo(r) + RHO_BG * 4 / 3 * np.pi * r**3
                       - 200 * RHO_CRIT * 4 / 3 * np.pi * r**3, 0.5 * R200, 1.5 * R200)
M200_EXPECTED = 200 * RHO_CRIT * 4 / 3 * np.pi * R200_EXPECTED**3
# Sampling noise of M(<R_200): binomial for the halo's particles (fixed totals out to
# 2 R_200), Poisson for the background. The estimate solves M(<R) = 200 rho_c 4/3 pi R^3,
# so d ln M_200 = 3 eps / (3 - s), eps the relative noise of M(<R_200), s = dlnM/dlnR there.
p_in = mu(C) / mu(2 * C)
V200 = 4 / 3 * np.pi * R200**3
var_m = (p_in * (1 - p_in) * (N_DM * M_DM**2 + N_GAS * M_GAS**2)
         + V200 / LP**3 * (N_BG_DM * M_DM**2 + N_BG_GAS * M_GAS**2))
slope = C**2 / ((1 + C) ** 2 * mu(C))
SIGMA_LN_M = 3 * np.sqrt(var_m) / M200 / (3 - slope)


def shell_mean(f, r1, r2, weight=lambda r: rho_halo(r) * r**2):
    num = quad(lambda r: f(r) * weight(r), r1, min(r2, 2 * R200), limit=200)[0]
    return num / quad(weight, r1, min(r2, 2 * R200), limit=200)[0]


def within(d, radius):
    return np.linalg.norm(d, axis=1) < radius


print(f"a = {A}, H = {H:.6g} km/s/Mpc, rho_crit = {RHO_CRIT:.5g} M_sun/Mpc^3; halo: "
      f"M_200 = {M200:.4g}, R_200 = {R200:.5g} Mpc, c = {C}; expected with the background "
      f"M_200 = {M200_EXPECTED:.5g} M_sun, R_200 = {R200_EXPECTED:.5g} Mpc, "
      f"sigma(ln M_200) = {SIGMA_LN_M:.3g}")
check(abs(H_file / H - 1) < 1e-7, f"the real snapshot's H(a) {H_file:.9g} = 100 h a^-3/2 {H:.9g}")
with h5py.File(dm_template, "r") as f:
    c = halo_profiles.read_cosmology(f)
check(abs(halo_profiles.hubble(A, c) / H_file - 1) < 1e-7, "halo_profiles.hubble = the file's H")

# ---------------------------------------------------------------- the gas + DM snapshot
snap = write_snapshot(scratch / "halo.hdf5")
for method, tol in (("shrinking", 0.01), ("fof", 0.02)):
    res, stdout = analyse(snap, ["--centre", method])
    g, prof = res["global"], res["profiles"]
    centre = np.array(res["centre"]["physical_Mpc"])
    off = centre - CENTRE
    off = np.linalg.norm(off - LP * np.round(off / LP))
    print(f"[{method}] {res['centre']['description']}")
    print(f"[{method}] centre off by {off / R200:.4f} R_200; M_200 = {g['M_200']:.5g} "
          f"({(g['M_200'] / M200_EXPECTED - 1) / SIGMA_LN_M:+.2f} sigma), "
          f"R_200 = {g['R_200']:.5g}, "
          f"f_gas = {g['f_gas']:.5f}, T = {g['T_mass_weighted']:.5g} K, "
          f"E_kin/E_th = {g['kinetic_over_thermal']:.5f}, N_dm = {g['N_dm']}, N_gas = {g['N_gas']}")
    check(off < tol * R200, f"[{method}] centre within {tol} R_200 ({off / R200:.4f})")
    check(abs(np.log(g["M_200"] / M200_EXPECTED)) < 4 * SIGMA_LN_M,
          f"[{method}] M_200 within 4 sigma = {4 * SIGMA_LN_M:.3g}")
    check(abs(np.log(g["R_200"] / R200_EXPECTED)) < 4 * SIGMA_LN_M / 3,
          f"[{method}] R_200 within {4 * SIGMA_LN_M / 3:.3g}")
    # Counts about the tool's own centre and R_200 (nearest image): exact.
    dm_off, gas_off = (np.mod(CENTRE + d, LP) - centre for d in (dm_d, gas_d))
    n_dm = within(dm_off - LP * np.round(dm_off / LP), g["R_200"]).sum()
    n_gas = within(gas_off - LP * np.round(gas_off / LP), g["R_200"]).sum()
    check(g["N_dm"] == n_dm and g["N_gas"] == n_gas, f"[{method}] N_dm, N_gas = {n_dm}, {n_gas}")
    for name, off_s, m in (("dm", dm_off, M_DM), ("gas", gas_off, M_GAS)):
        r_s = np.linalg.norm(off_s - LP * np.round(off_s / LP), axis=1)
        inside = m * np.array([(r_s < e).sum() for e in prof["r_outer"]])
        check(np.allclose(prof[f"mass_inside_{name}"], inside, rtol=1e-9),
              f"[{method}] mass_inside_{name}: every particle inside each r_outer, from r = 0")
    n_in = p_in * N_GAS, p_in * N_DM
    sigma_f = F_GAS * (1 - F_GAS) * np.sqrt(1 / n_in[0] + 1 / n_in[1])
    check(abs(g["f_gas"] - F_GAS) < 4 * sigma_f, f"[{method}] f_gas(<R_200) = {F_GAS} "
          f"within 4 sigma = {4 * sigma_f:.3g}")
    check(abs(g["f_gas_over_universal"] - g["f_gas"] / 0.1) < 1e-9,
          f"[{method}] f_gas/(Omega_b/Omega_m)")
    T_in = shell_mean(temperature, 0.0, R200)
    sd_T = np.sqrt(shell_mean(lambda r: temperature(r) ** 2, 0, R200) - T_in**2)
    check(abs(g["T_mass_weighted"] / T_in - 1) < 4 * sd_T / T_in / np.sqrt(n_in[0]),
          f"[{method}] T(<R_200) = {T_in:.5g} K within 4 sigma")
    gas_in = np.arange(len(gas_d)) < N_GAS
    gas_in &= within(gas_d, R200)
    w = gas_w[gas_in] - gas_w[gas_in].mean(0)
    ratio = 0.5 * (w**2).sum() * 1e10 / energy(gas_T[gas_in]).sum()
    check(abs(g["kinetic_over_thermal"] / ratio - 1) < 0.01,
          f"[{method}] E_kin/E_th = the sample's {ratio:.5f} within 1%")

    # Profiles: shells from 0.05 to 1.5 R_200 (complete, many particles).
    r1, r2 = np.array(prof["r_inner"]), np.array(prof["r_outer"])
    shells = np.nonzero((r1 > 0.05 * R200) & (r2 < 1.5 * R200))[0]
    worst = {}
    for i in shells:
        vol = 4 / 3 * np.pi * (r2[i] ** 3 - r1[i] ** 3)
        m_shell = m_halo(r2[i]) - m_halo(r1[i])
        n_gas_exp, n_dm_exp = F_GAS * m_shell / M_GAS, (1 - F_GAS) * m_shell / M_DM
        rho_gas = (F_GAS * m_shell + F_GAS * RHO_BG * vol) / vol
        T = shell_mean(temperature, r1[i], r2[i])
        sd = np.sqrt(shell_mean(lambda r: temperature(r) ** 2, r1[i], r2[i]) - T**2)
        sig_lnT = sd / T / np.sqrt(n_gas_exp)
        sig_lnrho = 1 / np.sqrt(n_gas_exp)
        n_e = 0.5 * (1 + X) * rho_gas * MSUN / MPC**3 / MH
        n_in_gas, n_in_dm = F_GAS * m_halo(r2[i]) / M_GAS, (1 - F_GAS) * m_halo(r2[i]) / M_DM
        tests = {
            "ln T": (np.log(prof["T"][i]), np.log(T), sig_lnT),
            "ln rho_dm": (np.log(prof["density_dm"][i]),
                          np.log((1 - F_GAS) * (m_shell / vol + RHO_BG)), 1 / np.sqrt(n_dm_exp)),
            "ln s": (prof["ln_s"][i], np.log(T / rho_gas ** (2 / 3)),
                     np.hypot(sig_lnT, 2 / 3 * sig_lnrho)),
            "ln K": (np.log(prof["K_keV_cm2"][i]), np.log(KB * T / KEV / n_e ** (2 / 3)),
                     np.hypot(sig_lnT, 2 / 3 * sig_lnrho)),
            "f_gas": (prof["f_gas"][i], F_GAS,
                      F_GAS * (1 - F_GAS) * np.sqrt(1 / n_gas_exp + 1 / n_dm_exp)),
            "f_gas(<r)": (prof["f_gas_inside"][i], F_GAS,
                          F_GAS * (1 - F_GAS) * np.sqrt(1 / n_in_gas + 1 / n_in_dm)),
            "v_r gas": (prof["v_r_gas"][i], 0.0, SIGMA_GAS / np.sqrt(n_gas_exp) + 2.0),
            "v_r dm": (prof["v_r_dm"][i], 0.0, SIGMA_DM / np.sqrt(n_dm_exp) + 2.0),
        }
        for name, (got, want, sigma) in tests.items():
            worst[name] = max(worst.get(name, 0.0), abs(got - want) / sigma)
        s_identity = np.log(prof["T"][i]) - 2 / 3 * np.log(prof["density_gas"][i])
        worst["ln s identity"] = max(worst.get("ln s identity", 0.0),
                                     abs(prof["ln_s"][i] - s_identity) / 1e-12)
    for name, w_sigma in worst.items():
        limit = 1.0 if name == "ln s identity" else 4.0
        check(w_sigma < limit, f"[{method}] {name} in {len(shells)} shells "
              f"(0.05-1.5 R_200): worst {w_sigma:.2f} " + ("x 1e-12" if limit == 1 else "sigma"))
    check("R_200" in stdout and "ln s" in stdout and method in res["centre"]["method"],
          f"[{method}] printed table")

# ---------------------------------------------------------------- dark matter only, the plot
dm_only = write_snapshot(scratch / "halo_dm_only.hdf5", with_gas=False)
res, stdout = analyse(dm_only, ["--r-max", "30"])
check(not res["has_gas"] and "T" not in res["profiles"] and "f_gas" not in res["global"]
      and "T[K]" not in stdout, "dark-matter-only: no gas columns")
beyond = np.array(res["profiles"]["r_outer"]) > 0.5 * LP
check(beyond.any() and all(res["profiles"]["density_dm"][i] is None for i in np.nonzero(beyond)[0]),
      f"shells beyond half the box ({0.5 * LP:g} Mpc) are null")
check(abs(np.log(res["global"]["R_200"] / R200_EXPECTED)) < 0.1, "dark-matter-only: R_200 found")
png = scratch / "halo.png"
p = run_tool([snap, dm_only, "--labels", "gas+DM", "DM only", "--plot", png])
check(p.returncode == 0 and png.exists() and png.stat().st_size > 20000,
      f"--plot writes {png.name} ({p.stderr.strip()[-200:]})")

# ---------------------------------------------------------------- refusals: one line, exit 1
no_dm = write_snapshot(scratch / "no_dm.hdf5", with_dm=False)
(scratch / "text.hdf5").write_text("not a snapshot\n")
uniform = write_snapshot(scratch / "uniform.hdf5", with_gas=False,
                         dm_offsets=rng.uniform(0, LP, dm_d.shape) - CENTRE)
for path, message in ((scratch / "missing.hdf5", "no such file"), (no_dm, "no dark matter"),
                      (scratch / "text.hdf5", "not an HDF5 file"),
                      (gas_template, "no /Cosmology group"), (uniform, "halo not found")):
    p = run_tool([path])
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 1 and len(lines) == 1 and message in lines[0]
          and "Traceback" not in p.stderr, f"{path.name}: exit 1, one line '{message}' "
          f"(rc {p.returncode}: {p.stderr.strip()[-200:]})")

if failures:
    sys.exit(f"{len(failures)} failure(s): " + "; ".join(failures))
print("halo analysis: all checks passed")
