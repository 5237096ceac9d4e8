//! The FMI 3.0 modelDescription.xml of a [`ModelInfo`], in either [`Form`] of its
//! [`Layout`]: from the same table as the FMI 2.0 description, deterministic, with an
//! instantiation token derived from the description itself.
//!
//! Enumerations are written as Int32 variables with min, max and their items in the
//! description, as in the FMI 2.0 descriptions: FMI 3.0 reads and writes Enumeration
//! variables through fmi3GetInt64/fmi3SetInt64, and keeping them Int32 gives a master one
//! way to address the same setting in both versions.

use std::fmt::Write;

use super::layout::{common, Form, Layout, Target};
use super::model_description::{described, escape, real, unit_definitions, GUID_PLACEHOLDER, UNITS};
use super::variables::{Bounds, Causality, Initial, Kind, ModelInfo, Variability, Variable};

/// The instantiation token of one form: a name-based (v5) UUID of its description with the
/// token left out. The two forms get different tokens, which is how the binary knows
/// which layout of value references an instance's master uses.
pub fn instantiation_token(info: &ModelInfo, form: Form) -> String {
    let namespace = uuid::Uuid::from_u128(0x5f1e_a0c4_9b7d_4c1e_8f0a_726f_762d_6633);
    let xml = render(info, &Layout::new(info, form), GUID_PLACEHOLDER);
    format!("{{{}}}", uuid::Uuid::new_v5(&namespace, xml.as_bytes()))
}

/// The FMI 3.0 model description of `info` in `form`, as it is written into the FMU.
pub fn model_description3_xml(info: &ModelInfo, form: Form) -> String {
    render(info, &Layout::new(info, form), &instantiation_token(info, form))
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

fn unit_of(v: &Variable) -> Option<&'static str> {
    match v.kind {
        Kind::Real { unit } => unit,
        _ => None,
    }
}

/// An array's description: what the elements' descriptions share, then what each adds
/// ("Thrust in the body frame; elements: surge force X, …"), and the elements' units if
/// they differ, since an FMI 3.0 array has one unit.
fn array_description(elements: &[Variable]) -> String {
    let first: Vec<char> = elements[0].description.chars().collect();
    let shared = elements.iter().fold(first.len(), |n, v| {
        v.description.chars().zip(&first).take(n).take_while(|(a, b)| a == *b).count()
    });
    let prefix: String = first[..shared].iter().collect();
    let mut text = match prefix.rfind(", ") {
        Some(cut) => {
            let items: Vec<&str> = elements.iter().map(|v| &v.description[cut + 2..]).collect();
            format!("{}; elements: {}", &prefix[..cut], items.join("; "))
        }
        None => elements[0].description.clone(),
    };
    if common(elements.iter().map(unit_of)).is_none() {
        let units: Vec<&str> = elements.iter().map(|v| unit_of(v).unwrap_or("1")).collect();
        let _ = write!(text, "; units: {}", units.join(", "));
    }
    text
}

/// The FMI 3.0 value references that the table variables `deps` belong to, sorted, once.
fn mapped(layout: &Layout, deps: impl IntoIterator<Item = u32>) -> Vec<u32> {
    let mut vrs: Vec<u32> = deps.into_iter().map(|d| layout.of_table[d as usize]).collect();
    vrs.sort_unstable();
    vrs.dedup();
    vrs
}

fn render(info: &ModelInfo, layout: &Layout, token: &str) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{}\"\n  instantiationToken=\"{token}\"\n  description=\"{}\"\n  generationTool=\"fmu-shell {}\"\n  variableNamingConvention=\"structured\">",
        escape(info.model_name),
        escape(info.description),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        "  <ModelExchange\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"{}\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    needsCompletedIntegratorStep=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
        info.model_identifier, info.directional_derivatives
    );
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"{}\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
        info.model_identifier, info.directional_derivatives
    );
    unit_definitions(&mut x, info);
    type_definitions(&mut x, info);

    x.push_str("  <LogCategories>\n");
    for (name, description) in super::logger::CATEGORIES {
        let _ = writeln!(x, "    <Category name=\"{name}\" description=\"{}\"/>", escape(description));
    }
    x.push_str("  </LogCategories>\n");

    let super::variables::DefaultExperiment { start_time, stop_time, tolerance, step_size } =
        info.default_experiment;
    let _ =
        write!(x, "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\"", real(start_time), real(stop_time));
    if let Some(tol) = tolerance {
        let _ = write!(x, " tolerance=\"{}\"", real(tol));
    }
    let _ = writeln!(x, " stepSize=\"{}\"/>", real(step_size));

    x.push_str("  <ModelVariables>\n");
    for (vr, v) in (0..).zip(&layout.variables) {
        match v.target {
            Target::Table { first, len } => {
                let elements = &info.variables[first as usize..(first + len) as usize];
                variable(&mut x, layout, vr, &v.name, elements, &v.dimensions);
            }
            Target::Time => {
                let _ = writeln!(
                    x,
                    "    <Float64 name=\"time\" valueReference=\"{vr}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\"/>"
                );
            }
            Target::EventIndicators { len, .. } => {
                let _ = write!(
                    x,
                    "    <Float64 name=\"{}\" valueReference=\"{vr}\" description=\"Event indicator (model exchange): an event occurs where it changes sign\" causality=\"local\" variability=\"continuous\" initial=\"calculated\"",
                    escape(&v.name)
                );
                if v.dimensions.is_empty() {
                    x.push_str("/>\n");
                } else {
                    let _ = writeln!(x, ">\n      <Dimension start=\"{len}\"/>\n    </Float64>");
                }
            }
        }
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let table_of = |vr: u32| match layout.variables[vr as usize].target {
        Target::Table { first, len } => &info.variables[first as usize..(first + len) as usize],
        _ => &[],
    };
    let outputs: Vec<u32> = (0..layout.variables.len() as u32)
        .filter(|&vr| table_of(vr).first().is_some_and(|v| v.causality == Causality::Output))
        .collect();
    let dependencies =
        |vr: u32| mapped(layout, table_of(vr).iter().flat_map(|v| v.dependencies.iter().copied()));
    for &vr in &outputs {
        unknown(&mut x, "Output", vr, &dependencies(vr));
    }
    // In the order of the state vector, which this order defines (FMI 3.0, 2.4.8).
    let mut derivatives: Vec<u32> = Vec::new();
    for &d in &info.derivatives {
        let vr = layout.of_table[d as usize];
        if !derivatives.contains(&vr) {
            derivatives.push(vr);
        }
    }
    for vr in derivatives {
        unknown(&mut x, "ContinuousStateDerivative", vr, &dependencies(vr));
    }
    // As in the FMI 2.0 description: in initialization an unknown depends on the inputs it
    // reads and on the parameters, from which the states follow.
    let parameters: Vec<u32> = (0..)
        .zip(&info.variables)
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(t, _)| t)
        .collect();
    for &vr in &outputs {
        let elements = table_of(vr);
        if elements[0].initial() == Some(Initial::Calculated) {
            let inputs = elements
                .iter()
                .flat_map(|v| v.dependencies.iter().copied())
                .filter(|&d| info.variables[d as usize].causality == Causality::Input);
            let deps = mapped(layout, inputs.chain(parameters.iter().copied()));
            unknown(&mut x, "InitialUnknown", vr, &deps);
        }
    }
    for vr in layout.event_indicators() {
        let _ = writeln!(x, "    <EventIndicator valueReference=\"{vr}\"/>");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

/// One Float64Type per unit, named after it, which the variables of that unit declare as
/// their type. The unit could be the variables' own attribute; through a type it reaches
/// importers that read units only from types (the `fmi` crate's, fmi-schema 0.8).
fn type_definitions(x: &mut String, info: &ModelInfo) {
    let used: Vec<_> =
        UNITS.iter().filter(|(name, _, _)| info.variables.iter().any(|v| unit_of(v) == Some(name))).collect();
    if used.is_empty() {
        return;
    }
    x.push_str("  <TypeDefinitions>\n");
    for (name, _, display) in used {
        let _ = write!(x, "    <Float64Type name=\"{0}\" unit=\"{0}\"", escape(name));
        if let Some((display, _)) = display {
            let _ = write!(x, " displayUnit=\"{display}\"");
        }
        x.push_str("/>\n");
    }
    x.push_str("  </TypeDefinitions>\n");
}

/// One variable over `elements` of the table (a scalar if `dimensions` is empty).
fn variable(x: &mut String, layout: &Layout, vr: u32, name: &str, elements: &[Variable], dimensions: &[u32]) {
    let v = &elements[0];
    let description = if elements.len() == 1 { described(v) } else { array_description(elements) };
    let element = match v.kind {
        Kind::Real { .. } => "Float64",
        Kind::Integer | Kind::Enumeration(_) => "Int32",
        Kind::Boolean => "Boolean",
    };
    let _ = write!(
        x,
        "    <{element} name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(name),
        escape(&description),
        causality_name(v.causality),
        variability_name(v.variability),
    );
    if v.initial() == Some(Initial::Calculated) {
        x.push_str(" initial=\"calculated\"");
    }
    if let Some(unit) = common(elements.iter().map(unit_of)).flatten() {
        let _ = write!(x, " declaredType=\"{}\"", escape(unit));
    }
    let bounds = match &v.kind {
        Kind::Enumeration(e) => Bounds::range(1.0, e.items.len() as f64),
        _ => v.bounds,
    };
    let number = |value: f64| match v.kind {
        Kind::Real { .. } => real(value),
        _ => (value as i64).to_string(),
    };
    // An array has one min and max: written where every element has the same bounds (the
    // shell checks each element against its own either way).
    if common(elements.iter().map(|e| e.bounds)).is_some() || elements.len() == 1 {
        if let Some(min) = bounds.min {
            let _ = write!(x, " min=\"{}\"", number(min));
        }
        if let Some(max) = bounds.max {
            let _ = write!(x, " max=\"{}\"", number(max));
        }
    }
    // nominal="1" is the default, and left out: the `fmi` crate's FMI 3.0 importer (fmi-schema
    // 0.8) refuses a nominal attribute on Float64 variables.
    if let Some(nominal) = common(elements.iter().map(|e| e.nominal)).flatten().filter(|&n| n != 1.0) {
        let _ = write!(x, " nominal=\"{}\"", real(nominal));
    }
    if elements.iter().all(|e| e.start.is_some()) {
        let starts: Vec<String> = elements
            .iter()
            .map(|e| {
                let start = e.start.expect("checked above");
                match e.kind {
                    Kind::Boolean => (start != 0.0).to_string(),
                    _ => number(start),
                }
            })
            .collect();
        let _ = write!(x, " start=\"{}\"", starts.join(" "));
    }
    if let Some(state) = v.derivative_of {
        let _ = write!(x, " derivative=\"{}\"", layout.of_table[state as usize]);
    }
    if dimensions.is_empty() {
        x.push_str("/>\n");
    } else {
        x.push_str(">\n");
        for d in dimensions {
            let _ = writeln!(x, "      <Dimension start=\"{d}\"/>");
        }
        let _ = writeln!(x, "    </{element}>");
    }
}

fn unknown(x: &mut String, element: &str, vr: u32, deps: &[u32]) {
    let list: Vec<String> = deps.iter().map(u32::to_string).collect();
    let kinds = vec!["dependent"; deps.len()].join(" ");
    let _ = writeln!(
        x,
        "    <{element} valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>",
        list.join(" ")
    );
}
