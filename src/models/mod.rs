//! The FMUs of this project, each a [`crate::fmi::Model`] over the physics, the laws and
//! the sources.

pub mod controller_ports;
pub mod disturbance;
pub mod lsm;
pub mod mcsmc;
pub mod rov_plant;
pub mod trajectory;
pub mod vehicle_parameters;

pub use disturbance::Disturbance;
pub use lsm::Lsm;
pub use mcsmc::Mcsmc;
pub use rov_plant::RovPlant;
pub use trajectory::Trajectory;

use crate::fmi::ModelEntry;

/// Every model this library serves; fmi2Instantiate picks one by GUID, fmu-build packs
/// one FMU per entry.
pub fn catalogue() -> Vec<ModelEntry> {
    vec![
        ModelEntry::of::<RovPlant>(),
        ModelEntry::of::<Mcsmc>(),
        ModelEntry::of::<Lsm>(),
        ModelEntry::of::<Trajectory>(),
        ModelEntry::of::<Disturbance>(),
    ]
}
