"""Shared fixtures: the FMUs built once per session by fmu-build."""

import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"


@pytest.fixture(scope="session")
def fmu_dir():
    subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", "--out", str(FMU_DIR)],
        cwd=ROOT,
        check=True,
    )
    return FMU_DIR


@pytest.fixture(scope="session")
def plant_fmu(fmu_dir):
    return str(fmu_dir / "RovPlant.fmu")
