//! A run of a scene whatever its dimension: the one entry point the CLI and the FMU step
//! through, so both land on their output or communication times the same way.

use crate::run::diagnostics::{Diagnostics, Observer};
use crate::run::output;
use crate::scene::Scene;
use crate::solver::Solver;
use crate::solver::state::State;
use crate::sph::timestep::Limit;
use serde::{Deserialize, Serialize};
use std::any::Any;
use std::path::Path;

pub use crate::solver::SolverError;
pub use crate::solver::frame::{KinematicsAt, TankKinematics};

enum Dimensioned {
    Two(Solver<2>),
    Three(Solver<3>),
}

/// The complete state of a run, opaque outside the solver: restored into a simulation of the
/// same scene, the same steps repeat the outputs bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot(DimensionedState);

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum DimensionedState {
    Two(State<2>),
    Three(State<3>),
}

#[derive(Debug, thiserror::Error)]
#[error("the saved state does not fit this scene: {0}")]
pub struct SnapshotMismatch(String);

pub struct Simulation {
    solver: Dimensioned,
    observer: Observer,
}

/// Calls `$body` with `$s` bound to the solver of either dimension: with `Simulation::build`, the
/// one place the scene's dimension picks the solver.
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
    /// Builds the particles of a validated scene and settles them when the scene says
    /// (eq. 80); `kinematics` is the tank motion at t = 0.
    pub fn new(scene: &Scene, kinematics: TankKinematics) -> Result<Self, SolverError> {
        Self::build(scene, kinematics, true)
    }

    /// The same, unsettled: for a state that is restored next.
    pub fn unsettled(scene: &Scene) -> Result<Self, SolverError> {
        Self::build(scene, TankKinematics::default(), false)
    }

    fn build(scene: &Scene, kinematics: TankKinematics, settle: bool) -> Result<Self, SolverError> {
        fn solver<const D: usize>(scene: &Scene, k: TankKinematics, settle: bool) -> Result<Solver<D>, SolverError> {
            if settle { Solver::new(scene, k) } else { Solver::unsettled(scene, k) }
        }
        let solver = match scene.dimension {
            2 => Dimensioned::Two(solver(scene, kinematics, settle)?),
            _ => Dimensioned::Three(solver(scene, kinematics, settle)?),
        };
        Ok(Self { solver, observer: Observer::new(scene) })
    }

    /// Steps the settled start took before t = 0.
    pub fn settling_steps(&self) -> u64 {
        with_solver!(self, s => s.settling_steps())
    }

    pub fn time(&self) -> f64 {
        with_solver!(self, s => s.time())
    }

    /// Internal steps since t = 0.
    pub fn steps(&self) -> u64 {
        with_solver!(self, s => s.state().steps)
    }

    pub fn sound_speed(&self) -> f64 {
        with_solver!(self, s => s.config().eos.c0)
    }

    /// The instruction set the pair loops run on, by name.
    pub fn instructions(&self) -> &'static str {
        with_solver!(self, s => s.config().instructions.name())
    }

    pub fn particle_count(&self) -> (usize, usize) {
        with_solver!(self, s => {
            let p = &s.state().particles;
            (p.n_fluid, p.len() - p.n_fluid)
        })
    }

    pub fn advance_to(&mut self, t_end: f64, kinematics: &KinematicsAt<'_>) -> Result<(), SolverError> {
        with_solver!(mut self, s => s.advance_to(t_end, kinematics))
    }

    pub fn diagnostics(&self) -> Diagnostics {
        with_solver!(self, s => self.observer.observe(s))
    }

    pub fn probe_count(&self) -> usize {
        self.observer.probes.len()
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot(match &self.solver {
            Dimensioned::Two(s) => DimensionedState::Two(s.state().clone()),
            Dimensioned::Three(s) => DimensionedState::Three(s.state().clone()),
        })
    }

    /// Puts back a snapshot taken of a simulation of the same scene.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), SnapshotMismatch> {
        match (&mut self.solver, &snapshot.0) {
            (Dimensioned::Two(s), DimensionedState::Two(state)) => restore_state(s, state),
            (Dimensioned::Three(s), DimensionedState::Three(state)) => restore_state(s, state),
            _ => Err(SnapshotMismatch("it was taken in the other dimension".into())),
        }
    }

    /// The solver, for a study that reads its particles: None unless D is the scene's dimension.
    pub fn solver<const D: usize>(&self) -> Option<&Solver<D>> {
        with_solver!(self, s => (s as &dyn Any).downcast_ref())
    }

    /// The step the stability limits allow now.
    pub fn stable_dt(&self) -> (f64, Limit) {
        with_solver!(self, s => s.stable_dt())
    }

    /// Neighbour pairs one step visits (`Solver::interaction_counts`).
    pub fn interaction_counts(&self) -> (usize, usize, usize) {
        with_solver!(self, s => s.interaction_counts())
    }

    /// Heap the solver holds.
    pub fn memory_bytes(&self) -> usize {
        with_solver!(self, s => s.memory_bytes())
    }

    pub fn write_vtk(&self, path: &Path) -> std::io::Result<()> {
        with_solver!(self, s => output::write_vtp(path, &s.state().particles))
    }
}

fn restore_state<const D: usize>(solver: &mut Solver<D>, state: &State<D>) -> Result<(), SnapshotMismatch> {
    if !state.lengths_agree() {
        return Err(SnapshotMismatch(
            "its per-particle arrays' lengths do not agree (another version's state?)".into(),
        ));
    }
    let (saved, current) = (&state.particles, &solver.state().particles);
    if (saved.n_fluid, saved.len()) != (current.n_fluid, current.len()) {
        return Err(SnapshotMismatch(format!(
            "{} fluid and {} wall particles saved, {} and {} here",
            saved.n_fluid,
            saved.len() - saved.n_fluid,
            current.n_fluid,
            current.len() - current.n_fluid
        )));
    }
    solver.set_state(state.clone());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    /// A snapshot whose arrays disagree in length is refused with a reason, and the state is
    /// left as it was; the snapshot as taken is put back.
    #[test]
    fn a_snapshot_of_disagreeing_lengths_is_refused() {
        let mut sim = Simulation::unsettled(&Scene::default()).unwrap();
        let good = sim.snapshot();
        let mut bad = good.clone();
        let DimensionedState::Two(state) = &mut bad.0 else { unreachable!("the default scene is 2D") };
        assert!(state.lengths_agree());
        state.particles.velocity.push(SVector::zeros());
        let refused = sim.restore(&bad).unwrap_err().to_string();
        assert!(refused.contains("lengths do not agree"), "{refused}");
        assert_eq!(sim.snapshot(), good);
        sim.restore(&good).unwrap();
    }
}
