//! Pairwise inter-particle force (Tartakovsky & Meakin 2005; seed eq. 39):
//! F_ij = s_ij cos(3 pi r / (2 R)) x_ij / r for r <= R, repulsive below R/3 and cohesive beyond.
//!
//! The seed prints cos(1.5 pi r / (3h)) for r <= h, which is repulsive over its whole range and
//! could not hold a droplet together; Tartakovsky & Meakin's form is cos(1.5 pi r / R) with
//! R the interaction range. Here R = 2h, the kernel support that the neighbour cells cover.
//!
//! Calibration. The pair potential is phi(r) = -s psi(r), psi(r) = (2R / 3 pi)(1 + sin(3 pi r / 2R)),
//! zero at R. Cutting the particle lattice along a plane breaks the pairs that cross it: the work
//! per unit area is s sum_cross psi / A = 2 sigma (two new surfaces), so sigma = s S with
//! S = sum_cross psi / (2 A), summed on the square (cubic) lattice of spacing dx the liquid starts
//! on. The walls are the same lattice; Young-Dupre gives the adhesion work per area
//! sigma (1 + cos theta) against the cohesion work 2 sigma, so s_fw = s_ff (1 + cos theta) / 2.

use nalgebra::SVector;
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct Pairwise {
    /// s_ff.
    pub fluid: f64,
    /// s_fw.
    pub wall: f64,
    /// Interaction range R.
    pub range: f64,
}

/// psi(r) = -phi(r)/s, the binding of one pair per unit strength.
fn binding(r: f64, range: f64) -> f64 {
    2.0 * range / (3.0 * PI) * (1.0 + (1.5 * PI * r / range).sin())
}

/// S = sum over pairs across a lattice plane of psi, over twice the area: sigma = s S.
pub fn lattice_sum<const D: usize>(dx: f64, range: f64) -> f64 {
    let n = (range / dx).ceil() as i64;
    let width = (2 * n + 1) as usize;
    let mut sum = 0.0;
    // i above the plane in the column through the origin, j anywhere below it, each pair once.
    for k in 0..n {
        for m in 0..n {
            let dz = (k + m + 1) as f64 * dx;
            for cell in 0..width.pow(D as u32 - 1) {
                let mut r2 = dz * dz;
                let mut rest = cell;
                for _ in 1..D {
                    let a = (rest % width) as i64 - n;
                    rest /= width;
                    r2 += (a as f64 * dx).powi(2);
                }
                if r2 < range * range {
                    sum += binding(r2.sqrt(), range);
                }
            }
        }
    }
    sum / (2.0 * dx.powi(D as i32 - 1))
}

impl Pairwise {
    /// Strengths from sigma and theta (module doc), or as given.
    pub fn calibrated<const D: usize>(sigma: f64, theta_degrees: f64, dx: f64, range: f64, fluid: Option<f64>, wall: Option<f64>) -> Self {
        let fluid = fluid.unwrap_or_else(|| sigma / lattice_sum::<D>(dx, range));
        let wall = wall.unwrap_or(fluid * (1.0 + theta_degrees.to_radians().cos()) / 2.0);
        Self { fluid, wall, range }
    }

    /// The surface tension a strength s_ff gives on the lattice of spacing dx.
    pub fn sigma<const D: usize>(&self, dx: f64) -> f64 {
        self.fluid * lattice_sum::<D>(dx, self.range)
    }

    /// eq. 39 over m_i: the acceleration of particle i of mass m_i from neighbour j.
    #[inline]
    pub fn acceleration<const D: usize>(&self, is_wall: bool, x_ij: &SVector<f64, D>, r: f64, m_i: f64) -> SVector<f64, D> {
        if !(r > 0.0 && r <= self.range) {
            return SVector::zeros();
        }
        let s = if is_wall { self.wall } else { self.fluid };
        x_ij * (s * (1.5 * PI * r / self.range).cos() / (r * m_i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lattice sum converges to the continuum integral (n^2/2) int psi(r) max(r_z, 0) d^D r
    /// as dx -> 0, n = dx^-2 particles per area: in 2D n^2 int_0^R psi(r) r^2 dr (the average
    /// of max(r_z, 0) on a circle of radius r being r/pi).
    #[test]
    fn lattice_sum_tends_to_the_continuum_integral() {
        let range = 1.0;
        // int_0^R psi r^2 dr by Simpson's rule, psi as in the module.
        let n = 20000;
        let integral: f64 = (0..=n)
            .map(|k| {
                let r = k as f64 / n as f64 * range;
                let w = if k == 0 || k == n { 1.0 } else if k % 2 == 1 { 4.0 } else { 2.0 };
                w * binding(r, range) * r * r
            })
            .sum::<f64>()
            * range
            / (3.0 * n as f64);
        let dx = range / 200.0;
        let continuum = integral / dx.powi(4);
        let lattice = lattice_sum::<2>(dx, range);
        assert!((lattice / continuum - 1.0).abs() < 0.01, "{lattice} vs {continuum}");
    }
}
