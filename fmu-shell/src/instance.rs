//! The generic layer: one instance of any [`Model`], as co-simulation or as model
//! exchange, with the FMI 2.0 state machines of both, argument checks and
//! input/parameter bookkeeping. Safe Rust: raw pointers have been turned into slices by
//! the ABI shell already.

use std::any::Any;

use super::jacobian::Jacobian;
use super::logger::{Category, Logger};
use super::model::{definition, Definition, EventUpdate, Model, Values};
use super::serialization::{self, SavedInstance};
use super::variables::{BaseType, Causality, ModelInfo, Runs};
use super::{FmiError, FmiResult, Status};

/// The states of FMI 2.0 co-simulation (standard, section 4.2.4) and model exchange
/// (section 3.2.3); an instance is of one kind and reaches only its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// Co-simulation.
    StepComplete,
    StepFailed,
    Terminated,
    /// An internal error (a caught panic): only fmi2Get*, fmi2Reset, fmi2FreeInstance.
    Error,
    /// Model exchange.
    EventMode,
    ContinuousTimeMode,
}

use State::*;

/// The byte code of each state in serialized FMU states: the position in this list.
const STATE_CODES: [State; 8] = [
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];

const ANY_LIVE: &[State] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
const READABLE: &[State] =
    &[InitializationMode, StepComplete, StepFailed, Terminated, Error, EventMode, ContinuousTimeMode];
const WRITABLE: &[State] = &[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode];
/// Model exchange: where the state and event indicators can be read.
const ME_AFTER_INSTANTIATION: &[State] =
    &[InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error];
/// Integer, Boolean and String values change only at events: not in continuous-time mode.
const DISCRETE_WRITABLE: &[State] = &[Instantiated, InitializationMode, StepComplete, EventMode];

/// Which interface an instance was made for (fmi2Instantiate's fmuType).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    ModelExchange,
    CoSimulation,
}

impl State {
    /// The interface whose state machine has this state, if only one has it.
    fn only_in(self) -> Option<FmuType> {
        match self {
            StepComplete | StepFailed => Some(FmuType::CoSimulation),
            EventMode | ContinuousTimeMode => Some(FmuType::ModelExchange),
            Instantiated | InitializationMode | Terminated | Error => None,
        }
    }
}

/// What fmi2GetStatus & co. ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

/// The object-safe face of an instance, which the ABI shell calls into.
pub trait Slave: Send {
    fn info(&self) -> &'static ModelInfo;
    fn logger(&self) -> &Logger;
    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> FmiResult;
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> FmiResult;
    fn enter_initialization_mode(&mut self) -> FmiResult;
    fn exit_initialization_mode(&mut self) -> FmiResult;
    fn terminate(&mut self) -> FmiResult;
    fn reset(&mut self) -> FmiResult;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> FmiResult;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> FmiResult;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult;
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult;
    /// fmi2GetString / fmi2SetString: none of our FMUs has String variables.
    fn check_string_access(&mut self, vrs: &[u32], write: bool) -> FmiResult;
    fn do_step(&mut self, t: f64, h: f64) -> FmiResult;
    fn cancel_step(&mut self) -> FmiResult;
    fn status(&self, kind: StatusKind) -> FmiResult<StatusValue>;
    fn get_fmu_state(&self) -> FmiResult<Box<dyn Any + Send>>;
    fn set_fmu_state(&mut self, state: &(dyn Any + Send)) -> FmiResult;
    fn fmu_state_allowed(&self, function: &str) -> FmiResult;
    /// The portable byte form of a state from `get_fmu_state` (see [`super::serialization`]).
    fn serialize_fmu_state(&self, state: &(dyn Any + Send)) -> FmiResult<Vec<u8>>;
    /// A state for `set_fmu_state` from bytes of `serialize_fmu_state`; refuses others.
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> FmiResult<Box<dyn Any + Send>>;
    /// Model exchange (fmi2SetTime, fmi2SetContinuousStates, …): see the standard, §3.2.
    fn set_time(&mut self, time: f64) -> FmiResult;
    fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult;
    fn get_continuous_states(&mut self, x: &mut [f64]) -> FmiResult;
    fn get_derivatives(&mut self, dx: &mut [f64]) -> FmiResult;
    fn get_event_indicators(&mut self, z: &mut [f64]) -> FmiResult;
    fn get_nominals_of_continuous_states(&mut self, nominals: &mut [f64]) -> FmiResult;
    fn enter_event_mode(&mut self) -> FmiResult;
    /// The event's outcome, for fmi2EventInfo.
    fn new_discrete_states(&mut self) -> FmiResult<(Status, EventUpdate)>;
    fn enter_continuous_time_mode(&mut self) -> FmiResult;
    /// (enterEventMode, terminateSimulation).
    fn completed_integrator_step(&mut self) -> FmiResult<(bool, bool)>;
    /// fmi2GetDirectionalDerivative: `unknown` outputs (or state derivatives) by `known`
    /// inputs (or continuous states), times `seed`.
    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> FmiResult;
    /// Marks the instance unusable after an internal error.
    fn poison(&mut self);
    fn state(&self) -> State;
    /// The instance's current time: the end of the last successful step (co-simulation)
    /// or the last fmi2SetTime / fmi3SetTime (model exchange).
    fn time(&self) -> f64;
    fn fmu_type(&self) -> FmuType;
}

/// The answer to a status query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StatusValue {
    Status(Status),
    Real(f64),
    Boolean(bool),
}

/// A saved instance (fmi2GetFMUstate): everything that determines its future.
#[derive(Clone)]
struct Snapshot<M: Model> {
    fmu_type: FmuType,
    state: State,
    values: Values,
    model: Option<M>,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    outputs_current: bool,
    derivatives_current: bool,
}

/// One FMU instance of model `M`.
pub struct Instance<M: Model> {
    def: &'static Definition<M>,
    fmu_type: FmuType,
    logger: Logger,
    state: State,
    values: Values,
    /// Created from the parameters on first need in initialization mode.
    model: Option<M>,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Whether the outputs in `values` belong to the current state and inputs.
    outputs_current: bool,
    /// The same for the state-derivative outputs, which the model computes only when
    /// they are read ([`Model::derivatives`]), and their buffer.
    derivatives_current: bool,
    x_dot: Vec<f64>,
    last_step_status: Status,
    /// Reference lists that passed [`Instance::check_references`] recently: masters pass
    /// the same few lists every step, so a repeat costs one comparison.
    checked: [CheckedReferences; 4],
    next_checked: usize,
    /// Seed and result stores of fmi2GetDirectionalDerivative, one slot per variable.
    scratch: (Values, Values),
    /// The model's Jacobian ([`Model::jacobian`]), allocated on first use, and whether it
    /// belongs to the current state, inputs and time.
    jacobian: Vec<f64>,
    jacobian_current: bool,
    /// The last unknowns of fmi2GetDirectionalDerivative that passed the checks, with
    /// their rows in the Jacobian.
    unknown_rows: (Vec<u32>, Vec<usize>),
}

/// A reference list that passed the checks for one kind of call, and what it touches.
#[derive(Debug, Clone, Default, PartialEq)]
struct CheckedReferences {
    call: Option<(BaseType, bool, bool)>,
    vrs: Vec<u32>,
    touches: Touches,
}

/// Which causalities a checked reference list contains.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Touches {
    parameter: bool,
    output: bool,
    derivative: bool,
    /// Variables with bounds or enumeration items, whose values must be checked.
    constrained: bool,
}

fn error(message: impl Into<String>) -> FmiError {
    FmiError::new(Status::Error, message)
}

/// [`error`] on a path a correct master never takes.
#[cold]
fn cold_error(message: String) -> FmiError {
    error(message)
}

impl<M: Model> Instance<M> {
    /// A co-simulation instance.
    pub fn new(logger: Logger) -> Self {
        Self::of_type(logger, FmuType::CoSimulation)
    }

    pub fn of_type(logger: Logger, fmu_type: FmuType) -> Self {
        let def = definition::<M>();
        Self {
            def,
            fmu_type,
            logger,
            state: Instantiated,
            values: Values::start_values(&def.info),
            model: None,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_current: false,
            derivatives_current: false,
            x_dot: vec![0.0; def.info.states.len()],
            last_step_status: Status::Ok,
            checked: Default::default(),
            next_checked: 0,
            scratch: (Values::zeros(def.info.variables.len()), Values::zeros(def.info.variables.len())),
            jacobian: Vec::new(),
            jacobian_current: false,
            unknown_rows: Default::default(),
        }
    }

    /// The model, once the parameters have been read.
    pub fn model(&self) -> Option<&M> {
        self.model.as_ref()
    }

    // The checks every call starts with are inlined; their messages are formed out of line
    // (#[cold]), so that a call that passes pays for the comparisons alone.
    #[inline]
    fn require(&self, allowed: &[State], function: &str) -> FmiResult<()> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(self.not_allowed(allowed, function))
        }
    }

    #[cold]
    fn not_allowed(&self, allowed: &[State], function: &str) -> FmiError {
        error(format!("{function} is not allowed in state {:?} (allowed in {allowed:?})", self.state))
    }

    #[inline]
    fn require_type(&self, fmu_type: FmuType, function: &str) -> FmiResult<()> {
        if self.fmu_type == fmu_type {
            Ok(())
        } else {
            Err(self.wrong_type(fmu_type, function))
        }
    }

    #[cold]
    fn wrong_type(&self, fmu_type: FmuType, function: &str) -> FmiError {
        error(format!("{function} needs a {fmu_type:?} instance, this one is {:?}", self.fmu_type))
    }

    /// The checks every model-exchange function starts with.
    #[inline(always)]
    fn model_exchange(&self, allowed: &[State], function: &str) -> FmiResult<()> {
        self.require_type(FmuType::ModelExchange, function)?;
        self.require(allowed, function)?;
        self.trace(|| function.to_string());
        Ok(())
    }

    /// A state-sized argument must have the declared length.
    #[inline]
    fn states_length(&self, n: usize, what: &str) -> FmiResult<()> {
        let nx = self.def.info.states.len();
        if n == nx {
            Ok(())
        } else {
            Err(cold_error(format!("{what} has {n} elements, this FMU has {nx} continuous states")))
        }
    }

    #[inline]
    fn trace(&self, message: impl FnOnce() -> String) {
        if self.logger.is_enabled(Category::Calls) {
            self.logger.log(Status::Ok, Category::Calls, &message());
        }
    }

    /// Checks every value reference of a get/set call before anything is touched, and
    /// tells whether the list contains parameters or outputs.
    fn check_references(&mut self, vrs: &[u32], base: BaseType, write: bool) -> FmiResult<Touches> {
        let initialized = !matches!(self.state, Instantiated | InitializationMode);
        let call = Some((base, write, initialized));
        if let Some(hit) = self.checked.iter().find(|c| c.call == call && c.vrs == vrs) {
            return Ok(hit.touches);
        }
        let info = &self.def.info;
        let mut touches = Touches::default();
        for &vr in vrs {
            let Some(access) = info.access.get(vr as usize) else {
                return Err(error(format!(
                    "unknown value reference {vr} (this FMU has 0..{})",
                    info.variables.len().saturating_sub(1)
                )));
            };
            if access.base != base || (write && !access.settable(initialized)) {
                return Err(self.reference_error(vr, base));
            }
            touches.parameter |= access.causality == Causality::Parameter;
            touches.output |= access.causality == Causality::Output && !access.derivative;
            touches.derivative |= access.derivative;
            touches.constrained |= access.constrained;
        }
        let slot = &mut self.checked[self.next_checked];
        slot.call = call;
        slot.vrs.clear();
        slot.vrs.extend_from_slice(vrs);
        slot.touches = touches;
        self.next_checked = (self.next_checked + 1) % self.checked.len();
        Ok(touches)
    }

    /// The message for a value reference that exists but does not fit the call.
    fn reference_error(&self, vr: u32, base: BaseType) -> FmiError {
        let info = &self.def.info;
        let v = &info.variables[vr as usize];
        if info.access[vr as usize].base != base {
            return error(format!(
                "value reference {vr} ({}) is a {}, not a {base:?}",
                v.name,
                v.type_name()
            ));
        }
        let why = match v.causality {
            Causality::Parameter => "a fixed parameter can only be set before fmi2ExitInitializationMode",
            _ => "only inputs and parameters can be set",
        };
        error(format!("cannot set {} (value reference {vr}): {why}", v.name))
    }

    /// Builds the model from the parameters if that has not happened yet.
    #[inline]
    fn ensure_model(&mut self) -> FmiResult<&mut M> {
        if self.model.is_none() {
            self.build()?;
        }
        Ok(self.model.as_mut().expect("model was just created"))
    }

    #[cold]
    fn build(&mut self) -> FmiResult<()> {
        let model = build_model(self.def, &self.values, self.start_time)
            .map_err(|why| error(format!("invalid parameters: {why}")))?;
        self.model = Some(model);
        Ok(())
    }

    /// Brings the outputs up to date with the state and inputs; a non-finite result is
    /// refused (and stays stale) rather than reported.
    fn ensure_outputs(&mut self) -> FmiResult<()> {
        if self.outputs_current {
            return Ok(());
        }
        self.ensure_model()?;
        let (def, time) = (self.def, self.time);
        let model = self.model.as_ref().expect("ensured above");
        model
            .evaluate(&def.ports, &mut self.values, time)
            .and_then(|()| finite(&def.info, &self.values, &def.info.output_runs))
            .map_err(|why| error(format!("cannot evaluate outputs at t = {time}: {why}")))?;
        self.outputs_current = true;
        Ok(())
    }

    /// Brings the state-derivative outputs in `values` up to date, for fmi2GetReal. They
    /// come from the state and inputs, not from the other outputs, so reading them costs
    /// one evaluation of the derivatives and nothing else.
    fn ensure_derivative_outputs(&mut self) -> FmiResult<()> {
        if self.derivatives_current {
            return Ok(());
        }
        let mut x_dot = std::mem::take(&mut self.x_dot);
        let evaluated = self.evaluate_derivatives(&mut x_dot);
        if evaluated.is_ok() {
            let store = self.values.as_mut_slice();
            for (&vr, &value) in self.def.info.derivatives.iter().zip(&x_dot) {
                store[vr as usize] = value;
            }
            self.derivatives_current = true;
        }
        self.x_dot = x_dot;
        evaluated
    }

    /// [`Model::derivatives`] into `x_dot`, which must be finite.
    #[inline(always)]
    fn evaluate_derivatives(&mut self, x_dot: &mut [f64]) -> FmiResult<()> {
        self.ensure_model()?;
        let (def, time) = (self.def, self.time);
        let model = self.model.as_ref().expect("ensured above");
        match model.derivatives(&def.ports, &self.values, time, x_dot) {
            Ok(()) if all_finite(x_dot) => Ok(()),
            Ok(()) => Err(not_finite_derivative(&def.info, x_dot, time)),
            Err(why) => Err(cold_error(format!("cannot evaluate the derivatives at t = {time}: {why}"))),
        }
    }

    /// Forms the model's Jacobian at the current point unless it is formed already. Its
    /// entries are not checked here: every derivative read from it is (a non-finite
    /// entry makes every answer that uses it non-finite, a zero seed included).
    fn ensure_jacobian(&mut self) -> FmiResult<()> {
        if self.jacobian_current {
            return Ok(());
        }
        let (def, time) = (self.def, self.time);
        let index = &def.info.derivative_index;
        if self.jacobian.len() != index.len() {
            self.jacobian = vec![0.0; index.len()];
        }
        let model = self.model.as_ref().expect("ensured by the caller");
        model
            .jacobian(&def.ports, &self.values, time, &mut Jacobian::new(index, &mut self.jacobian))
            .map_err(|why| error(format!("at t = {time}: {why}")))?;
        self.jacobian_current = true;
        Ok(())
    }

    /// A directional derivative from [`Model::directional_derivative`], for models
    /// without a Jacobian of their own.
    fn seeded_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> FmiResult<()> {
        let (def, time) = (self.def, self.time);
        // Scratch stores kept by the instance: the seed is all zeros between calls, and
        // the unknowns read are zeroed before the model writes them.
        let (dv, derivative) = &mut self.scratch;
        for (&vr, &x) in known.iter().zip(seed) {
            dv.as_mut_slice()[vr as usize] += x;
        }
        for &vr in unknown {
            derivative.as_mut_slice()[vr as usize] = 0.0;
        }
        let model = self.model.as_ref().expect("ensured by the caller");
        let result = model
            .directional_derivative(&def.ports, &self.values, dv, time, derivative)
            .map_err(|why| error(format!("at t = {time}: {why}")));
        for &vr in known {
            dv.as_mut_slice()[vr as usize] = 0.0;
        }
        result?;
        for (o, &vr) in out.iter_mut().zip(unknown) {
            *o = derivative.as_slice()[vr as usize];
        }
        Ok(())
    }

    /// Inputs, parameters or the state changed: every output must be evaluated again.
    fn outputs_stale(&mut self) {
        self.outputs_current = false;
        self.derivatives_current = false;
        self.jacobian_current = false;
    }

    fn write<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        base: BaseType,
        convert: impl Fn(T, u32) -> Result<f64, String>,
    ) -> FmiResult {
        self.require(DISCRETE_WRITABLE, "fmi2Set*")?;
        let touches = self.check_references(vrs, base, true)?;
        let info = &self.def.info;
        // Two passes: every value is checked before the first one is written.
        for (&vr, &value) in vrs.iter().zip(values) {
            convert(value, vr).map_err(|why| {
                error(format!("{} (value reference {vr}): {why}", info.variables[vr as usize].name))
            })?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let x = convert(value, vr).expect("checked in the first pass");
            self.values.as_mut_slice()[vr as usize] = x;
        }
        if touches.parameter {
            self.model = None;
        }
        self.outputs_stale();
        Ok(Status::Ok)
    }

    fn read(&mut self, vrs: &[u32], base: BaseType) -> FmiResult<()> {
        self.require(READABLE, "fmi2Get*")?;
        let touches = self.check_references(vrs, base, false)?;
        if touches.output {
            self.ensure_outputs()?;
        }
        if touches.derivative {
            self.ensure_derivative_outputs()?;
        }
        Ok(())
    }

    /// A saved state of this model's type, or why it is not one.
    fn own_snapshot(state: &(dyn Any + Send)) -> FmiResult<&Snapshot<M>> {
        state
            .downcast_ref::<Snapshot<M>>()
            .ok_or_else(|| error(format!("the FMU state was not taken from a {} instance", M::NAME)))
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            fmu_type: self.fmu_type,
            state: self.state,
            values: self.values.clone(),
            model: self.model.clone(),
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            outputs_current: self.outputs_current,
            derivatives_current: self.derivatives_current,
        }
    }
}

impl<M: Model> Slave for Instance<M> {
    fn info(&self) -> &'static ModelInfo {
        &self.def.info
    }

    fn logger(&self) -> &Logger {
        &self.logger
    }

    fn state(&self) -> State {
        self.state
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn fmu_type(&self) -> FmuType {
        self.fmu_type
    }

    fn poison(&mut self) {
        self.state = Error;
    }

    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> FmiResult {
        self.require(ANY_LIVE, "fmi2SetDebugLogging")?;
        self.logger.set_debug_logging(logging_on, categories).map_err(error)?;
        Ok(Status::Ok)
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> FmiResult {
        self.require(&[Instantiated], "fmi2SetupExperiment")?;
        self.trace(|| format!("fmi2SetupExperiment(tolerance={tolerance:?}, start={start}, stop={stop:?})"));
        if !start.is_finite() {
            return Err(error(format!("start time must be finite, got {start}")));
        }
        if let Some(stop) = stop {
            if !(stop >= start) {
                return Err(error(format!("stop time {stop} is before the start time {start}")));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0) {
                return Err(error(format!("tolerance must be > 0, got {tol}")));
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.model = None;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> FmiResult {
        self.require(&[Instantiated], "fmi2EnterInitializationMode")?;
        self.trace(|| "fmi2EnterInitializationMode".into());
        self.state = InitializationMode;
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> FmiResult {
        self.require(&[InitializationMode], "fmi2ExitInitializationMode")?;
        self.trace(|| "fmi2ExitInitializationMode".into());
        self.ensure_outputs()?;
        self.state = match self.fmu_type {
            FmuType::CoSimulation => StepComplete,
            FmuType::ModelExchange => EventMode,
        };
        Ok(Status::Ok)
    }

    fn terminate(&mut self) -> FmiResult {
        self.require(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode], "fmi2Terminate")?;
        self.trace(|| "fmi2Terminate".into());
        self.state = Terminated;
        Ok(Status::Ok)
    }

    fn reset(&mut self) -> FmiResult {
        self.require(ANY_LIVE, "fmi2Reset")?;
        self.trace(|| "fmi2Reset".into());
        let logger = self.logger.clone();
        *self = Self::of_type(logger, self.fmu_type);
        Ok(Status::Ok)
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        self.read(vrs, BaseType::Real)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.as_slice()[vr as usize];
        }
        Ok(Status::Ok)
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        self.read(vrs, BaseType::Integer)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.as_slice()[vr as usize] as i32;
        }
        Ok(Status::Ok)
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        self.read(vrs, BaseType::Boolean)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = (self.values.as_slice()[vr as usize] != 0.0) as i32;
        }
        Ok(Status::Ok)
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        self.trace(|| format!("fmi2SetReal(vr={vrs:?}, value={values:?})"));
        // The hot path of every master: one check pass, one copy pass, no conversion.
        self.require(WRITABLE, "fmi2SetReal")?;
        let touches = self.check_references(vrs, BaseType::Real, true)?;
        // A branch-free pass (it vectorises) decides; the search runs only on failure.
        if !values.iter().fold(true, |ok, x| ok & x.is_finite()) {
            let i = values.iter().position(|x| !x.is_finite()).expect("one is not finite");
            let name = &self.def.info.variables[vrs[i] as usize].name;
            return Err(error(format!(
                "{name} (value reference {}): value must be finite, got {}",
                vrs[i], values[i]
            )));
        }
        if touches.constrained {
            let variables = &self.def.info.variables;
            for (&vr, &x) in vrs.iter().zip(values) {
                let v = &variables[vr as usize];
                if let Some(why) = v.refuses(x) {
                    return Err(error(format!("{} (value reference {vr}): {why}", v.name)));
                }
            }
        }
        let store = self.values.as_mut_slice();
        for (&vr, &x) in vrs.iter().zip(values) {
            store[vr as usize] = x;
        }
        if touches.parameter {
            self.model = None;
        }
        self.outputs_stale();
        Ok(Status::Ok)
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        self.trace(|| format!("fmi2SetInteger(vr={vrs:?}, value={values:?})"));
        let variables = &self.def.info.variables;
        self.write(vrs, values, BaseType::Integer, |x, vr| match variables[vr as usize].refuses(x as f64) {
            Some(why) => Err(why),
            None => Ok(x as f64),
        })
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        self.trace(|| format!("fmi2SetBoolean(vr={vrs:?}, value={values:?})"));
        self.write(vrs, values, BaseType::Boolean, |x, _| Ok(if x != 0 { 1.0 } else { 0.0 }))
    }

    fn check_string_access(&mut self, vrs: &[u32], write: bool) -> FmiResult {
        if write {
            self.require(DISCRETE_WRITABLE, "fmi2SetString")?;
        } else {
            self.require(READABLE, "fmi2GetString")?;
        }
        self.check_references(vrs, BaseType::String, write)?;
        Ok(Status::Ok)
    }

    fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        self.require_type(FmuType::CoSimulation, "fmi2DoStep")?;
        self.require(&[StepComplete], "fmi2DoStep")?;
        self.trace(|| format!("fmi2DoStep(t={t}, h={h})"));
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            return Err(error(format!(
                "communication step must be finite and > 0 at a finite time, got t = {t}, h = {h}"
            )));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if (t - self.time).abs() > tolerance {
            return Err(error(format!(
                "communication point {t} does not match the instance's time {}",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(error(format!(
                    "step to {} goes past the stop time {stop} set in fmi2SetupExperiment",
                    t + h
                )));
            }
        }
        let end = t + h;
        if !end.is_finite() {
            return Err(error(format!(
                "the step from t = {t} by {h} s ends at t = {end}, beyond the finite numbers"
            )));
        }
        let def = self.def;
        let model = self.model.as_mut().expect("a model exists after initialization");
        // A model with a state of its own is checked after the step as well: keep what
        // it was so that a step with non-finite results can be undone.
        let before = M::HAS_STATE.then(|| model.clone());
        let outcome = model.step(&def.ports, &self.values, t, h).and_then(|()| {
            self.time = end;
            self.outputs_stale();
            if M::HAS_STATE || !def.info.has_inputs {
                // The outputs now depend on the new state and time alone: evaluate them
                // here so that the step, not a later read, reports a non-finite result.
                let model = self.model.as_ref().expect("stepped above");
                model
                    .evaluate(&def.ports, &mut self.values, end)
                    .and_then(|()| finite(&def.info, &self.values, &def.info.output_runs))
                    .map(|()| self.outputs_current = true)
            } else {
                Ok(())
            }
        });
        match outcome {
            Ok(()) => {
                self.last_step_status = Status::Ok;
                Ok(Status::Ok)
            }
            Err(why) => {
                if let Some(before) = before {
                    self.model = Some(before);
                }
                self.time = t;
                self.outputs_stale();
                self.state = StepFailed;
                self.last_step_status = Status::Discard;
                Err(FmiError::new(
                    Status::Discard,
                    format!("step from t = {t} by {h} s discarded, state kept at t = {}: {why}", self.time),
                ))
            }
        }
    }

    fn set_time(&mut self, time: f64) -> FmiResult {
        self.model_exchange(&[EventMode, ContinuousTimeMode], "fmi2SetTime")?;
        if !time.is_finite() {
            return Err(error(format!("time must be finite, got {time}")));
        }
        self.time = time;
        self.outputs_stale();
        Ok(Status::Ok)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult {
        self.model_exchange(&[ContinuousTimeMode], "fmi2SetContinuousStates")?;
        self.states_length(x.len(), "x")?;
        if !all_finite(x) {
            let i = x.iter().position(|v| !v.is_finite()).expect("one is not finite");
            let name = &self.def.info.variables[self.def.info.states[i] as usize].name;
            return Err(error(format!("state {name} must be finite, got {}", x[i])));
        }
        let model = self.model.as_mut().expect("a model exists after initialization");
        model.set_continuous_states(x).map_err(|why| error(format!("state refused: {why}")))?;
        self.outputs_stale();
        Ok(Status::Ok)
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> FmiResult {
        self.model_exchange(ME_AFTER_INSTANTIATION, "fmi2GetContinuousStates")?;
        self.states_length(x.len(), "x")?;
        self.ensure_model()?.continuous_states(x);
        Ok(Status::Ok)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> FmiResult {
        self.model_exchange(&[EventMode, ContinuousTimeMode, Terminated, Error], "fmi2GetDerivatives")?;
        self.states_length(dx.len(), "derivatives")?;
        self.evaluate_derivatives(dx)?;
        Ok(Status::Ok)
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> FmiResult {
        self.model_exchange(ME_AFTER_INSTANTIATION, "fmi2GetEventIndicators")?;
        let ni = self.def.info.event_indicators;
        if z.len() != ni {
            return Err(error(format!("eventIndicators has {} elements, this FMU has {ni}", z.len())));
        }
        self.ensure_model()?;
        let (def, time) = (self.def, self.time);
        let model = self.model.as_ref().expect("ensured above");
        model
            .event_indicators(&def.ports, &self.values, time, z)
            .map_err(|why| error(format!("cannot evaluate the event indicators at t = {time}: {why}")))?;
        if let Some(i) = z.iter().position(|v| !v.is_finite()) {
            return Err(error(format!("event indicator {} is {} at t = {time}", i + 1, z[i])));
        }
        Ok(Status::Ok)
    }

    fn get_nominals_of_continuous_states(&mut self, nominals: &mut [f64]) -> FmiResult {
        self.model_exchange(
            &[Instantiated, EventMode, ContinuousTimeMode, Terminated, Error],
            "fmi2GetNominalsOfContinuousStates",
        )?;
        self.states_length(nominals.len(), "x_nominal")?;
        let info = &self.def.info;
        for (n, &vr) in nominals.iter_mut().zip(&info.states) {
            *n = info.variables[vr as usize].nominal.unwrap_or(1.0);
        }
        Ok(Status::Ok)
    }

    fn enter_event_mode(&mut self) -> FmiResult {
        self.model_exchange(&[EventMode, ContinuousTimeMode], "fmi2EnterEventMode")?;
        self.state = EventMode;
        Ok(Status::Ok)
    }

    fn new_discrete_states(&mut self) -> FmiResult<(Status, EventUpdate)> {
        self.model_exchange(&[EventMode], "fmi2NewDiscreteStates")?;
        let (def, time) = (self.def, self.time);
        let model = self.model.as_mut().expect("a model exists after initialization");
        let update = model
            .event(&def.ports, &self.values, time)
            .map_err(|why| error(format!("event at t = {time}: {why}")))?;
        self.outputs_stale();
        match &update.terminate {
            Some(why) => {
                let message = format!("fmi2NewDiscreteStates: the simulation must end at t = {time}: {why}");
                self.logger.log(Status::Warning, Category::StatusWarning, &message);
                Ok((Status::Warning, update))
            }
            None => Ok((Status::Ok, update)),
        }
    }

    fn enter_continuous_time_mode(&mut self) -> FmiResult {
        self.model_exchange(&[EventMode], "fmi2EnterContinuousTimeMode")?;
        self.state = ContinuousTimeMode;
        Ok(Status::Ok)
    }

    fn completed_integrator_step(&mut self) -> FmiResult<(bool, bool)> {
        self.model_exchange(&[ContinuousTimeMode], "fmi2CompletedIntegratorStep")?;
        // No step events: everything these models need of the solver comes through event
        // indicators and time events.
        Ok((false, false))
    }

    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> FmiResult {
        const FUNCTION: &str = "fmi2GetDirectionalDerivative";
        self.require(
            &[InitializationMode, EventMode, ContinuousTimeMode, StepComplete, StepFailed, Terminated],
            FUNCTION,
        )?;
        let info = &self.def.info;
        if !info.directional_derivatives {
            return Err(error(
                "directional derivatives are not provided (providesDirectionalDerivative = false)",
            ));
        }
        let index = &info.derivative_index;
        let refused = |vr: u32, role: &str| match info.variable(vr) {
            None => {
                error(format!("unknown value reference {vr} (this FMU has 0..{})", info.variables.len() - 1))
            }
            Some(v) => error(format!("{} (value reference {vr}, a {}) is not {role}", v.name, v.type_name())),
        };
        for &vr in known {
            index.column(vr).ok_or_else(|| refused(vr, "a Real input or a continuous state"))?;
        }
        // A master asks for the same unknowns column after column: their rows are kept.
        if self.unknown_rows.0 != unknown {
            let rows: Vec<usize> = unknown
                .iter()
                .map(|&vr| index.row(vr).ok_or_else(|| refused(vr, "a Real output or state derivative")))
                .collect::<FmiResult<_>>()?;
            self.unknown_rows = (unknown.to_vec(), rows);
        }
        if !all_finite(seed) {
            let i = seed.iter().position(|x| !x.is_finite()).expect("one is not finite");
            return Err(error(format!("dvKnown[{i}] must be finite, got {}", seed[i])));
        }
        self.ensure_model()?;
        if M::JACOBIAN {
            self.ensure_jacobian()?;
            // Column-major: the column of known k starts at column(k) · (number of unknowns).
            let height = index.unknowns.len();
            let column = |k: u32| {
                let start = index.column(k).expect("checked above") * height;
                &self.jacobian[start..start + height]
            };
            let rows = &self.unknown_rows.1;
            if let ([k], [s]) = (known, seed) {
                // One known at a time, as a master building the Jacobian asks.
                let column = column(*k);
                for (o, &row) in out.iter_mut().zip(rows) {
                    *o = column[row] * s;
                }
            } else {
                out.fill(0.0);
                for (&k, &s) in known.iter().zip(seed) {
                    let column = column(k);
                    for (o, &row) in out.iter_mut().zip(rows) {
                        *o += column[row] * s;
                    }
                }
            }
        } else {
            self.seeded_derivative(unknown, known, seed, out)?;
        }
        if !all_finite(out) {
            let i = out.iter().position(|x| !x.is_finite()).expect("one is not finite");
            let name = &info.variables[unknown[i] as usize].name;
            return Err(error(format!(
                "derivative of {name} at t = {} is {} for this seed",
                self.time, out[i]
            )));
        }
        Ok(Status::Ok)
    }

    fn cancel_step(&mut self) -> FmiResult {
        // The standard allows fmi2CancelStep only while a step is in progress, i.e. after
        // fmi2DoStep returned fmi2Pending, which a synchronous FMU never does: any call is
        // a call-sequence error, refused without touching the instance.
        Err(error(format!(
            "fmi2CancelStep is allowed only while a step is in progress (after fmi2DoStep \
             returned fmi2Pending); this FMU steps synchronously, so nothing is cancelled \
             and the instance stays in state {:?}",
            self.state
        )))
    }

    fn status(&self, kind: StatusKind) -> FmiResult<StatusValue> {
        self.require_type(FmuType::CoSimulation, "fmi2Get*Status")?;
        self.require(&[StepComplete, StepFailed, Terminated], "fmi2Get*Status")?;
        match kind {
            StatusKind::DoStepStatus => Ok(StatusValue::Status(self.last_step_status)),
            StatusKind::LastSuccessfulTime => Ok(StatusValue::Real(self.time)),
            StatusKind::Terminated => Ok(StatusValue::Boolean(false)),
            StatusKind::PendingStatus => Err(error("no pending status: this FMU never returns fmi2Pending")),
        }
    }

    fn fmu_state_allowed(&self, function: &str) -> FmiResult {
        self.require(ANY_LIVE, function)?;
        Ok(Status::Ok)
    }

    fn serialize_fmu_state(&self, state: &(dyn Any + Send)) -> FmiResult<Vec<u8>> {
        self.require(ANY_LIVE, "fmi2SerializeFMUstate")?;
        let s = Self::own_snapshot(state)?;
        let saved = SavedInstance {
            state: STATE_CODES.iter().position(|c| *c == s.state).expect("every state has a code") as u8,
            time: s.time,
            start_time: s.start_time,
            stop_time: s.stop_time,
            values: s.values.as_slice().to_vec(),
            model: s.model.as_ref().map(|m| m.save_state()),
            outputs_current: s.outputs_current,
            derivatives_current: s.derivatives_current,
            model_exchange: s.fmu_type == FmuType::ModelExchange,
        };
        Ok(serialization::to_bytes(&self.def.info.guid, &saved))
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> FmiResult<Box<dyn Any + Send>> {
        self.require(ANY_LIVE, "fmi2DeSerializeFMUstate")?;
        let info = &self.def.info;
        let refuse = |why: String| error(format!("fmi2DeSerializeFMUstate: {why}"));
        let saved = serialization::from_bytes(&info.guid, info.variables.len(), bytes).map_err(refuse)?;
        let state = *STATE_CODES
            .get(saved.state as usize)
            .ok_or_else(|| refuse(format!("unknown state code {}", saved.state)))?;
        let saved_type = if saved.model_exchange { FmuType::ModelExchange } else { FmuType::CoSimulation };
        if saved_type != self.fmu_type || state.only_in().is_some_and(|t| t != saved_type) {
            return Err(refuse(format!(
                "the state was taken from a {saved_type:?} instance in state {state:?}, this one is {:?}",
                self.fmu_type
            )));
        }
        let mut values = Values::start_values(info);
        values.as_mut_slice().copy_from_slice(&saved.values);
        let model = match &saved.model {
            None => None,
            Some(numbers) => {
                let mut model = build_model(self.def, &values, saved.start_time)
                    .map_err(|why| refuse(format!("the saved parameters are invalid: {why}")))?;
                model.restore_state(numbers).map_err(refuse)?;
                Some(model)
            }
        };
        Ok(Box::new(Snapshot::<M> {
            fmu_type: self.fmu_type,
            state,
            values,
            model,
            time: saved.time,
            start_time: saved.start_time,
            stop_time: saved.stop_time,
            outputs_current: saved.outputs_current,
            derivatives_current: saved.derivatives_current,
        }))
    }

    fn get_fmu_state(&self) -> FmiResult<Box<dyn Any + Send>> {
        self.require(ANY_LIVE, "fmi2GetFMUstate")?;
        Ok(Box::new(self.snapshot()))
    }

    fn set_fmu_state(&mut self, state: &(dyn Any + Send)) -> FmiResult {
        self.require(ANY_LIVE, "fmi2SetFMUstate")?;
        let s = Self::own_snapshot(state)?.clone();
        if s.fmu_type != self.fmu_type {
            return Err(error(format!(
                "the FMU state was taken from a {:?} instance, this one is {:?}",
                s.fmu_type, self.fmu_type
            )));
        }
        self.state = s.state;
        self.values = s.values;
        self.model = s.model;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.outputs_current = s.outputs_current;
        self.derivatives_current = s.derivatives_current;
        self.jacobian_current = false;
        // A saved state was taken between steps: the last step it reports is the one
        // that ended in that state (a discarded one leaves the instance in StepFailed).
        self.last_step_status = if self.state == StepFailed { Status::Discard } else { Status::Ok };
        Ok(Status::Ok)
    }
}

/// Checks every parameter and input against its declared bounds and items, then lets the
/// model read them.
fn build_model<M: Model>(def: &Definition<M>, values: &Values, start_time: f64) -> Result<M, String> {
    let info = &def.info;
    for (v, &x) in info.variables.iter().zip(values.as_slice()) {
        if v.causality == Causality::Output {
            continue;
        }
        if let Some(why) = v.refuses(x) {
            return Err(format!("{}: {why}", v.name));
        }
    }
    M::initialize(&def.ports, values, start_time)
}

/// Whether every value is finite, in one branch-free pass of integer operations (the
/// common case is yes). A value is not finite exactly when its exponent bits are all
/// ones; adding one to the exponent then carries into the sign bit.
#[inline]
fn all_finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    const EXPONENT_ONE: u64 = 1 << 52;
    let carries = values.iter().fold(0, |any, x| any | ((x.to_bits() & EXPONENT) + EXPONENT_ONE));
    carries >> 63 == 0
}

/// Refuses the first non-finite value among the runs of value references, naming its
/// variable.
#[inline]
fn finite(info: &ModelInfo, values: &Values, runs: &Runs) -> Result<(), String> {
    let store = values.as_slice();
    if runs.slices(store).fold(true, |ok, run| ok & all_finite(run)) {
        Ok(())
    } else {
        Err(not_finite(info, store, runs))
    }
}

#[cold]
fn not_finite_derivative(info: &ModelInfo, x_dot: &[f64], time: f64) -> FmiError {
    let i = x_dot.iter().position(|v| !v.is_finite()).expect("one is not finite");
    let vr = info.derivatives[i];
    error(format!(
        "cannot evaluate the derivatives at t = {time}: {} (value reference {vr}) is {}",
        info.variables[vr as usize].name, x_dot[i]
    ))
}

#[cold]
fn not_finite(info: &ModelInfo, store: &[f64], runs: &Runs) -> String {
    let vr = runs.vrs().find(|&vr| !store[vr].is_finite()).expect("one is not finite");
    format!("{} (value reference {vr}) is {}", info.variables[vr].name, store[vr])
}

#[cfg(test)]
mod tests {
    use super::all_finite;

    #[test]
    fn all_finite_tells_every_class_of_value() {
        let finite = [0.0, -0.0, 1.0, -1.5e300, f64::MAX, f64::MIN, f64::MIN_POSITIVE, 4.9e-324, -4.9e-324];
        assert!(all_finite(&finite));
        assert!(all_finite(&[]));
        let not_finite = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            f64::from_bits(0x7ff0_0000_0000_0001), // a signalling NaN
            f64::from_bits(u64::MAX),
        ];
        for bad in not_finite {
            for at in 0..finite.len() {
                let mut values = finite.to_vec();
                values.insert(at, bad);
                assert!(!all_finite(&values), "{bad:e} at {at} of {values:?}");
            }
        }
    }
}
