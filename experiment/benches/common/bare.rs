//! The experiment's loop with the laws called directly in Rust: the same Gauss–Seidel
//! coupling, the same sources, the same divergence check and metrics as
//! [`rov_experiment::System::run`], and no FMI. The benchmark and the instruction-count
//! example both run this, so that the difference between them is the FMI layer alone.

use nalgebra::Vector6;
use rov_experiment::metrics::{Metrics, MetricsAccumulator};
use rov_experiment::Controller;
use rov_fmu::control::lsm::{lsm, LsmGains};
use rov_fmu::control::mcsmc::{mcsmc, McsmcGains};
use rov_fmu::control::Measurement;
use rov_fmu::physics::integrator::{Integrator, Settings};
use rov_fmu::physics::{PlantState, StateParts, Vehicle, VehicleModel};
use rov_fmu::sources::disturbance::Disturbance;
use rov_fmu::sources::trajectory::paper;

pub fn run(controller: Controller, step: f64, stop: f64) -> Metrics {
    let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
    let disturbance = Disturbance::paper();
    let (mc, ls) = (McsmcGains::default(), LsmGains::default());
    let mut integrator = Integrator::new(Settings::default());
    let mut x = PlantState::from_parts(
        &Vector6::new(-2.0, 8.0, -2.0, 0.0, 0.0, 0.0),
        &Vector6::zeros(),
    );
    let mut metrics = MetricsAccumulator::new(step);
    let steps = (stop / step).round() as u64;
    for k in 0..=steps {
        let t = k as f64 * step;
        let r = paper(t);
        let tau_d = disturbance.at(t);
        let state: [f64; 12] = x.as_slice().try_into().unwrap();
        assert!(
            state.iter().all(|v| v.is_finite() && v.abs() <= 1e6),
            "diverged at {t}"
        );
        let m = Measurement {
            eta: x.eta(),
            nu: x.nu(),
        };
        let tau = match controller {
            Controller::Mcsmc => mcsmc(&model, &mc, &m, &r).unwrap().tau,
            Controller::Lsm => lsm(&model, &ls, &m, &r, &Vector6::zeros()).unwrap().tau,
        };
        let mut reference = [0.0; 18];
        reference[..6].copy_from_slice(r.eta_d.as_slice());
        reference[6..12].copy_from_slice(r.eta_d_dot.as_slice());
        reference[12..].copy_from_slice(r.eta_d_ddot.as_slice());
        metrics.add(t, &state, &reference, &tau.as_slice().try_into().unwrap());
        if k == steps {
            break;
        }
        let total = tau + tau_d;
        x = integrator
            .advance(|s: &PlantState| model.state_derivative(s, &total), &x, step)
            .unwrap();
    }
    metrics.finish()
}
