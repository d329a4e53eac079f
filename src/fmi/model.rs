//! SloshingTank, the model: what the FMU does at initialisation, per communication step and
//! when a state is saved or restored. The generic FMI state machine around it is `instance`.

use super::variables::{self, INPUTS, Inputs, Values};
use crate::run::output;
use crate::run::simulation::{Simulation, Snapshot, SolverError, TankKinematics};
use crate::scene::{Scene, SceneError};
use nalgebra::Vector3;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Relative tolerance on the communication point and the stop time (jitter of the master's
/// time arithmetic); the snapshot times take it too.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The model's values and its simulation, which exists from initialisation on.
#[derive(Default)]
pub struct SloshingTank {
    pub values: Values,
    /// d(input)/dt over the coming step, from fmi2SetRealInputDerivatives.
    pub input_derivatives: Inputs,
    simulation: Option<Simulation>,
    /// The particle snapshots written, by index k (at t = k * output.vtk_interval): the time
    /// collection particles.pvd lists them.
    snapshots: BTreeMap<u64, f64>,
}

impl SloshingTank {
    /// Validates the parameters and builds the simulation with the inputs at the start time;
    /// returns the lines for the solver log, or why the parameters are refused.
    pub fn initialise(&mut self) -> Result<Vec<String>, String> {
        self.values.scene.apply_resolution();
        let scene = &self.values.scene;
        scene.validate().map_err(|e| format!("invalid parameter {}", describe_scene_error(&e)))?;
        let simulation = Simulation::new(scene, kinematics(&self.values.inputs)).map_err(|e| e.to_string())?;
        let (fluid, walls) = simulation.particle_count();
        let mut log = vec![format!(
            "{fluid} fluid and {walls} wall particles, c0 = {} m/s, pair loops on {} (numerics.vector_code)",
            simulation.sound_speed(),
            simulation.instructions()
        )];
        log.extend(scene.report());
        self.values.outputs = Some(simulation.diagnostics());
        self.simulation = Some(simulation);
        Ok(log)
    }

    /// Simulated time since the start, 0 before initialisation.
    pub fn time(&self) -> f64 {
        self.simulation.as_ref().map_or(0.0, Simulation::time)
    }

    fn simulation(&self) -> &Simulation {
        self.simulation.as_ref().expect("a simulation exists from ExitInitializationMode on")
    }

    /// Advances to simulated time `t_end`, the inputs held from their present values (or ramped
    /// by their derivatives, which the step uses up). Returns the step's line for the solver
    /// log, whose time is the FMU time (`start_time` + simulated time), and whether the step was
    /// sound; the outputs are those of the last good state either way.
    pub fn step(&mut self, t_end: f64, start_time: f64) -> (String, Result<(), SolverError>) {
        let simulation = self.simulation.as_mut().expect("a simulation exists from ExitInitializationMode on");
        let (inputs, rate, t0) = (self.values.inputs, self.input_derivatives, simulation.time());
        let ramped = move |s: f64| kinematics(&std::array::from_fn(|k| inputs[k] + rate[k] * (s - t0)));
        let steps_before = simulation.steps();
        let result = simulation.advance_to(t_end, &ramped);
        let d = simulation.diagnostics();
        self.input_derivatives = [0.0; INPUTS];
        let line = format!(
            "step to t = {} s: {} internal steps (total {}), last dt = {:.3e} s ({}), max |rho/rho0 - 1| = {:.2e}",
            start_time + simulation.time(),
            d.steps - steps_before,
            d.steps,
            d.dt,
            d.dt_limit,
            d.max_density_deviation
        );
        self.values.outputs = Some(d);
        (line, result)
    }

    /// Writes `particles_NNNNNN.vtp` when a multiple of output.vtk_interval has been reached,
    /// and rewrites the time collection `particles.pvd` beside it (ParaView opens the run as one
    /// series, as it does the CLI's); Err says why a file could not be written.
    pub fn write_snapshot_if_due(&mut self) -> Result<(), String> {
        let (folder, interval) = (&self.values.vtk_folder, self.values.scene.output.vtk_interval);
        let Some(simulation) = self.simulation.as_ref().filter(|_| !folder.is_empty() && interval > 0.0) else {
            return Ok(());
        };
        let k = (simulation.time() / interval + TIME_TOLERANCE).floor() as u64;
        if self.snapshots.last_key_value().is_some_and(|(&written, _)| written >= k) {
            return Ok(());
        }
        let folder = PathBuf::from(folder);
        let path = folder.join(snapshot_name(k));
        let written = std::fs::create_dir_all(&folder).and_then(|()| simulation.write_vtk(&path));
        self.snapshots.insert(k, simulation.time());
        written.map_err(|e| format!("cannot write the particle snapshot {}: {e}", path.display()))?;
        let collection: Vec<(f64, String)> = self.snapshots.iter().map(|(&k, &t)| (t, snapshot_name(k))).collect();
        let pvd = folder.join("particles.pvd");
        output::write_pvd(&pvd, &collection).map_err(|e| format!("cannot write {}: {e}", pvd.display()))
    }

    pub fn snapshot(&self) -> Snapshot {
        self.simulation().snapshot()
    }

    /// Puts a saved state back, rebuilding the simulation when it was saved with other
    /// parameters (a state deserialised into another instance).
    pub fn restore(
        &mut self,
        scene_toml: &str,
        vtk_folder: &str,
        inputs: Inputs,
        snapshot: &Snapshot,
    ) -> Result<(), String> {
        let scene = Scene::from_toml_str(scene_toml).map_err(|e| format!("the saved parameters are invalid: {e}"))?;
        if self.values.scene != scene {
            self.simulation = Some(Simulation::unsettled(&scene).map_err(|e| e.to_string())?);
        }
        let simulation = self.simulation.as_mut().expect("a simulation exists once initialized");
        simulation.restore(snapshot).map_err(|e| e.to_string())?;
        self.values =
            Values { scene, vtk_folder: vtk_folder.to_owned(), inputs, outputs: Some(simulation.diagnostics()) };
        self.input_derivatives = [0.0; INPUTS];
        // the snapshots after the restored time belong to the abandoned run: written again as
        // the run goes on
        let time = simulation.time();
        self.snapshots.retain(|_, &mut t| t <= time * (1.0 + TIME_TOLERANCE));
        Ok(())
    }
}

/// The tank's motion from the inputs' values, in the table's order: acceleration, angle, angular
/// velocity, angular acceleration.
fn kinematics(inputs: &Inputs) -> TankKinematics {
    let vector = |k: usize| Vector3::new(inputs[k], inputs[k + 1], inputs[k + 2]);
    TankKinematics {
        acceleration: vector(0),
        angle: vector(3),
        angular_velocity: vector(6),
        angular_acceleration: vector(9),
    }
}

fn snapshot_name(k: u64) -> String {
    format!("particles_{k:06}.vtp")
}

/// A validation error with the scene field replaced by the FMI variable that sets it.
fn describe_scene_error(error: &SceneError) -> String {
    match error {
        SceneError::Invalid { field, value, rule } => match variables::name_of_scene_field(field) {
            Some(name) => format!("{name} = {value}: {rule}"),
            None => format!("(scene field {field}, fixed in the FMU) = {value}: {rule}"),
        },
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_errors_name_the_fmi_variable() {
        let mut scene = Scene::default();
        scene.motion = crate::scene::Motion::FreeDecay { amplitude: 1.0 };
        let message = describe_scene_error(&scene.validate().unwrap_err());
        assert!(message.starts_with("motion.free_decay_amplitude = 1: "), "{message}");
    }
}
