//! Reference lists in any order: one run of consecutive references, a few runs (a master
//! passing several ports in one call), many runs, repeats, and the same list again (the
//! checked-list cache). Each get and set must move exactly the values a one-at-a-time copy
//! would.

use fmu_shell::{DefaultExperiment, Instance, Logger, Model, RealRef, Slave, TableBuilder, Values};

const N: usize = 8;

/// y_i = 10 u_i, with the inputs declared first (value references 0–7) and the outputs after
/// them (8–15).
#[derive(Debug, Clone)]
struct Scale;

struct Ports {
    u: [RealRef; N],
    y: [RealRef; N],
}

impl Model for Scale {
    const NAME: &'static str = "Scale";
    const DESCRIPTION: &'static str = "Eight gains of 10";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: None, step_size: 0.1 };
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let u = std::array::from_fn(|i| t.input(&format!("u{i}"), None, "Input"));
        let y = std::array::from_fn(|i| t.output(&format!("y{i}"), None, "Output"));
        Ports { u, y }
    }

    fn initialize(_p: &Ports, _values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self)
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        for (&u, &y) in p.u.iter().zip(&p.y) {
            values.set_real(y, 10.0 * values.real(u));
        }
        Ok(())
    }

    fn step(&mut self, _p: &Ports, _values: &Values, _time: f64, _h: f64) -> Result<(), String> {
        Ok(())
    }
}

fn initialized() -> Instance<Scale> {
    let mut fmu = Instance::<Scale>::new(Logger::silent());
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    fmu.exit_initialization_mode().unwrap();
    fmu
}

#[test]
fn every_shape_of_list_moves_the_values_of_its_references() {
    let lists: [&[u32]; 9] = [
        &[0, 1, 2, 3, 4, 5, 6, 7],
        &[0, 1, 2, 3, 6, 7],
        &[4, 5, 6, 7, 0, 1],
        &[6, 7, 2, 3, 4, 0],
        &[7, 6, 5, 4, 3, 2, 1, 0],
        &[1, 3, 5, 7, 0],
        &[2, 2, 3],
        &[5],
        &[],
    ];
    let mut fmu = initialized();
    let mut expected = [0.0; N];
    for (round, &list) in lists.iter().chain(lists.iter().rev()).enumerate() {
        // Twice each: the second call takes the list from the cache of checked lists.
        for repeat in 0..2 {
            let values: Vec<f64> = (0..list.len()).map(|i| (100 * round + 10 * repeat + i) as f64).collect();
            fmu.set_real(list, &values).unwrap();
            for (&vr, &x) in list.iter().zip(&values) {
                expected[vr as usize] = x;
            }
            let mut inputs = vec![f64::NAN; list.len()];
            fmu.get_real(list, &mut inputs).unwrap();
            let want: Vec<f64> = list.iter().map(|&vr| expected[vr as usize]).collect();
            assert_eq!(inputs, want, "inputs {list:?}, round {round}");
            let outputs: Vec<u32> = list.iter().map(|&vr| vr + N as u32).collect();
            let mut y = vec![f64::NAN; list.len()];
            fmu.get_real(&outputs, &mut y).unwrap();
            let want: Vec<f64> = want.iter().map(|x| 10.0 * x).collect();
            assert_eq!(y, want, "outputs {outputs:?}, round {round}");
        }
    }
}

#[test]
fn a_refused_list_of_runs_writes_nothing() {
    let mut fmu = initialized();
    fmu.set_real(&[0, 1, 6, 7], &[1.0, 2.0, 3.0, 4.0]).unwrap();
    // The same shape with an output in it, then a non-finite value: neither is stored.
    assert!(fmu.set_real(&[0, 1, 14, 15], &[9.0; 4]).is_err());
    assert!(fmu.set_real(&[0, 1, 6, 7], &[9.0, 9.0, f64::NAN, 9.0]).is_err());
    let mut u = [0.0; 4];
    fmu.get_real(&[0, 1, 6, 7], &mut u).unwrap();
    assert_eq!(u, [1.0, 2.0, 3.0, 4.0]);
}
