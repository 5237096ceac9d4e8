//! The FMI 3.0 layouts and descriptions of every FMU of the catalogue: each vector and
//! matrix is one array, each table variable is reached once, derivative arrays match their
//! state arrays, and the two forms have their own tokens.

use rov_fmu::fmi::layout::{Form, Layout, Target};
use rov_fmu::fmi::{instantiation_token, model_description3_xml};

#[test]
fn every_vector_and_matrix_is_one_array_and_every_table_variable_is_reached_once() {
    for entry in rov_fmu::catalogue() {
        let info = (entry.info)();
        for form in [Form::Array, Form::Scalar] {
            let layout = Layout::new(info, form);
            let mut reached = vec![0; info.variables.len()];
            for (vr, v) in (0..).zip(&layout.variables) {
                if let Target::Table { first, len } = v.target {
                    for t in first..first + len {
                        reached[t as usize] += 1;
                        assert_eq!(layout.of_table[t as usize], vr);
                    }
                    assert_eq!(v.dimensions.iter().product::<u32>().max(1), len);
                }
            }
            assert!(reached.iter().all(|&n| n == 1), "{}", info.model_identifier);
            if form == Form::Scalar {
                assert!((0..).zip(&layout.of_table).all(|(t, &vr)| t == vr), "scalar form is the identity");
            } else {
                // No element of an indexed port is left as a scalar.
                assert!(layout.variables.iter().all(|v| !v.name.contains('[')), "{}", info.model_identifier);
            }
        }
    }
}

/// Every array of state derivatives is the derivative of one whole array of states, in
/// order: otherwise its `derivative` attribute would name the wrong elements.
#[test]
fn derivative_arrays_match_state_arrays() {
    for entry in rov_fmu::catalogue() {
        let info = (entry.info)();
        let layout = Layout::new(info, Form::Array);
        for v in &layout.variables {
            let Target::Table { first, len } = v.target else { continue };
            let elements = &info.variables[first as usize..(first + len) as usize];
            let Some(state) = elements[0].derivative_of else { continue };
            let Target::Table { first: s, len: n } =
                layout.variables[layout.of_table[state as usize] as usize].target
            else {
                panic!("a state is a table variable")
            };
            assert_eq!((s, n), (state, len), "{}", v.name);
            assert!(elements.iter().zip(state..).all(|(e, s)| e.derivative_of == Some(s)), "{}", v.name);
        }
    }
}

#[test]
fn forms_have_distinct_tokens_and_one_independent_variable() {
    for entry in rov_fmu::catalogue() {
        let info = (entry.info)();
        let array = instantiation_token(info, Form::Array);
        let scalar = instantiation_token(info, Form::Scalar);
        assert!(array != scalar && array != info.guid && scalar != info.guid);
        for form in [Form::Array, Form::Scalar] {
            let xml = model_description3_xml(info, form);
            assert_eq!(xml.matches("causality=\"independent\"").count(), 1);
            assert!(xml.contains(&format!("instantiationToken=\"{}\"", instantiation_token(info, form))));
        }
    }
}
