//! Ports both controllers share: measured state and reference in, thrust, sliding
//! variable and Lyapunov function out, nominal vehicle and thrust limits as parameters.

use crate::control::{Measurement, Reference};
use crate::fmi::variables::{
    Components, BODY_FORCE, BODY_VELOCITY, POSE, POSE_ACCELERATION, POSE_RATE,
};
use crate::fmi::{TableBuilder, Values, Vec6Ref};
use crate::models::vehicle_parameters::VehicleParameters;
use crate::physics::Vehicle;

#[derive(Debug)]
pub struct ControllerPorts {
    pub eta: Vec6Ref,
    pub nu: Vec6Ref,
    pub eta_d: Vec6Ref,
    pub eta_d_dot: Vec6Ref,
    pub eta_d_ddot: Vec6Ref,
    pub tau: Vec6Ref,
    pub sliding: Vec6Ref,
    pub lyapunov: u32,
    pub vehicle: VehicleParameters,
    pub tau_max: Vec6Ref,
}

impl ControllerPorts {
    /// Declares the shared ports; `extra_inputs` are further inputs `tau` depends on.
    /// The sliding-variable output is named `sliding_name` with `sliding_components`.
    pub fn declare(
        t: &mut TableBuilder,
        sliding_name: &str,
        sliding_components: &Components,
        sliding_what: &str,
        lyapunov_unit: Option<&'static str>,
        lyapunov_what: &str,
        extra_inputs: impl FnOnce(&mut TableBuilder) -> Vec<u32>,
    ) -> Self {
        let eta = t.input6("eta", &POSE, "Measured position and Euler angles in NED");
        let nu = t.input6("nu", &BODY_VELOCITY, "Measured body-frame velocity");
        let eta_d = t.input6("eta_d", &POSE, "Desired position and Euler angles");
        let eta_d_dot = t.input6("eta_d_dot", &POSE_RATE, "Desired velocity in NED");
        let eta_d_ddot = t.input6(
            "eta_d_ddot",
            &POSE_ACCELERATION,
            "Desired acceleration in NED",
        );
        let extra = extra_inputs(t);
        let tau = t.output6("tau", &BODY_FORCE, "Commanded thrust in the body frame");
        let sliding = t.output6(sliding_name, sliding_components, sliding_what);
        let lyapunov = t.output("V", lyapunov_unit, lyapunov_what);
        let state_and_reference: Vec<u32> = [eta, nu, eta_d, eta_d_dot, eta_d_ddot]
            .iter()
            .flat_map(|p| p.vrs())
            .collect();
        let mut tau_inputs = state_and_reference.clone();
        tau_inputs.extend(extra);
        t.depends_on(tau.vrs(), &tau_inputs);
        let sliding_inputs: Vec<u32> = [eta, nu, eta_d, eta_d_dot]
            .iter()
            .flat_map(|p| p.vrs())
            .collect();
        t.depends_on(sliding.vrs().chain([lyapunov]), &sliding_inputs);
        let vehicle = VehicleParameters::declare(t, &Vehicle::bluerov2_heavy(), "nominal model");
        let tau_max = t.real_parameter6(
            "tau_max",
            &BODY_FORCE,
            BODY_FORCE.units.map(Some),
            [0.0; 6],
            "Thrust limit |tau| <= tau_max (0: no limit)",
        );
        Self {
            eta,
            nu,
            eta_d,
            eta_d_dot,
            eta_d_ddot,
            tau,
            sliding,
            lyapunov,
            vehicle,
            tau_max,
        }
    }

    pub fn measurement(&self, values: &Values) -> Measurement {
        Measurement {
            eta: values.vec6(self.eta),
            nu: values.vec6(self.nu),
        }
    }

    pub fn reference(&self, values: &Values) -> Reference {
        Reference {
            eta_d: values.vec6(self.eta_d),
            eta_d_dot: values.vec6(self.eta_d_dot),
            eta_d_ddot: values.vec6(self.eta_d_ddot),
        }
    }

    pub fn write(&self, values: &mut Values, command: &crate::control::Command) {
        values.set_vec6(self.tau, &command.tau);
        values.set_vec6(self.sliding, &command.sliding);
        values.set_real(self.lyapunov, command.lyapunov);
    }

    /// Thrust limits must be >= 0 (0 switches the axis' limit off).
    pub fn tau_max(&self, values: &Values) -> Result<nalgebra::Vector6<f64>, String> {
        let tau_max = values.vec6(self.tau_max);
        match tau_max.iter().position(|x| *x < 0.0) {
            Some(i) => Err(format!(
                "tau_max[{}] must be >= 0 (0: no limit), got {}",
                i + 1,
                tau_max[i]
            )),
            None => Ok(tau_max),
        }
    }
}

/// Checks that every component of a gain vector is > 0.
pub fn positive(name: &str, gains: &nalgebra::Vector6<f64>) -> Result<(), String> {
    match gains.iter().position(|g| !(*g > 0.0)) {
        Some(i) => Err(format!("{name}[{}] must be > 0, got {}", i + 1, gains[i])),
        None => Ok(()),
    }
}
