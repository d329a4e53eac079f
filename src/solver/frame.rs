//! The tank frame: the one place where world 3-vectors meet the solver's D-vectors, and where the
//! fictitious forces of the moving frame are formed.
//!
//! In 2D the solver works in the vertical x-z plane: solver axis 0 is x, axis 1 is z.
//! Everything here is in tank axes (docs/formulation.md eq. 82): gravity is rotated into them by
//! the tank's attitude, translation gives the uniform term -a, and rotation (angular velocity w,
//! acceleration dw/dt about the pivot `tank.reference_point`) adds the Euler, centrifugal and
//! Coriolis terms per particle, which is why `body_acceleration` takes the particle's position
//! and velocity.

use nalgebra::{Rotation3, SVector, Vector3};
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

/// The tank's motion as a function of time, as an advance reads it: `Sync`, since the advance
/// runs on the solver's worker pool.
pub type KinematicsAt<'a> = dyn Fn(f64) -> TankKinematics + Sync + 'a;

/// Motion of the tank relative to an inertial frame at one instant (eq. 82). The vectors are in
/// tank axes, as an accelerometer and a gyroscope fixed to the tank read them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TankKinematics {
    /// Acceleration of the reference point (the pivot) relative to an inertial frame [m/s^2].
    pub acceleration: Vector3<f64>,
    /// The tank's attitude: roll, pitch and yaw angles about its x, y and z axes [rad], tank to
    /// world R = Rz(yaw) Ry(pitch) Rx(roll). It turns gravity into the tank's axes.
    pub angle: Vector3<f64>,
    /// Angular velocity w [rad/s].
    pub angular_velocity: Vector3<f64>,
    /// Angular acceleration dw/dt [rad/s^2].
    pub angular_acceleration: Vector3<f64>,
}

impl TankKinematics {
    /// A translation alone.
    pub fn translation(acceleration: Vector3<f64>) -> Self {
        Self { acceleration, ..Self::default() }
    }

    /// Whether the tank turns at this instant (its rate or acceleration is not zero).
    pub fn rotates(&self) -> bool {
        self.angular_velocity != Vector3::zeros() || self.angular_acceleration != Vector3::zeros()
    }

    /// A world vector in tank axes, R^T v; exactly v at zero angles.
    pub fn to_tank_axes(&self, v: &Vector3<f64>) -> Vector3<f64> {
        if self.angle == Vector3::zeros() {
            return *v;
        }
        let (roll, pitch, yaw) = (self.angle.x, self.angle.y, self.angle.z);
        Rotation3::from_euler_angles(roll, pitch, yaw).inverse() * v
    }

    /// The components a 2D slice cannot take, rotation out of its x-z plane: roll, yaw and
    /// their rates; None when there are none.
    pub fn out_of_plane(&self) -> Option<String> {
        let components = [
            ("angle.x", self.angle.x),
            ("angle.z", self.angle.z),
            ("angular_velocity.x", self.angular_velocity.x),
            ("angular_velocity.z", self.angular_velocity.z),
            ("angular_acceleration.x", self.angular_acceleration.x),
            ("angular_acceleration.z", self.angular_acceleration.z),
        ];
        let named: Vec<String> =
            components.iter().filter(|(_, v)| *v != 0.0).map(|(name, v)| format!("{name} = {v}")).collect();
        (!named.is_empty()).then(|| named.join(", "))
    }

    /// The acceleration, relative to an inertial frame, of a point fixed in the tank at `arm`
    /// from the pivot: a + dw/dt x r + w x (w x r).
    pub fn point_acceleration(&self, arm: &Vector3<f64>) -> Vector3<f64> {
        if !self.rotates() {
            return self.acceleration;
        }
        let w = &self.angular_velocity;
        self.acceleration + self.angular_acceleration.cross(arm) + w.cross(&w.cross(arm))
    }
}

/// The rotation of the tank frame: rate, acceleration and the pivot they turn about.
#[derive(Clone, Copy, Debug)]
struct Rotation<const D: usize> {
    angular_velocity: Vector3<f64>,
    angular_acceleration: Vector3<f64>,
    pivot: Vector3<f64>,
}

impl<const D: usize> Rotation<D> {
    /// Euler, centrifugal and Coriolis terms at a particle: -dw/dt x r - w x (w x r) - 2 w x u.
    fn fictitious(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> SVector<f64, D> {
        let (w, r, u) = (&self.angular_velocity, to_world(position) - self.pivot, to_world(velocity));
        to_solver(&-(self.angular_acceleration.cross(&r) + w.cross(&w.cross(&r)) + 2.0 * w.cross(&u)))
    }
}

/// What holds the liquid while it settles before t = 0 (docs/formulation.md eq. 80): a drag,
/// and the body force under which the built free surface z = H + eta(x) is level.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hold {
    /// The drag -rate u at full strength [1/s].
    pub drag_rate: f64,
    /// The drag fades out between these times [s] (`Hold::drag_rate_at`).
    pub fade: [f64; 2],
    /// eta(x) = amplitude cos(wavenumber x), the free-decay scene's first mode (0 for a level
    /// surface).
    pub amplitude: f64,
    pub wavenumber: f64,
    /// sigma k^2 / rho0: the surface's capillary pressure sigma k^2 eta, per rho0 eta, that the
    /// hold balances too [m/s^2].
    pub capillary_stiffness: f64,
}

impl Hold {
    /// The drag's rate at time t: full before the fade, then a half cosine down to 0 at its
    /// end (eq. 80). Let go slowly against the acoustic period, the liquid keeps the slow creep
    /// under which it stands in balance; cut at once, the force that held that creep sets the
    /// liquid ringing.
    pub fn drag_rate_at(&self, t: f64) -> f64 {
        let [start, end] = self.fade;
        let s = ((t - start) / (end - start)).clamp(0.0, 1.0);
        self.drag_rate * 0.5 * (1.0 + (std::f64::consts::PI * s).cos())
    }
}

/// Body forces per unit mass seen by the liquid in the tank frame.
#[derive(Clone, Copy, Debug)]
pub struct TankFrame<const D: usize> {
    gravity: SVector<f64, D>,
    translation: SVector<f64, D>,
    rotation: Option<Rotation<D>>,
    hold: Option<Hold>,
}

impl<const D: usize> TankFrame<D> {
    /// The frame of a tank moving by `kinematics` and turning about `pivot` (tank axes), under
    /// `gravity` given in world axes.
    pub fn new(gravity: &Vector3<f64>, kinematics: &TankKinematics, pivot: &Vector3<f64>) -> Self {
        let rotation = kinematics.rotates().then_some(Rotation {
            angular_velocity: kinematics.angular_velocity,
            angular_acceleration: kinematics.angular_acceleration,
            pivot: *pivot,
        });
        Self {
            gravity: to_solver(&kinematics.to_tank_axes(gravity)),
            translation: to_solver(&kinematics.acceleration),
            rotation,
            hold: None,
        }
    }

    /// The same frame while the liquid settles, held by `hold` as it stands at time t.
    pub fn held(self, hold: Option<Hold>, t: f64) -> Self {
        Self { hold: hold.map(|hold| Hold { drag_rate: hold.drag_rate_at(t), ..hold }), ..self }
    }

    /// Gravity in the solver's (the tank's) axes.
    pub fn gravity(&self) -> SVector<f64, D> {
        self.gravity
    }

    /// g - a: the body acceleration a liquid at rest in the tank stands in, less the turning's
    /// terms, which vary from point to point.
    pub fn uniform_body_acceleration(&self) -> SVector<f64, D> {
        self.gravity - self.translation
    }

    /// The fictitious acceleration of the moving frame at a particle: -a, and when the tank
    /// turns the Euler, centrifugal and Coriolis terms (eq. 82).
    #[inline]
    pub fn inertial_acceleration(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> SVector<f64, D> {
        match &self.rotation {
            Some(rotation) => rotation.fictitious(position, velocity) - self.translation,
            None => -self.translation,
        }
    }

    /// The power per unit mass the tank's motion puts into a particle (the budget's
    /// `tank_motion`): the inertial acceleration's, u . a_inertial (Coriolis does none), and
    /// when the tank turns that of gravity turning in its axes, -(dg/dt) . x with
    /// dg/dt = -w x g, by which the potential energy -m g . x changes at a fixed x (eq. 82).
    #[inline]
    pub fn tank_motion_power(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> f64 {
        self.power_with(position, velocity, &self.inertial_acceleration(position, velocity))
    }

    /// g plus the inertial acceleration at a particle, and while it settles the hold.
    #[inline]
    pub fn body_acceleration(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>) -> SVector<f64, D> {
        self.body_with(position, velocity, &self.inertial_acceleration(position, velocity))
    }

    /// `body_acceleration` and `tank_motion_power` at once, the inertial acceleration taken once.
    #[inline]
    pub fn body_acceleration_and_power(
        &self,
        position: &SVector<f64, D>,
        velocity: &SVector<f64, D>,
    ) -> (SVector<f64, D>, f64) {
        let inertial = self.inertial_acceleration(position, velocity);
        (self.body_with(position, velocity, &inertial), self.power_with(position, velocity, &inertial))
    }

    #[inline]
    fn power_with(&self, position: &SVector<f64, D>, velocity: &SVector<f64, D>, inertial: &SVector<f64, D>) -> f64 {
        let inertial = velocity.dot(inertial);
        match &self.rotation {
            Some(rotation) => {
                inertial + rotation.angular_velocity.cross(&to_world(&self.gravity)).dot(&to_world(position))
            }
            None => inertial,
        }
    }

    #[inline]
    fn body_with(
        &self,
        position: &SVector<f64, D>,
        velocity: &SVector<f64, D>,
        inertial: &SVector<f64, D>,
    ) -> SVector<f64, D> {
        let body = self.gravity + inertial;
        match &self.hold {
            Some(hold) => body + holding_acceleration(hold, &body, &self.gravity, position, velocity),
            None => body,
        }
    }
}

/// Eq. 80: the drag, and what makes the built surface an equilibrium: the horizontal body
/// force but gravity's cancelled (the surface is built level under gravity in tank axes,
/// `geometry::level_slopes`) and (|b_z| + sigma k^2 / rho0) grad eta added, so that
/// p = rho0 |b_z| (H + eta - z) + sigma k^2 eta, hydrostatic under the surface's capillary
/// pressure, balances it.
fn holding_acceleration<const D: usize>(
    hold: &Hold,
    body: &SVector<f64, D>,
    gravity: &SVector<f64, D>,
    position: &SVector<f64, D>,
    velocity: &SVector<f64, D>,
) -> SVector<f64, D> {
    let z = vertical_axis::<D>();
    let mut held = gravity - body;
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
        let hold =
            Hold { drag_rate: 2.0, fade: [1.0, 2.0], amplitude: 0.01, wavenumber: 3.0, capillary_stiffness: 0.5 };
        // gravity with a horizontal part (the built surface is tilted to balance it) in a tank
        // accelerating along x (its inertial force is cancelled)
        let gravity = Vector3::new(0.5, 0.0, -9.81);
        let kinematics = TankKinematics::translation(Vector3::new(1.0, 0.0, 0.0));
        let frame = TankFrame::<2>::new(&gravity, &kinematics, &Vector3::zeros()).held(Some(hold), 0.5);
        let (x, u) = (SVector::<f64, 2>::new(0.4, 0.1), SVector::<f64, 2>::new(0.1, -0.2));
        let b = frame.body_acceleration(&x, &u);
        // the force balance of p = rho g (H + s x + eta(x) - z) + sigma k^2 eta(x), s = 0.5 / 9.81:
        // b = (0.5 + (g + sigma k^2 / rho) eta'(x), -g), less the drag
        let eta_slope = -0.01 * 3.0 * (3.0 * 0.4_f64).sin();
        assert!((b[0] - (0.5 + (9.81 + 0.5) * eta_slope - 2.0 * 0.1)).abs() < 1e-15);
        assert!((b[1] - (-9.81 + 2.0 * 0.2)).abs() < 1e-15);
    }

    /// The drag is whole before its fade, half at the fade's middle, and gone at its end.
    #[test]
    fn the_drag_fades_as_a_half_cosine() {
        let hold = Hold { drag_rate: 2.0, fade: [1.0, 2.0], amplitude: 0.0, wavenumber: 1.0, capillary_stiffness: 0.0 };
        assert_eq!(hold.drag_rate_at(0.5), 2.0);
        assert!((hold.drag_rate_at(1.5) - 1.0).abs() < 1e-15);
        assert!(hold.drag_rate_at(2.0).abs() < 1e-15 && hold.drag_rate_at(3.0).abs() < 1e-15);
    }

    /// A tank pitched by theta about y: gravity (0, 0, -g) in world axes reads
    /// (g sin theta, 0, -g cos theta) in tank axes, R = Ry(theta) tipping the +x end down.
    #[test]
    fn pitch_turns_gravity_towards_the_lowered_end() {
        let theta = 0.3_f64;
        let k = TankKinematics { angle: Vector3::new(0.0, theta, 0.0), ..TankKinematics::default() };
        let g = k.to_tank_axes(&Vector3::new(0.0, 0.0, -9.81));
        assert!((g - Vector3::new(9.81 * theta.sin(), 0.0, -9.81 * theta.cos())).norm() < 1e-14);
        let end = Rotation3::from_euler_angles(0.0, theta, 0.0) * Vector3::x();
        assert!(end.z < 0.0, "+x end lowered");
    }

    /// Roll, then pitch, then yaw: R = Rz Ry Rx, and R^T takes the world's vertical into tank axes.
    #[test]
    fn attitude_is_yaw_pitch_roll() {
        let (roll, pitch, yaw) = (0.2_f64, -0.4_f64, 1.1_f64);
        let k = TankKinematics { angle: Vector3::new(roll, pitch, yaw), ..TankKinematics::default() };
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
        let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pitch);
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
        let v = Vector3::new(0.3, -0.5, 2.0);
        assert!((k.to_tank_axes(&v) - (rz * ry * rx).inverse() * v).norm() < 1e-14);
    }

    /// The three fictitious terms against their closed forms for w and dw/dt about y in the x-z
    /// plane: Euler -dw/dt x r = dw/dt (-r_z, r_x), centrifugal w^2 (r_x, r_z), Coriolis
    /// -2 w x u = 2 w (-u_z, u_x); a particle at rest feels no Coriolis term.
    #[test]
    fn fictitious_forces_about_a_pivot() {
        let (w, dw) = (1.5, -0.7);
        let k = TankKinematics {
            angular_velocity: Vector3::new(0.0, w, 0.0),
            angular_acceleration: Vector3::new(0.0, dw, 0.0),
            ..TankKinematics::default()
        };
        let pivot = Vector3::new(0.1, 0.0, -0.2);
        let frame = TankFrame::<2>::new(&Vector3::zeros(), &k, &pivot);
        let (x, u) = (SVector::<f64, 2>::new(0.4, 0.1), SVector::<f64, 2>::new(0.3, -0.2));
        let (rx, rz) = (0.4 - 0.1, 0.1 + 0.2);
        let euler_centrifugal = SVector::<f64, 2>::new(-dw * rz + w * w * rx, dw * rx + w * w * rz);
        let coriolis = SVector::<f64, 2>::new(2.0 * w * 0.2, 2.0 * w * 0.3);
        assert!((frame.inertial_acceleration(&x, &u) - euler_centrifugal - coriolis).norm() < 1e-14);
        assert!((frame.inertial_acceleration(&x, &SVector::zeros()) - euler_centrifugal).norm() < 1e-14);
        // the point fixed in the tank at x accelerates by the opposite of the first two
        let arm = to_world(&x) - pivot;
        assert!((to_solver::<2>(&k.point_acceleration(&arm)) + euler_centrifugal).norm() < 1e-14);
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
