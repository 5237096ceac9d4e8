//! Mcsmc: the model-compensated sliding mode controller (docs/model.md E8) as an FMU.
//! Its outputs are the law evaluated at the current inputs; with integral action (E14) it
//! also keeps the integral of the tracking error, which a step advances.

use nalgebra::Vector6;

use crate::control::mcsmc::{mcsmc, mcsmc_directional, Formulation, McsmcGains};
use crate::control::Command;
use crate::fmi::{DefaultExperiment, EnumRef, Enumeration, Model, TableBuilder, Values, Vec6Ref, POSITIVE};
use crate::models::components::{BODY_VELOCITY, FORCE_PER_VELOCITY, RATE};
use crate::models::controller_ports::{
    integral_state, ControllerPorts, IntegralPorts, Sliding, CONTROLLER_EXPERIMENT,
};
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
    pub integral: IntegralPorts,
}

#[derive(Debug, Clone)]
pub struct Mcsmc {
    model: VehicleModel,
    gains: McsmcGains,
    /// E14's integral of the tracking error (stays 0 without integral action).
    z: Vector6<f64>,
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
        let common = ControllerPorts::declare(
            t,
            Sliding {
                name: "s",
                components: &BODY_VELOCITY,
                what: "Sliding variable s = nu - nu_r",
                lyapunov_unit: Some("J"),
                lyapunov_what: "Lyapunov function V = 1/2 s' M s",
            },
        );
        // Struct fields are evaluated in the order written: that is the value-reference order.
        Ports {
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
            integral: IntegralPorts::declare(t, &common, &[]),
            common,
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

    /// ∂(τ, s, V, ż)/∂(inputs, z)·seed, exact (docs/model.md E8 and E14, forward-mode dual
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
        let (x, r) = (c.measurement(values), c.reference(values));
        let (dx, dr, dz) = (c.measurement(seed), c.reference(seed), seed.vec6(p.integral.z));
        let (_, d_command) = mcsmc_directional(&self.model, &self.gains, (&x, &r, &self.z), (&dx, &dr, &dz))
            .map_err(|e| e.to_string())?;
        c.write(derivative, &d_command);
        let integrating = self.integral_rate(p, values)?.1;
        derivative.set_vec6(p.integral.z_dot, &p.integral.rate_derivative(c, seed, integrating));
        Ok(())
    }
}

impl Mcsmc {
    /// E8 (with E14's terms when integral action is on) at the current inputs.
    fn command(&self, p: &Ports, values: &Values) -> Result<Command, String> {
        let c = &p.common;
        mcsmc(&self.model, &self.gains, &c.measurement(values), &c.reference(values), &self.z)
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
