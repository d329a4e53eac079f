//! Prescribed tank motion of standalone runs: the acceleration a_tank(t).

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
        Motion::Table { rows, interpolation } => table(rows, *interpolation, t),
    }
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
fn table(rows: &[[f64; 4]], interpolation: Interpolation, t: f64) -> Vector3<f64> {
    let row = |r: &[f64; 4]| Vector3::new(r[1], r[2], r[3]);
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
            row(a) * (1.0 - s) + row(b) * s
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let rows = vec![[0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 0.0, -4.0]];
        let lin = Motion::Table { rows: rows.clone(), interpolation: Interpolation::Linear };
        let hold = Motion::Table { rows, interpolation: Interpolation::Hold };
        assert_eq!(tank_acceleration(&lin, 0.25), Vector3::new(0.5, 0.0, -1.0));
        assert_eq!(tank_acceleration(&hold, 0.99), Vector3::zeros());
        assert_eq!(tank_acceleration(&hold, 1.0), Vector3::zeros());
        assert_eq!(tank_acceleration(&hold, 1.0 + 1e-12), Vector3::new(2.0, 0.0, -4.0));
        assert_eq!(tank_acceleration(&lin, 5.0), Vector3::new(2.0, 0.0, -4.0));
    }
}
