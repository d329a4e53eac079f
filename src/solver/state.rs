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
    pub limits: Limits,
    /// Size and limiting rule of the last step taken.
    pub last_dt: f64,
    pub last_limit: Limit,
    /// The works of each term since t = 0 (eq. 75).
    pub budget: Budget,
}
