#!/usr/bin/python3
"""SWIFT's users at home: parameter files in SWIFT's format (written here, for SWIFT's
HydroTests set-ups Sod 1D, Sedov 1D and the 2D square test) run with SWIFT's command
line, SWIFT's time steps and neighbour numbers, and the snapshots read the way SWIFT's
plotSolution.py scripts read theirs (h5py, SWIFT's names, BoxSize[0], Time[0]).

The expected time step is derived here from SWIFT's formulas (Gadget2 SPH of SWIFT's
hydro.h: dt = 2 gamma_K C h / v_sig, v_sig = max_j (c_i + c_j) at rest; steps are the
run length over powers of two, SWIFT's timeline.h) with SWIFT's kernel constants, not
from sphs's code.

usage: swift_files.py SPHS WORK_DIR REPO_DIR   (pytest-style test_* functions; run all)"""
import math
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

SPHS, WORK, REPO = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
sys.path.insert(0, str(REPO / "examples" / "common"))
import sphs_analysis  # noqa: E402  (the exact Riemann and Sedov solutions)

GAMMA = 5.0 / 3.0
ETA = 1.2348  # SWIFT's resolution_eta of its HydroTests (48 neighbours, cubic 3D)
CFL = 0.1
SWIFT_CUBIC_GAMMA = {1: 1.732051, 2: 1.778002, 3: 1.825742}  # SWIFT's kernel_hydro.h
UNIT_BALL = {1: 2.0, 2: math.pi, 3: 4.0 * math.pi / 3.0}
# SWIFT's Gadget2 SPH with the cubic spline, its default kernel: sphs's counterpart.
SCHEME = ["-P", "SPH:scheme=classic", "-P", "SPH:kernel=cubic"]

SWIFT_PARAMS = """# SWIFT's format: SWIFT's keys and meanings only
InternalUnitSystem:
  UnitMass_in_cgs:     1
  UnitLength_in_cgs:   1
  UnitVelocity_in_cgs: 1
  UnitCurrent_in_cgs:  1
  UnitTemp_in_cgs:     1
TimeIntegration:
  time_begin: 0.
  time_end:   {time_end}
  dt_min:     1e-9
  dt_max:     1e-2
Snapshots:
  basename:   {name}
  time_first: 0.
  delta_time: {time_end}
{snapshot_extra}Statistics:
  delta_time: 1e-2
SPH:
  resolution_eta:      {eta}
  CFL_condition:       {cfl}
  viscosity_alpha_max: 2.0
  viscosity_alpha_min: 0.1
InitialConditions:
  file_name: ./{name}.hdf5
  periodic:  1
"""


def write_ic(path, box, dim, pos, mass, u, h):
    """A SWIFT makeIC.py-style file: 3-vector BoxSize, SWIFT's plural names."""
    n = len(mass)
    with h5py.File(path, "w") as f:
        hd = f.create_group("Header")
        hd.attrs["BoxSize"] = box
        hd.attrs["NumPart_Total"] = [n, 0, 0, 0, 0, 0]
        hd.attrs["NumPart_Total_HighWord"] = [0] * 6
        hd.attrs["NumPart_ThisFile"] = [n, 0, 0, 0, 0, 0]
        hd.attrs["Time"] = 0.0
        hd.attrs["NumFilesPerSnapshot"] = 1
        hd.attrs["MassTable"] = [0.0] * 6
        hd.attrs["Flag_Entropy_ICs"] = [0] * 6
        hd.attrs["Dimension"] = dim
        g = f.create_group("PartType0")
        g["Coordinates"] = pos
        g["Velocities"] = np.zeros_like(pos)
        g["Masses"] = mass
        g["SmoothingLengths"] = h
        g["InternalEnergies"] = u
        g["ParticleIDs"] = np.arange(1, n + 1, dtype=np.uint64)


def sod_1d(folder):
    """SWIFT's SodShock_1D: (rho, P) = (1, 1) | (0.125, 0.1), equal masses, periodic box 2."""
    n_left = 400
    dx_l, dx_r = 1.0 / n_left, 8.0 / n_left
    x = np.concatenate([(np.arange(n_left) + 0.5) * dx_l, 1.0 + (np.arange(n_left // 8) + 0.5) * dx_r])
    rho = np.where(x < 1.0, 1.0, 0.125)
    p = np.where(x < 1.0, 1.0, 0.1)
    pos = np.zeros((len(x), 3))
    pos[:, 0] = x
    write_ic(folder / "sodShock.hdf5", [2.0, 1.0, 1.0], 1, pos, np.full(len(x), dx_l),
             p / ((GAMMA - 1) * rho), np.where(x < 1.0, dx_l, dx_r) * ETA)


def sedov_1d(folder, n=400):
    """SWIFT's SedovBlast_1D: rho = 1, E = 1 in the two central particles, P ~ 1e-6 elsewhere."""
    dx = 1.0 / n
    x = (np.arange(n) + 0.5) * dx
    u = np.full(n, 1e-6 / ((GAMMA - 1) * 1.0))
    centre = np.argsort(np.abs(x - 0.5))[:2]
    u[centre] = 1.0 / (2 * dx)
    pos = np.zeros((n, 3))
    pos[:, 0] = x
    write_ic(folder / "sedov.hdf5", [1.0, 1.0, 1.0], 1, pos, np.full(n, dx), u, np.full(n, ETA * dx))


def square_2d(folder, side=32):
    """SWIFT's SquareTest_2D on one lattice: rho = 4 in [0.25, 0.75]^2, 1 outside, P = 2.5."""
    dx = 1.0 / side
    i = np.arange(side * side)
    pos = np.zeros((side * side, 3))
    pos[:, 0] = (i % side + 0.5) * dx
    pos[:, 1] = (i // side + 0.5) * dx
    inside = (np.abs(pos[:, 0] - 0.5) < 0.25) & (np.abs(pos[:, 1] - 0.5) < 0.25)
    rho = np.where(inside, 4.0, 1.0)
    write_ic(folder / "square.hdf5", [1.0, 1.0, 1.0], 2, pos, rho * dx * dx,
             2.5 / ((GAMMA - 1) * rho), np.full(len(rho), ETA * dx))


def run(folder, *args):
    p = subprocess.run([SPHS, *args], cwd=folder, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, f"sphs {' '.join(args)}: rc {p.returncode}\n{p.stderr}"
    return p.stdout


def setup(name, make, time_end, snapshot_extra=""):
    folder = WORK / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    make(folder)
    (folder / f"{name}.yml").write_text(SWIFT_PARAMS.format(
        time_end=time_end, name=name, eta=ETA, cfl=CFL, snapshot_extra=snapshot_extra))
    return folder


def first_step_dt(stdout):
    """dt of step 1 in the step log (conventions.md "Logs")."""
    for line in stdout.splitlines():
        cols = line.split()
        if len(cols) == 7 and cols[0] == "1":
            return float(cols[2])
    raise AssertionError("no step 1 in the log:\n" + stdout)


def swift_expected_dt(snapshot, dim, time_end, dt_max=1e-2):
    """SWIFT's first step: min_i 2 gamma_K C h_i / v_sig,i, then SWIFT's time line."""
    with h5py.File(snapshot, "r") as f:
        box = f["Header"].attrs["BoxSize"][:dim]
        g = f["PartType0"]
        x = g["Coordinates"][:, :dim]
        h = g["SmoothingLengths"][:]
        c = np.sqrt(GAMMA * g["Pressures"][:] / g["Densities"][:])
    H = SWIFT_CUBIC_GAMMA[dim] * h
    d = x[:, None, :] - x[None, :, :]
    d -= box * np.round(d / box)  # periodic images
    r = np.sqrt((d * d).sum(axis=2))
    near = r < np.maximum(H[:, None], H[None, :])  # SWIFT's symmetric force loop
    v_sig = np.where(near, c[:, None] + c[None, :], 0.0).max(axis=1)
    dt = min((2 * SWIFT_CUBIC_GAMMA[dim] * CFL * h / v_sig).min(), dt_max)
    k = math.ceil(math.log2(time_end / dt))
    return time_end / 2**k, dt / (time_end / 2**k)


def check_swift_run(name, dim, time_end):
    folder = WORK / name
    plan = run(folder, "--hydro", "--limiter", "--threads=1", "--dry-run", f"{name}.yml", *SCHEME)
    n_plan = float(next(l for l in plan.splitlines() if l.startswith("neighbours:")).split()[1])
    n_swift = UNIT_BALL[dim] * (SWIFT_CUBIC_GAMMA[dim] * ETA) ** dim
    assert abs(n_plan / n_swift - 1) < 1e-5, (name, n_plan, n_swift)
    out = run(folder, "--hydro", "--limiter", "--threads=2", f"{name}.yml", *SCHEME)
    # SWIFT's default Snapshots:subdir: the run's own folder.
    first = folder / f"{name}_0000.hdf5"
    assert first.is_file(), sorted(p.name for p in folder.iterdir())
    expected, margin = swift_expected_dt(first, dim, time_end)
    got = first_step_dt(out)
    print(f"{name}: neighbours {n_plan:.6g} (SWIFT {n_swift:.6g}); first dt {got:.5e}, SWIFT's "
          f"{expected:.5e} (continuous dt = {margin:.3f} x the bin)")
    assert 1.02 < margin < 1.98, f"{name}: the set-up sits on a bin edge ({margin})"
    assert abs(got / expected - 1) < 1e-4, (name, got, expected)
    return folder


def resolution(snapshot, dim, spacing_of):
    """SWIFT's eta = h / mean spacing in the lattice's interior."""
    with h5py.File(snapshot, "r") as f:
        x = f["PartType0/Coordinates"][:, :dim]
        h = f["PartType0/SmoothingLengths"][:]
    ratio = h / (ETA * spacing_of(x))
    return np.nanmedian(ratio)


def plot_solution_style_header(f):
    """What SWIFT's plotSolution.py scripts read first."""
    box_size = f["/Header"].attrs["BoxSize"][0]
    time = f["/Header"].attrs["Time"][0]
    scheme = str(f["/HydroScheme"].attrs["Scheme"])
    kernel = str(f["/HydroScheme"].attrs["Kernel function"])
    neighbours = f["/HydroScheme"].attrs["Kernel target N_ngb"][0]
    eta = f["/HydroScheme"].attrs["Kernel eta"][0]
    git = str(f["Code"].attrs["Git Revision"])
    assert f["Code"].attrs["Code"] in (b"sphs", "sphs")
    assert len(f["/Header"].attrs["BoxSize"]) == 3
    assert git and scheme and kernel
    return box_size, time, neighbours, eta


def check_one_copy(f):
    """SWIFT's names are the same datasets, not copies; SmoothingLengths is SWIFT's h."""
    g = f["PartType0"]
    for gadget, swift in (("Density", "Densities"), ("Pressure", "Pressures"),
                          ("InternalEnergy", "InternalEnergies"), ("Entropy", "Entropies"),
                          ("Acceleration", "Accelerations")):
        assert g[swift] == g[gadget], f"{swift} is not {gadget}"
    gamma_k = f["HydroScheme"].attrs["Kernel gamma"][0]
    np.testing.assert_allclose(g["SmoothingLengths"][:] * gamma_k, g["SmoothingLength"][:], rtol=1e-14)


# ---------------------------------------------------------------------------- tests
def test_sod_1d():
    folder = setup("sodShock", sod_1d, 0.2)
    check_swift_run("sodShock", 1, 0.2)
    eta = resolution(folder / "sodShock_0000.hdf5", 1,
                     lambda x: np.where(np.abs(x[:, 0] - 0.5) < 0.3, 1 / 400, np.nan))
    print(f"sodShock: h / (eta dx) = {eta:.4f} in the left state's interior")
    assert abs(eta - 1) < 0.03, eta
    with h5py.File(folder / "sodShock_0001.hdf5", "r") as f:
        box_size, time, neighbours, eta_file = plot_solution_style_header(f)
        check_one_copy(f)
        x = f["/PartType0/Coordinates"][:, 0]
        rho = f["/PartType0/Densities"][:]
        P = f["/PartType0/Pressures"][:]
        u = f["/PartType0/InternalEnergies"][:]
        S = f["/PartType0/Entropies"][:]
    assert box_size == 2.0 and abs(time - 0.2) < 1e-12 and abs(eta_file - ETA) < 1e-6, eta_file
    np.testing.assert_allclose(P, (GAMMA - 1) * rho * u, rtol=1e-10)
    np.testing.assert_allclose(S, P / rho**GAMMA, rtol=1e-10)
    sel = np.abs(x - 1.0) < 0.4  # around the interface at x = 1, away from the other one
    rho_s, _, p_s = sphs_analysis.riemann_sample((x[sel] - 1.0) / time, (1.0, 0.0, 1.0),
                                                 (0.125, 0.0, 0.1), GAMMA)
    l1_rho = np.mean(np.abs(rho[sel] - rho_s)) / np.mean(rho_s)
    l1_p = np.mean(np.abs(P[sel] - p_s)) / np.mean(p_s)
    print(f"sodShock: L1(rho) = {l1_rho:.4f}, L1(P) = {l1_p:.4f} relative, N_ngb {neighbours:.4f}")
    assert l1_rho < 0.05 and l1_p < 0.05, (l1_rho, l1_p)


def test_sedov_1d():
    times = "# Time\n0.\n0.01\n0.02\n"
    folder = setup("sedov", sedov_1d, 0.02,
                   snapshot_extra="  output_list_on: 1\n  output_list: times.txt\n")
    (folder / "times.txt").write_text(times)
    check_swift_run("sedov", 1, 0.02)
    names = sorted(p.name for p in folder.glob("sedov_*.hdf5"))
    assert names == ["sedov_0000.hdf5", "sedov_0001.hdf5", "sedov_0002.hdf5"], names
    with h5py.File(folder / "sedov_0002.hdf5", "r") as f:
        box_size, time, _, _ = plot_solution_style_header(f)
        check_one_copy(f)
        r = np.abs(f["/PartType0/Coordinates"][:, 0] - 0.5 * box_size)
        rho = f["/PartType0/Densities"][:]
    _, _, _, R = sphs_analysis.sedov_solution(np.array([0.1]), time, 1, GAMMA, energy=1.0)
    r_peak = r[np.argmax(rho)]
    print(f"sedov: t = {time:.4f}, density peak at r = {r_peak:.4f}, Sedov shock R = {R:.4f}")
    assert abs(time - 0.02) < 1e-12
    assert abs(r_peak - R) < 0.1 * R, (r_peak, R)


def test_square_2d():
    folder = setup("square", square_2d, 0.1)
    check_swift_run("square", 2, 0.1)
    with h5py.File(folder / "square_0001.hdf5", "r") as f:
        box_size, time, _, _ = plot_solution_style_header(f)
        box_y = f["/Header"].attrs["BoxSize"][1]
        check_one_copy(f)
        pos = f["/PartType0/Coordinates"][:, :2]
        rho = f["/PartType0/Densities"][:]
        P = f["/PartType0/Pressures"][:]
    core = (np.abs(pos[:, 0] - 0.5 * box_size) < 0.15) & (np.abs(pos[:, 1] - 0.5 * box_y) < 0.15)
    far = (np.abs(pos[:, 0] - 0.5 * box_size) > 0.4) & (np.abs(pos[:, 1] - 0.5 * box_y) > 0.4)
    print(f"square: t = {time:.3f}, rho core {np.median(rho[core]):.3f} (4), outside "
          f"{np.median(rho[far]):.3f} (1), P {np.median(P):.3f} (2.5)")
    assert abs(np.median(rho[core]) / 4 - 1) < 0.05 and abs(np.median(rho[far]) - 1) < 0.05
    assert abs(np.median(P) / 2.5 - 1) < 0.05


def test_flags_that_contradict_the_file():
    folder = WORK / "sodShock"
    for flags, message in ((["--self-gravity"], "--self-gravity: "),
                           (["--cosmology"], "has no Cosmology section"),
                           (["--cooling"], "has no Cooling section with a model"),
                           (["--limiter", "-P", "TimeIntegration:limiter=false"],
                            "--limiter: contradicts")):
        p = subprocess.run([SPHS, *flags, "sodShock.yml"], cwd=folder, capture_output=True,
                           text=True, timeout=60)
        assert p.returncode == 1 and message in p.stderr and p.stderr.count("\n") == 1, p.stderr


if __name__ == "__main__":
    failed = 0
    for name, test in list(globals().items()):
        if name.startswith("test_") and callable(test):
            try:
                test()
                print(f"PASS {name}")
            except Exception as e:  # report every test, fail at the end
                failed += 1
                print(f"FAIL {name}: {type(e).__name__}: {e}")
    sys.exit(1 if failed else 0)
