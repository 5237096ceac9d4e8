//! The packaged FMI 3.0 FMUs (array and scalar form) loaded and stepped through the `fmi`
//! crate's FMI 3.0 import: the plant with constant thrust gives bit for bit what the same
//! plant gives through the FMI 2.0 interface, every FMU steps with finite outputs, and
//! instances of every FMU run in threads at once as they run alone.

mod common;

use common::Sim;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::{AbstractVariableTrait, Causality};
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use rov_fmu::models::RovPlant;

const FORMS: [&str; 2] = ["fmi3", "fmi3-scalar"];

fn import(form: &str, model: &str) -> Fmi3Import {
    let path = common::fmu_dir().join(form).join(format!("{model}.fmu"));
    fmi::import::from_path(&path).unwrap_or_else(|e| panic!("import {}: {e}", path.display()))
}

/// The value references of a port: one array variable, or six scalars `name[1]`….
fn port(import: &Fmi3Import, name: &str) -> Vec<u32> {
    let variables = import.model_description().model_variables.float64();
    let vr = |n: &str| variables.iter().find(|v| v.name() == n).map(|v| v.value_reference());
    match vr(name) {
        Some(array) => vec![array],
        None => {
            (1..=6).map(|i| vr(&format!("{name}[{i}]")).unwrap_or_else(|| panic!("no {name}[{i}]"))).collect()
        }
    }
}

#[test]
fn fmi3_plant_matches_fmi2_bit_for_bit() {
    let thrust = [20.0, -5.0, 8.0, 0.05, -0.05, 0.02];
    let h = 0.1;
    let mut reference = Sim::new::<RovPlant>();
    reference.initialize(0.0);
    reference.set6("tau", &thrust);
    let mut expected = Vec::new();
    for k in 0..100 {
        reference.step(k as f64 * h, h);
        expected.push((reference.get6("eta"), reference.get6("nu")));
    }
    for form in FORMS {
        let import = import(form, "RovPlant");
        assert_eq!(import.model_description().fmi_version, "3.0");
        let mut fmu = import.instantiate_cs("plant3", false, true, false, false, &[]).expect("instantiate");
        let (tau, eta, nu) = (port(&import, "tau"), port(&import, "eta"), port(&import, "nu"));
        fmu.enter_initialization_mode(None, 0.0, None).unwrap();
        fmu.exit_initialization_mode().unwrap();
        fmu.set_float64(&tau, &thrust).unwrap();
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        for (k, (eta_expected, nu_expected)) in expected.iter().enumerate() {
            let t = k as f64 * h;
            fmu.do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut last).unwrap();
            assert!(!event && !terminate && !early);
            assert_eq!(last, t + h);
            let (mut eta_now, mut nu_now) = ([0.0; 6], [0.0; 6]);
            fmu.get_float64(&eta, &mut eta_now).unwrap();
            fmu.get_float64(&nu, &mut nu_now).unwrap();
            assert_eq!((&eta_now, &nu_now), (eta_expected, nu_expected), "{form} at t = {}", t + h);
        }
        assert!(expected[99].0[0] > 0.1, "the thrust moves the vehicle");
        fmu.terminate().unwrap();
    }
}

#[test]
fn every_fmi3_fmu_steps_with_finite_outputs() {
    for form in FORMS {
        for entry in rov_fmu::catalogue() {
            let model = (entry.info)().model_identifier;
            let import = import(form, model);
            let outputs: Vec<(u32, usize)> = import
                .model_description()
                .model_variables
                .float64()
                .iter()
                .filter(|v| v.causality() == Causality::Output)
                .map(|v| {
                    let len =
                        v.dimensions.iter().map(|d| d.as_fixed().unwrap_or(1) as usize).product::<usize>();
                    (v.value_reference(), len.max(1))
                })
                .collect();
            assert!(!outputs.is_empty(), "{form}/{model}");
            let mut fmu = import.instantiate_cs("each", false, true, false, false, &[]).expect("instantiate");
            fmu.enter_initialization_mode(None, 0.0, None).unwrap();
            fmu.exit_initialization_mode().unwrap();
            let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
            for k in 0..20 {
                fmu.do_step(k as f64 * 0.1, 0.1, true, &mut event, &mut terminate, &mut early, &mut last)
                    .unwrap();
                for &(vr, len) in &outputs {
                    let mut values = vec![f64::NAN; len];
                    fmu.get_float64(&[vr], &mut values).unwrap();
                    assert!(values.iter().all(|x| x.is_finite()), "{form}/{model}: {vr} = {values:?}");
                }
            }
            fmu.terminate().unwrap();
        }
    }
}

/// The Float64 variables of `causality` as (value reference, number of elements).
fn float64s(import: &Fmi3Import, causality: Causality) -> Vec<(u32, usize)> {
    import
        .model_description()
        .model_variables
        .float64()
        .iter()
        .filter(|v| v.causality() == causality)
        .map(|v| {
            let len = v.dimensions.iter().map(|d| d.as_fixed().unwrap_or(1) as usize).product::<usize>();
            (v.value_reference(), len.max(1))
        })
        .collect()
}

/// One run of instance `k` of an FMI 3.0 FMU: its own start time and inputs, then every
/// Float64 input, output and parameter at the end, as bits.
fn run_instance(import: &Fmi3Import, k: usize) -> Vec<u64> {
    let mut fmu = import.instantiate_cs(&format!("thread-{k}"), false, false, false, false, &[]).unwrap();
    let start = 0.37 * k as f64;
    let h = 0.05;
    fmu.enter_initialization_mode(None, start, None).unwrap();
    fmu.exit_initialization_mode().unwrap();
    for (i, (vr, len)) in float64s(import, Causality::Input).into_iter().enumerate() {
        let drive: Vec<f64> = (0..len).map(|j| 0.5 + 0.1 * k as f64 + 0.01 * (i + j) as f64).collect();
        fmu.set_float64(&[vr], &drive).unwrap();
    }
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let mut t = start;
    for _ in 0..80 {
        fmu.do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut last).unwrap();
        t += h;
    }
    let mut bits = Vec::new();
    let read = [Causality::Input, Causality::Output, Causality::Parameter];
    for (vr, len) in read.into_iter().flat_map(|c| float64s(import, c)) {
        let mut values = vec![0.0; len];
        fmu.get_float64(&[vr], &mut values).unwrap();
        bits.extend(values.iter().map(|x| x.to_bits()));
    }
    fmu.terminate().unwrap();
    bits
}

/// Every FMU of the catalogue (FMI 3.0, arrays), four instances each, all in threads at
/// once: each gives bit for bit what it gives alone.
#[test]
fn fmi3_instances_in_threads_match_sequential_runs() {
    const PER_MODEL: usize = 4;
    let models: Vec<&str> =
        rov_fmu::catalogue().iter().map(|entry| (entry.info)().model_identifier).collect();
    let imports: Vec<Fmi3Import> = models.iter().map(|m| import("fmi3", m)).collect();
    let sequential: Vec<Vec<u64>> =
        imports.iter().flat_map(|import| (0..PER_MODEL).map(move |k| run_instance(import, k))).collect();
    let threaded: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = imports
            .iter()
            .flat_map(|import| (0..PER_MODEL).map(move |k| (import, k)))
            .map(|(import, k)| s.spawn(move || run_instance(import, k)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (i, (a, b)) in sequential.iter().zip(&threaded).enumerate() {
        assert_eq!(a, b, "{} instance {}", models[i / PER_MODEL], i % PER_MODEL);
    }
    // Every model's runs differ from the other models' (so each library ran its own model).
    let first_runs: std::collections::BTreeSet<_> = sequential.chunks(PER_MODEL).map(|r| &r[0]).collect();
    assert_eq!(first_runs.len(), models.len());
}
