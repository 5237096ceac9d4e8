//! Cost of the experiment through the Rust master (five FMUs via the `fmi` crate) per
//! communication step and per FMU call, beside the same laws called directly in Rust
//! with the same coupling, measured side by side in one run.
//!
//!     cargo bench -p rov-experiment --bench master

use std::path::PathBuf;
use std::time::Instant;

use rov_experiment::{Controller, Scenario, System};

#[path = "common/bare.rs"]
mod bare;

const STEP: f64 = 0.00025;
const STOP: f64 = 200.0;
const SAMPLES: usize = 11;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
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
    println!("| controller | 200 s through FMUs (s) | bare laws (s) | per step FMU / bare (us) | per FMU call (ns) | FMI layer adds (ratio of medians) | FMI layer adds (median of paired ratios) |");
    println!("|---|---|---|---|---|---|---|");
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
            std::hint::black_box(bare::run(controller, STEP, STOP));
            direct.push(started.elapsed().as_secs_f64());
        }
        // Each FMU run is paired with the bare run right after it, so a slow phase of a
        // shared machine hits both; the median of the pair ratios is the robust figure.
        let ratios: Vec<f64> = through.iter().zip(&direct).map(|(f, b)| f / b).collect();
        let (fmu, bare, ratio) = (median(through), median(direct), median(ratios));
        println!(
            "| {:?} | {fmu:.3} | {bare:.3} | {:.2} / {:.2} | {:.0} | {:+.0} % | {:+.0} % |",
            controller,
            fmu / steps * 1e6,
            bare / steps * 1e6,
            fmu / calls as f64 * 1e9,
            (fmu / bare - 1.0) * 100.0,
            (ratio - 1.0) * 100.0
        );
    }
    println!();
    println!("medians of {SAMPLES} runs each, h = {STEP} s, {steps} steps; target: FMI layer adds < 50 %");
}
