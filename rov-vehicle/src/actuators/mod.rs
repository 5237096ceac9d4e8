//! The thrusters between a controller's requested wrench and the vehicle (docs/actuators.md):
//! their geometry and allocation (E11), their limits (E12) and their dynamics. Nothing here
//! knows about FMI.

pub mod allocation;
pub mod lag;

pub use allocation::{Allocation, AllocationMatrix, Allocator, Limits, Thruster, Thrusts, THRUSTERS};
pub use lag::{Dynamics, Lag};
