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

/// What holds the liquid while it settles before t = 0 (docs/formulation.md eq. 80): a drag,
/// and the body force under which the built free surface z = H + eta(x) is level.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hold {
    /// The drag -rate u [1/s].
    pub drag_rate: f64,
    /// eta(x) = amplitude cos(wavenumber x), the free-decay scene's first mode (0 for a level
    /// surface).
    pub amplitude: f64,
    pub wavenumber: f64,
    /// sigma k^2 / rho0: the surface's capillary pressure sigma k^2 eta, per rho0 eta, that the
    /// hold balances too [m/s^2].
    pub capillary_stiffness: f64,
}

/// Body forces per unit mass seen by the liquid in the tank frame.
#[derive(Clone, Copy, Debug)]
pub struct TankFrame<const D: usize> {
    gravity: SVector<f64, D>,
    translation: SVector<f64, D>,
    hold: Option<Hold>,
}

impl<const D: usize> TankFrame<D> {
    pub fn new(gravity: &Vector3<f64>, kinematics: &TankKinematics) -> Self {
        Self { gravity: to_solver(gravity), translation: to_solver(&kinematics.acceleration), hold: None }
    }

    /// The same frame while the liquid settles, held by `hold`.
    pub fn held(self, hold: Option<Hold>) -> Self {
        Self { hold, ..self }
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

    /// g plus the inertial acceleration at a particle, and while it settles the hold.
    #[inline]
    pub fn body_acceleration(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> SVector<f64, D> {
        let body = self.gravity + self.inertial_acceleration(position, velocity);
        match &self.hold {
            Some(hold) => body + holding_acceleration(hold, &body, position, velocity),
            None => body,
        }
    }
}

/// Eq. 80: the drag, and what makes the built surface an equilibrium: the horizontal body
/// force cancelled and (|b_z| + sigma k^2 / rho0) grad eta added, so that
/// p = rho0 |b_z| (H + eta - z) + sigma k^2 eta, hydrostatic under the surface's capillary
/// pressure, balances it.
fn holding_acceleration<const D: usize>(
    hold: &Hold,
    body: &SVector<f64, D>,
    position: &SVector<f64, D>,
    velocity: &SVector<f64, D>,
) -> SVector<f64, D> {
    let z = vertical_axis::<D>();
    let mut held = -body;
    held[z] = 0.0;
    let stiffness = body[z].abs() + hold.capillary_stiffness;
    held[0] -= stiffness * hold.amplitude * hold.wavenumber * (hold.wavenumber * position[0]).sin();
    held - velocity * hold.drag_rate
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hold_levels_the_built_surface_and_drags() {
        let hold = Hold { drag_rate: 2.0, amplitude: 0.01, wavenumber: 3.0, capillary_stiffness: 0.5 };
        let gravity = Vector3::new(0.5, 0.0, -9.81);
        let frame = TankFrame::<2>::new(&gravity, &TankKinematics::default()).held(Some(hold));
        let (x, u) = (SVector::<f64, 2>::new(0.4, 0.1), SVector::<f64, 2>::new(0.1, -0.2));
        let b = frame.body_acceleration(&x, &u);
        // the force balance of p = rho g (H + eta(x) - z) + sigma k^2 eta(x):
        // b = ((g + sigma k^2 / rho) eta'(x), -g), less the drag
        let eta_slope = -0.01 * 3.0 * (3.0 * 0.4_f64).sin();
        assert!((b[0] - ((9.81 + 0.5) * eta_slope - 2.0 * 0.1)).abs() < 1e-15);
        assert!((b[1] - (-9.81 + 2.0 * 0.2)).abs() < 1e-15);
    }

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
