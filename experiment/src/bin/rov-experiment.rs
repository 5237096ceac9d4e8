//! Runs one scenario of the paper's experiment through the packaged FMUs and writes its
//! CSV; prints the metrics as one JSON object.
//!
//!     rov-experiment --fmus DIR --controller mcsmc|lsm --step H --stop T
//!                    [--vehicle FILE.ssv] [--lsm-knows-disturbance] [--csv FILE]
//!                    [--log-interval S]

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use rov_experiment::{read_parameter_set, Controller, Row, Scenario, System};

fn run() -> Result<(), String> {
    let mut fmus = PathBuf::from("fmus");
    let mut controller = Controller::Mcsmc;
    let mut step = 0.00025;
    let mut stop = 200.0;
    let mut vehicle = None;
    let mut knows_disturbance = false;
    let mut csv = None;
    let mut log_interval = 0.1;
    let mut args = std::env::args().skip(1);
    let number = |v: Option<String>, what: &str| -> Result<f64, String> {
        v.ok_or(format!("{what} needs a value"))?
            .parse::<f64>()
            .map_err(|e| format!("{what}: {e}"))
    };
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--fmus" => fmus = PathBuf::from(args.next().ok_or("--fmus needs a folder")?),
            "--controller" => {
                controller = match args.next().as_deref() {
                    Some("mcsmc") => Controller::Mcsmc,
                    Some("lsm") => Controller::Lsm,
                    other => return Err(format!("--controller mcsmc|lsm, got {other:?}")),
                }
            }
            "--step" => step = number(args.next(), "--step")?,
            "--stop" => stop = number(args.next(), "--stop")?,
            "--log-interval" => log_interval = number(args.next(), "--log-interval")?,
            "--vehicle" => {
                vehicle = Some(PathBuf::from(args.next().ok_or("--vehicle needs a file")?))
            }
            "--lsm-knows-disturbance" => knows_disturbance = true,
            "--csv" => csv = Some(PathBuf::from(args.next().ok_or("--csv needs a file")?)),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if !(step > 0.0 && stop > 0.0 && log_interval >= step) {
        return Err("need step > 0, stop > 0 and log-interval >= step".into());
    }
    let mut scenario = Scenario::paper(controller, step, stop);
    scenario.lsm_knows_disturbance = knows_disturbance;
    scenario.log_every = ((log_interval / step).round() as usize).max(1);
    if let Some(path) = &vehicle {
        scenario = scenario.with_vehicle(&read_parameter_set(path)?);
    }
    let mut system = System::load(&fmus, &scenario)?;
    let result = system.run(&scenario)?;
    if let Some(path) = csv {
        let mut out = std::io::BufWriter::new(
            std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?,
        );
        writeln!(out, "{}", Row::HEADER).map_err(|e| e.to_string())?;
        for row in &result.rows {
            writeln!(out, "{}", row.csv()).map_err(|e| e.to_string())?;
        }
    }
    let diverged = match &result.diverged {
        Some((t, why)) => format!(
            "{{\"time\": {t:?}, \"reason\": \"{}\"}}",
            why.replace('"', "'")
        ),
        None => "null".into(),
    };
    println!(
        "{{\"controller\": \"{}\", \"step\": {step:?}, \"stop\": {stop:?}, \"steps\": {}, \"fmu_calls\": {}, \"wall_seconds\": {:?}, \"diverged\": {diverged}, \"metrics\": {}}}",
        controller.fmu_name(),
        result.steps,
        result.fmu_calls,
        result.wall_seconds,
        result.metrics.json()
    );
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rov-experiment: {e}");
            ExitCode::FAILURE
        }
    }
}
