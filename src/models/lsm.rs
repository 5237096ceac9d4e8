//! Lsm: the conventional sliding mode controller (E7) as a co-simulation model.

use std::sync::OnceLock;

use nalgebra::Vector6;

use crate::control::lsm::{lsm, LsmGains};
use crate::fmi::variables::{Components, BODY_FORCE, POSE_RATE};
use crate::fmi::{Model, ModelInfo, StepError, TableBuilder, Values, Vec6Ref};
use crate::models::controller_ports::{positive, ControllerPorts};
use crate::physics::VehicleModel;

#[derive(Debug)]
pub struct Ports {
    pub common: ControllerPorts,
    pub tau_d_hat: Vec6Ref,
    pub lambda: Vec6Ref,
    pub epsilon: Vec6Ref,
    pub k: Vec6Ref,
    pub delta: u32,
}

const SLIDING: Components = Components {
    names: ["north", "east", "down", "roll", "pitch", "yaw"],
    units: POSE_RATE.units,
};

fn definition() -> &'static (ModelInfo, Ports) {
    static DEFINITION: OnceLock<(ModelInfo, Ports)> = OnceLock::new();
    DEFINITION.get_or_init(|| {
        let mut t = TableBuilder::new();
        let mut tau_d_hat = None;
        let common = ControllerPorts::declare(
            &mut t,
            "S",
            &SLIDING,
            "Sliding surface S = d(eta_err)/dt + Lambda eta_err",
            None,
            "Lyapunov function V = 1/2 S'S (mixed units)",
            |t| {
                let port = t.input6(
                    "tau_d_hat",
                    &BODY_FORCE,
                    "Disturbance estimate fed forward (0: disturbance unknown)",
                );
                tau_d_hat = Some(port);
                port.vrs().collect()
            },
        );
        let defaults = LsmGains::default();
        let rate = Some("1/s");
        let lambda = t.real_parameter6(
            "Lambda",
            &SLIDING,
            [rate; 6],
            defaults.lambda.into(),
            "Sliding-surface gain Lambda",
        );
        let epsilon = t.real_parameter6(
            "epsilon",
            &SLIDING,
            [
                Some("m/s2"),
                Some("m/s2"),
                Some("m/s2"),
                Some("rad/s2"),
                Some("rad/s2"),
                Some("rad/s2"),
            ],
            defaults.epsilon.into(),
            "Constant reaching rate epsilon",
        );
        let k = t.real_parameter6(
            "k",
            &SLIDING,
            [rate; 6],
            defaults.k.into(),
            "Exponential reaching rate k",
        );
        let delta = t.real_parameter_min(
            "Delta",
            None,
            defaults.delta,
            0.0,
            "Boundary-layer width Delta of sat(S/Delta)",
        );
        let info = ModelInfo::new(
            "Lsm",
            "Lsm",
            "Conventional sliding mode trajectory-tracking controller with saturation (SPEC E7)",
            t.finish(),
            (0.0, 20.0, None, 0.0005),
        );
        let tau_d_hat = tau_d_hat.expect("declared above");
        (
            info,
            Ports {
                common,
                tau_d_hat,
                lambda,
                epsilon,
                k,
                delta,
            },
        )
    })
}

fn ports() -> &'static Ports {
    &definition().1
}

#[derive(Debug, Clone)]
pub struct Lsm {
    model: VehicleModel,
    gains: LsmGains,
}

impl Model for Lsm {
    fn info() -> &'static ModelInfo {
        &definition().0
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, String> {
        let p = ports();
        let model = VehicleModel::new(&p.common.vehicle.read(values)).map_err(|e| e.0)?;
        let (lambda, epsilon, k): (Vector6<f64>, Vector6<f64>, Vector6<f64>) = (
            values.vec6(p.lambda),
            values.vec6(p.epsilon),
            values.vec6(p.k),
        );
        positive("Lambda", &lambda)?;
        positive("epsilon", &epsilon)?;
        positive("k", &k)?;
        let delta = values.real(p.delta);
        if !(delta > 0.0) {
            return Err(format!("Delta must be > 0, got {delta}"));
        }
        let gains = LsmGains {
            lambda,
            epsilon,
            k,
            delta,
            tau_max: p.common.tau_max(values)?,
        };
        Ok(Self { model, gains })
    }

    fn evaluate(&self, values: &mut Values, _time: f64) -> Result<(), String> {
        let p = ports();
        let c = &p.common;
        let command = lsm(
            &self.model,
            &self.gains,
            &c.measurement(values),
            &c.reference(values),
            &values.vec6(p.tau_d_hat),
        )
        .map_err(|e| e.to_string())?;
        c.write(values, &command);
        Ok(())
    }

    fn step(&mut self, _values: &Values, _time: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }
}
