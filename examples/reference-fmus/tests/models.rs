//! The reference models in the instance a master gets, in-process: BouncingBall's event
//! iteration in model exchange and its undo and FMU state in co-simulation, VanDerPol's
//! directional derivatives against central differences, Feedthrough's typed inputs.

use fmu_shell::{FmuType, Instance, Logger, Model, Slave, Status};
use reference_fmus::{BouncingBall, Feedthrough, VanDerPol};

fn vr<M: Model>(name: &str) -> u32 {
    M::info().by_name(name).unwrap_or_else(|| panic!("{} has no {name}", M::NAME))
}

fn initialized<M: Model>(kind: FmuType) -> Instance<M> {
    let mut fmu = Instance::<M>::of_type(Logger::silent(), kind);
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    fmu.exit_initialization_mode().unwrap();
    fmu
}

/// Explicit Euler with event detection, as the simplest master integrates: the ball
/// bounces where h crosses zero, the states it reports changed are read again.
#[test]
fn bouncing_ball_model_exchange_bounces_at_the_event_and_comes_to_rest() {
    let mut fmu = initialized::<BouncingBall>(FmuType::ModelExchange);
    let (_, first) = fmu.new_discrete_states().unwrap();
    assert!(!first.states_changed, "no bounce at the start, 1 m up");
    fmu.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx, mut z) = ([0.0; 2], [0.0; 2], [0.0]);
    fmu.get_continuous_states(&mut x).unwrap();
    assert_eq!(x, [1.0, 0.0]);
    let (dt, mut time, mut bounces, mut before) = (1e-5, 0.0, Vec::new(), 1.0);
    while time < 3.0 {
        fmu.get_derivatives(&mut dx).unwrap();
        time += dt;
        x = [x[0] + dt * dx[0], x[1] + dt * dx[1]];
        fmu.set_time(time).unwrap();
        fmu.set_continuous_states(&x).unwrap();
        fmu.get_event_indicators(&mut z).unwrap();
        if before > 0.0 && z[0] <= 0.0 {
            let v = x[1];
            fmu.enter_event_mode().unwrap();
            let (status, update) = fmu.new_discrete_states().unwrap();
            assert_eq!(status, Status::Ok);
            assert!(update.states_changed && update.terminate.is_none());
            fmu.get_continuous_states(&mut x).unwrap();
            assert!(x[0] > 0.0 && x[1] >= 0.0 && (x[1] == 0.0 || (x[1] + 0.7 * v).abs() < 1e-12));
            bounces.push(time);
            fmu.enter_continuous_time_mode().unwrap();
            fmu.get_event_indicators(&mut z).unwrap();
        }
        before = z[0];
    }
    assert_eq!(bounces.len(), 11);
    assert!((bounces[0] - (2.0 / 9.81_f64).sqrt()).abs() < 1e-4);
    assert_eq!(x[1], 0.0, "at rest");
    let mut nominals = [0.0; 2];
    fmu.get_nominals_of_continuous_states(&mut nominals).unwrap();
    assert_eq!(nominals, [1.0, 1.0]);
}

#[test]
fn bouncing_ball_steps_of_any_size_agree_and_its_state_round_trips() {
    let h = vr::<BouncingBall>("h");
    let mut coarse = initialized::<BouncingBall>(FmuType::CoSimulation);
    let mut fine = initialized::<BouncingBall>(FmuType::CoSimulation);
    coarse.do_step(0.0, 1.3).unwrap();
    for i in 0..130 {
        fine.do_step(i as f64 * 0.01, 0.01).unwrap();
    }
    let (mut a, mut b) = ([0.0], [0.0]);
    coarse.get_real(&[h], &mut a).unwrap();
    fine.get_real(&[h], &mut b).unwrap();
    assert!((a[0] - b[0]).abs() < 1e-12, "{a:?} {b:?}");
    // The state at 1.3 s, serialized and put back after more steps.
    let saved = coarse.get_fmu_state().unwrap();
    let bytes = coarse.serialize_fmu_state(saved.as_ref()).unwrap();
    coarse.do_step(1.3, 0.5).unwrap();
    let state = coarse.deserialize_fmu_state(&bytes).unwrap();
    coarse.set_fmu_state(state.as_ref()).unwrap();
    coarse.get_real(&[h], &mut b).unwrap();
    assert_eq!(a, b);
    assert!(fine.deserialize_fmu_state(&bytes).is_ok(), "an instance of the same model takes it");
    let other = initialized::<VanDerPol>(FmuType::CoSimulation);
    assert!(other.deserialize_fmu_state(&bytes).is_err(), "another model's state is refused");
}

#[test]
fn van_der_pol_directional_derivatives_match_central_differences() {
    let mut fmu = initialized::<VanDerPol>(FmuType::ModelExchange);
    fmu.enter_continuous_time_mode().unwrap();
    let unknown = [vr::<VanDerPol>("der(x0)"), vr::<VanDerPol>("der(x1)")];
    let known = [vr::<VanDerPol>("x0"), vr::<VanDerPol>("x1")];
    for x in [[2.0, 0.0], [0.3, -1.7], [-2.5, 2.25]] {
        let mut f = |x: [f64; 2]| {
            fmu.set_continuous_states(&x).unwrap();
            let mut dx = [0.0; 2];
            fmu.get_derivatives(&mut dx).unwrap();
            dx
        };
        let mut columns = [[0.0; 2]; 2];
        for (j, column) in columns.iter_mut().enumerate() {
            let (mut up, mut down) = (x, x);
            up[j] += 1e-6;
            down[j] -= 1e-6;
            let (a, b) = (f(up), f(down));
            *column = [(a[0] - b[0]) / 2e-6, (a[1] - b[1]) / 2e-6];
        }
        fmu.set_continuous_states(&x).unwrap();
        for (j, column) in columns.iter().enumerate() {
            let mut out = [0.0; 2];
            fmu.directional_derivative(&unknown, &[known[j]], &[1.0], &mut out).unwrap();
            for i in 0..2 {
                assert!(
                    (out[i] - column[i]).abs() < 1e-7 * column[i].abs().max(1.0),
                    "{x:?}: {out:?} {column:?}"
                );
            }
        }
    }
    let mut out = [0.0; 2];
    let refused =
        fmu.directional_derivative(&unknown, &[vr::<VanDerPol>("mu")], &[1.0], &mut out).unwrap_err();
    assert!(refused.message.contains("not a Real input or a continuous state"), "{}", refused.message);
}

#[test]
fn feedthrough_checks_its_typed_inputs() {
    let mut fmu = initialized::<Feedthrough>(FmuType::CoSimulation);
    let (int_in, int_out) = (vr::<Feedthrough>("Int32_input"), vr::<Feedthrough>("Int32_output"));
    let (enum_in, enum_out) =
        (vr::<Feedthrough>("Enumeration_input"), vr::<Feedthrough>("Enumeration_output"));
    let (bool_in, bool_out) = (vr::<Feedthrough>("Boolean_input"), vr::<Feedthrough>("Boolean_output"));
    fmu.set_integer(&[int_in, enum_in], &[i32::MIN, 2]).unwrap();
    fmu.set_boolean(&[bool_in], &[1]).unwrap();
    let (mut ints, mut bools) = ([0; 2], [0]);
    fmu.get_integer(&[int_out, enum_out], &mut ints).unwrap();
    fmu.get_boolean(&[bool_out], &mut bools).unwrap();
    assert_eq!((ints, bools), ([i32::MIN, 2], [1]));
    // No item 3; a set of several values that holds one refused value changes none.
    let refused = fmu.set_integer(&[int_in, enum_in], &[5, 3]).unwrap_err();
    assert!(refused.message.contains("not an item of Option"), "{}", refused.message);
    fmu.get_integer(&[int_out, enum_out], &mut ints).unwrap();
    assert_eq!(ints, [i32::MIN, 2]);
    // Outputs are not set; a Real input is not an Integer.
    assert!(fmu.set_integer(&[int_out], &[1]).is_err());
    assert!(fmu.set_real(&[int_in], &[1.0]).is_err());
    // In model exchange the discrete inputs change at events, not in continuous time.
    let mut me = initialized::<Feedthrough>(FmuType::ModelExchange);
    me.set_integer(&[int_in], &[9]).unwrap();
    me.enter_continuous_time_mode().unwrap();
    assert!(me.set_integer(&[int_in], &[10]).is_err());
    me.set_real(&[vr::<Feedthrough>("Float64_continuous_input")], &[1.25]).unwrap();
}
