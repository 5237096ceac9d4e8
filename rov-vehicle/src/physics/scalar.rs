//! The scalar the equations are written over, so that one text of E1–E8 gives both the
//! values (`f64`) and their exact forward-mode directional derivatives (`Dual64`, a value
//! and one tangent, from the `num-dual` crate).
//!
//! The equations of [`super::kinematics`], [`super::kinetics`], [`super::vehicle`] and
//! [`crate::control`] are generic over [`Real`]. Instantiated for `f64` they are the plain
//! model, with the same operations in the same order as a hand-written f64 version: every
//! f64 operation of [`Real`] is the primitive itself. Instantiated for `Dual64` they carry
//! a tangent along, and the value part of every `Dual64` operation here is the very f64
//! operation the plain path performs, so the value that comes with a derivative is
//! bit-identical to the plain value. Where num-dual's own operation would round the value
//! differently (its quotient multiplies by a reciprocal) or has a derivative convention we
//! do not want (its |x| has slope ±1 at 0), [`Real`] has its own method.
//!
//! Derivative conventions at the points where the function is not differentiable:
//! - |x| ([`Real::abs`]): slope sign(x), and 0 at x = 0 (the mean of the one-sided slopes).
//! - clamp(x, lo, hi) ([`Real::clamp`]): slope 1 for lo ≤ x ≤ hi (bounds included), 0
//!   outside, where the value is clipped.
//! - angle wrapping ([`Real::wrap_to_pi`]): slope 1 (the jump by 2π is a relabelling).

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign, Matrix3, SMatrix, SVector, Vector3};
pub use num_dual::Dual64;
use num_traits::{One, Zero};

use crate::math::{self, wrap_to_pi};

/// A real number as the equations use it: `f64`, or `Dual64` for a value with its
/// directional derivative. Model parameters stay `f64`; they enter through the mixed
/// operations (`x * p`, `x + p`, [`Real::mat_vec`]).
pub trait Real:
    nalgebra::Scalar
    + Copy
    + Debug
    + Zero
    + One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant (zero derivative).
    fn constant(value: f64) -> Self;
    /// The value part.
    fn value(self) -> f64;
    /// (sin x, cos x).
    fn sin_cos(self) -> (Self, Self);
    /// self / rhs, with the value rounded as the f64 division rounds it.
    fn quot(self, rhs: Self) -> Self;
    /// |x|, with slope sign(x) and 0 at x = 0.
    fn abs(self) -> Self;
    /// x clamped to [lo, hi]; slope 1 inside (bounds included), 0 where clipped.
    fn clamp(self, lo: f64, hi: f64) -> Self;
    /// The angle wrapped to (−π, π]; slope 1.
    fn wrap_to_pi(self) -> Self;
    /// m v for a constant matrix m.
    fn mat_vec<const R: usize, const C: usize>(
        m: &SMatrix<f64, R, C>,
        v: &SVector<Self, C>,
    ) -> SVector<Self, R>;
    /// m v with both of this type (a 3×3 block of J(η) applied to a velocity).
    fn mat3_vec(m: &Matrix3<Self>, v: &Vector3<Self>) -> Vector3<Self>;
}

impl Real for f64 {
    #[inline(always)]
    fn constant(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        math::sin_cos(self)
    }
    #[inline(always)]
    fn quot(self, rhs: Self) -> Self {
        self / rhs
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn clamp(self, lo: f64, hi: f64) -> Self {
        f64::clamp(self, lo, hi)
    }
    #[inline(always)]
    fn wrap_to_pi(self) -> Self {
        wrap_to_pi(self)
    }
    #[inline(always)]
    fn mat_vec<const R: usize, const C: usize>(
        m: &SMatrix<f64, R, C>,
        v: &SVector<Self, C>,
    ) -> SVector<Self, R> {
        m * v
    }
    #[inline(always)]
    fn mat3_vec(m: &Matrix3<Self>, v: &Vector3<Self>) -> Vector3<Self> {
        m * v
    }
}

/// sign(x) with sign(0) = 0 (and 0 for NaN).
#[inline(always)]
fn sign0(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl Real for Dual64 {
    #[inline(always)]
    fn constant(value: f64) -> Self {
        Dual64::new(value, 0.0)
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = math::sin_cos(self.re);
        (Dual64::new(s, self.eps * c), Dual64::new(c, -self.eps * s))
    }
    #[inline(always)]
    fn quot(self, rhs: Self) -> Self {
        let q = self.re / rhs.re;
        Dual64::new(q, (self.eps - q * rhs.eps) / rhs.re)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Dual64::new(self.re.abs(), self.eps * sign0(self.re))
    }
    #[inline(always)]
    fn clamp(self, lo: f64, hi: f64) -> Self {
        let inside = self.re >= lo && self.re <= hi;
        Dual64::new(self.re.clamp(lo, hi), if inside { self.eps } else { 0.0 })
    }
    #[inline(always)]
    fn wrap_to_pi(self) -> Self {
        Dual64::new(wrap_to_pi(self.re), self.eps)
    }
    #[inline(always)]
    fn mat_vec<const R: usize, const C: usize>(
        m: &SMatrix<f64, R, C>,
        v: &SVector<Self, C>,
    ) -> SVector<Self, R> {
        let (re, eps) = split(v);
        join(&(m * re), &(m * eps))
    }
    #[inline(always)]
    fn mat3_vec(m: &Matrix3<Self>, v: &Vector3<Self>) -> Vector3<Self> {
        // (A + εA')(x + εx') = Ax + ε(A'x + Ax'); Ax is the f64 product itself.
        let a = m.map(|e| e.re);
        let a_eps = m.map(|e| e.eps);
        let (x, x_eps) = split(v);
        join(&(a * x), &(a_eps * x + a * x_eps))
    }
}

/// The dual vector value + ε·direction.
#[inline(always)]
pub fn join<const N: usize>(value: &SVector<f64, N>, direction: &SVector<f64, N>) -> SVector<Dual64, N> {
    SVector::from_fn(|i, _| Dual64::new(value[i], direction[i]))
}

/// (value, direction) of a dual vector.
#[inline(always)]
pub fn split<const N: usize>(v: &SVector<Dual64, N>) -> (SVector<f64, N>, SVector<f64, N>) {
    (v.map(|x| x.re), v.map(|x| x.eps))
}

/// A constant vector in the scalar type T.
#[inline(always)]
pub fn lift<T: Real, const N: usize>(v: &SVector<f64, N>) -> SVector<T, N> {
    v.map(T::constant)
}

/// d ∘ v for a constant vector d (component-wise gains and damping coefficients).
#[inline(always)]
pub fn scale<T: Real, const N: usize>(d: &SVector<f64, N>, v: &SVector<T, N>) -> SVector<T, N> {
    SVector::from_fn(|i, _| v[i] * d[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_parts_match_f64_bit_for_bit() {
        let (a, b) = (0.3712f64, -1.9031f64);
        let (da, db) = (Dual64::new(a, 0.7), Dual64::new(b, -0.2));
        assert_eq!(da.quot(db).re.to_bits(), (a / b).to_bits());
        assert_eq!(Real::sin_cos(da).0.re.to_bits(), math::sin(a).to_bits());
        assert_eq!(Real::sin_cos(da).1.re.to_bits(), math::cos(a).to_bits());
        assert_eq!(
            Real::sin_cos(da),
            (Dual64::new(math::sin(a), 0.7 * math::cos(a)), Dual64::new(math::cos(a), -0.7 * math::sin(a)))
        );
        let m = Matrix3::new(0.1, 0.2, -0.3, 1.0 / 3.0, 0.5, 0.6, -0.7, 0.8, 0.9);
        let v = Vector3::new(0.4, -1.0 / 7.0, 2.5);
        let dv = join(&v, &Vector3::new(1.0, 2.0, 3.0));
        let mv = m * v;
        let dmv = Dual64::mat_vec(&m, &dv);
        let dm = m.map(|e| Dual64::new(e, 0.5));
        let dmv3 = Dual64::mat3_vec(&dm, &dv);
        for i in 0..3 {
            assert_eq!(dmv[i].re.to_bits(), mv[i].to_bits());
            assert_eq!(dmv3[i].re.to_bits(), mv[i].to_bits());
        }
    }

    #[test]
    fn kink_conventions() {
        assert_eq!(Real::abs(Dual64::new(0.0, 1.0)).eps, 0.0);
        assert_eq!(Real::abs(Dual64::new(-2.0, 1.0)).eps, -1.0);
        assert_eq!(Real::clamp(Dual64::new(2.0, 1.0), -1.0, 1.0), Dual64::new(1.0, 0.0));
        assert_eq!(Real::clamp(Dual64::new(2.0, 1.0), -1.0, 1.0).eps, 0.0);
        assert_eq!(Real::clamp(Dual64::new(1.0, 1.0), -1.0, 1.0).eps, 1.0);
        let q = Dual64::new(3.0, 1.0).quot(Dual64::new(2.0, 0.5));
        assert!((q.eps - (1.0 * 2.0 - 3.0 * 0.5) / 4.0).abs() < 1e-15);
        let w = Real::wrap_to_pi(Dual64::new(4.0, 0.25));
        assert_eq!(w.eps, 0.25);
        assert!((w.re - (4.0 - std::f64::consts::TAU)).abs() < 1e-15);
    }
}
