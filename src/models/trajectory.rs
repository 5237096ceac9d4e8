//! Trajectory: the reference source of docs/model.md §5 (`paper` = the paper's
//! eq. 19, or a smooth `helix`), with analytic first and second derivatives.

use crate::fmi::{
    DefaultExperiment, EnumRef, Enumeration, EventUpdate, Model, RealRef, TableBuilder, Values, Vec6Ref, ANY,
    NON_NEGATIVE, POSITIVE,
};
use crate::models::components::{POSE, POSE_ACCELERATION, POSE_RATE};
use crate::sources::trajectory::{paper, Heading, Helix, PAPER_SWITCH_TIME};

/// Which reference the source produces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    Paper,
    Helix,
}

/// The FMI items of [`Profile`].
pub const PROFILE: Enumeration<Profile> = Enumeration {
    type_name: "TrajectoryProfile",
    items: &[
        (
            Profile::Paper,
            "paper",
            "eq. 19 literally: straight climb, then a circle from t = 90 s (y_d jumps by 2 m there)",
        ),
        (Profile::Helix, "helix", "a smooth helix with the parameters helix.*"),
    ],
};

/// The FMI items of [`Heading`].
pub const HEADING: Enumeration<Heading> = Enumeration {
    type_name: "HelixHeading",
    items: &[
        (Heading::Fixed, "fixed", "psi_d = helix.psi0"),
        (Heading::Tangent, "tangent", "psi_d along the horizontal path velocity, offset by helix.psi0"),
    ],
};

#[derive(Debug)]
pub struct Ports {
    eta_d: Vec6Ref,
    eta_d_dot: Vec6Ref,
    eta_d_ddot: Vec6Ref,
    profile: EnumRef<Profile>,
    center_x: RealRef,
    center_y: RealRef,
    z0: RealRef,
    radius: RealRef,
    period: RealRef,
    phase: RealRef,
    climb_rate: RealRef,
    heading: EnumRef<Heading>,
    psi0: RealRef,
}

#[derive(Debug, Clone)]
pub enum Trajectory {
    Paper,
    Helix(Helix),
}

impl Model for Trajectory {
    const NAME: &'static str = "Trajectory";
    const DESCRIPTION: &'static str =
        "Reference trajectory with analytic derivatives: the paper's eq. 19 or a smooth helix";
    const DEFAULT_EXPERIMENT: DefaultExperiment =
        DefaultExperiment { start_time: 0.0, stop_time: 200.0, tolerance: None, step_size: 0.1 };
    type Ports = Ports;

    fn declare(t: &mut TableBuilder) -> Ports {
        let h = Helix::default();
        Ports {
            eta_d: t.output6("eta_d", &POSE, "Desired position and Euler angles"),
            eta_d_dot: t.output6("eta_d_dot", &POSE_RATE, "Desired velocity in NED"),
            eta_d_ddot: t.output6("eta_d_ddot", &POSE_ACCELERATION, "Desired acceleration in NED"),
            profile: t.enumeration("profile", &PROFILE, Profile::Paper, "Reference profile"),
            center_x: t.real("helix.center_x", Some("m"), h.center[0], ANY, "Helix centre, north"),
            center_y: t.real("helix.center_y", Some("m"), h.center[1], ANY, "Helix centre, east"),
            z0: t.real("helix.z0", Some("m"), h.z0, ANY, "Helix depth at t = 0 (down positive)"),
            radius: t.real("helix.radius", Some("m"), h.radius, NON_NEGATIVE, "Helix radius"),
            period: t.real("helix.period", Some("s"), h.period, POSITIVE, "Time for one turn"),
            phase: t.real("helix.phase", Some("rad"), h.phase, ANY, "Phase of the turn at t = 0"),
            climb_rate: t.real("helix.climb_rate", Some("m/s"), h.climb_rate, ANY, "dz/dt (negative climbs)"),
            heading: t.enumeration("helix.heading", &HEADING, h.heading, "Desired heading along the helix"),
            psi0: t.real(
                "helix.psi0",
                Some("rad"),
                h.psi0,
                ANY,
                "Heading (fixed) or heading offset (tangent)",
            ),
        }
    }

    fn initialize(p: &Ports, values: &Values, _start_time: f64) -> Result<Self, String> {
        Ok(match values.enumeration(p.profile)? {
            Profile::Paper => Self::Paper,
            Profile::Helix => Self::Helix(Helix {
                center: [values.real(p.center_x), values.real(p.center_y)],
                z0: values.real(p.z0),
                radius: values.real(p.radius),
                period: values.real(p.period),
                phase: values.real(p.phase),
                climb_rate: values.real(p.climb_rate),
                heading: values.enumeration(p.heading)?,
                psi0: values.real(p.psi0),
            }),
        })
    }

    /// Model exchange: eq. 19's switch at 90 s is a time event, so a solver stops on it
    /// instead of integrating across the jump.
    fn event(&mut self, _p: &Ports, _values: &Values, time: f64) -> Result<EventUpdate, String> {
        let next = matches!(self, Self::Paper) && time < PAPER_SWITCH_TIME;
        Ok(EventUpdate { next_time_event: next.then_some(PAPER_SWITCH_TIME), ..EventUpdate::default() })
    }

    fn evaluate(&self, p: &Ports, values: &mut Values, time: f64) -> Result<(), String> {
        let r = match self {
            Self::Paper => paper(time),
            Self::Helix(h) => h.at(time),
        };
        values.set_vec6(p.eta_d, &r.eta_d);
        values.set_vec6(p.eta_d_dot, &r.eta_d_dot);
        values.set_vec6(p.eta_d_ddot, &r.eta_d_ddot);
        Ok(())
    }
}
