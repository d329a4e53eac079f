//! Pairwise inter-particle force (Tartakovsky & Meakin 2005; docs/formulation.md eqs. 39, 55-59):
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
//!
//! Bulk pressure. The force adds its virial (n / 2D) sum_j r_ij F(r_ij) to the pressure of the
//! liquid (Tartakovsky & Panchenko 2016), cohesive, -6.4 sigma / R on the lattice at R = 4 dx; the weakly
//! compressible liquid carries it by compressing, |P| / (rho c0^2) (`Scene::resolve` sizes c0 on it).
//!
//! Walls. The Adami walls (boundary.rs) extrapolate the liquid's pressure, which holds that
//! compression: a wall pushed as hard as the liquid does while it pulls only with s_fw, and
//! repelled the liquid (a sessile droplet calibrated for 90 deg stood at 126 deg and rising,
//! lifted off the floor). The walls leave out the bulk pressure of s_ff - s_fw, down to zero
//! at most (a wall pulls through s_fw alone): a wall of s_fw = s_ff is the liquid continued
//! (theta = 0), one of s_fw = 0 pushes with the liquid's mechanical pressure alone.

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

/// F(r)/s, positive where repulsive.
fn profile(r: f64, range: f64) -> f64 {
    (1.5 * PI * r / range).cos()
}

/// psi(r) = -phi(r)/s, the binding of one pair per unit strength.
fn binding(r: f64, range: f64) -> f64 {
    2.0 * range / (3.0 * PI) * (1.0 + (1.5 * PI * r / range).sin())
}

/// sum of f(|x|, x_z / dx) over the lattice offsets x of spacing dx with 0 < |x| < range.
fn over_lattice<const D: usize>(dx: f64, range: f64, f: impl Fn(f64, i64) -> f64) -> f64 {
    let n = (range / dx).ceil() as i64;
    let width = (2 * n + 1) as usize;
    let mut sum = 0.0;
    for cell in 0..width.pow(D as u32) {
        let (mut rest, mut r2, mut z) = (cell, 0.0, 0);
        for _ in 0..D {
            z = (rest % width) as i64 - n;
            rest /= width;
            r2 += (z as f64 * dx).powi(2);
        }
        if r2 > 0.0 && r2 < range * range {
            sum += f(r2.sqrt(), z);
        }
    }
    sum
}

/// S = sum over pairs across a lattice plane of psi, over twice the area: sigma = s S. An offset
/// of z spacings across the plane is taken by z pairs per column.
pub fn lattice_sum<const D: usize>(dx: f64, range: f64) -> f64 {
    over_lattice::<D>(dx, range, |r, z| if z > 0 { z as f64 * binding(r, range) } else { 0.0 })
        / (2.0 * dx.powi(D as i32 - 1))
}

impl Pairwise {
    /// Strengths from sigma and theta (module doc), or as given.
    pub fn calibrated<const D: usize>(
        sigma: f64,
        theta_degrees: f64,
        dx: f64,
        range: f64,
        fluid: Option<f64>,
        wall: Option<f64>,
    ) -> Self {
        let fluid = fluid.unwrap_or_else(|| sigma / lattice_sum::<D>(dx, range));
        let wall = wall.unwrap_or(fluid * (1.0 + theta_degrees.to_radians().cos()) / 2.0);
        Self { fluid, wall, range }
    }

    /// The surface tension a strength s_ff gives on the lattice of spacing dx.
    pub fn sigma<const D: usize>(&self, dx: f64) -> f64 {
        self.fluid * lattice_sum::<D>(dx, self.range)
    }

    /// The virial pressure (n / 2D) sum_j r_ij F(r_ij) the force adds to the liquid on the
    /// lattice of spacing dx, negative (cohesive).
    pub fn bulk_pressure<const D: usize>(&self, dx: f64) -> f64 {
        self.virial::<D>(self.fluid, dx)
    }

    /// What the walls' extrapolated pressure must leave out (module doc): the bulk pressure of
    /// the strength s_ff - s_fw by which the walls cohere less than the liquid.
    pub fn wall_pressure_offset<const D: usize>(&self, dx: f64) -> f64 {
        self.virial::<D>(self.fluid - self.wall, dx)
    }

    /// (n / 2D) sum_j r_ij F(r_ij) on the lattice of spacing dx for strength s.
    fn virial<const D: usize>(&self, strength: f64, dx: f64) -> f64 {
        strength * over_lattice::<D>(dx, self.range, |r, _| r * profile(r, self.range))
            / (2.0 * D as f64 * dx.powi(D as i32))
    }

    /// Eq. 39: the force on particle i from neighbour j at x_ij = x_i - x_j, |x_ij| = r.
    #[inline]
    pub fn pair_force<const D: usize>(&self, is_wall: bool, x_ij: &SVector<f64, D>, r: f64) -> SVector<f64, D> {
        if !(r > 0.0 && r <= self.range) {
            return SVector::zeros();
        }
        let s = if is_wall { self.wall } else { self.fluid };
        x_ij * (s * profile(r, self.range) / r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// int_0^R f(r) dr by Simpson's rule.
    fn integral(range: f64, f: impl Fn(f64) -> f64) -> f64 {
        let n = 20000;
        let sum: f64 = (0..=n)
            .map(|k| {
                let w = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f(k as f64 / n as f64 * range)
            })
            .sum();
        sum * range / (3.0 * n as f64)
    }

    /// The lattice sum converges to the continuum integral (n^2/2) int psi(r) max(r_z, 0) d^D r
    /// as dx -> 0, n = dx^-2 particles per area: in 2D n^2 int_0^R psi(r) r^2 dr (the average
    /// of max(r_z, 0) on a circle of radius r being r/pi).
    #[test]
    fn lattice_sum_tends_to_the_continuum_integral() {
        let range = 1.0;
        let dx = range / 200.0;
        let continuum = integral(range, |r| binding(r, range) * r * r) / dx.powi(4);
        let lattice = lattice_sum::<2>(dx, range);
        assert!((lattice / continuum - 1.0).abs() < 0.01, "{lattice} vs {continuum}");
    }

    /// The bulk pressure tends to the mean-field virial (n^2 / 2D) int F(r) r d^D r, in 2D
    /// (pi n^2 s / 2) int_0^R cos(3 pi r / 2R) r^2 dr, and is cohesive.
    #[test]
    fn bulk_pressure_tends_to_the_mean_field_virial() {
        let (range, dx, sigma) = (1.0, 1.0 / 200.0, 1.0);
        let p = Pairwise::calibrated::<2>(sigma, 90.0, dx, range, None, None);
        let n = dx.powi(-2);
        let continuum = PI * n * n * p.fluid * integral(range, |r| profile(r, range) * r * r) / 2.0;
        let lattice = p.bulk_pressure::<2>(dx);
        assert!(lattice < 0.0 && (lattice / continuum - 1.0).abs() < 0.01, "{lattice} vs {continuum}");
    }
}
