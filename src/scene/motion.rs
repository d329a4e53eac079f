//! Prescribed tank motion of standalone runs: the acceleration a_tank(t) and the rotation.

use super::{Interpolation, Motion, Scene};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// Gravity in the tank frame, switched on over `ramp_time`: the one place gravity at a time is
/// formed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gravity {
    /// At full strength [m/s^2].
    pub full: Vector3<f64>,
    pub ramp_time: f64,
}

impl Gravity {
    pub fn of(scene: &Scene) -> Self {
        Self { full: scene.gravity(), ramp_time: scene.fluid.gravity_ramp_time }
    }

    /// Gravity at time t.
    pub fn at(&self, t: f64) -> Vector3<f64> {
        self.full * gravity_ramp(t, self.ramp_time)
    }
}

/// Tank acceleration at time t [m/s^2].
pub fn tank_acceleration(motion: &Motion, t: f64) -> Vector3<f64> {
    match motion {
        Motion::None | Motion::FreeDecay { .. } => Vector3::zeros(),
        Motion::Harmonic { amplitude, frequency, direction, ramp_time } => {
            let omega = 2.0 * PI * frequency;
            let dir = Vector3::from(*direction).normalize();
            dir * (-amplitude * omega * omega * (omega * t).sin() * ramp(t, *ramp_time))
        }
        Motion::Table { rows, interpolation } => {
            let columns = table(rows, *interpolation, t);
            Vector3::new(columns[0], columns[1], columns[2])
        }
        Motion::HarmonicRotation { .. } => Vector3::zeros(),
    }
}

/// The tank's rotation at time t, tank axes: (angles [rad], angular velocity [rad/s], angular
/// acceleration [rad/s^2]); zero for a motion that does not turn the tank.
pub fn tank_rotation(motion: &Motion, t: f64) -> [Vector3<f64>; 3] {
    let (amplitude, frequency, axis, ramp_time) = match motion {
        Motion::HarmonicRotation { amplitude, frequency, axis, ramp_time } => (amplitude, frequency, axis, ramp_time),
        Motion::Table { rows, interpolation } => {
            let c = table(rows, *interpolation, t);
            return [3, 6, 9].map(|k| Vector3::new(c[k], c[k + 1], c[k + 2]));
        }
        _ => return [Vector3::zeros(); 3],
    };
    let (omega, a) = (2.0 * PI * frequency, amplitude.to_radians());
    let [r, dr, ddr] = ramp_derivatives(t, *ramp_time);
    let (sin, cos) = (omega * t).sin_cos();
    let theta = [
        a * r * sin,
        a * (dr * sin + r * omega * cos),
        a * (ddr * sin + 2.0 * dr * omega * cos - r * omega * omega * sin),
    ];
    theta.map(|value| {
        let mut v = Vector3::zeros();
        v[axis.index()] = value;
        v
    })
}

/// Eq. 84: the ramp (1 - cos(pi t / T)) / 2 and its first two derivatives.
fn ramp_derivatives(t: f64, duration: f64) -> [f64; 3] {
    if t >= duration {
        return [1.0, 0.0, 0.0];
    }
    let s = PI / duration;
    [ramp(t, duration), 0.5 * s * (s * t).sin(), 0.5 * s * s * (s * t).cos()]
}

/// Gravity switched on smoothly over `duration` (Adami, Hu & Adams 2012, sec. 4.1):
/// g(t)/g = (sin((t/T - 1/2) pi) + 1)/2, so a liquid released at rest settles without waves.
fn gravity_ramp(t: f64, duration: f64) -> f64 {
    if t >= duration { 1.0 } else { 0.5 * ((PI * (t / duration - 0.5)).sin() + 1.0) }
}

/// Smooth ramp 0 -> 1 over `duration`: (1 - cos(pi t / T)) / 2.
fn ramp(t: f64, duration: f64) -> f64 {
    if t >= duration { 1.0 } else { 0.5 * (1.0 - (PI * t / duration).cos()) }
}

/// Linear interpolation between rows, or each row held over (t_k, t_k+1]: a co-simulation
/// master sets an input at the start of a communication step and holds it to the step's end, so
/// the step ending at t_k+1 still sees row k.
/// The columns after the time: the acceleration's three and, when a row has them, the angles',
/// the angular velocity's and the angular acceleration's (0 where a row stops at 4).
fn table(rows: &[Vec<f64>], interpolation: Interpolation, t: f64) -> [f64; 12] {
    let row = |r: &[f64]| -> [f64; 12] { std::array::from_fn(|k| r.get(k + 1).copied().unwrap_or(0.0)) };
    let after = match interpolation {
        Interpolation::Hold => rows.partition_point(|r| r[0] < t),
        Interpolation::Linear => rows.partition_point(|r| r[0] <= t),
    };
    if after == 0 {
        return row(&rows[0]);
    }
    if after == rows.len() {
        return row(&rows[rows.len() - 1]);
    }
    let (a, b) = (&rows[after - 1], &rows[after]);
    match interpolation {
        Interpolation::Hold => row(a),
        Interpolation::Linear => {
            let s = (t - a[0]) / (b[0] - a[0]);
            let (a, b) = (row(a), row(b));
            std::array::from_fn(|k| a[k] * (1.0 - s) + b[k] * s)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rate and acceleration of a ramped harmonic rotation are the angle's derivatives
    /// (central differences, to their truncation error), during the ramp and after it.
    #[test]
    fn harmonic_rotation_rates_are_the_angles_derivatives() {
        let motion =
            Motion::HarmonicRotation { amplitude: 3.0, frequency: 2.0, axis: crate::scene::Axis::Y, ramp_time: 0.4 };
        let angle = |t: f64| tank_rotation(&motion, t)[0].y;
        let h = 1e-5;
        for t in [0.05, 0.23, 0.37, 0.61] {
            let [_, rate, acceleration] = tank_rotation(&motion, t);
            let rate_fd = (angle(t + h) - angle(t - h)) / (2.0 * h);
            let acceleration_fd = (angle(t + h) - 2.0 * angle(t) + angle(t - h)) / (h * h);
            assert!((rate.y - rate_fd).abs() < 1e-8, "t = {t}: {} against {rate_fd}", rate.y);
            assert!(
                (acceleration.y - acceleration_fd).abs() < 1e-4,
                "t = {t}: {} against {acceleration_fd}",
                acceleration.y
            );
            assert_eq!((rate.x, rate.z), (0.0, 0.0));
        }
    }

    #[test]
    fn harmonic_is_minus_omega_squared_displacement_after_ramp() {
        let m = Motion::Harmonic { amplitude: 0.01, frequency: 2.0, direction: [2.0, 0.0, 0.0], ramp_time: 0.5 };
        let t = 0.6;
        let w = 4.0 * PI;
        assert!((tank_acceleration(&m, t).x + 0.01 * w * w * (w * t).sin()).abs() < 1e-12);
        assert_eq!(tank_acceleration(&m, 0.0).x, 0.0);
    }

    #[test]
    fn table_interpolates_and_holds() {
        let rows = vec![vec![0.0, 0.0, 0.0, 0.0], vec![1.0, 2.0, 0.0, -4.0]];
        let lin = Motion::Table { rows: rows.clone(), interpolation: Interpolation::Linear };
        let hold = Motion::Table { rows, interpolation: Interpolation::Hold };
        assert_eq!(tank_acceleration(&lin, 0.25), Vector3::new(0.5, 0.0, -1.0));
        assert_eq!(tank_acceleration(&hold, 0.99), Vector3::zeros());
        assert_eq!(tank_acceleration(&hold, 1.0), Vector3::zeros());
        assert_eq!(tank_acceleration(&hold, 1.0 + 1e-12), Vector3::new(2.0, 0.0, -4.0));
        assert_eq!(tank_acceleration(&lin, 5.0), Vector3::new(2.0, 0.0, -4.0));
    }

    /// A table of 13 columns turns the tank as well: its angular columns interpolate and hold
    /// as the acceleration's do; one of 4 leaves it unturned.
    #[test]
    fn a_table_with_angular_columns_turns_the_tank() {
        let row = |t: f64, v: f64| {
            let mut r = vec![t, 0.0, 0.0, 0.0];
            r.extend([0.0, v, 0.0, 0.0, 2.0 * v, 0.0, 0.0, 4.0 * v, 0.0]);
            r
        };
        let lin = Motion::Table { rows: vec![row(0.0, 0.0), row(1.0, 0.4)], interpolation: Interpolation::Linear };
        let [angle, rate, acceleration] = tank_rotation(&lin, 0.25);
        assert_eq!(
            (angle, rate, acceleration),
            (Vector3::new(0.0, 0.1, 0.0), Vector3::new(0.0, 0.2, 0.0), Vector3::new(0.0, 0.4, 0.0))
        );
        let hold = Motion::Table { rows: vec![row(0.0, 0.0), row(1.0, 0.4)], interpolation: Interpolation::Hold };
        assert_eq!(tank_rotation(&hold, 0.99)[0], Vector3::zeros());
        let plain = Motion::Table { rows: vec![vec![0.0, 1.0, 0.0, 0.0]], interpolation: Interpolation::Hold };
        assert_eq!(tank_rotation(&plain, 0.5), [Vector3::zeros(); 3]);
    }
}
