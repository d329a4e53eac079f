//! The contact angle of the CSF model (docs/formulation.md eqs. 27-32): near a wall the normal the curvature
//! is taken of turns to the one that meets the wall at the static angle theta, measured
//! through the liquid, blended out over a kernel support from the wall.

use nalgebra::SVector;

/// Sums over the wall neighbours of one liquid particle.
#[derive(Clone, Copy, Debug)]
pub struct WallNormalSums<const D: usize> {
    /// eq. 27: sum_{j in walls} grad W_ij V_j, which points into the wall.
    pub gradient: SVector<f64, D>,
    /// Distance to the nearest wall particle.
    pub nearest: f64,
}

impl<const D: usize> Default for WallNormalSums<D> {
    fn default() -> Self {
        Self { gradient: SVector::zeros(), nearest: f64::INFINITY }
    }
}

impl<const D: usize> WallNormalSums<D> {
    #[inline]
    pub fn add(&mut self, gradient_times_volume: &SVector<f64, D>, r: f64) {
        self.gradient += gradient_times_volume;
        self.nearest = self.nearest.min(r);
    }
}

#[derive(Clone, Copy, Debug)]
pub struct ContactAngle {
    pub cos_theta: f64,
    pub sin_theta: f64,
    /// Particle spacing Delta r of eq. 31.
    pub dx: f64,
}

impl ContactAngle {
    pub fn new(theta_degrees: f64, dx: f64) -> Self {
        let theta = theta_degrees.to_radians();
        Self { cos_theta: theta.cos(), sin_theta: theta.sin(), dx }
    }

    /// eq. 31: 1 within Delta r of the wall, 0 beyond 2h + Delta r, linear between.
    fn blend(&self, y_plus: f64, h: f64) -> f64 {
        (1.0 + (self.dx - y_plus) / (2.0 * h)).clamp(0.0, 1.0)
    }

    /// Eq. 31's weight alpha+ and the unit wall normal out of the wall, where a wall is near.
    pub fn wall_normal<const D: usize>(&self, wall: &WallNormalSums<D>, h: f64) -> Option<(f64, SVector<f64, D>)> {
        let alpha = self.blend(wall.nearest - 0.5 * self.dx, h);
        let normal = (-wall.gradient).try_normalize(f64::MIN_POSITIVE)?;
        (alpha > 0.0).then_some((alpha, normal))
    }

    /// The unit normal for the curvature of a surface particle whose smoothed unit normal is
    /// `direction` (eqs. 28-32). Wall particles sit half a spacing behind the wall surface, so
    /// the wall distance y+ is the nearest one's distance less Delta r / 2.
    pub fn prescribe<const D: usize>(
        &self,
        direction: &SVector<f64, D>,
        wall: &WallNormalSums<D>,
        h: f64,
    ) -> SVector<f64, D> {
        let alpha = self.blend(wall.nearest - 0.5 * self.dx, h);
        if alpha == 0.0 {
            return *direction;
        }
        // The seed's eq. 27 points into the wall; theta is measured from the normal out of it.
        let Some(wall_normal) = (-wall.gradient).try_normalize(f64::MIN_POSITIVE) else { return *direction };
        // eq. 28: n^b|| = n~ - (n^b . n~) n^b, unit; undefined where the surface lies flat on the wall
        let Some(tangent) = (direction - wall_normal * wall_normal.dot(direction)).try_normalize(1e-9) else {
            return *direction;
        };
        // eq. 29: n^theta = n^b cos(theta) + n^b|| sin(theta)
        let prescribed = wall_normal * self.cos_theta + tangent * self.sin_theta;
        // eq. 30: n^alpha = alpha n^theta + (1 - alpha) n~; eq. 32 keeps its direction (eq. 33
        // takes unit normals; the magnitude |n~| of eq. 32 only mattered to eq. 35).
        (prescribed * alpha + direction * (1.0 - alpha)).try_normalize(f64::MIN_POSITIVE).unwrap_or(*direction)
    }
}
