"""The controllers' integral action (docs/model.md E14) through fmpy, as a master sees it:
off by default (z stays 0), z = the integral of the held error in co-simulation, its rate
in model exchange, the anti-windup driven by alpha, and z kept in the FMU state."""

import ctypes

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave

ERROR = [0.4, -0.2, 0.1, 0.0, 0.0, 0.05]  # eta - eta_d, held


def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def open_fmu(fmu_dir, name, kind):
    path = str(fmu_dir / f"{name}.fmu")
    md = fmpy.read_model_description(path)
    unzipped = fmpy.extract(path)
    cls = FMU2Slave if kind == "cs" else FMU2Model
    fmu = cls(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier
              if kind == "cs" else md.modelExchange.modelIdentifier, instanceName=name)
    return fmu, vrs(md)


def start(fmu, refs, integral, extra=()):
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setBoolean([refs["integral"]], [integral])
    for name, value in extra:
        fmu.setReal([refs[name]], [value])
    fmu.exitInitializationMode()
    fmu.setReal([refs[f"eta[{i + 1}]"] for i in range(6)], ERROR)


def z_of(fmu, refs):
    return np.array(fmu.getReal([refs[f"integral.z[{i + 1}]"] for i in range(6)]))


@pytest.mark.parametrize("name", ["Mcsmc", "Lsm"])
def test_z_integrates_the_held_error_and_only_with_integral_action(fmu_dir, name):
    for integral in (False, True):
        fmu, refs = open_fmu(fmu_dir, name, "cs")
        start(fmu, refs, integral)
        tau_before = fmu.getReal([refs["tau[1]"]])[0]
        for k in range(10):
            fmu.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)  # raises unless OK
        z = z_of(fmu, refs)
        expected = np.array(ERROR) * 1.0 if integral else np.zeros(6)
        np.testing.assert_allclose(z, expected, rtol=1e-12, atol=1e-15)
        tau_after = fmu.getReal([refs["tau[1]"]])[0]
        assert (tau_after != tau_before) == integral, "z enters tau only with integral action"
        fmu.terminate()
        fmu.freeInstance()


@pytest.mark.parametrize("name", ["Mcsmc", "Lsm"])
def test_the_anti_windup_holds_z_while_the_thrusters_fall_short(fmu_dir, name):
    fmu, refs = open_fmu(fmu_dir, name, "cs")
    start(fmu, refs, True)
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)  # z grows from 0
    first = z_of(fmu, refs)
    fmu.setReal([refs["alpha"]], [0.5])  # only half of tau is produced
    for k in range(1, 5):
        fmu.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)
    np.testing.assert_array_equal(z_of(fmu, refs), first)
    # Saved and restored with the FMU state, then integrating again once alpha is back to 1.
    state = fmu.getFMUstate()
    fmu.setReal([refs["alpha"]], [1.0])
    fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.1)
    np.testing.assert_allclose(z_of(fmu, refs), first + 0.1 * np.array(ERROR), rtol=1e-12)
    fmu.setFMUstate(state)
    np.testing.assert_array_equal(z_of(fmu, refs), first)
    fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("name", ["Mcsmc", "Lsm"])
def test_model_exchange_gives_the_error_as_the_rate_of_z(fmu_dir, name):
    md = fmpy.read_model_description(str(fmu_dir / f"{name}.fmu"))
    assert md.numberOfContinuousStates == 6
    fmu, refs = open_fmu(fmu_dir, name, "me")
    start(fmu, refs, True)
    fmu.enterContinuousTimeMode()
    dx = np.zeros(6)
    fmu.getDerivatives(dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), dx.size)
    np.testing.assert_allclose(dx, ERROR, rtol=1e-12)  # the yaw error is wrapped
    x = np.full(6, 0.1)
    fmu.setContinuousStates(x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), x.size)
    np.testing.assert_allclose(z_of(fmu, refs), np.full(6, 0.1))
    fmu.terminate()
    fmu.freeInstance()
