//! Feedthrough: every output is its input, for every variable type the exporter supports:
//! Real (FMI 3.0 Float64), Integer (Int32), Boolean and Enumeration, and a Real parameter.
//! Strings, binaries, Float32 and the 8-, 16- and 64-bit integers of FMI 3.0 are not
//! supported by the exporter, so this Feedthrough has none.

use fmu_shell::{
    BooleanRef, DefaultExperiment, EnumRef, Enumeration, IntegerRef, Model, Port, RealRef, TableBuilder,
    Values, ANY,
};

/// The items of `Enumeration_input` and `Enumeration_output`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Option_ {
    Option1,
    Option2,
}

pub const OPTION: Enumeration<Option_> = Enumeration {
    type_name: "Option",
    items: &[(Option_::Option1, "Option 1", "First option"), (Option_::Option2, "Option 2", "Second option")],
};

pub struct Ports {
    pub fixed_parameter: RealRef,
    pub real_in: RealRef,
    pub real_out: RealRef,
    pub integer_in: IntegerRef,
    pub integer_out: IntegerRef,
    pub boolean_in: BooleanRef,
    pub boolean_out: BooleanRef,
    pub enumeration_in: EnumRef<Option_>,
    pub enumeration_out: EnumRef<Option_>,
}

/// Memoryless: the outputs follow the inputs at once.
#[derive(Debug, Clone, PartialEq)]
pub struct Feedthrough;

impl Model for Feedthrough {
    const NAME: &'static str = "Feedthrough";
    const DESCRIPTION: &'static str = "A model to test different variable types";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 2.0, tolerance: None, step_size: 0.1 };
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let p = Ports {
            fixed_parameter: t.real("Float64_fixed_parameter", None, 0.0, ANY, "A fixed Real parameter"),
            real_in: t.input("Float64_continuous_input", None, "A continuous Real input"),
            real_out: t.output("Float64_continuous_output", None, "Float64_continuous_input, passed through"),
            integer_in: t.integer_input("Int32_input", 0, ANY, "An Integer input"),
            integer_out: t.integer_output("Int32_output", "Int32_input, passed through"),
            boolean_in: t.boolean_input("Boolean_input", false, "A Boolean input"),
            boolean_out: t.boolean_output("Boolean_output", "Boolean_input, passed through"),
            enumeration_in: t.enumeration_input("Enumeration_input", &OPTION, Option_::Option1, "An input"),
            enumeration_out: t.enumeration_output(
                "Enumeration_output",
                &OPTION,
                "Enumeration_input, passed through",
            ),
        };
        t.depends_on(&p.real_out, [&p.real_in as &dyn Port]);
        t.depends_on(&p.integer_out, [&p.integer_in as &dyn Port]);
        t.depends_on(&p.boolean_out, [&p.boolean_in as &dyn Port]);
        t.depends_on(&p.enumeration_out, [&p.enumeration_in as &dyn Port]);
        p
    }

    fn initialize(_p: &Ports, _values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(Self)
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, _time: f64) -> Result<(), String> {
        values.set_real(p.real_out, values.real(p.real_in));
        let integer = values.integer(p.integer_in);
        values.as_mut_slice()[p.integer_out.0 as usize] = f64::from(integer);
        values.set_boolean(p.boolean_out, values.boolean(p.boolean_in));
        let option = values.enumeration(p.enumeration_in)?;
        values.as_mut_slice()[p.enumeration_out.0 as usize] = f64::from(OPTION.code(option));
        Ok(())
    }
}
