"""The reports' tables from what the Rust master prints: a metric whose window holds no
sample of the run (a run that ends before the steady-state window, the RMS window or the
jump) is null in the master's JSON and reads "no data" in the tables and claims, never 0
(docs/experiment.md §4)."""

import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "python"))
import realistic_report  # noqa: E402
import report  # noqa: E402
import scenario  # noqa: E402

SHORT = 10.0


@pytest.fixture(scope="module")
def executable():
    return report.master()


def short_runs(executable, fmu_dir, tmp_path, scenario_path, keys, stop=SHORT):
    """The scenario's runs `keys` cut at `stop`, as the reports hold them."""
    loaded = scenario.Scenario.load(scenario_path)
    rust = report.Master(executable, scenario_path, fmu_dir)
    runs = {}
    for key in keys:
        run = loaded.runs[key]
        runs[key] = rust.run(tmp_path / f"{key}.csv", "--run", key, "--stop", stop)
        runs[key].update(label=run.label, controller_name=run.controller_name, paper_step=run.paper_step)
    return runs


def row(table, label):
    """The cells of the table row of `label`."""
    line = next(line for line in table.splitlines() if line.startswith(f"| {label} |"))
    return [cell.strip() for cell in line.strip().strip("|").split("|")]


def test_a_10_s_run_of_the_paper_has_no_steady_state_data_not_zero(executable, fmu_dir, tmp_path):
    runs = short_runs(executable, fmu_dir, tmp_path, scenario.PAPER, ["mcsmc", "lsm"])
    for r in runs.values():
        m = r["metrics"]
        assert m["max_error_steady"] is None, "the steady-state windows start at 20 s"
        assert m["chattering_force"] is None and m["chattering_moment"] is None
        assert m["recovery_time"] is None, "the run ends before the jump at 90 s"
        assert isinstance(m["convergence_time"], float), "0-10 s is enough to converge"
    table = report.table(runs, wall_time=False)
    header = [cell.strip() for cell in table.splitlines()[0].strip("|").split("|")]
    for r in runs.values():
        cells = dict(zip(header, row(table, r["label"])))
        assert cells["max steady-state error x / y / z (m)"] == "no data"
        assert cells["chattering: TV(τ) per s, forces (N/s) / moments (N·m/s)"] == "no data / no data"
        assert cells["recovery after the 90 s jump (s)"] == "no data"
        assert cells["converged after (s)"] == report.fmt(r["metrics"]["convergence_time"])
    assert "0 / 0 / 0" not in table
    claims = "\n".join(report.claims(runs))
    assert "Claim 1, MCSMC steady-state error within ±0.05 m: **not measurable** - no sample" in claims
    assert "after the jump at 90 s: no data vs no data" in claims


def test_a_10_s_run_under_physical_limits_has_no_steady_state_or_rms_data(executable, fmu_dir, tmp_path):
    if not (fmu_dir / "Thrusters.fmu").exists():
        pytest.skip("no Thrusters.fmu")
    runs = short_runs(executable, fmu_dir, tmp_path, realistic_report.REALISTIC, ["realistic_mcsmc", "realistic_lsm"])
    table = realistic_report.table(runs, wall_time=False)
    header = [cell.strip() for cell in table.splitlines()[0].strip("|").split("|")]
    for r in runs.values():
        assert r["metrics"]["rms_position_error"] is None, "the RMS is taken from 30 s"
        cells = dict(zip(header, row(table, r["label"])))
        assert cells["max steady-state error x / y / z (m)"] == "no data"
        assert cells["RMS ‖e_pos‖ 30–10 s (m)"] == "no data"
        assert cells["time in saturation (%)"] != "no data", "the thrusters are sampled from the start"
    claims = "\n".join(realistic_report.claims(runs))
    assert "**not measurable** - no sample of the run falls after 60 s" in claims


def test_a_time_that_never_settles_is_never_and_no_sample_is_no_data():
    assert report.fmt("never") == "never"
    assert report.fmt(None) == "no data"
    assert report.fmt_axes(None) == "no data"
    assert report.fmt_axes([0.0, 0.001, 0.5]) == "0 / 0.001 / 0.5"
    assert realistic_report.fmt("never") == "not within tolerance"
    assert realistic_report.fmt(None) == "no data"


def test_the_roll_drive_numbers_find_a_thrust_line_and_the_time_at_a_limit():
    """realistic_report's "What drives fig. 9" on a made-up log: thrust at 0.5 Hz (10 N) and
    0.2 Hz (3 N) about 5 N, one thruster held at its reverse limit for a quarter of the
    window, and a roll turning 0.1 turns/s."""
    t = np.round(np.arange(0.0, 200.0 + 1e-9, 0.1), 10)
    thrust = 5 + 10 * np.sin(np.pi * t) + 3 * np.sin(0.4 * np.pi * t)
    columns = {"time": t, "phi": 0.2 * np.pi * t}
    for i in range(1, 9):
        columns[f"F{i}"] = thrust.copy()
    steady = t > 60
    held = steady & (t <= 60 + 140 / 4)
    columns["F7"] = np.where(held, -39.9, thrust)
    data = np.rec.fromarrays(list(columns.values()), names=list(columns))
    run = {"definitions": {"steady": [[60.0, None]]}}
    m = realistic_report.roll_drive_numbers(run, data, (-39.9, 51.5), 0.5)
    assert m["dominant_hz"] == pytest.approx(0.5, abs=m["resolution"])
    # Three thrusters at 10 N, the held one at about three quarters of that.
    assert 8.5 < m["amplitude_at_wave"] < 10.5
    assert m["at_limit"] == pytest.approx(0.25, abs=0.01)
    assert m["roll_turns_per_s"] == pytest.approx(0.1, rel=1e-3)
    assert m["roll_peak_deg"] == pytest.approx(180, abs=20)
