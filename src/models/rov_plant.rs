//! RovPlant: the 6-DOF vehicle of SPEC §2 (E1–E6) as a co-simulation model.
//! Inputs τ and τ_d are held over a step; η and ν are integrated from t to t + h.

use std::sync::OnceLock;

use crate::fmi::variables::{EnumerationType, BODY_ACCELERATION, BODY_FORCE, BODY_VELOCITY, POSE};
use crate::fmi::{Model, ModelInfo, StepError, TableBuilder, Values, Vec6Ref};
use crate::models::vehicle_parameters::VehicleParameters;
use crate::physics::integrator::{self, Integrator, Method, StepFailure};
use crate::physics::{Jacobian, PlantState, StateParts, Vehicle, VehicleModel};

pub static INTEGRATOR_METHOD: EnumerationType = EnumerationType {
    name: "IntegratorMethod",
    items: &[
        (
            "rk4",
            1,
            "classical Runge-Kutta 4, fixed sub-steps of at most max_step",
        ),
        (
            "dopri45",
            2,
            "Dormand-Prince 5(4), adaptive sub-steps with error control at tolerance",
        ),
    ],
};

/// Value references of RovPlant's variables.
#[derive(Debug)]
pub struct Ports {
    pub tau: Vec6Ref,
    pub tau_d: Vec6Ref,
    pub eta: Vec6Ref,
    pub nu: Vec6Ref,
    pub nu_dot: Vec6Ref,
    pub vehicle: VehicleParameters,
    pub eta0: Vec6Ref,
    pub nu0: Vec6Ref,
    pub integrator: u32,
    pub max_step: u32,
    pub tolerance: u32,
}

fn definition() -> &'static (ModelInfo, Ports) {
    static DEFINITION: OnceLock<(ModelInfo, Ports)> = OnceLock::new();
    DEFINITION.get_or_init(|| {
        let mut t = TableBuilder::new();
        let tau = t.input6("tau", &BODY_FORCE, "Thrust in the body frame");
        let tau_d = t.input6("tau_d", &BODY_FORCE, "Disturbance force in the body frame");
        let eta = t.output6("eta", &POSE, "Position and Euler angles in NED");
        let nu = t.output6("nu", &BODY_VELOCITY, "Body-frame velocity");
        let nu_dot = t.output6("nu_dot", &BODY_ACCELERATION, "Body-frame acceleration");
        t.depends_on(nu_dot.vrs(), &tau.vrs().chain(tau_d.vrs()).collect::<Vec<_>>());
        let vehicle = VehicleParameters::declare(&mut t, &Vehicle::bluerov2_heavy(), "vehicle");
        let pose_units = POSE.units.map(Some);
        let velocity_units = BODY_VELOCITY.units.map(Some);
        let eta0 = t.real_parameter6("eta0", &POSE, pose_units, [0.0; 6], "Initial position and attitude");
        let nu0 = t.real_parameter6("nu0", &BODY_VELOCITY, velocity_units, [0.0; 6], "Initial body velocity");
        let defaults = integrator::Settings::default();
        let integrator = t.enumeration_parameter(
            "integrator",
            &INTEGRATOR_METHOD,
            defaults.method as i32,
            "Integration method inside a communication step",
        );
        let max_step = t.real_parameter_min(
            "max_step",
            Some("s"),
            defaults.max_step,
            0.0,
            "Longest integration sub-step; a communication step is split into sub-steps no longer than this",
        );
        let tolerance = t.real_parameter_min(
            "tolerance",
            None,
            defaults.tolerance,
            0.0,
            "Relative and absolute error tolerance per sub-step (dopri45)",
        );
        let info = ModelInfo::new(
            "RovPlant",
            "RovPlant",
            "6-DOF ROV after Fossen (kinematics E1, kinetics E2-E6), BlueROV2 Heavy defaults",
            t.finish(),
            (0.0, 20.0, None, 0.1),
        )
        // ν̇ costs a right-hand-side evaluation that a master reading η and ν does not need.
        .on_demand(nu_dot.vrs());
        let ports = Ports { tau, tau_d, eta, nu, nu_dot, vehicle, eta0, nu0, integrator, max_step, tolerance };
        (info, ports)
    })
}

pub fn ports() -> &'static Ports {
    &definition().1
}

/// The plant's state between steps.
#[derive(Debug, Clone)]
pub struct RovPlant {
    vehicle: VehicleModel,
    state: PlantState,
    integrator: Integrator,
}

impl RovPlant {
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    pub fn rhs_evaluations(&self) -> u64 {
        self.integrator.rhs_evaluations
    }
}

impl Model for RovPlant {
    fn info() -> &'static ModelInfo {
        &definition().0
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, String> {
        let p = ports();
        let vehicle = VehicleModel::new(&p.vehicle.read(values)).map_err(|e| e.0)?;
        let method = Method::from_code(values.integer(p.integrator)).ok_or_else(|| {
            format!(
                "integrator must be 1 (rk4) or 2 (dopri45), got {}",
                values.integer(p.integrator)
            )
        })?;
        let settings = integrator::Settings {
            method,
            max_step: values.real(p.max_step),
            tolerance: values.real(p.tolerance),
        };
        settings.validate()?;
        let eta0 = values.vec6(p.eta0);
        Jacobian::new(&eta0).map_err(|e| format!("initial attitude eta0: {e}"))?;
        Ok(Self {
            vehicle,
            state: PlantState::from_parts(&eta0, &values.vec6(p.nu0)),
            integrator: Integrator::new(settings),
        })
    }

    fn evaluate(&self, values: &mut Values, _time: f64) -> Result<(), String> {
        let p = ports();
        values.set_vec6(p.eta, &self.state.eta());
        values.set_vec6(p.nu, &self.state.nu());
        Ok(())
    }

    fn evaluate_on_demand(&self, values: &mut Values, _time: f64) -> Result<(), String> {
        let p = ports();
        let tau = values.vec6(p.tau) + values.vec6(p.tau_d);
        let nu_dot = self
            .vehicle
            .acceleration(&self.state.eta(), &self.state.nu(), &tau);
        values.set_vec6(p.nu_dot, &nu_dot);
        Ok(())
    }

    /// [η; ν], the integrator's proposed step and its evaluation count.
    fn save_state(&self) -> Vec<f64> {
        let mut saved: Vec<f64> = self.state.iter().copied().collect();
        saved.push(self.integrator.proposed_step);
        saved.push(self.integrator.rhs_evaluations as f64);
        saved
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        let [x @ .., proposed_step, evaluations] = saved else {
            return Err("the saved plant state is empty".into());
        };
        if x.len() != 12
            || !saved.iter().all(|v| v.is_finite())
            || *proposed_step < 0.0
            || *evaluations < 0.0
        {
            return Err(format!("a plant state is 14 finite numbers, got {saved:?}"));
        }
        let state = PlantState::from_column_slice(x);
        Jacobian::new(&state.eta()).map_err(|e| format!("saved attitude: {e}"))?;
        self.state = state;
        self.integrator.proposed_step = *proposed_step;
        self.integrator.rhs_evaluations = *evaluations as u64;
        Ok(())
    }

    fn step(&mut self, values: &Values, _time: f64, h: f64) -> Result<(), StepError> {
        let p = ports();
        let tau = values.vec6(p.tau) + values.vec6(p.tau_d);
        let vehicle = &self.vehicle;
        // Integrate on a copy: a refused step leaves the integrator's memory untouched.
        let mut integrator = self.integrator.clone();
        let next = integrator
            .advance(|x: &PlantState| vehicle.state_derivative(x, &tau), &self.state, h)
            .map_err(|failure| match failure {
                StepFailure::RightHandSide(singularity) => StepError::Discard(singularity.to_string()),
                StepFailure::StepSizeUnderflow { at } => StepError::Discard(format!(
                    "the error control needed sub-steps too small to represent, {at} s into the step"
                )),
                StepFailure::NonFinite => StepError::Discard("the state became non-finite".into()),
            })?;
        // A smooth right-hand side (φ = r = 0) can carry θ straight through ±90° without a
        // stage landing on the singularity: moving to another interval between two of the
        // singular pitches (−π/2 + kπ) is the crossing.
        let (theta_start, theta_end) = (self.state[4], next[4]);
        if pitch_branch(theta_start) != pitch_branch(theta_end) {
            return Err(StepError::Discard(format!(
                "pitch θ crosses ±90° during the step ({theta_start:.6} -> {theta_end:.6} rad), where the Euler angles of E1 are singular"
            )));
        }
        self.state = next;
        self.integrator = integrator;
        Ok(())
    }
}

/// k such that θ lies in [−π/2 + kπ, π/2 + kπ): which stretch between singular pitches.
fn pitch_branch(theta: f64) -> f64 {
    ((theta + std::f64::consts::FRAC_PI_2) / std::f64::consts::PI).floor()
}
