"""Runs the experiment's SSP in libcosim (the Open Simulation Platform's co-simulation
library, through libcosimpy): a second FMI master, independent of fmpy, that reads the
SystemStructure.ssd, its parameter bindings and the five FMUs and nothing else of ours.

libcosim counts time in integer nanoseconds and steps all components in parallel from the
values of the previous communication point (a Jacobi scheme), as fmpy's simulate_ssp does.
"""

import numpy as np

NANOSECONDS = 1_000_000_000


def simulate_ssp(ssp_path, stop_time, step_size, outputs=None):
    """Runs `ssp_path` for `stop_time` seconds at the fixed `step_size` and returns a numpy
    structured array with `time` and the requested "Component.variable" outputs (default:
    the plant's eta and the trajectory's eta_d) at every communication point after t = 0."""
    from libcosimpy.CosimExecution import CosimExecution

    step_ns = int(round(step_size * NANOSECONDS))
    return _run(lambda: CosimExecution.from_ssp_file(str(ssp_path), step_size=step_ns), ssp_path,
                stop_time, step_size, outputs)


def simulate_osp(config_path, stop_time, step_size, outputs=None):
    """Runs an OSP system, given as its folder (holding OspSystemStructure.xml, as
    python/osp_system.py writes it) or as that file, with its FMUs'
    <modelName>_OspModelDescription.xml next to them for the variable-group connections, as
    simulate_ssp runs an SSP. The file's own BaseStepSize is the step: `step_size` only
    tells how many steps `stop_time` is."""
    from libcosimpy.CosimExecution import CosimExecution

    return _run(lambda: CosimExecution.from_osp_config_file(str(config_path)), config_path,
                stop_time, step_size, outputs)


def _run(create_execution, path, stop_time, step_size, outputs):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import get_last_error_message

    log_output_level(CosimLogLevel.ERROR)
    if outputs is None:
        outputs = [f"Plant.eta[{i}]" for i in range(1, 7)] + [f"Trajectory.eta_d[{i}]" for i in range(1, 7)]
    step_ns = int(round(step_size * NANOSECONDS))
    steps = int(round(stop_time / step_size))
    try:
        execution = create_execution()
    except AssertionError as error:
        raise RuntimeError(f"libcosim refused {path}: {get_last_error_message()}") from error

    observer = CosimObserver.create_time_series(buffer_size=steps + 1)
    execution.add_observer(observer)
    observed = []
    for name in outputs:
        component, variable = name.split(".", 1)
        index = execution.slave_index_from_instance_name(component)
        references = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        if variable not in references:
            raise KeyError(f"{component} has no variable {variable}")
        observer.start_time_series(index, references[variable], CosimVariableType.REAL)
        observed.append((name, index, references[variable]))

    if not execution.simulate_until(steps * step_ns):
        raise RuntimeError(f"libcosim stopped before {stop_time} s: {get_last_error_message()}")

    columns = {}
    time = None
    for name, index, reference in observed:
        times, _, values = observer.time_series_real_samples(index, reference, from_step=1, sample_count=steps)
        if len(values) != steps:
            raise RuntimeError(f"{name}: {len(values)} samples for {steps} steps")
        time = np.asarray(times, dtype=np.int64)
        columns[name] = np.asarray(values)
    result = np.zeros(steps, dtype=[("time", float)] + [(n, float) for n in columns])
    result["time"] = time / NANOSECONDS
    for name, values in columns.items():
        result[name] = values
    return result
