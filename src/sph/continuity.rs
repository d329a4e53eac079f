//! Continuity equation (docs/formulation.md eq. 18) with delta-SPH density diffusion (Antuono et al. 2010,
//! 2012; eqs. 19-21 with the |x_ij|^2 denominator and consistent signs).
//!
//! Convention throughout: x_ij = x_i - x_j, u_ij = u_i - u_j, grad W = grad_i W_ij = F(r) x_ij.

use crate::sph::eos::Tait;
use crate::sph::{linalg, renormalisation};
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// How eq. 18 takes the velocity divergence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Continuity {
    /// Eq. 18: sum_j m_j u_ij . grad_i W_ij, the energy dual of eq. 15's pressure term. A linear
    /// velocity field gives its divergence only where B_i = I, so a smooth flow compresses the
    /// particles where the support is cut (under the free surface) or disordered, and makes
    /// sound.
    Standard,
    /// Eq. 91: -rho_i tr(grad u)_i with the renormalised velocity gradient of eq. 21 (Bonet &
    /// Lok 1999's corrected gradient), exact for any linear velocity field on any arrangement.
    Renormalised,
}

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

/// Below this smallest eigenvalue of B_i eq. 91 takes L_i = I: a particle that has left the
/// liquid, or nearly, whose inverse B_i would magnify its few neighbours' noise. (Marrone et al.
/// 2010 put the free surface's particles below 0.75 and the isolated ones below 0.2; at 0.2 and
/// 0.3 the default tank at resonance, 1 mm at 10.05 Hz, was refused sooner than with eq. 18,
/// docs/validation.md 6f. The free decays there read the same with the cut, but for the CSF
/// tank without artificial viscosity.)
pub const SPARSE_SUPPORT: f64 = 0.4;

/// Eq. 91: d rho_i / dt = -rho_i tr(grad u)_i, the velocity gradient renormalised from `sums`
/// (`Sums::add_shape` and `add_velocity` over i's neighbours, the walls' at rest), or the raw
/// one (L_i = I) where the support is sparse (`SPARSE_SUPPORT`) or B_i singular (as eq. 21).
pub fn renormalised_rate<const D: usize>(rho_i: f64, sums: &renormalisation::Sums<D>) -> f64 {
    let sparse = linalg::min_eigenvalue_symmetric(&sums.b) < SPARSE_SUPPORT;
    let l = if sparse { SMatrix::identity() } else { renormalisation::matrix(sums) };
    -rho_i * renormalisation::velocity_gradient(sums, &l).trace()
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sph::kernel::WendlandC2;
    use nalgebra::{Matrix2, Vector2};

    /// A lattice of spacing 1 jittered by up to `jitter` per axis (a fixed linear congruential
    /// sequence), and the particle nearest the middle.
    fn jittered_lattice(jitter: f64) -> (Vec<Vector2<f64>>, usize) {
        let mut state = 12345u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let points: Vec<_> = (0..121)
            .map(|k| Vector2::new((k % 11) as f64 + 2.0 * jitter * next(), (k / 11) as f64 + 2.0 * jitter * next()))
            .collect();
        (points, 60)
    }

    /// A linear velocity u = G x has the divergence tr G everywhere. On a disordered lattice
    /// eq. 91 gives it to round-off; eq. 18 misses it by the lattice's B_i - I.
    #[test]
    fn the_renormalised_divergence_of_a_linear_flow_is_exact_on_a_disordered_lattice() {
        let (points, centre) = jittered_lattice(0.15);
        let kernel = WendlandC2::new(2.0);
        let g = Matrix2::new(0.3, -1.1, 0.7, 0.5);
        let (rho, m) = (1000.0, 1000.0);
        let x_i = points[centre];
        let mut sums = renormalisation::Sums::<2>::default();
        let mut standard = 0.0;
        for x_j in &points {
            let x_ij = x_i - x_j;
            let r = x_ij.norm();
            if r == 0.0 || r >= kernel.support() {
                continue;
            }
            let (f, u_ji) = (kernel.gradient_factor(r), g * (x_j - x_i));
            sums.add_shape(&x_ij, f, m / rho);
            sums.add_velocity(&x_ij, f, m / rho, &u_ji);
            standard += velocity_divergence(m, &-u_ji, &kernel.gradient(&x_ij, r));
        }
        let divergence = g.trace();
        let renormalised = renormalised_rate(rho, &sums) / -rho;
        assert!((renormalised - divergence).abs() < 1e-12, "eq. 91: {renormalised} against {divergence}");
        let raw = standard / -rho;
        // measured -0.9 % at this jitter
        assert!((raw - divergence).abs() > 1e-3 * divergence.abs(), "eq. 18: {raw} against {divergence}");
    }
}
