//! The vehicle's equations of motion (docs/model.md §2, E1–E6) and their integration.
//! Plain Rust on nalgebra; nothing here knows about FMI. The equations are generic over
//! the scalar ([`scalar::Real`]) so that the same text gives exact directional derivatives.

pub mod algebra;
pub mod integrator;
pub mod kinematics;
pub mod kinetics;
pub mod scalar;
pub mod vehicle;

pub use crate::math::wrap_to_pi;
pub use kinematics::{Jacobian, PitchSingularity};
pub use scalar::{Dual64, Real};
pub use vehicle::{PlantJacobian, PlantState, StateParts, Vehicle, VehicleModel};
