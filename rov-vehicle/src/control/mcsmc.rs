//! E8: the model-compensated sliding mode controller (MCSMC) of the paper's §3.2, in the
//! frame-consistent Slotine–Li form, with the paper's literal form as an option.

use nalgebra::{Matrix6, Vector6};

use super::{
    saturate_thrust, Command, CommandDerivative, Inputs, IntegralAction, Law, Measurement, Reference,
    TrackingError,
};
use crate::physics::scalar::{scale, Real};
use crate::physics::{Jacobian, PitchSingularity, VehicleModel};

/// Which reference velocity the law uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formulation {
    /// ν_r = J⁻¹(η)(η̇_d − ση̃): consistent in any attitude (docs/model.md E8).
    FrameConsistent,
    /// The paper's eq. 14: ν_r = ν_d − ση̃ with ν_d = J⁻¹(η_d)η̇_d, which adds NED position
    /// errors to body velocities and is only right while J = I.
    PaperLiteral,
}

/// MCSMC gains (paper §4: σ = 10, K_D = diag(1000, 1000, 1000, 500, 1000, 500)), and the
/// optional integral action of E14 (off in the paper).
#[derive(Debug, Clone, PartialEq)]
pub struct McsmcGains {
    pub sigma: Vector6<f64>,
    pub k_d: Vector6<f64>,
    pub formulation: Formulation,
    pub tau_max: Vector6<f64>,
    pub integral: Option<IntegralAction>,
}

impl Default for McsmcGains {
    fn default() -> Self {
        Self {
            sigma: Vector6::repeat(10.0),
            k_d: Vector6::new(1000.0, 1000.0, 1000.0, 500.0, 1000.0, 500.0),
            formulation: Formulation::FrameConsistent,
            tau_max: Vector6::zeros(),
            integral: None,
        }
    }
}

/// Reference velocity ν_r and acceleration ν̇_r of E8, with E14's integral terms when
/// integral action is on.
#[inline]
fn reference_velocity<T: Real>(
    gains: &McsmcGains,
    e: &TrackingError<T>,
    u: &Inputs<T>,
) -> Result<(Vector6<T>, Vector6<T>), PitchSingularity> {
    // ση̃ and its rate ση̃̇; with E14, ση̃ + K_I z and ση̃̇ + K_I η̃ (the law takes ż = η̃).
    let (mut error, mut error_rate) = (scale(&gains.sigma, &e.eta), scale(&gains.sigma, &e.eta_dot));
    if let Some(integral) = &gains.integral {
        error += scale(&integral.k_i, &u.z);
        error_rate += scale(&integral.k_i, &e.eta);
    }
    match gains.formulation {
        Formulation::FrameConsistent => {
            // ν_r = J⁻¹(η)(η̇_d − ση̃); ν̇_r = J⁻¹(η)[η̈_d − ση̃̇ − J̇ν_r].
            let nu_r = e.j.apply_inverse(&(u.eta_d_dot - error));
            let nu_r_dot =
                e.j.apply_inverse(&(u.eta_d_ddot - error_rate - e.j.derivative_apply(&u.nu, &nu_r)));
            Ok((nu_r, nu_r_dot))
        }
        Formulation::PaperLiteral => {
            // ν_d = J⁻¹(η_d)η̇_d, ν̇_d its exact derivative; ν_r = ν_d − ση̃, ν̇_r = ν̇_d − ση̃̇.
            let j_d = Jacobian::new(&u.eta_d)?;
            let nu_d = j_d.apply_inverse(&u.eta_d_dot);
            let nu_d_dot = j_d.apply_inverse(&(u.eta_d_ddot - j_d.derivative_apply(&nu_d, &nu_d)));
            Ok((nu_d - error, nu_d_dot - error_rate))
        }
    }
}

/// E8 in any scalar type.
#[inline]
fn law<T: Real>(model: &VehicleModel, gains: &McsmcGains, u: &Inputs<T>) -> Result<Law<T>, PitchSingularity> {
    let e = TrackingError::from_parts(&u.eta, &u.nu, &u.eta_d, &u.eta_d_dot)?;
    let (nu_r, nu_r_dot) = reference_velocity(gains, &e, u)?;
    let s = u.nu - nu_r;
    let tau = T::mat_vec(&model.mass_matrix, &nu_r_dot)
        + model.coriolis_force(&u.nu, &nu_r)
        + model.damping_force(&u.nu, &nu_r)
        + model.restoring_force(&u.eta)
        - T::mat_vec(&Matrix6::from_diagonal(&gains.k_d), &s);
    Ok(Law {
        tau: saturate_thrust(&tau, &gains.tau_max),
        sliding: s,
        lyapunov: s.dot(&T::mat_vec(&model.mass_matrix, &s)) * 0.5,
    })
}

/// E8: s = ν − ν_r; τ = M ν̇_r + C(ν)ν_r + D(ν)ν_r + g(η) − K_D s; V = ½ sᵀMs. `z` is the
/// integrator state of E14, read only with `gains.integral`.
pub fn mcsmc(
    model: &VehicleModel,
    gains: &McsmcGains,
    x: &Measurement,
    r: &Reference,
    z: &Vector6<f64>,
) -> Result<Command, PitchSingularity> {
    Ok(law(model, gains, &Inputs::new(x, r, z))?.command())
}

/// E8 and its exact directional derivative along the seed (dη, dν) = `dx`,
/// (dη_d, dη̇_d, dη̈_d) = `dr`, dz: returns (the command, ∂τ·seed, ∂s·seed and ∂V·seed), by
/// forward-mode dual numbers. The value part is bit-identical to [`mcsmc`].
/// Conventions where the law is not differentiable: a clipped τ axis has slope 0 (see
/// [`super::saturate_thrust`]); the slope of |νᵢ| in D(ν)ν_r is 0 at νᵢ = 0; the wrapping
/// of the angle errors has slope 1.
pub fn mcsmc_directional(
    model: &VehicleModel,
    gains: &McsmcGains,
    point: (&Measurement, &Reference, &Vector6<f64>),
    seed: (&Measurement, &Reference, &Vector6<f64>),
) -> Result<(Command, CommandDerivative), PitchSingularity> {
    Ok(law(model, gains, &Inputs::seeded(point, seed))?.split())
}

#[cfg(test)]
// Reference values from the platform's own libm, independent of crate::math.
#[allow(clippy::disallowed_methods)]
mod tests {
    use super::*;
    use crate::physics::{integrator, PlantState, StateParts, Vehicle};

    /// E14 against a constant disturbance (a pull of 20 N north, 5 N·m in yaw) on the nominal
    /// plant holding a pose: without integral action an offset stays; with it the error goes.
    #[test]
    fn integral_action_removes_the_offset_of_a_constant_disturbance() {
        let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
        let tau_d = Vector6::new(20.0, 0.0, 0.0, 0.0, 0.0, 5.0);
        let reference = Reference {
            eta_d: Vector6::new(1.0, -1.0, 2.0, 0.0, 0.0, 0.5),
            eta_d_dot: Vector6::zeros(),
            eta_d_ddot: Vector6::zeros(),
        };
        let settle = |integral: Option<IntegralAction>| {
            let gains = McsmcGains { integral, ..Default::default() };
            // Plant state and z as one vector, the law evaluated inside the right-hand side.
            let mut x = nalgebra::SVector::<f64, 18>::zeros();
            let f = |x: &nalgebra::SVector<f64, 18>| {
                let state: PlantState = x.fixed_rows::<12>(0).into_owned();
                let z: Vector6<f64> = x.fixed_rows::<6>(12).into_owned();
                let m = Measurement { eta: state.eta(), nu: state.nu() };
                let c = mcsmc(&model, &gains, &m, &reference, &z)?;
                let mut dx = nalgebra::SVector::<f64, 18>::zeros();
                dx.fixed_rows_mut::<12>(0).copy_from(&model.state_derivative(&state, &(c.tau + tau_d))?);
                dx.fixed_rows_mut::<6>(12).copy_from(&super::super::pose_error(&m.eta, &reference.eta_d));
                Ok::<_, PitchSingularity>(dx)
            };
            let mut integrator = integrator::Integrator::new(integrator::Settings::default());
            for _ in 0..400 {
                x = integrator.advance(f, &x, 0.05).unwrap();
            }
            let state: PlantState = x.fixed_rows::<12>(0).into_owned();
            super::super::pose_error(&state.eta(), &reference.eta_d)
        };
        let without = settle(None);
        let with = settle(Some(IntegralAction::default()));
        assert!(without[0].abs() > 5e-4 && without[5].abs() > 5e-4, "an offset without: {without}");
        assert!(with.norm() < 1e-6, "no offset with integral action: {with}");
    }

    /// Along nominal closed-loop trajectories with τ_d = 0, V̇ = −sᵀ(D + K_D)s ≤ 0.
    #[test]
    fn lyapunov_function_decreases_on_nominal_plant() {
        for vehicle in [Vehicle::bluerov2_heavy(), Vehicle::rexrov()] {
            let model = VehicleModel::new(&vehicle).unwrap();
            let gains = McsmcGains::default();
            let reference = |t: f64| Reference {
                eta_d: Vector6::new(0.2 * t, (0.3 * t).sin(), -0.5 * t, 0.0, 0.0, 0.1 * t),
                eta_d_dot: Vector6::new(0.2, 0.3 * (0.3 * t).cos(), -0.5, 0.0, 0.0, 0.1),
                eta_d_ddot: Vector6::new(0.0, -0.09 * (0.3 * t).sin(), 0.0, 0.0, 0.0, 0.0),
            };
            // Time as a 13th state so that the reference moves inside the integrator.
            let mut x = nalgebra::SVector::<f64, 13>::zeros();
            x.fixed_rows_mut::<6>(0).copy_from(&Vector6::new(-2.0, 8.0, -2.0, 0.2, -0.1, 0.5));
            let f = |x: &nalgebra::SVector<f64, 13>| {
                let state: PlantState = x.fixed_rows::<12>(0).into_owned();
                let m = Measurement { eta: state.eta(), nu: state.nu() };
                let c = mcsmc(&model, &gains, &m, &reference(x[12]), &Vector6::zeros())?;
                let d = model.state_derivative(&state, &c.tau)?;
                let mut dx = nalgebra::SVector::<f64, 13>::zeros();
                dx.fixed_rows_mut::<12>(0).copy_from(&d);
                dx[12] = 1.0;
                Ok::<_, PitchSingularity>(dx)
            };
            let v = |x: &nalgebra::SVector<f64, 13>| {
                let state: PlantState = x.fixed_rows::<12>(0).into_owned();
                let m = Measurement { eta: state.eta(), nu: state.nu() };
                mcsmc(&model, &gains, &m, &reference(x[12]), &Vector6::zeros()).unwrap().lyapunov
            };
            let mut integrator =
                integrator::Integrator::new(integrator::Settings { max_step: 1e-5, ..Default::default() });
            let v0 = v(&x);
            let mut previous = v0;
            for _ in 0..200 {
                x = integrator.advance(f, &x, 1e-4).unwrap();
                let now = v(&x);
                assert!(now <= previous * (1.0 + 1e-9) + 1e-12, "V rose: {previous} -> {now}");
                previous = now;
            }
            assert!(previous < 0.999 * v0, "V must fall: {v0} -> {previous}");
        }
    }
}
