//! Reference trajectories with analytic first and second derivatives (docs/model.md §5).

use nalgebra::Vector6;

use crate::control::Reference;
use crate::math;
use crate::physics::wrap_to_pi;

/// The paper's eq. 19, literally: a straight climb for t < 90 s, then a circle of radius
/// 2 m about (20, 20) with the same climb. At t = 90 s y_d jumps from 18 to 20 m and the
/// velocity jumps too (the paper's Assumption 2 does not hold there); angles are 0.
/// When eq. 19 switches from the straight climb to the circle (y_d jumps there).
pub const PAPER_SWITCH_TIME: f64 = 90.0;

pub fn paper(t: f64) -> Reference {
    use std::f64::consts::{FRAC_PI_2, PI};
    let mut r =
        Reference { eta_d: Vector6::zeros(), eta_d_dot: Vector6::zeros(), eta_d_ddot: Vector6::zeros() };
    r.eta_d[2] = -0.5 * t;
    r.eta_d_dot[2] = -0.5;
    if t < PAPER_SWITCH_TIME {
        r.eta_d[0] = 0.2 * t;
        r.eta_d[1] = 0.2 * t;
        r.eta_d_dot[0] = 0.2;
        r.eta_d_dot[1] = 0.2;
    } else {
        let w = PI / 20.0;
        let phase = w * (t - PAPER_SWITCH_TIME) - FRAC_PI_2;
        let (s, c) = math::sin_cos(phase);
        r.eta_d[0] = 2.0 * s + 20.0;
        r.eta_d[1] = 2.0 * c + 20.0;
        r.eta_d_dot[0] = 2.0 * w * c;
        r.eta_d_dot[1] = -2.0 * w * s;
        r.eta_d_ddot[0] = -2.0 * w * w * s;
        r.eta_d_ddot[1] = -2.0 * w * w * c;
    }
    r
}

/// How the helix sets the desired heading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heading {
    /// ψ_d = ψ₀ throughout.
    Fixed,
    /// ψ_d along the horizontal velocity of the path (plus ψ₀).
    Tangent,
}

/// A smooth helix: x = x_c + R sin(ωt + φ₀), y = y_c + R cos(ωt + φ₀) (the paper's circle,
/// run from t = 0 so that nothing jumps), z = z₀ + ż t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helix {
    pub center: [f64; 2],
    pub z0: f64,
    pub radius: f64,
    pub period: f64,
    pub phase: f64,
    pub climb_rate: f64,
    pub heading: Heading,
    pub psi0: f64,
}

impl Default for Helix {
    fn default() -> Self {
        Self {
            center: [20.0, 20.0],
            z0: 0.0,
            radius: 2.0,
            period: 40.0,
            phase: -std::f64::consts::FRAC_PI_2,
            climb_rate: -0.5,
            heading: Heading::Fixed,
            psi0: 0.0,
        }
    }
}

impl Helix {
    pub fn validate(&self) -> Result<(), String> {
        if !(self.period > 0.0) {
            return Err(format!("helix period must be > 0 s, got {}", self.period));
        }
        if !(self.radius >= 0.0) {
            return Err(format!("helix radius must be >= 0 m, got {}", self.radius));
        }
        Ok(())
    }

    pub fn at(&self, t: f64) -> Reference {
        let w = std::f64::consts::TAU / self.period;
        let (s, c) = math::sin_cos(w * t + self.phase);
        let rad = self.radius;
        let mut r = Reference {
            eta_d: Vector6::new(
                self.center[0] + rad * s,
                self.center[1] + rad * c,
                self.z0 + self.climb_rate * t,
                0.0,
                0.0,
                self.psi0,
            ),
            eta_d_dot: Vector6::new(rad * w * c, -rad * w * s, self.climb_rate, 0.0, 0.0, 0.0),
            eta_d_ddot: Vector6::new(-rad * w * w * s, -rad * w * w * c, 0.0, 0.0, 0.0, 0.0),
        };
        if self.heading == Heading::Tangent && rad > 0.0 {
            // atan2(ẏ, ẋ) = atan2(−sin, cos) = −(ωt + φ₀): turns at −ω.
            r.eta_d[5] = wrap_to_pi(self.psi0 - (w * t + self.phase));
            r.eta_d_dot[5] = -w;
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_derivatives(f: impl Fn(f64) -> Reference, times: &[f64]) {
        let dt = 1e-6;
        for &t in times {
            let (a, b, m) = (f(t - dt), f(t + dt), f(t));
            let mut d = (b.eta_d - a.eta_d) / (2.0 * dt);
            d[5] = wrap_to_pi(b.eta_d[5] - a.eta_d[5]) / (2.0 * dt);
            assert!((d - m.eta_d_dot).norm() < 1e-6, "t = {t}: {d} vs {}", m.eta_d_dot);
            let dd = (b.eta_d_dot - a.eta_d_dot) / (2.0 * dt);
            assert!((dd - m.eta_d_ddot).norm() < 1e-6, "t = {t}");
        }
    }

    #[test]
    fn paper_profile_derivatives_are_exact_and_jump_is_kept() {
        check_derivatives(paper, &[1.0, 45.0, 89.0, 91.0, 150.0, 199.0]);
        assert_eq!(paper(90.0 - 1e-9).eta_d[1].round(), 18.0);
        assert_eq!(paper(90.0).eta_d[1], 20.0);
    }

    #[test]
    fn helix_is_smooth_and_derivatives_exact() {
        let helix = Helix { heading: Heading::Tangent, ..Default::default() };
        check_derivatives(|t| helix.at(t), &[0.0, 10.0, 33.3, 90.0, 150.0]);
    }
}
