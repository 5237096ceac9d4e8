//! The thrusters' allocation (docs/actuators.md E11, E12) and dynamics, and the current
//! source (E10), against their definitions.
// Reference values from the platform's own libm, independent of rov_fmu::math.
#![allow(clippy::disallowed_methods)]

use nalgebra::{Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rov_fmu::actuators::{lag::LAG_STATES, Allocator, Dynamics, Lag, Limits, Thruster};
use rov_fmu::sources::current::{Current, GaussMarkov};

fn heavy() -> Allocator {
    Allocator::new(&Thruster::bluerov2_heavy(), Limits::T200_16V).unwrap()
}

/// Random wrenches over a range that the thrusters can and cannot produce.
fn requests(n: usize, seed: u64) -> Vec<Vector6<f64>> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let scale = Vector6::new(200.0, 200.0, 250.0, 30.0, 30.0, 50.0);
    (0..n)
        .map(|k| {
            let unit = Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0));
            // A third of the requests small enough to be producible as a rule.
            let size = if k % 3 == 0 { 0.1 } else { 1.0 };
            unit.component_mul(&scale) * size
        })
        .collect()
}

#[test]
fn heavy_allocation_matrix_is_the_published_one() {
    #[rustfmt::skip]
    let published = [
        [0.707, 0.707, -0.707, -0.707, 0.0, 0.0, 0.0, 0.0],
        [-0.707, 0.707, -0.707, 0.707, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, -1.0, -1.0, -1.0, -1.0],
        [0.06, -0.06, 0.06, -0.06, -0.218, 0.218, -0.218, 0.218],
        [0.06, 0.06, -0.06, -0.06, 0.12, 0.12, -0.12, -0.12],
        [-0.189, 0.189, 0.189, -0.189, 0.0, 0.0, 0.0, 0.0],
    ];
    let b = heavy().matrix().clone_owned();
    for (row, published_row) in published.iter().enumerate() {
        for (i, &entry) in published_row.iter().enumerate() {
            // "to 3 digits": each published entry is B rounded to three decimals.
            assert!(
                (b[(row, i)] - entry).abs() <= 0.0005 + 1e-12,
                "B[{row},{i}] = {} vs {entry}",
                b[(row, i)]
            );
        }
    }
}

#[test]
fn producible_requests_are_produced_exactly_within_the_limits() {
    let allocator = heavy();
    let limits = allocator.limits();
    let (mut exact, mut saturating_b_plus) = (0, 0);
    for tau in requests(3000, 1) {
        let a = allocator.allocate(&tau);
        assert!(a.thrust.iter().all(|&f| limits.min <= f && f <= limits.max), "{:?}", a.thrust);
        if allocator.is_producible(&tau) {
            assert_eq!(a.scale, 1.0);
            let error = (allocator.wrench(&a.thrust) - tau).norm();
            assert!(error <= 1e-9 * (1.0 + tau.norm()), "τ = {tau:?}, error {error}");
            exact += 1;
            let minimum_norm = allocator.matrix().transpose()
                * (allocator.matrix() * allocator.matrix().transpose()).try_inverse().unwrap()
                * tau;
            if minimum_norm.iter().any(|&f| f < limits.min || f > limits.max) {
                saturating_b_plus += 1;
            }
        }
    }
    // Both branches met: B⁺τ inside the limits, and redistributed through the null space.
    assert!(exact > 500 && saturating_b_plus > 10, "exact {exact}, redistributed {saturating_b_plus}");
}

#[test]
fn minimum_norm_allocation_when_it_fits() {
    let allocator = heavy();
    let tau = Vector6::new(20.0, -10.0, 15.0, 0.5, -0.3, 2.0);
    let a = allocator.allocate(&tau);
    let b = allocator.matrix();
    let expected = b.transpose() * (b * b.transpose()).try_inverse().unwrap() * tau;
    assert!((a.thrust - expected).norm() < 1e-12);
    // Minimum norm: orthogonal to the null space, e.g. all four horizontals alike.
    assert!((a.thrust.rows(0, 4).sum()).abs() < 1e-9);
}

#[test]
fn infeasible_requests_keep_their_direction_at_the_largest_scale() {
    let allocator = heavy();
    let limits = allocator.limits();
    let mut infeasible = 0;
    for tau in requests(1500, 2) {
        if allocator.is_producible(&tau) {
            continue;
        }
        infeasible += 1;
        let a = allocator.allocate(&tau);
        assert!(a.scale >= 0.0 && a.scale < 1.0);
        assert!(a.thrust.iter().all(|&f| limits.min <= f && f <= limits.max));
        let produced = allocator.wrench(&a.thrust);
        // Parallel: the produced wrench is α τ_cmd to 1e-6 of the request.
        let error = (produced - tau * a.scale).norm();
        assert!(error <= 1e-6 * tau.norm(), "τ = {tau:?}: |Bf − ατ| = {error}");
        // Maximal: a slightly larger fraction is not producible, the one found is.
        assert!(allocator.is_producible(&(tau * (a.scale * (1.0 - 1e-6)))));
        assert!(!allocator.is_producible(&(tau * (a.scale * (1.0 + 1e-6) + 1e-9))), "τ = {tau:?}");
    }
    assert!(infeasible > 500, "{infeasible}");
}

#[test]
fn pure_heave_beyond_the_limits_is_scaled() {
    // Four vertical thrusters pushing up (−z) at most 51.5 N each: Z down = −206 N at most.
    let allocator = heavy();
    let a = allocator.allocate(&Vector6::new(0.0, 0.0, -400.0, 0.0, 0.0, 0.0));
    assert!((a.scale - 4.0 * 51.5 / 400.0).abs() < 1e-12, "{}", a.scale);
    assert!(a.thrust.rows(4, 4).iter().all(|&f| (f - 51.5).abs() < 1e-9));
}

#[test]
fn degenerate_geometry_and_limits_are_refused() {
    let mut thrusters = Thruster::bluerov2_heavy();
    for t in &mut thrusters[4..] {
        t.position = Vector3::zeros();
    }
    assert!(Allocator::new(&thrusters, Limits::T200_16V).unwrap_err().contains("six degrees"));
    let wrong = Limits { min: 1.0, max: 5.0 };
    assert!(Allocator::new(&Thruster::bluerov2_heavy(), wrong).is_err());
}

/// The lag's thrust after a unit step of the command at t = 0, sampled every h.
fn step_response(dynamics: Dynamics, h: f64, steps: usize) -> Vec<f64> {
    let mut lag = Lag::new(dynamics).unwrap();
    let mut x = Vector3::zeros();
    (0..steps)
        .map(|_| {
            x = lag.advance(&x, 1.0, h);
            lag.thrust(&x, 1.0)
        })
        .collect()
}

#[test]
fn first_order_step_response_is_one_minus_exponential() {
    let t_c = 0.05;
    for h in [0.001, 0.01, 0.1] {
        for (k, f) in step_response(Dynamics::FirstOrder { time_constant: t_c }, h, 50).iter().enumerate() {
            let t = (k + 1) as f64 * h;
            assert!((f - (1.0 - (-t / t_c).exp())).abs() < 1e-13, "t = {t}: {f}");
        }
    }
}

#[test]
fn von_benzon_step_response_is_its_partial_fraction_solution() {
    // y(t) = 1 + Σ r_i/p_i e^{p_i t}, residues r_i = n(p_i)/d'(p_i) at the poles of K(s).
    let poles = von_benzon_poles();
    let analytic = |t: f64| {
        let mut y = Complex::new(1.0, 0.0);
        for p in poles {
            let r = (p * 6136.0 + 108700.0) / (p * p * 3.0 + p * 178.0 + 9258.0);
            y += r / p * (p * t).exp();
        }
        y.re
    };
    for h in [0.0005, 0.01, 0.1] {
        for (k, f) in step_response(Dynamics::VonBenzon, h, (1.0 / h) as usize).iter().enumerate() {
            let t = (k + 1) as f64 * h;
            assert!((f - analytic(t)).abs() < 1e-10, "h = {h}, t = {t}: {f} vs {}", analytic(t));
        }
    }
    // A step of any length ends at rest, f = f_cmd.
    for h in [60.0, 1e6, 1e300] {
        assert!((step_response(Dynamics::VonBenzon, h, 1)[0] - 1.0).abs() < 1e-12);
    }
}

type Complex = nalgebra::Complex<f64>;

/// The roots of s³ + 89 s² + 9258 s + 108700 by Newton's method from the published poles.
fn von_benzon_poles() -> [Complex; 3] {
    [Complex::new(-13.2, 0.0), Complex::new(-37.9, 82.6), Complex::new(-37.9, -82.6)].map(|mut s| {
        for _ in 0..50 {
            let d = s * s * s + s * s * 89.0 + s * 9258.0 + 108700.0;
            let d_prime = s * s * 3.0 + s * 178.0 + 9258.0;
            s -= d / d_prime;
        }
        s
    })
}

#[test]
fn von_benzon_poles_are_the_published_ones() {
    let poles = von_benzon_poles();
    assert!((poles[0] - Complex::new(-13.2, 0.0)).norm() < 0.05);
    assert!((poles[1] - Complex::new(-37.9, 82.6)).norm() < 0.05);
}

#[test]
fn lag_states_hold_at_rest_and_the_derivative_vanishes() {
    for dynamics in [Dynamics::FirstOrder { time_constant: 0.02 }, Dynamics::VonBenzon] {
        let mut lag = Lag::new(dynamics).unwrap();
        let mut x = Vector3::zeros();
        x = lag.advance(&x, 30.0, 100.0);
        assert!((lag.thrust(&x, 30.0) - 30.0).abs() < 1e-12);
        assert!(lag.derivative(&x, 30.0).norm() < 1e-9 * 108700.0);
        assert_eq!(x.len(), LAG_STATES);
    }
    assert!(Lag::new(Dynamics::FirstOrder { time_constant: 0.0 }).is_err());
}

#[test]
fn current_direction_follows_e10() {
    let (speed, beta, alpha): (f64, f64, f64) = (0.5, 0.3, -0.2);
    let v = Current::constant(speed, beta, alpha).velocity();
    let expected = Vector3::new(alpha.cos() * beta.cos(), alpha.cos() * beta.sin(), alpha.sin()) * speed;
    assert!((v - expected).norm() < 1e-15);
    // α > 0 points the current down: v_c,z > 0 in NED (z down).
    assert!(Current::constant(1.0, 0.0, 0.5).velocity().z > 0.0);
    // β = π/2 flows towards the east.
    assert!(
        (Current::constant(1.0, std::f64::consts::FRAC_PI_2, 0.0).velocity() - Vector3::y()).norm() < 1e-15
    );
}

fn speed_series(h: f64, n: usize, seed: u64, mean: f64) -> Vec<f64> {
    let gm = GaussMarkov { mu: 0.2, sigma: 0.1, min: -100.0, max: 100.0, seed };
    let mut c = Current::gauss_markov(mean, 0.0, 0.0, gm);
    (0..n)
        .map(|_| {
            c.advance(h);
            c.speed
        })
        .collect()
}

#[test]
fn gauss_markov_statistics_do_not_depend_on_the_step() {
    // Stationary mean V̄ and variance σ²/(2μ) = 0.025, over the same long span at two steps.
    let span = 200_000.0;
    for h in [0.1, 2.0] {
        let v = speed_series(h, (span / h) as usize, 7, 1.5);
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        // The correlation time 1/μ = 5 s leaves ~2·10⁴ independent stretches: ±3 % on the
        // variance, ±0.005 on the mean are over four standard errors.
        assert!((mean - 1.5).abs() < 0.005, "h = {h}: mean {mean}");
        assert!((var / 0.025 - 1.0).abs() < 0.04, "h = {h}: variance {var}");
    }
}

#[test]
fn gauss_markov_is_reproducible_and_clamped() {
    assert_eq!(speed_series(0.1, 1000, 3, 0.5), speed_series(0.1, 1000, 3, 0.5));
    assert_ne!(speed_series(0.1, 1000, 3, 0.5), speed_series(0.1, 1000, 4, 0.5));
    let gm = GaussMarkov { mu: 0.2, sigma: 1.0, min: 0.2, max: 0.6, seed: 1 };
    let mut c = Current::gauss_markov(0.4, 0.0, 0.0, gm);
    for h in [0.1, 1e3, 1e300, f64::MAX] {
        c.advance(h);
        assert!((0.2..=0.6).contains(&c.speed), "{}", c.speed);
    }
}

/// Where the saturation indicator for a held flag crosses zero, the flag decided there is
/// the other one, on both sides of the crossing as closely as a solver can bracket it: an
/// event never leaves the flag as it was (docs/actuators.md, Outputs).
#[test]
fn the_saturation_indicator_crosses_where_the_flag_changes_without_doubt() {
    let allocator = heavy();
    let command = |heave: f64| allocator.allocate(&Vector6::new(0.0, 0.0, heave, 0.0, 0.0, 0.0)).thrust;
    for held in [false, true] {
        let z = |heave: f64| allocator.saturation_indicator(&command(heave), held);
        // Leaving saturation as the heave falls, entering it as it rises: z changes sign
        // between 0 N and 400 N either way; bisect down to adjacent floats.
        let (mut lo, mut hi) = (0.0_f64, 400.0_f64);
        assert!(z(lo) > 0.0 && z(hi) < 0.0, "held {held}: z({lo}) = {}, z({hi}) = {}", z(lo), z(hi));
        while f64::from_bits(lo.to_bits() + 1) < hi {
            let mid = 0.5 * (lo + hi);
            if z(mid) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        for heave in [lo, hi] {
            assert_eq!(
                allocator.saturated(&command(heave)),
                !held,
                "held {held}: at {heave} N, where the indicator crosses, the flag must change"
            );
        }
    }
}
