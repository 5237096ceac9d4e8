//! Current: the ocean current's velocity in NED (docs/actuators.md E10), constant or with
//! a seeded first-order Gauss–Markov speed.

use crate::fmi::{
    BooleanRef, DefaultExperiment, EventUpdate, IntegerRef, Model, RealRef, TableBuilder, Values, ANY,
    NON_NEGATIVE, POSITIVE,
};
use crate::sources::current::{Current as Law, GaussMarkov};

#[derive(Debug)]
pub struct Ports {
    v_c: [RealRef; 3],
    speed_now: RealRef,
    speed: RealRef,
    beta: RealRef,
    alpha: RealRef,
    enabled: BooleanRef,
    mu: RealRef,
    sigma: RealRef,
    v_min: RealRef,
    v_max: RealRef,
    seed: IntegerRef,
    event_period: RealRef,
}

#[derive(Debug, Clone)]
pub struct Current {
    law: Law,
    /// The time the speed was last advanced to.
    time: f64,
    /// Model exchange: the speed advances at time events this far apart.
    event_period: Option<f64>,
}

impl Model for Current {
    const NAME: &'static str = "Current";
    const DESCRIPTION: &'static str =
        "Ocean current velocity in NED (docs/actuators.md E10), constant or with a seeded Gauss-Markov speed";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 200.0, tolerance: None, step_size: 0.1 };
    const HAS_STATE: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let axes = ["north", "east", "down"];
        Ports {
            v_c: std::array::from_fn(|i| {
                t.output(&format!("v_c[{}]", i + 1), Some("m/s"), &format!("Current velocity, {}", axes[i]))
            }),
            speed_now: t.output("V", Some("m/s"), "Current speed now"),
            speed: t.real(
                "speed",
                Some("m/s"),
                0.0,
                ANY,
                "Speed V, or the mean speed of the Gauss-Markov process",
            ),
            beta: t.real(
                "beta",
                Some("rad"),
                0.0,
                ANY,
                "Direction the current flows towards, from north towards east",
            ),
            alpha: t.real(
                "alpha",
                Some("rad"),
                0.0,
                ANY,
                "Vertical angle of the flow, positive downwards (v_c[3] = V sin alpha)",
            ),
            enabled: t.boolean("gauss_markov.enabled", false, "Speed follows V' = -mu (V - speed) + w"),
            mu: t.real("gauss_markov.mu", Some("1/s"), 0.1, POSITIVE, "Reversion rate mu of the speed"),
            sigma: t.real(
                "gauss_markov.sigma",
                Some("m/s2"),
                0.02,
                NON_NEGATIVE,
                "Intensity sigma: stationary std. dev. sigma/sqrt(2 mu)",
            ),
            v_min: t.real("gauss_markov.V_min", Some("m/s"), 0.0, ANY, "Lowest speed"),
            v_max: t.real("gauss_markov.V_max", Some("m/s"), 2.0, ANY, "Highest speed"),
            seed: t.integer("gauss_markov.seed", 1, ANY, "Seed (same seed and steps, same speeds)"),
            event_period: t.real(
                "gauss_markov.event_period",
                Some("s"),
                0.1,
                POSITIVE,
                "Model exchange: the speed is advanced at time events this far apart",
            ),
        }
    }

    fn initialize(p: &Ports, values: &Values, start_time: f64) -> Result<Self, String> {
        let (speed, beta, alpha) = (values.real(p.speed), values.real(p.beta), values.real(p.alpha));
        if !values.boolean(p.enabled) {
            return Ok(Self { law: Law::constant(speed, beta, alpha), time: start_time, event_period: None });
        }
        let process = GaussMarkov {
            mu: values.real(p.mu),
            sigma: values.real(p.sigma),
            min: values.real(p.v_min),
            max: values.real(p.v_max),
            seed: values.integer(p.seed) as u64,
        };
        if !(process.min <= speed && speed <= process.max) {
            return Err(format!(
                "the mean speed {speed} must lie in [V_min, V_max] = [{}, {}]",
                process.min, process.max
            ));
        }
        Ok(Self {
            law: Law::gauss_markov(speed, beta, alpha, process),
            time: start_time,
            event_period: Some(values.real(p.event_period)),
        })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        for (port, v) in p.v_c.iter().zip(self.law.velocity().iter()) {
            values.set_real(*port, *v);
        }
        values.set_real(p.speed_now, self.law.speed);
        Ok(())
    }

    fn step(&mut self, _p: &Ports, _values: &Values, time: f64, h: f64) -> Result<(), String> {
        self.law.advance(h);
        self.time = time + h;
        Ok(())
    }

    /// Model exchange has no communication steps: the speed is advanced from the last
    /// event to this one, and the next time event is requested.
    fn event(&mut self, _p: &Ports, _values: &Values, time: f64) -> Result<EventUpdate, String> {
        let Some(period) = self.event_period else {
            return Ok(EventUpdate::default());
        };
        if time > self.time {
            self.law.advance(time - self.time);
            self.time = time;
        }
        Ok(EventUpdate { next_time_event: Some(self.time + period), ..EventUpdate::default() })
    }

    /// [V, time, words drawn].
    fn save_state(&self) -> Vec<f64> {
        let mut saved = Vec::with_capacity(3);
        self.save_state_into(&mut saved);
        saved
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend([self.law.speed, self.time, self.law.draws() as f64]);
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        let &[speed, time, draws] = saved else {
            return Err(format!("a current state is 3 numbers, got {saved:?}"));
        };
        if !(speed.is_finite()
            && time.is_finite()
            && draws >= 0.0
            && draws.fract() == 0.0
            && draws < 2f64.powi(53))
        {
            return Err(format!(
                "a current state is a finite speed and time and a whole count, got {saved:?}"
            ));
        }
        self.law.speed = speed;
        self.time = time;
        self.law.set_draws(draws as u128);
        Ok(())
    }
}
