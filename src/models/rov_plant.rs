//! RovPlant: the 6-DOF vehicle of docs/model.md §2 (E1–E6, in a current E9) as an FMU.
//! Inputs τ, τ_d, τ_ext and v_c are held over a step; η and ν are integrated from t to t + h.

use crate::fmi::{
    Bounds, DefaultExperiment, EnumRef, Enumeration, EventUpdate, Jacobian, Model, Port, RealRef,
    TableBuilder, Values, Vec3Ref, Vec6Ref, POSITIVE,
};
use crate::math;
use crate::models::components::{units, BODY_ACCELERATION, BODY_FORCE, BODY_VELOCITY, POSE, POSE_RATE};
use crate::models::vehicle_parameters::VehicleParameters;
use crate::physics::integrator::{Integrator, Method, Settings};
use crate::physics::{self, PlantState, StateParts, Vehicle, VehicleModel};
use nalgebra::Matrix6;

/// The FMI items of [`Method`].
pub const METHOD: Enumeration<Method> = Enumeration {
    type_name: "IntegratorMethod",
    items: &[
        (Method::Rk4, "rk4", "classical Runge-Kutta 4, fixed sub-steps of at most max_step"),
        (
            Method::DormandPrince45,
            "dopri45",
            "Dormand-Prince 5(4), adaptive sub-steps with error control at tolerance",
        ),
    ],
};

/// (0, 1), as [`Settings::validate`] asks: the largest f64 below 1 is the upper bound.
const TOLERANCE: Bounds = Bounds::range(f64::MIN_POSITIVE, 1.0 - f64::EPSILON / 2.0);

#[derive(Debug)]
pub struct Ports {
    pub tau: Vec6Ref,
    pub tau_d: Vec6Ref,
    pub v_c: Vec3Ref,
    pub eta: Vec6Ref,
    pub nu: Vec6Ref,
    pub nu_dot: Vec6Ref,
    pub eta_dot: Vec6Ref,
    pub vehicle: VehicleParameters,
    pub eta0: Vec6Ref,
    pub nu0: Vec6Ref,
    pub integrator: EnumRef<Method>,
    pub max_step: RealRef,
    pub tolerance: RealRef,
    pub tau_ext: Vec6Ref,
}

/// The plant's state between steps.
#[derive(Debug, Clone)]
pub struct RovPlant {
    vehicle: VehicleModel,
    state: PlantState,
    integrator: Integrator,
}

impl RovPlant {
    pub fn rhs_evaluations(&self) -> u64 {
        self.integrator.rhs_evaluations
    }
}

impl Model for RovPlant {
    const NAME: &'static str = "RovPlant";
    const DESCRIPTION: &'static str =
        "6-DOF ROV after Fossen (docs/model.md: kinematics E1, kinetics E2-E6), BlueROV2 Heavy defaults";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 20.0, tolerance: None, step_size: 0.1 };
    const HAS_STATE: bool = true;
    const EVENT_INDICATORS: usize = 1;
    const DIRECTIONAL_DERIVATIVES: bool = true;
    const JACOBIAN: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let d = Settings::default();
        let p = Ports {
            tau: t.input6("tau", &BODY_FORCE, "Thrust in the body frame"),
            tau_d: t.input6("tau_d", &BODY_FORCE, "Disturbance force in the body frame"),
            v_c: t.input3("v_c", ["north", "east", "down"], "m/s",
                "Ocean current velocity in NED, constant in NED over a step (docs/model.md E9)"),
            eta: t.output6("eta", &POSE, "Position and Euler angles in NED"),
            nu: t.output6("nu", &BODY_VELOCITY, "Body-frame velocity"),
            nu_dot: t.output6("nu_dot", &BODY_ACCELERATION, "Body-frame acceleration"),
            eta_dot: t.output6("eta_dot", &POSE_RATE, "Rate of position and Euler angles, J(eta) nu"),
            vehicle: VehicleParameters::declare(t, &Vehicle::bluerov2_heavy(), "vehicle"),
            eta0: t.real6("eta0", &POSE, units(&POSE), [0.0; 6], crate::fmi::ANY, "Initial position and attitude"),
            nu0: t.real6("nu0", &BODY_VELOCITY, units(&BODY_VELOCITY), [0.0; 6], crate::fmi::ANY, "Initial body velocity"),
            integrator: t.enumeration("integrator",
                &METHOD, d.method, "Integration method inside a communication step"),
            max_step: t.real("max_step", Some("s"), d.max_step, POSITIVE,
                "Longest integration sub-step; a communication step is split into sub-steps no longer than this"),
            tolerance: t.real("tolerance", None, d.tolerance, TOLERANCE,
                "Relative and absolute error tolerance per sub-step (dopri45)"),
            // Declared last, so that the value references of the variables above stay.
            tau_ext: t.input6("tau_ext", &BODY_FORCE,
                "External force in the body frame, from a tether or any attached body"),
        };
        // E1 and E9: η̇ depends on the angles and ν; ν̇ on ν, the forces, roll and pitch
        // (restoring forces) and, through the current in {b} Rᵀ(Θ) v_c, on yaw and v_c.
        let (roll, pitch, yaw) = (p.eta.component(3), p.eta.component(4), p.eta.component(5));
        t.depends_on(&p.eta_dot, [&roll as &dyn Port, &pitch, &yaw, &p.nu]);
        t.depends_on(
            &p.nu_dot,
            [&roll as &dyn Port, &pitch, &yaw, &p.nu, &p.tau, &p.tau_d, &p.tau_ext, &p.v_c],
        );
        // Model exchange: the state is [η; ν] (nominals 1 m, 1 rad, 1 m/s, 1 rad/s).
        t.states(&p.eta, &p.eta_dot, 1.0);
        t.states(&p.nu, &p.nu_dot, 1.0);
        p
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        let settings = Settings {
            method: values.enumeration(p.integrator)?,
            max_step: values.real(p.max_step),
            tolerance: values.real(p.tolerance),
        };
        settings.validate()?;
        let eta0 = values.vec6(p.eta0);
        physics::Jacobian::new(&eta0).map_err(|e| format!("initial attitude eta0: {e}"))?;
        Ok(Self {
            vehicle: VehicleModel::new(&p.vehicle.read(values)).map_err(|e| e.0)?,
            state: PlantState::from_parts(&eta0, &values.vec6(p.nu0)),
            integrator: Integrator::new(settings),
        })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        values.set_vec6(p.eta, &self.state.eta());
        values.set_vec6(p.nu, &self.state.nu());
        Ok(())
    }

    /// E1 + E9: ẋ = [η̇; ν̇], the state's order.
    fn derivatives(&self, p: &Ports, values: &Values, _time: f64, x_dot: &mut [f64]) -> Result<(), String> {
        let tau = total_force(p, values);
        let f = self
            .vehicle
            .state_derivative_in_current(&self.state, &tau, &values.vec3(p.v_c))
            .map_err(|e| e.to_string())?;
        x_dot.copy_from_slice(f.as_slice());
        Ok(())
    }

    /// ∂(η, ν, η̇, ν̇)/∂(η, ν, τ, τ_d, τ_ext, v_c), exact: E13 for η̇ and ν̇; η and ν as
    /// outputs are the states themselves. τ, τ_d and τ_ext enter E2 as their sum, so they
    /// share columns.
    fn jacobian(&self, p: &Ports, values: &Values, _time: f64, j: &mut Jacobian<'_>) -> Result<(), String> {
        let (tau, v_c) = (total_force(p, values), values.vec3(p.v_c));
        let (_, a) =
            self.vehicle.state_jacobian_in_current(&self.state, &tau, &v_c).map_err(|e| e.to_string())?;
        let identity = Matrix6::identity();
        j.set(p.eta, p.eta, &identity);
        j.set(p.nu, p.nu, &identity);
        for (output, row) in [(p.eta_dot, 0), (p.nu_dot, 6)] {
            j.set(output, p.eta, &a.fixed_view::<6, 6>(row, 0));
            j.set(output, p.nu, &a.fixed_view::<6, 6>(row, 6));
            j.set(output, p.tau, &a.fixed_view::<6, 6>(row, 12));
            j.set(output, p.tau_d, &a.fixed_view::<6, 6>(row, 12));
            j.set(output, p.tau_ext, &a.fixed_view::<6, 6>(row, 12));
            j.set(output, p.v_c, &a.fixed_view::<6, 3>(row, 18));
        }
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.state.as_slice());
    }

    /// Any finite state: a solver may try one at the pitch singularity, and the derivatives
    /// there are refused (fmi2GetDerivatives returns fmi2Error naming it).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.state.as_mut_slice().copy_from_slice(x);
        Ok(())
    }

    /// z = cos θ − cos θ_max: a solver stops where |θ| reaches θ_max = 89°, before the
    /// Euler angles of E1 become singular at 90°.
    fn event_indicators(
        &self,
        _p: &Ports,
        _values: &Values,
        _time: f64,
        z: &mut [f64],
    ) -> Result<(), String> {
        z[0] = math::cos(self.state[4]) - math::cos(PITCH_EVENT);
        Ok(())
    }

    fn event(&mut self, _p: &Ports, _values: &Values, _time: f64) -> Result<EventUpdate, String> {
        let theta = self.state[4];
        let terminate = (math::cos(theta) <= math::cos(PITCH_EVENT)).then(|| {
            format!(
                "pitch θ = {:.3}° has reached ±{:.0}°; the Euler angles of E1 are singular at ±90°",
                theta.to_degrees(),
                PITCH_EVENT.to_degrees()
            )
        });
        Ok(EventUpdate { terminate, ..EventUpdate::default() })
    }

    fn step(&mut self, p: &Ports, values: &Values, _time: f64, h: f64) -> Result<(), String> {
        let (tau, v_c) = (total_force(p, values), values.vec3(p.v_c));
        let vehicle = &self.vehicle;
        // Integrate on a copy: a refused step leaves the integrator's memory untouched. In
        // still water E9 is E2 (bit for bit), whose right-hand side skips the current.
        let mut integrator = self.integrator.clone();
        let next = if v_c == nalgebra::Vector3::zeros() {
            integrator.advance(|x: &PlantState| vehicle.state_derivative(x, &tau), &self.state, h)
        } else {
            integrator.advance(
                |x: &PlantState| vehicle.state_derivative_in_current(x, &tau, &v_c),
                &self.state,
                h,
            )
        }
        .map_err(|failure| failure.to_string())?;
        // A smooth right-hand side (φ = r = 0) can carry θ straight through ±90° without a
        // stage landing on the singularity: moving to another interval between two of the
        // singular pitches (−π/2 + kπ) is the crossing. Pitches well inside (−π/2, π/2)
        // are both on the first interval.
        let (theta_start, theta_end) = (self.state[4], next[4]);
        let both_level = theta_start.abs() < 1.5 && theta_end.abs() < 1.5;
        if !both_level && pitch_branch(theta_start) != pitch_branch(theta_end) {
            return Err(format!(
                "pitch θ crosses ±90° during the step ({theta_start:.6} -> {theta_end:.6} rad), where the Euler angles of E1 are singular"
            ));
        }
        self.state = next;
        self.integrator = integrator;
        Ok(())
    }

    /// [η; ν], the integrator's proposed step and its evaluation count.
    fn save_state(&self) -> Vec<f64> {
        let mut saved = Vec::with_capacity(14);
        self.save_state_into(&mut saved);
        saved
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(self.state.as_slice());
        out.push(self.integrator.proposed_step);
        out.push(self.integrator.rhs_evaluations as f64);
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        let [x @ .., proposed_step, evaluations] = saved else {
            return Err("the saved plant state is empty".into());
        };
        if x.len() != 12 || !saved.iter().all(|v| v.is_finite()) || *proposed_step < 0.0 || *evaluations < 0.0
        {
            return Err(format!("a plant state is 14 finite numbers, got {saved:?}"));
        }
        let state = PlantState::from_column_slice(x);
        physics::Jacobian::new(&state.eta()).map_err(|e| format!("saved attitude: {e}"))?;
        self.state = state;
        self.integrator.proposed_step = *proposed_step;
        self.integrator.rhs_evaluations = *evaluations as u64;
        Ok(())
    }
}

/// E2's force: τ + τ_d + τ_ext, summed in this order (with τ_ext = 0 the sum of τ and
/// τ_d, bit for bit).
fn total_force(p: &Ports, values: &Values) -> nalgebra::Vector6<f64> {
    values.vec6(p.tau) + values.vec6(p.tau_d) + values.vec6(p.tau_ext)
}

/// The pitch at which a model-exchange simulation stops (its event indicator's zero).
const PITCH_EVENT: f64 = 89.0 * std::f64::consts::PI / 180.0;

/// k such that θ lies in [−π/2 + kπ, π/2 + kπ): which stretch between singular pitches.
fn pitch_branch(theta: f64) -> f64 {
    ((theta + std::f64::consts::FRAC_PI_2) / std::f64::consts::PI).floor()
}
