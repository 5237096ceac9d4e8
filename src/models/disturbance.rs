//! Disturbance: τ_d = A sin(ωt + φ) + c per axis (SPEC §4, eq. 20 defaults), with an
//! optional seeded random part.

use std::sync::OnceLock;

use crate::fmi::variables::{Components, BODY_FORCE};
use crate::fmi::{Model, ModelInfo, StepError, TableBuilder, Values, Vec6Ref};
use crate::sources::disturbance::{Disturbance as Law, RandomPart};

#[derive(Debug)]
pub struct Ports {
    tau_d: Vec6Ref,
    amplitude: Vec6Ref,
    omega: Vec6Ref,
    phase: Vec6Ref,
    offset: Vec6Ref,
    random_enabled: u32,
    random_seed: u32,
    random_std_dev: Vec6Ref,
    random_max_omega: u32,
}

const AXES: Components = BODY_FORCE;

fn definition() -> &'static (ModelInfo, Ports) {
    static DEFINITION: OnceLock<(ModelInfo, Ports)> = OnceLock::new();
    DEFINITION.get_or_init(|| {
        let mut t = TableBuilder::new();
        let tau_d = t.output6("tau_d", &BODY_FORCE, "Disturbance force in the body frame");
        let law = Law::paper();
        let force_units = BODY_FORCE.units.map(Some);
        let amplitude = t.real_parameter6("A", &AXES, force_units, law.amplitude.into(), "Sinusoid amplitude");
        let omega = t.real_parameter6("omega", &AXES, [Some("rad/s"); 6], law.omega.into(), "Sinusoid angular frequency");
        let phase = t.real_parameter6("phase", &AXES, [Some("rad"); 6], law.phase.into(), "Sinusoid phase");
        let offset = t.real_parameter6("offset", &AXES, force_units, law.offset.into(), "Constant part");
        let random_enabled = t.boolean_parameter("random.enabled", false, "Add the seeded random part");
        let random_seed = t.integer_parameter("random.seed", 1, "Seed of the random part (same seed, same disturbance)");
        let random_std_dev = t.real_parameter6("random.std_dev", &AXES, force_units, [1.0; 6], "Standard deviation of the random part");
        let random_max_omega =
            t.real_parameter_min("random.max_omega", Some("rad/s"), 3.0, 0.0, "Highest angular frequency in the random part");
        let info = ModelInfo::new(
            "Disturbance",
            "Disturbance",
            "Sinusoidal disturbance per axis (the paper's eq. 20 by default), optionally with a seeded random part",
            t.finish(),
            (0.0, 200.0, None, 0.1),
        );
        let ports = Ports { tau_d, amplitude, omega, phase, offset, random_enabled, random_seed, random_std_dev, random_max_omega };
        (info, ports)
    })
}

fn ports() -> &'static Ports {
    &definition().1
}

#[derive(Debug, Clone)]
pub struct Disturbance {
    law: Law,
}

impl Model for Disturbance {
    fn info() -> &'static ModelInfo {
        &definition().0
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, String> {
        let p = ports();
        let random = if values.boolean(p.random_enabled) {
            let std_dev = values.vec6(p.random_std_dev);
            if let Some(i) = std_dev.iter().position(|s| *s < 0.0) {
                return Err(format!(
                    "random.std_dev[{}] must be >= 0, got {}",
                    i + 1,
                    std_dev[i]
                ));
            }
            let max_omega = values.real(p.random_max_omega);
            if !(max_omega > 0.0) {
                return Err(format!("random.max_omega must be > 0, got {max_omega}"));
            }
            Some(RandomPart::new(
                values.integer(p.random_seed) as u64,
                std_dev,
                max_omega,
            ))
        } else {
            None
        };
        let law = Law {
            amplitude: values.vec6(p.amplitude),
            omega: values.vec6(p.omega),
            phase: values.vec6(p.phase),
            offset: values.vec6(p.offset),
            random,
        };
        Ok(Self { law })
    }

    fn evaluate(&self, values: &mut Values, time: f64) -> Result<(), String> {
        values.set_vec6(ports().tau_d, &self.law.at(time));
        Ok(())
    }

    fn step(&mut self, _values: &Values, _time: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }
}
