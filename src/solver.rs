//! The scheme: combines the terms of eqs. 15-22 and the Adami walls into one weakly-compressible
//! SPH solver in the tank frame, advanced by the explicit Newmark scheme.
//!
//! Per step: predict velocities; one neighbour pass at mid-step for the continuity rate; drift
//! positions and densities; rebuild the cells; one pass for renormalisation and walls; one pass
//! for the accelerations, the density diffusion and the loads on the tank; correct.
//! Every pass gathers per particle, so results do not depend on the thread count.

use crate::boundary::{WallState, WallSums};
use crate::continuity;
use crate::eos::Tait;
use crate::frame::{TankFrame, TankKinematics, to_world};
use crate::geometry;
use crate::kernel::WendlandC2;
use crate::momentum;
use crate::neighbours::CellGrid;
use crate::newmark::Newmark;
use crate::particles::Particles;
use crate::renormalisation::{self, Renormalised};
use crate::contact_angle::ContactAngle;
use crate::pairwise_force::Pairwise;
use crate::scene::{DensityDiffusion, Scene, SurfaceTensionModel, WallSlip};
use crate::surface_tension::{self, Csf, Form, Neighbourhood};
use crate::timestep::{self, Factors, Limit, Limits};
use crate::viscosity;
use crate::worker_pool::WorkerPool;
use nalgebra::{SVector, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Debug, thiserror::Error)]
pub enum SolverError {
    #[error("unstable step at t = {time} s: {reason}; the state before the step is kept")]
    Unstable { time: f64, reason: String },
    #[error("invalid tank motion at t = {time} s: {reason}")]
    InvalidInput { time: f64, reason: String },
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
}

/// Constants of a run, derived once from the scene.
#[derive(Clone, Debug)]
pub struct Config<const D: usize> {
    pub kernel: WendlandC2<D>,
    pub eos: Tait,
    pub newmark: Newmark,
    pub factors: Factors,
    pub h: f64,
    pub dx: f64,
    pub nu: f64,
    pub alpha: f64,
    pub delta: f64,
    pub density_diffusion: DensityDiffusion,
    pub pressure: bool,
    pub artificial_viscosity: bool,
    pub laminar_viscosity: bool,
    pub body_force: bool,
    pub wall_slip: WallSlip,
    pub gravity: Vector3<f64>,
    pub gravity_ramp_time: f64,
    pub fixed_dt: Option<f64>,
    pub max_density_deviation: f64,
    /// The smallest step a stability limit may ask for [s].
    pub min_dt: f64,
    pub tank_extent: SVector<f64, D>,
    /// Whether the tank has wall particles (false: a free droplet).
    pub walls: bool,
    pub periodic_x: Option<f64>,
    /// The CSF models (eqs. 25-36, 40); None when off.
    pub csf: Option<Csf>,
    /// The pairwise force (eq. 39); None when off.
    pub pairwise: Option<Pairwise>,
    /// sigma / rho0 of the surface-tension model that is on, for the capillary step limit.
    pub capillarity: Option<f64>,
    pub reference_point: Vector3<f64>,
}

impl<const D: usize> Config<D> {
    pub fn new(scene: &Scene) -> Self {
        let n = &scene.numerics;
        let h = scene.smoothing_length();
        let c0 = scene.sound_speed();
        let tank_extent = SVector::<f64, D>::from_fn(|a, _| match (D, a) {
            (_, 0) => scene.tank.length,
            (3, 1) => scene.tank.width,
            _ => scene.tank.height,
        });
        Self {
            kernel: WendlandC2::new(h),
            eos: Tait::new(scene.fluid.density, c0),
            newmark: Newmark { gamma: n.newmark_gamma, beta: n.newmark_beta },
            factors: Factors { cfl: n.cfl, force: n.force_factor, viscous: n.viscous_factor },
            h,
            dx: n.dx,
            nu: scene.fluid.viscosity,
            alpha: n.alpha,
            delta: n.delta,
            density_diffusion: if n.delta > 0.0 { n.density_diffusion } else { DensityDiffusion::Off },
            pressure: scene.physics.pressure,
            artificial_viscosity: scene.physics.artificial_viscosity && n.alpha > 0.0,
            laminar_viscosity: scene.laminar_viscosity_runs(),
            body_force: scene.physics.body_force,
            wall_slip: scene.physics.wall_slip,
            gravity: scene.gravity(),
            gravity_ramp_time: scene.fluid.gravity_ramp_time,
            fixed_dt: n.fixed_dt,
            max_density_deviation: n.max_density_deviation,
            min_dt: n.min_dt_fraction * n.cfl * h / c0,
            tank_extent,
            walls: scene.tank.walls,
            periodic_x: scene.tank.periodic_x.then_some(scene.tank.length),
            csf: csf::<D>(scene),
            pairwise: scene.pairwise_force::<D>(),
            capillarity: Some(scene.sigma_over_rho()).filter(|&s| s > 0.0),
            reference_point: Vector3::from(scene.tank.reference_point),
        }
    }

    /// Gravity at time t, ramped in as the scene asks.
    pub fn gravity_at(&self, t: f64) -> Vector3<f64> {
        self.gravity * crate::motion::gravity_ramp(t, self.gravity_ramp_time)
    }

    fn frame(&self, kinematics: &TankKinematics, t: f64) -> TankFrame<D> {
        let gravity = if self.body_force { self.gravity_at(t) } else { Vector3::zeros() };
        let kinematics = if self.body_force { *kinematics } else { TankKinematics::default() };
        TankFrame::new(&gravity, &kinematics)
    }
}

fn csf<const D: usize>(scene: &Scene) -> Option<Csf> {
    let st = &scene.surface_tension;
    let form = match scene.surface_tension_model() {
        SurfaceTensionModel::Csf => Form::ContactAngle,
        SurfaceTensionModel::CsfDivergence => Form::Divergence,
        _ => return None,
    };
    let (dx, threshold) = (scene.numerics.dx, st.surface_threshold);
    Some(Csf { form, sigma: st.sigma, threshold, contact_angle: ContactAngle::new(st.contact_angle, dx) })
}

/// Force and moment the liquid exerts on the tank through the wall interactions, world axes
/// (per unit width in 2D).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Loads {
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

/// The complete solver state: restoring it and repeating the same steps repeats the outputs
/// bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State<const D: usize> {
    pub time: f64,
    pub steps: u64,
    pub particles: Particles<D>,
    /// a^n of each fluid particle.
    pub acceleration: Vec<SVector<f64, D>>,
    /// delta h c0 D_i at the last two evaluations.
    pub diffusion: Vec<f64>,
    pub diffusion_previous: Vec<f64>,
    /// The tank motion of the last evaluation.
    pub kinematics: TankKinematics,
    pub loads: Loads,
    pub limits: Limits,
    /// Size and limiting rule of the last step taken.
    pub last_dt: f64,
    pub last_limit: Limit,
}

/// Per fluid particle results of the force pass.
#[derive(Clone, Copy, Debug)]
struct Rates<const D: usize> {
    acceleration: SVector<f64, D>,
    diffusion: f64,
    wall_acceleration: SVector<f64, D>,
    wall_moment: Vector3<f64>,
}

impl<const D: usize> Default for Rates<D> {
    fn default() -> Self {
        Self { acceleration: SVector::zeros(), diffusion: 0.0, wall_acceleration: SVector::zeros(), wall_moment: Vector3::zeros() }
    }
}

/// What the pair terms read of a neighbour j, packed so that a pair loads one record instead
/// of six bounds-checked arrays.
#[derive(Clone, Copy, Debug)]
struct Neighbour<const D: usize> {
    velocity: SVector<f64, D>,
    /// The renormalised density gradient (zero for walls and without renormalisation).
    density_gradient: SVector<f64, D>,
    mass: f64,
    density: f64,
    /// V = m/rho and P/rho^2, computed once per evaluation instead of per pair.
    volume: f64,
    p_over_rho2: f64,
}

impl<const D: usize> Neighbour<D> {
    fn of(p: &Particles<D>, velocities: &[SVector<f64, D>], j: usize) -> Self {
        let rho = p.density[j];
        Self { velocity: velocities[j], density_gradient: SVector::zeros(), mass: p.mass[j], density: rho, volume: p.volume(j), p_over_rho2: p.pressure[j] / (rho * rho) }
    }
}

impl<const D: usize> Default for Neighbour<D> {
    fn default() -> Self {
        Self { velocity: SVector::zeros(), density_gradient: SVector::zeros(), mass: 0.0, density: 0.0, volume: 0.0, p_over_rho2: 0.0 }
    }
}

/// Buffers reused from step to step, so the step loop allocates nothing.
#[derive(Clone, Debug)]
struct Scratch<const D: usize> {
    grid: CellGrid<D>,
    positions: Vec<SVector<f64, D>>,
    velocities: Vec<SVector<f64, D>>,
    /// u_p of every particle; the walls' stay zero (at rest in the tank frame), so that the
    /// continuity pass reads any neighbour's without asking which kind it is.
    predicted_velocity: Vec<SVector<f64, D>>,
    continuity_rate: Vec<f64>,
    renormalised: Vec<Renormalised<D>>,
    walls: Vec<WallState<D>>,
    neighbours: Vec<Neighbour<D>>,
    /// The CSF gathers; empty when no CSF model is on.
    csf: surface_tension::Buffers<D>,
    rates: Vec<Rates<D>>,
}

pub struct Solver<const D: usize> {
    config: Config<D>,
    state: State<D>,
    trial: State<D>,
    scratch: Scratch<D>,
    pool: WorkerPool,
}

impl<const D: usize> Solver<D> {
    /// Builds the particles of a validated scene and evaluates the initial accelerations.
    pub fn new(scene: &Scene, kinematics: TankKinematics) -> Result<Self, SolverError> {
        let config = Config::<D>::new(scene);
        let particles = geometry::build::<D>(scene, &config.eos);
        let pool = WorkerPool::new(scene.numerics.threads).map_err(|e| SolverError::Threads(e.to_string()))?;
        let n = particles.len();
        let nf = particles.n_fluid;
        let grid = cell_grid(&config, &particles.position);
        let scratch = Scratch {
            grid,
            positions: particles.position.clone(),
            velocities: particles.velocity.clone(),
            predicted_velocity: vec![SVector::zeros(); n],
            continuity_rate: vec![0.0; nf],
            renormalised: vec![Renormalised::default(); nf],
            walls: Vec::with_capacity(n - nf),
            neighbours: vec![Neighbour::default(); n],
            csf: if config.csf.is_some() { surface_tension::Buffers::new(nf) } else { surface_tension::Buffers::default() },
            rates: vec![Rates::default(); nf],
        };
        let state = State {
            time: 0.0,
            steps: 0,
            particles,
            acceleration: vec![SVector::zeros(); nf],
            diffusion: vec![0.0; nf],
            diffusion_previous: vec![0.0; nf],
            kinematics,
            loads: Loads::default(),
            limits: Limits { cfl: f64::INFINITY, force: f64::INFINITY, viscous: f64::INFINITY, capillary: f64::INFINITY },
            last_dt: 0.0,
            last_limit: Limit::Cfl,
        };
        let mut solver = Self { config, trial: state.clone(), state, scratch, pool };
        solver.check_kinematics(&kinematics)?;
        let Self { config, state, scratch, pool, .. } = &mut solver;
        pool.install(|| {
            scratch.velocities.clone_from(&state.particles.velocity);
            evaluate(config, state, scratch, &kinematics, 0.0);
        });
        state.diffusion_previous.clone_from(&state.diffusion);
        state.limits = pool.install(|| limits(config, state));
        solver.trial = solver.state.clone();
        Ok(solver)
    }

    pub fn config(&self) -> &Config<D> {
        &self.config
    }

    pub fn state(&self) -> &State<D> {
        &self.state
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
                    if fluid_only { grid.for_each_fluid_neighbour(&p.position, &p.position[i], visit) } else { grid.for_each_neighbour(&p.position, &p.position[i], visit) }
                    n
                })
                .sum()
        };
        self.pool.install(|| (count(p.fluid(), false), count(p.fluid(), true), count(p.walls(), true)))
    }

    /// Heap the solver holds: both copies of the state, the scratch buffers and the cells.
    pub fn memory_bytes(&self) -> usize {
        fn bytes<T>(v: &Vec<T>) -> usize {
            v.capacity() * std::mem::size_of::<T>()
        }
        let state = |s: &State<D>| {
            let p = &s.particles;
            bytes(&p.position) + bytes(&p.velocity) + bytes(&p.density) + bytes(&p.pressure) + bytes(&p.mass) + bytes(&s.acceleration) + bytes(&s.diffusion) + bytes(&s.diffusion_previous)
        };
        let s = &self.scratch;
        state(&self.state)
            + state(&self.trial)
            + s.grid.memory_bytes()
            + bytes(&s.positions)
            + bytes(&s.velocities)
            + bytes(&s.predicted_velocity)
            + bytes(&s.continuity_rate)
            + bytes(&s.renormalised)
            + bytes(&s.walls)
            + bytes(&s.neighbours)
            + s.csf.memory_bytes()
            + bytes(&s.rates)
    }

    /// The step the stability limits allow now.
    pub fn stable_dt(&self) -> (f64, Limit) {
        match self.config.fixed_dt {
            Some(dt) => (dt, Limit::Fixed),
            None => self.state.limits.smallest(),
        }
    }

    /// Sub-cycles to exactly `t_end`, with the tank motion given as a function of time. On an
    /// unstable step the state before that step is kept and the error says why.
    pub fn advance_to(&mut self, t_end: f64, kinematics: &dyn Fn(f64) -> TankKinematics) -> Result<(), SolverError> {
        while self.state.time < t_end {
            let (stable, limit) = self.stable_dt();
            let (dt, lands) = timestep::landing_step(self.state.time, t_end, stable);
            let t_new = if lands { t_end } else { self.state.time + dt };
            let motion = kinematics(t_new);
            self.check_kinematics(&motion)?;
            self.step(dt, t_new, &motion)?;
            self.state.last_limit = if dt < stable { Limit::Landing } else { limit };
        }
        Ok(())
    }

    fn check_kinematics(&self, k: &TankKinematics) -> Result<(), SolverError> {
        if k.acceleration.iter().all(|a| a.is_finite()) {
            Ok(())
        } else {
            Err(SolverError::InvalidInput { time: self.state.time, reason: format!("tank acceleration {:?} is not finite", k.acceleration.as_slice()) })
        }
    }

    /// One Newmark step of size dt ending at t_new, computed on a copy of the state that
    /// replaces it only when the step is sound.
    fn step(&mut self, dt: f64, t_new: f64, kinematics: &TankKinematics) -> Result<(), SolverError> {
        let Self { config, state, trial, scratch, pool } = self;
        trial.clone_from(state);
        pool.install(|| {
            drift(config, trial, scratch, dt);
            check_drift(config, trial)?;
            scratch.velocities.clone_from(&trial.particles.velocity);
            let nm = config.newmark;
            scratch.velocities[..trial.particles.n_fluid]
                .par_iter_mut()
                .zip(scratch.predicted_velocity.par_iter().zip(trial.acceleration.par_iter()))
                .for_each(|(u, (u_p, a))| *u = nm.evaluation_velocity(u_p, a, dt));
            evaluate(config, trial, scratch, kinematics, t_new);
            correct(config, trial, scratch, dt);
            check_finite(trial)
        })
        .map_err(|reason| SolverError::Unstable { time: state.time, reason })?;
        trial.time = t_new;
        trial.steps += 1;
        trial.last_dt = dt;
        // In the instance's pool: outside it rayon would start its global pool, whose threads
        // outlive the solver.
        trial.limits = pool.install(|| limits(config, trial));
        check_limits(config, &trial.limits).map_err(|reason| SolverError::Unstable { time: state.time, reason })?;
        std::mem::swap(state, trial);
        Ok(())
    }
}

/// Cells over the particles' bounding box, one support wider on each side.
fn cell_grid<const D: usize>(config: &Config<D>, positions: &[SVector<f64, D>]) -> CellGrid<D> {
    let (lower, upper) = bounding_box(positions);
    let margin = SVector::<f64, D>::repeat(config.kernel.support());
    CellGrid::new(lower - margin, upper + margin, config.kernel.support(), config.periodic_x)
}

fn bounding_box<const D: usize>(positions: &[SVector<f64, D>]) -> (SVector<f64, D>, SVector<f64, D>) {
    positions.iter().fold((SVector::repeat(f64::MAX), SVector::repeat(f64::MIN)), |(lo, hi), x| (lo.inf(x), hi.sup(x)))
}

/// Predicts velocities, takes the continuity rate at mid-step, then drifts densities and
/// positions to the end of the step.
fn drift<const D: usize>(config: &Config<D>, state: &mut State<D>, scratch: &mut Scratch<D>, dt: f64) {
    let nm = config.newmark;
    let p = &mut state.particles;
    let nf = p.n_fluid;
    scratch
        .predicted_velocity[..nf]
        .par_iter_mut()
        .zip(p.velocity[..nf].par_iter().zip(state.acceleration.par_iter()))
        .for_each(|(u_p, (u, a))| *u_p = nm.predict_velocity(u, a, dt));
    scratch.positions.clone_from(&p.position);
    scratch.positions[..nf].par_iter_mut().zip(scratch.predicted_velocity[..nf].par_iter()).for_each(|(x, u_p)| *x = nm.midpoint(x, u_p, dt));
    wrap_periodic(config, &mut scratch.positions[..nf]);
    scratch.grid.build(&scratch.positions, nf);

    let (kernel, grid, mid, u_p) = (config.kernel, &scratch.grid, scratch.positions.as_slice(), scratch.predicted_velocity.as_slice());
    let mass = p.mass.as_slice();
    scratch.continuity_rate.par_iter_mut().enumerate().for_each(|(i, rate)| {
        let mut sum = 0.0;
        let (sum_ref, u_i) = (&mut sum, u_p[i]);
        // move: the closure holds copies of what it reads (see fluid_rates).
        grid.for_each_neighbour(mid, &mid[i], move |j, x_ij, r| {
            if j == i {
                return;
            }
            *sum_ref += continuity::velocity_divergence(mass[j], &(u_i - u_p[j]), &kernel.gradient(&x_ij, r));
        });
        *rate = sum;
    });

    let rates = scratch.continuity_rate.par_iter().zip(state.diffusion.par_iter().zip(state.diffusion_previous.par_iter()));
    p.density[..nf].par_iter_mut().zip(rates).for_each(|(rho, (c, (d, d_prev)))| *rho = nm.drift_density(*rho, *c, *d, *d_prev, dt));
    let (positions, velocities) = (&mut p.position[..nf], &p.velocity[..nf]);
    positions
        .par_iter_mut()
        .zip(velocities.par_iter().zip(state.acceleration.par_iter()))
        .for_each(|(x, (u, a))| *x = nm.predict_position(x, u, a, dt));
    wrap_periodic(config, &mut p.position[..nf]);
    std::mem::swap(&mut state.diffusion, &mut state.diffusion_previous);
}

fn wrap_periodic<const D: usize>(config: &Config<D>, positions: &mut [SVector<f64, D>]) {
    if let Some(period) = config.periodic_x {
        positions.par_iter_mut().for_each(|x| x[0] = x[0].rem_euclid(period));
    }
}

/// Corrects velocities and positions with the new accelerations (eqs. 37-38).
fn correct<const D: usize>(config: &Config<D>, state: &mut State<D>, scratch: &Scratch<D>, dt: f64) {
    let nm = config.newmark;
    let nf = state.particles.n_fluid;
    let (positions, velocities) = (&mut state.particles.position[..nf], &mut state.particles.velocity[..nf]);
    velocities.par_iter_mut().zip(scratch.predicted_velocity.par_iter().zip(state.acceleration.par_iter())).for_each(|(u, (u_p, a))| {
        *u = nm.correct_velocity(u_p, a, dt);
    });
    if nm.beta != 0.0 {
        positions.par_iter_mut().zip(state.acceleration.par_iter()).for_each(|(x, a)| *x = nm.correct_position(x, a, dt));
        wrap_periodic(config, positions);
    }
}

/// Refuses a drift that took a particle out of the tank or a density past its bound. A particle
/// counts as out once it is past the middle of the wall layers (h beyond the wall surface):
/// grazing a wall by a fraction of a spacing happens in violent flow and is not yet escape.
fn check_drift<const D: usize>(config: &Config<D>, state: &State<D>) -> Result<(), String> {
    let p = &state.particles;
    let tolerance = config.h;
    let outside = p.position[..p.n_fluid].par_iter().position_first(|x| {
        config.walls && (0..D).any(|a| !(config.periodic_x.is_some() && a == 0) && !(x[a] >= -tolerance && x[a] <= config.tank_extent[a] + tolerance))
    });
    if let Some(i) = outside {
        return Err(format!("fluid particle {i} left the tank at {:?}", to_world(&p.position[i]).as_slice()));
    }
    let rho0 = config.eos.rho0;
    let bound = config.max_density_deviation;
    if let Some(i) = p.density[..p.n_fluid].par_iter().position_first(|rho| !((rho / rho0 - 1.0).abs() <= bound)) {
        return Err(format!("density of fluid particle {i} is {} kg/m^3, beyond the bound |rho/rho0 - 1| <= {bound}", p.density[i]));
    }
    Ok(())
}

/// Refuses a step after which a stability limit asks for less than `min_dt`: its accelerations
/// are beyond what the liquid can follow, and the run would crawl on without end.
fn check_limits<const D: usize>(config: &Config<D>, limits: &Limits) -> Result<(), String> {
    let (dt, limit) = limits.smallest();
    match config.fixed_dt {
        None if dt < config.min_dt => Err(format!("after it the {limit} limit asks for a step of {dt:e} s, below numerics.min_dt_fraction of the CFL step at rest ({:e} s)", config.min_dt)),
        _ => Ok(()),
    }
}

fn check_finite<const D: usize>(state: &State<D>) -> Result<(), String> {
    let p = &state.particles;
    let bad = (0..p.n_fluid).into_par_iter().position_first(|i| {
        !(p.velocity[i].iter().all(|v| v.is_finite()) && p.position[i].iter().all(|v| v.is_finite()) && state.acceleration[i].iter().all(|v| v.is_finite()))
    });
    match bad {
        Some(i) => Err(format!("fluid particle {i} has a non-finite position, velocity or acceleration")),
        None => Ok(()),
    }
}

/// Limits for the next step from the state's velocities and accelerations.
fn limits<const D: usize>(config: &Config<D>, state: &State<D>) -> Limits {
    let p = &state.particles;
    let max_speed = p.velocity[..p.n_fluid].par_iter().map(|u| u.norm()).reduce(|| 0.0, f64::max);
    let max_acceleration = state.acceleration.par_iter().map(|a| a.norm()).reduce(|| 0.0, f64::max);
    let nu = config.laminar_viscosity.then_some(config.nu);
    Limits::new(&config.factors, config.h, config.eos.c0, max_speed, max_acceleration, nu, config.capillarity)
}

/// The force evaluation at the state's positions and densities, with `scratch.velocities` as
/// the velocities of velocity-dependent terms: walls, renormalisation, then accelerations,
/// density diffusion and the loads on the tank.
fn evaluate<const D: usize>(config: &Config<D>, state: &mut State<D>, scratch: &mut Scratch<D>, kinematics: &TankKinematics, t: f64) {
    let frame = config.frame(kinematics, t);
    let p = &mut state.particles;
    let nf = p.n_fluid;
    let eos = config.eos;
    p.pressure[..nf].par_iter_mut().zip(p.density[..nf].par_iter()).for_each(|(pr, rho)| *pr = eos.pressure(*rho));
    scratch.grid.build(&p.position, nf);
    extrapolate_walls(config, &frame, p, scratch);
    let p: &Particles<D> = p;
    let velocities = &scratch.velocities;
    scratch.neighbours.par_iter_mut().enumerate().for_each(|(j, n)| *n = Neighbour::of(p, velocities, j));
    if config.density_diffusion == DensityDiffusion::Renormalised {
        renormalise(config, p, scratch);
    }
    if let Some(csf) = &config.csf {
        surface_tension_pass(config, csf, p, scratch);
    }
    let mut rates = std::mem::take(&mut scratch.rates);
    let scratch_view: &Scratch<D> = scratch;
    rates.par_iter_mut().enumerate().for_each(|(i, out)| *out = fluid_rates(config, &frame, p, scratch_view, i));
    scratch.rates = rates;

    let mut loads = Loads::default();
    for (i, r) in scratch.rates.iter().enumerate() {
        state.acceleration[i] = r.acceleration;
        state.diffusion[i] = r.diffusion;
        loads.force -= to_world(&(r.wall_acceleration * state.particles.mass[i]));
        loads.moment += r.wall_moment;
    }
    state.loads = loads;
    state.kinematics = *kinematics;
}

/// Wall pressure, density and no-slip velocity from the liquid around each wall particle.
fn extrapolate_walls<const D: usize>(config: &Config<D>, frame: &TankFrame<D>, p: &mut Particles<D>, scratch: &mut Scratch<D>) {
    let nf = p.n_fluid;
    let (kernel, grid, velocities) = (&config.kernel, &scratch.grid, &scratch.velocities);
    // the pairwise force's cohesion the walls do not match (pairwise_force.rs, walls)
    let pressure_offset = config.pairwise.map_or(0.0, |pairwise| pairwise.wall_pressure_offset::<D>(config.dx));
    let pr: &Particles<D> = p;
    (nf..pr.len())
        .into_par_iter()
        .map(|w| {
            let mut sums = WallSums::default();
            let x_w = &pr.position[w];
            grid.for_each_fluid_neighbour(&pr.position, x_w, |f, x_wf, r| {
                sums.add(kernel.value(r), pr.pressure[f], pr.density[f], &x_wf, &velocities[f]);
            });
            sums.finish(&frame.body_acceleration(x_w, &SVector::zeros()), &config.eos, config.wall_slip, pressure_offset)
        })
        .collect_into_vec(&mut scratch.walls);
    for (k, wall) in scratch.walls.iter().enumerate() {
        p.pressure[nf + k] = wall.pressure;
        p.density[nf + k] = wall.density;
        scratch.velocities[nf + k] = wall.velocity;
    }
}

/// L_i and the renormalised density gradient of each liquid particle, over liquid neighbours.
fn renormalise<const D: usize>(config: &Config<D>, p: &Particles<D>, scratch: &mut Scratch<D>) {
    let (kernel, grid, neighbours) = (config.kernel, &scratch.grid, scratch.neighbours.as_slice());
    scratch.renormalised.par_iter_mut().enumerate().for_each(|(i, out)| {
        let rho_i = neighbours[i].density;
        let mut sums = renormalisation::Sums::default();
        let sums_ref = &mut sums;
        // move: the closure holds copies of what it reads (see fluid_rates).
        grid.for_each_fluid_neighbour(&p.position, &p.position[i], move |j, x_ij, r| {
            if j != i {
                let n = &neighbours[j];
                sums_ref.add(&x_ij, kernel.gradient_factor(r), n.volume, rho_i, n.density);
            }
        });
        *out = renormalisation::finish(&sums);
    });
    scratch.neighbours.par_iter_mut().zip(scratch.renormalised.par_iter()).for_each(|(n, r)| n.density_gradient = r.density_gradient);
}

/// The three CSF gathers into `scratch.csf.acceleration`.
fn surface_tension_pass<const D: usize>(config: &Config<D>, csf: &Csf, p: &Particles<D>, scratch: &mut Scratch<D>) {
    let buffers = &mut scratch.csf;
    let nb = Neighbourhood { grid: &scratch.grid, kernel: &config.kernel, positions: &p.position, mass: &p.mass, density: &p.density, n_fluid: p.n_fluid };
    buffers.normals.par_iter_mut().enumerate().for_each(|(i, out)| *out = surface_tension::normals(csf, &nb, i));
    let normals = &buffers.normals;
    buffers.smoothed.par_iter_mut().enumerate().for_each(|(i, out)| *out = surface_tension::smoothed(csf, &nb, normals, i));
    let smoothed = &buffers.smoothed;
    buffers.acceleration.par_iter_mut().enumerate().for_each(|(i, out)| *out = surface_tension::acceleration(csf, &nb, normals, smoothed, i));
}

/// Eq. 16 and the delta-SPH rate of liquid particle i, and what its wall neighbours take.
fn fluid_rates<const D: usize>(config: &Config<D>, frame: &TankFrame<D>, p: &Particles<D>, scratch: &Scratch<D>, i: usize) -> Rates<D> {
    let nf = p.n_fluid;
    let (kernel, neighbours) = (config.kernel, scratch.neighbours.as_slice());
    let (h, c0, nu, alpha) = (config.h, config.eos.c0, config.nu, config.alpha);
    let eta2 = viscosity::REGULARISER * h * h;
    let (pressure, artificial, laminar, diffusion) = (config.pressure, config.artificial_viscosity, config.laminar_viscosity, config.density_diffusion);
    let laminar_walls = laminar && config.wall_slip != WallSlip::FreeSlip;
    let pairwise = config.pairwise;
    let (x_i, me) = (p.position[i], neighbours[i]);
    let (u_i, rho_i, m_i, reference) = (me.velocity, me.density, me.mass, config.reference_point);
    let inv_rho_i = 1.0 / rho_i;
    let mut rates = Rates::default();
    let sums = &mut rates;
    // A move closure holds its own copies of these constants, which the compiler keeps in
    // registers; through captured references it would reload them at every pair.
    scratch.grid.for_each_neighbour(&p.position, &x_i, move |j, x_ij, r| {
        if j == i {
            return;
        }
        let rates = &mut *sums;
        let n = &neighbours[j];
        let is_wall = j >= nf;
        let f = kernel.gradient_factor(r);
        let u_ij = u_i - n.velocity;
        // One division serves both viscous terms: 1/((r^2 + eta^2) rho_ij) and, times rho_ij,
        // 1/(r^2 + eta^2).
        let rho_ij = 0.5 * (rho_i + n.density);
        let inv_r2_rho = 1.0 / ((r * r + eta2) * rho_ij);
        let mut grad_coefficient = 0.0;
        if pressure {
            grad_coefficient += momentum::pressure_coefficient(n.mass, me.p_over_rho2, n.p_over_rho2);
        }
        if artificial {
            // Walls are at rest in the tank frame. Choosing the scalar u . x rather than the
            // vector u: without AVX a vector select costs 7 instructions.
            let approach = if is_wall { u_i.dot(&x_ij) } else { u_ij.dot(&x_ij) };
            grad_coefficient -= n.mass * viscosity::artificial_viscosity(alpha, c0, h, approach, inv_r2_rho);
        }
        let mut acc = x_ij * (f * grad_coefficient);
        if laminar && (laminar_walls || !is_wall) {
            acc += u_ij * viscosity::laminar_viscosity_coefficient(nu, n.volume, n.mass * inv_rho_i, f, r, inv_r2_rho * rho_ij);
        }
        if let Some(pairwise) = &pairwise {
            acc += pairwise.acceleration(is_wall, &x_ij, r, m_i);
        }
        if is_wall {
            rates.wall_acceleration += acc;
            let arm = to_world(&(x_i - x_ij)) - reference;
            rates.wall_moment += arm.cross(&to_world(&(-acc * m_i)));
        } else if diffusion != DensityDiffusion::Off {
            let psi = continuity::psi(diffusion, rho_i, n.density, &me.density_gradient, &n.density_gradient, &x_ij);
            rates.diffusion += continuity::diffusion_pair(psi, f, n.volume);
        }
        rates.acceleration += acc;
    });
    rates.acceleration += frame.body_acceleration(&x_i, &u_i);
    if config.csf.is_some() {
        rates.acceleration += scratch.csf.acceleration[i];
    }
    rates.diffusion = continuity::diffusion_rate(config.delta, h, c0, rates.diffusion);
    rates
}
