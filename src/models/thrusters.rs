//! Thrusters: eight BlueROV2 Heavy T200 thrusters between a requested wrench and the
//! vehicle (docs/actuators.md): allocation (E11), limits (E12) and each thruster's lag.

use crate::actuators::lag::LAG_STATES;
use crate::actuators::{Allocation, Allocator, Dynamics, Lag, Limits, Thruster, Thrusts, THRUSTERS};
use crate::fmi::{
    BooleanRef, DefaultExperiment, EnumRef, Enumeration, Model, Port, RealRef, TableBuilder, Values, Vec6Ref,
};
use crate::fmi::{ANY, POSITIVE};
use crate::models::components::BODY_FORCE;
use nalgebra::{Vector3, Vector6};
use std::cell::RefCell;

/// The `dynamics` parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThrustDynamics {
    None,
    FirstOrder,
    VonBenzon,
}

/// The FMI items of [`ThrustDynamics`].
pub const THRUST_DYNAMICS: Enumeration<ThrustDynamics> = Enumeration {
    type_name: "ThrustDynamics",
    items: &[
        (ThrustDynamics::None, "none", "thrust = allocated command at once"),
        (ThrustDynamics::FirstOrder, "first_order", "f' = (f_cmd - f)/T, T = time_constant"),
        (
            ThrustDynamics::VonBenzon,
            "von_benzon",
            "(6136 s + 108700)/(s^3 + 89 s^2 + 9258 s + 108700), von Benzon et al. 2022",
        ),
    ],
};

const STATES: usize = THRUSTERS * LAG_STATES;

#[derive(Debug)]
pub struct Ports {
    tau_cmd: Vec6Ref,
    tau: Vec6Ref,
    thrust: [RealRef; THRUSTERS],
    saturated: BooleanRef,
    scale: RealRef,
    lag_state: [RealRef; STATES],
    lag_state_dot: [RealRef; STATES],
    position: [[RealRef; 3]; THRUSTERS],
    direction: [[RealRef; 3]; THRUSTERS],
    thrust_max: RealRef,
    thrust_min: RealRef,
    dynamics: EnumRef<ThrustDynamics>,
    time_constant: RealRef,
}

#[derive(Debug, Clone)]
pub struct Thrusters {
    allocator: Allocator,
    lag: Lag,
    /// Each thruster's lag state (docs/actuators.md, Actuator dynamics).
    state: [Vector3<f64>; THRUSTERS],
    /// The allocation of the last request: a step and the evaluation after it (and a
    /// model-exchange master's reads between steps) ask for the same one.
    last: RefCell<Option<(Vector6<f64>, Allocation)>>,
}

impl Model for Thrusters {
    const NAME: &'static str = "Thrusters";
    const DESCRIPTION: &'static str =
        "Eight T200 thrusters of a BlueROV2 Heavy: allocation, limits and lag (docs/actuators.md E11, E12)";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 20.0, tolerance: None, step_size: 0.01 };
    const HAS_STATE: bool = true;
    const EVENT_INDICATORS: usize = 1;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let (heavy, of) = (Thruster::bluerov2_heavy(), |k: usize| k / LAG_STATES + 1);
        let p = Ports {
            tau_cmd: t.input6("tau_cmd", &BODY_FORCE, "Requested force and moment in the body frame"),
            tau: t.output6("tau", &BODY_FORCE, "Force and moment the thrusters produce, B f"),
            thrust: outputs(t, "thrust", Some("N"), |i| format!("Thrust of thruster {}", i + 1)),
            saturated: t.boolean_output(
                "saturated",
                "Any thruster's command at its limit (in model exchange: at the last event)",
            ),
            scale: t.output("scale", None, "alpha: the fraction of tau_cmd commanded (1 when producible)"),
            lag_state: outputs(t, "lag.x", None, |k| {
                format!("Lag state {} of thruster {}", k % 3 + 1, of(k))
            }),
            lag_state_dot: outputs(t, "lag.x_dot", None, |k| format!("Rate of lag.x[{}]", k + 1)),
            position: per_thruster(t, "r", Some("m"), |i| heavy[i].position, "Position, body frame"),
            direction: per_thruster(t, "d", None, |i| heavy[i].direction, "Thrust direction (normalised)"),
            thrust_max: t.real("thrust_max", Some("N"), Limits::T200_16V.max, POSITIVE, "Forward limit"),
            thrust_min: t.real("thrust_min", Some("N"), Limits::T200_16V.min, ANY, "Reverse limit, <= 0"),
            dynamics: t.enumeration(
                "dynamics",
                &THRUST_DYNAMICS,
                ThrustDynamics::FirstOrder,
                "How each thrust follows its command",
            ),
            time_constant: t.real("time_constant", Some("s"), 0.02, POSITIVE, "T of first_order"),
        };
        let all_outputs: Vec<&dyn Port> = [&p.tau as &dyn Port, &p.saturated, &p.scale]
            .into_iter()
            .chain(p.thrust.iter().map(|r| r as &dyn Port))
            .chain(p.lag_state_dot.iter().map(|r| r as &dyn Port))
            .collect();
        for output in all_outputs {
            t.depends_on(output, [&p.tau_cmd as &dyn Port]);
        }
        for (x, x_dot) in p.lag_state.iter().zip(&p.lag_state_dot) {
            t.states(x, x_dot, 1.0);
        }
        p
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        let mut thrusters = Thruster::bluerov2_heavy();
        for (i, thruster) in thrusters.iter_mut().enumerate() {
            let d = Vector3::from_fn(|j, _| values.real(p.direction[i][j]));
            if !(d.norm() > 0.0 && d.norm().is_finite()) {
                return Err(format!(
                    "thruster{}.d must be a non-zero direction, got {:?}",
                    i + 1,
                    d.as_slice()
                ));
            }
            thruster.position = Vector3::from_fn(|j, _| values.real(p.position[i][j]));
            thruster.direction = d / d.norm();
        }
        let limits = Limits { min: values.real(p.thrust_min), max: values.real(p.thrust_max) };
        let dynamics = match values.enumeration(p.dynamics)? {
            ThrustDynamics::None => Dynamics::None,
            ThrustDynamics::FirstOrder => {
                Dynamics::FirstOrder { time_constant: values.real(p.time_constant) }
            }
            ThrustDynamics::VonBenzon => Dynamics::VonBenzon,
        };
        Ok(Self {
            allocator: Allocator::new(&thrusters, limits)?,
            lag: Lag::new(dynamics)?,
            state: [Vector3::zeros(); THRUSTERS],
            last: RefCell::new(None),
        })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        let command = self.allocate(&values.vec6(p.tau_cmd));
        let thrust = self.thrust(&command);
        values.set_vec6(p.tau, &self.allocator.wrench(&thrust));
        for (port, f) in p.thrust.iter().zip(thrust.iter()) {
            values.set_real(*port, *f);
        }
        values.set_boolean(p.saturated, self.allocator.saturated(&command.thrust));
        values.set_real(p.scale, command.scale);
        for (port, x) in p.lag_state.iter().zip(self.state.iter().flat_map(|x| x.iter())) {
            values.set_real(*port, *x);
        }
        Ok(())
    }

    fn derivatives(&self, p: &Ports, values: &Values, _time: f64, x_dot: &mut [f64]) -> Result<(), String> {
        let command = self.allocate(&values.vec6(p.tau_cmd));
        let rates = self
            .state
            .iter()
            .zip(command.thrust.iter())
            .flat_map(|(x, &u)| self.lag.derivative(x, u).data.0[0]);
        for (slot, rate) in x_dot.iter_mut().zip(rates) {
            *slot = rate;
        }
        Ok(())
    }

    /// z = the allocated commands' distance to the nearest limit, shifted by half the
    /// slack away from the value `saturated` holds: it crosses 0 where `saturated` must
    /// change, and a model-exchange master holds `saturated` between those events.
    fn event_indicators(&self, p: &Ports, values: &Values, _time: f64, z: &mut [f64]) -> Result<(), String> {
        let command = self.allocate(&values.vec6(p.tau_cmd));
        z[0] = self.allocator.saturation_indicator(&command.thrust, values.boolean(p.saturated));
        Ok(())
    }

    /// The command allocated at t is held over the step; each lag advances exactly.
    fn step(&mut self, p: &Ports, values: &Values, _time: f64, h: f64) -> Result<(), String> {
        let command = self.allocate(&values.vec6(p.tau_cmd));
        for (x, &u) in self.state.iter_mut().zip(command.thrust.iter()) {
            *x = self.lag.advance(x, u, h);
        }
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        for (slot, value) in x.iter_mut().zip(self.state.iter().flat_map(|s| s.iter())) {
            *slot = *value;
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.restore_state(x)
    }

    fn save_state(&self) -> Vec<f64> {
        let mut saved = Vec::with_capacity(STATES);
        self.save_state_into(&mut saved);
        saved
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.state.iter().flat_map(|x| x.iter().copied()));
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        if saved.len() != STATES || !saved.iter().all(|v| v.is_finite()) {
            return Err(format!("a thrusters state is {STATES} finite numbers, got {saved:?}"));
        }
        for (x, chunk) in self.state.iter_mut().zip(saved.chunks_exact(LAG_STATES)) {
            *x = Vector3::from_column_slice(chunk);
        }
        Ok(())
    }
}

impl Thrusters {
    /// E11 for `tau_cmd`, computed once per request.
    fn allocate(&self, tau_cmd: &Vector6<f64>) -> Allocation {
        let mut last = self.last.borrow_mut();
        match *last {
            Some((tau, allocation)) if tau == *tau_cmd => allocation,
            _ => {
                let allocation = self.allocator.allocate(tau_cmd);
                *last = Some((*tau_cmd, allocation));
                allocation
            }
        }
    }

    /// The thrust after each lag, within the limits: the third-order lag can overshoot a
    /// command that reverses (its impulse response changes sign), the others cannot.
    fn thrust(&self, command: &Allocation) -> Thrusts {
        let limits = self.allocator.limits();
        Thrusts::from_fn(|i, _| limits.clamp(self.lag.thrust(&self.state[i], command.thrust[i])))
    }
}

/// Outputs `name[1..N]`, the i-th (from 0) described by `what(i)`.
fn outputs<const N: usize>(
    t: &mut TableBuilder,
    name: &str,
    unit: Option<&'static str>,
    what: impl Fn(usize) -> String,
) -> [RealRef; N] {
    std::array::from_fn(|i| t.output(&format!("{name}[{}]", i + 1), unit, &what(i)))
}

/// Parameters `thruster<i>.<name>[1..3]`, a body-frame vector per thruster.
fn per_thruster(
    t: &mut TableBuilder,
    name: &str,
    unit: Option<&'static str>,
    start: impl Fn(usize) -> Vector3<f64>,
    what: &str,
) -> [[RealRef; 3]; THRUSTERS] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let what = format!("{what} of thruster {}, {}", i + 1, ["x", "y", "z"][j]);
            t.real(&format!("thruster{}.{name}[{}]", i + 1, j + 1), unit, start(i)[j], ANY, &what)
        })
    })
}
