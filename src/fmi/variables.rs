//! The variable table: the one source of truth of an FMU. The model description XML,
//! value-reference checks and start values are all derived from it.

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
    Discrete,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// The base type of a variable and its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Real {
        unit: Option<&'static str>,
    },
    Integer,
    Boolean,
    /// An enumeration declared under `TypeDefinitions`.
    Enumeration(&'static EnumerationType),
}

/// An FMI 2.0 enumeration type: (name, value, description) per item.
#[derive(Debug, PartialEq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub items: &'static [(&'static str, i32, &'static str)],
}

impl EnumerationType {
    pub fn contains(&self, value: i32) -> bool {
        self.items.iter().any(|(_, v, _)| *v == value)
    }
}

/// One scalar variable. Its value reference is its position in the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    /// Start value (Integer, Boolean and Enumeration values stored exactly as f64).
    /// `None` for calculated outputs.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Outputs only: the inputs this output depends on directly (value references).
    pub dependencies: Vec<u32>,
}

impl Variable {
    pub fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Output => Some(if self.start.is_some() {
                Initial::Exact
            } else {
                Initial::Calculated
            }),
            _ => None,
        }
    }

    pub fn type_name(&self) -> &'static str {
        match self.kind {
            Kind::Real { .. } => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::Enumeration(_) => "Enumeration",
        }
    }
}

/// The base type an fmi2Get*/fmi2Set* call addresses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

/// The component names of a 6-vector in η, ν or τ order (SPEC §1).
#[derive(Debug, Clone, Copy)]
pub struct Components {
    pub names: [&'static str; 6],
    pub units: [&'static str; 6],
}

pub const POSE: Components = Components {
    names: [
        "north position x",
        "east position y",
        "down position z",
        "roll angle phi",
        "pitch angle theta",
        "yaw angle psi",
    ],
    units: ["m", "m", "m", "rad", "rad", "rad"],
};
pub const POSE_RATE: Components = Components {
    names: [
        "north velocity",
        "east velocity",
        "down velocity",
        "roll rate",
        "pitch rate",
        "yaw rate",
    ],
    units: ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"],
};
pub const POSE_ACCELERATION: Components = Components {
    names: [
        "north acceleration",
        "east acceleration",
        "down acceleration",
        "roll acceleration",
        "pitch acceleration",
        "yaw acceleration",
    ],
    units: ["m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"],
};
pub const BODY_VELOCITY: Components = Components {
    names: [
        "surge velocity u",
        "sway velocity v",
        "heave velocity w",
        "roll rate p",
        "pitch rate q",
        "yaw rate r",
    ],
    units: ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"],
};
pub const BODY_ACCELERATION: Components = Components {
    names: [
        "surge acceleration",
        "sway acceleration",
        "heave acceleration",
        "roll acceleration",
        "pitch acceleration",
        "yaw acceleration",
    ],
    units: ["m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"],
};
pub const BODY_FORCE: Components = Components {
    names: [
        "surge force X",
        "sway force Y",
        "heave force Z",
        "roll moment K",
        "pitch moment M",
        "yaw moment N",
    ],
    units: ["N", "N", "N", "N.m", "N.m", "N.m"],
};

/// Value references of a 6-vector port `name[1..6]`, contiguous in the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Vec6Ref(pub u32);

impl Vec6Ref {
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        self.0..self.0 + 6
    }
}

/// Builds a variable table in declaration order.
#[derive(Debug, Default)]
pub struct TableBuilder {
    variables: Vec<Variable>,
}

impl TableBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    fn push(&mut self, v: Variable) -> u32 {
        assert!(
            self.variables.iter().all(|w| w.name != v.name),
            "duplicate variable name {}",
            v.name
        );
        self.variables.push(v);
        (self.variables.len() - 1) as u32
    }

    /// A Real parameter.
    pub fn real_parameter(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        start: f64,
        description: &str,
    ) -> u32 {
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind: Kind::Real { unit },
            start: Some(start),
            min: None,
            max: None,
            dependencies: Vec::new(),
        })
    }

    /// A Real parameter with a lower bound declared in the model description.
    pub fn real_parameter_min(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        start: f64,
        min: f64,
        description: &str,
    ) -> u32 {
        let vr = self.real_parameter(name, unit, start, description);
        self.variables[vr as usize].min = Some(min);
        vr
    }

    /// A 6-vector parameter `name[1..6]`, described per component.
    pub fn real_parameter6(
        &mut self,
        name: &str,
        components: &Components,
        units: [Option<&'static str>; 6],
        start: [f64; 6],
        what: &str,
    ) -> Vec6Ref {
        let first = self.variables.len() as u32;
        for i in 0..6 {
            self.real_parameter(
                &format!("{name}[{}]", i + 1),
                units[i],
                start[i],
                &format!("{what}, {}", components.names[i]),
            );
        }
        Vec6Ref(first)
    }

    pub fn integer_parameter(&mut self, name: &str, start: i32, description: &str) -> u32 {
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind: Kind::Integer,
            start: Some(start as f64),
            min: None,
            max: None,
            dependencies: Vec::new(),
        })
    }

    pub fn enumeration_parameter(
        &mut self,
        name: &str,
        kind: &'static EnumerationType,
        start: i32,
        description: &str,
    ) -> u32 {
        assert!(kind.contains(start));
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind: Kind::Enumeration(kind),
            start: Some(start as f64),
            min: None,
            max: None,
            dependencies: Vec::new(),
        })
    }

    pub fn boolean_parameter(&mut self, name: &str, start: bool, description: &str) -> u32 {
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind: Kind::Boolean,
            start: Some(if start { 1.0 } else { 0.0 }),
            min: None,
            max: None,
            dependencies: Vec::new(),
        })
    }

    /// A continuous 6-vector input `name[1..6]` with start value 0.
    pub fn input6(&mut self, name: &str, components: &Components, what: &str) -> Vec6Ref {
        let first = self.variables.len() as u32;
        for i in 0..6 {
            self.push(Variable {
                name: format!("{name}[{}]", i + 1),
                description: format!("{what}, {}", components.names[i]),
                causality: Causality::Input,
                variability: Variability::Continuous,
                kind: Kind::Real {
                    unit: Some(components.units[i]),
                },
                start: Some(0.0),
                min: None,
                max: None,
                dependencies: Vec::new(),
            });
        }
        Vec6Ref(first)
    }

    /// A calculated continuous output.
    pub fn output(&mut self, name: &str, unit: Option<&'static str>, description: &str) -> u32 {
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            kind: Kind::Real { unit },
            start: None,
            min: None,
            max: None,
            dependencies: Vec::new(),
        })
    }

    /// A calculated continuous 6-vector output `name[1..6]`.
    pub fn output6(&mut self, name: &str, components: &Components, what: &str) -> Vec6Ref {
        let first = self.variables.len() as u32;
        for i in 0..6 {
            self.output(
                &format!("{name}[{}]", i + 1),
                Some(components.units[i]),
                &format!("{what}, {}", components.names[i]),
            );
        }
        Vec6Ref(first)
    }

    /// Declares that every component of `output` depends directly on every listed input.
    pub fn depends_on(&mut self, outputs: impl IntoIterator<Item = u32>, inputs: &[u32]) {
        for vr in outputs {
            let v = &mut self.variables[vr as usize];
            assert_eq!(v.causality, Causality::Output);
            v.dependencies.extend_from_slice(inputs);
            v.dependencies.sort_unstable();
            v.dependencies.dedup();
        }
    }

    /// The value reference the next declared variable will get.
    pub fn variables_len(&self) -> u32 {
        self.variables.len() as u32
    }

    pub fn finish(self) -> Vec<Variable> {
        self.variables
    }
}

/// What the get/set checks need of a variable, packed small so that the per-call checks
/// stay in cache (the full [`Variable`] carries names and descriptions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Access {
    pub base: BaseType,
    pub causality: Causality,
    pub tunable: bool,
    /// An output the model computes only when it is read ([`ModelInfo::on_demand`]).
    pub on_demand: bool,
}

impl Access {
    fn of(v: &Variable) -> Self {
        let base = match v.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer | Kind::Enumeration(_) => BaseType::Integer,
            Kind::Boolean => BaseType::Boolean,
        };
        Self {
            base,
            causality: v.causality,
            tunable: v.variability == Variability::Tunable,
            on_demand: false,
        }
    }

    /// Whether fmi2Set* may write it in the given phase of the instance's life.
    pub fn settable(&self, initialized: bool) -> bool {
        match self.causality {
            Causality::Input => true,
            Causality::Parameter => !initialized || self.tunable,
            Causality::Output | Causality::Independent => false,
        }
    }
}

/// Everything an FMU declares about itself, from which its modelDescription.xml is made.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Also the shared library's file name and the C symbol prefix (none here).
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<Variable>,
    /// [`Access`] of each variable, by value reference.
    pub access: Vec<Access>,
    /// DefaultExperiment: (start, stop, tolerance, step size).
    pub default_experiment: (f64, f64, Option<f64>, f64),
    /// GUID, a name-based UUID of the rest of the description (set by `ModelInfo::new`).
    pub guid: String,
}

impl ModelInfo {
    /// Completes the description: derives the GUID from everything else.
    pub fn new(
        model_name: &'static str,
        model_identifier: &'static str,
        description: &'static str,
        variables: Vec<Variable>,
        default_experiment: (f64, f64, Option<f64>, f64),
    ) -> Self {
        let mut info = Self {
            model_name,
            model_identifier,
            description,
            access: variables.iter().map(Access::of).collect(),
            variables,
            default_experiment,
            guid: String::new(),
        };
        info.guid = super::model_description::derive_guid(&info);
        info
    }

    /// Marks outputs that the model writes in `Model::evaluate_on_demand` rather than in
    /// `Model::evaluate`. Not part of the model description.
    pub fn on_demand(mut self, outputs: impl IntoIterator<Item = u32>) -> Self {
        for vr in outputs {
            let access = &mut self.access[vr as usize];
            assert_eq!(access.causality, Causality::Output);
            access.on_demand = true;
        }
        self
    }

    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    pub fn by_name(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }
}
