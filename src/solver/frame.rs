//! The tank frame: the one place where world 3-vectors meet the solver's D-vectors, and where the
//! fictitious forces of the moving frame are formed.
//!
//! In 2D the solver works in the vertical x-z plane: solver axis 0 is x, axis 1 is z.
//! Translation gives the uniform term -a_tank. Rotation (angular velocity w, acceleration dw/dt)
//! will add -dw/dt x r - w x (w x r) - 2 w x v here, per particle, which is why
//! `body_acceleration` takes the particle's position and velocity.

use nalgebra::{SVector, Vector3};
use serde::{Deserialize, Serialize};

/// World axes that the solver's axes map to.
const fn world_axis(dim: usize, axis: usize) -> usize {
    if dim == 2 && axis == 1 { 2 } else { axis }
}

/// Solver components of a world vector (2D drops y).
pub fn to_solver<const D: usize>(v: &Vector3<f64>) -> SVector<f64, D> {
    SVector::<f64, D>::from_fn(|axis, _| v[world_axis(D, axis)])
}

/// World vector of solver components (2D puts 0 in y).
pub fn to_world<const D: usize>(v: &SVector<f64, D>) -> Vector3<f64> {
    let mut w = Vector3::zeros();
    for axis in 0..D {
        w[world_axis(D, axis)] = v[axis];
    }
    w
}

/// The vertical solver axis.
pub const fn vertical_axis<const D: usize>() -> usize {
    D - 1
}

/// Motion of the tank relative to an inertial frame at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TankKinematics {
    /// Translational acceleration of the tank [m/s^2], world axes.
    pub acceleration: Vector3<f64>,
}

/// Body forces per unit mass seen by the liquid in the tank frame.
#[derive(Clone, Copy, Debug)]
pub struct TankFrame<const D: usize> {
    gravity: SVector<f64, D>,
    translation: SVector<f64, D>,
}

impl<const D: usize> TankFrame<D> {
    pub fn new(gravity: &Vector3<f64>, kinematics: &TankKinematics) -> Self {
        Self { gravity: to_solver(gravity), translation: to_solver(&kinematics.acceleration) }
    }

    /// Gravity in the solver's axes.
    pub fn gravity(&self) -> SVector<f64, D> {
        self.gravity
    }

    /// The fictitious acceleration of the moving frame at a particle, -a_tank; position and
    /// velocity enter once rotation does.
    #[inline]
    pub fn inertial_acceleration(&self, _position: &SVector<f64, D>, _velocity: &SVector<f64, D>) -> SVector<f64, D> {
        -self.translation
    }

    /// g plus the inertial acceleration at a particle.
    #[inline]
    pub fn body_acceleration(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> SVector<f64, D> {
        self.gravity + self.inertial_acceleration(position, velocity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_d_maps_x_and_z() {
        let v = Vector3::new(1.0, 2.0, 3.0);
        let s: SVector<f64, 2> = to_solver(&v);
        assert_eq!(s, SVector::<f64, 2>::new(1.0, 3.0));
        assert_eq!(to_world(&s), Vector3::new(1.0, 0.0, 3.0));
        let s3: SVector<f64, 3> = to_solver(&v);
        assert_eq!(to_world(&s3), v);
    }
}
