//! The ocean current as a source (docs/actuators.md E10): a velocity in NED of speed V in
//! a fixed direction, V constant or a first-order Gauss–Markov process, seeded.

use crate::math;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// V' = −μ (V − V̄) + w, w white with intensity σ², V kept in [min, max].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussMarkov {
    pub mu: f64,
    pub sigma: f64,
    pub min: f64,
    pub max: f64,
    pub seed: u64,
}

/// The current: speed, its direction, and the random process it follows, if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Current {
    /// V, m/s: the present speed.
    pub speed: f64,
    /// V̄, m/s: the constant speed, or the Gauss–Markov process's mean.
    pub mean_speed: f64,
    /// β, rad: the direction the current flows towards, from north towards east.
    pub beta: f64,
    /// α, rad: positive downwards (towards +z in NED, z down).
    pub alpha: f64,
    random: Option<(GaussMarkov, ChaCha8Rng)>,
}

impl Current {
    pub fn constant(speed: f64, beta: f64, alpha: f64) -> Self {
        Self { speed, mean_speed: speed, beta, alpha, random: None }
    }

    /// Starts at the mean speed.
    pub fn gauss_markov(mean_speed: f64, beta: f64, alpha: f64, process: GaussMarkov) -> Self {
        let rng = ChaCha8Rng::seed_from_u64(process.seed);
        Self { random: Some((process, rng)), ..Self::constant(mean_speed, beta, alpha) }
    }

    /// E10: v_c = V [cos α cos β, cos α sin β, sin α] in NED.
    pub fn velocity(&self) -> Vector3<f64> {
        let (a, b) = (self.alpha, self.beta);
        Vector3::new(math::cos(a) * math::cos(b), math::cos(a) * math::sin(b), math::sin(a)) * self.speed
    }

    /// E10: V(t + h) = V̄ + e^{−μh} (V − V̄) + σ √((1 − e^{−2μh}) / (2μ)) n, n ~ N(0, 1):
    /// the exact transition of the process, so its statistics do not depend on h; then
    /// clamped to [min, max]. One draw per step, whatever h.
    pub fn advance(&mut self, h: f64) {
        let Some((p, rng)) = &mut self.random else {
            return;
        };
        if !(h > 0.0) {
            return;
        }
        let decay = math::exp(-p.mu * h);
        // 1 − e^{−2μh} without cancellation when μh is small.
        let spread = p.sigma * (-math::exp_m1(-2.0 * p.mu * h) / (2.0 * p.mu)).sqrt();
        let next = self.mean_speed + decay * (self.speed - self.mean_speed) + spread * standard_normal(rng);
        self.speed = next.clamp(p.min, p.max);
    }

    /// Where the random stream is, for saved FMU states: words drawn so far.
    pub fn draws(&self) -> u128 {
        self.random.as_ref().map_or(0, |(_, rng)| rng.get_word_pos())
    }

    /// Puts the stream back to `words` drawn (a stream made from the same seed).
    pub fn set_draws(&mut self, words: u128) {
        if let Some((_, rng)) = &mut self.random {
            rng.set_word_pos(words);
        }
    }
}

/// Box–Muller: √(−2 ln u₁) cos(2π u₂) with u₁ in (0, 1], so the logarithm is finite.
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = 1.0 - rng.random::<f64>();
    let u2 = rng.random::<f64>();
    (-2.0 * math::ln(u1)).sqrt() * math::cos(2.0 * PI * u2)
}
