//! Viscous terms of the momentum equation (seed eq. 16): Monaghan's artificial viscosity
//! (eq. 17, beta = 0) and the laminar term of Morris, Fox & Zhu (1997).

use nalgebra::SVector;

/// The seed's regulariser eta^2 = 0.001 h^2 in the denominators of eqs. 16-17.
pub const REGULARISER: f64 = 1e-3;

/// Eq. 17: Pi_ij = -alpha c_ij mu_ij / rho_ij for approaching pairs, 0 otherwise.
#[inline]
pub fn artificial_viscosity<const D: usize>(alpha: f64, c_ij: f64, h: f64, u_ij: &SVector<f64, D>, x_ij: &SVector<f64, D>, r: f64, rho_ij: f64) -> f64 {
    let approach = u_ij.dot(x_ij);
    if approach >= 0.0 {
        return 0.0;
    }
    let mu = h * approach / (r * r + REGULARISER * h * h);
    -alpha * c_ij * mu / rho_ij
}

/// Eq. 16, laminar term: m_j nu (rho_i + rho_j)/(rho_i rho_j) (x_ij . grad W)/(r^2 + 0.001 h^2);
/// times u_ij gives du_i/dt (Morris et al. 1997).
#[inline]
pub fn laminar_viscosity_coefficient(m_j: f64, nu: f64, rho_i: f64, rho_j: f64, gradient_factor: f64, r: f64, h: f64) -> f64 {
    let x_dot_grad = gradient_factor * r * r;
    m_j * nu * (rho_i + rho_j) / (rho_i * rho_j) * x_dot_grad / (r * r + REGULARISER * h * h)
}
