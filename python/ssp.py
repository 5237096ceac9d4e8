"""Builds the experiment as an SSP 1.0 archive (SystemStructure.ssd plus the five FMUs and
the parameter sets the components bind), and runs it in fmpy."""

import pathlib
import zipfile
from xml.sax.saxutils import quoteattr

from fmpy.ssp.ssd import ParameterSet, read_ssd, read_ssv

ROOT = pathlib.Path(__file__).resolve().parents[1]
ETA0 = [-2.0, 8.0, -2.0, 0.0, 0.0, 0.0]

SIX = [f"[{i}]" for i in range(1, 7)]


def ports(*names):
    return [n + i for n in names for i in SIX]


def components(controller):
    """(name, fmu, inputs, outputs, parameter set) of each element of the system."""
    model = {"mcsmc": "Mcsmc", "lsm": "Lsm"}[controller]
    controller_inputs = ports("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot")
    return [
        ("Trajectory", "Trajectory", [], ports("eta_d", "eta_d_dot", "eta_d_ddot"), None),
        ("Disturbance", "Disturbance", [], ports("tau_d"), None),
        ("Controller", model, controller_inputs, ports("tau"), "Controller.ssv"),
        ("Plant", "RovPlant", ports("tau", "tau_d"), ports("eta", "nu"), "Plant.ssv"),
    ]


CONNECTIONS = (
    [("Trajectory", p, "Controller", p) for p in ports("eta_d", "eta_d_dot", "eta_d_ddot")]
    + [("Plant", p, "Controller", p) for p in ports("eta", "nu")]
    + [("Controller", p, "Plant", p) for p in ports("tau")]
    + [("Disturbance", p, "Plant", p) for p in ports("tau_d")]
)


def parameter_set_xml(name, values):
    rows = "".join(
        f'    <ssv:Parameter name={quoteattr(k)}><ssv:Real value="{float(v)!r}"/></ssv:Parameter>\n' for k, v in values
    )
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssv:ParameterSet xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
        f'version="1.0" name="{name}">\n  <ssv:Parameters>\n{rows}  </ssv:Parameters>\n</ssv:ParameterSet>\n'
    )


def ssd_xml(controller, stop_time):
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" '
        f'name="RovExperiment{controller.capitalize()}">',
        '  <ssd:System name="Experiment">',
        "    <ssd:Elements>",
    ]
    for name, fmu, inputs, outputs, binding in components(controller):
        out.append(f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}.fmu">')
        out.append("        <ssd:Connectors>")
        for kind, names in (("input", inputs), ("output", outputs)):
            for c in names:
                out.append(f'          <ssd:Connector name="{c}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        out.append("        </ssd:Connectors>")
        if binding:
            out.append("        <ssd:ParameterBindings>")
            out.append(f'          <ssd:ParameterBinding source="resources/{binding}"/>')
            out.append("        </ssd:ParameterBindings>")
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    out.append("    <ssd:Connections>")
    for a, ac, b, bc in CONNECTIONS:
        out.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>')
    out.append("    </ssd:Connections>")
    out.append("  </ssd:System>")
    out.append(f'  <ssd:DefaultExperiment startTime="0" stopTime="{stop_time!r}"/>')
    out.append("</ssd:SystemStructureDescription>")
    return "\n".join(out) + "\n"


def build_ssp(fmu_dir, out_path, controller="mcsmc", vehicle="BlueROV2Heavy", stop_time=200.0):
    """Writes the SSP of the paper's experiment with `controller` and the vehicle
    parameter set parameters/<vehicle>.ssv bound to the plant and the controller."""
    vehicle_set = read_ssv(str(ROOT / "parameters" / f"{vehicle}.ssv"))
    vehicle_values = [(p.name, p.value) for p in vehicle_set.parameters]
    plant_values = vehicle_values + [(f"eta0[{i + 1}]", v) for i, v in enumerate(ETA0)]
    out_path = pathlib.Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_xml(controller, stop_time))
        z.writestr("resources/Plant.ssv", parameter_set_xml("Plant", plant_values))
        z.writestr("resources/Controller.ssv", parameter_set_xml("Controller", vehicle_values))
        for _, fmu, _, _, _ in components(controller):
            z.write(fmu_dir / f"{fmu}.fmu", f"resources/{fmu}.fmu")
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
                    p.value = float(p.value)
                    merged.parameters.append(p)
    return merged


def simulate(ssp_path, stop_time, step_size):
    from fmpy.ssp.simulation import simulate_ssp

    return simulate_ssp(str(ssp_path), stop_time=stop_time, step_size=step_size, parameter_set=bound_parameters(ssp_path))
