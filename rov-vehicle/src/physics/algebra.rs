//! The vector operations the equations are written in: Fossen's skew-symmetric matrix
//! (E3, MSS `Smtrx`) and the halves of 6-vectors (ν = [ν₁; ν₂], η = [p; Θ]).

use nalgebra::{Matrix3, Vector3, Vector6};

use super::scalar::Real;

/// E3: skew-symmetric matrix S(a), S(a) b = a × b (MSS `Smtrx`).
pub fn smtrx<T: Real>(a: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    Matrix3::new(zero, -a[2], a[1], a[2], zero, -a[0], -a[1], a[0], zero)
}

/// The first three components of a 6-vector (ν₁, or the position part of η).
#[inline(always)]
pub fn upper<T: Real>(v: &Vector6<T>) -> Vector3<T> {
    Vector3::new(v[0], v[1], v[2])
}

/// The last three components of a 6-vector (ν₂, or the attitude part of η).
#[inline(always)]
pub fn lower<T: Real>(v: &Vector6<T>) -> Vector3<T> {
    Vector3::new(v[3], v[4], v[5])
}

/// [a; b] as a 6-vector.
#[inline(always)]
pub fn stack<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Vector6<T> {
    Vector6::new(a[0], a[1], a[2], b[0], b[1], b[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halves_stack_back() {
        let v = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        assert_eq!(stack(upper(&v), lower(&v)), v);
    }
}
