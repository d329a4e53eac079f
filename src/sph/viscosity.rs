//! Viscous terms of the momentum equation (docs/formulation.md eq. 16): Monaghan's artificial viscosity
//! (eq. 17, beta = 0; eq. 78) and the laminar term: Morris, Fox & Zhu (1997), eq. 50; Monaghan &
//! Cleary, eq. 79; or the viscous stress's divergence, eq. 92.

use nalgebra::{SMatrix, SVector};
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
    /// Eq. 92: the divergence of the viscous stress 2 mu (e - div u / d I), built from eq. 78's
    /// renormalised velocity gradients, in the symmetric pair form of the pressure term; with no
    /// particles beyond a free surface the surface is free of traction, so a standing wave
    /// dissipates 2 mu e:e. With it eq. 50 on what the gradients do not see
    /// (`unresolved_velocity`), and pairs within a kernel support of a no-slip wall take eq. 50
    /// as it is, whose wall shear is validated; a free-slip wall is free of shear to it, as a
    /// free surface (docs/validation.md 6g).
    Stress,
}

impl LaminarOperator {
    /// The viscosity of the operator's stiffest modes in `dimension` dimensions, which bounds an
    /// explicit step: eq. 50 is nu lap u, while eq. 79 tends to nu lap u + 2 nu grad div u
    /// (Monaghan 2005), so its longitudinal modes diffuse at 3 nu; eq. 92 tends to nu lap u +
    /// nu (1 - 2/d) grad div u, its longitudinal modes at (2 - 2/d) nu.
    pub fn stiffest_viscosity(self, nu: f64, dimension: usize) -> f64 {
        match self {
            LaminarOperator::Morris => nu,
            LaminarOperator::MonaghanCleary => 3.0 * nu,
            LaminarOperator::Stress => (2.0 - 2.0 / dimension as f64) * nu,
        }
    }
}

/// Eq. 92's tau / rho^2 of a particle, nu (G + G^T) / rho, with G its velocity gradient less
/// the compression (`divergence_free_part`): 2 mu (e - div u / d I) / rho^2.
#[inline]
pub fn stress_over_rho2<const D: usize>(nu: f64, g: &SMatrix<f64, D, D>, inv_density: f64) -> SMatrix<f64, D, D> {
    (g + g.transpose()) * (nu * inv_density)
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

/// What eq. 92's pairs give eq. 50 to damp: u_ij less the linear field's (G_i + G_j) x_ij / 2,
/// nothing for a divergence-free flow up to quadratic (the midpoint rule), all of a velocity that
/// alternates from particle to particle (whose gradient is zero).
#[inline]
pub fn unresolved_velocity<const D: usize>(
    u_ij: &SVector<f64, D>,
    g_i: &SMatrix<f64, D, D>,
    g_j: &SMatrix<f64, D, D>,
    x_ij: &SVector<f64, D>,
) -> SVector<f64, D> {
    u_ij - (g_i + g_j) * x_ij * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sph::kernel::WendlandC2;

    /// Eq. 92's pair sum on a square lattice (h = 2 dx) for the shear flow u = (z^2, 0), whose
    /// velocity gradient is exact at every particle: (1 / rho) div tau = nu lap u = (2 nu, 0),
    /// times the lattice's B_zz (eq. 21), which is 1 to 1e-3: on a symmetric neighbourhood the
    /// pair form is exact for a linear stress up to B.
    #[test]
    fn the_stress_pairs_give_the_laplacian_of_a_quadratic_shear_flow() {
        let (dx, rho, nu) = (1.0e-3, 1000.0, 1.0e-6);
        let kernel = WendlandC2::<2>::new(2.0 * dx);
        let gradient = |x: &SVector<f64, 2>| SMatrix::<f64, 2, 2>::new(0.0, 2.0 * x[1], 0.0, 0.0);
        let x_i = SVector::from([0.0, 0.5 * dx]);
        let s_i = stress_over_rho2(nu, &gradient(&x_i), 1.0 / rho);
        let (mut a, mut b_zz) = (SVector::<f64, 2>::zeros(), 0.0);
        for (k, l) in (-6..=6).flat_map(|k| (-6..=6).map(move |l| (k, l))).filter(|&kl| kl != (0, 0)) {
            let x_j = x_i + SVector::from([k as f64, l as f64]) * dx;
            let (x_ij, m_j) = (x_i - x_j, rho * dx * dx);
            let grad_w = kernel.gradient(&x_ij, x_ij.norm());
            a += (s_i + stress_over_rho2(nu, &gradient(&x_j), 1.0 / rho)) * grad_w * m_j;
            b_zz -= x_ij[1] * grad_w[1] * m_j / rho;
        }
        assert!((b_zz - 1.0).abs() < 1e-3, "B_zz = {b_zz}");
        assert!((a[0] / (2.0 * nu * b_zz) - 1.0).abs() < 1e-12 && a[1].abs() < 1e-12 * nu, "a = {a:?}, B_zz = {b_zz}");
    }

    /// The quadratic shear u = (z^2, 0) leaves nothing unresolved between any two points; a
    /// velocity alternating in sign with no gradient is left whole.
    #[test]
    fn a_quadratic_shear_leaves_eq_50_nothing_to_damp() {
        let velocity = |x: &SVector<f64, 2>| SVector::from([x[1] * x[1], 0.0]);
        let gradient = |x: &SVector<f64, 2>| SMatrix::<f64, 2, 2>::new(0.0, 2.0 * x[1], 0.0, 0.0);
        let (x_i, x_j) = (SVector::from([0.3, 1.7]), SVector::from([-0.4, 0.9]));
        let rest =
            unresolved_velocity(&(velocity(&x_i) - velocity(&x_j)), &gradient(&x_i), &gradient(&x_j), &(x_i - x_j));
        assert!(rest.norm() < 1e-15, "{rest:?}");
        let alternating = SVector::from([2.0, 0.0]);
        assert_eq!(unresolved_velocity(&alternating, &SMatrix::zeros(), &SMatrix::zeros(), &(x_i - x_j)), alternating);
    }
}
