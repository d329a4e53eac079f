//! The settled start (docs/formulation.md eq. 80): before t = 0 the liquid runs under the
//! scheme's own forces, held by a drag and by the body force under which the built free surface
//! is level, until the lattice has found the discrete equilibrium; then the drag fades out and
//! the clock starts. Without it, the lattice as built is out of equilibrium at the walls and the
//! free surface, and rings at its acoustic period for the first periods of a run.

use super::{Solver, SolverError};
use crate::scene::resolve::Resolved;
use crate::scene::{Motion, Scene};
use crate::solver::config::Config;
use crate::solver::frame::{Hold, TankKinematics};
use crate::solver::geometry::level_slopes;
use std::f64::consts::PI;

impl<const D: usize> Solver<D> {
    /// Settles the liquid under the tank motion at t = 0, then restarts the clock. The liquid
    /// keeps the velocities it has when the drag has faded: zeroed, the density diffusion's
    /// change at rest would set it ringing (docs/coupling.md, settled start).
    pub(super) fn settle(&mut self, hold: Hold, kinematics: TankKinematics) -> Result<(), SolverError> {
        self.config.hold = Some(hold);
        let settled = self.advance_to(hold.fade[1], &|_| kinematics);
        self.config.hold = None;
        settled.map_err(|e| SolverError::Settling(Box::new(e)))?;
        self.settling_steps = self.state.steps;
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

/// The settled start the scene asks for, if any: its drag and when it fades, and the
/// free-decay scene's first mode to hold (a level surface otherwise) under gravity and the
/// surface tension that runs. It ends when the drag has faded.
pub fn plan(scene: &Scene, resolved: &Resolved) -> Option<Hold> {
    let settling = resolved.settling?;
    let amplitude = match scene.motion {
        Motion::FreeDecay { amplitude } => amplitude,
        _ => 0.0,
    };
    let wavenumber = PI / scene.tank.length;
    let capillary_stiffness = resolved.sigma_over_rho * wavenumber * wavenumber;
    let fade = [settling.duration, settling.duration + settling.fade];
    Some(Hold { drag_rate: settling.drag_rate, fade, amplitude, wavenumber, capillary_stiffness })
}
