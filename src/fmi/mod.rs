//! A small FMI 2.0 and 3.0 co-simulation and model-exchange exporter: the C ABI shell
//! ([`abi`] and its FMI 3.0 half, the only files of the crate with `unsafe` code), the
//! FMI 3.0 layouts of value references ([`layout`]), the generic co-simulation layer ([`instance`]: state
//! machine, argument checks, bounds, finiteness and work limits), the model interface
//! ([`model`]), variable tables and the model description generated from them. It knows
//! nothing of the models it serves: the crate root hands it their catalogue.

#[allow(unsafe_code)]
pub mod abi;
pub mod instance;
pub mod jacobian;
pub mod layout;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod model_description3;
pub mod serialization;
pub mod variables;

pub use instance::{FmuType, Instance, Slave};
pub use jacobian::{DerivativeIndex, Jacobian};
pub use logger::Logger;
pub use model::{definition, Definition, EventUpdate, Model, Values};
pub use model_description::model_description_xml;
pub use model_description3::{instantiation_token, model_description3_xml};
pub use variables::{
    BlockRef, BooleanRef, Bounds, Components, DefaultExperiment, EnumRef, Enumeration, IntegerRef, ModelInfo,
    Port, RealRef, TableBuilder, Vec3Ref, Vec6Ref, ANY, NON_NEGATIVE, POSITIVE,
};

/// fmi2Status, with the standard's numeric values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// A call that did not succeed: the status it returns and why, for the log.
/// This is the one error type of the FMI layer; the ABI shell turns it into a status
/// and a log line in one place.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    pub status: Status,
    pub message: String,
}

impl FmiError {
    pub fn new(status: Status, message: impl Into<String>) -> Self {
        Self { status, message: message.into() }
    }
}

pub type FmiResult<T = Status> = Result<T, FmiError>;

/// How the shell creates an instance of one model.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub info: fn() -> &'static ModelInfo,
    pub create: fn(Logger, FmuType) -> Box<dyn Slave>,
}

impl ModelEntry {
    pub const fn of<M: Model>() -> Self {
        Self { info: M::info, create: create::<M> }
    }
}

fn create<M: Model>(logger: Logger, fmu_type: FmuType) -> Box<dyn Slave> {
    Box::new(Instance::<M>::of_type(logger, fmu_type))
}
