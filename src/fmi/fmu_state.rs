//! A saved FMU state (fmi2GetFMUstate) and its byte form (fmi2SerializeFMUstate).

use super::GUID;
use super::variables::Inputs;
use crate::run::simulation::Snapshot;
use serde::{Deserialize, Serialize};

/// Everything that determines what the instance does next: the parameters, the inputs and the
/// complete solver state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FmuState {
    /// Refuses bytes of another FMU, or of another version of this one.
    pub guid: String,
    /// The scene as TOML, whose numbers round-trip exactly.
    pub scene: String,
    pub vtk_folder: String,
    /// The inputs' values (variables::INPUTS).
    pub inputs: Inputs,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub snapshot: Snapshot,
}

impl FmuState {
    pub fn to_bytes(&self) -> Vec<u8> {
        postcard::to_stdvec(self).expect("serialising to memory cannot fail")
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let state: Self = postcard::from_bytes(bytes)
            .map_err(|e| format!("the bytes are not a serialised SloshingTank state ({e})"))?;
        if state.guid != GUID {
            return Err(format!("the state was saved by an FMU with GUID {}, this one is {GUID}", state.guid));
        }
        Ok(state)
    }
}
