//! The guarantees the FMI shell gives every FMU of the catalogue, present and future,
//! checked through the C ABI of the built library: every call returns after a bounded
//! amount of work, no non-finite value is ever reported with fmi2OK, declared bounds are
//! enforced with a log line that names them, and a blank instance name is refused.

mod common;

use std::time::{Duration, Instant};

use common::raw::{take_log, Raw, DISCARD, ERROR, OK};
use fmi_sys::fmi2 as sys;
use rov_fmu::fmi::variables::{Causality, Kind, ModelInfo};

fn catalogue() -> impl Iterator<Item = &'static ModelInfo> {
    rov_fmu::catalogue().iter().map(|entry| (entry.info)())
}

fn where_(info: &ModelInfo, pick: impl Fn(Causality, &Kind) -> bool) -> Vec<u32> {
    (0..).zip(&info.variables).filter(|(_, v)| pick(v.causality, &v.kind)).map(|(vr, _)| vr).collect()
}

/// The Real outputs (a Boolean output cannot be non-finite).
fn outputs(info: &ModelInfo) -> Vec<u32> {
    where_(info, |c, k| c == Causality::Output && matches!(k, Kind::Real { .. }))
}

/// Reads every Real output: either fmi2OK with finite values, or fmi2Error. Returns the
/// values read, if any.
fn read_outputs_checked(raw: &Raw, context: &str) -> Option<Vec<f64>> {
    let vrs = outputs(raw.info);
    let mut values = vec![0.0; vrs.len()];
    let status = unsafe { raw.lib.fmi2GetReal(raw.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
    match status {
        OK => {
            for (vr, x) in vrs.iter().zip(&values) {
                assert!(
                    x.is_finite(),
                    "{context}: {} = {x} reported with fmi2OK",
                    raw.info.variables[*vr as usize].name
                );
            }
            Some(values)
        }
        ERROR => {
            let log = raw.take_log();
            assert!(
                log.iter().any(|m| m.contains("cannot evaluate outputs")
                    || m.contains("cannot evaluate the derivatives")),
                "{context}: fmi2Error without a reason: {log:?}"
            );
            None
        }
        other => panic!("{context}: fmi2GetReal returned {other}"),
    }
}

fn last_successful_time(raw: &Raw) -> f64 {
    let mut t = f64::NAN;
    let status =
        unsafe { raw.lib.fmi2GetRealStatus(raw.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
    assert_eq!(status, OK);
    t
}

/// One doStep from t = 0 that must end quickly: completed, or discarded with a log line
/// and the state at t = 0 kept.
fn bounded_step(raw: &Raw, h: f64, what: &str) {
    let before = read_outputs_checked(raw, what);
    let started = Instant::now();
    let status = raw.step(0.0, h);
    let took = started.elapsed();
    // A generous limit for a call that takes microseconds: what it catches is a step
    // that does not return.
    assert!(took < Duration::from_secs(1), "{what}: a doStep of {h} s took {took:?}");
    match status {
        OK => {
            assert_eq!(last_successful_time(raw), h);
            read_outputs_checked(raw, what);
        }
        DISCARD => {
            let log = raw.take_log();
            assert!(
                log.iter().any(|m| m.contains("discarded")),
                "{what}: no log line for the discarded step: {log:?}"
            );
            assert_eq!(last_successful_time(raw), 0.0, "{what}: time moved");
            assert_eq!(read_outputs_checked(raw, what), before, "{what}: the state changed");
        }
        other => panic!("{what}: doStep of {h} s returned {other}"),
    }
}

#[test]
fn every_step_of_any_length_returns_after_bounded_work() {
    for info in catalogue() {
        for h in [1e9, 1e300, f64::MAX] {
            let name = format!("{}-long-{h:e}", info.model_name);
            let raw = Raw::of(info, &name).initialize();
            bounded_step(&raw, h, &name);
        }
    }
    // A step that makes the adaptive integrator shrink: a stiff vehicle (linear surge
    // damping 1e12 N s/m on 13.5 kg) moving at 1 m/s.
    let raw = Raw::new("plant-stiff");
    unsafe {
        assert_eq!(raw.lib.fmi2SetupExperiment(raw.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(raw.lib.fmi2EnterInitializationMode(raw.c), OK);
    }
    assert_eq!(raw.set("D_L[1]", 1e12), OK);
    assert_eq!(raw.set("nu0[1]", 1.0), OK);
    assert_eq!(unsafe { raw.lib.fmi2ExitInitializationMode(raw.c) }, OK);
    bounded_step(&raw, 10.0, "plant-stiff");
}

#[test]
fn huge_inputs_and_parameters_never_give_non_finite_values_with_ok() {
    let mut cases = 0;
    let mut refused_at_set = 0;
    let mut refused_at_initialization = 0;
    let mut discarded_steps = 0;
    for info in catalogue() {
        let targets = where_(info, |c, k| {
            matches!(k, Kind::Real { .. }) && matches!(c, Causality::Input | Causality::Parameter)
        });
        let h = info.default_experiment.step_size;
        for vr in targets {
            for value in [1e308, -1e308] {
                cases += 1;
                let variable = &info.variables[vr as usize].name;
                let what = format!("{} {variable} = {value:e}", info.model_name);
                let raw = Raw::of(info, &format!("{}-huge-{vr}-{value:e}", info.model_name));
                unsafe {
                    assert_eq!(raw.lib.fmi2SetupExperiment(raw.c, 0, 0.0, 0.0, 0, 0.0), OK);
                    assert_eq!(raw.lib.fmi2EnterInitializationMode(raw.c), OK);
                }
                match unsafe { raw.lib.fmi2SetReal(raw.c, &vr, 1, &value) } {
                    OK => {}
                    ERROR => {
                        refused_at_set += 1;
                        continue;
                    }
                    other => panic!("{what}: fmi2SetReal returned {other}"),
                }
                match unsafe { raw.lib.fmi2ExitInitializationMode(raw.c) } {
                    OK => {}
                    ERROR => {
                        refused_at_initialization += 1;
                        assert!(!raw.take_log().is_empty(), "{what}: refused without a reason");
                        continue;
                    }
                    other => panic!("{what}: fmi2ExitInitializationMode returned {other}"),
                }
                read_outputs_checked(&raw, &what);
                let mut t = 0.0;
                for _ in 0..3 {
                    match raw.step(t, h) {
                        OK => t += h,
                        DISCARD => {
                            discarded_steps += 1;
                            break;
                        }
                        other => panic!("{what}: doStep returned {other}"),
                    }
                    read_outputs_checked(&raw, &what);
                }
            }
        }
    }
    println!(
        "{cases} cases: {refused_at_set} refused when set, {refused_at_initialization} at \
         initialization, {discarded_steps} steps discarded, the rest ran; no non-finite \
         value reported with fmi2OK"
    );
    assert!(cases > 500);
}

#[test]
fn values_outside_the_declared_bounds_are_refused_naming_the_bound() {
    let mut checked = 0;
    for info in catalogue() {
        for (vr, v) in (0..).zip(&info.variables) {
            let outside = match (v.bounds.min, v.bounds.max) {
                (Some(min), _) if min > f64::MIN => {
                    if min == f64::MIN_POSITIVE {
                        0.0
                    } else {
                        min - 1.0
                    }
                }
                (_, Some(max)) => max + 1.0,
                _ => continue,
            };
            if !matches!(v.kind, Kind::Real { .. }) {
                continue;
            }
            let raw = Raw::of(info, &format!("{}-bound-{vr}", info.model_name));
            let status = unsafe { raw.lib.fmi2SetReal(raw.c, &vr, 1, &outside) };
            assert_eq!(status, ERROR, "{} = {outside} accepted", v.name);
            let log = raw.take_log();
            assert!(
                log.iter().any(|m| m.contains(&v.name) && (m.contains("min =") || m.contains("max ="))),
                "{}: no log line naming the bound: {log:?}",
                v.name
            );
            checked += 1;
        }
    }
    assert!(checked > 50, "only {checked} bounded variables");
}

#[test]
fn empty_or_blank_instance_names_are_refused() {
    for info in catalogue() {
        for name in ["", "   ", "\t"] {
            let c = Raw::instantiate(info, name);
            assert!(c.is_null(), "{}: instance named {name:?}", info.model_name);
            assert!(
                take_log(name).iter().any(|m| m.contains("instanceName must not be empty or blank")),
                "{}: no log line for {name:?}",
                info.model_name
            );
        }
    }
}
