//! The experiment's MCSMC loop with the laws called directly (no FMUs), for instruction
//! counts beside the master's; both are deterministic under callgrind:
//!
//!     valgrind --tool=callgrind target/release/examples/bare_loop 2
//!     valgrind --tool=callgrind target/release/rov-experiment --fmus target/fmu --stop 2 --log-interval 1
//!
//! (run each for 1 s and 2 s of simulated time and take the difference per step).

#[path = "../benches/common/bare.rs"]
mod bare;

fn main() {
    let stop: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .expect("usage: bare_loop STOP_SECONDS");
    let metrics = bare::run(rov_experiment::Controller::Mcsmc, 0.00025, stop);
    println!("{}", metrics.rms_position_error);
}
