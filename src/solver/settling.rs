//! The settled start (docs/formulation.md eq. 80): before t = 0 the liquid runs under the
//! scheme's own forces, held by a drag and by the body force under which the built free surface
//! is level, until the lattice has found the discrete equilibrium; then its velocities are
//! zeroed and the clock starts. Without it, the lattice as built is out of equilibrium at the
//! walls and the free surface, and rings at its acoustic period for the first periods of a run.

use super::{Solver, SolverError};
use crate::scene::resolve::Resolved;
use crate::scene::{Motion, Scene};
use crate::solver::config::Config;
use crate::solver::frame::{Hold, TankKinematics};
use crate::solver::geometry::level_slopes;
use nalgebra::SVector;
use std::f64::consts::PI;

/// How the liquid settles before t = 0: for how long, and held by what.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settle {
    pub duration: f64,
    pub hold: Hold,
}

impl<const D: usize> Solver<D> {
    /// Settles the liquid under the tank motion at t = 0, then restarts the clock at rest.
    pub(super) fn settle(&mut self, settle: Settle, kinematics: TankKinematics) -> Result<(), SolverError> {
        self.config.hold = Some(settle.hold);
        let settled = self.advance_to(settle.duration, &|_| kinematics);
        self.config.hold = None;
        settled.map_err(|e| SolverError::Settling(Box::new(e)))?;
        self.settling_steps = self.state.steps;
        let p = &mut self.state.particles;
        p.velocity[..p.n_fluid].fill(SVector::zeros());
        self.start(kinematics);
        Ok(())
    }
}

/// The slopes of the surface a settled start builds the layer with: level under the gravity of
/// the tank's attitude at t = 0, so that the liquid settles level in the world; level in the
/// tank when that plane would reach the floor or the roof.
pub(super) fn built_slopes<const D: usize>(scene: &Scene, config: &Config<D>, kinematics: &TankKinematics) -> [f64; 2] {
    let slopes = level_slopes(&kinematics.to_tank_axes(&config.gravity.full));
    let across = if D == 3 { slopes[1].abs() * 0.5 * scene.tank.width } else { 0.0 };
    let rise = slopes[0].abs() * 0.5 * scene.tank.length + across;
    if rise < scene.fill.height && scene.fill.height + rise < scene.tank.height { slopes } else { [0.0; 2] }
}

/// The settled start the scene asks for, if any: its duration and drag, and the free-decay
/// scene's first mode to hold (a level surface otherwise) under gravity and the surface tension
/// that runs.
pub fn plan(scene: &Scene, resolved: &Resolved) -> Option<Settle> {
    let settling = resolved.settling?;
    let amplitude = match scene.motion {
        Motion::FreeDecay { amplitude } => amplitude,
        _ => 0.0,
    };
    let wavenumber = PI / scene.tank.length;
    let capillary_stiffness = resolved.sigma_over_rho * wavenumber * wavenumber;
    Some(Settle {
        duration: settling.duration,
        hold: Hold { drag_rate: settling.drag_rate, amplitude, wavenumber, capillary_stiffness },
    })
}
