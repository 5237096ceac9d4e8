"""The system under physical limits (plant, Thrusters, Current, controller, sources) as an
SSP, run as it is in fmpy and libcosim: the thrusters sit between controller and plant,
the current drives the plant, and both masters agree with each other and, within the
coupling's delay, with the Rust master."""

import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "python"))
import libcosim_master  # noqa: E402
import report  # noqa: E402
import scenario  # noqa: E402
import ssp  # noqa: E402

STOP = 6.0
NAMES = [f"Plant.eta[{i}]" for i in range(1, 4)]


@pytest.fixture(scope="module")
def realistic():
    return scenario.Scenario.load(ROOT / "experiment" / "scenarios" / "realistic.json")


def test_realistic_ssp_wires_thrusters_and_current(fmu_dir, realistic, tmp_path):
    run = realistic.runs["realistic_mcsmc"]
    wires = set((a, ac, b, bc) for a, ac, b, bc in ssp.connections(run))
    assert ("Controller", "tau[1]", "Thrusters", "tau_cmd[1]") in wires
    assert ("Thrusters", "tau[6]", "Plant", "tau[6]") in wires
    assert ("Current", "v_c[2]", "Plant", "v_c[2]") in wires
    assert not any(a == "Controller" and b == "Plant" for a, _, b, _ in wires)
    path = ssp.build_ssp(fmu_dir, tmp_path / "Realistic-Mcsmc.ssp", run)
    h = run.step
    cosim = libcosim_master.simulate_ssp(path, stop_time=STOP, step_size=h, outputs=NAMES)
    start = [cosim[n][0] for n in NAMES]
    assert np.allclose(start, [-4.0, -1.0, 6.0], atol=1e-2), f"the bound eta0 is applied: {start}"
    fmpy_end = ssp.at(ssp.simulate(path, stop_time=STOP, step_size=h), STOP, h)
    cosim_end = np.array([cosim[n][-1] for n in NAMES])
    assert np.abs(cosim_end - np.array([fmpy_end[n] for n in NAMES])).max() < 1e-3

    master = report.master()
    csv = tmp_path / "rust.csv"
    done = subprocess.run([str(master), "--scenario", str(realistic.folder / "realistic.json"), "--fmus", str(fmu_dir),
                           "--run", "realistic_mcsmc", "--stop", str(STOP), "--csv", str(csv)],
                          capture_output=True, text=True, check=True)
    assert json.loads(done.stdout)["diverged"] is None
    rust = report.load(csv)
    ours = np.array([rust[c][-1] for c in ("x", "y", "z")])
    # Jacobi (libcosim) against Gauss-Seidel (Rust): a step of delay per hop, mm here.
    assert np.abs(cosim_end - ours).max() < 0.05
    # The vehicle has closed most of its 1.7 m start error under the thrust limits.
    assert report.position_error(rust)[-1] < 0.6


def test_tether_run_ssp_wires_the_tether_and_libcosim_runs_it(fmu_dir, realistic, tmp_path):
    run = realistic.runs["realistic_tether_mcsmc"]
    assert run.tether["fmu"] == "Tether" and realistic.runs["realistic_current_mcsmc"].tether is None
    wires = set(ssp.connections(run))
    for i in range(1, 7):
        assert ("Plant", f"eta[{i}]", "Tether", f"eta[{i}]") in wires
        assert ("Plant", f"nu[{i}]", "Tether", f"nu[{i}]") in wires
        assert ("Tether", f"tau_ext[{i}]", "Plant", f"tau_ext[{i}]") in wires
    assert ("Current", "v_c[3]", "Tether", "v_c[3]") in wires
    # Its initial shape hangs to where the plant starts, whatever the master passes on
    # before initialization ends; the Current's Gauss-Markov switch is a Boolean.
    tether = {name: values for name, _, _, _, values in ssp.components(run)}["Tether"]
    assert [tether[f"eta[{i}]"] for i in range(1, 4)] == [-4.0, -1.0, 6.0]
    assert '<ssv:Boolean value="true"/>' in ssp.parameter_set_xml(
        [("gauss_markov.enabled", 1)], types={"gauss_markov.enabled": "Boolean"})
    path = ssp.build_ssp(fmu_dir, tmp_path / "Realistic-Tether-Mcsmc.ssp", run)
    pull = [f"Plant.tau_ext[{i}]" for i in range(1, 7)]
    cosim = libcosim_master.simulate_ssp(path, stop_time=STOP, step_size=run.step, outputs=NAMES + pull)
    start = [cosim[n][0] for n in NAMES]
    assert np.allclose(start, [-4.0, -1.0, 6.0], atol=1e-2), f"no kick from the tether at the start: {start}"
    force = np.array([cosim[n] for n in pull])
    assert np.isfinite(force).all() and np.abs(force).max() < 50.0
