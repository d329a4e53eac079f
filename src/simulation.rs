//! A run of a scene whatever its dimension: the one entry point the CLI and the FMU step
//! through, so both land on their output or communication times the same way.

use crate::diagnostics::{Diagnostics, Observer};
use crate::frame::TankKinematics;
use crate::output;
use crate::scene::Scene;
use crate::solver::{Solver, SolverError};
use std::path::Path;

enum Dimensioned {
    Two(Solver<2>),
    Three(Solver<3>),
}

pub struct Simulation {
    solver: Dimensioned,
    observer: Observer,
}

/// Calls `$body` with `$s` bound to the solver of either dimension.
macro_rules! with_solver {
    ($self:expr, $s:ident => $body:expr) => {
        match &$self.solver {
            Dimensioned::Two($s) => $body,
            Dimensioned::Three($s) => $body,
        }
    };
    (mut $self:expr, $s:ident => $body:expr) => {
        match &mut $self.solver {
            Dimensioned::Two($s) => $body,
            Dimensioned::Three($s) => $body,
        }
    };
}

impl Simulation {
    /// Builds the particles of a validated scene; `kinematics` is the tank motion at t = 0.
    pub fn new(scene: &Scene, kinematics: TankKinematics) -> Result<Self, SolverError> {
        let solver = match scene.dimension {
            2 => Dimensioned::Two(Solver::new(scene, kinematics)?),
            _ => Dimensioned::Three(Solver::new(scene, kinematics)?),
        };
        Ok(Self { solver, observer: Observer::new(scene) })
    }

    pub fn time(&self) -> f64 {
        with_solver!(self, s => s.time())
    }

    pub fn sound_speed(&self) -> f64 {
        with_solver!(self, s => s.config().eos.c0)
    }

    pub fn particle_count(&self) -> (usize, usize) {
        with_solver!(self, s => {
            let p = &s.state().particles;
            (p.n_fluid, p.len() - p.n_fluid)
        })
    }

    pub fn advance_to(&mut self, t_end: f64, kinematics: &dyn Fn(f64) -> TankKinematics) -> Result<(), SolverError> {
        with_solver!(mut self, s => s.advance_to(t_end, kinematics))
    }

    pub fn diagnostics(&self) -> Diagnostics {
        with_solver!(self, s => self.observer.observe(s))
    }

    pub fn probe_count(&self) -> usize {
        self.observer.probes.len()
    }

    pub fn write_vtk(&self, path: &Path) -> std::io::Result<()> {
        with_solver!(self, s => output::write_vtp(path, &s.state().particles))
    }
}
