//! Co-simulation with the packaged FMU: the reference structure, the master loop that couples
//! it to a tank, the stepped-sine frequency response and the signal fits.

pub mod analysis;
pub mod coupling;
pub mod fmi2_slave;
pub mod fmu_tank;
pub mod frequency_response;
pub mod oscillator;
