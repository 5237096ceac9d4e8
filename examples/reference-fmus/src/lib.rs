//! reference-fmus: three models after the Modelica Reference-FMUs, written in plain Rust and
//! exported with fmu-shell, which knows nothing of them; the proof that the exporter serves
//! any model, not only the ROV's.
//!
//! - [`BouncingBall`]: a ball dropped from 1 m; a state event where it hits the ground,
//!   where its velocity jumps (model exchange), and a co-simulation step that finds the
//!   bounces itself, in closed form.
//! - [`VanDerPol`]: the Van der Pol oscillator, with exact directional derivatives.
//! - [`Feedthrough`]: every variable type the exporter supports, outputs equal to inputs.
//!
//! The same names, start values and parameters as the C models; the value references are
//! the exporter's (the positions in the variable table, without a `time` variable in FMI
//! 2.0). `cargo run --release -p reference-fmus --bin pack-reference-fmus -- --out DIR`
//! packs them into FMUs (FMI 2.0 and 3.0, co-simulation and model exchange).

#![deny(unsafe_code)]
// `!(x > 0.0)` is deliberate: it refuses NaN together with out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bouncing_ball;
pub mod feedthrough;
pub mod van_der_pol;

pub use bouncing_ball::BouncingBall;
pub use feedthrough::Feedthrough;
pub use van_der_pol::VanDerPol;

fmu_shell::export_fmus!(BouncingBall, VanDerPol, Feedthrough);
