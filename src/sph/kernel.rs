//! Wendland C2 kernel (docs/formulation.md eqs. 23-24), support radius 2h.

use nalgebra::SVector;
use std::f64::consts::PI;

/// The kernel's support radius 2h: the reach of every pair sum, the neighbour cells and the
/// wall layers.
pub fn support_radius(h: f64) -> f64 {
    2.0 * h
}

/// Wendland C2 kernel in `D` dimensions with smoothing length `h`.
///
/// The gradient is returned as `F(r) x_ij` with `F = (1/r) dW/dr`, which is finite at r = 0,
/// so no pair ever divides by its distance.
#[derive(Clone, Copy, Debug)]
pub struct WendlandC2<const D: usize> {
    h: f64,
    alpha: f64,
    inv_h: f64,
    /// -5 alpha / h^2, the constant of F, so that a pair multiplies it by t^3 only.
    gradient_scale: f64,
}

impl<const D: usize> WendlandC2<D> {
    pub fn new(h: f64) -> Self {
        // eq. 24: alpha_d = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
        let alpha = match D {
            2 => 7.0 / (4.0 * PI * h * h),
            3 => 21.0 / (16.0 * PI * h * h * h),
            _ => panic!("WendlandC2 is defined for 2 and 3 dimensions, not {D}"),
        };
        Self { h, alpha, inv_h: 1.0 / h, gradient_scale: -5.0 * alpha / (h * h) }
    }

    pub fn h(&self) -> f64 {
        self.h
    }

    pub fn support(&self) -> f64 {
        support_radius(self.h)
    }

    /// W(r), eq. 23.
    #[inline]
    pub fn value(&self, r: f64) -> f64 {
        let q = r * self.inv_h;
        if q >= 2.0 {
            return 0.0;
        }
        let t = 1.0 - 0.5 * q;
        let t2 = t * t;
        self.alpha * t2 * t2 * (2.0 * q + 1.0)
    }

    /// F(r) = (1/r) dW/dr = -5 alpha (1 - q/2)^3 / h^2; grad_i W_ij = F(r_ij) x_ij.
    #[inline]
    pub fn gradient_factor(&self, r: f64) -> f64 {
        let q = r * self.inv_h;
        if q >= 2.0 {
            return 0.0;
        }
        let t = 1.0 - 0.5 * q;
        self.gradient_scale * (t * t * t)
    }

    /// grad_i W(x_i - x_j), with `x_ij = x_i - x_j`.
    #[inline]
    pub fn gradient(&self, x_ij: &SVector<f64, D>, r: f64) -> SVector<f64, D> {
        x_ij * self.gradient_factor(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integral of W over its support, by Simpson's rule in the radius.
    fn integral<const D: usize>(h: f64) -> f64 {
        let k = WendlandC2::<D>::new(h);
        let n = 2000;
        let dr = k.support() / n as f64;
        let shell = |r: f64| if D == 2 { 2.0 * PI * r } else { 4.0 * PI * r * r };
        (0..=n)
            .map(|m| {
                let r = m as f64 * dr;
                let weight = if m == 0 || m == n {
                    1.0
                } else if m % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                weight * k.value(r) * shell(r)
            })
            .sum::<f64>()
            * dr
            / 3.0
    }

    #[test]
    fn kernel_is_normalised_in_2d_and_3d() {
        for h in [1e-3, 0.7] {
            assert!((integral::<2>(h) - 1.0).abs() < 1e-10);
            assert!((integral::<3>(h) - 1.0).abs() < 1e-10);
        }
    }

    #[test]
    fn gradient_matches_finite_difference_and_points_inward() {
        let k = WendlandC2::<2>::new(0.7);
        for &r in &[0.1, 0.5, 0.9, 1.3] {
            let e = 1e-6;
            let fd = (k.value(r + e) - k.value(r - e)) / (2.0 * e);
            assert!((k.gradient_factor(r) * r - fd).abs() < 1e-6 * fd.abs().max(1.0));
            assert!(k.gradient_factor(r) < 0.0);
        }
        assert_eq!(k.value(1.4), 0.0);
        assert_eq!(k.gradient_factor(1.4), 0.0);
    }
}
