//! modelDescription.xml, generated from a [`ModelInfo`]: no binary is loaded, nothing
//! depends on the clock, so identical tables give identical bytes.

use std::fmt::Write;

use super::variables::{Causality, Initial, Kind, ModelInfo, Variability};

/// A unit: its name, its (kg, m, s, rad) exponents and, for angles, a display unit
/// with its factor.
pub(super) type UnitDefinition = (&'static str, [i32; 4], Option<(&'static str, f64)>);

/// SI decomposition of each unit the FMUs use.
pub(super) const UNITS: &[UnitDefinition] = &[
    ("1/s", [0, 0, -1, 0], None),
    ("1/s2", [0, 0, -2, 0], None),
    ("J", [1, 2, -2, 0], None),
    ("N", [1, 1, -2, 0], None),
    ("N.m", [1, 2, -2, 0], None),
    ("N.m.s/rad", [1, 2, -1, -1], None),
    ("N.m.s2/rad2", [1, 2, 0, -2], None),
    ("N.s", [1, 1, -1, 0], None),
    ("N.s/m", [1, 0, -1, 0], None),
    ("N.s2/m2", [1, -1, 0, 0], None),
    ("Pa", [1, -1, -2, 0], None),
    ("kg", [1, 0, 0, 0], None),
    ("kg.m", [1, 1, 0, 0], None),
    ("kg.m2", [1, 2, 0, 0], None),
    ("kg/m", [1, -1, 0, 0], None),
    ("kg/m3", [1, -3, 0, 0], None),
    ("m", [0, 1, 0, 0], None),
    ("m.s", [0, 1, 1, 0], None),
    ("m/s", [0, 1, -1, 0], None),
    ("m/s2", [0, 1, -2, 0], None),
    ("m2", [0, 2, 0, 0], None),
    ("m2/s2", [0, 2, -2, 0], None),
    ("m2/s4", [0, 2, -4, 0], None),
    ("m3", [0, 3, 0, 0], None),
    ("rad", [0, 0, 0, 1], Some(("deg", 57.295_779_513_082_32))),
    ("rad.s", [0, 0, 1, 1], Some(("deg.s", 57.295_779_513_082_32))),
    ("rad/s", [0, 0, -1, 1], Some(("deg/s", 57.295_779_513_082_32))),
    ("rad/s2", [0, 0, -2, 1], Some(("deg/s2", 57.295_779_513_082_32))),
    ("rad2", [0, 0, 0, 2], None),
    ("rad2/s2", [0, 0, -2, 2], None),
    ("s", [0, 0, 1, 0], None),
];

/// Placeholder standing in for the GUID while the GUID itself is derived.
pub(super) const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// A name-based (v5) UUID of the description with the GUID left out: any change to the
/// table gives a new GUID, and the same table always gives the same one.
pub fn derive_guid(info: &ModelInfo) -> String {
    let namespace = uuid::Uuid::from_u128(0x5f1e_a0c4_9b7d_4c1e_8f0a_726f_762d_666d);
    let xml = render(info, GUID_PLACEHOLDER);
    format!("{{{}}}", uuid::Uuid::new_v5(&namespace, xml.as_bytes()))
}

/// The model description of `info`, as it is written into the FMU.
pub fn model_description_xml(info: &ModelInfo) -> String {
    render(info, &info.guid)
}

pub(super) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Shortest text that parses back to the same f64.
pub(super) fn real(value: f64) -> String {
    let text = format!("{value:?}");
    text.strip_suffix(".0").map(str::to_owned).unwrap_or(text)
}

fn render(info: &ModelInfo, guid: &str) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{}\"\n  guid=\"{guid}\"\n  description=\"{}\"\n  generationTool=\"fmu-shell {}\"\n  variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"{}\">",
        escape(info.model_name),
        escape(info.description),
        env!("CARGO_PKG_VERSION"),
        info.event_indicators,
    );
    // Both interfaces from one binary: libcosim and other masters refuse ME-only FMUs.
    let _ = writeln!(
        x,
        "  <ModelExchange\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    completedIntegratorStepNotNeeded=\"true\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"{}\"/>",
        info.model_identifier,
        info.directional_derivatives
    );
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"{}\"/>",
        info.model_identifier,
        info.directional_derivatives
    );

    unit_definitions(&mut x, info);

    // No TypeDefinitions: enumerations are written as Integer variables with their items
    // in the description, because libcosim ignores FMI 2.0 Enumeration variables and a
    // setting it cannot reach is a setting half the maritime masters cannot reach.

    x.push_str("  <LogCategories>\n");
    for (name, description) in super::logger::CATEGORIES {
        let _ = writeln!(x, "    <Category name=\"{name}\" description=\"{}\"/>", escape(description));
    }
    x.push_str("  </LogCategories>\n");

    let super::variables::DefaultExperiment {
        start_time: start,
        stop_time: stop,
        tolerance,
        step_size: step,
    } = info.default_experiment;
    let _ = write!(x, "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\"", real(start), real(stop));
    if let Some(tol) = tolerance {
        let _ = write!(x, " tolerance=\"{}\"", real(tol));
    }
    let _ = writeln!(x, " stepSize=\"{}\"/>", real(step));

    x.push_str("  <ModelVariables>\n");
    for (index, v) in info.variables.iter().enumerate() {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        };
        let variability = match v.variability {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
            Variability::Discrete => "discrete",
        };
        let _ = write!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{index}\" description=\"{}\" causality=\"{causality}\" variability=\"{variability}\"",
            index + 1,
            escape(&v.name),
            escape(&described(v)),
        );
        if v.initial() == Some(Initial::Calculated) {
            x.push_str(" initial=\"calculated\"");
        }
        x.push_str(">\n");
        let mut attrs = String::new();
        if let Some(start) = v.start {
            match v.kind {
                Kind::Boolean => {
                    let _ = write!(attrs, " start=\"{}\"", start != 0.0);
                }
                Kind::Real { .. } => {
                    let _ = write!(attrs, " start=\"{}\"", real(start));
                }
                Kind::Integer | Kind::Enumeration(_) => {
                    let _ = write!(attrs, " start=\"{}\"", start as i64);
                }
            }
        }
        let bounds = match &v.kind {
            Kind::Enumeration(e) => super::variables::Bounds::range(1.0, e.items.len() as f64),
            _ => v.bounds,
        };
        let bound = |x: f64| match v.kind {
            Kind::Real { .. } => real(x),
            _ => (x as i64).to_string(),
        };
        if let Some(min) = bounds.min {
            let _ = write!(attrs, " min=\"{}\"", bound(min));
        }
        if let Some(max) = bounds.max {
            let _ = write!(attrs, " max=\"{}\"", bound(max));
        }
        if let Some(nominal) = v.nominal {
            let _ = write!(attrs, " nominal=\"{}\"", real(nominal));
        }
        if let Some(state) = v.derivative_of {
            let _ = write!(attrs, " derivative=\"{}\"", state + 1);
        }
        match &v.kind {
            Kind::Real { unit: Some(unit) } => {
                let display =
                    UNITS.iter().find(|(n, _, _)| n == unit).and_then(|(_, _, d)| d.map(|(name, _)| name));
                let _ = write!(x, "      <Real unit=\"{}\"", escape(unit));
                if let Some(display) = display {
                    let _ = write!(x, " displayUnit=\"{display}\"");
                }
                let _ = writeln!(x, "{attrs}/>");
            }
            Kind::Real { unit: None } => {
                let _ = writeln!(x, "      <Real{attrs}/>");
            }
            Kind::Integer | Kind::Enumeration(_) => {
                let _ = writeln!(x, "      <Integer{attrs}/>");
            }
            Kind::Boolean => {
                let _ = writeln!(x, "      <Boolean{attrs}/>");
            }
        }
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<(usize, &super::variables::Variable)> =
        info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for (index, v) in &outputs {
            unknown(&mut x, *index, v);
        }
        x.push_str("    </Outputs>\n");
        if !info.derivatives.is_empty() {
            x.push_str("    <Derivatives>\n");
            for &vr in &info.derivatives {
                unknown(&mut x, vr as usize, &info.variables[vr as usize]);
            }
            x.push_str("    </Derivatives>\n");
        }
        // Calculated outputs are the initial unknowns. During initialization the states are
        // not known yet: they follow from the parameters, so an unknown depends on the
        // inputs it depends on in continuous time and on the parameters, never on an input
        // it does not read (a state output does not wait for an input that only drives it).
        let parameters: Vec<usize> = (0..info.variables.len())
            .filter(|&i| info.variables[i].causality == Causality::Parameter)
            .collect();
        x.push_str("    <InitialUnknowns>\n");
        for (index, v) in &outputs {
            if v.initial() == Some(Initial::Calculated) {
                let mut deps: Vec<usize> = v
                    .dependencies
                    .iter()
                    .map(|&d| d as usize)
                    .filter(|&d| info.variables[d].causality == Causality::Input)
                    .chain(parameters.iter().copied())
                    .collect();
                deps.sort_unstable();
                deps.dedup();
                unknown_with(&mut x, *index, &deps);
            }
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

/// UnitDefinitions (the same element in FMI 2.0 and 3.0): only the units this FMU uses,
/// in a fixed order.
pub(super) fn unit_definitions(x: &mut String, info: &ModelInfo) {
    let used: Vec<_> = UNITS
        .iter()
        .filter(|(name, _, _)| {
            info.variables.iter().any(|v| matches!(v.kind, Kind::Real { unit: Some(u) } if u == *name))
        })
        .collect();
    for v in &info.variables {
        if let Kind::Real { unit: Some(u) } = v.kind {
            assert!(UNITS.iter().any(|(n, _, _)| *n == u), "unit {u} of {} has no definition", v.name);
        }
    }
    if !used.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for (name, [kg, m, s, rad], display) in used {
            let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", escape(name));
            for (attr, exp) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
                if *exp != 0 {
                    let _ = write!(x, " {attr}=\"{exp}\"");
                }
            }
            x.push_str("/>\n");
            if let Some((display_name, factor)) = display {
                let _ =
                    writeln!(x, "      <DisplayUnit name=\"{display_name}\" factor=\"{}\"/>", real(*factor));
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }
}

/// A variable's description; an enumeration's also lists its items, which the Integer
/// variable standing for it cannot declare otherwise.
pub(super) fn described(v: &super::variables::Variable) -> String {
    match &v.kind {
        Kind::Enumeration(e) => format!("{} ({})", v.description, e.listing()),
        _ => v.description.clone(),
    }
}

/// A ModelStructure `Unknown` with its dependencies (0-based variable indices).
fn unknown(x: &mut String, index: usize, v: &super::variables::Variable) {
    let deps: Vec<usize> = v.dependencies.iter().map(|&d| d as usize).collect();
    unknown_with(x, index, &deps);
}

fn unknown_with(x: &mut String, index: usize, deps: &[usize]) {
    let deps: Vec<String> = deps.iter().map(|d| (d + 1).to_string()).collect();
    let kinds = vec!["dependent"; deps.len()].join(" ");
    let _ = writeln!(
        x,
        "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>",
        index + 1,
        deps.join(" ")
    );
}
