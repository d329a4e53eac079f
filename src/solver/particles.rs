//! Particle state: plain arrays, fluid particles first, then wall particles (the velocities:
//! fluid only).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Fluid,
    Wall,
}

/// Every per-particle quantity of the solver, one flat array each, so that a GPU kernel could
/// own the same buffers. Indices `0..n_fluid` are fluid, `n_fluid..len()` are walls.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Particles<const D: usize> {
    pub n_fluid: usize,
    pub position: Vec<SVector<f64, D>>,
    /// Velocity in the tank frame, of the fluid particles only (`0..n_fluid`): the walls are at
    /// rest in it (the extrapolated no-slip velocity of eq. 49 is the force evaluation's, in
    /// its scratch).
    pub velocity: Vec<SVector<f64, D>>,
    pub density: Vec<f64>,
    pub pressure: Vec<f64>,
    pub mass: Vec<f64>,
}

impl<const D: usize> Particles<D> {
    pub fn len(&self) -> usize {
        self.position.len()
    }

    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    pub fn kind(&self, i: usize) -> Kind {
        if i < self.n_fluid { Kind::Fluid } else { Kind::Wall }
    }

    pub fn fluid(&self) -> std::ops::Range<usize> {
        0..self.n_fluid
    }

    pub fn walls(&self) -> std::ops::Range<usize> {
        self.n_fluid..self.len()
    }

    #[inline]
    pub fn volume(&self, i: usize) -> f64 {
        self.mass[i] / self.density[i]
    }
}
