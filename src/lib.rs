//! rov-fmu: an ROV plant, MCSMC and LSM trajectory-tracking controllers and their
//! sources as FMI 2.0 and FMI 3.0 FMUs, co-simulation and model exchange.
//!
//! - [`physics`]: the vehicle's equations of motion (docs/model.md E1–E6) and integrators.
//! - [`control`], [`sources`]: the tracking laws (E7, E8) and the experiment's sources.
//! - [`fmi`]: the one module that speaks FMI, and knows nothing of ROVs: C ABI, state
//!   machine, logging, model descriptions. Every `unsafe` line of the crate lives in
//!   `fmi/abi.rs` and its FMI 3.0 half, `fmi/abi/fmi3.rs`.
//! - [`models`]: each FMU's variable table and step logic behind the [`fmi::Model`] trait.

#![deny(unsafe_code)]
// `!(x > 0.0)` is deliberate throughout: it refuses NaN together with out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod actuators;
pub mod control;
pub mod fmi;
pub mod math;
pub mod models;
pub mod physics;
pub mod sources;

/// The models the FMI shell exports: it finds an instance's model here by GUID.
pub fn catalogue() -> &'static [fmi::ModelEntry] {
    models::CATALOGUE
}
