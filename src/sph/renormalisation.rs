//! Renormalisation matrix L_i = B_i^{-1}, B_i = -sum_j x_ij (x) grad_i W_ij V_j (docs/formulation.md eq. 21),
//! and the renormalised density gradient <grad rho>_i^L = sum_j (rho_j - rho_i) L_i grad_i W_ij V_j.
//! The renormalised velocity gradient (grad u)_i = sum_j (u_j - u_i) (x) L_i grad_i W_ij V_j, the
//! same sum for each component, serves eq. 78.
//! B_i is about the identity in the bulk; its smallest eigenvalue drops near a free surface
//! (Marrone et al. 2010).

use crate::sph::linalg;
use nalgebra::{SMatrix, SVector};

/// Below this |det B| the particle has too few neighbours to renormalise: L = identity.
pub const SINGULAR_DETERMINANT: f64 = 1e-6;

/// Per-particle sums for B_i and the raw density gradient.
#[derive(Clone, Copy, Debug)]
pub struct Sums<const D: usize> {
    pub b: SMatrix<f64, D, D>,
    pub density_gradient: SVector<f64, D>,
    /// sum_j (u_j - u_i) grad W^T V_j.
    pub velocity_gradient: SMatrix<f64, D, D>,
}

impl<const D: usize> Default for Sums<D> {
    fn default() -> Self {
        Self { b: SMatrix::zeros(), density_gradient: SVector::zeros(), velocity_gradient: SMatrix::zeros() }
    }
}

impl<const D: usize> Sums<D> {
    /// Adds neighbour j: grad W = F x_ij, so x_ij (x) grad W = F x_ij x_ij^T.
    #[inline]
    pub fn add(&mut self, x_ij: &SVector<f64, D>, gradient_factor: f64, v_j: f64, rho_i: f64, rho_j: f64) {
        self.add_shape(x_ij, gradient_factor, v_j);
        self.density_gradient += x_ij * (gradient_factor * (rho_j - rho_i) * v_j);
    }

    /// Adds neighbour j to B_i alone.
    #[inline]
    pub fn add_shape(&mut self, x_ij: &SVector<f64, D>, gradient_factor: f64, v_j: f64) {
        self.b -= (x_ij * x_ij.transpose()) * (gradient_factor * v_j);
    }

    /// Adds neighbour j's velocity u_j - u_i = `u_ji` to the velocity gradient's sum.
    #[inline]
    pub fn add_velocity(&mut self, x_ij: &SVector<f64, D>, gradient_factor: f64, v_j: f64, u_ji: &SVector<f64, D>) {
        self.velocity_gradient += u_ji * (x_ij.transpose() * (gradient_factor * v_j));
    }
}

/// What the sums give: L_i, the renormalised gradient and the smallest eigenvalue of B_i.
#[derive(Clone, Copy, Debug)]
pub struct Renormalised<const D: usize> {
    pub l: SMatrix<f64, D, D>,
    pub density_gradient: SVector<f64, D>,
    pub min_eigenvalue: f64,
}

impl<const D: usize> Default for Renormalised<D> {
    fn default() -> Self {
        Self { l: SMatrix::identity(), density_gradient: SVector::zeros(), min_eigenvalue: 0.0 }
    }
}

pub fn finish<const D: usize>(sums: &Sums<D>) -> Renormalised<D> {
    let l = matrix(sums);
    Renormalised {
        l,
        density_gradient: l * sums.density_gradient,
        min_eigenvalue: linalg::min_eigenvalue_symmetric(&sums.b),
    }
}

/// L_i = B_i^{-1} (eq. 21), the identity where B_i is singular.
pub fn matrix<const D: usize>(sums: &Sums<D>) -> SMatrix<f64, D, D> {
    linalg::inverse(&sums.b, SINGULAR_DETERMINANT).unwrap_or_else(SMatrix::identity)
}

/// The renormalised velocity gradient, (grad u)_ab = d u_a / d x_b, of sums whose L is `l`.
pub fn velocity_gradient<const D: usize>(sums: &Sums<D>, l: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    sums.velocity_gradient * l.transpose()
}
