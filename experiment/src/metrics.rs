//! The metrics of docs/experiment.md, accumulated at every communication step.

use serde::{Deserialize, Serialize};

/// What the metrics measure, from the scenario file's `metrics` (the paper's by default,
/// docs/experiment.md §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Definitions {
    /// ‖e_pos‖ below this counts as converged (m; the paper's ±0.05 m).
    pub tolerance: f64,
    /// Where the reference jumps (the paper's trajectory at 90 s), if it does: convergence
    /// is taken before it and the recovery after it.
    pub jump_time: Option<f64>,
    /// RMS error is taken from here on (s).
    pub rms_from: f64,
    /// Steady-state windows for the maximum error and the chattering index.
    pub steady: Vec<Window>,
    /// The peak force is also taken from here on, past the start-up transient (s).
    pub peak_after: f64,
}

/// [from, to) in seconds; no end (`null` in JSON) runs to the end of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Window(pub f64, pub Option<f64>);

impl Window {
    fn contains(&self, t: f64) -> bool {
        t >= self.0 && self.1.is_none_or(|end| t < end)
    }
}

impl Default for Definitions {
    /// The paper's: ±0.05 m, the jump at 90 s, RMS from 10 s, steady after the start-up
    /// transient and after the recovery from the jump.
    fn default() -> Self {
        Self {
            tolerance: 0.05,
            jump_time: Some(90.0),
            rms_from: 10.0,
            steady: vec![Window(20.0, Some(90.0)), Window(120.0, None)],
            peak_after: 10.0,
        }
    }
}

/// A metric over a window that holds no sample (a run shorter than the window's start, a
/// run without the reference's jump, a run that stopped at t = 0) has no value: `None`,
/// `null` in JSON, never a 0 that would read as a measurement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// RMS of ‖e_pos‖ over the samples from `rms_from` on (m).
    pub rms_position_error: Option<f64>,
    /// Time after which ‖e_pos‖ < tolerance until the jump (or the end).
    pub convergence_time: Option<Settling>,
    /// Time after the jump until ‖e_pos‖ stays below the tolerance.
    pub recovery_time: Option<Settling>,
    /// max |e| per axis (x, y, z) in the steady-state windows.
    pub max_error_steady: Option<[f64; 3]>,
    /// Total variation of the commanded forces (sum over X, Y, Z) per second in steady state.
    pub chattering_force: Option<f64>,
    /// Same for the moments K, M, N.
    pub chattering_moment: Option<f64>,
    pub peak_force: Option<f64>,
    pub peak_moment: Option<f64>,
    /// Peak |force| from `peak_after` on.
    pub peak_force_after_10s: Option<f64>,
    /// With a Thrusters FMU in the loop: the fraction of the run with a thruster at its
    /// limit, ∫ Σ|F_i| dt (N·s) and the largest |F_i| (N).
    pub saturation_fraction: Option<f64>,
    pub thruster_energy: Option<f64>,
    pub peak_thrust: Option<f64>,
}

/// When ‖e_pos‖ settled below the tolerance in a window that has samples: after this many
/// seconds from the window's start (a number in JSON), or never (the string "never": the
/// last sample of the window is still above).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Settling {
    After(f64),
    Never,
}

impl Settling {
    /// The time, if it settled.
    pub fn time(self) -> Option<f64> {
        match self {
            Settling::After(t) => Some(t),
            Settling::Never => None,
        }
    }
}

impl Serialize for Settling {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Settling::After(t) => serializer.serialize_f64(*t),
            Settling::Never => serializer.serialize_str("never"),
        }
    }
}

/// Streams samples in; errors are kept for the after-convergence maximum.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    h: f64,
    definitions: Definitions,
    errors: Vec<(f64, [f64; 3])>,
    squared_sum: f64,
    squared_count: u64,
    previous_tau: Option<[f64; 6]>,
    variation: [f64; 2],
    /// The steps in the steady-state windows that the variation sums, and their time.
    steady_steps: u64,
    steady_time: f64,
    peaks: [f64; 3],
    /// The samples from `peak_after` on.
    peak_after_count: u64,
    thrusters: Option<ThrusterSums>,
}

#[derive(Debug, Clone, Default)]
struct ThrusterSums {
    time: f64,
    saturated_time: f64,
    energy: f64,
    peak: f64,
}

impl MetricsAccumulator {
    pub fn new(h: f64, definitions: &Definitions) -> Self {
        Self {
            h,
            definitions: definitions.clone(),
            errors: Vec::new(),
            squared_sum: 0.0,
            squared_count: 0,
            previous_tau: None,
            variation: [0.0; 2],
            steady_steps: 0,
            steady_time: 0.0,
            peaks: [0.0; 3],
            peak_after_count: 0,
            thrusters: None,
        }
    }

    fn in_steady_window(&self, t: f64) -> bool {
        self.definitions.steady.iter().any(|w| w.contains(t))
    }

    /// The thrusters over the step from this sample: thrust per thruster (N) and whether
    /// one is at its limit.
    pub fn add_thrusters(&mut self, thrust: &[f64], saturated: bool) {
        let sums = self.thrusters.get_or_insert_with(ThrusterSums::default);
        sums.time += self.h;
        if saturated {
            sums.saturated_time += self.h;
        }
        sums.energy += thrust.iter().map(|f| f.abs()).sum::<f64>() * self.h;
        sums.peak = thrust.iter().fold(sums.peak, |m, f| m.max(f.abs()));
    }

    /// One sample at time t: plant state [η; ν], reference [η_d; η̇_d; η̈_d], thrust τ.
    pub fn add(&mut self, t: f64, state: &[f64; 12], reference: &[f64; 18], tau: &[f64; 6]) {
        let e = [state[0] - reference[0], state[1] - reference[1], state[2] - reference[2]];
        self.errors.push((t, e));
        if t >= self.definitions.rms_from {
            self.squared_sum += e.iter().map(|x| x * x).sum::<f64>();
            self.squared_count += 1;
        }
        if let Some(previous) = self.previous_tau {
            if self.in_steady_window(t) {
                for i in 0..6 {
                    self.variation[i / 3] += (tau[i] - previous[i]).abs();
                }
                self.steady_steps += 1;
                self.steady_time += self.h;
            }
        }
        self.previous_tau = Some(*tau);
        let force = tau[..3].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let moment = tau[3..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        self.peaks[0] = self.peaks[0].max(force);
        self.peaks[1] = self.peaks[1].max(moment);
        if t >= self.definitions.peak_after {
            self.peaks[2] = self.peaks[2].max(force);
            self.peak_after_count += 1;
        }
    }

    /// When ‖e‖ fell below the tolerance to stay for every sample of [from, to): the time
    /// from `from` of the first sample after the last one above, or never if the window's
    /// last sample is above; None if no sample falls in [from, to).
    fn settled_after(&self, from: f64, to: f64) -> Option<Settling> {
        let window: Vec<&(f64, [f64; 3])> =
            self.errors.iter().filter(|(t, _)| *t >= from && *t < to).collect();
        if window.is_empty() {
            return None;
        }
        let norm = |e: &[f64; 3]| (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        Some(match window.iter().rposition(|(_, e)| norm(e) >= self.definitions.tolerance) {
            None => Settling::After(0.0),
            Some(i) if i + 1 == window.len() => Settling::Never,
            Some(i) => Settling::After(window[i + 1].0 - from),
        })
    }

    pub fn finish(self) -> Metrics {
        let end = self.errors.last().map(|(t, _)| *t + self.h).unwrap_or(0.0);
        let jump = self.definitions.jump_time;
        let convergence_time = self.settled_after(0.0, jump.unwrap_or(end).min(end));
        let recovery_time = jump.and_then(|j| self.settled_after(j, end));
        let mut max_error = [0.0f64; 3];
        let mut steady_samples = 0u64;
        for (t, e) in &self.errors {
            if self.in_steady_window(*t) {
                steady_samples += 1;
                for i in 0..3 {
                    max_error[i] = max_error[i].max(e[i].abs());
                }
            }
        }
        let per_second = |v: f64| (self.steady_steps > 0).then(|| v / self.steady_time);
        let sampled = !self.errors.is_empty();
        Metrics {
            rms_position_error: (self.squared_count > 0)
                .then(|| (self.squared_sum / self.squared_count as f64).sqrt()),
            convergence_time,
            recovery_time,
            max_error_steady: (steady_samples > 0).then_some(max_error),
            chattering_force: per_second(self.variation[0]),
            chattering_moment: per_second(self.variation[1]),
            peak_force: sampled.then_some(self.peaks[0]),
            peak_moment: sampled.then_some(self.peaks[1]),
            peak_force_after_10s: (self.peak_after_count > 0).then_some(self.peaks[2]),
            saturation_fraction: self.thrusters.as_ref().map(|s| s.saturated_time / s.time),
            thruster_energy: self.thrusters.as_ref().map(|s| s.energy),
            peak_thrust: self.thrusters.as_ref().map(|s| s.peak),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convergence_time_is_last_exceedance() {
        let mut m = MetricsAccumulator::new(0.5, &Definitions::default());
        for k in 0..60 {
            let t = k as f64 * 0.5;
            let e = if t < 3.0 {
                1.0
            } else if t < 25.0 {
                0.01
            } else {
                -0.02
            };
            let mut state = [0.0; 12];
            state[0] = e;
            m.add(t, &state, &[0.0; 18], &[0.0; 6]);
        }
        let metrics = m.finish();
        assert_eq!(metrics.convergence_time, Some(Settling::After(3.0)));
        assert_eq!(metrics.max_error_steady, Some([0.02, 0.0, 0.0]));
        // The run ends at 30 s, before the jump at 90 s: nothing to recover from.
        assert_eq!(metrics.recovery_time, None);
        assert_eq!(metrics.saturation_fraction, None);
    }

    #[test]
    fn thruster_sums_and_a_reference_without_jump() {
        let definitions =
            Definitions { jump_time: None, steady: vec![Window(1.0, None)], ..Default::default() };
        let mut m = MetricsAccumulator::new(0.1, &definitions);
        for k in 0..100 {
            let t = k as f64 * 0.1;
            let mut state = [0.0; 12];
            state[1] = if t < 2.0 { 0.5 } else { 0.0 };
            m.add(t, &state, &[0.0; 18], &[0.0; 6]);
            m.add_thrusters(&[1.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], k < 25);
        }
        let metrics = m.finish();
        assert_eq!(metrics.convergence_time, Some(Settling::After(2.0)));
        assert_eq!(metrics.recovery_time, None);
        assert!((metrics.saturation_fraction.unwrap() - 0.25).abs() < 1e-12);
        assert!((metrics.thruster_energy.unwrap() - 30.0).abs() < 1e-9);
        assert_eq!(metrics.peak_thrust, Some(2.0));
        assert_eq!(metrics.max_error_steady, Some([0.0, 0.5, 0.0]));
    }

    /// A run of `seconds` at h = 0.5 s with the paper's definitions, its x error `error(t)`
    /// and a command that changes at every step.
    fn run(seconds: f64, error: impl Fn(f64) -> f64) -> Metrics {
        let mut m = MetricsAccumulator::new(0.5, &Definitions::default());
        for k in 0..(seconds / 0.5) as usize {
            let t = k as f64 * 0.5;
            let mut state = [0.0; 12];
            state[0] = error(t);
            let mut tau = [0.0; 6];
            tau[0] = if k % 2 == 0 { 1.0 } else { -1.0 };
            tau[3] = 2.0;
            m.add(t, &state, &[0.0; 18], &tau);
        }
        m.finish()
    }

    #[test]
    fn a_run_shorter_than_the_windows_has_no_data_for_them_not_zero() {
        // 10 s: the steady-state windows start at 20 s, the RMS and the late peak at 10 s,
        // the recovery at the jump at 90 s.
        let metrics = run(10.0, |t| if t < 2.0 { 1.0 } else { 0.01 });
        assert_eq!(metrics.max_error_steady, None);
        assert_eq!(metrics.chattering_force, None);
        assert_eq!(metrics.chattering_moment, None);
        assert_eq!(metrics.rms_position_error, None);
        assert_eq!(metrics.peak_force_after_10s, None);
        assert_eq!(metrics.recovery_time, None);
        // What the run does cover is measured.
        assert_eq!(metrics.convergence_time, Some(Settling::After(2.0)));
        assert_eq!(metrics.peak_force, Some(1.0));
        assert_eq!(metrics.peak_moment, Some(2.0));
        let json = serde_json::to_value(&metrics).unwrap();
        for key in ["max_error_steady", "chattering_force", "rms_position_error", "peak_force_after_10s"] {
            assert!(json[key].is_null(), "{key}: {}", json[key]);
        }
        assert_eq!(json["convergence_time"], 2.0);
    }

    #[test]
    fn a_run_reaching_the_windows_measures_them() {
        let metrics = run(25.0, |_| 0.01);
        assert_eq!(metrics.max_error_steady, Some([0.01, 0.0, 0.0]));
        // Ten steps in [20 s, 25 s), each a change of 2 N in X, none in the moments.
        assert_eq!(metrics.chattering_force, Some(4.0));
        assert_eq!(metrics.chattering_moment, Some(0.0));
        assert!((metrics.rms_position_error.unwrap() - 0.01).abs() < 1e-15);
        assert_eq!(metrics.peak_force_after_10s, Some(1.0));
    }

    #[test]
    fn never_settling_is_a_result_not_missing_data() {
        let metrics = run(10.0, |_| 1.0);
        assert_eq!(metrics.convergence_time, Some(Settling::Never));
        assert_eq!(metrics.convergence_time.and_then(Settling::time), None);
        let json = serde_json::to_value(&metrics).unwrap();
        assert_eq!(json["convergence_time"], "never");
        assert!(json["recovery_time"].is_null());
    }

    #[test]
    fn a_run_without_samples_has_no_metric() {
        let metrics = MetricsAccumulator::new(0.5, &Definitions::default()).finish();
        let json = serde_json::to_value(&metrics).unwrap();
        for (key, value) in json.as_object().unwrap() {
            assert!(value.is_null(), "{key}: {value}");
        }
    }
}
