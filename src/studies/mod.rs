//! The validation cases as measurements, the stability assessment, and the analytic solutions
//! and experimental data they compare against.

pub mod reference;
pub mod scenes;
pub mod stability;
pub mod validation;
