#!/usr/bin/python3
"""Catalogue of bad inputs run through the real `sphs` command line (the
bad-input catalogue). One row of CASES per case; a new case is one line.

For every row and every command of the row, in a fresh run folder (the working
directory of sphs; the parameter file, the IC file and any earlier outputs live
there):
  * exit status as in the row (1 = input or run error; a signal is a failure),
  * stderr is exactly one line, "sphs: error: ...", holding every expected
    substring (the file, the Section:key, the particle id and field),
  * the run folder is as it was: no new file or folder (no snapshot, no
    used_parameters.yml, no statistics.txt, no hidden .partial file) and every
    file that was there has the same bytes and modification time,
  * it finishes within TIMEOUT seconds (a hang is a failure).
Rows marked xfail=... are known sphs bugs: they are run and reported as XFAIL;
one that starts passing is an XPASS and fails the test, so the mark gets removed.

usage: bad_inputs.py SPHS SCRATCH_DIR [-k SUBSTRING] [-v]
"""
import argparse
import hashlib
import os
import resource
import shutil
import signal
import subprocess
import sys
import zlib
from pathlib import Path

import h5py
import numpy as np

TIMEOUT = 60  # seconds per sphs invocation

P = "params.yml"
CHECK = ("check", P, "--threads", "1")
RUN = ("run", P, "--threads", "1", "--steps", "1")
BOTH = (CHECK, RUN)

# --- inputs ------------------------------------------------------------------
GOOD_PARAMS = "InitialConditions: {file_name: ic.hdf5, periodic: true}\nTimeIntegration: {time_end: 0.1}\n"


def lattice(side=4, dim=3):
    """Header attributes and /PartType0 datasets of a valid GADGET-layout cube:
    side^dim particles on a lattice in the unit box, ids 1..N."""
    n = side**dim
    i = np.arange(n)
    pos = np.zeros((n, 3))
    for d in range(dim):
        pos[:, d] = (i // side**d % side + 0.5) / side
    header = {"BoxSize": 1.0, "Dimension": dim, "NumPart_ThisFile": [n, 0, 0, 0, 0, 0],
              "NumPart_Total": [n, 0, 0, 0, 0, 0], "MassTable": [0.0] * 6,
              "Flag_Entropy_ICs": [0] * 6}
    data = {"Coordinates": pos, "Velocities": np.zeros((n, 3)), "Masses": np.full(n, 1.0 / n),
            "ParticleIDs": np.arange(1, n + 1, dtype=np.int64), "InternalEnergy": np.ones(n),
            "SmoothingLength": np.full(n, 2.0 / side)}
    return header, data


def write_ic(path, header, data):
    dark_matter = data.pop("_PartType1", None)
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        for k, v in header.items():
            h.attrs[k] = v
        if dark_matter is not None:
            g = f.create_group("PartType1")
            for k, v in dark_matter.items():
                g.create_dataset(k, data=v)
        if not data:
            return  # no /PartType0 at all
        g = f.create_group("PartType0")
        for k, v in data.items():
            g.create_dataset(k, data=v)


def dark_matter(n=8, edit=None):
    """Edit: n dark matter particles (/PartType1, ids 1001..1000+n, inside the unit box),
    then edit(datasets) on them."""
    def add(h, d):
        dm = {"Coordinates": np.full((n, 3), 0.3) + 0.05 * np.arange(n)[:, None],
              "Velocities": np.ones((n, 3)), "Masses": np.full(n, 0.01),
              "ParticleIDs": np.arange(1001, 1001 + n, dtype=np.int64)}
        if edit:
            edit(dm)
        d["_PartType1"] = dm
        for key in ("NumPart_ThisFile", "NumPart_Total"):
            h[key] = [h[key][0], n, 0, 0, 0, 0]
    return add


def dm_set(name, index, value):
    def edit(dm):
        dm[name][index] = value
    return edit


# Edits of (header, data) before writing; particle index i has id i + 1.
def setv(name, index, value):
    def edit(h, d):
        d[name] = d[name].astype(float) if name != "ParticleIDs" else d[name]
        d[name][index] = value
    return edit


def copyrow(name, dst, src):
    def edit(h, d):
        d[name][dst] = d[name][src]
    return edit


def drop(name):
    return lambda h, d: d.pop(name)


def put(name, fn):  # replace a dataset by fn(old array)
    def edit(h, d):
        d[name] = fn(d[name])
    return edit


def hattr(name, value):
    def edit(h, d):
        h[name] = value
    return edit


def ic(*edits, periodic=True, keys="", extra="", side=4, dim=3):
    """Maker: params.yml reading ic.hdf5 (a lattice with `edits` applied); `keys` go
    into the InitialConditions section, `extra` lines after the parameters."""
    def make(run):
        header, data = lattice(side, dim)
        for e in edits:
            e(header, data)
        write_ic(run / "ic.hdf5", header, data)
        (run / P).write_text("InitialConditions: {file_name: ic.hdf5, periodic: %s%s}\n"
                             "TimeIntegration: {time_end: 0.1}\n%s"
                             % ("true" if periodic else "false", keys and ", " + keys, extra))
    return make


def ic_bytes(fn):
    """Maker: params.yml reading ic.hdf5 whose bytes are fn(bytes of a valid IC file)."""
    def make(run):
        ic()(run)
        f = run / "ic.hdf5"
        f.write_bytes(fn(f.read_bytes()))
    return make


def params(text):
    """Maker: params.yml holding `text`, beside a valid ic.hdf5."""
    def make(run):
        ic()(run)
        (run / P).write_text(text)
    return make


def plus(*makers):
    def make(run):
        for m in makers:
            m(run)
    return make


def regular_file(name):  # a regular FILE where sphs wants a folder (root ignores mode bits)
    return lambda run: (run / name).write_text("I am a file, not a folder\n")


def earlier_outputs(run):
    """Outputs of an earlier run at the places sphs writes to (Snapshots:subdir defaults to
    the run folder itself, as SWIFT's): must stay untouched."""
    (run / "snapshot_0000.hdf5").write_bytes(b"earlier snapshot\n")
    (run / "snapshot_0000.xmf").write_text("earlier xdmf\n")
    (run / "used_parameters.yml").write_text("# earlier run\n")
    (run / "statistics.txt").write_text("# earlier statistics\n")


def file_size_limit(nbytes):
    """preexec_fn: every file sphs writes is capped at nbytes (a disk that fills);
    SIGXFSZ ignored so that the write fails with EFBIG instead of killing sphs."""
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, nbytes))
    return limit


SPHS = None  # the binary under test (set by main), for makers that run it


def checkpointed(*edits, make=None):
    """Maker: a valid run folder (ic() unless `make`) in which sphs has run 2 steps with
    Restarts:enable, leaving restart/sphs.rst; then each edit(run folder) is applied."""
    def maker(run):
        (make or ic())(run)
        subprocess.run([SPHS, "run", P, "--threads", "1", "--steps", "2", "-P", "Restarts:enable=true"],
                       cwd=run, check=True, capture_output=True, timeout=TIMEOUT)
        for e in edits:
            e(run)
    return maker


RST = "restart/sphs.rst"


def rst_bytes(fn):  # replace the checkpoint's bytes by fn(bytes)
    def edit(run):
        f = run / RST
        f.write_bytes(fn(f.read_bytes()))
    return edit


def flip(offset_fraction):
    def fn(b):
        b = bytearray(b)
        b[int(len(b) * offset_fraction)] ^= 0x04
        return bytes(b)
    return fn


def format_version(v):
    """The header of restart_file.hpp with another format version and a consistent header CRC."""
    def fn(b):
        head = bytearray(b[:40])
        head[8:12] = v.to_bytes(4, sys.byteorder)
        head[32:36] = zlib.crc32(bytes(head[:32])).to_bytes(4, sys.byteorder)
        return bytes(head) + b[40:]
    return fn


def new_ic(side):  # the IC file replaced by one with side^3 particles
    return lambda run: write_ic(run / "ic.hdf5", *lattice(side))


def C(name, make, commands, expect, rc=1, xfail=None, may_change=(), absent=(), preexec=None,
      stdout=None):
    """One case. commands: one argument tuple or a tuple of them (each run in its own
    fresh folder). expect: substring or tuple of substrings of the one stderr line
    (None with rc=0: stderr must be empty). may_change: run-folder paths the command
    may create or rewrite. absent: paths that must not exist afterwards."""
    if isinstance(commands[0], str):
        commands = (commands,)
    if isinstance(expect, str):
        expect = (expect,)
    return dict(name=name, make=make, commands=commands, expect=expect or (), rc=rc,
                xfail=xfail, may_change=set(may_change), absent=absent, preexec=preexec,
                stdout=stdout)


def restart(*extra):
    return ("run", P, "--threads", "1", "--restart", "restart") + extra


RUN_OUTPUTS = ("snapshot_0000.hdf5", "snapshot_0000.xmf",
               "used_parameters.yml", "statistics.txt")
SNAP = "snapshot_0000.hdf5"
PARTIAL = ".snapshot_0000.hdf5.partial"
NAN, INF = float("nan"), float("inf")

# fmt: off
CASES = [
    # --- baselines: the harness must see a valid run succeed --------------------------------
    C("valid_check", ic(), CHECK, None, rc=0, stdout="particles: 64"),
    C("valid_run", ic(), RUN, None, rc=0, may_change=RUN_OUTPUTS, stdout="snapshot 0 at t = 0"),
    C("valid_outside_periodic_box_wraps", ic(setv("Coordinates", (3, 0), 1.25)), CHECK, None, rc=0),
    # Schema: InitialConditions:dimension "0 = the file's Header/Dimension".
    C("valid_2d_file_default_dimension", ic(side=8, dim=2), CHECK, None, rc=0),
    C("valid_2d_file_dimension_2", ic(side=8, dim=2, keys="dimension: 2"), CHECK, None, rc=0),

    # --- parameter files ----------------------------------------------------------------------
    C("params_missing_file", ic(), (("check", "nosuch.yml"), ("run", "nosuch.yml")), "nosuch.yml: parameter file not found"),
    C("params_empty_file", params(""), BOTH, "params.yml: parameter file is empty"),
    C("params_only_comments", params("# nothing here\n\n"), BOTH, "params.yml: parameter file is empty"),
    C("params_yaml_syntax", params(GOOD_PARAMS + "SPH:\n  scheme: sphs\n   kernel: cubic\n"), BOTH, "params.yml:5: YAML syntax error"),
    C("params_yaml_unclosed_brace", params("InitialConditions: {file_name: ic.hdf5\nTimeIntegration: {time_end: 0.1}\n"), BOTH, ("params.yml:", "YAML syntax error")),
    C("params_unknown_key", params(GOOD_PARAMS + "SPH: {kernal: cubic}\n"), BOTH, "params.yml:3: unknown parameter SPH:kernal (did you mean SPH:kernel?)"),
    C("params_unknown_section", params(GOOD_PARAMS + "Hydro: {scheme: sphs}\n"), BOTH, ("params.yml:3: unknown section 'Hydro'", "sphs's sections: MetaData, InternalUnitSystem")),
    C("params_wrong_type_real", params(GOOD_PARAMS + "SPH: {CFL_condition: fast}\n"), BOTH, "params.yml:3: SPH:CFL_condition: expected a real number, got 'fast'"),
    C("params_wrong_type_bool", params(GOOD_PARAMS + "SPH: {balsara: maybe}\n"), BOTH, ("params.yml:3: SPH:balsara", "maybe")),
    C("params_wrong_type_map", params(GOOD_PARAMS + "SPH: cubic\n"), BOTH, ("params.yml:3", "SPH")),
    C("params_out_of_range", params(GOOD_PARAMS + "SPH: {CFL_condition: 1.5}\n"), BOTH, "params.yml:3: SPH:CFL_condition: 1.5 is out of range"),
    C("params_bad_choice", params(GOOD_PARAMS + "SPH: {kernel: gauss}\n"), BOTH, ("params.yml:3: SPH:kernel: 'gauss' is not an allowed value")),
    C("params_missing_required", params("InitialConditions: {file_name: ic.hdf5}\n"), BOTH, ("params.yml", "missing required parameter TimeIntegration:time_end")),
    C("params_bad_override", ic(), (CHECK + ("-P", "SPH:kernal=cubic"), RUN + ("-P", "SPH:kernal=cubic")), ("-P SPH:kernal=cubic", "unknown parameter SPH:kernal", "did you mean SPH:kernel?")),
    C("params_time_end_equals_begin", params(GOOD_PARAMS.replace("time_end: 0.1", "time_begin: 0.1, time_end: 0.1")), BOTH, ("params.yml:2: TimeIntegration:time_end", "must be later than TimeIntegration:time_begin")),
    C("params_time_end_before_begin", params(GOOD_PARAMS.replace("time_end: 0.1", "time_begin: 1, time_end: 0.1")), BOTH, ("params.yml:2: TimeIntegration:time_end", "must be later than TimeIntegration:time_begin")),
    C("params_dt_min_above_dt_max", params(GOOD_PARAMS.replace("time_end: 0.1", "time_end: 0.1, dt_min: 0.01, dt_max: 0.001")), BOTH, ("params.yml:2: TimeIntegration:dt_min", "TimeIntegration:dt_max")),
    C("params_file_and_scene", params(GOOD_PARAMS + "Scene: {name: uniform_box}\n"), BOTH, ("params.yml:1: InitialConditions:file_name", "not both")),
    C("scene_plummer_one_particle", params("Scene: {name: plummer_3d, particles: 1}\nTimeIntegration: {time_end: 0.1}\n"), BOTH, "params.yml:1: Scene:particles: 1 is out of range"),
    C("scene_cold_collapse_virial_ratio_one", params("Scene: {name: cold_collapse_3d, virial_ratio: 1}\nTimeIntegration: {time_end: 0.1}\n"), BOTH, "params.yml:1: Scene:virial_ratio: 1 is out of range"),
    C("scene_evrard_box_too_small", params("Scene: {name: evrard_3d, box_size: 1.5}\nTimeIntegration: {time_end: 0.1}\n"), BOTH, "Scene:box_size: 1.5 does not hold the system (diameter 2)"),
    C("osph_point_blast_refused", params("Scene: {name: sedov_1d, dimension: 1, particles_per_side: 101}\nSPH: {scheme: osph}\nTimeIntegration: {time_end: 0.1}\n"), BOTH, ("SPH:scheme osph: the initial pressures span a factor", "use SPH:scheme sphs or classic")),
    C("params_no_ic_source", params("TimeIntegration: {time_end: 0.1}\n"), BOTH, "params.yml: no initial conditions: give InitialConditions:file_name or Scene:name"),
    C("params_neighbours_and_eta", params(GOOD_PARAMS + "SPH: {neighbours: 50, resolution_eta: 1.2}\n"), BOTH, ("params.yml:3: SPH:resolution_eta", "not both")),
    C("params_ic_file_missing", params(GOOD_PARAMS.replace("ic.hdf5", "nosuch.hdf5")), BOTH, ("nosuch.hdf5", "cannot open initial conditions file")),

    # --- radiative cooling (section Cooling) ----------------------------------------------------
    C("valid_cooling_check", params(GOOD_PARAMS + "Cooling: {model: constant_lambda, lambda_nH2_cgs: 1e-22}\n"), CHECK, None, rc=0, stdout="modules: hydro cooling"),
    C("cooling_negative_lambda", params(GOOD_PARAMS + "Cooling: {model: constant_lambda, lambda_nH2_cgs: -1e-22}\n"), BOTH, "params.yml:3: Cooling:lambda_nH2_cgs: -1e-22 is out of range"),
    C("cooling_unknown_model", params(GOOD_PARAMS + "Cooling: {model: eagle}\n"), BOTH, "params.yml:3: Cooling:model: 'eagle' is not an allowed value"),
    C("cooling_negative_minimum_temperature", params(GOOD_PARAMS + "Cooling: {model: primordial_cie, minimum_temperature: -10}\n"), BOTH, "params.yml:3: Cooling:minimum_temperature: -10 is out of range"),
    C("cooling_without_model", params(GOOD_PARAMS + "Cooling: {H_mass_fraction: 0.7}\n"), BOTH, "missing required parameter Cooling:model"),
    C("cooling_lambda_missing", params(GOOD_PARAMS + "Cooling: {model: constant_lambda}\n"), BOTH, "params.yml:3: Cooling:model: constant_lambda needs Cooling:lambda_nH2_cgs"),
    C("cooling_hydrogen_fraction_zero", params(GOOD_PARAMS + "Cooling: {model: primordial_cie, H_mass_fraction: 0}\n"), BOTH, "params.yml:3: Cooling:H_mass_fraction: 0 is out of range"),
    C("cooling_isothermal_gas", params(GOOD_PARAMS + "EoS: {type: isothermal, isothermal_internal_energy: 1}\nCooling: {model: primordial_cie}\n"), BOTH, "Cooling:model: cooling needs EoS:type ideal_gas"),
    C("cooling_2d_run", ic(side=8, dim=2, extra="Cooling: {model: primordial_cie}\n"), BOTH, "Cooling: radiative cooling needs a 3D run (this one is 2D"),
    C("cooling_swift_section", params(GOOD_PARAMS + "LambdaCooling: {lambda_nH2_cgs: 1e-22}\n"), BOTH, "params.yml:3: LambdaCooling: not supported by sphs (its keys are section Cooling's, with Cooling:model: constant_lambda)"),

    # --- initial-condition files (ic.hdf5 is a 4x4x4 lattice; index i has id i + 1) -----------
    C("ic_not_hdf5", plus(ic(), lambda run: (run / "ic.hdf5").write_text("x y z\n0 0 0\n")), BOTH, "ic.hdf5: not an HDF5 file"),
    C("ic_truncated", ic_bytes(lambda b: b[:len(b) // 2]), BOTH, ("ic.hdf5: ", "truncated")),
    C("ic_empty_file", ic_bytes(lambda b: b""), BOTH, "ic.hdf5: not an HDF5 file"),
    C("ic_missing_box_size", ic(lambda h, d: h.pop("BoxSize")), BOTH, "ic.hdf5: missing attribute Header/BoxSize"),
    C("ic_missing_parttype0", ic(lambda h, d: d.clear()), BOTH, "ic.hdf5: missing group /PartType0"),
    C("ic_missing_coordinates", ic(drop("Coordinates")), BOTH, "ic.hdf5: missing dataset /PartType0/Coordinates"),
    C("ic_missing_velocities", ic(drop("Velocities")), BOTH, "ic.hdf5: missing dataset /PartType0/Velocities"),
    C("ic_missing_ids", ic(drop("ParticleIDs")), BOTH, "ic.hdf5: missing dataset /PartType0/ParticleIDs"),
    C("ic_missing_internal_energy", ic(drop("InternalEnergy")), BOTH, "ic.hdf5: missing dataset /PartType0/InternalEnergy"),
    C("ic_missing_masses_no_table", ic(drop("Masses")), BOTH, "ic.hdf5: missing dataset /PartType0/Masses"),
    C("ic_coordinates_n_by_2", ic(put("Coordinates", lambda a: a[:, :2])), BOTH, "ic.hdf5: dataset /PartType0/Coordinates has shape (64, 2), expected (N, 3)"),
    C("ic_masses_n_by_3", ic(put("Masses", lambda a: np.stack([a, a, a], axis=1))), BOTH, "ic.hdf5: dataset /PartType0/Masses has shape (64, 3), expected (N)"),
    C("ic_dataset_shorter_than_numpart", ic(put("Masses", lambda a: a[:-1])), BOTH, "ic.hdf5: dataset /PartType0/Masses has 63 rows but Header/NumPart_ThisFile[0] = 64"),
    C("ic_numpart_larger_than_datasets", ic(hattr("NumPart_ThisFile", [65, 0, 0, 0, 0, 0]), hattr("NumPart_Total", [65, 0, 0, 0, 0, 0])), BOTH, ("ic.hdf5: dataset /PartType0/Coordinates has 64 rows", "NumPart_ThisFile[0] = 65")),
    C("ic_numpart_this_file_vs_total", ic(hattr("NumPart_Total", [128, 0, 0, 0, 0, 0])), BOTH, ("ic.hdf5: Header/NumPart_ThisFile[0] = 64 differs from Header/NumPart_Total[0] = 128")),
    C("ic_nan_coordinate", ic(setv("Coordinates", (3, 1), NAN)), BOTH, "ic.hdf5: particle id 4: Coordinates[1] = nan (NaN or Inf)"),
    C("ic_inf_velocity", ic(setv("Velocities", (9, 2), INF)), BOTH, "ic.hdf5: particle id 10: Velocities[2] = inf (NaN or Inf)"),
    C("ic_nan_internal_energy", ic(setv("InternalEnergy", 5, NAN)), BOTH, "ic.hdf5: particle id 6: InternalEnergy = nan (NaN or Inf)"),
    C("ic_mass_zero", ic(setv("Masses", 7, 0.0)), BOTH, "ic.hdf5: particle id 8: Masses = 0 (must be > 0)"),
    C("ic_mass_negative", ic(setv("Masses", 7, -1.0)), BOTH, "ic.hdf5: particle id 8: Masses = -1 (must be > 0)"),
    C("ic_internal_energy_negative", ic(setv("InternalEnergy", 11, -0.5)), BOTH, "ic.hdf5: particle id 12: InternalEnergy = -0.5 (must be >= 0)"),
    C("ic_outside_closed_box", ic(setv("Coordinates", (3, 0), 1.25), periodic=False), BOTH, "ic.hdf5: particle id 4: Coordinates[0] = 1.25 outside the non-periodic box [0, 1)"),
    C("ic_negative_coordinate_closed_box", ic(setv("Coordinates", (20, 2), -0.1), periodic=False), BOTH, "ic.hdf5: particle id 21: Coordinates[2] = -0.1 outside the non-periodic box [0, 1)"),
    C("ic_duplicate_ids", ic(setv("ParticleIDs", 5, 3)), BOTH, "ic.hdf5: particle id 3: ParticleIDs duplicated"),
    C("ic_coincident_particles", ic(copyrow("Coordinates", 5, 2)), BOTH, ("ic.hdf5: particle id ", "Coordinates coincide with particle id ")),
    C("ic_2d_file_3d_run", ic(side=8, dim=2, keys="dimension: 3"), BOTH, "ic.hdf5: Header/Dimension = 2 but the run is 3D"),
    C("ic_3d_file_2d_run", ic(keys="dimension: 2"), BOTH, "ic.hdf5: Header/Dimension = 3 but the run is 2D"),
    C("ic_bad_dimension_attribute", ic(hattr("Dimension", 4)), BOTH, "ic.hdf5: attribute Header/Dimension is not one integer 1, 2 or 3"),
    C("valid_dark_matter_check", ic(dark_matter()), CHECK, None, rc=0, stdout="particles: 64 gas, 8 dark matter"),
    C("ic_dm_missing_coordinates", ic(dark_matter(edit=lambda dm: dm.pop("Coordinates"))), BOTH, "ic.hdf5: missing dataset /PartType1/Coordinates"),
    C("ic_dm_missing_masses_no_table", ic(dark_matter(edit=lambda dm: dm.pop("Masses"))), BOTH, "ic.hdf5: missing dataset /PartType1/Masses (and Header/MassTable[1] is not > 0)"),
    C("ic_dm_nan_velocity", ic(dark_matter(edit=dm_set("Velocities", (2, 0), NAN))), BOTH, "ic.hdf5: dark matter particle id 1003: Velocities[0] = nan (NaN or Inf)"),
    C("ic_dm_mass_negative", ic(dark_matter(edit=dm_set("Masses", 1, -1.0))), BOTH, "ic.hdf5: dark matter particle id 1002: Masses = -1 (must be > 0)"),
    C("ic_dm_id_shared_with_gas", ic(dark_matter(edit=dm_set("ParticleIDs", 4, 5))), BOTH, "ic.hdf5: particle id 5: ParticleIDs duplicated"),
    C("ic_dm_outside_closed_box", ic(dark_matter(edit=dm_set("Coordinates", (0, 1), 2.0)), periodic=False), BOTH, "ic.hdf5: dark matter particle id 1001: Coordinates[1] = 2 outside the non-periodic box [0, 1)"),
    C("ic_stars_refused", ic(hattr("NumPart_ThisFile", [64, 0, 0, 0, 3, 0]), hattr("NumPart_Total", [64, 0, 0, 0, 3, 0])), BOTH, "ic.hdf5: Header/NumPart_ThisFile[4] = 3 (stars): sphs reads gas (PartType0) and dark matter (PartType1) only"),
    C("ic_error_earlier_outputs_untouched", plus(ic(setv("Coordinates", (3, 1), NAN)), earlier_outputs), BOTH, "ic.hdf5: particle id 4: Coordinates[1] = nan"),

    # --- output ---------------------------------------------------------------------------------
    C("output_subdir_below_a_file", plus(ic(extra="Snapshots: {subdir: blocker/out}\n"), regular_file("blocker")), RUN, ("params.yml:3: Snapshots:subdir", "blocker is not a folder")),
    C("output_subdir_is_a_file", plus(ic(extra="Snapshots: {subdir: blocker}\n"), regular_file("blocker")), RUN, ("params.yml:3: Snapshots:subdir", "blocker is not a folder")),
    C("output_restart_subdir_is_a_file", plus(ic(extra="Restarts: {enable: true, subdir: blocker}\n"), regular_file("blocker")), RUN, ("params.yml:3: Restarts:subdir", "blocker is not a folder")),
    # Every output location is checked before anything is written (command_run).
    C("output_statistics_below_a_file", plus(ic(extra="Statistics: {file_name: blocker/statistics.txt}\n"), regular_file("blocker")), RUN, ("Statistics:file_name", "cannot write blocker/statistics.txt", "is not a folder")),
    # HDF5 1.10.8 (Debian 12) used to crash in its atexit handler after an H5Fclose that
    # failed to flush (HDFFV-11052); sphs now calls H5dont_atexit (engine/io/hdf5_util.cpp).
    C("output_disk_full_in_snapshot", ic(side=6), RUN, ("snapshot_0000.hdf5", "disk full"), preexec=file_size_limit(16384), may_change=("used_parameters.yml", "statistics.txt"), absent=(SNAP, PARTIAL, "snapshot_0000.xmf")),
    C("output_disk_full_keeps_earlier_snapshot", plus(ic(side=6), earlier_outputs), RUN, ("snapshot_0000.hdf5", "disk full"), preexec=file_size_limit(16384), may_change=("used_parameters.yml", "statistics.txt"), absent=(PARTIAL,)),
    # used_parameters.yml goes through a temporary and is checked after closing: a full disk
    # is an error, never a truncated file. (A long unused basename makes the file ~2.3 kB;
    # statistics.txt after 0 steps is ~1 kB, below the 1500-byte limit.)
    # --- restarts (sphs run --restart DIR): nothing may be written when the checkpoint is refused ---
    C("valid_restart", checkpointed(), restart(), None, rc=0, may_change=RUN_OUTPUTS + (RST, RST + ".prev", "snapshot_0001.hdf5", "snapshot_0001.xmf", "used_parameters.step2.yml"), stdout="continuing from restart/sphs.rst at step 2"),
    C("valid_restart_later_time_end", checkpointed(), restart("-P", "TimeIntegration:time_end=0.2", "--steps", "3"), None, rc=0, may_change=RUN_OUTPUTS + ("used_parameters.step2.yml",), stdout="restart: TimeIntegration:time_end: 0.1 -> 0.2"),
    C("restart_missing_folder", ic(), restart()[:-1] + ("nosuch",), "--restart nosuch: no such folder"),
    C("restart_folder_is_a_file", plus(ic(), regular_file("restart")), restart(), "--restart restart: not a folder"),
    C("restart_no_checkpoint", plus(ic(), lambda run: (run / "restart").mkdir()), restart(), "restart/sphs.rst: no checkpoint to continue from"),
    C("restart_not_a_restart_file", checkpointed(lambda run: (run / RST).write_text("not a checkpoint\n")), restart(), "restart/sphs.rst: not an sphs restart file"),
    C("restart_corrupted_payload", checkpointed(rst_bytes(flip(0.6))), restart(), "restart/sphs.rst: restart file corrupted (checksum mismatch)"),
    C("restart_corrupted_header", checkpointed(rst_bytes(lambda b: b[:20] + bytes([b[20] ^ 1]) + b[21:])), restart(), "restart/sphs.rst: restart file header corrupted"),
    C("restart_truncated", checkpointed(rst_bytes(lambda b: b[:len(b) // 2])), restart(), ("restart/sphs.rst: restart file truncated", "bytes)")),
    C("restart_empty_file", checkpointed(rst_bytes(lambda b: b"")), restart(), "restart/sphs.rst: restart file truncated (0 bytes"),
    C("restart_other_format_version", checkpointed(rst_bytes(format_version(99))), restart(), "restart/sphs.rst: restart file format version 99, but this sphs reads version"),
    C("restart_other_scheme", checkpointed(), restart("-P", "SPH:scheme=classic"), "restart/sphs.rst: written by a 3D sphs/hoct4 run, but the parameters describe a 3D classic/hoct4 run"),
    C("restart_other_kernel", checkpointed(), restart("-P", "SPH:kernel=cubic"), "restart/sphs.rst: written by a 3D sphs/hoct4 run, but the parameters describe a 3D sphs/cubic run"),
    C("restart_other_dimension", checkpointed(), restart("-P", "InitialConditions:dimension=2"), "restart/sphs.rst: written by a 3D sphs/hoct4 run, but the parameters describe a 2D sphs/hoct4 run"),
    C("restart_other_particle_count", checkpointed(new_ic(5)), restart(), ("restart/sphs.rst: holds 64 particles, but the initial conditions", "ic.hdf5 hold 125")),
    C("restart_changed_parameter", checkpointed(), restart("-P", "SPH:CFL_condition=0.05"), ("(-P SPH:CFL_condition=0.05): SPH:CFL_condition: is 0.05 but the checkpoint restart/sphs.rst was written with", "may change only")),
    C("restart_time_end_before_checkpoint", checkpointed(), restart("-P", "TimeIntegration:time_end=1e-9"), ("restart/sphs.rst: TimeIntegration:time_end = 1e-09 ends before the current steps", "give a later time_end")),

    C("output_disk_full_in_used_parameters", ic(extra="Snapshots: {enable: false, basename: %s}\n" % ("b" * 1200)), ("run", P, "--threads", "1", "--steps", "0"), "used_parameters.yml", preexec=file_size_limit(1500), may_change=("statistics.txt",), absent=("used_parameters.yml",)),
]
# fmt: on


# --- running -----------------------------------------------------------------
def tree(root):
    """Every file and folder under root (hidden ones too) -> (kind, size, mtime_ns, sha256)."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = Path(dirpath) / name
            rel = str(p.relative_to(root))
            st = p.lstat()
            if p.is_dir():
                out[rel] = ("dir",)
            else:
                out[rel] = ("file", st.st_size, st.st_mtime_ns,
                            hashlib.sha256(p.read_bytes()).hexdigest())
    return out


def run_one(sphs, case, args, folder, verbose):
    """Runs one command of a case; returns a list of problems (empty = as expected)."""
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    case["make"](folder)
    before = tree(folder)
    cmd = [sphs] + list(args)
    env = dict(os.environ, SPHS_THREADS="1")
    try:
        r = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=TIMEOUT,
                           preexec_fn=case["preexec"], env=env, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return ["hang: no exit within %d s" % TIMEOUT]
    if verbose:
        print("    $ cd %s && %s\n    rc=%d stderr=%r" % (folder, " ".join(cmd), r.returncode, r.stderr))
    problems = []
    if r.returncode < 0:
        problems.append("killed by signal %d" % -r.returncode)
    elif r.returncode != case["rc"]:
        problems.append("exit status %d, expected %d" % (r.returncode, case["rc"]))
    if case["rc"] == 0:
        if r.stderr:
            problems.append("stderr not empty: %r" % r.stderr)
        if case["stdout"] and case["stdout"] not in r.stdout:
            problems.append("stdout lacks %r" % case["stdout"])
    else:
        lines = r.stderr.splitlines()
        if len(lines) != 1 or not r.stderr.endswith("\n"):
            problems.append("stderr is %d lines, expected exactly one: %r" % (len(lines), r.stderr))
        if not r.stderr.startswith("sphs: error: "):
            problems.append("stderr does not start with 'sphs: error: ': %r" % r.stderr)
        for text in case["expect"]:
            if text not in r.stderr:
                problems.append("stderr lacks %r: %r" % (text, r.stderr))
    after = tree(folder)
    allowed = case["may_change"]
    for rel in sorted(set(after) - set(before) - allowed):
        problems.append("created %s" % rel)
    for rel in sorted(set(before) - set(after) - allowed):
        problems.append("removed %s" % rel)
    for rel in sorted(set(before) & set(after) - allowed):
        if before[rel] != after[rel]:
            problems.append("modified %s" % rel)
    for rel in case["absent"]:
        if (folder / rel).exists():
            problems.append("%s exists" % rel)
    for rel in after:
        if rel.endswith(".partial"):
            problems.append("left %s" % rel)
    if problems:
        problems.append("command: cd %s && %s" % (folder, " ".join(cmd)))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sphs")
    ap.add_argument("scratch")
    ap.add_argument("-k", default="", help="run only cases whose name contains this")
    ap.add_argument("-v", action="store_true", help="print every command and its stderr")
    a = ap.parse_args()
    sphs = str(Path(a.sphs).resolve())
    global SPHS
    SPHS = sphs
    scratch = Path(a.scratch).resolve()
    names = [c["name"] for c in CASES]
    assert len(names) == len(set(names)), "duplicate case names"
    counts = {"PASS": 0, "FAIL": 0, "XFAIL": 0, "XPASS": 0}
    for case in CASES:
        if a.k not in case["name"]:
            continue
        for args in case["commands"]:
            label = "%s [%s]" % (case["name"], args[0])
            folder = scratch / ("%s.%s" % (case["name"], args[0]))
            problems = run_one(sphs, case, args, folder, a.v)
            if case["xfail"]:
                status = "XFAIL" if problems else "XPASS"
            else:
                status = "FAIL" if problems else "PASS"
            counts[status] += 1
            print("%-5s %s%s" % (status, label, "  (known bug: %s)" % case["xfail"]
                                 if case["xfail"] else ""))
            if status != "PASS":
                for p in problems:
                    print("        " + p)
            sys.stdout.flush()
    print("\n%(PASS)d passed, %(FAIL)d failed, %(XFAIL)d known bugs (xfail), "
          "%(XPASS)d unexpectedly passing (xpass)" % counts)
    if sum(counts.values()) == 0:
        print("no case matched")
        return 1
    return 1 if counts["FAIL"] or counts["XPASS"] else 0


if __name__ == "__main__":
    sys.exit(main())
