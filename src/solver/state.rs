//! The solver's state: plain arrays per quantity (`Particles`), the accelerations and the
//! diffusion rates the next step starts from, and the loads on the tank.

use crate::solver::budget::Budget;
use crate::solver::frame::TankKinematics;
use crate::solver::particles::Particles;
use crate::sph::timestep::{Limit, Limits};
use nalgebra::{Matrix3, SVector, Vector3};
use serde::{Deserialize, Serialize};

/// Force and moment the liquid exerts on the tank through the wall interactions, tank axes
/// (per unit width in 2D).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Loads {
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

/// What the same liquid frozen rigid would feel and give at one instant (eq. 82), tank axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rigid {
    /// g - a at its centre of mass [m/s^2]; times the mass, its force on the tank.
    pub acceleration: Vector3<f64>,
    /// Its moment on the tank about the pivot [N m, per unit width in 2D].
    pub moment: Vector3<f64>,
}

/// The same liquid frozen rigid as it stood at t = 0 (eq. 82), tank axes, per unit width in 2D.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Frozen {
    pub mass: f64,
    /// Centre of mass [m].
    pub centre: Vector3<f64>,
    /// Inertia tensor about the pivot, sum m (|r|^2 1 - r r^T) [kg m^2].
    pub inertia: Matrix3<f64>,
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
    /// The integral of g - a at the frozen liquid's centre, tank axes: what the same liquid
    /// frozen rigid would feel, for the rigid part of the mean sloshing force [m/s].
    pub rigid_acceleration: Vector3<f64>,
    /// The integral of the frozen liquid's moment about the pivot [N m s].
    pub rigid_moment: Vector3<f64>,
}

impl Impulse {
    /// An empty window opening at `time`.
    pub fn opening_at(time: f64) -> Self {
        Self { since: time, ..Self::default() }
    }

    /// Adds a step of `dt` from the loads and rigid part `before` to those `after`.
    pub fn add_step(&mut self, before: (&Loads, &Rigid), after: (&Loads, &Rigid), gamma: f64, dt: f64) {
        let (w0, w1) = ((1.0 - gamma) * dt, gamma * dt);
        self.loads.force += before.0.force * w0 + after.0.force * w1;
        self.loads.moment += before.0.moment * w0 + after.0.moment * w1;
        self.rigid_acceleration += before.1.acceleration * w0 + after.1.acceleration * w1;
        self.rigid_moment += before.1.moment * w0 + after.1.moment * w1;
    }

    /// The mean loads and rigid part over the window ending at `now`; at its opening, with no
    /// width yet, the instant's.
    pub fn mean(&self, now: f64, instant: (Loads, Rigid)) -> (Loads, Rigid) {
        let width = now - self.since;
        if width > 0.0 {
            let loads = Loads { force: self.loads.force / width, moment: self.loads.moment / width };
            (loads, Rigid { acceleration: self.rigid_acceleration / width, moment: self.rigid_moment / width })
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
    /// The liquid as it stands at t = 0, which the rigid part of the sloshing loads freezes.
    pub frozen: Frozen,
    pub loads: Loads,
    pub impulse: Impulse,
    pub limits: Limits,
    /// Size and limiting rule of the last step taken.
    pub last_dt: f64,
    pub last_limit: Limit,
    /// The works of each term since t = 0 (eq. 75).
    pub budget: Budget,
}

impl<const D: usize> State<D> {
    /// Whether every per-particle array has its length: the particles' count for positions,
    /// densities, pressures and masses, the liquid's for velocities, accelerations and
    /// diffusion rates. A state deserialised from other bytes (another version's, say) may not.
    pub fn lengths_agree(&self) -> bool {
        let p = &self.particles;
        let (n, nf) = (p.len(), p.n_fluid);
        let all = [p.density.len(), p.pressure.len(), p.mass.len()];
        let liquid = [p.velocity.len(), self.acceleration.len(), self.diffusion.len(), self.diffusion_previous.len()];
        nf <= n && all.iter().all(|&l| l == n) && liquid.iter().all(|&l| l == nf)
    }
}
