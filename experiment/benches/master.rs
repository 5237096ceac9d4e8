//! Cost of the experiment through the Rust master (five FMUs via the `fmi` crate) per
//! communication step and per FMU call, beside the same laws called directly in Rust
//! with the same coupling, measured side by side in one run.
//!
//!     cargo bench -p rov-experiment --bench master

use std::path::PathBuf;
use std::time::Instant;

use nalgebra::Vector6;
use rov_experiment::{Controller, Scenario, System};
use rov_fmu::control::lsm::{lsm, LsmGains};
use rov_fmu::control::mcsmc::{mcsmc, McsmcGains};
use rov_fmu::control::Measurement;
use rov_fmu::physics::integrator::{Integrator, Settings};
use rov_fmu::physics::{PlantState, StateParts, Vehicle, VehicleModel};
use rov_fmu::sources::disturbance::Disturbance;
use rov_fmu::sources::trajectory::paper;

const STEP: f64 = 0.00025;
const STOP: f64 = 200.0;
const SAMPLES: usize = 9;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The same Gauss–Seidel loop with the laws called directly: no FMI, no copies.
fn bare(controller: Controller) -> f64 {
    let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
    let disturbance = Disturbance::paper();
    let (mc, ls) = (McsmcGains::default(), LsmGains::default());
    let mut integrator = Integrator::new(Settings::default());
    let mut x = PlantState::from_parts(
        &Vector6::new(-2.0, 8.0, -2.0, 0.0, 0.0, 0.0),
        &Vector6::zeros(),
    );
    let steps = (STOP / STEP).round() as u64;
    for k in 0..steps {
        let t = k as f64 * STEP;
        let r = paper(t);
        let tau_d = disturbance.at(t);
        let m = Measurement {
            eta: x.eta(),
            nu: x.nu(),
        };
        let tau = match controller {
            Controller::Mcsmc => mcsmc(&model, &mc, &m, &r).unwrap().tau,
            Controller::Lsm => lsm(&model, &ls, &m, &r, &Vector6::zeros()).unwrap().tau,
        };
        let total = tau + tau_d;
        x = integrator
            .advance(|s: &PlantState| model.state_derivative(s, &total), &x, STEP)
            .unwrap();
    }
    x[0]
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let status = std::process::Command::new(env!("CARGO"))
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            "fmu-build",
            "--",
            "--out",
            "target/fmu",
        ])
        .current_dir(&root)
        .status()
        .expect("run fmu-build");
    assert!(status.success());
    let fmus = root.join("target/fmu");
    let steps = (STOP / STEP).round();
    println!();
    println!("| controller | 200 s through FMUs (s) | bare laws (s) | per step FMU / bare (us) | per FMU call (ns) | FMI layer adds |");
    println!("|---|---|---|---|---|---|");
    for controller in [Controller::Mcsmc, Controller::Lsm] {
        let mut through = Vec::new();
        let mut direct = Vec::new();
        let mut calls = 0;
        for _ in 0..SAMPLES {
            let scenario = Scenario {
                log_every: usize::MAX,
                ..Scenario::paper(controller, STEP, STOP)
            };
            let mut system = System::load(&fmus, &scenario).unwrap();
            let result = system.run(&scenario).unwrap();
            assert!(result.diverged.is_none());
            through.push(result.wall_seconds);
            calls = result.fmu_calls;
            let started = Instant::now();
            std::hint::black_box(bare(controller));
            direct.push(started.elapsed().as_secs_f64());
        }
        let (fmu, bare) = (median(through), median(direct));
        println!(
            "| {:?} | {fmu:.3} | {bare:.3} | {:.2} / {:.2} | {:.0} | {:+.0} % |",
            controller,
            fmu / steps * 1e6,
            bare / steps * 1e6,
            fmu / calls as f64 * 1e9,
            (fmu / bare - 1.0) * 100.0
        );
    }
    println!();
    println!("medians of {SAMPLES} runs each, h = {STEP} s, {steps} steps; target: FMI layer adds < 50 %");
}
