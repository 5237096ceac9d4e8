use rov_fmu::fmi::{Instance, Logger, Model, Slave};
use rov_fmu::models::RovPlant;
fn main() {
    let n: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let info = RovPlant::info();
    let tau_vrs: Vec<u32> = (1..=6).map(|i| info.by_name(&format!("tau[{i}]")).unwrap()).collect();
    let mut plant = Instance::<RovPlant>::new(Logger::silent());
    plant.setup_experiment(None, 0.0, None).unwrap();
    plant.enter_initialization_mode().unwrap();
    plant.exit_initialization_mode().unwrap();
    plant.set_real(&tau_vrs, &[20.0, -5.0, 8.0, 0.05, -0.05, 0.02]).unwrap();
    for k in 0..n {
        plant.do_step(k as f64 * 0.1, 0.1).unwrap();
    }
    std::hint::black_box(plant.model());
}
