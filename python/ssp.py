"""Builds the experiment as an SSP 1.0 archive (SystemStructure.ssd plus the five FMUs and
the parameter sets the components bind, taken from the scenario file), and runs it in
fmpy.

The archive loads as it is in every master we know of:
- every component's parameter set has the same name, PARAMETER_SET: ecos applies a set
  only when it is named in `init(parameter_set=...)`, and then only the sets of that name,
  so one name binds all components at once (libcosim applies each component's bindings
  whatever their name; fmpy reads them and applies none, see `simulate`);
- the System carries the `org.openmodelica` annotation (its fixed-step master and step),
  without which OMSimulator refuses the SSD (`[NewSystem] internal error`)."""

import pathlib
import sys
import zipfile
from xml.sax.saxutils import quoteattr

import numpy as np
from fmpy import read_model_description
from fmpy.ssp.ssd import ParameterSet, read_ssd

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import scenario  # noqa: E402

SIX = [f"[{i}]" for i in range(1, 7)]
# The one name of every component's parameter set (see the module documentation).
PARAMETER_SET = "experiment"
OMS_NAMESPACE = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"


def ports(*names):
    return [n + i for n in names for i in SIX]


CURRENT = [f"v_c[{i}]" for i in range(1, 4)]


def vector(name, n=3):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


# What the Sensors FMU measures and the Navigation FMU takes in, by the same names
# (docs/sensors.md, docs/navigation.md): each sensor's values, its `valid` flag (Boolean)
# and the time its sample describes.
SENSOR_PORTS = [
    *vector("imu.omega"), *vector("imu.f"), "imu.valid", "imu.time",
    *vector("ahrs.attitude"), "ahrs.valid", "ahrs.time",
    "depth.z", "depth.valid", "depth.time",
    *vector("dvl.v"), "dvl.valid", "dvl.time",
    *vector("usbl.p"), "usbl.valid", "usbl.time",
]
ESTIMATE = ports("eta_hat", "nu_hat")


def connector_type(name):
    """The SSP connector type of a port: the sensors' valid flags are Booleans."""
    return "Boolean" if name.endswith(".valid") else "Real"


def components(run):
    """(name, fmu, inputs, outputs, parameter values) of each element of the system for a
    scenario.Run; a component whose values are empty binds no parameter set. With thrusters
    the controller's tau goes to them and theirs to the plant; with a current its v_c
    goes to the plant's; with a tether the plant's eta and nu (and the current's v_c) go
    to it and its tau_ext to the plant's."""
    controller_inputs = ports("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot")
    plant_inputs = ports("tau", "tau_d") + (CURRENT if run.current else []) + (ports("tau_ext") if run.tether else [])
    plant_outputs = ports("eta", "nu") + (ports("nu_dot") if run.navigation else [])
    out = [
        ("Trajectory", "Trajectory", [], ports("eta_d", "eta_d_dot", "eta_d_ddot"), run.trajectory),
        ("Disturbance", "Disturbance", [], ports("tau_d"), run.disturbance),
        ("Controller", run.controller_fmu, controller_inputs, ports("tau"), run.controller_parameters),
        ("Plant", "RovPlant", plant_inputs, plant_outputs, run.plant),
    ]
    if run.thrusters:
        t = run.thrusters
        out.append(("Thrusters", t["fmu"], ports("tau_cmd"), ports("tau"), dict(t.get("parameters", {}))))
    if run.current:
        c = run.current
        out.append(("Current", c["fmu"], [], CURRENT, dict(c.get("parameters", {}))))
    if run.navigation:
        s, f = run.navigation["sensors"], run.navigation["filter"]
        out.append(("Sensors", s["fmu"], ports("eta", "nu", "nu_dot"), SENSOR_PORTS, dict(s.get("parameters", {}))))
        out.append(("Navigation", f["fmu"], SENSOR_PORTS, ESTIMATE, dict(f.get("parameters", {}))))
    if run.tether:
        t = run.tether
        tether_inputs = ports("eta", "nu") + (CURRENT if run.current else [])
        # The tether takes its initial shape from its inputs at initialization, which a
        # master need not have passed on from the plant by then: they start where the
        # plant does.
        start = {f"{port}{i}": float(run.plant.get(f"{port}0{i}", 0.0)) for port in ("eta", "nu") for i in SIX}
        out.append(("Tether", t["fmu"], tether_inputs, ports("tau_ext"), {**start, **t.get("parameters", {})}))
    return out


def connections(run):
    """(start element, start connector, end element, end connector) of every connection."""
    thrust = "Thrusters" if run.thrusters else "Plant"
    # Flying on estimates, the controller's eta and nu are the filter's eta_hat and nu_hat.
    state = (
        [("Navigation", p, "Controller", q) for p, q in zip(ESTIMATE, ports("eta", "nu"))]
        if run.navigation
        else [("Plant", p, "Controller", p) for p in ports("eta", "nu")]
    )
    out = (
        [("Trajectory", p, "Controller", p) for p in ports("eta_d", "eta_d_dot", "eta_d_ddot")]
        + state
        + [("Controller", p, thrust, q) for p, q in zip(ports("tau"), ports("tau_cmd" if run.thrusters else "tau"))]
        + [("Disturbance", p, "Plant", p) for p in ports("tau_d")]
    )
    if run.thrusters:
        out += [("Thrusters", p, "Plant", p) for p in ports("tau")]
    if run.current:
        out += [("Current", p, "Plant", p) for p in CURRENT]
    if run.navigation:
        out += [("Plant", p, "Sensors", p) for p in ports("eta", "nu", "nu_dot")]
        out += [("Sensors", p, "Navigation", p) for p in SENSOR_PORTS]
    if run.tether:
        out += [("Plant", p, "Tether", p) for p in ports("eta", "nu")]
        if run.current:
            out += [("Current", p, "Tether", p) for p in CURRENT]
        out += [("Tether", p, "Plant", p) for p in ports("tau_ext")]
    return out


# The paper's system (no thrusters, no current).
CONNECTIONS = (
    [("Trajectory", p, "Controller", p) for p in ports("eta_d", "eta_d_dot", "eta_d_ddot")]
    + [("Plant", p, "Controller", p) for p in ports("eta", "nu")]
    + [("Controller", p, "Plant", p) for p in ports("tau")]
    + [("Disturbance", p, "Plant", p) for p in ports("tau_d")]
)


def ssv_value(v, kind=None):
    """A value as the scenario file types it: JSON integers set Integer parameters (the
    enumeration codes, e.g. the Thrusters' `dynamics`), numbers with a point Real ones;
    a parameter the FMU declares Boolean (`kind`, e.g. the Current's
    `gauss_markov.enabled`, written 1 or 0 in the file) is a Boolean."""
    if kind == "Boolean":
        return f'<ssv:Boolean value="{str(bool(v)).lower()}"/>'
    if isinstance(v, bool):
        return f'<ssv:Boolean value="{str(v).lower()}"/>'
    if isinstance(v, int):
        return f'<ssv:Integer value="{v}"/>'
    return f'<ssv:Real value="{float(v)!r}"/>'


def parameter_set_xml(values, name=PARAMETER_SET, types=None):
    """The parameter set of (name, value) pairs; `types` ({name: FMI type}) marks the
    Booleans."""
    types = types or {}
    rows = "".join(f"    <ssv:Parameter name={quoteattr(k)}>{ssv_value(v, types.get(k))}</ssv:Parameter>\n"
                   for k, v in values)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssv:ParameterSet xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
        f'version="1.0" name="{name}">\n  <ssv:Parameters>\n{rows}  </ssv:Parameters>\n</ssv:ParameterSet>\n'
    )


def ssd_xml(run):
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
        f'xmlns:oms="{OMS_NAMESPACE}" version="1.0" '
        f'name="RovExperiment{run.controller.capitalize()}">',
        '  <ssd:System name="Experiment">',
        "    <ssd:Elements>",
    ]
    for name, fmu, inputs, outputs, values in components(run):
        out.append(f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}.fmu">')
        out.append("        <ssd:Connectors>")
        for kind, names in (("input", inputs), ("output", outputs)):
            for c in names:
                out.append(f'          <ssd:Connector name="{c}" kind="{kind}"><ssc:{connector_type(c)}/></ssd:Connector>')
        out.append("        </ssd:Connectors>")
        if values:
            out.append("        <ssd:ParameterBindings>")
            out.append(f'          <ssd:ParameterBinding source="resources/{name}.ssv"/>')
            out.append("        </ssd:ParameterBindings>")
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    out.append("    <ssd:Connections>")
    for a, ac, b, bc in connections(run):
        out.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>')
    out.append("    </ssd:Connections>")
    # What OMSimulator writes on a weakly coupled (co-simulation) system, and needs to
    # read back: its fixed-step master and the communication step.
    out.append("    <ssd:Annotations>")
    out.append('      <ssc:Annotation type="org.openmodelica">')
    out.append("        <oms:Annotations>")
    out.append("          <oms:SimulationInformation>")
    out.append(f'            <oms:FixedStepMaster description="oms-ma" stepSize="{float(run.step)!r}" '
               'absoluteTolerance="0.0001" relativeTolerance="0.0001"/>')
    out.append("          </oms:SimulationInformation>")
    out.append("        </oms:Annotations>")
    out.append("      </ssc:Annotation>")
    out.append("    </ssd:Annotations>")
    out.append("  </ssd:System>")
    out.append(f'  <ssd:DefaultExperiment startTime="0" stopTime="{float(run.stop_time)!r}"/>')
    out.append("</ssd:SystemStructureDescription>")
    return "\n".join(out) + "\n"


def build_ssp(fmu_dir, out_path, run="mcsmc"):
    """Writes the SSP of one run of the scenario (a scenario.Run, or a controller name for
    the paper scenario's defaults with that controller): the vehicle's parameter set and
    the component's own parameters bound to the plant and the controller."""
    if isinstance(run, str):
        run = scenario.Scenario.load().run(run)
    out_path = pathlib.Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_xml(run))
        for name, fmu, _, _, values in components(run):
            path = pathlib.Path(fmu_dir) / f"{fmu}.fmu"
            if values:
                types = {v.name: v.type for v in read_model_description(str(path), validate=False).modelVariables}
                z.writestr(f"resources/{name}.ssv", parameter_set_xml(values.items(), types=types))
            z.write(path, f"resources/{fmu}.fmu")
    return out_path


def bound_parameters(ssp_path):
    """The SSP's own parameter bindings as one fmpy ParameterSet with names prefixed by
    their component: fmpy's simulate_ssp applies such a set but not the bindings."""
    ssd = read_ssd(str(ssp_path))
    merged = ParameterSet(name="bindings")
    merged.parameters = []
    for element in ssd.system.elements:
        for binding in element.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    p.name = f"{element.name}.{p.name}"
                    p.value = {"true": 1.0, "false": 0.0}.get(p.value) if p.type == "Boolean" else float(p.value)
                    merged.parameters.append(p)
    return merged


def simulate(ssp_path, stop_time, step_size):
    """Runs the SSP in fmpy's simulate_ssp (Jacobi: every component steps t -> t + h from the
    values of t, then the connections are applied). simulate_ssp reads the components'
    parameter bindings but does not apply them (the plant would start at the origin, the
    controller run with its default gains): they are passed to it here as the one
    parameter set it does apply (`bound_parameters`). It also starts every connection at
    0 for the first step, where libcosim and ecos pass the FMUs' initial outputs on, so its
    run lags theirs by two steps. fmpy labels each row with the
    communication point the step started from, but reads its values after the step; the
    `time` returned here is the time those values belong to, t + h. fmpy advances its clock
    by adding h, so its rows do not land exactly on k h and it may take one step more than
    stop_time / step_size: pick rows by time (`at`), not by position."""
    from fmpy.ssp.simulation import simulate_ssp

    result = simulate_ssp(str(ssp_path), stop_time=stop_time, step_size=step_size,
                          parameter_set=bound_parameters(ssp_path))
    result["time"] += step_size
    return result


def at(result, t, step_size):
    """The row of a result whose time is t (within half a step), or an error if there is none."""
    rows = np.flatnonzero(np.abs(result["time"] - t) < step_size / 2)
    if len(rows) != 1:
        raise ValueError(f"{len(rows)} rows at t = {t} (times {result['time'][0]} ... {result['time'][-1]})")
    return result[rows[0]]
