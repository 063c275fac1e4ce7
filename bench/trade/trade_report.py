"""Plots and docs/trade.md from the CSVs of bench/trade/results (trade.py calls
write_report() last; `trade.py --report` redraws without running anything)."""
import csv
import datetime
import math
import re
import subprocess
from collections import defaultdict
from pathlib import Path

import trade as T

SCHEME_COLOURS = {"classic": "tab:blue", "osph": "tab:orange", "sphs": "tab:green"}
KERNEL_MARKERS = {"cubic": "o", "quintic": "s", "wendland_c2": "^", "wendland_c4": "v",
                  "wendland_c6": "D", "hoct4": "*"}


def ok_rows(rows, problem):
    out = []
    for r in rows:
        if r["problem"] != problem or r["status"] != "ok":
            continue
        r = dict(r)
        r["error_f"] = float(r["error"])
        # CPU seconds (user + system of both threads): on the shared machine the wall
        # time of a run depends on the other jobs more than on the run itself.
        r["time_f"] = float(r["cpu_s"])
        r["wall_f"] = float(r["wall_steps_s"])
        out.append(r)
    return out


def split_outliers(rows, factor=50.0):
    """(kept, off_scale): runs that completed but whose error exceeds `factor` times
    the problem's median error (a scheme that fails the problem) are kept out of the
    plots and fronts and listed instead."""
    if not rows:
        return rows, []
    errors = sorted(r["error_f"] for r in rows)
    median = errors[len(errors) // 2]
    kept = [r for r in rows if r["error_f"] <= factor * median]
    return kept, [r for r in rows if r["error_f"] > factor * median]


def pareto(rows):
    """Rows on the lower-left front of (time, error), by increasing time."""
    front, best = [], math.inf
    for r in sorted(rows, key=lambda r: (r["time_f"], r["error_f"])):
        if r["error_f"] < best:
            front.append(r)
            best = r["error_f"]
    return front


def setting(r):
    return (f"{r['scheme']} / {r['kernel']} / N = {float(r['neighbours']):.4g} "
            f"({float(r['factor']):g} x rec.) / {r['resolution']}")


def plot_problem(problem, rows, front, path):
    plt = T_plt()
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    sizes = {r: 14 + 16 * k for k, r in enumerate(T.PROBLEMS[problem]["resolutions"])}
    for r in rows:
        ax.scatter(r["time_f"], r["error_f"], s=sizes.get(int(r["resolution"]), 20),
                   marker=KERNEL_MARKERS[r["kernel"]], color=SCHEME_COLOURS[r["scheme"]],
                   alpha=0.75, linewidths=0)
    ax.plot([r["time_f"] for r in front], [r["error_f"] for r in front], "-", color="k", lw=1.2,
            drawstyle="steps-post", zorder=0, label="Pareto front")
    ax.scatter([r["time_f"] for r in front], [r["error_f"] for r in front], s=90,
               facecolors="none", edgecolors="k", linewidths=1.0)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time of the run, 2 threads [s]")
    ax.set_ylabel(T.PROBLEMS[problem]["label"])
    ax.set_title(f"{problem}: error against time ({len(rows)} runs)")
    # Legends: colour = scheme, marker = kernel, size = resolution.
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], ls="", marker="o", color=c, label=s)
               for s, c in SCHEME_COLOURS.items()]
    handles += [Line2D([], [], ls="", marker=m, color="grey", label=k)
                for k, m in KERNEL_MARKERS.items()]
    handles += [Line2D([], [], ls="-", color="k", label="front (circled)")]
    ax.legend(handles=handles, fontsize=7, ncol=2, loc="best", framealpha=0.8,
              title="size = resolution " + "/".join(map(str, sizes)), title_fontsize=7)
    ax.grid(True, which="both", alpha=0.25)
    fig.tight_layout()
    fig.savefig(path, dpi=72)
    plt.close(fig)


def T_plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def nice_thresholds(lo, hi, count=4):
    """Round numbers (1, 1.5, 2, 3, 4, 5, 7 x 10^k) between lo and hi, at most `count`."""
    values = []
    for k in range(-8, 4):
        for m in (1, 1.5, 2, 3, 4, 5, 7):
            v = m * 10.0**k
            if lo <= v <= hi:
                values.append(v)
    if len(values) > count:
        step = (len(values) - 1) / (count - 1)
        values = [values[round(i * step)] for i in range(count)]
    return values


def fmt(x, digits=3):
    return f"{x:.{digits}g}"


def problem_section(problem, rows_all, lines):
    spec = T.PROBLEMS[problem]
    rows, off_scale = split_outliers(ok_rows(rows_all, problem))
    bad = [r for r in rows_all if r["problem"] == problem and r["status"] != "ok"]
    lines.append(f"## {problem}\n")
    if not rows:
        lines.append("No successful run in the CSV.\n")
        return
    front = pareto(rows)
    png = T.FIGURES / f"pareto_{problem}.png"
    plot_problem(problem, rows, front, png)
    lines.append(f"Error: {spec['label']} (`sphs_validate {spec['checker']}` → `{spec['metric']}`)."
                 f" Resolutions {', '.join(map(str, spec['resolutions']))}; "
                 f"{len(rows)} runs ok, {len(bad)} failed.\n")
    lines.append(f"![{problem} Pareto plot](trade/{png.name})\n")
    cheapest = min(r["time_f"] for r in rows)
    if cheapest < 0.2:
        lines.append(f"The cheapest runs take {fmt(cheapest, 2)} CPU-s, most of which is the "
                     "process start (executable, TBB, HDF5, the one snapshot), so at the cheap "
                     "end the front ranks start-up noise; at the highest resolution the "
                     "differences are the hydro's.\n")
    if off_scale:
        lines.append(f"**Off the scale** ({len(off_scale)} runs completed with an error above 50 × "
                     "the median, left out of the plot and the front):\n")
        lines += [f"- {r['scheme']}/{r['kernel']}/x{r['factor']}/{r['resolution']}: "
                  f"{fmt(r['error_f'])}" for r in off_scale]
        lines.append("")
        if problem == "sedov_3d" and any(r["scheme"] == "osph" for r in off_scale):
            lines.append("(Checked by hand at 12³ with osph/cubic: the snapshot at t = 0 already "
                         "has ρ ≈ 3.5 × 10⁵ for the particles around the hot centre. The OSPH "
                         "density Σ m_j (A_j/A_i)^(1/γ) W_ij meets an entropy contrast of about "
                         "10⁸ between the energy particles and the cold ambient gas.)\n")
    lines.append("**Pareto front** (no measured setting is both faster and more accurate):\n")
    lines.append("| scheme | kernel | N_H | x rec. | resolution | error | CPU [s] | wall of the "
                 "steps [s] | core-µs/update | peak memory [MB] |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in front:
        lines.append(f"| {r['scheme']} | {r['kernel']} | {float(r['neighbours']):.4g} | "
                     f"{float(r['factor']):g} | {r['resolution']} | {fmt(r['error_f'])} | "
                     f"{fmt(r['time_f'])} | {fmt(r['wall_f'])} | "
                     f"{fmt(1e6 * r['time_f'] / float(r['updates']))} | "
                     f"{fmt(float(r['maxrss_mb']))} |")
    lines.append("")
    lo, hi = min(r["error_f"] for r in front), max(r["error_f"] for r in front)
    lines.append("**Recommendations** (cheapest measured setting below an error):\n")
    for x in nice_thresholds(lo, hi):
        cheapest = min((r for r in rows if r["error_f"] <= x), key=lambda r: r["time_f"])
        lines.append(f"- for {spec['metric']} below {x:g}: {setting(cheapest)} "
                     f"({fmt(cheapest['time_f'])} CPU-s, error {fmt(cheapest['error_f'])})")
    best = min(rows, key=lambda r: r["error_f"])
    lines.append(f"- smallest error measured: {setting(best)} ({fmt(best['error_f'])}, "
                 f"{fmt(best['time_f'])} CPU-s)\n")
    # Scheme x kernel at the recommended N and the middle resolution.
    mid = spec["resolutions"][1]
    cell = {(r["scheme"], r["kernel"]): r for r in rows
            if float(r["factor"]) == 1.0 and int(r["resolution"]) == mid}
    if cell:
        lines.append(f"Scheme × kernel at the recommended N_H, resolution {mid}: error / CPU "
                     "[s]\n")
        lines.append("| scheme | " + " | ".join(T.KERNELS) + " |")
        lines.append("|---|" + "---|" * len(T.KERNELS))
        for s in T.SCHEMES:
            cells = []
            for k in T.KERNELS:
                r = cell.get((s, k))
                cells.append(f"{fmt(r['error_f'])} / {fmt(r['time_f'], 2)}" if r else "–")
            lines.append(f"| {s} | " + " | ".join(cells) + " |")
        lines.append("")
    # Resolution trend at the recommended N.
    res_rows = defaultdict(dict)
    for r in rows:
        if float(r["factor"]) == 1.0:
            res_rows[(r["scheme"], r["kernel"])][int(r["resolution"])] = r
    complete = {k: v for k, v in res_rows.items() if len(v) == len(spec["resolutions"])}
    if complete:
        lines.append("Resolution trend at the recommended N_H: error (CPU-s)\n")
        lines.append("| scheme / kernel | " + " | ".join(map(str, spec["resolutions"])) + " |")
        lines.append("|---|" + "---|" * len(spec["resolutions"]))
        for (sch, ker), v in sorted(complete.items(), key=lambda kv: (
                T.SCHEMES.index(kv[0][0]), T.KERNELS.index(kv[0][1]))):
            lines.append(f"| {sch} / {ker} | " + " | ".join(
                f"{fmt(v[n]['error_f'])} ({fmt(v[n]['time_f'], 2)})" for n in spec["resolutions"])
                + " |")
        lines.append("")
        if problem == "sedov_3d":
            lines.append("At 12–20³ the Sedov error is not monotone in resolution. The blast "
                         "is only a few smoothing lengths across, and the 32 energy particles "
                         "(Scene:energy_particles) fill a smaller volume at higher resolution. "
                         "Read the Sedov fronts as rankings at one resolution, not as "
                         "convergence; the shock-radius error is in the CSV's `extra` column.\n")
    # Neighbour trend at the middle resolution.
    trend = defaultdict(dict)
    for r in rows:
        if int(r["resolution"]) == mid:
            trend[(r["scheme"], r["kernel"])][float(r["factor"])] = r["error_f"]
    full = {k: v for k, v in trend.items() if len(v) == len(T.FACTORS)}
    if full:
        better_low = sum(1 for v in full.values() if v[T.FACTORS[0]] < v[1.0])
        better_high = sum(1 for v in full.values() if v[T.FACTORS[-1]] < v[1.0])
        lines.append(f"Neighbour number at resolution {mid} ({len(full)} scheme/kernel pairs with "
                     f"all three N): {T.FACTORS[-1]:g} x N_rec lowers the error in "
                     f"{better_high}, {T.FACTORS[0]:g} x N_rec in {better_low}.\n")
    if bad:
        lines.append("Failed runs: " + "; ".join(
            f"{r['scheme']}/{r['kernel']}/x{r['factor']}/{r['resolution']}: {r['status']}"
            for r in bad[:12]) + (" ..." if len(bad) > 12 else "") + "\n")


def pairing_section(lines):
    lines.append("## Pairing at the extremes\n")
    glass = T.read_csv(T.RESULTS / "pairing_glass.csv")
    random = T.read_csv(T.RESULTS / "pairing_random.csv")
    if not glass and not random:
        lines.append("Not measured (run `trade.py --pairing`).\n")
        return
    if glass:
        r0 = glass[0]
        base = sorted((T.RESULTS / "runs" / f"glass-base-{r0['side']}" / "output").glob(
            "glass_[0-9][0-9][0-9][0-9].hdf5"))
        state = ""
        if base:
            m = T.glass_metrics(base[-1])
            state = (f": std(ρ)/ρ = {m['density_scatter']:.2g}, smallest separation "
                     f"{m['min_separation']:.2f} spacings")
        lines.append(
            f"2D, {r0['side']}² particles. Start: a relaxed glass (`examples/glass/params.yml` as "
            "it is — sphs/HOCT4 at its recommended N, isothermal EoS, velocity damping τ = 0.05 — "
            f"at {r0['side']}²{state}). From it, "
            f"each scheme/kernel at 1, 1.5 and 2 × the kernel's recommended 2D N_H relaxes on, "
            f"damped, to t = {r0['t_end']} (20 damping times, about 40 sound-crossing times of "
            "a spacing). A kernel that is stable at that N keeps the glass; the pairing instability "
            "shows as a collapse of the smallest separation. Entries: smallest nearest-neighbour "
            "separation / mean spacing in bold (1st percentile in brackets), then std(ρ)/ρ.\n")
        pairing_tables(glass, lines)
    if random:
        r0 = random[0]
        lines.append(
            f"The same from the scene's **random start** (to t = {r0['t_end']}): here the "
            "question is also whether the close pairs of the random points are pushed apart, "
            "which needs a repulsive force at small r (f'(0) ≠ 0, HOCT4) or a small enough "
            "H.\n")
        pairing_tables(random, lines)
    lines.append("'pairs from': the smallest factor at which more than 5 % of the particles have a "
                 "neighbour closer than half the mean spacing.\n")


def pairing_tables(rows, lines):
    for scheme in T.PAIRING_SCHEMES:
        sel = {(r["kernel"], float(r["factor"])): r for r in rows if r["scheme"] == scheme}
        if not sel:
            continue
        lines.append(f"**{scheme}**\n")
        lines.append("| kernel | " + " | ".join(f"{f:g} × N_rec" for f in T.PAIRING_FACTORS) +
                     " | pairs from |")
        lines.append("|---|" + "---|" * (len(T.PAIRING_FACTORS) + 1))
        for k in T.KERNELS:
            cells = []
            # Pairing: more than 5 % of the particles have a neighbour closer than half a
            # spacing (a relaxed glass has none).
            paired = [f for f in T.PAIRING_FACTORS if (k, f) in sel and
                      sel[(k, f)]["status"] == "ok" and float(sel[(k, f)]["paired_fraction"]) > 0.05]
            for f in T.PAIRING_FACTORS:
                r = sel.get((k, f))
                if not r:
                    cells.append("–")
                elif r["status"] != "ok":
                    cells.append(f"N={float(r['neighbours']):.3g}: {r['status']}")
                else:
                    cells.append(f"N={float(r['neighbours']):.3g}: **{float(r['min_separation']):.2f}"
                                 f"** ({float(r['p01_separation']):.2f}), "
                                 f"{float(r['density_scatter']):.2g}")
            onset = f"{paired[0]:g} × N_rec" if paired else "none up to 2 × N_rec"
            lines.append(f"| {k} | " + " | ".join(cells) + f" | {onset} |")
        lines.append("")


def throughput_section(lines):
    path = T.RESULTS / "throughput.csv"
    lines.append("## Throughput (64³ lattice at rest)\n")
    if not path.exists():
        lines.append("Not measured (run `trade.py --throughput`).\n")
        return
    loops, steps, others = [], [], []
    with open(path) as f:
        head = f.readline().strip()
        for row in csv.reader(f):
            if row[0] == "loop":
                loops.append(row)
            elif row[0] == "step":
                steps.append(row)
            elif row[0] == "other":
                others.append(row)
    lines.append(f"`bench/throughput/bench_loops` ({head.lstrip('# ')}). Times are CPU time "
                 "(getrusage): the machine is shared and wall-clock task durations include the "
                 "time a thread waits for a core; a loop's CPU time is the step's CPU time on one "
                 "thread times the loop's share of the step's task durations. Interactions per "
                 "pass: the step's LoopCounts over the number of loop passes (on a lattice at rest "
                 "every pass sees the same pairs). FLOP per interaction counted by hand (below); "
                 "the peak is 208 GFLOP/s single precision per core, while sphs runs in double "
                 "precision (whose peak is half of it). Repeated runs of this benchmark on the "
                 "shared machine differed by up to about 25 %, in CPU time as well (caches and "
                 "memory bandwidth are shared too): compare ratios within one table.\n")
    lines.append("| scheme/kernel/N | loop | CPU s per pass | interactions per pass | "
                 "candidates / interactions | interactions/s/core | ns/interaction | "
                 "FLOP/interaction | GFLOP/s | % of 208 GFLOP/s |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for row in loops:
        _, s, k, n, loop, secs, inter, cand = row[:8]
        secs, inter, cand = float(secs), float(inter), float(cand)
        rate = inter / secs
        fl = T.FLOPS.get((s, k), {}).get(loop)
        gf = f"{rate * fl / 1e9:.3g}" if fl else "–"
        pc = f"{100 * rate * fl / T.PEAK_SP_PER_CORE:.2g}" if fl else "–"
        lines.append(f"| {s}/{k}/{n} | {loop} | {secs:.3g} | {inter:.3g} | {cand / inter:.2f} | "
                     f"{rate:.3g} | {1e9 / rate:.3g} | {fl or '–'} | {gf} | {pc} |")
    lines.append("")
    # Where the rest of the one-thread step goes (wall-clock shares of the task durations).
    for cfg in sorted({(r[1], r[2], r[3]) for r in loops}):
        tasks = {r[4]: float(r[9]) for r in loops if tuple(r[1:4]) == cfg}
        tasks.update({r[4]: float(r[5]) for r in others if tuple(r[1:4]) == cfg})
        total = sum(tasks.values())
        share = ", ".join(f"{k} {100 * v / total:.0f} %" for k, v in
                          sorted(tasks.items(), key=lambda kv: -kv[1]) if v / total >= 0.005)
        lines.append(f"Task time of one step on one thread, {'/'.join(cfg)}: {share}.\n")
    lines.append("| scheme/kernel/N | threads | CPU s/step | wall s/step | CPU µs/update/core | "
                 "ratio to SWIFT | goal |")
    lines.append("|---|---|---|---|---|---|---|")
    for row in steps:
        _, s, k, n, threads, wall, parts, inter, cand, cpu = row[:10]
        threads, wall, parts, cpu = int(threads), float(wall), float(parts), float(cpu)
        us = 1e6 * cpu / parts
        if threads == 1:
            ratio = f"{us / T.SWIFT_US_PER_UPDATE:.2f} × SWIFT's {T.SWIFT_US_PER_UPDATE} µs/update"
        else:
            ratio = (f"{cpu / threads / T.SWIFT_S_PER_STEP_2T:.2f} × SWIFT's "
                     f"{T.SWIFT_S_PER_STEP_2T} s/step (CPU s / 2 against its wall)")
        goal = T.GOALS_US.get((s, k))
        g = (f"≤ {goal} µs: {'met' if us <= goal else f'{us / goal:.2f} × over'}"
             if goal and threads == 1 else "")
        lines.append(f"| {s}/{k}/{n} | {threads} | {cpu:.3g} | {wall:.3g} | {us:.3g} | {ratio} | "
                     f"{g} |")
    lines.append("")


def vectorisation_section(lines):
    path = T.RESULTS / "vectorisation.txt"
    lines.append("## Vectorisation (GCC `-fopt-info-vec-optimized -fopt-info-vec-missed`)\n")
    if not path.exists():
        lines.append("Not measured (run `trade.py --vec`).\n")
        return
    groups, current, order = {}, None, []
    for line in path.read_text().splitlines():
        if line.startswith("# ") and "3D:" in line:
            current = line[2:].split(":")[0]
            groups[current] = defaultdict(lambda: {"optimized": [], "missed": []})
            order.append(current)
            continue
        m = re.match(r"^(\S+):(\d+): (optimized|missed): (.*)$", line)
        if m and current:
            groups[current][(m.group(1), int(m.group(2)))][m.group(3)].append(m.group(4))
    for name in order:
        g = groups[name]
        lines.append(f"**{name}**: the loops the vectoriser looked at in physics/hydro and "
                     "physics/kernels (source line; verdict; GCC's first reason):\n")
        lines.append("| source | code | verdict | reason |")
        lines.append("|---|---|---|---|")
        clobber = sorted({f"{f[f.index('physics/'):]}:{ln}" for (f, ln), msg in g.items()
                          if any("clobbers memory" in x and "sqrt" in x for x in msg["missed"])})
        for (file, ln), msg in sorted(g.items()):
            loopy = [x for x in msg["optimized"] + msg["missed"] if "loop" in x]
            if (not loopy and not msg["optimized"]) or "hydro_view.hpp" in file:
                continue  # hydro_view: the per-call set-up of the column pointers
            src = T.ROOT / file[file.index("physics/"):]
            code = ""
            try:
                code = src.read_text().splitlines()[ln - 1].strip()[:70]
            except (OSError, IndexError):
                pass
            code = code.replace("|", "\\|")
            if any(x.startswith("loop vectorized") for x in msg["optimized"]):
                verdict = "loop vectorised"
            elif msg["optimized"]:
                verdict = "straight-line (SLP) only"
            else:
                verdict = "not vectorised"
            reason = ""
            if verdict != "loop vectorised":
                reasons = sorted({x.replace("not vectorized: ", "") for x in msg["missed"]
                                  if x.startswith("not vectorized")})
                reason = "; ".join(reasons)[:160].replace("|", "\\|")
            lines.append(f"| {file[file.index('physics/'):]}:{ln} | `{code}` | {verdict} | "
                         f"{reason} |")
        lines.append("")
        if clobber:
            lines.append("`std::sqrt` kept as a call that may set errno (\"statement clobbers "
                         "memory\"; the build has no `-fno-math-errno`) at: " +
                         ", ".join(clobber) + ".\n")


COST_EXAMPLE = None


def summary_lines(rows):
    """The key numbers in a few bullets (each section below has the detail)."""
    out = ["## Summary\n"]
    for problem in T.PROBLEMS:
        ok, off_scale = split_outliers(ok_rows(rows, problem))
        if not ok:
            continue
        front = pareto(ok)
        best, cheap = front[-1], front[0]
        out.append(f"- **{problem}** ({T.PROBLEMS[problem]['metric']}, {len(ok)} runs): most "
                   f"accurate {setting(best)}: {fmt(best['error_f'])} in {fmt(best['time_f'])} "
                   f"CPU-s; cheapest {setting(cheap)}: {fmt(cheap['error_f'])} in "
                   f"{fmt(cheap['time_f'])} CPU-s; {len(front)} settings on the front" +
                   (f"; off the scale: {', '.join(sorted({r['scheme'] for r in off_scale}))} "
                    f"({len(off_scale)} runs)" if off_scale else "") + ".")
    glass = T.read_csv(T.RESULTS / "pairing_glass.csv")
    if glass:
        onset = defaultdict(list)
        for r in glass:
            if r["status"] == "ok" and float(r["paired_fraction"]) > 0.05:
                onset[(r["scheme"], r["kernel"])].append(float(r["factor"]))
        text = "; ".join(f"{s}/{k} from {min(f):g} × N_rec" for (s, k), f in sorted(onset.items()))
        out.append("- **Pairing** (2D glass, up to 2 × N_rec): " +
                   (f"pairs: {text}; every other kernel keeps the glass." if text else
                    "no kernel pairs."))
    path = T.RESULTS / "throughput.csv"
    if path.exists():
        with open(path) as f:
            f.readline()
            steps = [r for r in csv.reader(f) if r and r[0] == "step" and r[4] == "1"]
        for r in steps:
            us = 1e6 * float(r[9]) / float(r[6])
            goal = T.GOALS_US.get((r[1], r[2]))
            out.append(f"- **Throughput** {r[1]}/{r[2]}/{r[3]} on a 64³ lattice: {us:.3g} CPU-µs "
                       f"per update on one core = {us / T.SWIFT_US_PER_UPDATE:.2f} × SWIFT's "
                       f"{T.SWIFT_US_PER_UPDATE} µs" + (f" (goal ≤ {goal} µs)" if goal else "") +
                       ".")
    out.append("")
    return out


def measured_modes(rows):
    """Per problem, the largest grid subset whose runs are all in the CSV (and how many
    runs the CSV holds): what this report actually shows."""
    done = {T.row_key(r) for r in rows}
    out = {}
    for p in T.PROBLEMS:
        n = sum(1 for r in rows if r["problem"] == p)
        mode = next((m for m in ("full", "default", "medium", "quick")
                     if all((p, *c) in done for c in T.grid_cases(p, m))), "partial")
        out[p] = f"{mode}, {n} runs"
    return out


def write_report(mode, args):
    rows = T.read_csv(T.RESULTS / "trade.csv")
    rev = subprocess.run(["git", "-C", str(T.ROOT), "rev-parse", "--short", "HEAD"],
                         capture_output=True, text=True).stdout.strip()
    lines = ["# Speed against accuracy\n",
             "Generated by `/usr/bin/python3 bench/trade/trade.py --all` (grids in the CSV: "
             + ", ".join(f"{p} `{m}`" for p, m in measured_modes(rows).items()) +
             f") on {datetime.date.today()} at git {rev}; do not edit by hand — edit "
             "bench/trade/trade_report.py and regenerate. Raw data: bench/trade/results/.\n"]
    lines += INTRO
    lines += summary_lines(rows)
    total = sum(float(r["wall_process_s"]) for r in rows if r.get("wall_process_s"))
    lines.append(f"The grid in the CSV: {len(rows)} runs, {total / 60:.0f} min of wall time "
                 "(processes, 2 threads).\n")
    for problem in T.PROBLEMS:
        problem_section(problem, rows, lines)
    lines += COST_TEXT
    pairing_section(lines)
    throughput_section(lines)
    lines += FLOP_TEXT
    vectorisation_section(lines)
    lines += VEC_TEXT
    T.DOC.write_text("\n".join(lines) + "\n")
    print(f"wrote {T.DOC}")


INTRO = [
    "## How it is measured\n",
    "- **Problems**: Sod 1D (examples/sod_1d, to t = 0.2, L1 of the density per particle), "
    "Gresho 2D (examples/gresho_2d, to **t = 0.5** rather than 1 to keep the grid affordable, "
    "L1 of v_φ), Sedov 3D (examples/sedov_3d, to **t = 0.03**, L1 of the density against the "
    "similarity solution over the particles inside 1.5 R_shock, divided by ρ0; the shock-radius "
    "error is in the CSV's `extra` column). Errors by `tests/validation/sphs_validate`, the checker "
    "of the validation runs.",
    "- **Grid**: scheme (classic, osph, sphs) × kernel (all six) × neighbour number (0.75, 1 and "
    "1.5 × the kernel's recommended N_H in the problem's dimension, physics.md 2.4: one η per "
    "kernel, so e.g. cubic 4.3 / 15.1 / 48 and HOCT4 7.2 / 70 / 442 in 1D / 2D / 3D) × "
    "resolution (Sod 100/200/400 left-state particles per unit length, Gresho 32/48/64², "
    "Sedov 12/16/20³). The full product (`full`) is 162 runs per problem. The subsets:\n"
    "  - `default` (90 runs): every scheme × kernel at the recommended N on all three "
    "resolutions, plus the N below and above at the middle one;\n"
    "  - `medium` (60): every scheme × kernel × N at the middle resolution, plus the three usual "
    "settings (classic/cubic, osph/hoct4, sphs/hoct4) on all resolutions;\n"
    "  - `quick` (36): SPHS over kernel × N and every scheme × kernel at the recommended N at "
    "the middle resolution, plus the usual settings on all resolutions.\n\n"
    "  The neighbour-number trend is a property of the kernel and estimator that one resolution "
    "shows, while the resolution trend matters at the settings one would use. Why not the full "
    "product everywhere: on the two cores, shared with other work while this was measured, a "
    "Gresho 64² or Sedov 20³ run takes 10–100 CPU-s and up to ten times that in wall time. The "
    "grid is resumable: `trade.py --grid --default` (or `--full`) extends the CSV in place.",
    "- **Time**: the x axis of the plots and the fronts is the run's **CPU time** (user + "
    "system of both threads, from wait4's rusage). While this was measured, other jobs kept "
    "the machine at a load of about 12 on 2 cores, so a run's wall time was 3–10 times its CPU "
    "time and depended on what else was running. The wall time of the steps on 2 threads (the "
    "`cost:` line of the run summary, without start-up and snapshot) and of the whole process "
    "are in the CSV (`wall_steps_s`, `wall_process_s`) and in the front tables. **Memory**: the "
    "process's peak resident set (ru_maxrss).",
    "",
]

COST_TEXT = [
    "## Cost in every run\n",
    "`sphs run` ends with one line giving the run's cost (engine/runner/commands.cpp); e.g. "
    "Gresho 48², sphs/HOCT4, to t = 0.5 on the loaded machine:\n",
    "```\ncost: 460864 particle updates, 106674499 interactions (438648437 candidates) in 23.4363 s "
    "of steps on 2 threads: 50.85 us per update (101.7 core-us), 219.7 ns per interaction (439.4 "
    "core-ns)\n```\n",
    "Particle updates are the active particles summed over the steps, interactions the pairs "
    "within reach summed over all loops and steps (LoopCounts; the limiter's neighbour loop is "
    "not counted), the time the steps' wall time; core-µs and core-ns multiply by the threads. "
    "tests/cli/run_cost.py checks that the line is there, that the numbers are positive and that "
    "the updates equal the sum of the step log's active column.\n",
]

FLOP_TEXT = [
    "**FLOP per interaction** (trade.py `FLOPS`, counted by hand from each loop's `interact()` at "
    "the commit of this report, 3D): +, −, ×, ÷ and √ count 1 each; comparisons, min/max, "
    "selects and negations 0; invariant expressions the compiler can share (ci + cj, the vij "
    "differences) once. Every count includes the pair geometry of gather.hpp (3 sub, 3 mul, 3 add). "
    "Kernel f, f′ as written: cubic f 8, f′ 5 (sharing 1 − q, ½ − q); HOCT4 f 15, f′ 11.",
    "- classic/cubic density 69: geometry 9, √r and 1/H 2, kernel_values 24 (q, f, f′, C/H³, W, "
    "dW/dr, dW/dH), ρ, n, dn/dH, dρ/dH sums 6, div v and curl v 28.",
    "- classic/cubic force 88: geometry 10 (+ H_j²), √ and 1/r 2, dW/dr at H_i and H_j 28, W̄ 2, "
    "w_ij 10, pressure term 9, Monaghan Π_ij 12, coefficient 4, acceleration 6, heating 3, "
    "v_sig 2.",
    "- sphs/hoct4 density 52: geometry 9, 2, kernel_values 37, sums 4.",
    "- sphs/hoct4 gradient 226: geometry 9, 1/H and √ 2, W 21, ω_j = m_j/ρ_j W 2, ξ 3, quadratic "
    "basis 6, 10 + 55 × 2 (moments) + 30 × 2 + 3 (right-hand sides) = 183.",
    "- sphs/hoct4 force 141: geometry 10, 2, K_ij (two dW/dr) 44, v_ij, w, v² 16, ρ̄, ᾱ, γ−1 5, "
    "Π_ij 6, coefficient 7, acceleration 6, heating 5, conduction (v_p, L, D, P/ρ, rate) 14, "
    "mass dissipation (pair-mean frame) 23, sums and v_sig 3. On the lattice at rest w = 0, so "
    "the Π_ij branch (6) is not taken: the measured rate uses 135.",
    "- osph: not counted.\n",
]

VEC_TEXT = [
    "**Reading the report.** The inner j loop of `gather_ranges` (gather.hpp, `for (j ...)`) is "
    "where the time goes, and it is not vectorised in either instance: GCC reports control flow "
    "in the loop (the `r2 < reach2` test around the scheme's `interact()`, which it cannot "
    "if-convert with the sums behind it) or, where the scheme's own loops are inlined into it "
    "(the SPHS gradient), a loop nest it does not handle. So every pair is processed one at a "
    "time in scalar double precision, which is why the fraction of peak in the throughput table "
    "is a few per cent at most.\n",
    "Inside `interact()` the short loops over `Dim` are unrolled; the SPHS gradient's moment "
    "accumulation (the `q` loop over the 55 fit moments) and the `add()` loops are vectorised, "
    "and so is the elimination of the fit (quadratic_fit.hpp) in the gradient finish.\n",
    "`std::sqrt` stays a call that may set errno, which blocks the vectoriser at every √r (list "
    "above). What would let the pair arithmetic vectorise: gathering the neighbours within reach "
    "into a contiguous, branch-free batch first (the separate speed work) and "
    "`-fno-math-errno`.\n",
]
