//! Integration of an autonomous ODE ẋ = f(x) over one communication step [t, t + h]
//! (docs/model.md §3, integration inside a communication step): inputs are held, sub-steps never exceed
//! `max_step`, and the last sub-step lands exactly on t + h.

use crate::math;
use nalgebra::SVector;

/// Which one-step method advances the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Classical fixed-step Runge–Kutta 4, ⌈h / max_step⌉ equal sub-steps.
    Rk4,
    /// Dormand–Prince 5(4) with embedded error control, FSAL, step-size memory.
    DormandPrince45,
}

/// Integrator parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Upper bound on one sub-step (s).
    pub max_step: f64,
    /// Relative and absolute error tolerance per sub-step (Dormand–Prince only).
    pub tolerance: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self { method: Method::DormandPrince45, max_step: 0.01, tolerance: 1e-12 }
    }
}

impl Settings {
    pub fn validate(&self) -> Result<(), String> {
        if !(self.max_step > 0.0 && self.max_step.is_finite()) {
            return Err(format!("max_step must be > 0 s, got {}", self.max_step));
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(format!("tolerance must be in (0, 1), got {}", self.tolerance));
        }
        Ok(())
    }
}

/// The most sub-steps one [`Integrator::advance`] may take (accepted and rejected): it
/// bounds the work of any step, whatever its length or the stiffness it meets. At about
/// a microsecond per sub-step that is well under a second; with the default
/// `max_step` = 0.01 s a single step may be up to 2000 s long.
pub const MAX_SUBSTEPS: u64 = 200_000;

/// Why a step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure<E> {
    /// The right-hand side refused the state (e.g. pitch at ±90°).
    RightHandSide(E),
    /// The error control drove the sub-step below what f64 can resolve.
    StepSizeUnderflow { at: f64 },
    /// The step needs more than [`MAX_SUBSTEPS`] sub-steps; `at` is how far it got.
    TooManySubsteps { at: f64 },
    /// The state left the finite numbers.
    NonFinite,
}

impl<E: std::fmt::Display> std::fmt::Display for StepFailure<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::RightHandSide(e) => e.fmt(f),
            Self::StepSizeUnderflow { at } => {
                write!(f, "the error control needed sub-steps too small to represent, {at} s into the step")
            }
            Self::TooManySubsteps { at } => write!(
                f,
                "the step needs more than {MAX_SUBSTEPS} integration sub-steps (stopped {at} s \
                 into it); take shorter communication steps or allow longer sub-steps (max_step)"
            ),
            Self::NonFinite => f.write_str("the state became non-finite"),
        }
    }
}

/// The Dormand–Prince step-size factor clamp(0.9 ‖err‖^(−1/5), 0.2, 5) (docs/model.md §3)
/// for a finite error norm. Where the clamp decides, the power is not computed: for
/// ‖err‖ ≤ 1.8·10⁻⁴ the unclamped factor is at least 5.05 and for ‖err‖ ≥ 1900 at most
/// 0.199, margins far wider than the power's rounding, so the result is the same to the
/// bit as the formula's, and most sub-steps of a smooth plant skip the power.
#[inline]
fn step_factor(norm: f64) -> f64 {
    if norm <= 1.8e-4 {
        5.0
    } else if norm >= 1900.0 {
        0.2
    } else {
        (0.9 * math::powf(norm, -0.2)).clamp(0.2, 5.0)
    }
}

/// A one-step integrator with the little state it carries between calls.
#[derive(Debug, Clone, PartialEq)]
pub struct Integrator {
    pub settings: Settings,
    /// The step size the error control proposed last (Dormand–Prince), 0 before the first.
    pub proposed_step: f64,
    /// Right-hand-side evaluations so far (for benchmarks and diagnostics).
    pub rhs_evaluations: u64,
}

impl Integrator {
    pub fn new(settings: Settings) -> Self {
        Self { settings, proposed_step: 0.0, rhs_evaluations: 0 }
    }

    /// Advances `x` from t to t + h with f held fixed. On failure the input `x` is the
    /// caller's to keep: nothing is written until the whole step succeeded.
    pub fn advance<const N: usize, E>(
        &mut self,
        f: impl FnMut(&SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        x: &SVector<f64, N>,
        h: f64,
    ) -> Result<SVector<f64, N>, StepFailure<E>> {
        let result = match self.settings.method {
            Method::Rk4 => self.advance_rk4(f, x, h),
            Method::DormandPrince45 => self.advance_dopri45(f, x, h),
        }?;
        if result.iter().all(|v| v.is_finite()) {
            Ok(result)
        } else {
            Err(StepFailure::NonFinite)
        }
    }

    fn advance_rk4<const N: usize, E>(
        &mut self,
        mut f: impl FnMut(&SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        x0: &SVector<f64, N>,
        h: f64,
    ) -> Result<SVector<f64, N>, StepFailure<E>> {
        let substeps = (h / self.settings.max_step * (1.0 - 1e-12)).ceil().max(1.0);
        if !(substeps <= MAX_SUBSTEPS as f64) {
            return Err(StepFailure::TooManySubsteps { at: 0.0 });
        }
        let dt = h / substeps;
        let mut x = *x0;
        let mut eval = |x: &SVector<f64, N>| {
            self.rhs_evaluations += 1;
            f(x).map_err(StepFailure::RightHandSide)
        };
        for _ in 0..substeps as u64 {
            let k1 = eval(&x)?;
            let k2 = eval(&(x + k1 * (0.5 * dt)))?;
            let k3 = eval(&(x + k2 * (0.5 * dt)))?;
            let k4 = eval(&(x + k3 * dt))?;
            x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        }
        Ok(x)
    }

    fn advance_dopri45<const N: usize, E>(
        &mut self,
        mut f: impl FnMut(&SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        x0: &SVector<f64, N>,
        h: f64,
    ) -> Result<SVector<f64, N>, StepFailure<E>> {
        // Dormand & Prince (1980) coefficients, as in Hairer–Nørsett–Wanner, Table 5.2.
        const A21: f64 = 1.0 / 5.0;
        const A31: f64 = 3.0 / 40.0;
        const A32: f64 = 9.0 / 40.0;
        const A41: f64 = 44.0 / 45.0;
        const A42: f64 = -56.0 / 15.0;
        const A43: f64 = 32.0 / 9.0;
        const A51: f64 = 19372.0 / 6561.0;
        const A52: f64 = -25360.0 / 2187.0;
        const A53: f64 = 64448.0 / 6561.0;
        const A54: f64 = -212.0 / 729.0;
        const A61: f64 = 9017.0 / 3168.0;
        const A62: f64 = -355.0 / 33.0;
        const A63: f64 = 46732.0 / 5247.0;
        const A64: f64 = 49.0 / 176.0;
        const A65: f64 = -5103.0 / 18656.0;
        const B1: f64 = 35.0 / 384.0;
        const B3: f64 = 500.0 / 1113.0;
        const B4: f64 = 125.0 / 192.0;
        const B5: f64 = -2187.0 / 6784.0;
        const B6: f64 = 11.0 / 84.0;
        // Error weights: 5th-order minus embedded 4th-order solution.
        const E1: f64 = 71.0 / 57600.0;
        const E3: f64 = -71.0 / 16695.0;
        const E4: f64 = 71.0 / 1920.0;
        const E5: f64 = -17253.0 / 339200.0;
        const E6: f64 = 22.0 / 525.0;
        const E7: f64 = -1.0 / 40.0;

        let Settings { max_step, tolerance, .. } = self.settings;
        let mut eval = |x: &SVector<f64, N>| {
            self.rhs_evaluations += 1;
            f(x).map_err(StepFailure::RightHandSide)
        };
        if !(h / max_step <= MAX_SUBSTEPS as f64) {
            return Err(StepFailure::TooManySubsteps { at: 0.0 });
        }
        let mut x = *x0;
        let mut k1 = eval(&x)?;
        let mut elapsed = 0.0;
        let mut attempts = 0;
        let mut dt = if self.proposed_step > 0.0 { self.proposed_step } else { max_step };
        loop {
            attempts += 1;
            if attempts > MAX_SUBSTEPS {
                return Err(StepFailure::TooManySubsteps { at: elapsed });
            }
            let remaining = h - elapsed;
            let proposal = dt.min(max_step);
            // Take the rest in one go when it is within 1 % of a step: no sliver steps.
            let last = proposal >= remaining * 0.99;
            dt = if last { remaining } else { proposal };
            let k2 = eval(&(x + k1 * (A21 * dt)))?;
            let k3 = eval(&(x + (k1 * A31 + k2 * A32) * dt))?;
            let k4 = eval(&(x + (k1 * A41 + k2 * A42 + k3 * A43) * dt))?;
            let k5 = eval(&(x + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * dt))?;
            let k6 = eval(&(x + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * dt))?;
            let x_new = x + (k1 * B1 + k3 * B3 + k4 * B4 + k5 * B5 + k6 * B6) * dt;
            let k7 = eval(&x_new)?;
            let error = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * dt;
            let mut sum = 0.0;
            for i in 0..N {
                let scale = tolerance * (1.0 + x[i].abs().max(x_new[i].abs()));
                sum += (error[i] / scale).powi(2);
            }
            let norm = (sum / N as f64).sqrt();
            if !norm.is_finite() {
                return Err(StepFailure::NonFinite);
            }
            let factor = step_factor(norm);
            if norm <= 1.0 {
                x = x_new;
                k1 = k7;
                // A last step clipped to land on t + h says nothing about the step size
                // the error allows: keep the larger proposal for the next call.
                self.proposed_step = if last {
                    (dt * factor).max(proposal).min(max_step)
                } else {
                    (dt * factor).min(max_step)
                };
                if last {
                    return Ok(x);
                }
                elapsed += dt;
                dt *= factor;
            } else {
                dt *= factor.min(1.0);
                if dt <= f64::EPSILON * h.max(1.0) * 16.0 {
                    return Err(StepFailure::StepSizeUnderflow { at: elapsed });
                }
            }
        }
    }
}

#[cfg(test)]
// Reference values from the platform's own libm, independent of crate::math.
#[allow(clippy::disallowed_methods)]
mod tests {
    use super::*;

    /// The shortcut gives the formula's bits wherever it is taken, and the formula elsewhere.
    #[test]
    fn step_factor_is_the_clamped_power_to_the_bit() {
        let formula =
            |norm: f64| if norm == 0.0 { 5.0 } else { (0.9 * math::powf(norm, -0.2)).clamp(0.2, 5.0) };
        let mut norm = 1e-300;
        while norm < 1e300 {
            assert_eq!(step_factor(norm).to_bits(), formula(norm).to_bits(), "at {norm:e}");
            norm *= 1.001;
        }
        for norm in [0.0, 1.8e-4, 1.9e-4, 1.8896e-4, 1845.0, 1846.0, 1900.0, 1.0] {
            assert_eq!(step_factor(norm).to_bits(), formula(norm).to_bits(), "at {norm:e}");
        }
        assert_eq!(step_factor(0.0), 5.0);
        assert!(step_factor(1.0) == 0.9);
    }
    use nalgebra::Vector2;

    fn oscillator(x: &Vector2<f64>) -> Result<Vector2<f64>, ()> {
        Ok(Vector2::new(x[1], -x[0]))
    }

    #[test]
    fn both_methods_track_harmonic_oscillator() {
        for (method, bound) in [(Method::Rk4, 1e-9), (Method::DormandPrince45, 1e-8)] {
            let mut integrator = Integrator::new(Settings { method, max_step: 0.01, tolerance: 1e-10 });
            let mut x = Vector2::new(1.0, 0.0);
            for _ in 0..100 {
                x = integrator.advance(oscillator, &x, 0.1).unwrap();
            }
            let exact = Vector2::new(10f64.cos(), -10f64.sin());
            assert!((x - exact).norm() < bound, "{method:?}: {}", (x - exact).norm());
        }
    }

    #[test]
    fn rk4_substeps_respect_max_step() {
        let mut integrator =
            Integrator::new(Settings { method: Method::Rk4, max_step: 0.03, tolerance: 1e-6 });
        integrator.advance(oscillator, &Vector2::new(1.0, 0.0), 0.1).unwrap();
        // ⌈0.1 / 0.03⌉ = 4 sub-steps of 4 evaluations.
        assert_eq!(integrator.rhs_evaluations, 16);
    }

    #[test]
    fn failure_in_rhs_is_reported() {
        let mut integrator = Integrator::new(Settings::default());
        let r = integrator.advance(
            |x: &Vector2<f64>| {
                if x[0] > 1.05 {
                    Err("too far")
                } else {
                    Ok(Vector2::new(1.0, 0.0))
                }
            },
            &Vector2::new(1.0, 0.0),
            1.0,
        );
        assert_eq!(r, Err(StepFailure::RightHandSide("too far")));
    }
}
