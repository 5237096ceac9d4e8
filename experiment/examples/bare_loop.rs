//! The experiment's loop with the laws called directly (no FMUs), for instruction counts
//! beside the master's; both run the paper's scenario file and are deterministic under
//! callgrind (MCSMC unless the second argument is `lsm`):
//!
//!     valgrind --tool=callgrind target/release/examples/bare_loop 2 [lsm]
//!     valgrind --tool=callgrind target/release/rov-experiment --fmus target/fmu --stop 2 --log-interval 1 [--controller lsm]
//!
//! (run each for 1 s and 2 s of simulated time and take the difference per step).

#[path = "../benches/common/bare.rs"]
mod bare;

use rov_experiment::{Controller, Scenario};

fn main() {
    let stop: f64 =
        std::env::args().nth(1).and_then(|a| a.parse().ok()).expect("usage: bare_loop STOP_SECONDS");
    let controller = match std::env::args().nth(2).as_deref() {
        None | Some("mcsmc") => Controller::Mcsmc,
        Some("lsm") => Controller::Lsm,
        Some(other) => panic!("usage: bare_loop STOP_SECONDS [mcsmc|lsm], not {other}"),
    };
    let scenario =
        Scenario { stop_time: stop, ..Scenario::paper(controller).expect("the paper's scenario file") };
    let metrics = bare::run(&scenario);
    // The RMS error is taken from 10 s on: no data in a shorter run.
    match metrics.rms_position_error {
        Some(rms) => println!("{rms}"),
        None => println!("no data"),
    }
}
