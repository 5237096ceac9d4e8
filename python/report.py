"""The main job: reproduce the paper's experiment from the packaged FMUs.

Runs every run of the scenario file (experiment/scenarios/paper.json) through the Rust
master (rov-experiment, the `fmi` crate), the 0-20 s window again through fmpy
(python/fmpy_master.py), the SSP in fmpy, libcosim and ecos, and the OSP system structure
in libcosim, then writes CSVs, figures, the metrics table (metrics.md, metrics.json) and
the README's results table (readme_table.md) to results/, with the SSPs
(Experiment-*.ssp) and the OSP systems (osp/Mcsmc/, osp/Lsm/, each an
OspSystemStructure.xml with its FMUs) they ran.

    python python/report.py --fmus fmus --out results
"""

import argparse
import filecmp
import json
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ecos_master  # noqa: E402
import fmpy_master  # noqa: E402
import libcosim_master  # noqa: E402
import osp_system  # noqa: E402
import scenario  # noqa: E402
import ssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]

# The cross-checks' own settings (not the scenario's): fmpy's master repeats the start of
# the runs, the SSP runs in fmpy and libcosim at a finer step for a shorter time.
WINDOW = 20.0
SSP_STEP = 0.0001
SSP_STOP = 1.0


def master():
    """The release build of rov-experiment, wherever cargo puts its target folder."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "rov-experiment"], cwd=ROOT, check=True)
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1", "--no-deps"], cwd=ROOT,
                                     check=True, capture_output=True, text=True).stdout)
    return pathlib.Path(meta["target_directory"]) / "release" / "rov-experiment"


class Master:
    """The Rust master on one scenario file and one folder of FMUs."""

    def __init__(self, executable, scenario_file, fmus):
        self.executable, self.scenario_file, self.fmus = executable, scenario_file, fmus

    def run(self, csv, *options):
        """Runs rov-experiment with `options`, writing `csv`; returns its JSON output."""
        cmd = [str(self.executable), "--scenario", str(self.scenario_file), "--fmus", str(self.fmus),
               "--csv", str(csv), *map(str, options)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{done.stderr}")
        result = json.loads(done.stdout)
        result["csv"] = csv
        return result


def load(csv):
    return np.genfromtxt(csv, delimiter=",", names=True)


NO_DATA = "no data"


def fmt(x, digits=3):
    """A metric as the master gives it, for a table: null is a metric whose window held no
    sample ("no data", never 0), "never" a time after which the error never settled."""
    if x is None:
        return NO_DATA
    if x == "never":
        return "never"
    if isinstance(x, float) and not np.isfinite(x):
        return "n/a"
    return f"{x:.{digits}g}"


def is_number(x):
    """A metric with a value: not null (no data) and not "never"."""
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def fmt_axes(errors, digits=2):
    """The per-axis maximum steady-state error x / y / z, or "no data" as one."""
    return NO_DATA if errors is None else " / ".join(fmt(x, digits) for x in errors)


def worst_axis(errors):
    """The largest of the per-axis errors, None without data."""
    return None if errors is None else max(errors)


def position_error(d):
    return np.sqrt((d["x"] - d["x_d"]) ** 2 + (d["y"] - d["y_d"]) ** 2 + (d["z"] - d["z_d"]) ** 2)


STATE_NAMES = ["x", "y", "z", "φ", "θ", "ψ", "u", "v", "w", "p", "q", "r"]


def why(diverged):
    """Why a run diverged, in a few words, from the master's divergence record (its kind,
    reason and the plant's state at that time)."""
    reason = diverged["reason"]
    state = diverged["eta"] + diverged["nu"]
    largest = max(range(12), key=lambda i: abs(state[i]))
    if diverged["kind"] == "state_bound":
        bound = re.search(r"exceeded (\S+)", reason)
        return f"the state exceeds {bound.group(1) if bound else 'its bound'} ({STATE_NAMES[largest]} = {state[largest]:.2g})"
    # The plant's own explanation follows the last "state kept at t = ...:" of its log line
    # (any advice after it, from the first ";", is left out).
    cause = re.split(r"state kept at t = [^:]*: ", reason)[-1].split(";")[0]
    if "singularity" in cause and "pitch" in cause:
        return f"pitch reaches ±90°, the Euler-angle singularity, so the plant refuses the step (|q| = {abs(state[10]):.2g} rad/s)"
    return f"the plant refuses the step: {cause} ({STATE_NAMES[largest]} = {state[largest]:.2g})"


def short_why(diverged):
    """The same for a table cell."""
    if diverged["kind"] == "state_bound":
        bound = re.search(r"exceeded (\S+)", diverged["reason"])
        return f"state beyond {bound.group(1) if bound else 'its bound'}"
    if "singularity" in diverged["reason"] and "pitch" in diverged["reason"]:
        return "pitch reaches ±90°, plant step refused"
    if "sub-steps" in diverged["reason"]:
        return "plant step refused: too many integration sub-steps"
    return "plant step refused"


def and_list(items):
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def step_outcomes(runs):
    """What happened at the paper's communication step, per controller: a list of
    (controller name, sentence, short phrase) computed from the runs at that step."""
    at_paper = [r for r in runs.values() if r["paper_step"]]
    vehicles = list(dict.fromkeys(r["vehicle"] for r in at_paper))
    out = []
    for name in dict.fromkeys(r["controller_name"] for r in at_paper):
        mine = [r for r in at_paper if r["controller_name"] == name]
        bad = [r for r in mine if r["diverged"]]
        good = [r for r in mine if not r["diverged"]]
        every = "both vehicles" if len(vehicles) == 2 else f"all {len(vehicles)} vehicles"
        parts = []
        if bad:
            where = every if len(bad) == len(vehicles) else and_list(r["vehicle"] for r in bad)
            parts.append(f"{name} diverges on {where}: " + "; ".join(
                f"{r['vehicle']} at t = {r['diverged']['time']:.1f} s, {why(r['diverged'])}" for r in bad))
        if good:
            where = every if len(good) == len(vehicles) else and_list(r["vehicle"] for r in good)
            times = [r["metrics"]["convergence_time"] for r in good]
            if all(is_number(t) for t in times):
                converged = "converged after " + and_list(f"{fmt(t, 2)} s" for t in times)
            else:
                converged = and_list(f"{r['vehicle']}: " + (f"converged after {fmt(t, 2)} s" if is_number(t) else
                                                            "never converged" if t == "never" else
                                                            f"convergence {NO_DATA}") for r, t in zip(good, times))
            parts.append(f"{name} stays stable on {where} ({converged})")
        short = (f"{name} diverges on {and_list(r['vehicle'] for r in bad)}" if bad else f"{name} stays stable")
        out.append((name, "; ".join(parts), short))
    return out


def figures(out, runs, paper_step):
    lsm, mcsmc = load(runs["lsm"]["csv"]), load(runs["mcsmc"]["csv"])
    pair = [(runs["lsm"]["controller_name"], lsm), (runs["mcsmc"]["controller_name"], mcsmc)]

    fig = plt.figure(figsize=(12, 5.5))
    for i, (name, d) in enumerate(pair):
        ax = fig.add_subplot(1, 2, i + 1, projection="3d")
        ax.plot(d["x"], d["y"], d["z"], lw=1.6, color=f"C{i}", label=f"actual ({name})")
        ax.plot(d["x_d"], d["y_d"], d["z_d"], "k--", lw=1, label="reference")
        ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m, down)")
        ax.invert_zaxis(); ax.set_title(f"3-D trajectory, {name}"); ax.legend()
    fig.tight_layout(); fig.savefig(out / "fig2_trajectory_3d.png", dpi=110); plt.close(fig)

    def grid(columns, desired, ylabels, title, filename, scale=1.0, error=False):
        fig, axes = plt.subplots(len(columns), 2, figsize=(12, 2.4 * len(columns)), sharex=True, squeeze=False)
        for j, (name, d) in enumerate(pair):
            for i, c in enumerate(columns):
                ax = axes[i][j]
                if error:
                    ax.plot(d["time"], d[c] - d[desired[i]], lw=1, color=f"C{j}")
                    ax.axhline(0.05, color="grey", ls=":", lw=0.8); ax.axhline(-0.05, color="grey", ls=":", lw=0.8)
                else:
                    # The actual motion solid and underneath, the reference dashed on top, so
                    # both stay visible where they coincide.
                    ax.plot(d["time"], d[c] * scale, lw=1.8, color=f"C{j}", label=f"actual ({name})")
                    ax.plot(d["time"], d[desired[i]] * scale, "k--", lw=1, label="reference", zorder=3)
                ax.set_ylabel(ylabels[i]); ax.grid(alpha=0.3)
            axes[0][j].set_title(f"{title}, {name}")
            axes[-1][j].set_xlabel("t (s)")
            if not error:
                axes[0][j].legend(loc="best", fontsize="small")
        fig.tight_layout(); fig.savefig(out / filename, dpi=110); plt.close(fig)

    grid(["x", "y", "z"], ["x_d", "y_d", "z_d"], ["x (m)", "y (m)", "z (m)"], "Position tracking", "fig3_position.png")
    grid(["phi", "theta", "psi"], ["phi_d", "theta_d", "psi_d"], ["roll (deg)", "pitch (deg)", "yaw (deg)"],
         "Attitude", "fig4_attitude.png", scale=180 / np.pi)
    grid(["x", "y", "z"], ["x_d", "y_d", "z_d"], ["e_x (m)", "e_y (m)", "e_z (m)"], "Position error",
         "fig5_position_error.png", error=True)
    fig, axes = plt.subplots(2, 2, figsize=(12, 6), sharex=True)
    for j, (name, d) in enumerate(pair):
        for c in ["X", "Y", "Z"]:
            axes[0][j].plot(d["time"], d[c], lw=0.8, label=c)
        for c in ["K", "M", "N"]:
            axes[1][j].plot(d["time"], d[c], lw=0.8, label=c)
        axes[0][j].set_yscale("symlog", linthresh=100); axes[1][j].set_yscale("symlog", linthresh=10)
        axes[0][j].set_ylabel("force (N)"); axes[1][j].set_ylabel("moment (N m)")
        axes[0][j].set_title(f"Commanded thrust, {name} (symlog)"); axes[1][j].set_xlabel("t (s)")
        for ax in axes[:, j]:
            ax.legend(loc="upper right"); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(out / "fig6_thrust.png", dpi=110); plt.close(fig)

    # Every run at the paper's communication step, and what became of it.
    at_paper = [r for r in runs.values() if r["paper_step"]]
    fig, ax = plt.subplots(figsize=(9, 4))
    for r in at_paper:
        d = load(r["csv"])
        e = position_error(d)
        outcome = f"diverges at {r['diverged']['time']:.1f} s ({short_why(r['diverged'])})" if r["diverged"] else "stable"
        (line,) = ax.semilogy(d["time"], e, lw=1, label=f"{r['controller_name']}, {r['vehicle']}: {outcome}")
        if r["diverged"]:
            ax.plot(d["time"][-1], e[-1], "x", color=line.get_color(), ms=8)
    ax.set_xlabel("t (s)"); ax.set_ylabel("|e_pos| (m)"); ax.grid(alpha=0.3); ax.legend(fontsize="small")
    outcomes = step_outcomes(runs)
    ax.set_title(f"h = {scenario.format_step(paper_step)} (the paper's sampling period): "
                 + "; ".join(short for _, _, short in outcomes), fontsize="medium")
    fig.tight_layout(); fig.savefig(out / "fig7_divergence_0.1s.png", dpi=110); plt.close(fig)


def cross_checks(rust, paper, out):
    """fmpy master against the Rust master on 0-20 s, and the SSP in fmpy, libcosim and ecos
    and the OSP system structure in libcosim on 0-1 s, each pair compared at the same times."""
    checks = []
    for controller in ("mcsmc", "lsm"):
        run = paper.run(controller)
        r = rust.run(out / f"window_{controller}.csv", "--controller", controller, "--stop", WINDOW)
        started = time.perf_counter()
        py = fmpy_master.run(rust.fmus, run, stop=WINDOW)
        wall = time.perf_counter() - started
        ref = load(r["csv"])
        assert np.array_equal(py["time"], ref["time"]), "the two masters log at the same times"
        diff = max(float(np.max(np.abs(py[c] - ref[c]))) for c in fmpy_master.COLUMNS[1:])
        checks.append((f"fmpy master vs Rust master, {run.controller_name}, 0-{WINDOW:g} s, h = {scenario.format_step(run.step)}",
                       f"max abs difference over all logged signals = {diff:.3g}",
                       f"fmpy {wall:.1f} s, Rust {r['wall_seconds']:.2f} s"))
        if controller == "mcsmc":
            # The same window on the FMI 3.0 FMUs (scalar form: the FMI 2.0 names).
            started = time.perf_counter()
            py3 = fmpy_master.run(rust.fmus / "fmi3-scalar", run, stop=WINDOW)
            wall = time.perf_counter() - started
            diff = max(float(np.max(np.abs(py3[c] - ref[c]))) for c in fmpy_master.COLUMNS[1:])
            checks.append((f"fmpy master on the FMI 3.0 FMUs (fmi3-scalar) vs Rust master on FMI 2.0, {run.controller_name}, "
                           f"0-{WINDOW:g} s", f"max abs difference over all logged signals = {diff:.3g}", f"fmpy {wall:.1f} s"))
    path = ssp.build_ssp(rust.fmus, out / "Experiment-Mcsmc.ssp", paper.run("mcsmc"))
    ssp.build_ssp(rust.fmus, out / "Experiment-Lsm.ssp", paper.run("lsm"))
    fine = load(rust.run(out / "window_mcsmc_fine.csv", "--controller", "mcsmc", "--step", SSP_STEP,
                         "--stop", SSP_STOP, "--log-interval", SSP_STEP)["csv"])
    reference = ssp.at(fine, SSP_STOP, SSP_STEP)
    axes = ["x", "y", "z"]
    h = scenario.format_step(SSP_STEP)

    def position_difference(result):
        row = ssp.at(result, SSP_STOP, SSP_STEP)
        return max(abs(row[f"Plant.eta[{i + 1}]"] - reference[n]) for i, n in enumerate(axes))

    # fmpy's SSP loop is Jacobi (outputs after the step), ours Gauss-Seidel; fmpy's clock adds
    # up h and so overshoots the stop time by a step: compare the rows at t = 1 s.
    started = time.perf_counter()
    result = ssp.simulate(path, stop_time=SSP_STOP, step_size=SSP_STEP)
    wall = time.perf_counter() - started
    checks.append((f"SSP Experiment-Mcsmc.ssp in fmpy (Jacobi) vs Rust master (Gauss-Seidel), h = {h}, t = {SSP_STOP:g} s",
                   f"max abs position difference = {position_difference(result):.3g} m", f"fmpy SSP {wall:.1f} s"))
    # A second, independent master: libcosim runs the same SSP (its own Jacobi loop).
    started = time.perf_counter()
    cosim = libcosim_master.simulate_ssp(path, stop_time=SSP_STOP, step_size=SSP_STEP)
    wall = time.perf_counter() - started
    checks.append((f"SSP Experiment-Mcsmc.ssp in libcosim (Jacobi) vs Rust master (Gauss-Seidel), h = {h}, t = {SSP_STOP:g} s",
                   f"max abs position difference = {position_difference(cosim):.3g} m", f"libcosim {wall:.1f} s"))
    # A third: ecos, with the one parameter set the SSP binds named at init.
    started = time.perf_counter()
    ecos = ecos_master.simulate_ssp(path, stop_time=SSP_STOP, step_size=SSP_STEP)
    wall = time.perf_counter() - started
    checks.append((f"SSP Experiment-Mcsmc.ssp in ecos (Jacobi) vs Rust master (Gauss-Seidel), h = {h}, t = {SSP_STOP:g} s",
                   f"max abs position difference = {position_difference(ecos):.3g} m", f"ecos {wall:.1f} s"))
    # The OSP systems, one folder each (osp/Mcsmc, osp/Lsm; the scenario's step and stop
    # time; run here at the SSPs' finer step for SSP_STOP, from a copy): libcosim connects
    # the OSP variable groups.
    osp_system.write_osp_systems(rust.fmus, out / "osp", [paper.run(c) for c in ("mcsmc", "lsm")])
    with tempfile.TemporaryDirectory() as folder:
        config = osp_system.write_osp_system(rust.fmus, folder, paper.run("mcsmc"), step=SSP_STEP, stop_time=SSP_STOP)
        started = time.perf_counter()
        osp = libcosim_master.simulate_osp(config, stop_time=SSP_STOP, step_size=SSP_STEP)
        wall = time.perf_counter() - started
    checks.append((f"OSP system structure (MCSMC) in libcosim, variable-group connections, vs Rust master, h = {h}, "
                   f"t = {SSP_STOP:g} s", f"max abs position difference = {position_difference(osp):.3g} m",
                   f"libcosim {wall:.1f} s"))
    return checks


def table(runs, wall_time):
    """The metrics table in markdown, computed from the runs' results (as metrics.json
    keeps them); with `wall_time` a column of wall times, which differ from run to run,
    so the README's table (readme_table.md) has none."""
    first = next(iter(runs.values()))
    d, stop = first["definitions"], first["stop"]
    header = ["run", "converged after (s)", f"recovery after the {d['jump_time']:g} s jump (s)",
              f"RMS ‖e_pos‖ {d['rms_from']:g}–{stop:g} s (m)", "max steady-state error x / y / z (m)",
              "chattering: TV(τ) per s, forces (N/s) / moments (N·m/s)", "peak force (N)",
              f"peak force after {d['peak_after']:g} s (N)"] + (["wall time (s)"] if wall_time else [])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in runs.values():
        m = r["metrics"]
        if r["diverged"]:
            cells = [r["label"], f"diverges at {r['diverged']['time']:.1f} s ({short_why(r['diverged'])})", "", "", "", "",
                     fmt(m["peak_force"]), ""]
        else:
            cells = [r["label"], fmt(m["convergence_time"]), fmt(m["recovery_time"]), fmt(m["rms_position_error"]),
                     fmt_axes(m["max_error_steady"]),
                     f"{fmt(m['chattering_force'])} / {fmt(m['chattering_moment'])}", fmt(m["peak_force"]),
                     fmt(m["peak_force_after_10s"])]
        if wall_time:
            cells.append(f"{r['wall_seconds']:.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def readme_table(runs):
    """The README's results table, exactly as the README should contain it."""
    return table(runs, wall_time=False)


def steady_windows(d, stop):
    return " and ".join(f"{a:g}-{b if b is not None else stop:g} s" for a, b in d["steady"])


def claims(runs):
    mc, ls = runs["mcsmc"], runs["lsm"]
    m, lm = mc["metrics"], ls["metrics"]
    d = mc["definitions"]
    tol = d["tolerance"]
    worst, worst_lsm = worst_axis(m["max_error_steady"]), worst_axis(lm["max_error_steady"])
    if worst is None:
        claim1 = f"**not measurable** - no sample of the run falls in the steady state ({steady_windows(d, mc['stop'])})"
    else:
        claim1 = (f"**{'yes' if worst <= tol else 'no'}** - max |e| per axis in steady state "
                  f"({steady_windows(d, mc['stop'])}) is {worst:.2g} m ({ls['controller_name']} without disturbance "
                  f"knowledge: {fmt(worst_lsm, 2)} m)")

    def seconds(x):
        return f"{x:.3f} s" if is_number(x) else fmt(x)

    tc, tcl = m["convergence_time"], lm["convergence_time"]
    if is_number(tc) and is_number(tcl) and tcl > 0:
        faster = (tcl - tc) / tcl
        claim2 = f"**{100 * faster:.0f} % faster**"
    else:
        claim2 = "**not measurable**"
    lines = [
        f"- Claim 1, {mc['controller_name']} steady-state error within ±{tol:g} m: {claim1}.",
        f"- Claim 2, {mc['controller_name']} converges about 40 % faster than {ls['controller_name']}: {mc['controller_name']} reaches ‖e_pos‖ < {tol:g} m to stay after "
        f"{seconds(tc)}, {ls['controller_name']} after {seconds(tcl)}: {claim2} "
        f"(after the jump at {d['jump_time']:g} s: {seconds(m['recovery_time'])} vs {seconds(lm['recovery_time'])}).",
        f"- Vehicle {mc['vehicle']}, communication step {scenario.format_step(mc['step'])} (Gauss-Seidel), the paper's gains, no thrust limits.",
    ]
    paper_steps = {r["step"] for r in runs.values() if r["paper_step"]}
    for h in sorted(paper_steps):
        outcomes = step_outcomes({k: r for k, r in runs.items() if r["step"] == h})
        lines.append(f"- At the paper's sampling period h = {scenario.format_step(h)}: "
                     + "; ".join(sentence for _, sentence, _ in outcomes) + ".")
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fmus", type=pathlib.Path, default=ROOT / "fmus")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "results")
    parser.add_argument("--scenario", type=pathlib.Path, default=scenario.PAPER, help="the scenario file (JSON)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    paper = scenario.Scenario.load(args.scenario)
    rust = Master(master(), args.scenario, args.fmus)

    runs = {}
    for key, run in paper.runs.items():
        print(f"running {run.label}", flush=True)
        runs[key] = rust.run(args.out / f"{key}.csv", "--run", key)
        runs[key].update(label=run.label, controller_name=run.controller_name, paper_step=run.paper_step)
    figures(args.out, runs, paper.paper_step)
    checks = cross_checks(rust, paper, args.out)
    # The whole main run again on the FMI 3.0 FMUs (scalar form), through the fmi crate's
    # FMI 3.0 import: the same CSV, to the byte.
    fmi3 = Master(rust.executable, args.scenario, args.fmus / "fmi3-scalar").run(args.out / "mcsmc_fmi3.csv", "--run", "mcsmc")
    same = filecmp.cmp(fmi3["csv"], runs["mcsmc"]["csv"], shallow=False)
    checks.append((f"Rust master on the FMI 3.0 FMUs (fmi3-scalar) vs on FMI 2.0, {runs['mcsmc']['label']}, 0-{fmi3['stop']:g} s",
                   "CSV identical to the byte" if same else "CSVs differ", f"Rust {fmi3['wall_seconds']:.2f} s"))

    check_lines = ["| cross-check | result | wall time |", "|---|---|---|"] + [f"| {a} | {b} | {c} |" for a, b, c in checks]
    text = ("# Reproduction of the paper's experiment\n\n" + table(runs, wall_time=True) + "\n" + "\n".join(claims(runs))
            + "\n\n" + "\n".join(check_lines) + "\n")
    (args.out / "metrics.md").write_text(text)
    (args.out / "readme_table.md").write_text(readme_table(runs))
    (args.out / "metrics.json").write_text(json.dumps({k: {kk: (str(vv) if kk == "csv" else vv) for kk, vv in v.items()}
                                                       for k, v in runs.items()}, indent=1, ensure_ascii=False))
    print(text)


if __name__ == "__main__":
    main()
