//! The physics checks of docs/model.md §7, run on RovPlant through the co-simulation layer.
// Reference values from the platform's own libm, independent of rov_fmu::math.
#![allow(clippy::disallowed_methods)]

mod common;

use common::Sim;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rov_fmu::models::RovPlant;
use rov_fmu::physics::{Vehicle, VehicleModel};

fn kinetic_energy(sim: &mut Sim) -> f64 {
    let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
    model.kinetic_energy(&Vector6::from(sim.get6("nu")))
}

/// The plant with D = 0, W = B and r_g = r_b: no force but Coriolis does work.
fn conservative_plant(nu0: [f64; 6]) -> Sim {
    let mut sim = Sim::new::<RovPlant>();
    sim.set6("D_L", &[0.0; 6]);
    sim.set6("D_Q", &[0.0; 6]);
    let vehicle = Vehicle::bluerov2_heavy();
    sim.set("volume", vehicle.mass / vehicle.rho);
    for i in 1..=3 {
        sim.set(&format!("r_b[{i}]"), 0.0);
    }
    sim.set6("nu0", &nu0);
    sim
}

#[test]
fn energy_is_conserved_without_damping() {
    let mut sim = conservative_plant([0.5, -0.3, 0.2, 0.4, -0.3, 0.6]);
    sim.initialize(0.0);
    let e0 = kinetic_energy(&mut sim);
    let h = 0.1;
    let mut worst = 0.0f64;
    for k in 0..2000 {
        sim.step(k as f64 * h, h);
        worst = worst.max(((kinetic_energy(&mut sim) - e0) / e0).abs());
    }
    println!("relative energy drift over 200 s: {worst:.3e}");
    assert!(worst < 1e-9, "relative energy drift {worst:e}");
}

#[test]
fn energy_never_rises_with_damping() {
    let mut sim = Sim::new::<RovPlant>();
    let vehicle = Vehicle::bluerov2_heavy();
    sim.set("volume", vehicle.mass / vehicle.rho);
    for i in 1..=3 {
        sim.set(&format!("r_b[{i}]"), 0.0);
    }
    sim.set6("nu0", &[1.0, -0.5, 0.3, 1.0, -0.8, 1.2]);
    sim.initialize(0.0);
    let e0 = kinetic_energy(&mut sim);
    let mut previous = e0;
    for k in 0..500 {
        sim.step(k as f64 * 0.02, 0.02);
        let e = kinetic_energy(&mut sim);
        assert!(e <= previous * (1.0 + 1e-12), "energy rose at step {k}: {previous} -> {e}");
        previous = e;
    }
    assert!(previous < 0.01 * e0, "damping must drain the energy: {previous} of {e0} J left");
}

#[test]
fn restoring_moments_level_the_vehicle() {
    let mut sim = Sim::new::<RovPlant>();
    // Neutrally buoyant so that the vehicle does not drift away in heave.
    let vehicle = Vehicle::bluerov2_heavy();
    sim.set("volume", vehicle.mass / vehicle.rho);
    sim.set6("eta0", &[0.0, 0.0, 0.0, 0.4, -0.3, 0.0]);
    sim.initialize(0.0);
    // Roll is lightly damped on this vehicle (D_L = 0 in roll): look at the envelope.
    let mut late_peak = [0.0f64; 2];
    for k in 0..3000 {
        sim.step(k as f64 * 0.1, 0.1);
        if k >= 2800 {
            let eta = sim.get6("eta");
            late_peak = [late_peak[0].max(eta[3].abs()), late_peak[1].max(eta[4].abs())];
        }
    }
    println!("peak |roll|, |pitch| over 280-300 s: {late_peak:?} (from 0.4, -0.3 rad)");
    assert!(late_peak[0] < 0.02 && late_peak[1] < 0.02, "roll/pitch envelope {late_peak:?}");
}

/// Fossen's equations assembled independently, as full matrices: C_RB from the
/// Lagrangian parametrisation of Fossen (2011) eq. 3.60, C_A from eq. 6.43, solved by LU;
/// in a current v_c constant in {n}, Fossen (2021) eq. 10.138 with C_A, D at ν_r and
/// ν̇_c = [−S(ω) Rᵀ v_c; 0].
fn reference_acceleration(
    v: &Vehicle,
    eta: &Vector6<f64>,
    nu: &Vector6<f64>,
    tau: &Vector6<f64>,
    v_c: &Vector3<f64>,
) -> Vector6<f64> {
    let s = |a: Vector3<f64>| Matrix3::new(0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0);
    let (m, rg) = (v.mass, v.r_g);
    let ig = (v.inertia + v.inertia.transpose()) / 2.0;
    let io = ig - m * s(rg) * s(rg);
    let mut mrb = Matrix6::zeros();
    mrb.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * m));
    mrb.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-m * s(rg)));
    mrb.fixed_view_mut::<3, 3>(3, 0).copy_from(&(m * s(rg)));
    mrb.fixed_view_mut::<3, 3>(3, 3).copy_from(&io);
    let ma = (v.added_mass + v.added_mass.transpose()) / 2.0;
    let v2 = Vector3::new(nu[3], nu[4], nu[5]);
    // R(Θ) = Rz(ψ) Ry(θ) Rx(φ), body to NED.
    let (phi, theta, psi) = (eta[3], eta[4], eta[5]);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, phi.cos(), -phi.sin(), 0.0, phi.sin(), phi.cos());
    let ry = Matrix3::new(theta.cos(), 0.0, theta.sin(), 0.0, 1.0, 0.0, -theta.sin(), 0.0, theta.cos());
    let rz = Matrix3::new(psi.cos(), -psi.sin(), 0.0, psi.sin(), psi.cos(), 0.0, 0.0, 0.0, 1.0);
    let current_body = (rz * ry * rx).transpose() * v_c;
    let nu_c = Vector6::new(current_body[0], current_body[1], current_body[2], 0.0, 0.0, 0.0);
    let nu_r = nu - nu_c;
    let nu_c_dot_linear = -s(v2) * current_body;
    let nu_c_dot = Vector6::new(nu_c_dot_linear[0], nu_c_dot_linear[1], nu_c_dot_linear[2], 0.0, 0.0, 0.0);
    // C_A is evaluated at the relative velocity.
    let v1 = Vector3::new(nu_r[0], nu_r[1], nu_r[2]);
    let v2r = Vector3::new(nu_r[3], nu_r[4], nu_r[5]);
    // C_RB(ν) = [[m S(ν2), −m S(ν2) S(r_g)], [m S(r_g) S(ν2), −S(I_o ν2)]]
    let mut crb = Matrix6::zeros();
    crb.fixed_view_mut::<3, 3>(0, 0).copy_from(&(m * s(v2)));
    crb.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-m * s(v2) * s(rg)));
    crb.fixed_view_mut::<3, 3>(3, 0).copy_from(&(m * s(rg) * s(v2)));
    crb.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-s(io * v2)));
    // C_A(ν) = [[0, −S(A11 ν1 + A12 ν2)], [−S(A11 ν1 + A12 ν2), −S(A21 ν1 + A22 ν2)]]
    let a11 = ma.fixed_view::<3, 3>(0, 0);
    let a12 = ma.fixed_view::<3, 3>(0, 3);
    let a21 = ma.fixed_view::<3, 3>(3, 0);
    let a22 = ma.fixed_view::<3, 3>(3, 3);
    let p1 = a11 * v1 + a12 * v2r;
    let p2 = a21 * v1 + a22 * v2r;
    let mut ca = Matrix6::zeros();
    ca.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s(p1)));
    ca.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-s(p1)));
    ca.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-s(p2)));
    let d = Matrix6::from_diagonal(&(v.linear_damping + v.quadratic_damping.component_mul(&nu_r.abs())));
    // g(η): the restoring force of W at r_g and B at r_b, rotated into {b}.
    let down_in_body = Vector3::new(-theta.sin(), theta.cos() * phi.sin(), theta.cos() * phi.cos());
    let fg = v.mass * v.gravity * down_in_body;
    let fb = -v.rho * v.gravity * v.volume * down_in_body;
    let force = fg + fb;
    let moment = v.r_g.cross(&fg) + v.r_b.cross(&fb);
    let g = -Vector6::new(force[0], force[1], force[2], moment[0], moment[1], moment[2]);
    let rhs = tau - crb * nu - ca * nu_r - d * nu_r - g + ma * nu_c_dot;
    (mrb + ma).lu().solve(&rhs).unwrap()
}

#[test]
fn nu_dot_agrees_with_independent_fossen_implementation() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    for vehicle in [Vehicle::bluerov2_heavy(), Vehicle::rexrov()] {
        for point in 0..100 {
            let mut v = vehicle.clone();
            v.r_g = Vector3::from_fn(|_, _| rng.random_range(-0.05..0.05));
            let eta: Vector6<f64> = Vector6::from_fn(|i, _| {
                if i < 3 {
                    rng.random_range(-10.0..10.0)
                } else {
                    rng.random_range(-1.2..1.2)
                }
            });
            let nu: Vector6<f64> = Vector6::from_fn(|_, _| rng.random_range(-2.0..2.0));
            let tau: Vector6<f64> = Vector6::from_fn(|_, _| rng.random_range(-100.0..100.0));
            let tau_d: Vector6<f64> = Vector6::from_fn(|_, _| rng.random_range(-10.0..10.0));
            // Every other point in a current (E9).
            let v_c: Vector3<f64> = if point % 2 == 0 {
                Vector3::zeros()
            } else {
                Vector3::from_fn(|_, _| rng.random_range(-1.5..1.5))
            };
            let mut sim = Sim::new::<RovPlant>();
            let names = [("m", v.mass), ("rho", v.rho), ("volume", v.volume), ("g", v.gravity)];
            for (n, x) in names {
                sim.set(n, x);
            }
            for i in 0..3 {
                sim.set(&format!("r_g[{}]", i + 1), v.r_g[i]);
                sim.set(&format!("r_b[{}]", i + 1), v.r_b[i]);
                for j in 0..3 {
                    sim.set(&format!("I_g[{},{}]", i + 1, j + 1), v.inertia[(i, j)]);
                }
            }
            for i in 0..6 {
                for j in 0..6 {
                    sim.set(&format!("M_A[{},{}]", i + 1, j + 1), v.added_mass[(i, j)]);
                }
            }
            sim.set6("D_L", v.linear_damping.as_slice());
            sim.set6("D_Q", v.quadratic_damping.as_slice());
            sim.set6("eta0", eta.as_slice());
            sim.set6("nu0", nu.as_slice());
            sim.initialize(0.0);
            sim.set6("tau", tau.as_slice());
            sim.set6("tau_d", tau_d.as_slice());
            for i in 0..3 {
                sim.set(&format!("v_c[{}]", i + 1), v_c[i]);
            }
            let ours = Vector6::from(sim.get6("nu_dot"));
            let reference = reference_acceleration(&v, &eta, &nu, &(tau + tau_d), &v_c);
            let scale = reference.norm().max(1.0);
            assert!((ours - reference).norm() <= 1e-12 * scale, "ours {ours} reference {reference}");
        }
    }
}

/// A 200 s run with time-varying thrust at the default integrator settings against the
/// same run with a 100× tighter tolerance and 10× shorter sub-steps.
#[test]
fn default_integrator_agrees_with_fine_reference() {
    let run = |fine: bool| {
        let mut sim = Sim::new::<RovPlant>();
        sim.set6("eta0", &[-2.0, 8.0, -2.0, 0.1, -0.1, 0.3]);
        if fine {
            sim.set("tolerance", 1e-14);
            sim.set("max_step", 1e-3);
        }
        sim.initialize(0.0);
        let h = 0.1;
        for k in 0..2000 {
            let t = k as f64 * h;
            sim.set6(
                "tau",
                &[
                    20.0 * (0.1 * t).sin(),
                    10.0 * (0.05 * t).cos(),
                    5.0,
                    0.2 * (0.3 * t).sin(),
                    0.1,
                    0.3 * (0.02 * t).cos(),
                ],
            );
            sim.step(t, h);
        }
        (Vector6::from(sim.get6("eta")), Vector6::from(sim.get6("nu")))
    };
    let (eta, nu) = run(false);
    let (eta_ref, nu_ref) = run(true);
    let position_error = (eta - eta_ref).fixed_rows::<3>(0).norm();
    let angle_error = (eta - eta_ref).fixed_rows::<3>(3).norm();
    let velocity_error = (nu - nu_ref).norm();
    println!("after 200 s: position error {position_error:.3e} m, attitude {angle_error:.3e} rad, velocity {velocity_error:.3e}");
    assert!(position_error < 1e-6 && angle_error < 1e-7 && velocity_error < 1e-7);
}

/// ν̇ is computed only when read, and always for the current inputs and state.
#[test]
fn nu_dot_follows_inputs_and_steps() {
    let mut sim = Sim::new::<RovPlant>();
    sim.initialize(0.0);
    let mass = Vehicle::bluerov2_heavy().mass + 6.36;
    sim.get6("eta");
    sim.set("tau[1]", 20.0);
    let first = sim.get("nu_dot[1]");
    assert!((first - 20.0 / mass).abs() < 1e-3, "{first}");
    sim.get6("nu");
    sim.set("tau[1]", -20.0);
    assert!(sim.get("nu_dot[1]") < 0.0);
    sim.set("tau[1]", 20.0);
    assert_eq!(sim.get("nu_dot[1]"), first);
    sim.step(0.0, 0.5);
    sim.get6("eta");
    let later = sim.get("nu_dot[1]");
    assert!(later < first, "damping grows with speed: {later} < {first}");
}

/// E9: a neutrally buoyant vehicle with τ = 0 ends up moving with the current: its
/// relative velocity decays to 0 and its position grows as v_c t. Linear damping in every
/// degree of freedom makes the decay exponential (the Heavy has none in sway, roll, yaw).
#[test]
fn a_vehicle_without_thrust_drifts_with_the_current() {
    let v_c = [0.3, -0.2, 0.1];
    let mut sim = Sim::new::<RovPlant>();
    let vehicle = Vehicle::bluerov2_heavy();
    sim.set("volume", vehicle.mass / vehicle.rho);
    sim.set6("D_L", &[13.7, 13.7, 33.0, 2.0, 0.8, 2.0]);
    sim.initialize(0.0);
    for (i, x) in v_c.iter().enumerate() {
        sim.set(&format!("v_c[{}]", i + 1), *x);
    }
    let h = 0.1;
    for k in 0..1500 {
        sim.step(k as f64 * h, h);
    }
    let before = sim.get6("eta");
    let (eta_dot, nu) = (sim.get6("eta_dot"), sim.get6("nu"));
    for k in 1500..1600 {
        sim.step(k as f64 * h, h);
    }
    let after = sim.get6("eta");
    for i in 0..3 {
        assert!((eta_dot[i] - v_c[i]).abs() < 1e-9, "NED velocity {eta_dot:?} vs current {v_c:?}");
        let drift = (after[i] - before[i]) / 10.0;
        assert!((drift - v_c[i]).abs() < 1e-9, "position grows at {drift} m/s, current {}", v_c[i]);
    }
    assert!(nu[3..].iter().all(|w| w.abs() < 1e-9), "the vehicle still turns: {nu:?}");
}

/// With v_c = 0 the plant runs E2 with E2's operations: every result is bit-identical to
/// the model without a current input (E9 reduces to E2).
#[test]
fn zero_current_is_still_water_bit_for_bit() {
    use rov_fmu::physics::{PlantState, StateParts};
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    for vehicle in [Vehicle::bluerov2_heavy(), Vehicle::rexrov()] {
        let model = VehicleModel::new(&vehicle).unwrap();
        for _ in 0..200 {
            let eta = Vector6::from_fn(|i, _| rng.random_range(if i < 3 { -10.0..10.0 } else { -1.2..1.2 }));
            let nu = Vector6::from_fn(|_, _| rng.random_range(-2.0..2.0));
            let tau = Vector6::from_fn(|_, _| rng.random_range(-100.0..100.0));
            let x = PlantState::from_parts(&eta, &nu);
            let still = model.state_derivative(&x, &tau).unwrap();
            let zero = model.state_derivative_in_current(&x, &tau, &Vector3::zeros()).unwrap();
            assert!(still.iter().zip(zero.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
            // The Jacobian (E13, 12×21: x, τ, v_c) and the f that comes with it.
            let (f_still, j_still) = model.state_jacobian(&x, &tau).unwrap();
            let (f_zero, j_zero) = model.state_jacobian_in_current(&x, &tau, &Vector3::zeros()).unwrap();
            assert!(f_still.iter().zip(still.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
            assert!(f_zero.iter().zip(still.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
            assert!(j_still.iter().zip(j_zero.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }
}
