//! Continuity equation (docs/formulation.md eq. 18) with delta-SPH density diffusion (Antuono et al. 2010,
//! 2012; eqs. 19-21 with the |x_ij|^2 denominator and consistent signs).
//!
//! Convention throughout: x_ij = x_i - x_j, u_ij = u_i - u_j, grad W = grad_i W_ij = F(r) x_ij.

use crate::sph::eos::Tait;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
/// The delta-SPH diffusion term of eq. 19.
#[serde(rename_all = "kebab-case")]
pub enum DensityDiffusion {
    Off,
    /// Molteni & Colagrossi (2009): psi_ij = rho_j - rho_i.
    Plain,
    /// Antuono et al. (2010, 2012): psi_ij with the renormalised density gradients.
    Renormalised,
    /// Fourtakas et al. (2019), with the gradient at each particle's density (eq. 89): psi_ij
    /// with the hydrostatic density gradient in place of the renormalised ones, so no
    /// renormalisation pass runs.
    Hydrostatic,
}

/// Eq. 18, first term: m_j u_ij . grad_i W_ij.
#[inline]
pub fn velocity_divergence<const D: usize>(m_j: f64, u_ij: &SVector<f64, D>, grad_w: &SVector<f64, D>) -> f64 {
    m_j * u_ij.dot(grad_w)
}

/// psi_ij = (rho_j - rho_i) - 1/2 (<grad rho>_i^L + <grad rho>_j^L) . x_ji (eq. 20); the plain
/// (Molteni-Colagrossi) form drops the gradient correction, and the hydrostatic one (eq. 89)
/// takes `hydrostatic_gradient` as both gradients.
#[inline]
pub fn psi<const D: usize>(
    mode: DensityDiffusion,
    rho_i: f64,
    rho_j: f64,
    grad_rho_i: &SVector<f64, D>,
    grad_rho_j: &SVector<f64, D>,
    x_ij: &SVector<f64, D>,
) -> f64 {
    match mode {
        DensityDiffusion::Off => 0.0,
        DensityDiffusion::Plain => rho_j - rho_i,
        DensityDiffusion::Renormalised | DensityDiffusion::Hydrostatic => {
            (rho_j - rho_i) + 0.5 * (grad_rho_i + grad_rho_j).dot(x_ij)
        }
    }
}

/// Eq. 89: the density gradient of the liquid at rest under the body acceleration `g`, at the
/// density rho: grad p = rho g and dp/drho = c0^2 (rho/rho0)^(gamma - 1) (Tait, eq. 22).
#[inline]
pub fn hydrostatic_gradient<const D: usize>(eos: &Tait, rho: f64, g: &SVector<f64, D>) -> SVector<f64, D> {
    g * (eos.rho0 / (eos.c0 * eos.c0) * (eos.rho0 / rho).powi(Tait::GAMMA as i32 - 2))
}

/// One pair of D_i = 2 sum_j psi_ij (x_ji . grad_i W_ij)/|x_ij|^2 V_j. With grad W = F x_ij,
/// (x_ji . grad W)/|x_ij|^2 = -F, so no pair divides by its distance.
#[inline]
pub fn diffusion_pair(psi_ij: f64, gradient_factor: f64, v_j: f64) -> f64 {
    -2.0 * psi_ij * gradient_factor * v_j
}

/// The rate delta h c0 D_i that enters eq. 18.
#[inline]
pub fn diffusion_rate(delta: f64, h: f64, c0: f64, d_i: f64) -> f64 {
    delta * h * c0 * d_i
}
