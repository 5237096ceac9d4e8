"""The main job: reproduce the paper's experiment from the packaged FMUs.

Runs every scenario through the Rust master (rov-experiment, the `fmi` crate), the 0-20 s
window again through fmpy (python/fmpy_master.py) and the SSP in fmpy, then writes CSVs,
figures and the metrics table to results/.

    python python/report.py --fmus fmus --out results
"""

import argparse
import json
import pathlib
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import fmpy_master  # noqa: E402
import libcosim_master  # noqa: E402
import ssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "rov-experiment"
STEP = 0.00025  # the stable communication step for the paper's gains on BlueROV2 Heavy
PAPER_STEP = 0.1

# (key, label, controller, step, vehicle, extra arguments)
SCENARIOS = [
    ("mcsmc", "MCSMC, BlueROV2 Heavy, h = 0.25 ms", "mcsmc", STEP, None, []),
    ("lsm", "LSM (disturbance unknown), BlueROV2 Heavy, h = 0.25 ms", "lsm", STEP, None, []),
    ("lsm_known", "LSM with the true disturbance fed forward (the paper's eq. 10)", "lsm", STEP, None, ["--lsm-knows-disturbance"]),
    ("mcsmc_0.1", "MCSMC, BlueROV2 Heavy, h = 0.1 s (the paper's sampling period)", "mcsmc", PAPER_STEP, None, []),
    ("lsm_0.1", "LSM, BlueROV2 Heavy, h = 0.1 s", "lsm", PAPER_STEP, None, []),
    ("mcsmc_rexrov_0.1", "MCSMC, RexROV, h = 0.1 s", "mcsmc", PAPER_STEP, "RexROV", []),
    ("lsm_rexrov_0.1", "LSM, RexROV, h = 0.1 s", "lsm", PAPER_STEP, "RexROV", []),
]


def rust_run(fmus, out, key, controller, step, vehicle, extra, stop=200.0, log_interval=0.1):
    csv = out / f"{key}.csv"
    cmd = [str(MASTER), "--fmus", str(fmus), "--controller", controller, "--step", repr(step), "--stop", repr(stop),
           "--log-interval", repr(log_interval), "--csv", str(csv), *extra]
    if vehicle:
        cmd += ["--vehicle", str(ROOT / "parameters" / f"{vehicle}.ssv")]
    result = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    result["csv"] = csv
    return result


def load(csv):
    return np.genfromtxt(csv, delimiter=",", names=True)


def fmt(x, digits=3):
    if x is None:
        return "never"
    if isinstance(x, float) and not np.isfinite(x):
        return "n/a"
    return f"{x:.{digits}g}"


def figures(out, runs):
    lsm, mcsmc = load(runs["lsm"]["csv"]), load(runs["mcsmc"]["csv"])
    pair = [("LSM", lsm), ("MCSMC", mcsmc)]

    fig = plt.figure(figsize=(12, 5.5))
    for i, (name, d) in enumerate(pair):
        ax = fig.add_subplot(1, 2, i + 1, projection="3d")
        ax.plot(d["x_d"], d["y_d"], d["z_d"], "k--", lw=1, label="desired")
        ax.plot(d["x"], d["y"], d["z"], lw=1.2, label=name)
        ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m, down)")
        ax.invert_zaxis(); ax.set_title(f"3-D trajectory, {name}"); ax.legend()
    fig.tight_layout(); fig.savefig(out / "fig2_trajectory_3d.png", dpi=110); plt.close(fig)

    def grid(columns, desired, ylabels, title, filename, scale=1.0, error=False):
        fig, axes = plt.subplots(len(columns), 2, figsize=(12, 2.4 * len(columns)), sharex=True, squeeze=False)
        for j, (name, d) in enumerate(pair):
            for i, c in enumerate(columns):
                ax = axes[i][j]
                if error:
                    ax.plot(d["time"], d[c] - d[desired[i]], lw=1)
                    ax.axhline(0.05, color="grey", ls=":", lw=0.8); ax.axhline(-0.05, color="grey", ls=":", lw=0.8)
                else:
                    if desired:
                        ax.plot(d["time"], d[desired[i]] * scale, "k--", lw=1, label="desired")
                    ax.plot(d["time"], d[c] * scale, lw=1, label=name)
                ax.set_ylabel(ylabels[i]); ax.grid(alpha=0.3)
            axes[0][j].set_title(f"{title}, {name}")
            axes[-1][j].set_xlabel("t (s)")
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

    d = load(runs["mcsmc_0.1"]["csv"])
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.semilogy(d["time"], np.sqrt((d["x"] - d["x_d"]) ** 2 + (d["y"] - d["y_d"]) ** 2 + (d["z"] - d["z_d"]) ** 2))
    ax.set_xlabel("t (s)"); ax.set_ylabel("|e_pos| (m)"); ax.grid(alpha=0.3)
    ax.set_title("MCSMC sampled at the paper's 0.1 s on BlueROV2 Heavy: the loop diverges")
    fig.tight_layout(); fig.savefig(out / "fig7_divergence_0.1s.png", dpi=110); plt.close(fig)


def cross_checks(fmus, out):
    """fmpy master against the Rust master on 0-20 s, and the SSP in fmpy and libcosim on 0-1 s."""
    checks = []
    for controller in ("mcsmc", "lsm"):
        rust = rust_run(fmus, out, f"window_{controller}", controller, STEP, None, [], stop=20.0)
        started = time.perf_counter()
        py = fmpy_master.run(fmus, controller, STEP, 20.0)
        wall = time.perf_counter() - started
        ref = load(rust["csv"])
        diff = max(float(np.max(np.abs(py[c] - ref[c]))) for c in fmpy_master.COLUMNS[1:])
        checks.append((f"fmpy master vs Rust master, {controller.upper()}, 0-20 s, h = 0.25 ms",
                       f"max abs difference over all logged signals = {diff:.3g}",
                       f"fmpy {wall:.1f} s, Rust {rust['wall_seconds']:.2f} s"))
    path = ssp.build_ssp(fmus, out / "Experiment-Mcsmc.ssp", "mcsmc")
    ssp.build_ssp(fmus, out / "Experiment-Lsm.ssp", "lsm")
    started = time.perf_counter()
    result = ssp.simulate(path, stop_time=1.0, step_size=0.0001)
    wall = time.perf_counter() - started
    rust = load(rust_run(fmus, out, "window_mcsmc_fine", "mcsmc", 0.0001, None, [], stop=1.0, log_interval=0.0001)["csv"])
    # fmpy's SSP loop is Jacobi (outputs after the step), ours Gauss-Seidel: compare at t = 1 s.
    final = {n: result[f"Plant.eta[{i + 1}]"][-1] for i, n in enumerate(["x", "y", "z"])}
    diff = max(abs(final[n] - rust[n][-1]) for n in final)
    checks.append(("SSP Experiment-Mcsmc.ssp in fmpy (Jacobi) vs Rust master (Gauss-Seidel), h = 0.1 ms, t = 1 s",
                   f"max abs position difference = {diff:.3g} m", f"fmpy SSP {wall:.1f} s"))
    # A second, independent master: libcosim runs the same SSP (its own Jacobi loop).
    started = time.perf_counter()
    cosim = libcosim_master.simulate_ssp(path, stop_time=1.0, step_size=0.0001)
    wall = time.perf_counter() - started
    diff = max(abs(cosim[f"Plant.eta[{i + 1}]"][-1] - rust[n][-1]) for i, n in enumerate(["x", "y", "z"]))
    checks.append(("SSP Experiment-Mcsmc.ssp in libcosim (Jacobi) vs Rust master (Gauss-Seidel), h = 0.1 ms, t = 1 s",
                   f"max abs position difference = {diff:.3g} m", f"libcosim {wall:.1f} s"))
    return checks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fmus", type=pathlib.Path, default=ROOT / "fmus")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "results")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "rov-experiment"], cwd=ROOT, check=True)

    runs = {}
    for key, label, controller, step, vehicle, extra in SCENARIOS:
        print(f"running {label}", flush=True)
        runs[key] = rust_run(args.fmus, args.out, key, controller, step, vehicle, extra)
        runs[key]["label"] = label
    figures(args.out, runs)
    checks = cross_checks(args.fmus, args.out)

    lines = ["| run | converged after (s) | recovery after the 90 s jump (s) | RMS ‖e_pos‖ 10-200 s (m) | max steady-state error x / y / z (m) | chattering: TV(τ) per s, forces (N/s) / moments (N m/s) | peak force (N) | peak force after 10 s (N) | wall time (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key, r in runs.items():
        m = r["metrics"]
        if r["diverged"]:
            lines.append(f"| {r['label']} | diverged at t = {r['diverged']['time']:.1f} s ({r['diverged']['reason']}) | | | | | {fmt(m['peak_force'])} | | {r['wall_seconds']:.2f} |")
            continue
        e = " / ".join(fmt(x, 2) for x in m["max_error_steady"])
        lines.append(f"| {r['label']} | {fmt(m['convergence_time'])} | {fmt(m['recovery_time'])} | {fmt(m['rms_position_error'])} | {e} | "
                     f"{fmt(m['chattering_force'])} / {fmt(m['chattering_moment'])} | {fmt(m['peak_force'])} | {fmt(m['peak_force_after_10s'])} | {r['wall_seconds']:.2f} |")
    mc, ls = runs["mcsmc"]["metrics"], runs["lsm"]["metrics"]
    faster = (ls["convergence_time"] - mc["convergence_time"]) / ls["convergence_time"]
    within = max(mc["max_error_steady"]) <= 0.05
    claims = [
        f"- Claim 1, MCSMC steady-state error within ±0.05 m: **{'yes' if within else 'no'}** - max |e| per axis in steady state "
        f"(20-90 s and 120-200 s) is {max(mc['max_error_steady']):.2g} m (LSM without disturbance knowledge: {max(ls['max_error_steady']):.2g} m).",
        f"- Claim 2, MCSMC converges about 40 % faster than LSM: MCSMC reaches ‖e_pos‖ < 0.05 m to stay after "
        f"{mc['convergence_time']:.3f} s, LSM after {ls['convergence_time']:.3f} s: **{100 * faster:.0f} % faster** "
        f"(after the jump at 90 s: {mc['recovery_time']:.3f} s vs {ls['recovery_time']:.3f} s).",
        f"- Vehicle BlueROV2 Heavy, communication step 0.25 ms (Gauss-Seidel), paper gains, no thrust limits; "
        f"the paper's 0.1 s makes the MCSMC loop diverge on both vehicles (rows with h = 0.1 s).",
    ]
    table = "\n".join(lines)
    check_lines = ["| cross-check | result | wall time |", "|---|---|---|"] + [f"| {a} | {b} | {c} |" for a, b, c in checks]
    text = "# Reproduction of the paper's experiment\n\n" + table + "\n\n" + "\n".join(claims) + "\n\n" + "\n".join(check_lines) + "\n"
    (args.out / "metrics.md").write_text(text)
    (args.out / "metrics.json").write_text(json.dumps({k: {kk: (str(vv) if kk == "csv" else vv) for kk, vv in v.items()} for k, v in runs.items()}, indent=1))
    print(text)


if __name__ == "__main__":
    main()
