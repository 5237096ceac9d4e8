//! The thrust's response to its command, per thruster (docs/actuators.md, Actuator
//! dynamics): none, a first-order lag, or the third-order T200 model of von Benzon et al.
//! (2022). Each is linear and time-invariant, x' = A x + b u, f = c x, so a step with the
//! command held is advanced exactly by the matrix exponential.

use nalgebra::{Matrix3, Matrix4, RowVector3, Vector3};

/// How a thruster's thrust follows its command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Dynamics {
    /// f = f_cmd.
    None,
    /// f' = (f_cmd − f) / T.
    FirstOrder { time_constant: f64 },
    /// K(s) = (6136 s + 108700) / (s³ + 89 s² + 9258 s + 108700): DC gain 1, poles
    /// −13.2 and −37.9 ± 82.6j (von Benzon et al. 2022, J. Mar. Sci. Eng. 10, 1898).
    VonBenzon,
}

/// States per thruster: the third-order model needs three, the others use the first.
pub const LAG_STATES: usize = 3;

/// One thruster's lag as a state-space system, with the exact discretisation of the last
/// step length.
#[derive(Debug, Clone, PartialEq)]
pub struct Lag {
    pub dynamics: Dynamics,
    a: Matrix3<f64>,
    b: Vector3<f64>,
    c: RowVector3<f64>,
    /// (h, Φ = e^{Ah}, Γ = ∫₀ʰ e^{As} ds b) for the last step length.
    discretisation: Option<(f64, Matrix3<f64>, Vector3<f64>)>,
}

impl Lag {
    pub fn new(dynamics: Dynamics) -> Result<Self, String> {
        let (a, b, c) = match dynamics {
            // No state: the zero system, its output bypassed in `thrust`.
            Dynamics::None => (Matrix3::zeros(), Vector3::zeros(), RowVector3::zeros()),
            Dynamics::FirstOrder { time_constant: t } => {
                if !(t > 0.0 && t.is_finite()) {
                    return Err(format!("the time constant must be finite and > 0, got {t}"));
                }
                // The two unused states decay too, so that A is invertible.
                (
                    Matrix3::from_diagonal_element(-1.0 / t),
                    Vector3::new(1.0 / t, 0.0, 0.0),
                    RowVector3::new(1.0, 0.0, 0.0),
                )
            }
            Dynamics::VonBenzon => {
                // Controllable canonical form scaled by a₀ so that x₁ is in newtons (x₁ → f_cmd
                // at rest) and x₂ = x₁', x₃ = x₁'': f = x₁ + (b₁/a₀) x₂ with b₀ = a₀.
                let (a0, a1, a2, b1) = (108700.0, 9258.0, 89.0, 6136.0);
                (
                    Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -a0, -a1, -a2),
                    Vector3::new(0.0, 0.0, a0),
                    RowVector3::new(1.0, b1 / a0, 0.0),
                )
            }
        };
        Ok(Self { dynamics, a, b, c, discretisation: None })
    }

    /// The thrust from the lag's state and the current command.
    pub fn thrust(&self, x: &Vector3<f64>, command: f64) -> f64 {
        match self.dynamics {
            Dynamics::None => command,
            _ => (self.c * x)[0],
        }
    }

    /// x' = A x + b u.
    pub fn derivative(&self, x: &Vector3<f64>, command: f64) -> Vector3<f64> {
        self.a * x + self.b * command
    }

    /// x(t + h) with u held over the step: Φ x + Γ u, exact for a linear time-invariant
    /// system.
    pub fn advance(&mut self, x: &Vector3<f64>, command: f64, h: f64) -> Vector3<f64> {
        if self.dynamics == Dynamics::None {
            return *x;
        }
        let (phi, gamma) = self.discretise(h);
        phi * x + gamma * command
    }

    /// Φ and Γ from e^{[A b; 0 0] h} = [Φ Γ; 0 1] (Van Loan), kept for the next step of the
    /// same length. Beyond `settled_after` every mode has decayed below the smallest f64,
    /// so x is the rest state −A⁻¹b u exactly, and the exponential is not computed.
    fn discretise(&mut self, h: f64) -> (Matrix3<f64>, Vector3<f64>) {
        if let Some((last, phi, gamma)) = self.discretisation {
            if last == h {
                return (phi, gamma);
            }
        }
        let (phi, gamma) = if h >= self.settled_after() {
            let rest = self.a.try_inverse().map_or_else(Vector3::zeros, |inverse| -(inverse * self.b));
            (Matrix3::zeros(), rest)
        } else {
            let mut augmented = Matrix4::zeros();
            augmented.fixed_view_mut::<3, 3>(0, 0).copy_from(&(self.a * h));
            augmented.fixed_view_mut::<3, 1>(0, 3).copy_from(&(self.b * h));
            let e = augmented.exp();
            (e.fixed_view::<3, 3>(0, 0).into_owned(), e.fixed_view::<3, 1>(0, 3).into_owned())
        };
        self.discretisation = Some((h, phi, gamma));
        (phi, gamma)
    }

    /// The time after which e^{λt} < 1e-300 for the slowest pole λ.
    fn settled_after(&self) -> f64 {
        let slowest_rate = match self.dynamics {
            Dynamics::None => return 0.0,
            Dynamics::FirstOrder { time_constant } => 1.0 / time_constant,
            Dynamics::VonBenzon => 13.15,
        };
        700.0 / slowest_rate
    }
}
