//! The experiment's sources (docs/model.md §5): the reference trajectory and the disturbance,
//! as analytic functions of time. Nothing here knows about FMI.

pub mod current;
pub mod disturbance;
pub mod trajectory;
