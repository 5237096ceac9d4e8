//! Lsm: the conventional sliding mode controller (docs/model.md E7) as an FMU.
//! Its outputs are the law evaluated at the current inputs; with integral action (E14) it
//! also keeps the integral of the tracking error, which a step advances.

use nalgebra::Vector6;

use crate::control::lsm::{lsm, lsm_directional, LsmGains};
use crate::control::Command;
use crate::fmi::{
    Components, DefaultExperiment, Model, Port, RealRef, TableBuilder, Values, Vec6Ref, POSITIVE,
};
use crate::models::components::{units, BODY_FORCE, POSE_ACCELERATION, POSE_RATE, RATE};
use crate::models::controller_ports::{
    integral_state, ControllerPorts, IntegralPorts, Sliding, CONTROLLER_EXPERIMENT,
};
use crate::physics::VehicleModel;

/// LSM's surface lives in NED coordinates: one component per axis of η.
const SURFACE: Components =
    Components { names: ["north", "east", "down", "roll", "pitch", "yaw"], units: POSE_RATE.units };

#[derive(Debug)]
pub struct Ports {
    pub common: ControllerPorts,
    pub tau_d_hat: Vec6Ref,
    pub lambda: Vec6Ref,
    pub epsilon: Vec6Ref,
    pub k: Vec6Ref,
    pub delta: RealRef,
    pub integral: IntegralPorts,
}

#[derive(Debug, Clone)]
pub struct Lsm {
    model: VehicleModel,
    gains: LsmGains,
    /// E14's integral of the tracking error (stays 0 without integral action).
    z: Vector6<f64>,
}

impl Model for Lsm {
    const NAME: &'static str = "Lsm";
    const DESCRIPTION: &'static str =
        "Conventional sliding mode trajectory-tracking controller with saturation (docs/model.md E7)";
    const DEFAULT_EXPERIMENT: DefaultExperiment = CONTROLLER_EXPERIMENT;
    const DIRECTIONAL_DERIVATIVES: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let d = LsmGains::default();
        let common = ControllerPorts::declare(
            t,
            Sliding {
                name: "S",
                components: &SURFACE,
                what: "Sliding surface S = d(eta_err)/dt + Lambda eta_err",
                lyapunov_unit: None,
                lyapunov_what: "Lyapunov function V = 1/2 S'S (mixed units)",
            },
        );
        let tau_d_hat =
            t.input6("tau_d_hat", &BODY_FORCE, "Disturbance estimate fed forward (0: disturbance unknown)");
        // Struct fields are evaluated in the order written: that is the value-reference order.
        let p = Ports {
            lambda: t.real6("Lambda", &SURFACE, RATE, d.lambda, POSITIVE, "Sliding-surface gain Lambda"),
            epsilon: t.real6(
                "epsilon",
                &SURFACE,
                units(&POSE_ACCELERATION),
                d.epsilon,
                POSITIVE,
                "Constant reaching rate epsilon",
            ),
            k: t.real6("k", &SURFACE, RATE, d.k, POSITIVE, "Exponential reaching rate k"),
            delta: t.real("Delta", None, d.delta, POSITIVE, "Boundary-layer width Delta of sat(S/Delta)"),
            integral: IntegralPorts::declare(t, &common, &[&tau_d_hat as &dyn Port]),
            common,
            tau_d_hat,
        };
        t.depends_on(&p.common.tau, [&p.tau_d_hat as &dyn Port]);
        p
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self {
            model: VehicleModel::new(&p.common.vehicle.read(values)).map_err(|e| e.0)?,
            gains: LsmGains {
                lambda: values.vec6(p.lambda),
                epsilon: values.vec6(p.epsilon),
                k: values.vec6(p.k),
                delta: values.real(p.delta),
                tau_max: values.vec6(p.common.tau_max),
                integral: p.integral.read(values),
            },
            z: Vector6::zeros(),
        })
    }

    fn has_state(&self) -> bool {
        self.gains.integral.is_some()
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        let command = self.command(p, values)?;
        p.common.write(values, &command);
        p.integral.write(values, &self.z);
        Ok(())
    }

    /// E14: z advances with the error and the command at the step's start.
    fn step(&mut self, p: &Ports, values: &Values, _time: f64, h: f64) -> Result<(), String> {
        if let Some(action) = &self.gains.integral {
            let tau = || Ok(self.command(p, values)?.tau);
            self.z = p.integral.advance(action, &p.common, values, &self.z, (tau, &self.gains.tau_max), h)?;
        }
        Ok(())
    }

    fn derivatives(&self, p: &Ports, values: &Values, _time: f64, x_dot: &mut [f64]) -> Result<(), String> {
        x_dot.copy_from_slice(self.integral_rate(p, values)?.0.as_slice());
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.z.as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.restore_state(x)
    }

    fn save_state(&self) -> Vec<f64> {
        self.z.as_slice().to_vec()
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(self.z.as_slice());
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        self.z = integral_state(saved)?;
        Ok(())
    }

    /// ∂(τ, S, V, ż)/∂(inputs, z)·seed, exact (docs/model.md E7 and E14, forward-mode dual
    /// numbers).
    fn directional_derivative(
        &self,
        p: &Ports,
        values: &Values,
        seed: &Values,
        _time: f64,
        derivative: &mut Values,
    ) -> Result<(), String> {
        let c = &p.common;
        let (x, r, tau_d_hat) = (c.measurement(values), c.reference(values), values.vec6(p.tau_d_hat));
        let (dx, dr, d_tau_d_hat) = (c.measurement(seed), c.reference(seed), seed.vec6(p.tau_d_hat));
        let dz = seed.vec6(p.integral.z);
        let (_, d_command) = lsm_directional(
            &self.model,
            &self.gains,
            (&x, &r, &self.z, &tau_d_hat),
            (&dx, &dr, &dz, &d_tau_d_hat),
        )
        .map_err(|e| e.to_string())?;
        c.write(derivative, &d_command);
        let integrating = self.integral_rate(p, values)?.1;
        derivative.set_vec6(p.integral.z_dot, &p.integral.rate_derivative(c, seed, integrating));
        Ok(())
    }
}

impl Lsm {
    /// E7 (with E14's terms when integral action is on) at the current inputs.
    fn command(&self, p: &Ports, values: &Values) -> Result<Command, String> {
        let c = &p.common;
        let (measured, reference) = (c.measurement(values), c.reference(values));
        lsm(&self.model, &self.gains, &measured, &reference, &self.z, &values.vec6(p.tau_d_hat))
            .map_err(|e| e.to_string())
    }

    /// ż of E14 and the axes that integrate (none without integral action).
    fn integral_rate(&self, p: &Ports, values: &Values) -> Result<(Vector6<f64>, [bool; 6]), String> {
        match &self.gains.integral {
            Some(action) => {
                let tau = || Ok(self.command(p, values)?.tau);
                p.integral.rate(action, &p.common, values, &self.z, (tau, &self.gains.tau_max))
            }
            None => Ok((Vector6::zeros(), [false; 6])),
        }
    }
}
