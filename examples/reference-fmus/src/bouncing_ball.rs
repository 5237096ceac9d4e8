//! BouncingBall: a ball dropped from h = 1 m at rest, falling with the acceleration g and
//! bouncing off the ground h = 0, where its velocity turns round and loses a part:
//! v⁺ = −e·v⁻. Once the velocity after a bounce is below v_min the ball lies still.
//!
//!   ḣ = v,   v̇ = g   (while it flies; 0 and 0 once it lies still)
//!
//! Model exchange: the event indicator is h; at its zero crossing the event sets the new
//! velocity and tells the master that the continuous states changed. Co-simulation: the
//! step follows the flight parabola in closed form and finds each bounce inside the step
//! itself, so the results are exact whatever the communication step.

use fmu_shell::{
    Bounds, DefaultExperiment, EventUpdate, Model, RealRef, TableBuilder, Values, ANY, POSITIVE,
};

/// The most bounces one communication step may hold before it is refused: with e < 1 and
/// v_min > 0 a ball bounces finitely often; the bound keeps the work of a step bounded for
/// e = 1 and tiny steps of gravity as well.
const MAX_BOUNCES_PER_STEP: usize = 100_000;

pub struct Ports {
    pub h: RealRef,
    pub der_h: RealRef,
    pub v: RealRef,
    pub der_v: RealRef,
    pub g: RealRef,
    pub e: RealRef,
    pub v_min: RealRef,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BouncingBall {
    h: f64,
    v: f64,
    /// The ball lies still: no acceleration any more.
    resting: bool,
    g: f64,
    e: f64,
    v_min: f64,
}

impl BouncingBall {
    /// The acceleration now: g while the ball flies, 0 once it lies still.
    fn acceleration(&self) -> f64 {
        if self.resting {
            0.0
        } else {
            self.g
        }
    }

    /// The bounce at the ground: the velocity turns round, scaled by e; too slow, the ball
    /// stays down. The height is put just above the ground so that the indicator does not
    /// cross zero again at once.
    fn bounce(&mut self) {
        self.h = f64::MIN_POSITIVE;
        self.v *= -self.e;
        if self.v < self.v_min {
            self.v = 0.0;
            self.resting = true;
        }
    }

    /// The time from now until the ball reaches the ground, if it does while gravity and
    /// the velocity stay as they are: the first root τ ≥ 0 of h + v·τ + g·τ²/2 = 0,
    /// computed without cancellation.
    fn time_to_ground(&self) -> Option<f64> {
        let (h, v, g) = (self.h.max(0.0), self.v, self.g);
        let discriminant = v * v - 2.0 * g * h;
        if v < 0.0 {
            // Falling: τ = 2h / (√(v² − 2gh) − v), the smaller root for any g.
            (discriminant >= 0.0).then(|| 2.0 * h / (discriminant.sqrt() - v))
        } else if g < 0.0 {
            // Rising (or at rest in the air) and pulled down: up, then down to the ground.
            Some((v + discriminant.sqrt()) / -g)
        } else {
            None
        }
    }

    /// Flies for `dt` without reaching the ground.
    fn fly(&mut self, dt: f64) {
        let a = self.acceleration();
        self.h += self.v * dt + 0.5 * a * dt * dt;
        self.v += a * dt;
    }
}

impl Model for BouncingBall {
    const NAME: &'static str = "BouncingBall";
    const DESCRIPTION: &'static str =
        "This model calculates the trajectory, over time, of a ball dropped from a height of 1 m";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 3.0, tolerance: None, step_size: 0.01 };
    const HAS_STATE: bool = true;
    const EVENT_INDICATORS: usize = 1;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let p = Ports {
            h: t.output("h", Some("m"), "Position of the ball"),
            der_h: t.output("der(h)", Some("m/s"), "Derivative of h"),
            v: t.output("v", Some("m/s"), "Velocity of the ball"),
            der_v: t.output("der(v)", Some("m/s2"), "Derivative of v"),
            g: t.real("g", Some("m/s2"), -9.81, ANY, "Gravity acting on the ball"),
            e: t.real("e", None, 0.7, Bounds::range(0.5, 1.0), "Coefficient of restitution"),
            v_min: t.real(
                "v_min",
                Some("m/s"),
                0.1,
                POSITIVE,
                "Velocity below which the ball stops bouncing",
            ),
        };
        t.states(&p.h, &p.der_h, 1.0);
        t.states(&p.v, &p.der_v, 1.0);
        p
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self {
            h: 1.0,
            v: 0.0,
            resting: false,
            g: values.real(p.g),
            e: values.real(p.e),
            v_min: values.real(p.v_min),
        })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        values.set_real(p.h, self.h);
        values.set_real(p.v, self.v);
        Ok(())
    }

    fn derivatives(&self, _p: &Ports, _values: &Values, _time: f64, x_dot: &mut [f64]) -> Result<(), String> {
        x_dot[0] = self.v;
        x_dot[1] = self.acceleration();
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x[0] = self.h;
        x[1] = self.v;
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.h = x[0];
        self.v = x[1];
        Ok(())
    }

    fn event_indicators(
        &self,
        _p: &Ports,
        _values: &Values,
        _time: f64,
        z: &mut [f64],
    ) -> Result<(), String> {
        z[0] = self.h;
        Ok(())
    }

    /// At the ground and falling: the bounce, a jump of the velocity.
    fn event(&mut self, _p: &Ports, _values: &Values, _time: f64) -> Result<EventUpdate, String> {
        let hit = self.h <= 0.0 && self.v < 0.0;
        if hit {
            self.bounce();
        }
        Ok(EventUpdate { states_changed: hit, ..EventUpdate::default() })
    }

    /// Parabola by parabola: to the next bounce, the bounce, on, until the step ends.
    fn step(&mut self, _p: &Ports, _values: &Values, time: f64, h: f64) -> Result<(), String> {
        let mut next = self.clone();
        let mut left = h;
        for _ in 0..MAX_BOUNCES_PER_STEP {
            let impact = if next.resting { None } else { next.time_to_ground() };
            match impact {
                Some(tau) if tau <= left => {
                    next.fly(tau);
                    next.h = 0.0;
                    next.bounce();
                    left -= tau;
                }
                _ => {
                    next.fly(left);
                    *self = next;
                    return Ok(());
                }
            }
        }
        Err(format!("more than {MAX_BOUNCES_PER_STEP} bounces in the step from t = {time} by {h} s"))
    }

    fn save_state(&self) -> Vec<f64> {
        vec![self.h, self.v, f64::from(u8::from(self.resting))]
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(&[self.h, self.v, f64::from(u8::from(self.resting))]);
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        match *saved {
            [h, v, resting] if resting == 0.0 || resting == 1.0 => {
                self.h = h;
                self.v = v;
                self.resting = resting == 1.0;
                Ok(())
            }
            _ => Err(format!("a bouncing ball's state is h, v and whether it rests, got {saved:?}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ball() -> BouncingBall {
        BouncingBall { h: 1.0, v: 0.0, resting: false, g: -9.81, e: 0.7, v_min: 0.1 }
    }

    #[test]
    fn the_first_bounce_is_where_the_parabola_meets_the_ground() {
        let b = ball();
        let t1 = (2.0 / 9.81_f64).sqrt();
        assert!((b.time_to_ground().unwrap() - t1).abs() < 1e-15);
        let mut rising = ball();
        rising.h = 0.0;
        rising.v = 2.0;
        assert!((rising.time_to_ground().unwrap() - 4.0 / 9.81).abs() < 1e-15);
    }

    #[test]
    fn a_step_holds_every_bounce_and_the_ball_comes_to_rest() {
        let p = BouncingBall::ports();
        let values = Values::start_values(BouncingBall::info());
        let mut b = ball();
        b.step(p, &values, 0.0, 3.0).unwrap();
        assert!(b.resting && b.v == 0.0 && b.h >= 0.0 && b.h < 1e-12, "{b:?}");
    }
}
