//! E7: the conventional sliding mode controller (LSM) of the paper's §3.1, eqs. 4–10,
//! stated explicitly in {n}.

use nalgebra::Vector6;

use super::{
    saturate_thrust, Command, CommandDerivative, Inputs, Law, Measurement, Reference, TrackingError,
};
use crate::physics::scalar::{join, scale, Real};
use crate::physics::{PitchSingularity, VehicleModel};

/// LSM gains (paper §4: Λ = 10, ε = 2.5, k = 3), boundary layer Δ (default 1).
#[derive(Debug, Clone, PartialEq)]
pub struct LsmGains {
    pub lambda: Vector6<f64>,
    pub epsilon: Vector6<f64>,
    pub k: Vector6<f64>,
    pub delta: f64,
    pub tau_max: Vector6<f64>,
}

impl Default for LsmGains {
    fn default() -> Self {
        Self {
            lambda: Vector6::repeat(10.0),
            epsilon: Vector6::repeat(2.5),
            k: Vector6::repeat(3.0),
            delta: 1.0,
            tau_max: Vector6::zeros(),
        }
    }
}

/// Eq. 8: sat(x) = x for |x| ≤ 1, sign(x) otherwise (applied to S/Δ). Its slope is 1 for
/// |x| ≤ 1 (bounds included) and 0 outside.
#[inline]
pub fn sat<T: Real>(x: T) -> T {
    x.clamp(-1.0, 1.0)
}

/// E7 in any scalar type.
#[inline]
fn law<T: Real>(
    model: &VehicleModel,
    gains: &LsmGains,
    u: &Inputs<T>,
    tau_d_hat: &Vector6<T>,
) -> Result<Law<T>, PitchSingularity> {
    let e = TrackingError::from_parts(&u.eta, &u.nu, &u.eta_d, &u.eta_d_dot)?;
    let s = e.eta_dot + scale(&gains.lambda, &e.eta);
    let switching = Vector6::from_fn(|i, _| sat(s[i] / gains.delta) * gains.epsilon[i]);
    let desired_eta_ddot = u.eta_d_ddot
        - scale(&gains.lambda, &e.eta_dot)
        - e.j.derivative_apply(&u.nu, &u.nu)
        - switching
        - scale(&gains.k, &s);
    let nu_dot_command = e.j.apply_inverse(&desired_eta_ddot);
    let tau = T::mat_vec(&model.mass_matrix, &nu_dot_command)
        + model.coriolis_force(&u.nu, &u.nu)
        + model.damping_force(&u.nu, &u.nu)
        + model.restoring_force(&u.eta)
        - tau_d_hat;
    Ok(Law { tau: saturate_thrust(&tau, &gains.tau_max), sliding: s, lyapunov: s.dot(&s) * 0.5 })
}

/// E7: S = η̃̇ + Λη̃;
/// τ = M J⁻¹[η̈_d − Λη̃̇ − J̇ν − ε sat(S/Δ) − kS] + C(ν)ν + D(ν)ν + g(η) − τ̂_d.
pub fn lsm(
    model: &VehicleModel,
    gains: &LsmGains,
    x: &Measurement,
    r: &Reference,
    tau_d_hat: &Vector6<f64>,
) -> Result<Command, PitchSingularity> {
    Ok(law(model, gains, &Inputs::new(x, r), tau_d_hat)?.command())
}

/// E7 and its exact directional derivative along the seed (dη, dν) = `dx`,
/// (dη_d, dη̇_d, dη̈_d) = `dr`, dτ̂_d = `d_tau_d_hat`: returns (the command, ∂τ·seed,
/// ∂S·seed and ∂V·seed), by forward-mode dual numbers. The value part is bit-identical to
/// [`lsm`]. Conventions where the law is not differentiable: sat(S/Δ) has slope 1/Δ for
/// |S| ≤ Δ and 0 outside; a clipped τ axis has slope 0 (see [`super::saturate_thrust`]);
/// the wrapping of the angle errors has slope 1.
#[allow(clippy::too_many_arguments)]
pub fn lsm_directional(
    model: &VehicleModel,
    gains: &LsmGains,
    x: &Measurement,
    r: &Reference,
    tau_d_hat: &Vector6<f64>,
    dx: &Measurement,
    dr: &Reference,
    d_tau_d_hat: &Vector6<f64>,
) -> Result<(Command, CommandDerivative), PitchSingularity> {
    Ok(law(model, gains, &Inputs::seeded(x, r, dx, dr), &join(tau_d_hat, d_tau_d_hat))?.split())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{integrator, PlantState, StateParts, Vehicle};

    /// On the nominal plant with τ_d = τ̂_d = 0, S obeys its reaching law
    /// Ṡ = −ε sat(S/Δ) − kS exactly; check it by finite differences along a run.
    #[test]
    fn sliding_variable_obeys_reaching_law_on_nominal_plant() {
        let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
        let gains = LsmGains::default();
        let r = Reference {
            eta_d: Vector6::new(1.0, -1.0, 0.5, 0.0, 0.0, 0.3),
            eta_d_dot: Vector6::zeros(),
            eta_d_ddot: Vector6::zeros(),
        };
        let mut state =
            PlantState::from_parts(&Vector6::new(0.0, 0.0, 0.0, 0.1, -0.1, 0.0), &Vector6::zeros());
        let mut integrator = integrator::Integrator::new(integrator::Settings::default());
        let h = 1e-4;
        for _ in 0..200 {
            // Continuous-time law: evaluate τ inside the right-hand side.
            let f = |x: &PlantState| {
                let m = Measurement { eta: x.eta(), nu: x.nu() };
                let c = lsm(&model, &gains, &m, &r, &Vector6::zeros())?;
                model.state_derivative(x, &c.tau)
            };
            let m0 = Measurement { eta: state.eta(), nu: state.nu() };
            let s0 = lsm(&model, &gains, &m0, &r, &Vector6::zeros()).unwrap().sliding;
            state = integrator.advance(f, &state, h).unwrap();
            let m1 = Measurement { eta: state.eta(), nu: state.nu() };
            let s1 = lsm(&model, &gains, &m1, &r, &Vector6::zeros()).unwrap().sliding;
            let s_mid = (s0 + s1) / 2.0;
            let law = -Vector6::from_fn(|i, _| gains.epsilon[i] * sat(s_mid[i] / gains.delta))
                - gains.k.component_mul(&s_mid);
            let rate = (s1 - s0) / h;
            assert!((rate - law).norm() < 1e-3 * (1.0 + law.norm()), "rate {rate} law {law}");
        }
    }
}
