//! In model exchange a discrete output changes at events only (FMI 2.0 §3.1): the
//! Thrusters' `saturated` holds its value in continuous-time mode, its event indicator
//! changes sign where it would change, and the next event gives the new value. In
//! co-simulation it follows the inputs at once.

use rov_fmu::fmi::{FmuType, Instance, Logger, Model, Slave};
use rov_fmu::models::Thrusters;

fn vr(name: &str) -> u32 {
    Thrusters::info().by_name(name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn tau_cmd() -> Vec<u32> {
    (1..=6).map(|i| vr(&format!("tau_cmd[{i}]"))).collect()
}

/// A heave request of `z` N, within the limits for small `z` and far beyond them for large.
fn request(instance: &mut Instance<Thrusters>, z: f64) {
    instance.set_real(&tau_cmd(), &[0.0, 0.0, z, 0.0, 0.0, 0.0]).unwrap();
}

fn saturated(instance: &mut Instance<Thrusters>) -> bool {
    let mut out = [0];
    instance.get_boolean(&[vr("saturated")], &mut out).unwrap();
    out[0] != 0
}

fn indicator(instance: &mut Instance<Thrusters>) -> f64 {
    let mut z = [0.0];
    instance.get_event_indicators(&mut z).unwrap();
    z[0]
}

fn event(instance: &mut Instance<Thrusters>) {
    instance.enter_event_mode().unwrap();
    instance.new_discrete_states().unwrap();
    instance.enter_continuous_time_mode().unwrap();
}

#[test]
fn saturated_changes_at_events_only_in_model_exchange() {
    let mut me = Instance::<Thrusters>::of_type(Logger::silent(), FmuType::ModelExchange);
    me.setup_experiment(None, 0.0, None).unwrap();
    me.enter_initialization_mode().unwrap();
    request(&mut me, 10.0);
    me.exit_initialization_mode().unwrap();
    me.new_discrete_states().unwrap();
    me.enter_continuous_time_mode().unwrap();
    assert!(!saturated(&mut me));
    assert!(indicator(&mut me) > 0.0);

    // Beyond the limits between events: the indicator says so, the output waits.
    request(&mut me, 1000.0);
    me.set_time(0.5).unwrap();
    assert!(indicator(&mut me) <= 0.0);
    assert!(!saturated(&mut me), "saturated changed without an event");
    event(&mut me);
    assert!(saturated(&mut me), "the event did not give saturated its new value");

    // And back within the limits: held until the next event.
    request(&mut me, 10.0);
    assert!(indicator(&mut me) > 0.0);
    assert!(saturated(&mut me), "saturated changed without an event");
    event(&mut me);
    assert!(!saturated(&mut me));
}

#[test]
fn saturated_follows_the_inputs_in_co_simulation() {
    let mut cs = Instance::<Thrusters>::new(Logger::silent());
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    request(&mut cs, 10.0);
    cs.exit_initialization_mode().unwrap();
    assert!(!saturated(&mut cs));
    request(&mut cs, 1000.0);
    assert!(saturated(&mut cs));
    cs.do_step(0.0, 0.01).unwrap();
    assert!(saturated(&mut cs));
    request(&mut cs, 10.0);
    assert!(!saturated(&mut cs));
}

#[test]
fn the_indicator_is_nonpositive_exactly_when_saturated() {
    // Across heave requests from within to beyond the limits, in co-simulation where the
    // output is evaluated at once: the sign of z and the output agree.
    let mut cs = Instance::<Thrusters>::new(Logger::silent());
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut changes = 0;
    let mut last = false;
    for k in 0..=400 {
        let z = -400.0 + 2.0 * k as f64;
        request(&mut cs, z);
        let mut indicator = [0.0];
        cs.event_indicator_values(&mut indicator).unwrap();
        let now = saturated(&mut cs);
        assert_eq!(indicator[0] <= 0.0, now, "heave {z} N: z = {}", indicator[0]);
        changes += usize::from(now != last && k > 0);
        last = now;
    }
    assert_eq!(changes, 2, "saturated in reverse, then not, then in forward heave");
}
