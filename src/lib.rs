//! slosh: a weakly-compressible SPH model of a small sloshing tank.
//!
//! The solver (this crate's modules below) knows nothing of FMI; `fmi` is the FMI 2.0
//! Co-Simulation layer around `simulation::Simulation`.

pub mod boundary;
pub mod contact_angle;
pub mod continuity;
pub mod eos;
pub mod frame;
pub mod geometry;
pub mod kernel;
pub mod linalg;
pub mod momentum;
pub mod motion;
pub mod neighbours;
pub mod newmark;
pub mod oscillator;
pub mod coupling;
pub mod frequency_response;
pub mod pairwise_force;
pub mod particles;
pub mod renormalisation;
pub mod scene;
pub mod solver;
pub mod stability;
pub mod surface_tension;
pub mod timestep;
pub mod viscosity;
pub mod worker_pool;
pub mod diagnostics;
pub mod dimensionless;
pub mod output;
pub mod run;
pub mod simulation;
pub mod analysis;
pub mod reference;
pub mod bench;
pub mod validation;
pub mod fmi;
