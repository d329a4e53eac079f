//! The SPH terms of docs/formulation.md, each a small unit of formulas and per-pair
//! accumulators over plain arrays; they know nothing of scenes, solvers or FMI. An "eq. N" in
//! a comment anywhere in the crate is equation N of docs/formulation.md unless a paper is named
//! with it.

pub mod boundary;
pub mod contact_angle;
pub mod continuity;
pub mod eos;
pub mod kernel;
pub mod linalg;
pub mod mirror;
pub mod momentum;
pub mod neighbours;
pub mod newmark;
pub mod pairwise_force;
pub mod renormalisation;
pub mod stokes_layer;
pub mod surface_tension;
pub mod timestep;
pub mod viscosity;
