//! The small interface every FMU's model implements, and the variable store it reads
//! its inputs and parameters from and writes its outputs to.

use nalgebra::Vector6;

use super::variables::{ModelInfo, Vec6Ref};

/// Current values of all variables of an instance, indexed by value reference.
/// Integer, Boolean and Enumeration values are held exactly as f64.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    data: Vec<f64>,
}

impl Values {
    /// The start values of the table; calculated outputs start at 0 until evaluated.
    pub fn start_values(info: &ModelInfo) -> Self {
        Self {
            data: info
                .variables
                .iter()
                .map(|v| v.start.unwrap_or(0.0))
                .collect(),
        }
    }

    pub fn real(&self, vr: u32) -> f64 {
        self.data[vr as usize]
    }

    pub fn integer(&self, vr: u32) -> i32 {
        self.data[vr as usize] as i32
    }

    pub fn boolean(&self, vr: u32) -> bool {
        self.data[vr as usize] != 0.0
    }

    pub fn vec6(&self, port: Vec6Ref) -> Vector6<f64> {
        let i = port.0 as usize;
        Vector6::from_column_slice(&self.data[i..i + 6])
    }

    pub fn set_real(&mut self, vr: u32, value: f64) {
        self.data[vr as usize] = value;
    }

    pub fn set_vec6(&mut self, port: Vec6Ref, value: &Vector6<f64>) {
        let i = port.0 as usize;
        self.data[i..i + 6].copy_from_slice(value.as_slice());
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.data
    }
}

/// Why a model could not complete a step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step cannot be taken from this state (fmi2Discard); the state is unchanged.
    Discard(String),
    /// Something is wrong with the inputs or parameters (fmi2Error); state unchanged.
    Error(String),
}

/// One FMU's behaviour. Implementations are plain Rust: they read parameters and inputs
/// from [`Values`], keep their own continuous state, and write their outputs back.
/// `step` must leave `self` unchanged when it fails.
pub trait Model: Sized + Send + Clone + 'static {
    /// The FMU's static description (its variable table).
    fn info() -> &'static ModelInfo;

    /// Reads the parameters and the initial state at the start time; refuses a malformed
    /// parameter set with the reason.
    fn initialize(values: &Values, start_time: f64) -> Result<Self, String>;

    /// Writes every output at `time` from the state and the current inputs; on failure
    /// it writes nothing.
    fn evaluate(&self, values: &mut Values, time: f64) -> Result<(), String>;

    /// Writes the outputs declared on demand ([`ModelInfo::on_demand`]), which
    /// `evaluate` skips because they cost work that most reads do not need.
    fn evaluate_on_demand(&self, _values: &mut Values, _time: f64) -> Result<(), String> {
        Ok(())
    }

    /// The state that `initialize` does not rebuild from the parameters, as numbers, for
    /// serialized FMU states. Memoryless models have none.
    fn save_state(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Puts back what `save_state` returned, into a model just made by `initialize`.
    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        if saved.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "this model keeps no state, the saved state has {} numbers",
                saved.len()
            ))
        }
    }

    /// Advances the state from `time` to `time + h` with the inputs held.
    fn step(&mut self, values: &Values, time: f64, h: f64) -> Result<(), StepError>;
}
