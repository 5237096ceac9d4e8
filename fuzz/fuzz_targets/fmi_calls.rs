//! Fuzzes sequences of FMI 2.0 calls with arbitrary arguments against all five FMUs, at
//! the exported C functions (the same symbols a master loads from the .so), and FMI 3.0
//! sessions (either form, either interface) in between.
//!
//! Beyond "no crash, no sanitizer report": every status is one of the four a synchronous
//! FMU may return; a refused call on a live instance leaves a log line (while the master
//! has not changed the log categories); no panic happens anywhere, caught or not (the
//! libFuzzer panic hook aborts before the FMU's own guard could catch it); and at the end
//! every instance, whatever it went through, resets to a working one and frees cleanly,
//! with its FMU states, so LeakSanitizer sees no leak.
//!
//! The FMU's functions are linked in rather than loaded from the release library, so that
//! libFuzzer's coverage and the sanitizers see the FMU's code; the master's side (callback
//! functions, log capture) is the loader module the tests, the benchmark and the examples
//! share.

#![no_main]

#[path = "../../tests/common/library.rs"]
mod library;

use std::ffi::{c_char, CString};

use arbitrary::Arbitrary;
use fmi_sys::fmi2 as sys;
use fmi_sys::fmi3 as sys3;
use libfuzzer_sys::fuzz_target;
use rov_fmu::fmi::abi::fmi3::*;
use rov_fmu::fmi::abi::*;
use rov_fmu::fmi::instantiation_token;
use rov_fmu::fmi::layout::{Form, Layout};
use rov_fmu::fmi::variables::ModelInfo;
use rov_fmu::{fmi2Instantiate, fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange};

const OK: sys::fmi2Status = sys::fmi2Status_fmi2OK;
const MAX_INSTANCES: usize = 4;
const MAX_STATES: usize = 8;

/// A value reference: mostly one of the model's (or just past its table), sometimes any.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Ref {
    Near(u8),
    Any(u32),
}

/// A communication point: the instance's own time, a near miss, or anything.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Time {
    Current,
    Off(f64),
    Any(f64),
}

/// How a serialized blob is damaged before it is handed back.
#[derive(Arbitrary, Debug, Clone)]
enum Damage {
    None,
    Truncate(u16),
    Flip(u16, u8),
    Append(u8),
    Replace(Vec<u8>),
}

#[derive(Arbitrary, Debug, Clone)]
enum Op {
    Instantiate {
        model: u8,
        wrong_guid: bool,
        model_exchange: bool,
        logging_on: bool,
    },
    FreeInstance(u8),
    SetDebugLogging {
        i: u8,
        on: bool,
        categories: Vec<u8>,
        null: bool,
    },
    SetupExperiment {
        i: u8,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode(u8),
    ExitInitializationMode(u8),
    Terminate(u8),
    Reset(u8),
    SetReal {
        i: u8,
        refs: Vec<Ref>,
        values: Vec<f64>,
        null: bool,
    },
    GetReal {
        i: u8,
        refs: Vec<Ref>,
        null: bool,
    },
    SetInteger {
        i: u8,
        refs: Vec<Ref>,
        values: Vec<i32>,
    },
    GetInteger {
        i: u8,
        refs: Vec<Ref>,
    },
    SetBoolean {
        i: u8,
        refs: Vec<Ref>,
        values: Vec<i32>,
    },
    GetBoolean {
        i: u8,
        refs: Vec<Ref>,
    },
    SetString {
        i: u8,
        refs: Vec<Ref>,
        null: bool,
    },
    GetString {
        i: u8,
        refs: Vec<Ref>,
    },
    DoStep {
        i: u8,
        t: Time,
        h: f64,
    },
    CancelStep(u8),
    GetStatus {
        i: u8,
        kind: i32,
        which: u8,
    },
    GetFMUstate {
        i: u8,
        overwrite: Option<u8>,
    },
    SetFMUstate {
        i: u8,
        s: u8,
    },
    FreeFMUstate {
        i: u8,
        s: u8,
    },
    Serialize {
        i: u8,
        s: u8,
        short: bool,
    },
    Deserialize {
        i: u8,
        blob: u8,
        damage: Damage,
    },
    Unsupported {
        i: u8,
        which: u8,
    },
    ModelExchange {
        i: u8,
        which: u8,
        n: u8,
        value: f64,
    },
    Garbage {
        handle: usize,
        which: u8,
    },
    /// A whole FMI 3.0 session: instantiate, the calls, reset to a working instance, free.
    Fmi3 {
        model: u8,
        array_form: bool,
        model_exchange: bool,
        calls: Vec<Call3>,
    },
}

/// One FMI 3.0 call with arbitrary arguments; `extra` shifts nValues off the right count.
#[derive(Arbitrary, Debug, Clone)]
enum Call3 {
    EnterInitializationMode { start: f64 },
    ExitInitializationMode,
    GetFloat64 { refs: Vec<Ref>, extra: i8 },
    SetFloat64 { refs: Vec<Ref>, values: Vec<f64>, extra: i8 },
    GetInt32 { refs: Vec<Ref>, extra: i8 },
    SetInt32 { refs: Vec<Ref>, values: Vec<i32> },
    GetBoolean { refs: Vec<Ref> },
    DoStep { t: Time, h: f64 },
    EnterContinuousTimeMode,
    EnterEventMode,
    SetTime(f64),
    UpdateDiscreteStates,
    Derivatives { n: u8 },
    DirectionalDerivative { unknown: Ref, known: Ref, extra: i8 },
    SaveAndRestore,
    Terminate,
    Reset,
}

struct Instance {
    c: sys::fmi2Component,
    info: &'static ModelInfo,
    /// Whether the master changed the log categories (then a refusal may be silent).
    logging_changed: bool,
    model_exchange: bool,
}

#[derive(Default)]
struct Master {
    instances: Vec<Option<Instance>>,
    /// Every FMU state handed out, freed ones included: a master may pass those back.
    states: Vec<sys::fmi2FMUstate>,
    blobs: Vec<Vec<u8>>,
}

fn models() -> &'static [&'static ModelInfo] {
    static MODELS: std::sync::OnceLock<Vec<&'static ModelInfo>> = std::sync::OnceLock::new();
    MODELS.get_or_init(|| rov_fmu::catalogue().iter().map(|e| (e.info)()).collect())
}

fn check_status(status: sys::fmi2Status, what: &str) {
    assert!(
        matches!(
            status,
            sys::fmi2Status_fmi2OK
                | sys::fmi2Status_fmi2Warning
                | sys::fmi2Status_fmi2Discard
                | sys::fmi2Status_fmi2Error
        ),
        "{what}: status {status}"
    );
}

impl Master {
    fn instance(&self, i: u8) -> Option<&Instance> {
        self.instances.get(i as usize % MAX_INSTANCES.max(1))?.as_ref()
    }

    /// The handle for instance `i`: a live one if there is one, else null.
    fn handle(&self, i: u8) -> sys::fmi2Component {
        self.instance(i).map_or(std::ptr::null_mut(), |x| x.c)
    }

    fn refs(&self, i: u8, refs: &[Ref]) -> Vec<u32> {
        let n = self.instance(i).map_or(0, |x| x.info.variables.len() as u32);
        refs.iter()
            .take(64)
            .map(|r| match *r {
                Ref::Near(k) => k as u32 % (n + 2),
                Ref::Any(vr) => vr,
            })
            .collect()
    }

    fn state(&self, s: u8) -> sys::fmi2FMUstate {
        if self.states.is_empty() {
            std::ptr::null_mut()
        } else {
            self.states[s as usize % self.states.len()]
        }
    }

    fn current_time(&self, c: sys::fmi2Component) -> f64 {
        let mut t = 0.0;
        let _ = unsafe { fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
        t
    }

    /// Runs one call; returns its status and the instance it addressed (if live).
    fn run(&mut self, op: &Op) -> Option<(sys::fmi2Status, u8)> {
        use Op::*;
        let null = std::ptr::null_mut();
        let (status, i) = unsafe {
            match op {
                Instantiate { model, wrong_guid, model_exchange, logging_on } => {
                    let slot = match self.instances.iter().position(Option::is_none) {
                        Some(slot) => slot,
                        None if self.instances.len() < MAX_INSTANCES => {
                            self.instances.push(None);
                            self.instances.len() - 1
                        }
                        None => return None,
                    };
                    let info = models()[*model as usize % models().len()];
                    let guid =
                        CString::new(if *wrong_guid { "{wrong}" } else { info.guid.as_str() }).unwrap();
                    let name = CString::new(format!("fuzz{slot}")).unwrap();
                    let kind = if *model_exchange {
                        sys::fmi2Type_fmi2ModelExchange
                    } else {
                        sys::fmi2Type_fmi2CoSimulation
                    };
                    let c = fmi2Instantiate(
                        name.as_ptr(),
                        kind,
                        guid.as_ptr(),
                        std::ptr::null(),
                        &library::LOGGING.0,
                        0,
                        *logging_on as i32,
                    );
                    assert_eq!(c.is_null(), *wrong_guid, "instantiate");
                    if !c.is_null() {
                        let model_exchange = *model_exchange;
                        self.instances[slot] =
                            Some(Instance { c, info, logging_changed: false, model_exchange });
                    }
                    return None;
                }
                FreeInstance(i) => {
                    let slot = *i as usize % MAX_INSTANCES;
                    if let Some(Some(x)) = self.instances.get_mut(slot).map(Option::take) {
                        fmi2FreeInstance(x.c);
                        // A second free of the same handle is ignored.
                        fmi2FreeInstance(x.c);
                    }
                    return None;
                }
                SetDebugLogging { i, on, categories, null: pass_null } => {
                    const NAMES: [&std::ffi::CStr; 6] = [
                        c"logStatusWarning",
                        c"logStatusDiscard",
                        c"logStatusError",
                        c"logCalls",
                        c"logEvents",
                        c"logNoSuchCategory",
                    ];
                    let pointers: Vec<*const c_char> = categories
                        .iter()
                        .take(8)
                        .map(|k| NAMES[*k as usize % NAMES.len()].as_ptr())
                        .collect();
                    if let Some(Some(x)) = self.instances.get_mut(*i as usize % MAX_INSTANCES) {
                        x.logging_changed = true;
                    }
                    let ptr = if *pass_null { std::ptr::null() } else { pointers.as_ptr() };
                    (fmi2SetDebugLogging(self.handle(*i), *on as i32, pointers.len(), ptr), *i)
                }
                SetupExperiment { i, tolerance, start, stop } => (
                    fmi2SetupExperiment(
                        self.handle(*i),
                        tolerance.is_some() as i32,
                        tolerance.unwrap_or(0.0),
                        *start,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    ),
                    *i,
                ),
                EnterInitializationMode(i) => (fmi2EnterInitializationMode(self.handle(*i)), *i),
                ExitInitializationMode(i) => (fmi2ExitInitializationMode(self.handle(*i)), *i),
                Terminate(i) => (fmi2Terminate(self.handle(*i)), *i),
                Reset(i) => (fmi2Reset(self.handle(*i)), *i),
                SetReal { i, refs, values, null: pass_null } => {
                    let vrs = self.refs(*i, refs);
                    let n = vrs.len().min(values.len());
                    let ptr = if *pass_null { std::ptr::null() } else { values.as_ptr() };
                    (fmi2SetReal(self.handle(*i), vrs.as_ptr(), n, ptr), *i)
                }
                GetReal { i, refs, null: pass_null } => {
                    let vrs = self.refs(*i, refs);
                    let mut out = vec![0.0; vrs.len()];
                    let ptr = if *pass_null { null as *mut f64 } else { out.as_mut_ptr() };
                    (fmi2GetReal(self.handle(*i), vrs.as_ptr(), vrs.len(), ptr), *i)
                }
                SetInteger { i, refs, values } => {
                    let vrs = self.refs(*i, refs);
                    let n = vrs.len().min(values.len());
                    (fmi2SetInteger(self.handle(*i), vrs.as_ptr(), n, values.as_ptr()), *i)
                }
                GetInteger { i, refs } => {
                    let vrs = self.refs(*i, refs);
                    let mut out = vec![0; vrs.len()];
                    (fmi2GetInteger(self.handle(*i), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()), *i)
                }
                SetBoolean { i, refs, values } => {
                    let vrs = self.refs(*i, refs);
                    let n = vrs.len().min(values.len());
                    (fmi2SetBoolean(self.handle(*i), vrs.as_ptr(), n, values.as_ptr()), *i)
                }
                GetBoolean { i, refs } => {
                    let vrs = self.refs(*i, refs);
                    let mut out = vec![0; vrs.len()];
                    (fmi2GetBoolean(self.handle(*i), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()), *i)
                }
                SetString { i, refs, null: pass_null } => {
                    let vrs = self.refs(*i, refs);
                    let strings: Vec<*const c_char> = vrs
                        .iter()
                        .map(|_| if *pass_null { std::ptr::null() } else { c"text".as_ptr() })
                        .collect();
                    (fmi2SetString(self.handle(*i), vrs.as_ptr(), vrs.len(), strings.as_ptr()), *i)
                }
                GetString { i, refs } => {
                    let vrs = self.refs(*i, refs);
                    let mut out: Vec<sys::fmi2String> = vec![std::ptr::null(); vrs.len()];
                    (fmi2GetString(self.handle(*i), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()), *i)
                }
                DoStep { i, t, h } => {
                    let c = self.handle(*i);
                    let now = self.current_time(c);
                    let t = match *t {
                        Time::Current => now,
                        Time::Off(d) => now + d,
                        Time::Any(t) => t,
                    };
                    // Long steps are legal and merely slow (the plant integrates with
                    // sub-steps of at most 10 ms); keep each run short.
                    let h = if h.is_finite() && *h > 0.5 { 0.5 } else { *h };
                    (fmi2DoStep(c, t, h, 1), *i)
                }
                CancelStep(i) => (fmi2CancelStep(self.handle(*i)), *i),
                GetStatus { i, kind, which } => {
                    let c = self.handle(*i);
                    let kind = kind.rem_euclid(6) as sys::fmi2StatusKind;
                    let status = match which % 5 {
                        0 => fmi2GetStatus(c, kind, &mut 0),
                        1 => fmi2GetRealStatus(c, kind, &mut 0.0),
                        2 => fmi2GetIntegerStatus(c, kind, &mut 0),
                        3 => fmi2GetBooleanStatus(c, kind, &mut 0),
                        _ => fmi2GetStringStatus(c, kind, &mut std::ptr::null()),
                    };
                    (status, *i)
                }
                GetFMUstate { i, overwrite } => {
                    let mut state = overwrite.map_or(std::ptr::null_mut(), |s| self.state(s));
                    let status = fmi2GetFMUstate(self.handle(*i), &mut state);
                    if status == OK && !self.states.contains(&state) && self.states.len() < 64 {
                        self.states.push(state);
                    }
                    (status, *i)
                }
                SetFMUstate { i, s } => (fmi2SetFMUstate(self.handle(*i), self.state(*s)), *i),
                FreeFMUstate { i, s } => {
                    // The master's copy of the handle keeps its value: a later call may
                    // pass the freed pointer again, which must be refused.
                    let mut state = self.state(*s);
                    (fmi2FreeFMUstate(self.handle(*i), &mut state), *i)
                }
                Serialize { i, s, short } => {
                    let c = self.handle(*i);
                    let state = self.state(*s);
                    let mut size = 0;
                    let status = fmi2SerializedFMUstateSize(c, state, &mut size);
                    if status != OK {
                        (status, *i)
                    } else {
                        let mut bytes = vec![0u8; size.saturating_sub(*short as usize)];
                        let status = fmi2SerializeFMUstate(
                            c,
                            state,
                            bytes.as_mut_ptr() as *mut sys::fmi2Byte,
                            bytes.len(),
                        );
                        if status == OK {
                            self.blobs.push(bytes);
                            self.blobs.truncate(MAX_STATES);
                        }
                        (status, *i)
                    }
                }
                Deserialize { i, blob, damage } => {
                    let mut bytes = if self.blobs.is_empty() {
                        Vec::new()
                    } else {
                        self.blobs[*blob as usize % self.blobs.len()].clone()
                    };
                    match damage {
                        Damage::None => {}
                        Damage::Truncate(n) => bytes.truncate(*n as usize),
                        Damage::Flip(at, mask) => {
                            if !bytes.is_empty() {
                                let at = *at as usize % bytes.len();
                                bytes[at] ^= mask;
                            }
                        }
                        Damage::Append(b) => bytes.push(*b),
                        Damage::Replace(other) => bytes = other.clone(),
                    }
                    let mut state = std::ptr::null_mut();
                    let status = fmi2DeSerializeFMUstate(
                        self.handle(*i),
                        bytes.as_ptr() as *const sys::fmi2Byte,
                        bytes.len(),
                        &mut state,
                    );
                    if status == OK && self.states.len() < 64 {
                        self.states.push(state);
                    }
                    (status, *i)
                }
                Unsupported { i, which } => {
                    let c = self.handle(*i);
                    let mut x = [0.0; 4];
                    let status = match which % 8 {
                        0 => fmi2GetDirectionalDerivative(c, &0, 1, &0, 1, &1.0, x.as_mut_ptr()),
                        1 => fmi2SetRealInputDerivatives(c, &0, 1, &1, &1.0),
                        2 => fmi2GetRealOutputDerivatives(c, &0, 1, &1, x.as_mut_ptr()),
                        3 => fmi2EnterEventMode(c),
                        4 => fmi2SetTime(c, 1.0),
                        5 => fmi2GetDerivatives(c, x.as_mut_ptr(), 4),
                        6 => fmi2SetContinuousStates(c, x.as_ptr(), 4),
                        _ => fmi2GetContinuousStates(c, x.as_mut_ptr(), 4),
                    };
                    (status, *i)
                }
                ModelExchange { i, which, n, value } => {
                    // Arrays of any length up to 16, so that wrong sizes are tried too.
                    let c = self.handle(*i);
                    let n = *n as usize % 17;
                    let mut x = [*value; 16];
                    let mut info = sys::fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: 0,
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    let (mut enter, mut terminate) = (0, 0);
                    let status = match which % 10 {
                        0 => fmi2EnterEventMode(c),
                        1 => fmi2NewDiscreteStates(c, &mut info),
                        2 => fmi2EnterContinuousTimeMode(c),
                        3 => fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate),
                        4 => fmi2SetTime(c, *value),
                        5 => fmi2SetContinuousStates(c, x.as_ptr(), n),
                        6 => fmi2GetContinuousStates(c, x.as_mut_ptr(), n),
                        7 => fmi2GetDerivatives(c, x.as_mut_ptr(), n),
                        8 => fmi2GetEventIndicators(c, x.as_mut_ptr(), n),
                        _ => fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), n),
                    };
                    if status == OK && (6..=9).contains(&(which % 10)) {
                        assert!(x[..n].iter().all(|v| v.is_finite()), "non-finite value with fmi2OK: {op:?}");
                    }
                    (status, *i)
                }
                Fmi3 { model, array_form, model_exchange, calls } => {
                    fmi3_session(*model, *array_form, *model_exchange, calls);
                    return None;
                }
                Garbage { handle, which } => {
                    // Never a live instance: any address other than a handed-out handle.
                    let c = *handle as sys::fmi2Component;
                    if self.instances.iter().flatten().any(|x| x.c == c) {
                        return None;
                    }
                    let status = match which % 4 {
                        0 => fmi2DoStep(c, 0.0, 0.1, 1),
                        1 => fmi2Reset(c),
                        2 => fmi2GetReal(c, &0, 1, &mut 0.0),
                        _ => fmi2SetFMUstate(c, null),
                    };
                    assert_eq!(status, sys::fmi2Status_fmi2Error, "garbage handle");
                    return None;
                }
            }
        };
        Some((status, i))
    }
}

const OK3: sys3::fmi3Status = sys3::fmi3Status_fmi3OK;

fn check_status3(status: sys3::fmi3Status, what: &str) {
    assert!(status <= sys3::fmi3Status_fmi3Error, "{what}: status {status}");
}

/// An FMI 3.0 session: every status one a synchronous FMU may return, no non-finite value
/// with fmi3OK, and afterwards a reset to a working instance.
fn fmi3_session(model: u8, array_form: bool, model_exchange: bool, calls: &[Call3]) {
    let info = models()[model as usize % models().len()];
    let form = if array_form { Form::Array } else { Form::Scalar };
    let layout = Layout::new(info, form);
    let token = CString::new(instantiation_token(info, form)).unwrap();
    let null = std::ptr::null_mut();
    let c = unsafe {
        if model_exchange {
            fmi3InstantiateModelExchange(
                c"fuzz3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                null,
                None,
            )
        } else {
            let no_refs = std::ptr::null();
            fmi3InstantiateCoSimulation(
                c"fuzz3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                no_refs,
                0,
                null,
                None,
                None,
            )
        }
    };
    assert!(!c.is_null(), "fmi3 instantiation");
    let n = layout.variables.len() as u32;
    let refs = |refs: &[Ref]| -> Vec<u32> {
        refs.iter()
            .take(32)
            .map(|r| match *r {
                Ref::Near(k) => k as u32 % (n + 2),
                Ref::Any(vr) => vr,
            })
            .collect()
    };
    // The right nValues for `vrs`, shifted by `extra` (at least 0), and a buffer for it.
    let count = |vrs: &[u32], extra: i8| -> usize {
        let held: usize = vrs.iter().map(|&vr| layout.variable(vr).map_or(1, |v| v.len())).sum();
        (held as i64 + extra as i64).max(0) as usize
    };
    let time = layout.time();
    let now = || {
        let mut t = 0.0;
        unsafe { fmi3GetFloat64(c, &time, 1, &mut t, 1) };
        t
    };
    for call in calls.iter().take(64) {
        let what = format!("{call:?}");
        let mut flags = [false; 5];
        let mut real = 0.0;
        let status = unsafe {
            match call {
                Call3::EnterInitializationMode { start } => {
                    fmi3EnterInitializationMode(c, false, 0.0, *start, false, 0.0)
                }
                Call3::ExitInitializationMode => fmi3ExitInitializationMode(c),
                Call3::GetFloat64 { refs: r, extra } => {
                    let vrs = refs(r);
                    let n_values = count(&vrs, *extra);
                    let mut out = vec![0.0; n_values];
                    let status = fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n_values);
                    if status == OK3 {
                        assert!(out.iter().all(|x| x.is_finite()), "non-finite value with fmi3OK: {what}");
                    }
                    status
                }
                Call3::SetFloat64 { refs: r, values, extra } => {
                    let vrs = refs(r);
                    let n_values = count(&vrs, *extra);
                    let values: Vec<f64> =
                        (0..n_values).map(|k| values.get(k).copied().unwrap_or(0.0)).collect();
                    fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n_values)
                }
                Call3::GetInt32 { refs: r, extra } => {
                    let vrs = refs(r);
                    let n_values = count(&vrs, *extra);
                    let mut out = vec![0; n_values];
                    fmi3GetInt32(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n_values)
                }
                Call3::SetInt32 { refs: r, values } => {
                    let vrs = refs(r);
                    let n_values = vrs.len().min(values.len());
                    fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n_values)
                }
                Call3::GetBoolean { refs: r } => {
                    let vrs = refs(r);
                    let mut out = vec![false; vrs.len()];
                    fmi3GetBoolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
                }
                Call3::DoStep { t, h } => {
                    let t = match *t {
                        Time::Current => now(),
                        Time::Off(d) => now() + d,
                        Time::Any(t) => t,
                    };
                    let h = if h.is_finite() && *h > 0.5 { 0.5 } else { *h };
                    let [a, b, d, ..] = &mut flags;
                    let status = fmi3DoStep(c, t, h, true, a, b, d, &mut real);
                    if status == OK3 {
                        assert!(real.is_finite(), "lastSuccessfulTime {real}");
                    }
                    status
                }
                Call3::EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c),
                Call3::EnterEventMode => fmi3EnterEventMode(c),
                Call3::SetTime(t) => fmi3SetTime(c, *t),
                Call3::UpdateDiscreteStates => {
                    let [a, b, d, e, f] = &mut flags;
                    fmi3UpdateDiscreteStates(c, a, b, d, e, f, &mut real)
                }
                Call3::Derivatives { n } => {
                    let n = *n as usize % 17;
                    let mut x = [0.0; 16];
                    let status = fmi3GetContinuousStateDerivatives(c, x.as_mut_ptr(), n);
                    if status == OK3 {
                        assert!(x[..n].iter().all(|v| v.is_finite()), "non-finite derivative with fmi3OK");
                    }
                    status
                }
                Call3::DirectionalDerivative { unknown, known, extra } => {
                    let (u, k) = (refs(&[*unknown]), refs(&[*known]));
                    let (nu, nk) = (count(&u, 0), count(&k, *extra));
                    let seed = vec![1.0; nk];
                    let mut out = vec![0.0; nu];
                    let status = fmi3GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        1,
                        k.as_ptr(),
                        1,
                        seed.as_ptr(),
                        nk,
                        out.as_mut_ptr(),
                        nu,
                    );
                    if status == OK3 {
                        assert!(out.iter().all(|x| x.is_finite()), "non-finite sensitivity with fmi3OK");
                    }
                    status
                }
                Call3::SaveAndRestore => {
                    let mut state = std::ptr::null_mut();
                    let status = fmi3GetFMUState(c, &mut state);
                    if status == OK3 {
                        assert_eq!(fmi3SetFMUState(c, state), OK3, "restore a state just taken");
                        assert_eq!(fmi3FreeFMUState(c, &mut state), OK3);
                    }
                    status
                }
                Call3::Terminate => fmi3Terminate(c),
                Call3::Reset => fmi3Reset(c),
            }
        };
        check_status3(status, &what);
    }
    unsafe {
        assert_eq!(fmi3Reset(c), OK3, "fmi3 reset after the session");
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
        if model_exchange {
            assert_eq!(fmi3EnterContinuousTimeMode(c), OK3);
            assert_eq!(fmi3SetTime(c, 0.01), OK3);
        } else {
            let mut flags = [false; 3];
            let mut last = 0.0;
            let [a, b, d] = &mut flags;
            assert_eq!(fmi3DoStep(c, 0.0, 0.01, true, a, b, d, &mut last), OK3);
        }
        fmi3FreeInstance(c);
    }
}

fuzz_target!(|ops: Vec<Op>| {
    library::capture_log();
    let mut master = Master::default();
    for op in ops.iter().take(256) {
        // Only the count of lines matters here: keep the capture from growing.
        library::clear_log();
        let before = library::lines_logged();
        if let Some((status, i)) = master.run(op) {
            check_status(status, &format!("{op:?}"));
            if let Some(x) = master.instance(i) {
                if status != OK && !x.logging_changed {
                    assert!(library::lines_logged() > before, "refused without a log line: {op:?}");
                }
            }
        }
    }
    // Whatever happened, each instance resets to a working one, then frees cleanly (with
    // the FMU states it made).
    for x in master.instances.iter().flatten() {
        unsafe {
            assert_eq!(fmi2Reset(x.c), OK, "reset after the sequence");
            assert_eq!(fmi2SetupExperiment(x.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(x.c), OK);
            assert_eq!(fmi2ExitInitializationMode(x.c), OK);
            if x.model_exchange {
                assert_eq!(fmi2EnterContinuousTimeMode(x.c), OK, "{}", x.info.model_name);
                assert_eq!(fmi2SetTime(x.c, 0.01), OK, "{}", x.info.model_name);
            } else {
                assert_eq!(fmi2DoStep(x.c, 0.0, 0.01, 1), OK, "{}", x.info.model_name);
            }
            fmi2FreeInstance(x.c);
        }
    }
});
