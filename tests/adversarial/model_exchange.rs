//! The model-exchange state machine under the battery of the co-simulation one: every FMU
//! of the catalogue instantiated as model exchange and brought into each state of FMI 2.0
//! §3.2.3 that a master reaches without an internal error (Instantiated,
//! InitializationMode, EventMode, ContinuousTimeMode, Terminated):
//!
//! - `adversarial_me_call_sequence`: every function that takes an instance, with valid
//!   arguments, checked against the standard's table below;
//! - `adversarial_me_bad_arguments`: bad arguments to the model-exchange functions (null
//!   arrays, wrong lengths, non-finite states and times, null output structs) and FMU
//!   states carried from one interface to the other, in each state where the function is
//!   allowed.
//!
//! A call that disagrees with the standard does not stop the section: every disagreement
//! is collected, the counts are printed and checked, and the section then fails with the
//! whole list.

use std::ffi::CString;

use fmi_sys::fmi2 as sys;
use rov_fmu::fmi::variables::{Causality, ModelInfo, Variability};

use crate::common::raw::{library, take_log, Raw, CALLBACKS, ERROR, OK};
use crate::harness::{self, fresh_name, instantiating, status_name, subjects, Ctx, Subject, FUNCTIONS};
use crate::Count;

/// The states of the FMI 2.0 model-exchange state machine (§3.2.3) that a master reaches;
/// Error is reached only by an internal error (a caught panic), left out as in the
/// co-simulation battery.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Me {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
}
use Me::*;

pub const PHASES: [Me; 5] = [Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated];

/// Where FMI 2.0 §3.2.3 (the table of the model-exchange calling sequence) allows a
/// function, for an FMU that declares no directional derivatives and has no String
/// variables. Written from the standard, not from the FMU's own tables, so that the two
/// are checked against each other.
pub fn allowed(function: &str, phase: Me) -> bool {
    match function {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => true,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => phase == Instantiated,
        "fmi2ExitInitializationMode" => phase == InitializationMode,
        "fmi2Terminate" => matches!(phase, EventMode | ContinuousTimeMode),
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => phase != Instantiated,
        // In Continuous-Time Mode only continuous-time inputs may change (footnote of the
        // fmi2SetReal row); Integer, Boolean and String variables are discrete and change
        // at events only, so their setters have no mark in that column.
        "fmi2SetReal" => matches!(phase, Instantiated | InitializationMode | EventMode | ContinuousTimeMode),
        "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
            matches!(phase, Instantiated | InitializationMode | EventMode)
        }
        "fmi2EnterEventMode" | "fmi2SetTime" => matches!(phase, EventMode | ContinuousTimeMode),
        "fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode" => phase == EventMode,
        "fmi2CompletedIntegratorStep" | "fmi2SetContinuousStates" => phase == ContinuousTimeMode,
        "fmi2GetEventIndicators" | "fmi2GetContinuousStates" => phase != Instantiated,
        "fmi2GetDerivatives" => matches!(phase, EventMode | ContinuousTimeMode | Terminated),
        "fmi2GetNominalsOfContinuousStates" => phase != InitializationMode,
        // Not provided (providesDirectionalDerivative = false, see `provides_directional_
        // derivative`), or co-simulation only: refused on a model-exchange instance.
        "fmi2GetDirectionalDerivative"
        | "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives"
        | "fmi2DoStep"
        | "fmi2CancelStep"
        | "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => false,
        other => panic!("{other} is not in the model-exchange table"),
    }
}

/// The state a valid, allowed call leaves a model-exchange instance in.
pub fn after(function: &str, phase: Me) -> Me {
    match function {
        "fmi2EnterInitializationMode" => InitializationMode,
        "fmi2ExitInitializationMode" | "fmi2EnterEventMode" => EventMode,
        "fmi2EnterContinuousTimeMode" => ContinuousTimeMode,
        "fmi2Terminate" => Terminated,
        "fmi2Reset" => Instantiated,
        _ => phase,
    }
}

/// The co-simulation state of the same standing, for the functions both interfaces share
/// (the harness's valid calls only tell before from after initialization) and for a
/// co-simulation instance to trade FMU states with.
fn co_simulation(phase: Me) -> harness::Phase {
    match phase {
        Instantiated => harness::Phase::Instantiated,
        InitializationMode => harness::Phase::InitializationMode,
        EventMode | ContinuousTimeMode => harness::Phase::StepComplete,
        Terminated => harness::Phase::Terminated,
    }
}

/// The `<ModelExchange>` element of the FMU's model description.
fn model_exchange_element(info: &ModelInfo) -> String {
    let xml = rov_fmu::fmi::model_description_xml(info);
    let start = xml.find("<ModelExchange").expect("the model description declares model exchange");
    let end = start + xml[start..].find('>').expect("a closed element");
    xml[start..=end].to_string()
}

/// Whether the model description declares directional derivatives for model exchange;
/// then fmi2GetDirectionalDerivative is allowed where the standard allows it.
fn provides_directional_derivative(info: &ModelInfo) -> bool {
    model_exchange_element(info).contains(r#"providesDirectionalDerivative="true""#)
}

/// The number of continuous states and of event indicators, as a master reads them from
/// the model description (`<Derivatives>` and `numberOfEventIndicators`), checked against
/// the FMU's own figures.
fn sizes(info: &ModelInfo) -> (usize, usize) {
    let xml = rov_fmu::fmi::model_description_xml(info);
    let attribute = "numberOfEventIndicators=\"";
    let at = xml.find(attribute).expect("numberOfEventIndicators") + attribute.len();
    let ni: usize = xml[at..][..xml[at..].find('"').unwrap()].parse().unwrap();
    let nx = match (xml.find("<Derivatives>"), xml.find("</Derivatives>")) {
        (Some(a), Some(b)) => xml[a..b].matches("<Unknown").count(),
        _ => 0,
    };
    assert_eq!(nx, info.states.len(), "{}: continuous states", info.model_name);
    assert_eq!(ni, info.event_indicators, "{}: event indicators", info.model_name);
    (nx, ni)
}

/// fmi2Instantiate with fmi2ModelExchange, as a master calls it.
pub fn instantiate(info: &'static ModelInfo, name: &str) -> Raw {
    let lib = library();
    let cname = CString::new(name).unwrap();
    let guid = CString::new(info.guid.as_str()).unwrap();
    let c = unsafe {
        lib.fmi2Instantiate(
            cname.as_ptr(),
            sys::fmi2Type_fmi2ModelExchange,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            CALLBACKS,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "instantiate {} as model exchange", info.model_name);
    Raw { lib, c, name: name.into(), info }
}

/// A model-exchange instance brought into a state, with an FMU state and its bytes taken
/// there (in the harness's `Ctx`, whose valid calls serve the functions both interfaces
/// share), and a co-simulation instance of the same model in the matching state, made on
/// first use.
pub struct MeCtx<'a> {
    pub me: Ctx<'a>,
    pub cs: Option<Ctx<'a>>,
    pub phase: Me,
    pub nx: usize,
    pub ni: usize,
    /// The continuous states read in this phase (zeros in Instantiated, where they cannot
    /// be read).
    pub x0: Vec<f64>,
}

impl<'a> MeCtx<'a> {
    pub fn new(subject: &'a Subject, phase: Me, name: &str) -> Self {
        let (nx, ni) = sizes(subject.info);
        let raw = instantiate(subject.info, name);
        let (lib, c) = (raw.lib, raw.c);
        let mut x0 = vec![0.0; nx];
        let (mut saved, mut size) = (std::ptr::null_mut(), 0);
        unsafe {
            if phase != Instantiated {
                assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK, "{name}");
                assert_eq!(lib.fmi2EnterInitializationMode(c), OK, "{name}");
            }
            if phase > InitializationMode {
                assert_eq!(lib.fmi2ExitInitializationMode(c), OK, "{name}");
            }
            if phase == ContinuousTimeMode {
                let mut event: sys::fmi2EventInfo = std::mem::zeroed();
                assert_eq!(lib.fmi2NewDiscreteStates(c, &mut event), OK, "{name}");
                assert_eq!(lib.fmi2EnterContinuousTimeMode(c), OK, "{name}");
            }
            if phase == Terminated {
                assert_eq!(lib.fmi2Terminate(c), OK, "{name}");
            }
            if phase != Instantiated {
                assert_eq!(lib.fmi2GetContinuousStates(c, x0.as_mut_ptr(), nx), OK, "{name}");
            }
            assert_eq!(lib.fmi2GetFMUstate(c, &mut saved), OK, "{name}");
            assert_eq!(lib.fmi2SerializedFMUstateSize(c, saved, &mut size), OK, "{name}");
        }
        let mut bytes = vec![0; size];
        assert_eq!(unsafe { lib.fmi2SerializeFMUstate(c, saved, bytes.as_mut_ptr(), size) }, OK);
        take_log(name);
        Self { me: Ctx { subject, raw, saved, bytes, time: 0.0 }, cs: None, phase, nx, ni, x0 }
    }

    pub fn lib(&self) -> &'static sys::Fmi2Binding {
        self.me.raw.lib
    }

    pub fn c(&self) -> sys::fmi2Component {
        self.me.raw.c
    }

    pub fn name(&self) -> &str {
        &self.me.raw.name
    }

    /// The co-simulation instance of the same model, in the state of the same standing.
    pub fn partner(&mut self) -> &mut Ctx<'a> {
        let (subject, phase) = (self.me.subject, co_simulation(self.phase));
        let name = format!("{}-cs", self.me.raw.name);
        self.cs.get_or_insert_with(|| Ctx::new(subject, phase, &name).expect("a reachable state"))
    }

    /// A Real variable fmi2SetReal may set in `phase` (FMI 2.0 §3.2.3, the fmi2SetReal
    /// row): a parameter before initialization ends, an input after, a continuous-time
    /// input in Continuous-Time Mode.
    fn settable_real(&self, phase: Me) -> Option<(u32, f64)> {
        let s = self.me.subject;
        match phase {
            Instantiated | InitializationMode => Some(s.parameter),
            EventMode | Terminated => s.input.map(|vr| (vr, 0.25)),
            ContinuousTimeMode => (0..s.info.variables.len() as u32)
                .find(|&vr| {
                    let v = &s.info.variables[vr as usize];
                    v.causality == Causality::Input && v.variability == Variability::Continuous
                })
                .map(|vr| (vr, 0.25)),
        }
    }

    /// The call of `function` with valid arguments.
    pub fn valid(&mut self, function: &str, phase: Me) -> sys::fmi2Status {
        let (lib, c, nx, ni) = (self.lib(), self.c(), self.nx, self.ni);
        let mut x = self.x0.clone();
        let mut z = vec![0.0; ni];
        let (mut enter, mut terminate) = (1, 1);
        unsafe {
            match function {
                "fmi2SetReal" => match self.settable_real(phase) {
                    Some((vr, value)) => lib.fmi2SetReal(c, &vr, 1, &value),
                    None => lib.fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null()),
                },
                "fmi2EnterEventMode" => lib.fmi2EnterEventMode(c),
                "fmi2NewDiscreteStates" => {
                    let mut event: sys::fmi2EventInfo = std::mem::zeroed();
                    lib.fmi2NewDiscreteStates(c, &mut event)
                }
                "fmi2EnterContinuousTimeMode" => lib.fmi2EnterContinuousTimeMode(c),
                "fmi2CompletedIntegratorStep" => {
                    lib.fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate)
                }
                "fmi2SetTime" => lib.fmi2SetTime(c, self.me.time),
                "fmi2SetContinuousStates" => lib.fmi2SetContinuousStates(c, x.as_ptr(), nx),
                "fmi2GetContinuousStates" => lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), nx),
                "fmi2GetDerivatives" => lib.fmi2GetDerivatives(c, x.as_mut_ptr(), nx),
                "fmi2GetNominalsOfContinuousStates" => {
                    lib.fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), nx)
                }
                "fmi2GetEventIndicators" => lib.fmi2GetEventIndicators(c, z.as_mut_ptr(), ni),
                shared => self.me.valid(shared, co_simulation(phase)),
            }
        }
    }

    /// After any call: the state machine answers the next valid call of `phase`.
    pub fn next_valid_call_works(&self, phase: Me) -> bool {
        let (lib, c, nx, ni) = (self.lib(), self.c(), self.nx, self.ni);
        unsafe {
            match phase {
                Instantiated => lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK,
                InitializationMode => lib.fmi2ExitInitializationMode(c) == OK,
                EventMode => {
                    let mut event: sys::fmi2EventInfo = std::mem::zeroed();
                    lib.fmi2NewDiscreteStates(c, &mut event) == OK
                        && event.terminateSimulation == 0
                        && lib.fmi2EnterContinuousTimeMode(c) == OK
                }
                ContinuousTimeMode => {
                    // One explicit Euler step of an integrator, as a master takes it.
                    const H: f64 = 0.01;
                    let (mut x, mut dx, mut z) = (vec![f64::NAN; nx], vec![f64::NAN; nx], vec![f64::NAN; ni]);
                    let (mut enter, mut terminate) = (1, 1);
                    let ok = lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), nx) == OK
                        && lib.fmi2GetDerivatives(c, dx.as_mut_ptr(), nx) == OK
                        && lib.fmi2SetTime(c, self.me.time + H) == OK;
                    let next: Vec<f64> = x.iter().zip(&dx).map(|(x, dx)| x + H * dx).collect();
                    ok && next.iter().all(|v| v.is_finite())
                        && lib.fmi2SetContinuousStates(c, next.as_ptr(), nx) == OK
                        && lib.fmi2GetEventIndicators(c, z.as_mut_ptr(), ni) == OK
                        && z.iter().all(|v| v.is_finite())
                        && lib.fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate) == OK
                        && terminate == 0
                }
                Terminated => lib.fmi2Reset(c) == OK,
            }
        }
    }
}

/// Whether the instance logged a line naming `function` since the last check.
fn logged(name: &str, function: &str) -> bool {
    take_log(name).iter().any(|m| m.contains(function))
}

/// The message a section fails with: every disagreement it collected.
fn disagreements(section: &str, wrong: &[String]) -> String {
    format!("{} calls of the {section} disagree with FMI 2.0 §3.2.3:\n  {}", wrong.len(), wrong.join("\n  "))
}

#[test]
fn adversarial_me_call_sequence() {
    let _slots = instantiating();
    let subjects = subjects();
    let mut n = Count::default();
    let mut disagreed = 0;
    let mut wrong = Vec::new();
    for subject in &subjects {
        let model = subject.info.model_name;
        let directional = provides_directional_derivative(subject.info);
        for phase in PHASES {
            for function in FUNCTIONS {
                let name = fresh_name("me-sequence", model);
                let mut x = MeCtx::new(subject, phase, &name);
                let status = x.valid(function, phase);
                n.calls += 1;
                let what = format!("{model} {phase:?} {function}");
                let mut issues = Vec::new();
                let allowed_here = if directional && function == "fmi2GetDirectionalDerivative" {
                    // Where the standard's table has it for a model-exchange FMU that
                    // provides directional derivatives.
                    matches!(phase, InitializationMode | EventMode | ContinuousTimeMode | Terminated)
                } else {
                    allowed(function, phase)
                };
                let next = if allowed_here {
                    if status != OK {
                        issues.push(format!(
                            "{what}: allowed, returned {} {:?}",
                            status_name(status),
                            take_log(&name)
                        ));
                    }
                    after(function, phase)
                } else {
                    if status != ERROR {
                        issues.push(format!(
                            "{what}: not allowed, returned {} (not fmi2Error)",
                            status_name(status)
                        ));
                    } else if !logged(&name, function) {
                        issues.push(format!("{what}: refused without a log line naming {function}"));
                    }
                    phase
                };
                if !x.next_valid_call_works(next) {
                    issues.push(format!(
                        "{what}: the next valid call of {next:?} failed {:?}",
                        take_log(&name)
                    ));
                }
                if !issues.is_empty() {
                    disagreed += 1;
                    wrong.extend(issues);
                } else if allowed_here {
                    n.accepted += 1;
                    n.usable += 1;
                } else {
                    n.refusal(status, format!("{function} in {phase:?}"));
                    n.logged += 1;
                    n.usable += 1;
                }
            }
        }
    }
    super::quoted_in_docs(format!(
        "adversarial ME call sequence: {} calls ({} FMUs as model exchange in {} states x {} functions): \
         {} allowed and fmi2OK, {} refused {:?}, \
         {} of them logged; next valid call working after {}; {} distinct refusals (function, state); \
         {disagreed} disagreeing with the standard's table",
        n.calls,
        subjects.len(),
        PHASES.len(),
        FUNCTIONS.len(),
        n.accepted,
        n.refused(),
        n.refused,
        n.logged,
        n.usable,
        n.distinct.len(),
    ));
    assert_eq!(n.calls, subjects.len() * PHASES.len() * FUNCTIONS.len());
    assert_eq!(n.accepted + n.refused() + disagreed, n.calls);
    assert_eq!(n.logged, n.refused());
    assert_eq!(n.usable, n.accepted + n.refused());
    assert!(wrong.is_empty(), "{}", disagreements("call sequence", &wrong));
}

/// Where a bad call is made: on the model-exchange instance, or on the co-simulation
/// instance of the same model (for FMU states carried across).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum On {
    Me,
    Cs,
}

/// A bad call: its label, the function it calls, the instance it calls it on, the states
/// it applies in, and the call itself (None where the FMU has nothing for it to get wrong).
pub struct MeBad {
    pub label: &'static str,
    pub function: &'static str,
    pub on: On,
    pub phases: &'static [Me],
    pub call: fn(&mut MeCtx) -> Option<sys::fmi2Status>,
}

const STATES_READ: &[Me] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
const DERIVATIVES: &[Me] = &[EventMode, ContinuousTimeMode, Terminated];
const NOMINALS: &[Me] = &[Instantiated, EventMode, ContinuousTimeMode, Terminated];
const TIMED: &[Me] = &[EventMode, ContinuousTimeMode];
const CONTINUOUS: &[Me] = &[ContinuousTimeMode];
const EVENT: &[Me] = &[EventMode];
const ALL: &[Me] = &PHASES;

macro_rules! me_bad {
    ($label:expr, $function:expr, $on:expr, $phases:expr, |$x:ident| $body:expr) => {
        MeBad {
            label: $label,
            function: $function,
            on: $on,
            phases: $phases,
            call: |$x: &mut MeCtx| -> Option<sys::fmi2Status> {
                #[allow(unused_unsafe, unused_braces)]
                unsafe {
                    $body
                }
            },
        }
    };
}

/// A buffer of `n` reals for the FMU to write into.
fn buffer(n: usize) -> Vec<f64> {
    vec![0.0; n]
}

/// Bad arguments to the model-exchange functions, and FMU states across interfaces.
pub fn bad_calls() -> Vec<MeBad> {
    vec![
        // --- fmi2SetContinuousStates
        me_bad!(
            "SetContinuousStates: null x, n = nx (at least 1)",
            "fmi2SetContinuousStates",
            On::Me,
            CONTINUOUS,
            |x| { Some(x.lib().fmi2SetContinuousStates(x.c(), std::ptr::null(), x.nx.max(1))) }
        ),
        me_bad!("SetContinuousStates: nx + 1 elements", "fmi2SetContinuousStates", On::Me, CONTINUOUS, |x| {
            let mut v = x.x0.clone();
            v.push(0.0);
            Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
        }),
        me_bad!("SetContinuousStates: nx - 1 elements", "fmi2SetContinuousStates", On::Me, CONTINUOUS, |x| {
            let v = &x.x0[..x.nx.checked_sub(1)?];
            Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
        }),
        me_bad!("SetContinuousStates: NaN state", "fmi2SetContinuousStates", On::Me, CONTINUOUS, |x| {
            let mut v = x.x0.clone();
            *v.first_mut()? = f64::NAN;
            Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
        }),
        me_bad!("SetContinuousStates: +Inf state", "fmi2SetContinuousStates", On::Me, CONTINUOUS, |x| {
            let mut v = x.x0.clone();
            *v.first_mut()? = f64::INFINITY;
            Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
        }),
        me_bad!("SetContinuousStates: -Inf state", "fmi2SetContinuousStates", On::Me, CONTINUOUS, |x| {
            let mut v = x.x0.clone();
            *v.first_mut()? = f64::NEG_INFINITY;
            Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
        }),
        me_bad!(
            "SetContinuousStates: NaN last state among valid ones",
            "fmi2SetContinuousStates",
            On::Me,
            CONTINUOUS,
            |x| {
                let mut v = x.x0.clone();
                if v.len() < 2 {
                    return None;
                }
                *v.last_mut()? = f64::NAN;
                Some(x.lib().fmi2SetContinuousStates(x.c(), v.as_ptr(), v.len()))
            }
        ),
        // --- fmi2GetContinuousStates
        me_bad!(
            "GetContinuousStates: null x, n = nx (at least 1)",
            "fmi2GetContinuousStates",
            On::Me,
            STATES_READ,
            |x| { Some(x.lib().fmi2GetContinuousStates(x.c(), std::ptr::null_mut(), x.nx.max(1))) }
        ),
        me_bad!(
            "GetContinuousStates: nx + 1 elements",
            "fmi2GetContinuousStates",
            On::Me,
            STATES_READ,
            |x| {
                let mut v = buffer(x.nx + 1);
                Some(x.lib().fmi2GetContinuousStates(x.c(), v.as_mut_ptr(), v.len()))
            }
        ),
        me_bad!(
            "GetContinuousStates: nx - 1 elements",
            "fmi2GetContinuousStates",
            On::Me,
            STATES_READ,
            |x| {
                let mut v = buffer(x.nx.checked_sub(1)?);
                Some(x.lib().fmi2GetContinuousStates(x.c(), v.as_mut_ptr(), v.len()))
            }
        ),
        // --- fmi2GetDerivatives
        me_bad!(
            "GetDerivatives: null derivatives, n = nx (at least 1)",
            "fmi2GetDerivatives",
            On::Me,
            DERIVATIVES,
            |x| { Some(x.lib().fmi2GetDerivatives(x.c(), std::ptr::null_mut(), x.nx.max(1))) }
        ),
        me_bad!("GetDerivatives: nx + 1 elements", "fmi2GetDerivatives", On::Me, DERIVATIVES, |x| {
            let mut v = buffer(x.nx + 1);
            Some(x.lib().fmi2GetDerivatives(x.c(), v.as_mut_ptr(), v.len()))
        }),
        me_bad!("GetDerivatives: nx - 1 elements", "fmi2GetDerivatives", On::Me, DERIVATIVES, |x| {
            let mut v = buffer(x.nx.checked_sub(1)?);
            Some(x.lib().fmi2GetDerivatives(x.c(), v.as_mut_ptr(), v.len()))
        }),
        // --- fmi2GetEventIndicators
        me_bad!(
            "GetEventIndicators: null indicators, n = ni (at least 1)",
            "fmi2GetEventIndicators",
            On::Me,
            STATES_READ,
            |x| { Some(x.lib().fmi2GetEventIndicators(x.c(), std::ptr::null_mut(), x.ni.max(1))) }
        ),
        me_bad!("GetEventIndicators: ni + 1 elements", "fmi2GetEventIndicators", On::Me, STATES_READ, |x| {
            let mut v = buffer(x.ni + 1);
            Some(x.lib().fmi2GetEventIndicators(x.c(), v.as_mut_ptr(), v.len()))
        }),
        me_bad!("GetEventIndicators: ni - 1 elements", "fmi2GetEventIndicators", On::Me, STATES_READ, |x| {
            let mut v = buffer(x.ni.checked_sub(1)?);
            Some(x.lib().fmi2GetEventIndicators(x.c(), v.as_mut_ptr(), v.len()))
        }),
        // --- fmi2GetNominalsOfContinuousStates
        me_bad!(
            "GetNominalsOfContinuousStates: null x_nominal, n = nx (at least 1)",
            "fmi2GetNominalsOfContinuousStates",
            On::Me,
            NOMINALS,
            |x| { Some(x.lib().fmi2GetNominalsOfContinuousStates(x.c(), std::ptr::null_mut(), x.nx.max(1))) }
        ),
        me_bad!(
            "GetNominalsOfContinuousStates: nx + 1 elements",
            "fmi2GetNominalsOfContinuousStates",
            On::Me,
            NOMINALS,
            |x| {
                let mut v = buffer(x.nx + 1);
                Some(x.lib().fmi2GetNominalsOfContinuousStates(x.c(), v.as_mut_ptr(), v.len()))
            }
        ),
        me_bad!(
            "GetNominalsOfContinuousStates: nx - 1 elements",
            "fmi2GetNominalsOfContinuousStates",
            On::Me,
            NOMINALS,
            |x| {
                let mut v = buffer(x.nx.checked_sub(1)?);
                Some(x.lib().fmi2GetNominalsOfContinuousStates(x.c(), v.as_mut_ptr(), v.len()))
            }
        ),
        // --- fmi2SetTime
        me_bad!("SetTime: NaN", "fmi2SetTime", On::Me, TIMED, |x| {
            Some(x.lib().fmi2SetTime(x.c(), f64::NAN))
        }),
        me_bad!("SetTime: +Inf", "fmi2SetTime", On::Me, TIMED, |x| {
            Some(x.lib().fmi2SetTime(x.c(), f64::INFINITY))
        }),
        me_bad!("SetTime: -Inf", "fmi2SetTime", On::Me, TIMED, |x| {
            Some(x.lib().fmi2SetTime(x.c(), f64::NEG_INFINITY))
        }),
        // --- event handling
        me_bad!("NewDiscreteStates: null fmi2EventInfo", "fmi2NewDiscreteStates", On::Me, EVENT, |x| {
            Some(x.lib().fmi2NewDiscreteStates(x.c(), std::ptr::null_mut()))
        }),
        me_bad!(
            "CompletedIntegratorStep: null enterEventMode",
            "fmi2CompletedIntegratorStep",
            On::Me,
            CONTINUOUS,
            |x| {
                let mut terminate = 0;
                Some(x.lib().fmi2CompletedIntegratorStep(x.c(), 1, std::ptr::null_mut(), &mut terminate))
            }
        ),
        me_bad!(
            "CompletedIntegratorStep: null terminateSimulation",
            "fmi2CompletedIntegratorStep",
            On::Me,
            CONTINUOUS,
            |x| {
                let mut enter = 0;
                Some(x.lib().fmi2CompletedIntegratorStep(x.c(), 1, &mut enter, std::ptr::null_mut()))
            }
        ),
        me_bad!(
            "CompletedIntegratorStep: both flags null",
            "fmi2CompletedIntegratorStep",
            On::Me,
            CONTINUOUS,
            |x| {
                Some(x.lib().fmi2CompletedIntegratorStep(
                    x.c(),
                    1,
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                ))
            }
        ),
        // --- FMU states across interfaces
        me_bad!(
            "SetFMUstate: co-simulation state into a model-exchange instance",
            "fmi2SetFMUstate",
            On::Me,
            ALL,
            |x| {
                let state = x.partner().saved;
                Some(x.lib().fmi2SetFMUstate(x.c(), state))
            }
        ),
        me_bad!(
            "SetFMUstate: model-exchange state into a co-simulation instance",
            "fmi2SetFMUstate",
            On::Cs,
            ALL,
            |x| {
                let state = x.me.saved;
                let cs = x.partner();
                Some(cs.raw.lib.fmi2SetFMUstate(cs.raw.c, state))
            }
        ),
        me_bad!(
            "DeSerializeFMUstate: serialized co-simulation state into a model-exchange instance",
            "fmi2DeSerializeFMUstate",
            On::Me,
            ALL,
            |x| {
                let bytes = x.partner().bytes.clone();
                Some(deserialize(x.lib(), x.c(), &bytes))
            }
        ),
        me_bad!(
            "DeSerializeFMUstate: serialized model-exchange state into a co-simulation instance",
            "fmi2DeSerializeFMUstate",
            On::Cs,
            ALL,
            |x| {
                let bytes = x.me.bytes.clone();
                let cs = x.partner();
                Some(deserialize(cs.raw.lib, cs.raw.c, &bytes))
            }
        ),
    ]
}

/// fmi2DeSerializeFMUstate of `bytes` on `c`; a state it should not have made is freed.
unsafe fn deserialize(
    lib: &sys::Fmi2Binding,
    c: sys::fmi2Component,
    bytes: &[sys::fmi2Byte],
) -> sys::fmi2Status {
    let mut state = std::ptr::null_mut();
    let status = unsafe { lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut state) };
    if !state.is_null() {
        unsafe { lib.fmi2FreeFMUstate(c, &mut state) };
    }
    status
}

#[test]
fn adversarial_me_bad_arguments() {
    let _slots = instantiating();
    let subjects = subjects();
    let bad = bad_calls();
    let mut n = Count::default();
    let mut disagreed = 0;
    let mut wrong = Vec::new();
    let mut planned = 0;
    for subject in &subjects {
        let model = subject.info.model_name;
        for phase in PHASES {
            for b in bad.iter().filter(|b| b.phases.contains(&phase)) {
                planned += 1;
                // Only where the standard allows the function: the refusal is the argument's.
                assert!(
                    b.on == On::Cs || allowed(b.function, phase),
                    "{}: {} in {phase:?}",
                    b.label,
                    b.function
                );
                let name = fresh_name("me-bad", model);
                let mut x = MeCtx::new(subject, phase, &name);
                let Some(status) = (b.call)(&mut x) else {
                    n.not_applicable += 1; // no state or event indicator for this call to get wrong
                    continue;
                };
                n.calls += 1;
                let what = format!("{model} {phase:?} {}", b.label);
                let (target, usable) = match b.on {
                    On::Me => (x.name().to_string(), x.next_valid_call_works(phase)),
                    On::Cs => {
                        let cs = x.cs.as_ref().expect("made by the call");
                        (cs.raw.name.clone(), cs.next_valid_call_works(co_simulation(phase)))
                    }
                };
                let mut issues = Vec::new();
                if status != ERROR {
                    issues.push(format!("{what}: returned {} (not fmi2Error)", status_name(status)));
                } else if !logged(&target, b.function) {
                    issues.push(format!("{what}: refused without a log line naming {}", b.function));
                }
                if !usable {
                    issues.push(format!("{what}: the next valid call failed {:?}", take_log(&target)));
                }
                if issues.is_empty() {
                    n.refusal(status, b.label.to_string());
                    n.logged += 1;
                    n.usable += 1;
                } else {
                    disagreed += 1;
                    n.distinct.insert(b.label.to_string());
                    wrong.extend(issues);
                }
            }
        }
    }
    super::quoted_in_docs(format!(
        "adversarial ME bad arguments: {} calls ({} kinds on {} FMUs as model exchange, in each state where \
         the function is allowed; {} not made where the FMU has no state or event indicator for them): {} \
         refused {:?}, {} of them logged; next valid call working after {}; {disagreed} disagreeing with \
         the standard",
        n.calls,
        bad.len(),
        subjects.len(),
        n.not_applicable,
        n.refused(),
        n.refused,
        n.logged,
        n.usable,
    ));
    assert_eq!(n.calls + n.not_applicable, planned, "every planned call made or not applicable");
    assert_eq!(n.refused() + disagreed, n.calls);
    assert_eq!(n.logged, n.refused());
    assert_eq!(n.usable, n.refused());
    let missed: Vec<_> = bad.iter().map(|b| b.label).filter(|l| !n.distinct.contains(*l)).collect();
    assert!(missed.is_empty(), "bad calls no FMU could make: {missed:?}");
    assert!(wrong.is_empty(), "{}", disagreements("bad arguments", &wrong));
}
