//! Fossen's 6-DOF kinetics terms (docs/model.md E3–E6), named after the MSS toolbox
//! (`Smtrx`, `m2c`, `gvect`). Products such as C(ν)w are formed directly from cross
//! products rather than by building the 6×6 matrix: same equations, a third of the work.
//! The state-dependent terms are generic over the scalar ([`Real`]); parameters are f64.

use nalgebra::{Matrix3, Matrix6, Matrix6x2, Vector3, Vector6};

use super::algebra::{lower, smtrx, stack, upper};
use super::scalar::Real;

/// E3: rigid-body mass matrix about the body origin,
/// M_RB = [[m I₃, −m S(r_g)], [m S(r_g), I_o]], I_o = I_g − m S(r_g)².
pub fn rigid_body_mass_matrix(mass: f64, r_g: &Vector3<f64>, inertia_cg: &Matrix3<f64>) -> Matrix6<f64> {
    let s = smtrx(r_g);
    let inertia_origin = inertia_cg - mass * s * s;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * mass));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-mass * s));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(mass * s));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia_origin);
    m
}

/// (M + Mᵀ)/2, as E4 requires before forming C.
pub fn symmetrize(m: &Matrix6<f64>) -> Matrix6<f64> {
    (m + m.transpose()) * 0.5
}

/// E4 as a matrix: Fossen's skew-symmetric parametrisation (MSS `m2c`) of a symmetric M,
/// C(ν) = [[0, −S(M₁₁ν₁+M₁₂ν₂)], [−S(M₁₁ν₁+M₁₂ν₂), −S(M₂₁ν₁+M₂₂ν₂)]].
pub fn m2c<T: Real>(m: &Matrix6<f64>, nu: &Vector6<T>) -> Matrix6<T> {
    let (a, b) = momentum_blocks(m, nu);
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-smtrx(&a)));
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-smtrx(&a)));
    c.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-smtrx(&b)));
    c
}

/// E4 as a product: C(ν) w with C from `m2c(M, ν)`, without building C.
/// With a = M₁₁ν₁+M₁₂ν₂ and b = M₂₁ν₁+M₂₂ν₂: C(ν) w = [−a × w₂; −a × w₁ − b × w₂].
/// C is linear in M, so m2c(M_RB, ν) + m2c(M_A, ν) = m2c(M_RB + M_A, ν).
#[inline(always)]
pub fn coriolis_force<T: Real>(m: &Matrix6<f64>, nu: &Vector6<T>, w: &Vector6<T>) -> Vector6<T> {
    let (a, b) = momentum_blocks(m, nu);
    let w1 = upper(w);
    let w2 = lower(w);
    stack(-a.cross(&w2), -a.cross(&w1) - b.cross(&w2))
}

/// Linear and angular momentum blocks (a, b) = (M₁₁ν₁+M₁₂ν₂, M₂₁ν₁+M₂₂ν₂) = M ν split in two.
#[inline(always)]
fn momentum_blocks<T: Real>(m: &Matrix6<f64>, nu: &Vector6<T>) -> (Vector3<T>, Vector3<T>) {
    let p = T::mat_vec(m, nu);
    (upper(&p), lower(&p))
}

/// E5: D(ν) w with D(ν) = D_L + diag(D_Q ∘ |ν|).
///
/// The derivative of |νᵢ| is taken as sign(νᵢ), and 0 at νᵢ = 0 (see [`Real::abs`]). For
/// the plant's D(ν)ν this choice does not matter (D_Q|νᵢ|νᵢ has slope 2D_Q|νᵢ|, 0 at 0);
/// for MCSMC's D(ν)ν_r it picks the mean of the two one-sided slopes at νᵢ = 0.
#[inline(always)]
pub fn damping_force<T: Real>(
    d_lin: &Vector6<f64>,
    d_quad: &Vector6<f64>,
    nu: &Vector6<T>,
    w: &Vector6<T>,
) -> Vector6<T> {
    Vector6::from_fn(|i, _| (nu[i].abs() * d_quad[i] + d_lin[i]) * w[i])
}

/// E6: restoring forces and moments g(η) in {b} (MSS `gvect`), W weight, B buoyancy,
/// r_g centre of gravity, r_b centre of buoyancy.
#[inline(always)]
pub fn gvect<T: Real>(
    weight: f64,
    buoyancy: f64,
    theta: T,
    phi: T,
    r_g: &Vector3<f64>,
    r_b: &Vector3<f64>,
) -> Vector6<T> {
    gvect_sin_cos(weight, buoyancy, theta.sin_cos(), phi.sin_cos(), r_g, r_b)
}

/// E6 from (sin θ, cos θ) and (sin φ, cos φ), for a caller that has them already (the
/// plant's right-hand side takes them from J(η)).
#[inline(always)]
pub fn gvect_sin_cos<T: Real>(
    weight: f64,
    buoyancy: f64,
    (sth, cth): (T, T),
    (sphi, cphi): (T, T),
    r_g: &Vector3<f64>,
    r_b: &Vector3<f64>,
) -> Vector6<T> {
    let (w, b) = (weight, buoyancy);
    let (xg, yg, zg) = (r_g[0], r_g[1], r_g[2]);
    let (xb, yb, zb) = (r_b[0], r_b[1], r_b[2]);
    // The constant factor is written second (x * c = c * x exactly): each term is
    // ((constant · trig) · trig) as in MSS `gvect`.
    Vector6::new(
        sth * (w - b),
        cth * -(w - b) * sphi,
        cth * -(w - b) * cphi,
        cth * -(yg * w - yb * b) * cphi + cth * (zg * w - zb * b) * sphi,
        sth * (zg * w - zb * b) + cth * (xg * w - xb * b) * cphi,
        cth * -(xg * w - xb * b) * sphi - sth * (yg * w - yb * b),
    )
}

/// E13 (E4 differentiated): ∂(C(ν)ν)/∂ν for C = m2c(M, ·). C(ν)ν is bilinear in ν, so
/// ∂(C(ν)ν)/∂ν eₖ = C(ν)eₖ + C(eₖ)ν, with C(eₖ)ν = [ν₂ × δa; ν₁ × δa + ν₂ × δb] from the
/// product form of E4, (δa; δb) = M eₖ the k-th column of M:
/// ∂(C(ν)ν)/∂ν = C(ν) + [[S(ν₂), 0], [S(ν₁), S(ν₂)]] M.
#[inline(always)]
pub fn coriolis_jacobian(m: &Matrix6<f64>, nu: &Vector6<f64>) -> Matrix6<f64> {
    let (nu1, nu2) = (upper(nu), lower(nu));
    let c = m2c(m, nu);
    let columns: [Vector6<f64>; 6] = std::array::from_fn(|k| {
        let da = Vector3::new(m[(0, k)], m[(1, k)], m[(2, k)]);
        let db = Vector3::new(m[(3, k)], m[(4, k)], m[(5, k)]);
        let c_e_nu = stack(nu2.cross(&da), nu1.cross(&da) + nu2.cross(&db));
        Vector6::from_fn(|i, _| c[(i, k)] + c_e_nu[i])
    });
    Matrix6::from_columns(&columns)
}

/// E13: [`coriolis_jacobian`] at a velocity ν = [v; 0] with no angular part (the current in
/// {b}), where [[S(ν₂), 0], [S(ν₁), S(ν₂)]] M = [[0, 0], [S(v), 0]] M: column k is
/// C(ν)eₖ + [0; v × δa], δa the upper half of the k-th column of M.
#[inline(always)]
pub fn coriolis_jacobian_linear(m: &Matrix6<f64>, v: &Vector3<f64>) -> Matrix6<f64> {
    let c = m2c(m, &stack(*v, Vector3::zeros()));
    let columns: [Vector6<f64>; 6] = std::array::from_fn(|k| {
        let da = Vector3::new(m[(0, k)], m[(1, k)], m[(2, k)]);
        let c_e_nu = v.cross(&da);
        Vector6::from_fn(|i, _| c[(i, k)] + if i < 3 { 0.0 } else { c_e_nu[i - 3] })
    });
    Matrix6::from_columns(&columns)
}

/// E13 (E5 differentiated): the diagonal of ∂(D(ν)ν)/∂ν, D_L + 2 D_Q ∘ |ν| (the slope of
/// D_Q,ᵢ|νᵢ|νᵢ is 2 D_Q,ᵢ|νᵢ|, 0 at νᵢ = 0).
#[inline(always)]
pub fn damping_jacobian(d_lin: &Vector6<f64>, d_quad: &Vector6<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| 2.0 * d_quad[i] * nu[i].abs() + d_lin[i])
}

/// E13 (E6 differentiated): ∂g/∂(φ, θ); g does not depend on ψ. E6 is
/// g(η) = −[(W − B) d; (W r_g − B r_b) × d] with d = Rᵀe₃ = [−sθ, cθ sφ, cθ cφ] the
/// downward direction in {b}, so ∂g/∂Θₖ = −[(W − B) ∂d/∂Θₖ; (W r_g − B r_b) × ∂d/∂Θₖ] with
/// ∂d/∂φ = [0, cθ cφ, −cθ sφ] and ∂d/∂θ = [−cθ, −sθ sφ, −sθ cφ].
#[inline(always)]
pub fn gvect_attitude_jacobian(
    weight: f64,
    buoyancy: f64,
    (sth, cth): (f64, f64),
    (sphi, cphi): (f64, f64),
    r_g: &Vector3<f64>,
    r_b: &Vector3<f64>,
) -> Matrix6x2<f64> {
    // −[(W − B) δd; c × δd] = [(B − W) δd; δd × c], c = W r_g − B r_b.
    let lever = r_g * weight - r_b * buoyancy;
    let column = |dd: Vector3<f64>| stack(dd * (buoyancy - weight), dd.cross(&lever));
    Matrix6x2::from_columns(&[
        column(Vector3::new(0.0, cth * cphi, -cth * sphi)),
        column(Vector3::new(-cth, -sth * sphi, -sth * cphi)),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smtrx_is_cross_product() {
        let a = Vector3::new(1.0, -2.0, 0.5);
        let b = Vector3::new(0.3, 0.7, -1.1);
        assert!((smtrx(&a) * b - a.cross(&b)).norm() < 1e-15);
    }

    /// E13 uses that C_RB(ν)ν sees the linear velocity only through M_RB:
    /// ∂(C_RB(ν)ν)/∂ν₁ = M_RB[:, 1..3] S(ν₂) (Fossen's velocity-independent C_RB).
    #[test]
    fn rigid_body_coriolis_linear_velocity_columns() {
        let m_rb = rigid_body_mass_matrix(
            20.0,
            &Vector3::new(0.03, -0.02, 0.05),
            &Matrix3::new(1.0, 0.1, 0.0, 0.1, 2.0, 0.05, 0.0, 0.05, 3.0),
        );
        let nu = Vector6::new(0.3, -0.2, 0.1, 0.4, -0.5, 0.6);
        let d = coriolis_jacobian(&m_rb, &nu);
        let expected = m_rb.fixed_columns::<3>(0) * smtrx(&lower(&nu));
        assert!((d.fixed_columns::<3>(0) - expected).norm() < 1e-13 * expected.norm());
        // and the whole Jacobian is the derivative of C(ν)ν (central differences, exact for
        // a quadratic up to round-off).
        let h = 1e-4;
        for k in 0..6 {
            let e = Vector6::from_fn(|i, _| if i == k { h } else { 0.0 });
            let (p, q) = (nu + e, nu - e);
            let fd = (coriolis_force(&m_rb, &p, &p) - coriolis_force(&m_rb, &q, &q)) / (2.0 * h);
            assert!((d.column(k) - fd).norm() < 1e-10);
        }
    }

    #[test]
    fn coriolis_product_matches_matrix_and_is_skew() {
        let mut m = rigid_body_mass_matrix(
            20.0,
            &Vector3::new(0.01, -0.02, 0.05),
            &Matrix3::new(1.0, 0.1, 0.0, 0.1, 2.0, 0.05, 0.0, 0.05, 3.0),
        );
        m += Matrix6::from_diagonal(&Vector6::new(5.0, 6.0, 7.0, 0.5, 0.6, 0.7));
        let nu = Vector6::new(0.3, -0.2, 0.1, 0.4, -0.5, 0.6);
        let w = Vector6::new(1.0, 2.0, 3.0, -1.0, 0.5, 0.25);
        let c = m2c(&m, &nu);
        assert!((c + c.transpose()).norm() < 1e-14);
        assert!((c * w - coriolis_force(&m, &nu, &w)).norm() < 1e-13);
    }
}
