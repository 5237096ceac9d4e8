//! Mcsmc: the model-compensated sliding mode controller (docs/model.md E8) as an FMU.
//! Memoryless: its outputs are the law evaluated at the current inputs.

use crate::control::mcsmc::{mcsmc, mcsmc_directional, Formulation, McsmcGains};
use crate::fmi::{DefaultExperiment, EnumRef, Enumeration, Model, TableBuilder, Values, Vec6Ref, POSITIVE};
use crate::models::components::{BODY_VELOCITY, FORCE_PER_VELOCITY, RATE};
use crate::models::controller_ports::{ControllerPorts, Sliding, CONTROLLER_EXPERIMENT};
use crate::physics::VehicleModel;

/// The FMI items of [`Formulation`].
pub const FORMULATION: Enumeration<Formulation> = Enumeration {
    type_name: "McsmcFormulation",
    items: &[
        (
            Formulation::FrameConsistent,
            "frame_consistent",
            "nu_r = J^-1(eta) (eta_d_dot - sigma eta_err) (Slotine-Li)",
        ),
        (
            Formulation::PaperLiteral,
            "paper_literal",
            "the paper's eq. 14: nu_r = nu_d - sigma eta_err (valid only while J = I)",
        ),
    ],
};

#[derive(Debug)]
pub struct Ports {
    pub common: ControllerPorts,
    pub sigma: Vec6Ref,
    pub k_d: Vec6Ref,
    pub formulation: EnumRef<Formulation>,
}

#[derive(Debug, Clone)]
pub struct Mcsmc {
    model: VehicleModel,
    gains: McsmcGains,
}

impl Model for Mcsmc {
    const NAME: &'static str = "Mcsmc";
    const DESCRIPTION: &'static str =
        "Model-compensated sliding mode trajectory-tracking controller (docs/model.md E8)";
    const DEFAULT_EXPERIMENT: DefaultExperiment = CONTROLLER_EXPERIMENT;
    const DIRECTIONAL_DERIVATIVES: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let d = McsmcGains::default();
        Ports {
            common: ControllerPorts::declare(
                t,
                Sliding {
                    name: "s",
                    components: &BODY_VELOCITY,
                    what: "Sliding variable s = nu - nu_r",
                    lyapunov_unit: Some("J"),
                    lyapunov_what: "Lyapunov function V = 1/2 s' M s",
                },
            ),
            sigma: t.real6("sigma", &BODY_VELOCITY, RATE, d.sigma, POSITIVE, "Error gain sigma"),
            k_d: t.real6(
                "K_D",
                &BODY_VELOCITY,
                FORCE_PER_VELOCITY,
                d.k_d,
                POSITIVE,
                "Sliding-variable gain K_D",
            ),
            formulation: t.enumeration(
                "formulation",
                &FORMULATION,
                d.formulation,
                "Reference velocity: frame-consistent (docs/model.md E8) or the paper's literal eq. 14",
            ),
        }
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self {
            model: VehicleModel::new(&p.common.vehicle.read(values)).map_err(|e| e.0)?,
            gains: McsmcGains {
                sigma: values.vec6(p.sigma),
                k_d: values.vec6(p.k_d),
                formulation: values.enumeration(p.formulation)?,
                tau_max: values.vec6(p.common.tau_max),
            },
        })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        let c = &p.common;
        let command = mcsmc(&self.model, &self.gains, &c.measurement(values), &c.reference(values))
            .map_err(|e| e.to_string())?;
        c.write(values, &command);
        Ok(())
    }

    /// ∂(τ, s, V)/∂(inputs)·seed, exact (docs/model.md E8, forward-mode dual numbers).
    fn directional_derivative(
        &self,
        p: &Ports,
        values: &Values,
        seed: &Values,
        _time: f64,
        derivative: &mut Values,
    ) -> Result<(), String> {
        let c = &p.common;
        let (x, r) = (c.measurement(values), c.reference(values));
        let (dx, dr) = (c.measurement(seed), c.reference(seed));
        let (_, d_command) =
            mcsmc_directional(&self.model, &self.gains, &x, &r, &dx, &dr).map_err(|e| e.to_string())?;
        c.write(derivative, &d_command);
        Ok(())
    }
}
