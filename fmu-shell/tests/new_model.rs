//! A model declared outside the crate, the way a new FMU is written: one struct, its
//! ports stated once, `initialize`, `evaluate` and `step`. The shell gives it the model
//! description, bounds, the state machine and the finiteness checks without a line more;
//! a step whose result is not finite is undone, whether the model tells its state in
//! numbers (`save_state`) or not.

use fmu_shell::variables::Causality;
use fmu_shell::{
    model_description_xml, DefaultExperiment, Instance, Logger, Model, RealRef, Slave, Status, TableBuilder,
    Values, POSITIVE,
};

/// ẏ = u / T, integrated exactly over a step with the input held; `SAVES` tells whether it
/// says what its state is (`save_state`), so that the shell can undo a step without a clone.
#[derive(Debug, Clone)]
struct Integrator<const SAVES: bool> {
    y: f64,
    time_constant: f64,
}

struct Ports {
    u: RealRef,
    y: RealRef,
    time_constant: RealRef,
}

impl<const SAVES: bool> Model for Integrator<SAVES> {
    const NAME: &'static str = "Integrator";
    const DESCRIPTION: &'static str = "Integrator with time constant T";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: None, step_size: 0.1 };
    const HAS_STATE: bool = true;
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        Ports {
            u: t.input("u", Some("N"), "Input"),
            y: t.output("y", Some("N"), "Output"),
            time_constant: t.real("T", Some("s"), 1.0, POSITIVE, "Time constant"),
        }
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self { y: 0.0, time_constant: values.real(p.time_constant) })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        values.set_real(p.y, self.y);
        Ok(())
    }

    fn step(&mut self, p: &Ports, values: &Values, _time: f64, h: f64) -> Result<(), String> {
        let u = values.real(p.u);
        self.y += u * h / self.time_constant;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        if SAVES {
            vec![self.y]
        } else {
            Vec::new()
        }
    }

    fn restore_state(&mut self, saved: &[f64]) -> Result<(), String> {
        match saved {
            [y] if SAVES => {
                self.y = *y;
                Ok(())
            }
            [] if !SAVES => Ok(()),
            _ => Err(format!("an integrator state is one number, got {saved:?}")),
        }
    }
}

#[test]
fn a_model_declared_in_a_few_lines_gets_the_whole_shell() {
    the_whole_shell::<true>();
    the_whole_shell::<false>();
}

fn the_whole_shell<const SAVES: bool>() {
    let info = Integrator::<SAVES>::info();
    let xml = model_description_xml(info);
    assert!(xml.contains(r#"name="T""#) && xml.contains(r#"min="2.2250738585072014e-308""#));
    let vr = |name: &str| info.by_name(name).unwrap();
    assert_eq!(info.variables[vr("y") as usize].causality, Causality::Output);

    let mut fmu = Instance::<Integrator<SAVES>>::new(Logger::silent());
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    // The bound declared with T is enforced by the shell, with the bound in the message.
    let refused = fmu.set_real(&[vr("T")], &[0.0]).unwrap_err();
    assert!(refused.message.contains("is not > 0"), "{}", refused.message);
    fmu.set_real(&[vr("T")], &[2.0]).unwrap();
    fmu.exit_initialization_mode().unwrap();

    fmu.set_real(&[vr("u")], &[1.0]).unwrap();
    assert_eq!(fmu.do_step(0.0, 2.0), Ok(Status::Ok));
    let mut y = [0.0];
    fmu.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], 1.0);

    // A finite input whose result is not: the step is undone and discarded.
    fmu.set_real(&[vr("u")], &[f64::MAX]).unwrap();
    assert_eq!(fmu.do_step(2.0, 1e300).unwrap_err().status, Status::Discard);
    fmu.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], 1.0, "the state before the step is kept");
}
