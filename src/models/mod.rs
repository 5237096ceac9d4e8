//! The FMUs of this project, each a [`crate::fmi::Model`] over the physics.

pub mod rov_plant;
pub mod vehicle_parameters;

pub use rov_plant::RovPlant;

use crate::fmi::ModelEntry;

/// Every model this library serves; fmi2Instantiate picks one by GUID, fmu-build packs
/// one FMU per entry.
pub fn catalogue() -> Vec<ModelEntry> {
    vec![ModelEntry::of::<RovPlant>()]
}
