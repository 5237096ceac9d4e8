//! The vehicle parameters of SPEC §2 as FMU parameters, declared once for the plant and
//! for the controllers' nominal models (same names, so one parameter set fits all).

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::fmi::variables::{Components, BODY_FORCE};
use crate::fmi::{TableBuilder, Values, Vec6Ref};
use crate::physics::Vehicle;

/// Value references of the vehicle parameters.
#[derive(Debug, Clone, Copy)]
pub struct VehicleParameters {
    mass: u32,
    rho: u32,
    volume: u32,
    gravity: u32,
    r_g: u32,
    r_b: u32,
    /// I_g[1,1] … I_g[3,3], row-major.
    inertia: u32,
    /// M_A[1,1] … M_A[6,6], row-major.
    added_mass: u32,
    linear_damping: Vec6Ref,
    quadratic_damping: Vec6Ref,
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// Units of a force per velocity in each degree of freedom (D_L, and the MCSMC gain K_D).
pub const LINEAR_DAMPING_UNITS: [Option<&str>; 6] = [
    Some("N.s/m"),
    Some("N.s/m"),
    Some("N.s/m"),
    Some("N.m.s/rad"),
    Some("N.m.s/rad"),
    Some("N.m.s/rad"),
];
const DOF: Components = BODY_FORCE;

fn dof_name(i: usize) -> &'static str {
    ["surge", "sway", "heave", "roll", "pitch", "yaw"][i]
}

impl VehicleParameters {
    /// Declares the parameters with `defaults` as start values.
    pub fn declare(t: &mut TableBuilder, defaults: &Vehicle, whose: &str) -> Self {
        let mass = t.real_parameter_min(
            "m",
            Some("kg"),
            defaults.mass,
            0.0,
            &format!("{whose} mass m"),
        );
        let rho =
            t.real_parameter_min("rho", Some("kg/m3"), defaults.rho, 0.0, "water density rho");
        let volume = t.real_parameter_min(
            "volume",
            Some("m3"),
            defaults.volume,
            0.0,
            &format!("{whose} displaced volume (buoyancy B = rho g volume)"),
        );
        let gravity = t.real_parameter_min(
            "g",
            Some("m/s2"),
            defaults.gravity,
            0.0,
            "gravitational acceleration g",
        );
        let point = |t: &mut TableBuilder, name: &str, value: &Vector3<f64>, what: &str| {
            let first = t.real_parameter(
                &format!("{name}[1]"),
                Some("m"),
                value[0],
                &format!("{what}, x (forward)"),
            );
            for i in 1..3 {
                t.real_parameter(
                    &format!("{name}[{}]", i + 1),
                    Some("m"),
                    value[i],
                    &format!("{what}, {}", ["", "y (starboard)", "z (down)"][i]),
                );
            }
            first
        };
        let r_g = point(
            t,
            "r_g",
            &defaults.r_g,
            &format!("{whose} centre of gravity in the body frame"),
        );
        let r_b = point(
            t,
            "r_b",
            &defaults.r_b,
            &format!("{whose} centre of buoyancy in the body frame"),
        );
        let inertia = t.variables_len();
        for (i, row) in AXES.iter().enumerate() {
            for (j, column) in AXES.iter().enumerate() {
                t.real_parameter(
                    &format!("I_g[{},{}]", i + 1, j + 1),
                    Some("kg.m2"),
                    defaults.inertia[(i, j)],
                    &format!(
                        "{whose} inertia about the centre of gravity, {row}{column} (symmetrised)"
                    ),
                );
            }
        }
        let added_mass = t.variables_len();
        for i in 0..6 {
            for j in 0..6 {
                let unit = match (i < 3, j < 3) {
                    (true, true) => "kg",
                    (false, false) => "kg.m2",
                    _ => "kg.m",
                };
                t.real_parameter(
                    &format!("M_A[{},{}]", i + 1, j + 1),
                    Some(unit),
                    defaults.added_mass[(i, j)],
                    &format!(
                        "{whose} added mass, {} force from {} acceleration (symmetrised)",
                        dof_name(i),
                        dof_name(j)
                    ),
                );
            }
        }
        let linear_damping = t.real_parameter6(
            "D_L",
            &DOF,
            LINEAR_DAMPING_UNITS,
            defaults.linear_damping.into(),
            &format!("{whose} linear damping"),
        );
        let quadratic_damping = t.real_parameter6(
            "D_Q",
            &DOF,
            [
                Some("N.s2/m2"),
                Some("N.s2/m2"),
                Some("N.s2/m2"),
                Some("N.m.s2/rad2"),
                Some("N.m.s2/rad2"),
                Some("N.m.s2/rad2"),
            ],
            defaults.quadratic_damping.into(),
            &format!("{whose} quadratic damping"),
        );
        Self {
            mass,
            rho,
            volume,
            gravity,
            r_g,
            r_b,
            inertia,
            added_mass,
            linear_damping,
            quadratic_damping,
        }
    }

    /// The vehicle the current parameter values describe.
    pub fn read(&self, values: &Values) -> Vehicle {
        let v3 = |first: u32| Vector3::from_fn(|i, _| values.real(first + i as u32));
        Vehicle {
            mass: values.real(self.mass),
            rho: values.real(self.rho),
            volume: values.real(self.volume),
            gravity: values.real(self.gravity),
            r_g: v3(self.r_g),
            r_b: v3(self.r_b),
            inertia: Matrix3::from_fn(|i, j| values.real(self.inertia + (3 * i + j) as u32)),
            added_mass: Matrix6::from_fn(|i, j| values.real(self.added_mass + (6 * i + j) as u32)),
            linear_damping: values.vec6(self.linear_damping),
            quadratic_damping: values.vec6(self.quadratic_damping),
        }
    }
}
