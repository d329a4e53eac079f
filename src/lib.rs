//! slosh: a weakly-compressible SPH model of a small sloshing tank, shipped as an FMI 2.0
//! Co-Simulation FMU.
//!
//! The layers, each importing only those above it in this list (`tests/layering.rs` holds
//! them to it):

/// Co-simulation on top of the FMU: the reference structure, the master loop, frequency
/// response and signal analysis (feature `studies`).
#[cfg(feature = "studies")]
pub mod cosim;
/// The FMI 2.0 Co-Simulation layer around `run::simulation::Simulation`.
pub mod fmi;
/// A run of a scene: the one stepping path (`Simulation`), the standalone run, diagnostics,
/// output files and the throughput benchmark.
pub mod run;
/// The scene: one table of every parameter, its bounds, its validation, the `auto` switches
/// resolved, the dimensionless groups and the prescribed motion.
pub mod scene;
/// The solver: the particle state, the tank frame, and the step that combines the terms.
pub mod solver;
/// The SPH terms: kernel, neighbour search, equation of state, continuity, momentum,
/// viscosity, walls, surface tension, time integration; formulas and accumulators only.
pub mod sph;
/// Validation and stability studies and their analytic references (feature `studies`).
#[cfg(feature = "studies")]
pub mod studies;
