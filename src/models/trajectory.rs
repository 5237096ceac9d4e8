//! Trajectory: the reference source of SPEC §4 (`paper` = eq. 19, or a smooth `helix`).

use std::sync::OnceLock;

use crate::fmi::variables::{EnumerationType, POSE, POSE_ACCELERATION, POSE_RATE};
use crate::fmi::{Model, ModelInfo, StepError, TableBuilder, Values, Vec6Ref};
use crate::sources::trajectory::{paper, Heading, Helix};

pub static PROFILE: EnumerationType = EnumerationType {
    name: "TrajectoryProfile",
    items: &[
        ("paper", 1, "eq. 19 literally: straight climb, then a circle from t = 90 s (y_d jumps by 2 m there)"),
        ("helix", 2, "a smooth helix with the parameters helix.*"),
    ],
};

pub static HEADING: EnumerationType = EnumerationType {
    name: "HelixHeading",
    items: &[
        ("fixed", 1, "psi_d = helix.psi0"),
        (
            "tangent",
            2,
            "psi_d along the horizontal path velocity, offset by helix.psi0",
        ),
    ],
};

#[derive(Debug)]
pub struct Ports {
    eta_d: Vec6Ref,
    eta_d_dot: Vec6Ref,
    eta_d_ddot: Vec6Ref,
    profile: u32,
    center_x: u32,
    center_y: u32,
    z0: u32,
    radius: u32,
    period: u32,
    phase: u32,
    climb_rate: u32,
    heading: u32,
    psi0: u32,
}

fn definition() -> &'static (ModelInfo, Ports) {
    static DEFINITION: OnceLock<(ModelInfo, Ports)> = OnceLock::new();
    DEFINITION.get_or_init(|| {
        let mut t = TableBuilder::new();
        let eta_d = t.output6("eta_d", &POSE, "Desired position and Euler angles");
        let eta_d_dot = t.output6("eta_d_dot", &POSE_RATE, "Desired velocity in NED");
        let eta_d_ddot = t.output6(
            "eta_d_ddot",
            &POSE_ACCELERATION,
            "Desired acceleration in NED",
        );
        let profile = t.enumeration_parameter("profile", &PROFILE, 1, "Reference profile");
        let h = Helix::default();
        let center_x = t.real_parameter(
            "helix.center_x",
            Some("m"),
            h.center[0],
            "Helix centre, north",
        );
        let center_y = t.real_parameter(
            "helix.center_y",
            Some("m"),
            h.center[1],
            "Helix centre, east",
        );
        let z0 = t.real_parameter(
            "helix.z0",
            Some("m"),
            h.z0,
            "Helix depth at t = 0 (down positive)",
        );
        let radius = t.real_parameter_min("helix.radius", Some("m"), h.radius, 0.0, "Helix radius");
        let period = t.real_parameter_min(
            "helix.period",
            Some("s"),
            h.period,
            0.0,
            "Time for one turn",
        );
        let phase = t.real_parameter(
            "helix.phase",
            Some("rad"),
            h.phase,
            "Phase of the turn at t = 0",
        );
        let climb_rate = t.real_parameter(
            "helix.climb_rate",
            Some("m/s"),
            h.climb_rate,
            "dz/dt (negative climbs)",
        );
        let heading = t.enumeration_parameter(
            "helix.heading",
            &HEADING,
            h.heading as i32,
            "Desired heading along the helix",
        );
        let psi0 = t.real_parameter(
            "helix.psi0",
            Some("rad"),
            h.psi0,
            "Heading (fixed) or heading offset (tangent)",
        );
        let info = ModelInfo::new(
            "Trajectory",
            "Trajectory",
            "Reference trajectory with analytic derivatives: the paper's eq. 19 or a smooth helix",
            t.finish(),
            (0.0, 200.0, None, 0.1),
        );
        let ports = Ports {
            eta_d,
            eta_d_dot,
            eta_d_ddot,
            profile,
            center_x,
            center_y,
            z0,
            radius,
            period,
            phase,
            climb_rate,
            heading,
            psi0,
        };
        (info, ports)
    })
}

fn ports() -> &'static Ports {
    &definition().1
}

#[derive(Debug, Clone)]
pub enum Trajectory {
    Paper,
    Helix(Helix),
}

impl Model for Trajectory {
    fn info() -> &'static ModelInfo {
        &definition().0
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, String> {
        let p = ports();
        match values.integer(p.profile) {
            1 => Ok(Self::Paper),
            2 => {
                let code = values.integer(p.heading);
                let helix = Helix {
                    center: [values.real(p.center_x), values.real(p.center_y)],
                    z0: values.real(p.z0),
                    radius: values.real(p.radius),
                    period: values.real(p.period),
                    phase: values.real(p.phase),
                    climb_rate: values.real(p.climb_rate),
                    heading: Heading::from_code(code)
                        .ok_or_else(|| format!("helix.heading must be 1 or 2, got {code}"))?,
                    psi0: values.real(p.psi0),
                };
                helix.validate()?;
                Ok(Self::Helix(helix))
            }
            other => Err(format!(
                "profile must be 1 (paper) or 2 (helix), got {other}"
            )),
        }
    }

    fn evaluate(&self, values: &mut Values, time: f64) -> Result<(), String> {
        let p = ports();
        let r = match self {
            Self::Paper => paper(time),
            Self::Helix(h) => h.at(time),
        };
        values.set_vec6(p.eta_d, &r.eta_d);
        values.set_vec6(p.eta_d_dot, &r.eta_d_dot);
        values.set_vec6(p.eta_d_ddot, &r.eta_d_ddot);
        Ok(())
    }

    fn step(&mut self, _values: &Values, _time: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }
}
