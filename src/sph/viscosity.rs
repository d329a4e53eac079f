//! Viscous terms of the momentum equation (docs/formulation.md eq. 16): Monaghan's artificial viscosity
//! (eq. 17, beta = 0) and the laminar term of Morris, Fox & Zhu (1997).

/// The seed's regulariser eta^2 = 0.001 h^2 in the denominators of eqs. 16-17.
pub const REGULARISER: f64 = 1e-3;

/// Eq. 17: Pi_ij = -alpha c_ij mu_ij / rho_ij for approaching pairs, 0 otherwise, with
/// mu_ij = h u_ij . x_ij / (r^2 + eta^2); `approach` = u_ij . x_ij, `inv_r2_rho` =
/// 1/((r^2 + eta^2) rho_ij). Without a branch: min(u_ij . x_ij, 0) vanishes for receding
/// pairs, about half of them, whose branch would mispredict.
#[inline]
pub fn artificial_viscosity(alpha: f64, c_ij: f64, h: f64, approach: f64, inv_r2_rho: f64) -> f64 {
    -alpha * c_ij * h * approach.min(0.0) * inv_r2_rho
}

/// Eq. 16, laminar term: m_j nu (rho_i + rho_j)/(rho_i rho_j) (x_ij . grad W)/(r^2 + 0.001 h^2),
/// written nu (V_j + m_j/rho_i) F r^2/(r^2 + 0.001 h^2) so that no pair divides by a density;
/// `inv_r2` = 1/(r^2 + 0.001 h^2). Times u_ij gives du_i/dt (Morris et al. 1997).
#[inline]
pub fn laminar_viscosity_coefficient(
    nu: f64,
    v_j: f64,
    m_j_over_rho_i: f64,
    gradient_factor: f64,
    r: f64,
    inv_r2: f64,
) -> f64 {
    nu * (v_j + m_j_over_rho_i) * gradient_factor * r * r * inv_r2
}
