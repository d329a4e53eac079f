//! Continuum surface force (Brackbill et al. 1992) of the seed, eqs. 25-36, and its
//! divergence form, eq. 40. Three gathers per liquid particle, run only when a CSF model is on:
//! normals and the surface flag, then the smoothed normal with the contact angle, then the
//! curvature and the acceleration.
//!
//! Signs: with grad_i W_ij = F x_ij (F < 0), -sum_j grad_i W_ij V_j points out of the liquid, so
//! n_i (eq. 25) is the outward normal; eq. 33 is then +div n, which is +1/R on a convex 2D
//! droplet, and the force must be -sigma kappa n to pull it inward (eqs. 36 and 40 with the sign
//! that makes tests/surface_tension.rs pass; eq. 36 as printed has the opposite sign).

use crate::contact_angle::{self, ContactAngle};
use crate::kernel::WendlandC2;
use crate::linalg;
use crate::neighbours::CellGrid;
use crate::renormalisation::SINGULAR_DETERMINANT;
use nalgebra::{SMatrix, SVector};

/// Which normal the force follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// Eq. 36: Shepard-smoothed normals, the contact angle at the walls.
    ContactAngle,
    /// Eq. 40: the renormalised normals as they are, no wall treatment.
    Divergence,
}

#[derive(Clone, Copy, Debug)]
pub struct Csf {
    pub form: Form,
    pub sigma: f64,
    pub threshold: f64,
    pub contact_angle: ContactAngle,
    /// The integral of |n| across a flat surface of the starting lattice (`surface_delta`).
    pub delta_integral: f64,
}

/// The liquid's side of the interface alone carries the surface delta function: across a flat
/// free surface of the square (cubic) lattice, sum over the surface layers of |n_i| dx is not 1
/// but about 0.88 (h = 2 dx, threshold 0.75), so the force sigma kappa n, summed over the layers,
/// would give 0.88 sigma kappa per unit area. This returns that sum, which the force is divided
/// by so that the discrete delta function integrates to 1 as the continuous one does.
pub fn surface_delta<const D: usize>(kernel: &WendlandC2<D>, dx: f64, threshold: f64) -> f64 {
    let n = (kernel.support() / dx).ceil() as i64;
    let width = (2 * n + 1) as usize;
    let mut total = 0.0;
    // Layer k below the surface: sums over the half lattice of layers m >= 0 below it.
    for k in 0..2 * n {
        let (mut b, mut b_tangential, mut gradient) = (0.0, 0.0, 0.0);
        for m in 0..3 * n {
            let dz = (m - k) as f64 * dx;
            for cell in 0..width.pow(D as u32 - 1) {
                let (mut r2, mut rest, mut first) = (dz * dz, cell, 0.0);
                for axis in 1..D {
                    let a = ((rest % width) as i64 - n) as f64 * dx;
                    rest /= width;
                    r2 += a * a;
                    if axis == 1 {
                        first = a;
                    }
                }
                let r = r2.sqrt();
                if r == 0.0 || r >= kernel.support() {
                    continue;
                }
                let f = kernel.gradient_factor(r) * dx.powi(D as i32);
                // x_ij = x_i - x_j has vertical part -dz (j is dz below... i.e. above when dz < 0).
                b -= dz * dz * f;
                b_tangential -= first * first * f;
                gradient -= dz * f;
            }
        }
        if b.min(b_tangential) <= threshold {
            total += (gradient / b).abs() * dx;
        }
    }
    total
}

/// What the first gather finds around liquid particle i.
#[derive(Clone, Copy, Debug)]
pub struct Normals<const D: usize> {
    /// Eq. 25, outward.
    pub normal: SVector<f64, D>,
    /// Smallest eigenvalue of B_i over liquid and wall neighbours: a wall is not a free surface.
    pub min_eigenvalue: f64,
    pub wall: contact_angle::WallSums<D>,
}

/// What the second gather gives a surface particle; zero elsewhere.
#[derive(Clone, Copy, Debug)]
pub struct Smoothed<const D: usize> {
    pub surface: bool,
    /// Direction of the force: eq. 26 (or eq. 25 in the divergence form).
    pub normal: SVector<f64, D>,
    /// Unit normal the curvature is taken of: eq. 32's direction.
    pub curvature_normal: SVector<f64, D>,
}

impl<const D: usize> Default for Normals<D> {
    fn default() -> Self {
        Self { normal: SVector::zeros(), min_eigenvalue: 0.0, wall: contact_angle::WallSums::default() }
    }
}

impl<const D: usize> Default for Smoothed<D> {
    fn default() -> Self {
        Self { surface: false, normal: SVector::zeros(), curvature_normal: SVector::zeros() }
    }
}

/// Buffers of the three gathers, one entry per liquid particle.
#[derive(Clone, Debug, Default)]
pub struct Buffers<const D: usize> {
    pub normals: Vec<Normals<D>>,
    pub smoothed: Vec<Smoothed<D>>,
    pub acceleration: Vec<SVector<f64, D>>,
}

impl<const D: usize> Buffers<D> {
    pub fn new(n_fluid: usize) -> Self {
        Self { normals: vec![Normals::default(); n_fluid], smoothed: vec![Smoothed::default(); n_fluid], acceleration: vec![SVector::zeros(); n_fluid] }
    }

    pub fn memory_bytes(&self) -> usize {
        self.normals.capacity() * size_of::<Normals<D>>() + self.smoothed.capacity() * size_of::<Smoothed<D>>() + self.acceleration.capacity() * size_of::<SVector<f64, D>>()
    }
}

/// The particles the gathers read.
pub struct Neighbourhood<'a, const D: usize> {
    pub grid: &'a CellGrid<D>,
    pub kernel: &'a WendlandC2<D>,
    pub positions: &'a [SVector<f64, D>],
    pub volume: &'a [f64],
    pub density: &'a [f64],
    pub n_fluid: usize,
}

/// First gather: eq. 25 with L_i over liquid neighbours (as in renormalisation.rs), the surface
/// test on B_i over all neighbours, and the wall sums of eq. 27.
pub fn normals<const D: usize>(csf: &Csf, nb: &Neighbourhood<D>, i: usize) -> Normals<D> {
    let mut b_fluid = SMatrix::<f64, D, D>::zeros();
    let mut b_walls = SMatrix::<f64, D, D>::zeros();
    let mut colour_gradient = SVector::<f64, D>::zeros();
    let mut wall = contact_angle::WallSums::default();
    nb.grid.for_each_neighbour(nb.positions, &nb.positions[i], |j, x_ij, r| {
        if j == i {
            return;
        }
        let f = nb.kernel.gradient_factor(r) * nb.volume[j];
        let outer = (x_ij * x_ij.transpose()) * f;
        if j < nb.n_fluid {
            b_fluid -= outer;
            colour_gradient += x_ij * f;
        } else {
            b_walls -= outer;
            if csf.form == Form::ContactAngle {
                wall.add(&(x_ij * f), r);
            }
        }
    });
    let l = linalg::inverse(&b_fluid, SINGULAR_DETERMINANT).unwrap_or_else(SMatrix::identity);
    // eq. 25: n_i = -L_i sum_j grad W_ij V_j
    Normals { normal: -(l * colour_gradient), min_eigenvalue: linalg::min_eigenvalue_symmetric(&(b_fluid + b_walls)), wall }
}

/// Second gather: eq. 26 over the surface neighbours, then eqs. 27-32 near a wall.
pub fn smoothed<const D: usize>(csf: &Csf, nb: &Neighbourhood<D>, normals: &[Normals<D>], i: usize) -> Smoothed<D> {
    let is_surface = |j: usize| normals[j].min_eigenvalue <= csf.threshold;
    if !is_surface(i) {
        return Smoothed::default();
    }
    let normal = match csf.form {
        Form::Divergence => normals[i].normal,
        Form::ContactAngle => {
            let (mut sum, mut weight) = (SVector::<f64, D>::zeros(), 0.0);
            nb.grid.for_each_fluid_neighbour(nb.positions, &nb.positions[i], |j, _, r| {
                if is_surface(j) {
                    let w = nb.kernel.value(r) * nb.volume[j];
                    sum += normals[j].normal * w;
                    weight += w;
                }
            });
            // eq. 26: n~_i = sum_j n_j W_ij V_j / sum_j W_ij V_j (the seed's n_i is n_j)
            sum / weight
        }
    };
    let direction = normal.try_normalize(f64::MIN_POSITIVE).unwrap_or_else(SVector::zeros);
    let curvature_normal = match csf.form {
        Form::Divergence => direction,
        Form::ContactAngle => csf.contact_angle.prescribe(&direction, &normals[i].wall, nb.kernel.h()),
    };
    Smoothed { surface: true, normal, curvature_normal }
}

/// Third gather: eqs. 33-34 over the surface neighbours and the force of eq. 36 or 40.
pub fn acceleration<const D: usize>(csf: &Csf, nb: &Neighbourhood<D>, smoothed: &[Smoothed<D>], i: usize) -> SVector<f64, D> {
    let s_i = &smoothed[i];
    if !s_i.surface {
        return SVector::zeros();
    }
    let (mut kappa, mut shepard) = (0.0, 0.0);
    nb.grid.for_each_fluid_neighbour(nb.positions, &nb.positions[i], |j, x_ij, r| {
        let s_j = &smoothed[j];
        if s_j.surface {
            // eq. 33: kappa_i = sum_j V_j (n^_j - n^_i) . grad W_ij
            kappa += nb.volume[j] * (s_j.curvature_normal - s_i.curvature_normal).dot(&(x_ij * nb.kernel.gradient_factor(r)));
            // eq. 34: L_i = sum_j V_j W_ij
            shepard += nb.volume[j] * nb.kernel.value(r);
        }
    });
    // eq. 36 / eq. 40: a_i = -(sigma / rho_i) kappa*_i n_i, kappa* = kappa / L (the sign: module
    // doc), over the integral of the discrete delta function (surface_delta)
    s_i.normal * (-csf.sigma / nb.density[i] * kappa / shepard / csf.delta_integral)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Without the threshold every layer counts: the renormalised normal of the top layer is
    /// sum grad W / B_zz, and the layers below add up to about 0.9 at h = 2 dx in 2D.
    #[test]
    fn the_flat_surface_delta_is_near_but_below_one() {
        let dx = 1e-4;
        let kernel = WendlandC2::<2>::new(2.0 * dx);
        let all = surface_delta(&kernel, dx, 1.0);
        let surface = surface_delta(&kernel, dx, 0.75);
        assert!(all > 0.85 && all < 1.0 && surface < all, "{all} {surface}");
    }
}
