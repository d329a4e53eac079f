//! The solver's state: plain arrays per quantity (`Particles`), the accelerations and the
//! diffusion rates the next step starts from, and the loads on the tank.

use crate::solver::budget::Budget;
use crate::solver::frame::TankKinematics;
use crate::solver::particles::Particles;
use crate::sph::timestep::{Limit, Limits};
use nalgebra::{SVector, Vector3};
use serde::{Deserialize, Serialize};

/// Force and moment the liquid exerts on the tank through the wall interactions, world axes
/// (per unit width in 2D).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Loads {
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

/// The loads' impulse since `since`, the start of the present averaging window (the last
/// `advance_to`: a communication step, an output interval), each step weighted as Newmark weights
/// the liquid's momentum change, dt ((1 - gamma) a^n + gamma a^{n+1}) (eq. 37), so that the mean
/// load it gives conserves momentum across a coupling (docs/formulation.md eq. 81).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Impulse {
    pub since: f64,
    /// The integrals of force and moment [N s, N m s].
    pub loads: Loads,
    /// The integral of g - a_tank, world axes: what the same liquid frozen rigid would feel,
    /// for the rigid part of the mean sloshing force [m/s].
    pub rigid_acceleration: Vector3<f64>,
}

impl Impulse {
    /// An empty window opening at `time`.
    pub fn opening_at(time: f64) -> Self {
        Self { since: time, ..Self::default() }
    }

    /// Adds a step of `dt` from the loads and rigid acceleration `before` to those `after`.
    pub fn add_step(&mut self, before: (&Loads, &Vector3<f64>), after: (&Loads, &Vector3<f64>), gamma: f64, dt: f64) {
        let (w0, w1) = ((1.0 - gamma) * dt, gamma * dt);
        self.loads.force += before.0.force * w0 + after.0.force * w1;
        self.loads.moment += before.0.moment * w0 + after.0.moment * w1;
        self.rigid_acceleration += before.1 * w0 + after.1 * w1;
    }

    /// The mean loads and rigid acceleration over the window ending at `now`; at its opening,
    /// with no width yet, the instant's `(loads, rigid_acceleration)`.
    pub fn mean(&self, now: f64, instant: (Loads, Vector3<f64>)) -> (Loads, Vector3<f64>) {
        let width = now - self.since;
        if width > 0.0 {
            let loads = Loads { force: self.loads.force / width, moment: self.loads.moment / width };
            (loads, self.rigid_acceleration / width)
        } else {
            instant
        }
    }
}

/// The complete solver state: restoring it and repeating the same steps repeats the outputs
/// bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State<const D: usize> {
    pub time: f64,
    pub steps: u64,
    pub particles: Particles<D>,
    /// a^n of each fluid particle.
    pub acceleration: Vec<SVector<f64, D>>,
    /// delta h c0 D_i at the last two evaluations.
    pub diffusion: Vec<f64>,
    pub diffusion_previous: Vec<f64>,
    /// The tank motion of the last evaluation.
    pub kinematics: TankKinematics,
    pub loads: Loads,
    pub impulse: Impulse,
    pub limits: Limits,
    /// Size and limiting rule of the last step taken.
    pub last_dt: f64,
    pub last_limit: Limit,
    /// The works of each term since t = 0 (eq. 75).
    pub budget: Budget,
}
