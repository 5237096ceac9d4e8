//! Vehicle parameters (docs/model.md §2, vehicle parameter sets) and the derived rigid-body + hydrodynamic model that
//! evaluates the equations of motion E1–E6.

use nalgebra::{ArrayStorage, Matrix3, Matrix6, Matrix6x3, SMatrix, SVector, Vector3, Vector6};

use super::algebra::{lower, smtrx, stack, upper};
use super::kinematics::{Jacobian, PitchSingularity};
use super::kinetics::{
    coriolis_force, coriolis_jacobian, coriolis_jacobian_linear, damping_force, damping_jacobian, gvect,
    gvect_attitude_jacobian, gvect_sin_cos, rigid_body_mass_matrix, symmetrize,
};
use super::scalar::{join, split, Real};

/// Physical parameters of a vehicle, as a user sets them (SI units, {b} frame, FRD).
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Dry mass m (kg).
    pub mass: f64,
    /// Water density ρ (kg/m³).
    pub rho: f64,
    /// Displaced volume ∇ (m³).
    pub volume: f64,
    /// Gravitational acceleration g (m/s²).
    pub gravity: f64,
    /// Centre of gravity r_g in {b} (m).
    pub r_g: Vector3<f64>,
    /// Centre of buoyancy r_b in {b} (m).
    pub r_b: Vector3<f64>,
    /// Inertia tensor about the centre of gravity I_g (kg·m²); symmetrised on use.
    pub inertia: Matrix3<f64>,
    /// Added mass M_A (kg, kg·m, kg·m²); symmetrised on use.
    pub added_mass: Matrix6<f64>,
    /// Linear damping D_L diagonal.
    pub linear_damping: Vector6<f64>,
    /// Quadratic damping D_Q diagonal.
    pub quadratic_damping: Vector6<f64>,
}

impl Vehicle {
    /// BlueROV2 Heavy after von Benzon et al. 2022 (J. Mar. Sci. Eng. 10, 1898).
    pub fn bluerov2_heavy() -> Self {
        Self {
            mass: 13.5,
            rho: 1000.0,
            volume: 0.0134,
            gravity: 9.82,
            r_g: Vector3::zeros(),
            r_b: Vector3::new(0.0, 0.0, -0.01),
            inertia: Matrix3::from_diagonal(&Vector3::new(0.26, 0.23, 0.37)),
            added_mass: Matrix6::from_diagonal(&Vector6::new(6.36, 7.12, 18.68, 0.189, 0.135, 0.222)),
            linear_damping: Vector6::new(13.7, 0.0, 33.0, 0.0, 0.8, 0.0),
            quadratic_damping: Vector6::new(141.0, 217.0, 190.0, 1.19, 0.47, 1.5),
        }
    }

    /// Work-class RexROV (UUV Simulator `uuv_descriptions`, after Berg 2012), in FRD.
    pub fn rexrov() -> Self {
        #[rustfmt::skip]
        let added_mass = Matrix6::new(
            779.79, -6.8773, -103.32, 8.5426, -165.54, -7.8033,
            -6.8773, 1222.0, 51.29, 409.44, -5.8488, 62.726,
            -103.32, 51.29, 3659.9, 6.1112, -386.42, 10.774,
            8.5426, 409.44, 6.1112, 534.9, -10.027, 21.019,
            -165.54, -5.8488, -386.42, -10.027, 842.69, -1.1162,
            -7.8033, 62.726, 10.775, 21.019, -1.1162, 224.32,
        );
        Self {
            mass: 1862.87,
            rho: 1028.0,
            volume: 1.83826,
            gravity: 9.81,
            r_g: Vector3::zeros(),
            r_b: Vector3::new(0.0, 0.0, -0.3),
            inertia: Matrix3::new(525.39, -1.44, -33.41, -1.44, 794.2, 2.6, -33.41, 2.6, 691.23),
            added_mass,
            linear_damping: Vector6::new(74.82, 69.48, 728.4, 268.8, 309.77, 105.0),
            quadratic_damping: Vector6::new(748.22, 992.53, 1821.01, 672.0, 774.44, 523.27),
        }
    }

    /// Weight W = m g (N).
    pub fn weight(&self) -> f64 {
        self.mass * self.gravity
    }

    /// Buoyancy B = ρ g ∇ (N).
    pub fn buoyancy(&self) -> f64 {
        self.rho * self.gravity * self.volume
    }
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::bluerov2_heavy()
    }
}

/// Why a parameter set does not describe a vehicle the equations can simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidVehicle(pub String);

impl std::fmt::Display for InvalidVehicle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The vehicle with its derived matrices, ready to evaluate E1–E6.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleModel {
    /// M = M_RB + M_A (E3), symmetric positive definite.
    pub mass_matrix: Matrix6<f64>,
    /// M⁻¹, precomputed once.
    pub mass_matrix_inv: Matrix6<f64>,
    /// M_RB and the symmetrised M_A of M, kept apart for E9: in a current the rigid body
    /// moves with ν and the added mass with the relative velocity ν_r.
    pub rigid_body_mass: Matrix6<f64>,
    pub added_mass: Matrix6<f64>,
    pub linear_damping: Vector6<f64>,
    pub quadratic_damping: Vector6<f64>,
    pub weight: f64,
    pub buoyancy: f64,
    pub r_g: Vector3<f64>,
    pub r_b: Vector3<f64>,
}

impl VehicleModel {
    /// Checks the parameters and forms M (E3) and M⁻¹.
    pub fn new(vehicle: &Vehicle) -> Result<Self, InvalidVehicle> {
        let bad = |what: String| Err(InvalidVehicle(what));
        if !(vehicle.mass > 0.0) {
            return bad(format!("mass must be > 0 kg, got {}", vehicle.mass));
        }
        if !(vehicle.rho > 0.0) {
            return bad(format!("water density must be > 0, got {}", vehicle.rho));
        }
        if !(vehicle.volume >= 0.0) {
            return bad(format!("displaced volume must be >= 0, got {}", vehicle.volume));
        }
        if !(vehicle.gravity > 0.0) {
            return bad(format!("gravity must be > 0, got {}", vehicle.gravity));
        }
        let all_finite = vehicle.r_g.iter().all(|x| x.is_finite())
            && vehicle.r_b.iter().all(|x| x.is_finite())
            && vehicle.inertia.iter().all(|x| x.is_finite())
            && vehicle.added_mass.iter().all(|x| x.is_finite());
        if !all_finite {
            return bad("vehicle parameters must be finite".into());
        }
        for (name, d) in [
            ("linear damping D_L", &vehicle.linear_damping),
            ("quadratic damping D_Q", &vehicle.quadratic_damping),
        ] {
            if let Some(i) = d.iter().position(|x| !(*x >= 0.0 && x.is_finite())) {
                return bad(format!("{name}[{}] must be finite and >= 0, got {}", i + 1, d[i]));
            }
        }
        let inertia = (vehicle.inertia + vehicle.inertia.transpose()) * 0.5;
        let rigid_body_mass = rigid_body_mass_matrix(vehicle.mass, &vehicle.r_g, &inertia);
        let added_mass = symmetrize(&vehicle.added_mass);
        let mass_matrix = rigid_body_mass + added_mass;
        let Some(cholesky) = mass_matrix.cholesky() else {
            return bad("M = M_RB + M_A is not positive definite".into());
        };
        Ok(Self {
            mass_matrix,
            mass_matrix_inv: cholesky.inverse(),
            rigid_body_mass,
            added_mass,
            linear_damping: vehicle.linear_damping,
            quadratic_damping: vehicle.quadratic_damping,
            weight: vehicle.weight(),
            buoyancy: vehicle.buoyancy(),
            r_g: vehicle.r_g,
            r_b: vehicle.r_b,
        })
    }

    /// E4: C(ν) w.
    #[inline]
    pub fn coriolis_force<T: Real>(&self, nu: &Vector6<T>, w: &Vector6<T>) -> Vector6<T> {
        coriolis_force(&self.mass_matrix, nu, w)
    }

    /// E5: D(ν) w.
    #[inline]
    pub fn damping_force<T: Real>(&self, nu: &Vector6<T>, w: &Vector6<T>) -> Vector6<T> {
        damping_force(&self.linear_damping, &self.quadratic_damping, nu, w)
    }

    /// E6: g(η).
    #[inline]
    pub fn restoring_force<T: Real>(&self, eta: &Vector6<T>) -> Vector6<T> {
        gvect(self.weight, self.buoyancy, eta[4], eta[3], &self.r_g, &self.r_b)
    }

    /// E2 solved for the body acceleration: ν̇ = M⁻¹ (τ − C(ν)ν − D(ν)ν − g(η)),
    /// with `tau` the sum of all external forces τ + τ_d.
    #[inline]
    pub fn acceleration<T: Real>(&self, eta: &Vector6<T>, nu: &Vector6<T>, tau: &Vector6<T>) -> Vector6<T> {
        self.acceleration_with_restoring(&self.restoring_force(eta), nu, tau)
    }

    /// E2 with g(η) given.
    #[inline(always)]
    fn acceleration_with_restoring<T: Real>(
        &self,
        restoring: &Vector6<T>,
        nu: &Vector6<T>,
        tau: &Vector6<T>,
    ) -> Vector6<T> {
        let internal = self.coriolis_force(nu, nu) + self.damping_force(nu, nu) + restoring;
        T::mat_vec(&self.mass_matrix_inv, &(tau - internal))
    }

    /// E9 solved for the body acceleration in a current that is constant in {n}, given
    /// g(η) and the current in {b}, v_b = Rᵀ(Θ) v_c:
    /// ν_r = ν − [v_b; 0], ν̇_c = [−ω × v_b; 0] and
    /// ν̇ = M⁻¹ (τ − C_RB(ν)ν − C_A(ν_r)ν_r − D(ν_r)ν_r − g(η) + M_A ν̇_c).
    #[inline(always)]
    fn acceleration_in_current<T: Real>(
        &self,
        restoring: &Vector6<T>,
        nu: &Vector6<T>,
        tau: &Vector6<T>,
        current_body: &Vector3<T>,
    ) -> Vector6<T> {
        let zero = Vector3::zeros();
        let nu_r = nu - stack(*current_body, zero);
        let nu_c_dot = stack(-lower(nu).cross(current_body), zero);
        let internal = coriolis_force(&self.rigid_body_mass, nu, nu)
            + coriolis_force(&self.added_mass, &nu_r, &nu_r)
            + self.damping_force(&nu_r, &nu_r)
            + restoring
            - T::mat_vec(&self.added_mass, &nu_c_dot);
        T::mat_vec(&self.mass_matrix_inv, &(tau - internal))
    }

    /// E1 + E2 (E9 in a current v_c in {n}): the state derivative ẋ = [J(η)ν; ν̇] of
    /// x = [η; ν], in any scalar type: `f64` ([`Self::state_derivative`]) or `Dual64`
    /// ([`Self::state_derivative_directional`]). `None` is still water: E2 exactly, with
    /// the operations of E2 (so results without a current do not change by a bit).
    #[inline(always)]
    pub fn state_derivative_generic<T: Real>(
        &self,
        state: &SVector<T, 12>,
        tau: &Vector6<T>,
        current: Option<&Vector3<T>>,
    ) -> Result<SVector<T, 12>, PitchSingularity> {
        let eta: Vector6<T> = state.fixed_rows::<6>(0).into_owned();
        let nu: Vector6<T> = state.fixed_rows::<6>(6).into_owned();
        let rhs = self.right_hand_side(&eta, &nu, tau, current)?;
        let mut x_dot = SVector::<T, 12>::zeros();
        x_dot.fixed_rows_mut::<6>(0).copy_from(&rhs.eta_dot);
        x_dot.fixed_rows_mut::<6>(6).copy_from(&rhs.nu_dot);
        Ok(x_dot)
    }

    /// E1 + E2 (E9 in a current) with the intermediate J(η) and current in {b}.
    #[inline(always)]
    fn right_hand_side<T: Real>(
        &self,
        eta: &Vector6<T>,
        nu: &Vector6<T>,
        tau: &Vector6<T>,
        current: Option<&Vector3<T>>,
    ) -> Result<RightHandSide<T>, PitchSingularity> {
        let j = Jacobian::new(eta)?;
        let eta_dot = j.apply(nu);
        // g(η) from the sines and cosines J(η) already holds: the same values as
        // `restoring_force(eta)`, without evaluating them twice.
        let ((sphi, cphi), (sth, cth)) = j.roll_pitch_sin_cos();
        let restoring =
            gvect_sin_cos(self.weight, self.buoyancy, (sth, cth), (sphi, cphi), &self.r_g, &self.r_b);
        let current_body = current.map(|v_c| T::mat3_vec(&j.r.transpose(), v_c));
        let nu_dot = match &current_body {
            None => self.acceleration_with_restoring(&restoring, nu, tau),
            Some(v_b) => self.acceleration_in_current(&restoring, nu, tau, v_b),
        };
        Ok(RightHandSide { j, current_body, eta_dot, nu_dot })
    }

    /// E1 + E2: the state derivative ẋ = f(x, τ) = [J(η)ν; ν̇] of x = [η; ν].
    #[inline]
    pub fn state_derivative(
        &self,
        state: &PlantState,
        tau: &Vector6<f64>,
    ) -> Result<PlantState, PitchSingularity> {
        self.state_derivative_generic(state, tau, None)
    }

    /// E1 + E9: ẋ = f(x, τ, v_c) in the current `v_c` (m/s, {n}, constant in {n}); a zero
    /// current is E2 exactly ([`Self::state_derivative`], bit for bit).
    #[inline(always)]
    pub fn state_derivative_in_current(
        &self,
        state: &PlantState,
        tau: &Vector6<f64>,
        v_c: &Vector3<f64>,
    ) -> Result<PlantState, PitchSingularity> {
        self.state_derivative_generic(state, tau, flowing(v_c))
    }

    /// f(x, τ) and its exact directional derivative ∂f/∂x·dx + ∂f/∂τ·dτ (forward mode,
    /// dual numbers; no finite differences). `tau` is the total external force τ + τ_d.
    /// The value part is bit-identical to [`Self::state_derivative`]. Where a component
    /// of ν is exactly 0, the slope of |νᵢ| in D(ν) is taken as 0 (see
    /// [`super::kinetics::damping_force`]); the plant's f is differentiable there anyway.
    pub fn state_derivative_directional(
        &self,
        x: &PlantState,
        tau: &Vector6<f64>,
        dx: &PlantState,
        dtau: &Vector6<f64>,
    ) -> Result<(PlantState, PlantState), PitchSingularity> {
        let f = self.state_derivative_generic(&join(x, dx), &join(tau, dtau), None)?;
        Ok(split(&f))
    }

    /// As [`Self::state_derivative_directional`] in the current `v_c`, also along dv_c.
    #[allow(clippy::too_many_arguments)]
    pub fn state_derivative_directional_in_current(
        &self,
        x: &PlantState,
        tau: &Vector6<f64>,
        v_c: &Vector3<f64>,
        dx: &PlantState,
        dtau: &Vector6<f64>,
        dv_c: &Vector3<f64>,
    ) -> Result<(PlantState, PlantState), PitchSingularity> {
        let current = (flowing(v_c).is_some() || *dv_c != Vector3::zeros()).then(|| join(v_c, dv_c));
        let f = self.state_derivative_generic(&join(x, dx), &join(tau, dtau), current.as_ref())?;
        Ok(split(&f))
    }

    /// E2's ν̇ (the output `nu_dot`) and its exact directional derivative along (dη, dν, dτ).
    /// The value part is bit-identical to [`Self::acceleration`].
    pub fn acceleration_directional(
        &self,
        eta: &Vector6<f64>,
        nu: &Vector6<f64>,
        tau: &Vector6<f64>,
        d_eta: &Vector6<f64>,
        d_nu: &Vector6<f64>,
        d_tau: &Vector6<f64>,
    ) -> (Vector6<f64>, Vector6<f64>) {
        split(&self.acceleration(&join(eta, d_eta), &join(nu, d_nu), &join(tau, d_tau)))
    }

    /// f(x, τ) and the full Jacobian [∂f/∂x ∂f/∂τ ∂f/∂v_c] (12×21, [`PlantJacobian`]) in
    /// still water, in closed form (docs/model.md E13). The ∂f/∂v_c columns are the slope of
    /// E9 at v_c = 0. f is bit-identical to [`Self::state_derivative`]; the Jacobian agrees
    /// with [`Self::state_derivative_directional_in_current`] along each unit vector to
    /// round-off (where a component of ν_r is exactly 0 the slope of |ν_r,ᵢ| is 0 in both).
    pub fn state_jacobian(
        &self,
        x: &PlantState,
        tau: &Vector6<f64>,
    ) -> Result<(PlantState, PlantJacobian), PitchSingularity> {
        self.state_jacobian_in_current(x, tau, &Vector3::zeros())
    }

    /// E13: [`Self::state_jacobian`] in the current `v_c` (E9; E2 at v_c = 0), with f
    /// bit-identical to [`Self::state_derivative_in_current`]. What the form of E1, E9
    /// fixes is filled in directly: ∂f/∂p = 0, ∂f/∂τ = [0; M⁻¹], ∂η̇/∂ν = J(η),
    /// ∂η̇/∂v_c = 0. The rest, with F the internal force of E9 (ν̇ = M⁻¹(τ − F)) and the
    /// current in {b}, v_b = Rᵀv_c:
    ///
    /// ```text
    /// ∂η̇/∂Θ   = [R (aₖ × ν₁); ∂T/∂Θₖ ν₂]ₖ, aₖ = T⁻¹eₖ     (Jacobian::attitude_partials)
    /// ∂ν̇/∂ν   = −M⁻¹ ∂F/∂ν                             (Self::internal_force_jacobian)
    /// ∂ν̇/∂v_b = −∂ν̇/∂ν₁ − [S(ω); 0]
    /// ∂ν̇/∂v_c = ∂ν̇/∂v_b Rᵀ
    /// ∂ν̇/∂Θ   = −M⁻¹ ∂g/∂Θ + ∂ν̇/∂v_b S(v_b) T⁻¹
    /// ```
    ///
    /// The current enters F through ν_r = ν − [v_b; 0], where C_A and D see it as −ν₁, and
    /// through M_A ν̇_c, so ∂F/∂ν₁ + ∂F/∂v_b = ∂(C_RB(ν)ν)/∂ν₁ + M_A[:, 1..3] S(ω); C_RB's
    /// part is M_RB[:, 1..3] S(ω), the sum M[:, 1..3] S(ω), and M⁻¹ takes it to [S(ω); 0]
    /// (docs/model.md E13). With ∂g/∂ψ = 0 the ψ column of ∂ν̇/∂Θ is 0 in still water.
    pub fn state_jacobian_in_current(
        &self,
        x: &PlantState,
        tau: &Vector6<f64>,
        v_c: &Vector3<f64>,
    ) -> Result<(PlantState, PlantJacobian), PitchSingularity> {
        let (eta, nu) = (x.eta(), x.nu());
        let RightHandSide { j, current_body, eta_dot, nu_dot } =
            self.right_hand_side(&eta, &nu, tau, flowing(v_c))?;
        let f = PlantState::from_parts(&eta_dot, &nu_dot);
        let mut jacobian = ZERO_JACOBIAN;

        // η̇ = J(η)ν (E1).
        jacobian.fixed_view_mut::<6, 3>(0, 3).copy_from(&j.attitude_partials(&nu, &upper(&eta_dot)));
        jacobian.fixed_view_mut::<3, 3>(0, 6).copy_from(&j.r);
        jacobian.fixed_view_mut::<3, 3>(3, 9).copy_from(&j.t);

        // ν̇ = M⁻¹(τ − F) (E2, E9). The products with −M⁻¹ are formed in place (gemm with
        // α = −1, β = 0: the zeros there are not read).
        let m_inv = &self.mass_matrix_inv;
        let d_force = self.internal_force_jacobian(&nu, current_body.as_ref());
        jacobian.fixed_view_mut::<6, 6>(6, 6).gemm(-1.0, m_inv, &d_force, 0.0);
        jacobian.fixed_view_mut::<6, 6>(6, 12).copy_from(m_inv);
        // g(η) depends on φ and θ alone (E6); ∂ν̇/∂ψ comes from the current alone.
        let ((sphi, cphi), (sth, cth)) = j.roll_pitch_sin_cos();
        let d_restoring = gvect_attitude_jacobian(
            self.weight,
            self.buoyancy,
            (sth, cth),
            (sphi, cphi),
            &self.r_g,
            &self.r_b,
        );
        jacobian.fixed_view_mut::<6, 2>(6, 3).gemm(-1.0, m_inv, &d_restoring, 0.0);
        // The current in {b}: ∂ν̇/∂v_b, then through v_b = Rᵀv_c and v_b(Θ).
        let s_omega = smtrx(&lower(&nu));
        let d_current_body =
            Matrix6x3::from_fn(|i, k| -jacobian[(6 + i, 6 + k)] - if i < 3 { s_omega[(i, k)] } else { 0.0 });
        jacobian.fixed_view_mut::<6, 3>(6, 18).copy_from(&(d_current_body * j.r.transpose()));
        if let Some(v_b) = &current_body {
            let d_attitude = d_current_body * j.body_vector_attitude_partials(v_b);
            let mut view = jacobian.fixed_view_mut::<6, 3>(6, 3);
            view += d_attitude;
        }
        Ok((f, jacobian))
    }

    /// E13: ∂F/∂ν for the internal force of E9,
    /// F = C_RB(ν)ν + C_A(ν_r)ν_r + D(ν_r)ν_r + g(η) − M_A ν̇_c, given the current in {b},
    /// v_b = Rᵀ v_c (`None` in still water). With ν̇_c = [−ω × v_b; 0] = [S(v_b) ω; 0]:
    ///
    /// ```text
    /// ∂F/∂ν = ∂(C_RB(ν)ν)/∂ν + ∂(C_A(ν_r)ν_r)/∂ν_r + diag(D_L + 2 D_Q ∘ |ν_r|)
    ///         − M_A [[0, S(v_b)], [0, 0]]
    /// ```
    ///
    /// ∂(C(ν)ν)/∂ν is linear in ν and in M, so the two Coriolis terms are
    /// ∂(C(ν)ν)/∂ν (C from the full M, as in still water) less ∂(C_A(ν)ν)/∂ν at ν = [v_b; 0].
    /// In still water (E2, ν_r = ν) ∂F/∂ν = ∂(C(ν)ν)/∂ν + diag(D_L + 2 D_Q ∘ |ν|).
    #[inline(always)]
    fn internal_force_jacobian(
        &self,
        nu: &Vector6<f64>,
        current_body: Option<&Vector3<f64>>,
    ) -> Matrix6<f64> {
        let mut d_force = coriolis_jacobian(&self.mass_matrix, nu);
        let nu_r = match current_body {
            None => *nu,
            Some(v_b) => {
                d_force -= coriolis_jacobian_linear(&self.added_mass, v_b);
                let added_mass_linear = Matrix6x3::from_fn(|i, k| self.added_mass[(i, k)]);
                let mut d_omega = d_force.fixed_columns_mut::<3>(3);
                d_omega -= added_mass_linear * smtrx(v_b);
                nu - stack(*v_b, Vector3::zeros())
            }
        };
        let d_damping = damping_jacobian(&self.linear_damping, &self.quadratic_damping, &nu_r);
        for i in 0..6 {
            d_force[(i, i)] += d_damping[i];
        }
        d_force
    }

    /// Kinetic energy ½ νᵀ M ν (J).
    pub fn kinetic_energy(&self, nu: &Vector6<f64>) -> f64 {
        0.5 * nu.dot(&(self.mass_matrix * nu))
    }
}

/// `Some(v_c)` where the water moves; at v_c = 0 E9 is E2, and E2's operations are used.
#[inline]
fn flowing(v_c: &Vector3<f64>) -> Option<&Vector3<f64>> {
    (*v_c != Vector3::zeros()).then_some(v_c)
}

/// E1 + E2 at one point, with the J(η) and current in {b} it was formed from.
struct RightHandSide<T: Real> {
    j: Jacobian<T>,
    current_body: Option<Vector3<T>>,
    eta_dot: Vector6<T>,
    nu_dot: Vector6<T>,
}

/// The plant state x = [η; ν] ∈ ℝ¹².
pub type PlantState = SVector<f64, 12>;

/// [∂f/∂x ∂f/∂τ ∂f/∂v_c] of ẋ = f(x, τ, v_c) (E13): 12 rows (ẋ), 12 + 6 + 3 columns
/// (x = [η; ν], then τ, then the current v_c).
pub type PlantJacobian = SMatrix<f64, 12, 21>;

/// The 12×21 zero matrix, as a constant (`zeros()` fills it element by element).
const ZERO_JACOBIAN: PlantJacobian = PlantJacobian::from_array_storage(ArrayStorage([[0.0; 12]; 21]));

/// Splitting and joining x = [η; ν].
pub trait StateParts {
    fn from_parts(eta: &Vector6<f64>, nu: &Vector6<f64>) -> Self;
    fn eta(&self) -> Vector6<f64>;
    fn nu(&self) -> Vector6<f64>;
}

impl StateParts for PlantState {
    fn from_parts(eta: &Vector6<f64>, nu: &Vector6<f64>) -> Self {
        let mut x = PlantState::zeros();
        x.fixed_rows_mut::<6>(0).copy_from(eta);
        x.fixed_rows_mut::<6>(6).copy_from(nu);
        x
    }
    fn eta(&self) -> Vector6<f64> {
        self.fixed_rows::<6>(0).into_owned()
    }
    fn nu(&self) -> Vector6<f64> {
        self.fixed_rows::<6>(6).into_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        for vehicle in [Vehicle::bluerov2_heavy(), Vehicle::rexrov()] {
            let model = VehicleModel::new(&vehicle).unwrap();
            let m = model.mass_matrix;
            assert!((m - m.transpose()).norm() < 1e-12);
            assert!(m.symmetric_eigenvalues().iter().all(|&l| l > 0.0));
            assert!((m * model.mass_matrix_inv - Matrix6::identity()).norm() < 1e-10);
        }
    }

    #[test]
    fn bad_parameters_are_refused() {
        let mut v = Vehicle::bluerov2_heavy();
        v.mass = -1.0;
        assert!(VehicleModel::new(&v).is_err());
        let mut v = Vehicle::bluerov2_heavy();
        v.added_mass[(2, 2)] = -100.0;
        assert!(VehicleModel::new(&v).is_err());
        let mut v = Vehicle::bluerov2_heavy();
        v.quadratic_damping[0] = -1.0;
        assert!(VehicleModel::new(&v).is_err());
    }

    #[test]
    fn restoring_moment_rights_the_vehicle() {
        // r_b above r_g (z up is negative): roll and pitch moments oppose the tilt.
        let model = VehicleModel::new(&Vehicle::bluerov2_heavy()).unwrap();
        let g = model.restoring_force(&Vector6::new(0.0, 0.0, 0.0, 0.2, -0.3, 0.0));
        // g enters E2 on the left: the restoring moment on the vehicle is −g.
        assert!(-g[3] < 0.0, "roll moment must oppose positive roll");
        assert!(-g[4] > 0.0, "pitch moment must oppose negative pitch");
    }
}
