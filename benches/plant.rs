//! RovPlant cost: the bare right-hand side (E1–E6) against one 0.1 s doStep through the
//! C ABI of the real shared library, side by side in one run, with medians.
//!
//!     cargo bench --bench plant

#[path = "../tests/common/mod.rs"]
mod common;

mod timing;
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicU64, Ordering};

use fmi_sys::fmi2 as sys;
use nalgebra::Vector6;
use rov_fmu::fmi::{Instance, Logger, Model, Slave};
use rov_fmu::models::RovPlant;
use rov_fmu::physics::{PlantState, StateParts, Vehicle, VehicleModel};
use timing::{median_ns, paired_ns};

/// Counts heap allocations of this process (the in-process model, not the loaded .so).
struct Counting;
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn main() {
    let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
    let x = PlantState::from_parts(
        &Vector6::new(-2.0, 8.0, -2.0, 0.1, -0.05, 0.3),
        &Vector6::new(0.3, -0.1, 0.2, 0.05, -0.04, 0.1),
    );
    let tau = Vector6::new(20.0, -5.0, 8.0, 0.05, -0.05, 0.02);
    // The bare right-hand side at a new state every call, as a solver (and the
    // model-exchange calls below) asks for it.
    let bare_rhs = || {
        let (model, tau, mut x) = (&model, &tau, x);
        move || {
            x.iter_mut().for_each(|v| *v += 1e-9);
            black_box(model.state_derivative(black_box(&x), black_box(tau)).unwrap());
        }
    };
    let rhs_ns = median_ns(31, 20_000, bare_rhs());

    // Evaluations per 0.1 s step and allocations per step, from the in-process model.
    let mut plant = Instance::<RovPlant>::new(Logger::silent());
    plant.setup_experiment(None, 0.0, None).unwrap();
    plant.enter_initialization_mode().unwrap();
    plant.exit_initialization_mode().unwrap();
    let tau_vrs: Vec<u32> =
        (1..=6).map(|i| RovPlant::info().by_name(&format!("tau[{i}]")).unwrap()).collect();
    let eta_vrs: Vec<u32> =
        (1..=6).map(|i| RovPlant::info().by_name(&format!("eta[{i}]")).unwrap()).collect();
    plant.set_real(&tau_vrs, tau.as_slice()).unwrap();
    plant.do_step(0.0, 0.1).unwrap();
    let evaluations_before = rhs_count(&plant);
    let allocations_before = ALLOCATIONS.load(Ordering::Relaxed);
    let mut out = [0.0; 6];
    let steps = 100;
    for k in 1..=steps {
        plant.set_real(&tau_vrs, tau.as_slice()).unwrap();
        plant.do_step(k as f64 * 0.1, 0.1).unwrap();
        plant.get_real(&eta_vrs, &mut out).unwrap();
    }
    let allocations = (ALLOCATIONS.load(Ordering::Relaxed) - allocations_before) as f64 / steps as f64;
    let evaluations = (rhs_count(&plant) - evaluations_before) as f64 / steps as f64;

    // One doStep of 0.1 s through the C ABI of the shared library.
    // The release library as the tests load it (built by fmu-build on first use), here
    // without a logger callback.
    let lib = common::raw::library();
    let c = common::raw::Raw::instantiate_silent(RovPlant::info(), sys::fmi2Type_fmi2CoSimulation);
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(lib.fmi2EnterInitializationMode(c), 0);
        assert_eq!(lib.fmi2ExitInitializationMode(c), 0);
        assert_eq!(lib.fmi2SetReal(c, tau_vrs.as_ptr(), 6, tau.as_ptr()), 0);
    }
    let mut t = 0.0;
    let mut k = 0u64;
    // Paired with the bare right-hand side, so that the cost per evaluation compares
    // across runs on a machine whose speed comes and goes.
    let (rhs_step_ns, step_ns, step_ratio) = paired_ns(
        31,
        (20_000, bare_rhs()),
        (200, || {
            let status = unsafe { lib.fmi2DoStep(c, t, 0.1, 1) };
            assert_eq!(status, 0);
            k += 1;
            t = k as f64 * 0.1;
        }),
    );
    unsafe { lib.fmi2FreeInstance(c) };

    // Model exchange: what a master's solver pays per right-hand side (set the state, get
    // the derivatives) and for the full 12 x 18 Jacobian [df/dx df/dtau] at a new state
    // through 18 fmi2GetDirectionalDerivative calls.
    let me = common::raw::Raw::instantiate_silent(RovPlant::info(), sys::fmi2Type_fmi2ModelExchange);
    let mut event_info = sys::fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(me, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(lib.fmi2EnterInitializationMode(me), 0);
        assert_eq!(lib.fmi2ExitInitializationMode(me), 0);
        assert_eq!(lib.fmi2NewDiscreteStates(me, &mut event_info), 0);
        assert_eq!(lib.fmi2EnterContinuousTimeMode(me), 0);
        assert_eq!(lib.fmi2SetReal(me, tau_vrs.as_ptr(), 6, tau.as_ptr()), 0);
    }
    let mut states = [0.0; 12];
    states.copy_from_slice(x.as_slice());
    let mut derivatives = [0.0; 12];
    let (rhs_me_ns, derivatives_ns, derivatives_ratio) = paired_ns(
        31,
        (20_000, bare_rhs()),
        (20_000, || unsafe {
            // A new state every call, as a solver gives: every component moves.
            states.iter_mut().for_each(|x| *x += 1e-9);
            assert_eq!(lib.fmi2SetContinuousStates(me, states.as_ptr(), 12), 0);
            assert_eq!(lib.fmi2GetDerivatives(me, derivatives.as_mut_ptr(), 12), 0);
        }),
    );
    let name = |n: &str| RovPlant::info().by_name(n).unwrap();
    let refs = |ports: [&str; 2]| -> Vec<u32> {
        ports.iter().flat_map(|p| (1..=6).map(move |i| format!("{p}[{i}]"))).map(|n| name(&n)).collect()
    };
    let (state_vrs, derivative_vrs) = (refs(["eta", "nu"]), refs(["eta_dot", "nu_dot"]));
    let knowns: Vec<u32> = state_vrs.iter().chain(&tau_vrs).copied().collect();
    let mut column = [0.0; 12];
    let (rhs_jacobian_ns, jacobian_ns, jacobian_ratio) = paired_ns(
        31,
        (20_000, bare_rhs()),
        (2_000, || {
            // A new point every time, as a master linearising along a trajectory asks.
            states.iter_mut().for_each(|x| *x += 1e-9);
            assert_eq!(unsafe { lib.fmi2SetContinuousStates(me, states.as_ptr(), 12) }, 0);
            for known in &knowns {
                let status = unsafe {
                    lib.fmi2GetDirectionalDerivative(
                        me,
                        derivative_vrs.as_ptr(),
                        12,
                        known,
                        1,
                        &1.0,
                        column.as_mut_ptr(),
                    )
                };
                assert_eq!(status, 0);
                black_box(&column);
            }
        }),
    );
    unsafe { lib.fmi2FreeInstance(me) };

    let ratio = step_ratio / evaluations;
    println!();
    println!("| measurement (median of 31 samples)               | value      |");
    println!("|---------------------------------------------------|------------|");
    println!("| right-hand side E1-E6, one evaluation             | {rhs_ns:>7.1} ns |");
    println!("| RovPlant fmi2DoStep, h = 0.1 s, default settings  | {:>7.2} us |", step_ns / 1000.0);
    println!("|   right-hand side, alternating with it            | {rhs_step_ns:>7.1} ns |");
    println!("| right-hand-side evaluations per doStep            | {evaluations:>10.1} |");
    println!("| doStep / (evaluations x right-hand side), paired  | {ratio:>10.2} |");
    println!("| heap allocations per set + doStep + get           | {allocations:>10.1} |");
    println!("| ME: fmi2SetContinuousStates + fmi2GetDerivatives  | {derivatives_ns:>7.1} ns |");
    println!("|   right-hand side, alternating with it            | {rhs_me_ns:>7.1} ns |");
    println!("|   ratio (median of the 31 paired ratios)          | {derivatives_ratio:>10.2} |");
    println!("| new state + 12 x 18 Jacobian, 18 directional der. | {:>7.2} us |", jacobian_ns / 1000.0);
    println!("|   right-hand side, alternating with it            | {rhs_jacobian_ns:>7.1} ns |");
    println!("|   ratio (median of the 31 paired ratios)          | {jacobian_ratio:>10.1} |");
    println!();
    println!(
        "targets: doStep ratio <= 3, no allocation per step; derivatives <= 1.5 x and the Jacobian <= 20 x \
         the right-hand side"
    );
}

fn rhs_count(plant: &Instance<RovPlant>) -> u64 {
    plant.model().map(|m| m.rhs_evaluations()).unwrap_or(0)
}
