//! The FMI 2.0 Co-Simulation interface of the solver, shipped as `SloshingTank.fmu`.
//!
//! The FMI layer drives a `Simulation` of a `Scene` and reads its `Diagnostics`; it knows
//! nothing of the SPH scheme. `variables` is the one table of the FMU's variables, from which
//! `model_description` and `documentation` are written; `model` is what SloshingTank does at
//! initialisation and per step; `instance` is the generic state machine around it, safe Rust; `exports` is the C boundary, the only place with `unsafe`;
//! `package` zips the FMU.

pub mod c_types;
pub mod documentation;
pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod package;
pub mod variables;

pub const MODEL_IDENTIFIER: &str = "SloshingTank";

/// Shared by the code and modelDescription.xml; fmi2Instantiate refuses any other, and a saved
/// state of another carries its own. A new one with every change of the variables or of the
/// saved state's layout (last: the rotation inputs and the sloshing moment, issue 14).
pub const GUID: &str = "{6388f7ef-63a1-41fb-a480-494c6865bcb6}";

/// (name, description) of each log category, in the order of `instance::Category`.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logStatusError", "errors: illegal calls, invalid values, unstable steps"),
    ("logStatusWarning", "warnings: snapshots that could not be written"),
    ("logSolver", "per communication step: internal steps, last dt and what limited it, density deviation"),
];
