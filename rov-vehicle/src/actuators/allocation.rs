//! Thrust allocation for eight fixed thrusters (docs/actuators.md E11, E12; Fossen 2021,
//! §11.2): the allocation matrix B from the geometry, the minimum-norm allocation B⁺τ when
//! it fits the limits, and otherwise the largest producible fraction of the request.

use nalgebra::{Matrix2, SMatrix, SVector, SymmetricEigen, Vector2, Vector3, Vector6};
use std::f64::consts::FRAC_1_SQRT_2;

pub const THRUSTERS: usize = 8;
/// One thrust per thruster, N.
pub type Thrusts = SVector<f64, THRUSTERS>;
/// B: column i is the wrench of thruster i per newton of its thrust.
pub type AllocationMatrix = SMatrix<f64, 6, THRUSTERS>;
/// An orthonormal basis of the null space of B (8 thrusters, 6 degrees of freedom).
type NullSpace = SMatrix<f64, THRUSTERS, 2>;

/// Where a thruster sits and which way its positive thrust pushes the vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thruster {
    /// r, m, body frame (x forward, y starboard, z down), from the origin of the body frame.
    pub position: Vector3<f64>,
    /// d, a unit vector in the body frame.
    pub direction: Vector3<f64>,
}

impl Thruster {
    /// E11: the wrench of one newton of thrust, [d; r × d].
    pub fn wrench_per_newton(&self) -> Vector6<f64> {
        let moment = self.position.cross(&self.direction);
        Vector6::new(self.direction.x, self.direction.y, self.direction.z, moment.x, moment.y, moment.z)
    }

    /// The BlueROV2 Heavy: horizontal thrusters 1–4 at 45° in the corners, vertical
    /// thrusters 5–8 pushing up (−z). Signs chosen so that B is the published matrix
    /// (docs/actuators.md E11, checked in the tests).
    pub fn bluerov2_heavy() -> [Thruster; THRUSTERS] {
        let s = FRAC_1_SQRT_2;
        let horizontal = |x: f64, y: f64, dx: f64, dy: f64| Thruster {
            position: Vector3::new(x, y, 0.085),
            direction: Vector3::new(dx * s, dy * s, 0.0),
        };
        let vertical = |x: f64, y: f64| Thruster {
            position: Vector3::new(x, y, 0.0),
            direction: Vector3::new(0.0, 0.0, -1.0),
        };
        [
            horizontal(0.156, 0.111, 1.0, -1.0),
            horizontal(0.156, -0.111, 1.0, 1.0),
            horizontal(-0.156, 0.111, -1.0, -1.0),
            horizontal(-0.156, -0.111, -1.0, 1.0),
            vertical(0.12, 0.218),
            vertical(0.12, -0.218),
            vertical(-0.12, 0.218),
            vertical(-0.12, -0.218),
        ]
    }
}

/// E12: the thrust each thruster can give, N; `min` ≤ 0 ≤ `max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    pub min: f64,
    pub max: f64,
}

impl Limits {
    /// Blue Robotics T200 at 16 V (performance data, 2019).
    pub const T200_16V: Limits = Limits { min: -39.9, max: 51.5 };

    pub fn clamp(&self, f: f64) -> f64 {
        f.clamp(self.min, self.max)
    }
}

/// E11: B = [d_i; r_i × d_i], one column per thruster.
pub fn allocation_matrix(thrusters: &[Thruster; THRUSTERS]) -> AllocationMatrix {
    AllocationMatrix::from_fn(|row, i| thrusters[i].wrench_per_newton()[row])
}

/// What the allocation commands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Allocation {
    /// f, within the limits.
    pub thrust: Thrusts,
    /// α: B f = α τ_cmd; 1 when the request is producible.
    pub scale: f64,
}

/// The allocation of one vehicle: B, its pseudo-inverse and null space, and the limits.
#[derive(Debug, Clone)]
pub struct Allocator {
    b: AllocationMatrix,
    pseudo_inverse: SMatrix<f64, THRUSTERS, 6>,
    null_space: NullSpace,
    limits: Limits,
    /// Slack in the limits for round-off, N.
    tolerance: f64,
}

impl Allocator {
    /// Refuses a geometry whose B does not span all six degrees of freedom, and limits
    /// that do not admit zero thrust (α = 0 must be producible).
    pub fn new(thrusters: &[Thruster; THRUSTERS], limits: Limits) -> Result<Self, String> {
        if !(limits.min <= 0.0 && 0.0 <= limits.max && limits.min < limits.max) {
            return Err(format!(
                "the thrust limits must satisfy min <= 0 <= max, min < max; got min = {}, max = {}",
                limits.min, limits.max
            ));
        }
        let b = allocation_matrix(thrusters);
        // BᵀB is symmetric positive semi-definite: its eigenvectors of the two smallest
        // eigenvalues span the null space when B has rank 6.
        let eigen = SymmetricEigen::new(b.transpose() * b);
        let mut order: [usize; THRUSTERS] = std::array::from_fn(|i| i);
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        let largest = eigen.eigenvalues[order[THRUSTERS - 1]];
        let smallest_spanning = eigen.eigenvalues[order[2]];
        if !(smallest_spanning > 1e-10 * largest) {
            return Err(format!(
                "the thruster geometry does not span all six degrees of freedom (singular values of B: {:?})",
                order.map(|i| eigen.eigenvalues[i].max(0.0).sqrt())
            ));
        }
        let null_space = NullSpace::from_columns(&[
            eigen.eigenvectors.column(order[0]).into_owned(),
            eigen.eigenvectors.column(order[1]).into_owned(),
        ]);
        let gram_inverse = (b * b.transpose())
            .try_inverse()
            .ok_or("B Bᵀ is singular: the thruster geometry does not span all six degrees of freedom")?;
        let pseudo_inverse = b.transpose() * gram_inverse;
        let tolerance = 1e-9 * (limits.max - limits.min);
        Ok(Self { b, pseudo_inverse, null_space, limits, tolerance })
    }

    pub fn matrix(&self) -> &AllocationMatrix {
        &self.b
    }

    pub fn limits(&self) -> Limits {
        self.limits
    }

    /// Whether any thrust is at one of its limits (within the round-off slack).
    pub fn saturated(&self, thrust: &Thrusts) -> bool {
        let slack = self.slack();
        thrust.iter().any(|&f| f >= self.limits.max - slack || f <= self.limits.min + slack)
    }

    /// How far the thrusts are from the nearest limit (less the slack): continuous in the
    /// thrusts, and ≤ 0 exactly when [`Allocator::saturated`]. A model-exchange solver
    /// finds its zero crossings (docs/actuators.md, Outputs).
    pub fn saturation_margin(&self, thrust: &Thrusts) -> f64 {
        let slack = self.slack();
        thrust.iter().fold(f64::INFINITY, |margin, &f| {
            margin.min(self.limits.max - slack - f).min(f - (self.limits.min + slack))
        })
    }

    /// The event indicator of [`Allocator::saturated`] for a solver that holds the flag
    /// between events: the margin shifted by half the slack towards the flag's other value,
    /// so that it crosses zero where the flag must change and, evaluated at that crossing,
    /// the margin gives the new flag without doubt (≤ 0 entering, > 0 leaving). The margin
    /// is never below −slack (the commands stop at the limits), so both zeros are reached.
    pub fn saturation_indicator(&self, thrust: &Thrusts, saturated_now: bool) -> f64 {
        let shift = 0.5 * self.slack();
        let margin = self.saturation_margin(thrust);
        if saturated_now {
            margin - shift
        } else {
            margin + shift
        }
    }

    fn slack(&self) -> f64 {
        self.tolerance.max(1e-12 * (self.limits.max - self.limits.min))
    }

    /// E11: τ = B f.
    pub fn wrench(&self, thrust: &Thrusts) -> Vector6<f64> {
        self.b * thrust
    }

    /// E11: f = B⁺τ if it fits the limits; else, among the thrusts producing τ exactly,
    /// the one of least norm; and if none does, the least-norm thrust producing α τ for
    /// the largest producible α < 1, so the produced wrench keeps the request's direction.
    pub fn allocate(&self, tau_cmd: &Vector6<f64>) -> Allocation {
        let minimum_norm = self.pseudo_inverse * tau_cmd;
        if minimum_norm.iter().all(|&f| self.limits.min <= f && f <= self.limits.max) {
            return Allocation { thrust: minimum_norm, scale: 1.0 };
        }
        let (scale, vertex) = if self.polygon(&minimum_norm, 1.0).closest_to_origin().is_some() {
            (1.0, Vector2::zeros())
        } else {
            self.largest_producible_scale(&minimum_norm)
        };
        // The polygon at the largest α may be a single point, found within the tolerance;
        // the vertex that gave α is in it in any case.
        let z = self.polygon(&minimum_norm, scale).closest_to_origin().unwrap_or(vertex);
        let thrust = (minimum_norm * scale + self.null_space * z).map(|f| self.limits.clamp(f));
        Allocation { thrust, scale }
    }

    /// Whether some thrust within the limits produces `tau` exactly.
    pub fn is_producible(&self, tau: &Vector6<f64>) -> bool {
        self.polygon(&(self.pseudo_inverse * tau), 1.0).closest_to_origin().is_some()
    }

    /// The thrusts producing α τ are f = α f₀ + N z with f₀ = B⁺τ and z ∈ ℝ²; the limits
    /// make each thruster two half-planes in z.
    fn polygon(&self, minimum_norm: &Thrusts, scale: f64) -> Polygon {
        let mut sides = [(Vector2::zeros(), 0.0); 2 * THRUSTERS];
        for i in 0..THRUSTERS {
            let n = Vector2::new(self.null_space[(i, 0)], self.null_space[(i, 1)]);
            let f0 = scale * minimum_norm[i];
            sides[2 * i] = (n, self.limits.max - f0);
            sides[2 * i + 1] = (-n, f0 - self.limits.min);
        }
        Polygon { sides, tolerance: self.tolerance }
    }

    /// max α ∈ [0, 1] with lo ≤ α f₀ + N z ≤ hi for some z: a linear programme in (z, α)
    /// whose optimum is a vertex where three of the limits are active. With eight thrusters
    /// there are 8·7·6/6 · 2³ = 448 such triples, each a 3×3 solve: exact and fixed work.
    /// Returns α and the z of its vertex.
    fn largest_producible_scale(&self, minimum_norm: &Thrusts) -> (f64, Vector2<f64>) {
        // Row i of the constraint s (f_i ≤ hi or −f_i ≤ −lo): (s n_i, s f0_i) · (z, α) ≤ bound.
        let constraint = |i: usize, upper: bool| {
            let s = if upper { 1.0 } else { -1.0 };
            let row =
                Vector3::new(s * self.null_space[(i, 0)], s * self.null_space[(i, 1)], s * minimum_norm[i]);
            (row, if upper { self.limits.max } else { -self.limits.min })
        };
        let mut best = (0.0, Vector2::zeros());
        for i in 0..THRUSTERS {
            for j in i + 1..THRUSTERS {
                for k in j + 1..THRUSTERS {
                    for sides in 0..8u8 {
                        let [ci, cj, ck] = [(i, 1), (j, 2), (k, 4)]
                            .map(|(thruster, bit)| constraint(thruster, sides & bit != 0));
                        let a = nalgebra::Matrix3::from_rows(&[
                            ci.0.transpose(),
                            cj.0.transpose(),
                            ck.0.transpose(),
                        ]);
                        let Some(vertex) = a.try_inverse().map(|inv| inv * Vector3::new(ci.1, cj.1, ck.1))
                        else {
                            continue;
                        };
                        let alpha = vertex.z;
                        if alpha > best.0 && alpha <= 1.0 && self.fits(minimum_norm, alpha, vertex.xy()) {
                            best = (alpha, vertex.xy());
                        }
                    }
                }
            }
        }
        best
    }

    fn fits(&self, minimum_norm: &Thrusts, scale: f64, z: Vector2<f64>) -> bool {
        (minimum_norm * scale + self.null_space * z)
            .iter()
            .all(|&f| self.limits.min - self.tolerance <= f && f <= self.limits.max + self.tolerance)
    }
}

/// {z : aᵢ·z ≤ bᵢ}, bounded (each thruster's thrust is boxed and N has full column rank).
struct Polygon {
    sides: [(Vector2<f64>, f64); 2 * THRUSTERS],
    tolerance: f64,
}

impl Polygon {
    fn contains(&self, z: &Vector2<f64>) -> bool {
        self.sides.iter().all(|(a, b)| a.dot(z) <= b + self.tolerance)
    }

    /// The point of least norm, if the polygon is not empty: the origin if inside, else
    /// on the boundary: the foot of the perpendicular on a side, or a vertex.
    fn closest_to_origin(&self) -> Option<Vector2<f64>> {
        if self.contains(&Vector2::zeros()) {
            return Some(Vector2::zeros());
        }
        let feet = self
            .sides
            .iter()
            .filter(|(a, _)| a.norm_squared() > 0.0)
            .map(|(a, b)| a * (b / a.norm_squared()));
        let vertices = self.sides.iter().enumerate().flat_map(|(i, (ai, bi))| {
            self.sides[i + 1..].iter().filter_map(move |(aj, bj)| {
                Matrix2::from_rows(&[ai.transpose(), aj.transpose()])
                    .try_inverse()
                    .map(|inv| inv * Vector2::new(*bi, *bj))
            })
        });
        feet.chain(vertices)
            .filter(|z| self.contains(z))
            .min_by(|z, w| z.norm_squared().total_cmp(&w.norm_squared()))
    }
}
