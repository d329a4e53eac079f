//! The scheme: combines the terms of eqs. 15-22 and the Adami walls into one weakly-compressible
//! SPH solver in the tank frame, advanced by the explicit Newmark scheme.
//!
//! Per step: predict velocities; one neighbour pass at mid-step for the continuity rate; drift
//! positions and densities; rebuild the cells; one pass for renormalisation and walls; one pass
//! for the accelerations, the density diffusion and the loads on the tank; correct.
//! Every pass gathers per particle, except the continuity pass, the renormalisation and the
//! accelerations' liquid pairs, which take each liquid pair once in a fixed order of tasks
//! (`CellGrid::for_each_fluid_pair`), so results do not depend on the thread count.
//!
//! `run::simulation::Simulation` is the one stepping path, whatever the dimension; `Solver::<D>`
//! is the lower entry for a study that reads the particles, and refuses a scene of another
//! dimension.

pub mod budget;
pub mod checks;
pub mod config;
pub mod frame;
pub mod geometry;
pub mod instructions;
pub mod particles;
pub mod passes;
pub mod settling;
pub mod state;
pub mod worker_pool;

use crate::scene::Scene;
use crate::sph::timestep::{self, Limit, Limits};
use budget::{Budget, liquid_energy};
use checks::{check_drift, check_finite, check_limits};
use config::Config;
use frame::{KinematicsAt, TankKinematics, to_world};
use nalgebra::{Matrix3, SVector, Vector3};
use particles::Particles;
use passes::{Scratch, bytes, cell_grid, correct, drift, evaluate, limits};
use rayon::prelude::*;
use state::{Frozen, Impulse, Loads, State};
use std::sync::Arc;
use worker_pool::WorkerPool;

#[derive(Debug, thiserror::Error)]
pub enum SolverError {
    #[error("unstable step at t = {time} s: {reason}; the state before the step is kept")]
    Unstable { time: f64, reason: String },
    #[error("invalid tank motion at t = {time} s: {reason}")]
    InvalidInput { time: f64, reason: String },
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
    #[error("the liquid did not settle before t = 0: {0}")]
    Settling(Box<SolverError>),
    #[error("a {scene}D scene cannot run in a {solver}D solver")]
    Dimension { scene: usize, solver: usize },
}

pub struct Solver<const D: usize> {
    config: Config<D>,
    state: State<D>,
    trial: State<D>,
    scratch: Scratch<D>,
    /// Shared with the advance that runs on it (`advance_to`), which borrows the rest of the
    /// solver mutably.
    pool: Arc<WorkerPool>,
    /// Steps the settled start took before t = 0 (eq. 80).
    settling_steps: u64,
}

impl<const D: usize> Solver<D> {
    /// Builds the particles of a validated scene, settles them when the scene says (eq. 80),
    /// and evaluates the accelerations at t = 0.
    pub fn new(scene: &Scene, kinematics: TankKinematics) -> Result<Self, SolverError> {
        let mut solver = Self::unsettled(scene, kinematics)?;
        if let Some(settle) = solver.config.settle {
            solver.settle(settle, kinematics)?;
        }
        Ok(solver)
    }

    /// Builds the particles as the lattice lays them, unsettled (a state restored next needs
    /// no settling).
    pub fn unsettled(scene: &Scene, kinematics: TankKinematics) -> Result<Self, SolverError> {
        if scene.dimension != D {
            return Err(SolverError::Dimension { scene: scene.dimension, solver: D });
        }
        let config = Config::<D>::new(scene);
        let slopes =
            if config.settle.is_some() { settling::built_slopes::<D>(scene, &config, &kinematics) } else { [0.0; 2] };
        let particles = geometry::build::<D>(scene, &config.eos, slopes);
        let pool = Arc::new(WorkerPool::new(scene.numerics.threads).map_err(|e| SolverError::Threads(e.to_string()))?);
        let nf = particles.n_fluid;
        let scratch = Scratch::new(&config, &particles);
        let state = State {
            time: 0.0,
            steps: 0,
            particles,
            acceleration: vec![SVector::zeros(); nf],
            diffusion: vec![0.0; nf],
            diffusion_previous: vec![0.0; nf],
            kinematics,
            frozen: Frozen::default(),
            loads: Loads::default(),
            impulse: Impulse::default(),
            limits: Limits {
                cfl: f64::INFINITY,
                force: f64::INFINITY,
                viscous: f64::INFINITY,
                capillary: f64::INFINITY,
            },
            last_dt: 0.0,
            last_limit: Limit::Cfl,
            budget: Budget::default(),
        };
        let mut solver = Self { config, trial: state.clone(), state, scratch, pool, settling_steps: 0 };
        solver.check_kinematics(&kinematics)?;
        solver.start(kinematics);
        Ok(solver)
    }

    /// Makes the present particles the state at t = 0: evaluates the accelerations, the
    /// limits and the energy the budget counts from.
    fn start(&mut self, kinematics: TankKinematics) {
        let Self { config, state, scratch, pool, .. } = self;
        state.time = 0.0;
        state.steps = 0;
        state.budget = Budget::default();
        state.impulse = Impulse::opening_at(0.0);
        state.frozen = frozen(&state.particles, &config.reference_point);
        pool.install(|| {
            // the walls' part is the extrapolation's (`evaluate`)
            scratch.velocities[..state.particles.n_fluid].copy_from_slice(&state.particles.velocity);
            state.budget.power = evaluate(config, state, scratch, &kinematics, 0.0);
            state.limits = limits(config, state);
        });
        state.budget.initial_energy = liquid_energy(config, state);
        state.diffusion_previous.clone_from(&state.diffusion);
        self.trial = self.state.clone();
    }

    /// Steps the settled start took before t = 0, 0 without one.
    pub fn settling_steps(&self) -> u64 {
        self.settling_steps
    }

    pub fn config(&self) -> &Config<D> {
        &self.config
    }

    pub fn state(&self) -> &State<D> {
        &self.state
    }

    /// Kinetic, potential and internal energy of the liquid now (`budget::liquid_energy`).
    pub fn energy(&self) -> f64 {
        liquid_energy(&self.config, &self.state)
    }

    /// Replaces the state (e.g. one saved earlier from the same scene).
    pub fn set_state(&mut self, state: State<D>) {
        self.state = state;
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Neighbour pairs one step visits within the kernel support: (fluid with any particle, as
    /// in the mid-step and force passes; fluid with fluid, as in renormalisation; wall with fluid,
    /// as in the wall extrapolation).
    pub fn interaction_counts(&self) -> (usize, usize, usize) {
        let p = &self.state.particles;
        let mut grid = cell_grid(&self.config, &p.position);
        grid.build(&p.position, p.n_fluid);
        let count = |range: std::ops::Range<usize>, fluid_only: bool| -> usize {
            range
                .into_par_iter()
                .map(|i| {
                    let mut n = 0;
                    let visit = |j: usize, _: SVector<f64, D>, _: f64| n += usize::from(j != i);
                    if fluid_only {
                        grid.for_each_fluid_neighbour(&p.position, &p.position[i], visit)
                    } else {
                        grid.for_each_neighbour(&p.position, &p.position[i], visit)
                    }
                    n
                })
                .sum()
        };
        self.pool.install(|| (count(p.fluid(), false), count(p.fluid(), true), count(p.walls(), true)))
    }

    /// Heap the solver holds: both copies of the state, the scratch buffers and the cells.
    pub fn memory_bytes(&self) -> usize {
        let state = |s: &State<D>| {
            let p = &s.particles;
            bytes(&p.position)
                + bytes(&p.velocity)
                + bytes(&p.density)
                + bytes(&p.pressure)
                + bytes(&p.mass)
                + bytes(&s.acceleration)
                + bytes(&s.diffusion)
                + bytes(&s.diffusion_previous)
        };
        state(&self.state) + state(&self.trial) + self.scratch.memory_bytes()
    }

    /// The step the stability limits allow now.
    pub fn stable_dt(&self) -> (f64, Limit) {
        match self.config.fixed_dt {
            Some(dt) => (dt, Limit::Fixed),
            None => self.state.limits.smallest(),
        }
    }

    /// Sub-cycles to exactly `t_end`, with the tank motion given as a function of time; the
    /// mean loads average over this advance from its first step on. On an unstable step the
    /// state before that step is kept and the error says why.
    pub fn advance_to(&mut self, t_end: f64, kinematics: &KinematicsAt<'_>) -> Result<(), SolverError> {
        // The whole advance runs on the pool's thread: handing each step (or each pass) over
        // from the caller's thread and back costs two futex wake-ups, a few per cent of a step
        // of the FMU's small tank.
        let pool = Arc::clone(&self.pool);
        pool.install(|| {
            let window = self.state.time;
            while self.state.time < t_end {
                let (stable, limit) = self.stable_dt();
                let (dt, lands) = timestep::landing_step(self.state.time, t_end, stable);
                let t_new = if lands { t_end } else { self.state.time + dt };
                let motion = kinematics(t_new);
                self.check_kinematics(&motion)?;
                self.step(dt, t_new, &motion, window)?;
                self.state.last_limit = if dt < stable { Limit::Landing } else { limit };
            }
            Ok(())
        })
    }

    /// Refuses a motion that is not finite, or that turns a 2D slice out of its x-z plane.
    fn check_kinematics(&self, k: &TankKinematics) -> Result<(), SolverError> {
        let vectors = [k.acceleration, k.angle, k.angular_velocity, k.angular_acceleration];
        let reason = if !vectors.iter().flat_map(|v| v.iter()).all(|a| a.is_finite()) {
            format!(
                "tank motion is not finite: acceleration {:?}, angle {:?}, angular velocity {:?}, angular acceleration {:?}",
                k.acceleration.as_slice(),
                k.angle.as_slice(),
                k.angular_velocity.as_slice(),
                k.angular_acceleration.as_slice()
            )
        } else if let Some(components) = (D == 2).then(|| k.out_of_plane()).flatten() {
            format!("a 2D slice turns about y only, but {components}")
        } else {
            return Ok(());
        };
        Err(SolverError::InvalidInput { time: self.state.time, reason })
    }

    /// One Newmark step of size dt ending at t_new, computed on a copy of the state that
    /// replaces it only when the step is sound. Its loads add to the impulse of the advance
    /// that began at `window`: the first step opens it, so that a refused first step leaves the
    /// last advance's mean loads in place with the rest of the state. Runs on the solver's pool,
    /// which `advance_to` installs: outside it rayon would start its global pool, whose threads
    /// outlive the solver (an FMU loaded and freed many times would pile them up).
    fn step(&mut self, dt: f64, t_new: f64, kinematics: &TankKinematics, window: f64) -> Result<(), SolverError> {
        let Self { config, state, trial, scratch, .. } = self;
        trial.clone_from(state);
        if trial.impulse.since != window {
            trial.impulse = Impulse::opening_at(window);
        }
        newmark_step(config, trial, scratch, kinematics, dt, t_new)
            .map_err(|reason| SolverError::Unstable { time: state.time, reason })?;
        trial.time = t_new;
        trial.steps += 1;
        trial.last_dt = dt;
        trial.limits = limits(config, trial);
        check_limits(config, &trial.limits).map_err(|reason| SolverError::Unstable { time: state.time, reason })?;
        std::mem::swap(state, trial);
        Ok(())
    }
}

/// Drift, force evaluation and correction of one step on `trial` (on the solver's pool), with
/// the step's loads added to the impulse; the reason when the step went unsound.
fn newmark_step<const D: usize>(
    config: &Config<D>,
    trial: &mut State<D>,
    scratch: &mut Scratch<D>,
    kinematics: &TankKinematics,
    dt: f64,
    t_new: f64,
) -> Result<(), String> {
    let frozen = trial.frozen;
    let before = (trial.loads, config.rigid(&trial.kinematics, trial.time, &frozen));
    drift(config, trial, scratch, dt);
    check_drift(config, trial)?;
    let nm = config.newmark;
    scratch.velocities[..trial.particles.n_fluid]
        .par_iter_mut()
        .zip(scratch.predicted_velocity.par_iter().zip(trial.acceleration.par_iter()))
        .for_each(|(u, (u_p, a))| *u = nm.evaluation_velocity(u_p, a, dt));
    let power = evaluate(config, trial, scratch, kinematics, t_new);
    correct(config, trial, scratch, dt);
    trial.budget.add_step(&power, dt);
    let after = config.rigid(kinematics, t_new, &frozen);
    trial.impulse.add_step((&before.0, &before.1), (&trial.loads, &after), config.newmark.gamma, dt);
    check_finite(trial)
}

/// The liquid as it stands, frozen: its mass, centre of mass and inertia about `pivot`, world
/// (3-vector) form of the tank axes; summed in particle order, the same for any thread count.
fn frozen<const D: usize>(p: &Particles<D>, pivot: &Vector3<f64>) -> Frozen {
    let mass: f64 = p.fluid().map(|i| p.mass[i]).sum();
    let moment = p.fluid().fold(Vector3::zeros(), |x, i| x + to_world(&p.position[i]) * p.mass[i]);
    let inertia = p.fluid().fold(Matrix3::zeros(), |inertia, i| {
        let r = to_world(&p.position[i]) - pivot;
        inertia + (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * p.mass[i]
    });
    Frozen { mass, centre: if mass > 0.0 { moment / mass } else { Vector3::zeros() }, inertia }
}
