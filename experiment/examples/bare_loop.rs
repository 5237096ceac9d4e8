//! The experiment's MCSMC loop with the laws called directly (no FMUs), for instruction
//! counts beside the master's; both are deterministic under callgrind:
//!
//!     valgrind --tool=callgrind target/release/examples/bare_loop 2
//!     valgrind --tool=callgrind target/release/rov-experiment --fmus target/fmu --stop 2 --log-interval 1
//!
//! (run each for 1 s and 2 s of simulated time and take the difference per step).

use nalgebra::Vector6;
use rov_fmu::control::mcsmc::{mcsmc, McsmcGains};
use rov_fmu::control::Measurement;
use rov_fmu::physics::integrator::{Integrator, Settings};
use rov_fmu::physics::{PlantState, StateParts, Vehicle, VehicleModel};
use rov_fmu::sources::disturbance::Disturbance;
use rov_fmu::sources::trajectory::paper;
fn main() {
    let stop: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .expect("usage: bare_loop STOP_SECONDS");
    let step = 0.00025;
    let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
    let disturbance = Disturbance::paper();
    let mc = McsmcGains::default();
    let mut integrator = Integrator::new(Settings::default());
    let mut x = PlantState::from_parts(
        &Vector6::new(-2.0, 8.0, -2.0, 0.0, 0.0, 0.0),
        &Vector6::zeros(),
    );
    for k in 0..(stop / step).round() as u64 {
        let t = k as f64 * step;
        let r = paper(t);
        let tau_d = disturbance.at(t);
        let m = Measurement {
            eta: x.eta(),
            nu: x.nu(),
        };
        let tau = mcsmc(&model, &mc, &m, &r).unwrap().tau;
        let total = tau + tau_d;
        x = integrator
            .advance(|s: &PlantState| model.state_derivative(s, &total), &x, step)
            .unwrap();
    }
    println!("{}", x[0]);
}
