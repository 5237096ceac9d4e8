//! The state derivatives reach a master two ways from one `Model::derivatives`:
//! fmi2GetDerivatives writes them straight into the master's array, fmi2GetReal of the
//! derivative variables reads them through the instance's store. Both must give the same
//! values, bit for bit, at every point a master moves to: new states, new inputs, in any
//! order of reads.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rov_fmu::fmi::variables::{Causality, Kind};
use rov_fmu::fmi::{FmuType, Instance, Logger, Model, Slave};
use rov_fmu::models::{RovPlant, Thrusters};

fn model_exchange<M: Model>() -> Instance<M> {
    let mut instance = Instance::<M>::of_type(Logger::silent(), FmuType::ModelExchange);
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    instance.new_discrete_states().unwrap();
    instance.enter_continuous_time_mode().unwrap();
    instance
}

fn same_bits(a: &[f64], b: &[f64], context: &str) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(a), bits(b), "{context}: {a:?} vs {b:?}");
}

/// Moves the instance through random states and inputs (each within `state_spread` and
/// `input_spread` of zero) and compares the two ways of reading the derivatives.
fn both_ways_agree<M: Model>(state_spread: f64, input_spread: f64) {
    let info = M::info();
    let mut rng = StdRng::seed_from_u64(7);
    let mut instance = model_exchange::<M>();
    let inputs: Vec<u32> = (0..)
        .zip(&info.variables)
        .filter(|(_, v)| v.causality == Causality::Input && matches!(v.kind, Kind::Real { .. }))
        .map(|(vr, _)| vr)
        .collect();
    let derivatives = &info.derivatives;
    let nx = info.states.len();
    assert!(nx > 0, "{} has no states", info.model_name);
    let mut x = vec![0.0; nx];
    let (mut direct, mut through_store) = (vec![0.0; nx], vec![0.0; nx]);
    for point in 0..200 {
        let context = format!("{}, point {point}", info.model_name);
        if point % 3 == 0 {
            let u: Vec<f64> = inputs.iter().map(|_| rng.random_range(-input_spread..input_spread)).collect();
            instance.set_real(&inputs, &u).unwrap();
        }
        x.iter_mut().for_each(|v| *v = rng.random_range(-state_spread..state_spread));
        instance.set_continuous_states(&x).unwrap();
        // Read first through the store on odd points, first directly on even ones: neither
        // may depend on the other having run.
        if point % 2 == 1 {
            instance.get_real(derivatives, &mut through_store).unwrap();
            instance.get_derivatives(&mut direct).unwrap();
        } else {
            instance.get_derivatives(&mut direct).unwrap();
            instance.get_real(derivatives, &mut through_store).unwrap();
        }
        same_bits(&direct, &through_store, &context);
        // One derivative on its own, read again: the store has it in the right place.
        let k = rng.random_range(0..nx);
        let mut one = [0.0];
        instance.get_real(&derivatives[k..=k], &mut one).unwrap();
        same_bits(&one, &direct[k..=k], &format!("{context}, derivative {k} alone"));
        // The derivatives belong to the new state, not the last one read.
        let mut again = vec![0.0; nx];
        instance.get_derivatives(&mut again).unwrap();
        same_bits(&again, &direct, &format!("{context}, read twice"));
    }
}

#[test]
fn plant_derivatives_are_one_in_both_reads() {
    // Attitudes up to 0.5 rad stay clear of the pitch limit.
    both_ways_agree::<RovPlant>(0.5, 30.0);
}

#[test]
fn thrusters_derivatives_are_one_in_both_reads() {
    both_ways_agree::<Thrusters>(20.0, 60.0);
}

#[test]
fn a_moved_state_moves_the_stored_derivatives() {
    let mut plant = model_exchange::<RovPlant>();
    let derivatives = &RovPlant::info().derivatives;
    let mut x = [0.0; 12];
    x[6] = 0.5; // surge: damping gives a non-zero u̇
    plant.set_continuous_states(&x).unwrap();
    let mut before = [0.0; 12];
    plant.get_real(derivatives, &mut before).unwrap();
    x[6] = 1.0;
    plant.set_continuous_states(&x).unwrap();
    let (mut after, mut direct) = ([0.0; 12], [0.0; 12]);
    plant.get_real(derivatives, &mut after).unwrap();
    plant.get_derivatives(&mut direct).unwrap();
    assert_ne!(before[6], after[6], "u̇ must follow u");
    same_bits(&after, &direct, "after the move");
}
