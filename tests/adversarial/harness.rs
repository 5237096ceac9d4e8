//! What the sections of the battery share: the states of the co-simulation state machine,
//! the functions and where the standard allows them, one FMU's variables as a test needs
//! them, an instance brought into a state, and calls with valid or harmless arguments.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{RwLock, RwLockReadGuard, RwLockWriteGuard};

use fmi_sys::fmi2 as sys;
use rov_fmu::fmi::variables::{Causality, Kind, ModelInfo, Variability};

use crate::common::raw::{take_log, Raw, DISCARD, OK};

/// The states of the FMI 2.0 co-simulation state machine that a synchronous FMU reaches
/// (stepInProgress and stepCanceled need fmi2Pending, which these FMUs never return).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
}
pub use Phase::*;

pub const PHASES: [Phase; 5] = [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated];

/// Every function of fmi2Functions.h that takes an instance.
pub const FUNCTIONS: [&str; 40] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// Where the standard (FMI 2.0.4, §4.2.4 state machine of a co-simulation slave) allows a
/// function, for a slave that declares no directional or input/output derivatives, no
/// asynchronous steps and no String variables. Written from the standard, not from the
/// FMU's own tables, so that the two are checked against each other.
pub fn allowed(function: &str, phase: Phase) -> bool {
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
        "fmi2Terminate" => matches!(phase, StepComplete | StepFailed),
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => phase != Instantiated,
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
            matches!(phase, Instantiated | InitializationMode | StepComplete)
        }
        "fmi2DoStep" => phase == StepComplete,
        "fmi2GetStatus" | "fmi2GetRealStatus" | "fmi2GetBooleanStatus" => {
            matches!(phase, StepComplete | StepFailed | Terminated)
        }
        // Not provided (declared so in the model description), only valid while a step is
        // pending, or model exchange: refused everywhere.
        _ => false,
    }
}

/// The state a valid, allowed call leaves the instance in.
pub fn after(function: &str, phase: Phase) -> Phase {
    match function {
        "fmi2EnterInitializationMode" => InitializationMode,
        "fmi2ExitInitializationMode" => StepComplete,
        "fmi2Terminate" => Terminated,
        "fmi2Reset" => Instantiated,
        _ => phase,
    }
}

/// What a test needs to know of one FMU to make valid and bad calls.
pub struct Subject {
    pub info: &'static ModelInfo,
    pub reals: Vec<u32>,
    pub integers: Vec<u32>,
    pub booleans: Vec<u32>,
    /// A Real parameter that may be set before initialization, with its start value.
    pub parameter: (u32, f64),
    /// A Real parameter that is fixed after initialization (if any).
    pub fixed: Option<(u32, f64)>,
    /// An Integer or Enumeration parameter with its start value, and a value it refuses.
    pub integer: Option<(u32, i32, i32)>,
    pub input: Option<u32>,
    pub output: u32,
}

impl Subject {
    pub fn new(info: &'static ModelInfo) -> Self {
        let vrs = |pick: &dyn Fn(&rov_fmu::fmi::variables::Variable) -> bool| -> Vec<u32> {
            (0..info.variables.len() as u32).filter(|&vr| pick(&info.variables[vr as usize])).collect()
        };
        let reals = vrs(&|v| matches!(v.kind, Kind::Real { .. }));
        let integers = vrs(&|v| matches!(v.kind, Kind::Integer | Kind::Enumeration(_)));
        let booleans = vrs(&|v| matches!(v.kind, Kind::Boolean));
        let real_parameters =
            vrs(&|v| v.causality == Causality::Parameter && matches!(v.kind, Kind::Real { .. }));
        let start = |vr: u32| info.variables[vr as usize].start.expect("parameters start");
        let parameter = real_parameters[0];
        let fixed = real_parameters
            .iter()
            .copied()
            .find(|&vr| info.variables[vr as usize].variability == Variability::Fixed);
        let integer = integers.iter().find_map(|&vr| {
            let v = &info.variables[vr as usize];
            match &v.kind {
                Kind::Enumeration(e) if v.causality == Causality::Parameter => {
                    let bad = (1..).find(|k| !e.contains(*k)).unwrap();
                    Some((vr, v.start.unwrap() as i32, bad))
                }
                _ => None,
            }
        });
        Self {
            info,
            input: vrs(&|v| v.causality == Causality::Input).first().copied(),
            output: vrs(&|v| v.causality == Causality::Output)[0],
            parameter: (parameter, start(parameter)),
            fixed: fixed.map(|vr| (vr, start(vr))),
            integer,
            reals,
            integers,
            booleans,
        }
    }
}

/// One instance brought into a phase, with an FMU state and its bytes taken there.
pub struct Ctx<'a> {
    pub subject: &'a Subject,
    pub raw: Raw,
    pub saved: sys::fmi2FMUstate,
    pub bytes: Vec<sys::fmi2Byte>,
    pub time: f64,
}

impl<'a> Ctx<'a> {
    pub fn new(subject: &'a Subject, phase: Phase, name: &str) -> Option<Self> {
        let raw = Raw::of(subject.info, name);
        let lib = raw.lib;
        let c = raw.c;
        let mut time = 0.0;
        unsafe {
            if phase != Instantiated {
                assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(lib.fmi2EnterInitializationMode(c), OK);
            }
            if phase == StepFailed {
                // Only the plant can fail a step: a pitch rate that carries θ to ±90°.
                let pitch = subject.info.by_name("eta0[5]")?;
                let rate = subject.info.by_name("nu0[5]")?;
                assert_eq!(lib.fmi2SetReal(c, &pitch, 1, &1.45), OK);
                assert_eq!(lib.fmi2SetReal(c, &rate, 1, &3.0), OK);
            }
            if matches!(phase, StepComplete | StepFailed | Terminated) {
                assert_eq!(lib.fmi2ExitInitializationMode(c), OK);
                assert_eq!(lib.fmi2DoStep(c, 0.0, 0.01, 1), OK);
                time = 0.01;
            }
            if phase == StepFailed {
                let mut status = OK;
                while status == OK {
                    status = lib.fmi2DoStep(c, time, 0.05, 1);
                    if status == OK {
                        time += 0.05;
                    }
                    assert!(time < 2.0, "the plant reaches ±90° pitch");
                }
                assert_eq!(status, DISCARD);
            }
            if phase == Terminated {
                assert_eq!(lib.fmi2Terminate(c), OK);
            }
            let mut saved = std::ptr::null_mut();
            assert_eq!(lib.fmi2GetFMUstate(c, &mut saved), OK, "{phase:?}: {:?}", raw.take_log());
            let mut size = 0;
            assert_eq!(
                lib.fmi2SerializedFMUstateSize(c, saved, &mut size),
                OK,
                "{phase:?}: {:?}",
                raw.take_log()
            );
            let mut bytes = vec![0; size];
            assert_eq!(
                lib.fmi2SerializeFMUstate(c, saved, bytes.as_mut_ptr(), size),
                OK,
                "{phase:?}: {:?}",
                raw.take_log()
            );
            raw.take_log();
            Some(Self { subject, raw, saved, bytes, time })
        }
    }

    /// The call of `function` with valid arguments.
    pub fn valid(&mut self, function: &str, phase: Phase) -> sys::fmi2Status {
        let s = self.subject;
        let lib = self.raw.lib;
        let c = self.raw.c;
        let initialized = !matches!(phase, Instantiated | InitializationMode);
        let none: *const u32 = std::ptr::null();
        unsafe {
            match function {
                "fmi2SetDebugLogging" => {
                    let categories = [c"logStatusError".as_ptr()];
                    lib.fmi2SetDebugLogging(c, 1, 1, categories.as_ptr())
                }
                "fmi2SetupExperiment" => lib.fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 100.0),
                "fmi2EnterInitializationMode" => lib.fmi2EnterInitializationMode(c),
                "fmi2ExitInitializationMode" => lib.fmi2ExitInitializationMode(c),
                "fmi2Terminate" => lib.fmi2Terminate(c),
                "fmi2Reset" => lib.fmi2Reset(c),
                "fmi2GetReal" => {
                    let mut v = vec![0.0; s.reals.len()];
                    lib.fmi2GetReal(c, s.reals.as_ptr(), v.len(), v.as_mut_ptr())
                }
                "fmi2GetInteger" => {
                    let mut v = vec![0; s.integers.len()];
                    lib.fmi2GetInteger(c, s.integers.as_ptr(), v.len(), v.as_mut_ptr())
                }
                "fmi2GetBoolean" => {
                    let mut v = vec![0; s.booleans.len()];
                    lib.fmi2GetBoolean(c, s.booleans.as_ptr(), v.len(), v.as_mut_ptr())
                }
                "fmi2GetString" => lib.fmi2GetString(c, none, 0, std::ptr::null_mut()),
                "fmi2SetReal" => match (initialized, s.input) {
                    (false, _) => lib.fmi2SetReal(c, &s.parameter.0, 1, &s.parameter.1),
                    (true, Some(input)) => lib.fmi2SetReal(c, &input, 1, &0.25),
                    (true, None) => lib.fmi2SetReal(c, none, 0, std::ptr::null()),
                },
                "fmi2SetInteger" => match (initialized, s.integer) {
                    (false, Some((vr, start, _))) => lib.fmi2SetInteger(c, &vr, 1, &start),
                    _ => lib.fmi2SetInteger(c, none, 0, std::ptr::null()),
                },
                "fmi2SetBoolean" => lib.fmi2SetBoolean(c, none, 0, std::ptr::null()),
                "fmi2SetString" => lib.fmi2SetString(c, none, 0, std::ptr::null()),
                "fmi2GetFMUstate" => lib.fmi2GetFMUstate(c, &mut self.saved),
                "fmi2SetFMUstate" => lib.fmi2SetFMUstate(c, self.saved),
                "fmi2FreeFMUstate" => lib.fmi2FreeFMUstate(c, &mut self.saved),
                "fmi2SerializedFMUstateSize" => {
                    let mut size = 0;
                    lib.fmi2SerializedFMUstateSize(c, self.saved, &mut size)
                }
                "fmi2SerializeFMUstate" => {
                    let mut out = vec![0; self.bytes.len()];
                    lib.fmi2SerializeFMUstate(c, self.saved, out.as_mut_ptr(), out.len())
                }
                "fmi2DeSerializeFMUstate" => {
                    let mut state = std::ptr::null_mut();
                    let status =
                        lib.fmi2DeSerializeFMUstate(c, self.bytes.as_ptr(), self.bytes.len(), &mut state);
                    if !state.is_null() {
                        assert_eq!(lib.fmi2FreeFMUstate(c, &mut state), OK);
                    }
                    status
                }
                "fmi2GetDirectionalDerivative" => {
                    let (known, mut out) = ([1.0], [0.0]);
                    let input = s.input.unwrap_or(s.parameter.0);
                    lib.fmi2GetDirectionalDerivative(
                        c,
                        &s.output,
                        1,
                        &input,
                        1,
                        known.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
                "fmi2SetRealInputDerivatives" => {
                    let input = s.input.unwrap_or(s.parameter.0);
                    lib.fmi2SetRealInputDerivatives(c, &input, 1, &1, &0.0)
                }
                "fmi2GetRealOutputDerivatives" => {
                    let mut out = 0.0;
                    lib.fmi2GetRealOutputDerivatives(c, &s.output, 1, &1, &mut out)
                }
                "fmi2DoStep" => lib.fmi2DoStep(c, self.time, 0.01, 1),
                "fmi2CancelStep" => lib.fmi2CancelStep(c),
                "fmi2GetStatus" => {
                    let mut out = OK;
                    lib.fmi2GetStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut out)
                }
                "fmi2GetRealStatus" => {
                    let mut out = 0.0;
                    lib.fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut out)
                }
                "fmi2GetIntegerStatus" => {
                    let mut out = 0;
                    lib.fmi2GetIntegerStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut out)
                }
                "fmi2GetBooleanStatus" => {
                    let mut out = 0;
                    lib.fmi2GetBooleanStatus(c, sys::fmi2StatusKind_fmi2Terminated, &mut out)
                }
                "fmi2GetStringStatus" => {
                    let mut out: sys::fmi2String = std::ptr::null();
                    lib.fmi2GetStringStatus(c, sys::fmi2StatusKind_fmi2PendingStatus, &mut out)
                }
                other => call_model_exchange(lib, c, other),
            }
        }
    }

    /// fmi2DeSerializeFMUstate of the bytes taken in this phase after `damage`; a state it
    /// should not have made is freed again.
    pub fn deserialize_damaged(&self, damage: impl FnOnce(&mut Vec<sys::fmi2Byte>)) -> sys::fmi2Status {
        let mut bytes = self.bytes.clone();
        damage(&mut bytes);
        let mut state = std::ptr::null_mut();
        let status = unsafe {
            self.raw.lib.fmi2DeSerializeFMUstate(self.raw.c, bytes.as_ptr(), bytes.len(), &mut state)
        };
        if !state.is_null() {
            unsafe { self.raw.lib.fmi2FreeFMUstate(self.raw.c, &mut state) };
        }
        status
    }

    /// After any call: the state machine answers the next valid call of `phase`.
    pub fn next_valid_call_works(&self, phase: Phase) -> bool {
        let lib = self.raw.lib;
        let c = self.raw.c;
        let mut time = f64::NAN;
        unsafe {
            match phase {
                Instantiated => lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK,
                InitializationMode => lib.fmi2ExitInitializationMode(c) == OK,
                StepComplete => {
                    lib.fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time) == OK
                        && lib.fmi2DoStep(c, time, 0.01, 1) == OK
                }
                StepFailed => {
                    let mut status = OK;
                    lib.fmi2GetStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut status) == OK
                        && status == DISCARD
                        && lib.fmi2Terminate(c) == OK
                }
                Terminated => lib.fmi2Reset(c) == OK,
            }
        }
    }
}

impl Drop for Ctx<'_> {
    fn drop(&mut self) {
        unsafe { self.raw.lib.fmi2FreeFMUstate(self.raw.c, &mut self.saved) };
    }
}

/// The model-exchange functions, which a co-simulation instance refuses.
pub unsafe fn call_model_exchange(
    lib: &sys::Fmi2Binding,
    c: sys::fmi2Component,
    function: &str,
) -> sys::fmi2Status {
    let mut x = [0.0; 12];
    let (mut a, mut b) = (0, 0);
    unsafe {
        match function {
            "fmi2EnterEventMode" => lib.fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => {
                let mut info: sys::fmi2EventInfo = std::mem::zeroed();
                lib.fmi2NewDiscreteStates(c, &mut info)
            }
            "fmi2EnterContinuousTimeMode" => lib.fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => lib.fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b),
            "fmi2SetTime" => lib.fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => lib.fmi2SetContinuousStates(c, x.as_ptr(), 12),
            "fmi2GetDerivatives" => lib.fmi2GetDerivatives(c, x.as_mut_ptr(), 12),
            "fmi2GetEventIndicators" => lib.fmi2GetEventIndicators(c, x.as_mut_ptr(), 0),
            "fmi2GetContinuousStates" => lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), 12),
            "fmi2GetNominalsOfContinuousStates" => {
                lib.fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), 12)
            }
            other => panic!("no call for {other}"),
        }
    }
}

/// Each function once, with harmless arguments, on a handle that is not a live instance.
pub unsafe fn call_without_instance(
    lib: &sys::Fmi2Binding,
    c: sys::fmi2Component,
    function: &str,
) -> sys::fmi2Status {
    let vr = 0u32;
    let (mut real, mut int) = (0.0, 0);
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    let mut string: sys::fmi2String = std::ptr::null();
    let mut status = OK;
    let bytes = [0 as sys::fmi2Byte; 16];
    let mut out = [0 as sys::fmi2Byte; 16];
    unsafe {
        match function {
            "fmi2SetDebugLogging" => lib.fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
            "fmi2SetupExperiment" => lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => lib.fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => lib.fmi2ExitInitializationMode(c),
            "fmi2Terminate" => lib.fmi2Terminate(c),
            "fmi2Reset" => lib.fmi2Reset(c),
            "fmi2GetReal" => lib.fmi2GetReal(c, &vr, 1, &mut real),
            "fmi2GetInteger" => lib.fmi2GetInteger(c, &vr, 1, &mut int),
            "fmi2GetBoolean" => lib.fmi2GetBoolean(c, &vr, 1, &mut int),
            "fmi2GetString" => lib.fmi2GetString(c, &vr, 1, &mut string),
            "fmi2SetReal" => lib.fmi2SetReal(c, &vr, 1, &real),
            "fmi2SetInteger" => lib.fmi2SetInteger(c, &vr, 1, &int),
            "fmi2SetBoolean" => lib.fmi2SetBoolean(c, &vr, 1, &int),
            "fmi2SetString" => lib.fmi2SetString(c, &vr, 1, [c"x".as_ptr()].as_ptr()),
            "fmi2GetFMUstate" => lib.fmi2GetFMUstate(c, &mut state),
            "fmi2SetFMUstate" => lib.fmi2SetFMUstate(c, state),
            "fmi2FreeFMUstate" => lib.fmi2FreeFMUstate(c, &mut state),
            "fmi2SerializedFMUstateSize" => lib.fmi2SerializedFMUstateSize(c, state, &mut size),
            "fmi2SerializeFMUstate" => lib.fmi2SerializeFMUstate(c, state, out.as_mut_ptr(), 16),
            "fmi2DeSerializeFMUstate" => lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 16, &mut state),
            "fmi2GetDirectionalDerivative" => {
                lib.fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &real, [0.0].as_mut_ptr())
            }
            "fmi2SetRealInputDerivatives" => lib.fmi2SetRealInputDerivatives(c, &vr, 1, &1, &real),
            "fmi2GetRealOutputDerivatives" => lib.fmi2GetRealOutputDerivatives(c, &vr, 1, &1, &mut real),
            "fmi2DoStep" => lib.fmi2DoStep(c, 0.0, 0.01, 1),
            "fmi2CancelStep" => lib.fmi2CancelStep(c),
            "fmi2GetStatus" => lib.fmi2GetStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut status),
            "fmi2GetRealStatus" => {
                lib.fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut real)
            }
            "fmi2GetIntegerStatus" => {
                lib.fmi2GetIntegerStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut int)
            }
            "fmi2GetBooleanStatus" => {
                lib.fmi2GetBooleanStatus(c, sys::fmi2StatusKind_fmi2Terminated, &mut int)
            }
            "fmi2GetStringStatus" => {
                lib.fmi2GetStringStatus(c, sys::fmi2StatusKind_fmi2PendingStatus, &mut string)
            }
            other => call_model_exchange(lib, c, other),
        }
    }
}

/// The FMUs of the catalogue, each as a test subject.
pub fn subjects() -> Vec<Subject> {
    rov_fmu::catalogue().iter().map(|entry| Subject::new((entry.info)())).collect()
}

/// Whether an instance of `subject` can be brought into `phase`: a failed step needs a
/// pitch that can reach ±90°, which only the plant has.
pub fn reachable(subject: &Subject, phase: Phase) -> bool {
    phase != StepFailed
        || (subject.info.by_name("eta0[5]").is_some() && subject.info.by_name("nu0[5]").is_some())
}

/// The states each FMU reaches, as (subject, phase) pairs.
pub fn reached(subjects: &[Subject]) -> impl Iterator<Item = (&Subject, Phase)> {
    subjects.iter().flat_map(|s| PHASES.into_iter().filter(move |&p| reachable(s, p)).map(move |p| (s, p)))
}

/// An instance name no other instance of this process has had: the tests run in parallel
/// threads, and the master's log lines are told apart by instance name.
pub fn fresh_name(section: &str, model: &str) -> String {
    static SERIAL: AtomicUsize = AtomicUsize::new(0);
    format!("adv-{section}-{model}-{}", SERIAL.fetch_add(1, Ordering::Relaxed))
}

/// A freed handle is refused only until a later fmi2Instantiate reuses its slot, which a
/// test in another thread may do at any time. The sections that instantiate share this
/// lock; the one that calls a freed handle holds it alone.
static SLOTS: RwLock<()> = RwLock::new(());

pub fn instantiating() -> RwLockReadGuard<'static, ()> {
    SLOTS.read().unwrap_or_else(|poisoned| poisoned.into_inner())
}

pub fn alone() -> RwLockWriteGuard<'static, ()> {
    SLOTS.write().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Asserts that the instance logged a line naming `function` since the last check.
pub fn assert_logged(name: &str, function: &str, what: &str) {
    let log = take_log(name);
    assert!(log.iter().any(|m| m.contains(function)), "{what}: no log line naming {function} in {log:?}");
}

/// The name of a status, for the printed counts.
pub fn status_name(status: sys::fmi2Status) -> &'static str {
    match status {
        sys::fmi2Status_fmi2OK => "fmi2OK",
        sys::fmi2Status_fmi2Warning => "fmi2Warning",
        sys::fmi2Status_fmi2Discard => "fmi2Discard",
        sys::fmi2Status_fmi2Error => "fmi2Error",
        sys::fmi2Status_fmi2Fatal => "fmi2Fatal",
        sys::fmi2Status_fmi2Pending => "fmi2Pending",
        _ => "not a status",
    }
}
