"""The experiment in a second FMI master: libcosim (libcosimpy from PyPI) runs the SSP,
i.e. the five FMUs, their connections and the bound parameter sets, with none of our code.
Its result is checked against the laws' convergence and against fmpy running the same SSP."""

import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "python"))
import libcosim_master  # noqa: E402
import ssp  # noqa: E402

STEP = 0.0001


def position_error(result, row):
    return float(np.sqrt(sum((result[f"Plant.eta[{i}]"][row] - result[f"Trajectory.eta_d[{i}]"][row]) ** 2 for i in (1, 2, 3))))


@pytest.fixture(scope="module")
def ssp_files(fmu_dir, tmp_path_factory):
    folder = tmp_path_factory.mktemp("ssp")
    return {c: ssp.build_ssp(fmu_dir, folder / f"Experiment-{c}.ssp", c) for c in ("mcsmc", "lsm")}


@pytest.mark.parametrize("controller", ["mcsmc", "lsm"])
def test_ssp_runs_in_libcosim_and_converges(ssp_files, controller):
    result = libcosim_master.simulate_ssp(ssp_files[controller], stop_time=2.0, step_size=STEP)
    assert len(result) == 20000
    assert result["time"][-1] == pytest.approx(2.0, abs=1e-12), "integer-nanosecond clock lands on 2 s"
    assert position_error(result, 0) > 8.0, "the plant starts at the eta0 bound by the SSP's parameter set"
    # Both laws reach the sliding surface well inside 2 s (MCSMC ~0.5 s, LSM ~1.5 s; SPEC §6);
    # the steady error of either stays far under the paper's 0.05 m band.
    assert position_error(result, -1) < 0.05


def test_libcosim_agrees_with_fmpy_on_the_same_ssp(ssp_files):
    stop = 1.0
    cosim = libcosim_master.simulate_ssp(ssp_files["mcsmc"], stop_time=stop, step_size=STEP)
    fmpy_result = ssp.simulate(ssp_files["mcsmc"], stop_time=stop, step_size=STEP)
    fmpy_row = {int(round(t / STEP)): i for i, t in enumerate(fmpy_result["time"])}
    # Both masters couple by Jacobi at the same step, but they sample the sources at
    # communication points one step apart, so positions differ by about h * |eta_d_dot|
    # (0.1 ms * 0.5 m/s = 5e-5 m) after the transient; 1 mm is twenty times that.
    for t in (0.6, 0.8, 1.0):
        k = int(round(t / STEP))
        diff = max(abs(cosim[f"Plant.eta[{i}]"][k - 1] - fmpy_result[f"Plant.eta[{i}]"][fmpy_row[k]]) for i in range(1, 7))
        assert diff < 1e-3, f"t = {t}: libcosim and fmpy differ by {diff}"
