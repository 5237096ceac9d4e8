//! Runs RovPlant in-process (no FMU, no C ABI) under constant thrust and prints CSV:
//! the reference the FMU tests compare fmpy's results with.
//!
//!     cargo run --release --example plant_trajectory -- STOP STEP TAU1 .. TAU6

use rov_fmu::fmi::{Instance, Logger, Model, Slave};
use rov_fmu::models::RovPlant;

fn main() -> Result<(), String> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse::<f64>().map_err(|e| format!("{a}: {e}")))
        .collect::<Result<_, _>>()?;
    let [stop, step, tau @ ..] = args.as_slice() else {
        return Err("usage: plant_trajectory STOP STEP TAU1 .. TAU6".into());
    };
    if tau.len() != 6 {
        return Err("give six thrust components".into());
    }
    let info = RovPlant::info();
    let vr = |name: &str| info.by_name(name).ok_or(format!("no variable {name}"));
    let tau_vrs: Vec<u32> = (1..=6).map(|i| vr(&format!("tau[{i}]"))).collect::<Result<_, _>>()?;
    let out_names: Vec<String> =
        ["eta", "nu"].iter().flat_map(|p| (1..=6).map(move |i| format!("{p}[{i}]"))).collect();
    let out_vrs: Vec<u32> = out_names.iter().map(|n| vr(n)).collect::<Result<_, _>>()?;
    let mut plant = Instance::<RovPlant>::new(Logger::silent());
    let check = |r: Result<_, rov_fmu::fmi::FmiError>| r.map(|_| ()).map_err(|e| e.into_parts().1);
    check(plant.setup_experiment(None, 0.0, None))?;
    check(plant.enter_initialization_mode())?;
    check(plant.exit_initialization_mode())?;
    check(plant.set_real(&tau_vrs, tau))?;
    println!("time,{}", out_names.join(","));
    let steps = (stop / step).round() as u64;
    let mut values = vec![0.0; out_vrs.len()];
    for k in 0..=steps {
        let t = k as f64 * step;
        check(plant.get_real(&out_vrs, &mut values))?;
        let row: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
        println!("{t:?},{}", row.join(","));
        if k < steps {
            check(plant.do_step(t, *step))?;
        }
    }
    Ok(())
}
