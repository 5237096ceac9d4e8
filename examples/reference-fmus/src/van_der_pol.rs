//! VanDerPol: the Van der Pol oscillator, x0(0) = 2, x1(0) = 0,
//!
//!   ẋ0 = x1,   ẋ1 = μ·((1 − x0²)·x1) − x0
//!
//! Model exchange gives the derivatives and their exact directional derivatives (the
//! Jacobian ∂ẋ/∂x = [[0, 1], [−2μ·x0·x1 − 1, μ·(1 − x0²)]]). Co-simulation integrates with
//! the classical Runge-Kutta method in sub-steps of at most [`MAX_SUB_STEP`].

use fmu_shell::{DefaultExperiment, Model, RealRef, TableBuilder, Values, ANY};

/// The longest Runge-Kutta sub-step inside a communication step: the fourth-order error
/// per unit time is then far below 1e-9 on the default experiment.
pub const MAX_SUB_STEP: f64 = 1e-3;

/// The most sub-steps one communication step may take before it is refused (a step of
/// 1000 s): the work of a call stays bounded.
const MAX_SUB_STEPS: f64 = 1e6;

pub struct Ports {
    pub x0: RealRef,
    pub der_x0: RealRef,
    pub x1: RealRef,
    pub der_x1: RealRef,
    pub mu: RealRef,
}

#[derive(Debug, Clone, PartialEq)]
pub struct VanDerPol {
    x: [f64; 2],
    mu: f64,
}

impl VanDerPol {
    fn rhs(&self, x: [f64; 2]) -> [f64; 2] {
        [x[1], self.mu * ((1.0 - x[0] * x[0]) * x[1]) - x[0]]
    }
}

impl Model for VanDerPol {
    const NAME: &'static str = "VanDerPol";
    const DESCRIPTION: &'static str = "This model implements the van der Pol oscillator";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 20.0, tolerance: None, step_size: 0.01 };
    const HAS_STATE: bool = true;
    const DIRECTIONAL_DERIVATIVES: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let p = Ports {
            x0: t.output("x0", None, "the first state"),
            der_x0: t.output("der(x0)", None, "Derivative of x0"),
            x1: t.output("x1", None, "the second state"),
            der_x1: t.output("der(x1)", None, "Derivative of x1"),
            mu: t.real("mu", None, 1.0, ANY, "Damping: the strength of the nonlinearity"),
        };
        t.states(&p.x0, &p.der_x0, 1.0);
        t.states(&p.x1, &p.der_x1, 1.0);
        p
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self { x: [2.0, 0.0], mu: values.real(p.mu) })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        values.set_real(p.x0, self.x[0]);
        values.set_real(p.x1, self.x[1]);
        Ok(())
    }

    fn derivatives(&self, _p: &Ports, _values: &Values, _time: f64, x_dot: &mut [f64]) -> Result<(), String> {
        x_dot.copy_from_slice(&self.rhs(self.x));
        Ok(())
    }

    /// d(x0, x1) = (dx0, dx1) for the states as outputs; d(ẋ) = ∂ẋ/∂x · dx.
    fn directional_derivative(
        &self,
        p: &Ports,
        _values: &Values,
        seed: &Values,
        _time: f64,
        derivative: &mut Values,
    ) -> Result<(), String> {
        let ([x0, x1], mu) = (self.x, self.mu);
        let (dx0, dx1) = (seed.real(p.x0), seed.real(p.x1));
        derivative.set_real(p.x0, dx0);
        derivative.set_real(p.x1, dx1);
        derivative.set_real(p.der_x0, dx1);
        derivative.set_real(p.der_x1, (-2.0 * mu * x0 * x1 - 1.0) * dx0 + mu * (1.0 - x0 * x0) * dx1);
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x);
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.x.copy_from_slice(x);
        Ok(())
    }

    fn step(&mut self, _p: &Ports, _values: &Values, time: f64, h: f64) -> Result<(), String> {
        let n = (h / MAX_SUB_STEP).ceil();
        if !(n <= MAX_SUB_STEPS) {
            return Err(format!("a step of {h} s from t = {time} needs more than {MAX_SUB_STEPS} sub-steps"));
        }
        let dt = h / n;
        let mut x = self.x;
        let add = |x: [f64; 2], k: [f64; 2], s: f64| [x[0] + s * k[0], x[1] + s * k[1]];
        for _ in 0..n as usize {
            let k1 = self.rhs(x);
            let k2 = self.rhs(add(x, k1, dt / 2.0));
            let k3 = self.rhs(add(x, k2, dt / 2.0));
            let k4 = self.rhs(add(x, k3, dt));
            x = [
                x[0] + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
                x[1] + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            ];
        }
        self.x = x;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        self.x.to_vec()
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(&self.x);
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        match *saved {
            [x0, x1] => {
                self.x = [x0, x1];
                Ok(())
            }
            _ => Err(format!("a Van der Pol state is x0 and x1, got {saved:?}")),
        }
    }
}
