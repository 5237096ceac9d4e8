//! Mcsmc: the model-compensated sliding mode controller (E8) as a co-simulation model.
//! Memoryless: its outputs are the law evaluated at the current inputs.

use std::sync::OnceLock;

use nalgebra::Vector6;

use crate::control::mcsmc::{mcsmc, Formulation, McsmcGains};
use crate::fmi::variables::{EnumerationType, BODY_VELOCITY};
use crate::fmi::{Model, ModelInfo, StepError, TableBuilder, Values, Vec6Ref};
use crate::models::controller_ports::{positive, ControllerPorts};
use crate::models::vehicle_parameters::LINEAR_DAMPING_UNITS;
use crate::physics::VehicleModel;

pub static FORMULATION: EnumerationType = EnumerationType {
    name: "McsmcFormulation",
    items: &[
        (
            "frame_consistent",
            1,
            "nu_r = J^-1(eta) (eta_d_dot - sigma eta_err) (Slotine-Li)",
        ),
        (
            "paper_literal",
            2,
            "the paper's eq. 14: nu_r = nu_d - sigma eta_err (valid only while J = I)",
        ),
    ],
};

#[derive(Debug)]
pub struct Ports {
    pub common: ControllerPorts,
    pub sigma: Vec6Ref,
    pub k_d: Vec6Ref,
    pub formulation: u32,
}

fn definition() -> &'static (ModelInfo, Ports) {
    static DEFINITION: OnceLock<(ModelInfo, Ports)> = OnceLock::new();
    DEFINITION.get_or_init(|| {
        let mut t = TableBuilder::new();
        let common = ControllerPorts::declare(
            &mut t,
            "s",
            &BODY_VELOCITY,
            "Sliding variable s = nu - nu_r",
            Some("J"),
            "Lyapunov function V = 1/2 s' M s",
            |_| Vec::new(),
        );
        let defaults = McsmcGains::default();
        let rate = Some("1/s");
        let sigma = t.real_parameter6(
            "sigma",
            &BODY_VELOCITY,
            [rate; 6],
            defaults.sigma.into(),
            "Error gain sigma",
        );
        let k_d = t.real_parameter6(
            "K_D",
            &BODY_VELOCITY,
            LINEAR_DAMPING_UNITS,
            defaults.k_d.into(),
            "Sliding-variable gain K_D",
        );
        let formulation = t.enumeration_parameter(
            "formulation",
            &FORMULATION,
            defaults.formulation as i32,
            "Reference velocity: frame-consistent (SPEC E8) or the paper's literal eq. 14",
        );
        let info = ModelInfo::new(
            "Mcsmc",
            "Mcsmc",
            "Model-compensated sliding mode trajectory-tracking controller (SPEC E8)",
            t.finish(),
            (0.0, 20.0, None, 0.0005),
        );
        (
            info,
            Ports {
                common,
                sigma,
                k_d,
                formulation,
            },
        )
    })
}

fn ports() -> &'static Ports {
    &definition().1
}

#[derive(Debug, Clone)]
pub struct Mcsmc {
    model: VehicleModel,
    gains: McsmcGains,
}

impl Model for Mcsmc {
    fn info() -> &'static ModelInfo {
        &definition().0
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, String> {
        let p = ports();
        let model = VehicleModel::new(&p.common.vehicle.read(values)).map_err(|e| e.0)?;
        let sigma: Vector6<f64> = values.vec6(p.sigma);
        let k_d: Vector6<f64> = values.vec6(p.k_d);
        positive("sigma", &sigma)?;
        positive("K_D", &k_d)?;
        let code = values.integer(p.formulation);
        let formulation = Formulation::from_code(code)
            .ok_or_else(|| format!("formulation must be 1 or 2, got {code}"))?;
        let gains = McsmcGains {
            sigma,
            k_d,
            formulation,
            tau_max: p.common.tau_max(values)?,
        };
        Ok(Self { model, gains })
    }

    fn evaluate(&self, values: &mut Values, _time: f64) -> Result<(), String> {
        let p = &ports().common;
        let command = mcsmc(
            &self.model,
            &self.gains,
            &p.measurement(values),
            &p.reference(values),
        )
        .map_err(|e| e.to_string())?;
        p.write(values, &command);
        Ok(())
    }

    fn step(&mut self, _values: &Values, _time: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }
}
