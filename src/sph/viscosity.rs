//! Viscous terms of the momentum equation (docs/formulation.md eq. 16): Monaghan's artificial viscosity
//! (eq. 17, beta = 0) and the laminar term of Morris, Fox & Zhu (1997).

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

/// Which velocity difference eq. 17 damps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ArtificialViscosity {
    /// Eq. 17 as written: the pair's whole approach u_ij . x_ij.
    Monaghan,
    /// Eq. 78: the approach less the linear part of its divergence-free flow, reconstructed from
    /// both particles' velocity gradients (Rosswog 2015; Frontiere et al. 2017), so that a
    /// smooth incompressible flow's strain goes undamped, and compression, noise and impacts
    /// do not.
    Reconstructed,
}

/// How the laminar term discretises nu lap u.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LaminarOperator {
    /// Morris, Fox & Zhu (1997), eq. 50: the vector Laplacian of each component. It dissipates
    /// mu |grad u|^2, half of 2 mu e:e in an irrotational flow such as a standing wave.
    Morris,
    /// Monaghan & Cleary (Monaghan 2005), eq. 79: along the pair, K = 2 (d + 2). It dissipates
    /// 2 mu e:e (plus a bulk term mu (div u)^2 a weakly compressible liquid barely has).
    MonaghanCleary,
}

impl LaminarOperator {
    /// The viscosity of the operator's stiffest modes, which bounds an explicit step: eq. 50 is
    /// nu lap u, while eq. 79 tends to nu lap u + 2 nu grad div u (Monaghan 2005), so its
    /// longitudinal modes diffuse at 3 nu.
    pub fn stiffest_viscosity(self, nu: f64) -> f64 {
        match self {
            LaminarOperator::Morris => nu,
            LaminarOperator::MonaghanCleary => 3.0 * nu,
        }
    }
}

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

/// Eq. 78's G = grad u - (div u / d) I: the velocity gradient less its compression, which the
/// artificial viscosity goes on damping (the weakly compressible liquid's acoustic modes).
pub fn divergence_free_part<const D: usize>(gradient: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    gradient - SMatrix::identity() * (gradient.trace() / D as f64)
}

/// Eq. 78: the approach u_ij . x_ij less the linear field's x_ij . (G_i + G_j) x_ij / 2,
/// `strain_i` and `strain_j` the two quadratic forms of `divergence_free_part`. Never more
/// approach than eq. 17 sees and none where eq. 17 sees none, so that every pair's viscous work
/// stays a loss.
#[inline]
pub fn reconstructed_approach(approach: f64, strain_i: f64, strain_j: f64) -> f64 {
    (approach - 0.5 * (strain_i + strain_j)).max(approach)
}

/// Eq. 79: 2 (d + 2) nu m_j (u_ij . x_ij) / ((r^2 + eta^2) rho_ij), the coefficient of grad_i W_ij in
/// du_i/dt; `approach` = u_ij . x_ij, `inv_r2_rho` as in eq. 17, which it equals with
/// alpha c0 h = 2 (d + 2) nu on every pair, receding ones too (Monaghan 2005, eq. 4.18).
#[inline]
pub fn monaghan_cleary_coefficient<const D: usize>(nu: f64, m_j: f64, approach: f64, inv_r2_rho: f64) -> f64 {
    2.0 * (D as f64 + 2.0) * nu * m_j * approach * inv_r2_rho
}

/// Eq. 16, laminar term per unit mass of the neighbour: nu (rho_i + rho_j)/(rho_i rho_j)
/// (x_ij . grad W)/(r^2 + 0.001 h^2), written nu (1/rho_i + 1/rho_j) F r^2/(r^2 + 0.001 h^2),
/// the same from either side of the pair; `inv_r2` = 1/(r^2 + 0.001 h^2). Times m_j u_ij gives
/// du_i/dt (Morris et al. 1997).
#[inline]
pub fn laminar_viscosity_coefficient(nu: f64, inv_density_sum: f64, gradient_factor: f64, r: f64, inv_r2: f64) -> f64 {
    nu * inv_density_sum * gradient_factor * r * r * inv_r2
}
