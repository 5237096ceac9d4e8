//! The disturbance of the paper's eq. 20 as per-axis sinusoids (docs/model.md §5), with an
//! optional seeded random part.

use crate::math;
use nalgebra::Vector6;
use rand::{Rng, SeedableRng};
use std::f64::consts::PI;

/// τ_d,i = A_i sin(ω_i t + φ_i) + c_i per axis, plus an optional random part.
#[derive(Debug, Clone, PartialEq)]
pub struct Disturbance {
    pub amplitude: Vector6<f64>,
    pub omega: Vector6<f64>,
    pub phase: Vector6<f64>,
    pub offset: Vector6<f64>,
    pub random: Option<RandomPart>,
}

impl Disturbance {
    /// Eq. 20, with each cos written as sin(x + π/2).
    pub fn paper() -> Self {
        Self {
            amplitude: Vector6::new(5.0, 2.0, 3.0, 5.0, 2.0, 1.0),
            omega: Vector6::new(PI / 3.0, PI / 2.0, PI / 5.0, PI, PI / 4.0, PI / 2.0),
            phase: Vector6::new(
                7.0 * PI / 15.0,
                -3.0 * PI / 5.0 + PI / 2.0,
                -9.0 * PI / 5.0 + PI / 2.0,
                7.0 * PI / 15.0,
                -3.0 * PI / 5.0 + PI / 2.0,
                -11.0 * PI / 4.0 + PI / 2.0,
            ),
            offset: Vector6::new(4.0, 0.0, -5.0, 7.0, 0.0, -5.0),
            random: None,
        }
    }

    pub fn at(&self, t: f64) -> Vector6<f64> {
        let mut tau = Vector6::from_fn(|i, _| {
            self.amplitude[i] * math::sin(self.omega[i] * t + self.phase[i]) + self.offset[i]
        });
        if let Some(random) = &self.random {
            tau += random.at(t);
        }
        tau
    }
}

/// A reproducible random disturbance: per axis, a sum of N sinusoids with frequencies
/// uniform in (0, ω_max] and uniform phases, scaled to standard deviation σ_i. It is a
/// function of time, so it does not depend on the communication step.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomPart {
    std_dev: Vector6<f64>,
    /// (ω, φ) per axis and component.
    components: Vec<[(f64, f64); 6]>,
}

impl RandomPart {
    pub const COMPONENTS: usize = 16;

    pub fn new(seed: u64, std_dev: Vector6<f64>, max_omega: f64) -> Self {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let components = (0..Self::COMPONENTS)
            .map(|_| {
                std::array::from_fn(|_| {
                    (max_omega * (1.0 - rng.random::<f64>()), 2.0 * PI * rng.random::<f64>())
                })
            })
            .collect();
        Self { std_dev, components }
    }

    pub fn at(&self, t: f64) -> Vector6<f64> {
        let scale = (2.0 / Self::COMPONENTS as f64).sqrt();
        Vector6::from_fn(|i, _| {
            let sum: f64 = self.components.iter().map(|c| math::sin(c[i].0 * t + c[i].1)).sum();
            self.std_dev[i] * scale * sum
        })
    }
}

#[cfg(test)]
// Reference values from the platform's own libm, independent of crate::math.
#[allow(clippy::disallowed_methods)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_equation_20() {
        let d = Disturbance::paper();
        for t in [0.0, 0.7, 13.1, 99.9] {
            let expected = Vector6::new(
                5.0 * (PI * t / 3.0 + 7.0 * PI / 15.0).sin() + 4.0,
                2.0 * (PI * t / 2.0 - 3.0 * PI / 5.0).cos(),
                3.0 * (PI * t / 5.0 - 9.0 * PI / 5.0).cos() - 5.0,
                5.0 * (PI * t + 7.0 * PI / 15.0).sin() + 7.0,
                2.0 * (PI * t / 4.0 - 3.0 * PI / 5.0).cos(),
                (PI * t / 2.0 - 11.0 * PI / 4.0).cos() - 5.0,
            );
            assert!((d.at(t) - expected).norm() < 1e-12);
        }
    }

    #[test]
    fn random_part_is_reproducible_with_requested_spread() {
        let a = RandomPart::new(42, Vector6::repeat(2.0), 1.0);
        let b = RandomPart::new(42, Vector6::repeat(2.0), 1.0);
        let c = RandomPart::new(43, Vector6::repeat(2.0), 1.0);
        assert_eq!(a.at(12.3), b.at(12.3));
        assert_ne!(a.at(12.3), c.at(12.3));
        let n = 20000;
        let var: f64 = (0..n).map(|k| a.at(k as f64 * 0.5)[0].powi(2)).sum::<f64>() / n as f64;
        assert!((var.sqrt() - 2.0).abs() < 0.4, "std {}", var.sqrt());
    }
}
