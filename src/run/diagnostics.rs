//! What a run reports at each output time: loads on the tank, energies, wave probes and the
//! state of the time stepping.

use crate::scene::Scene;
use crate::solver::Solver;
use crate::solver::budget::Terms;
use crate::solver::frame::to_solver;
use crate::solver::geometry;
use crate::solver::state::{Loads, Rigid};
use crate::sph::eos::Tait;
use crate::sph::kernel::WendlandC2;
use crate::sph::neighbours::CellGrid;
use crate::sph::timestep::{Limit, Limits};
use nalgebra::{SVector, Vector3};

/// The liquid's loads on the tank, tank axes (world axes are R times them, eq. 82).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankLoads {
    /// Total force of the liquid on the tank [N].
    pub force: Vector3<f64>,
    /// Total force minus that of the same liquid frozen rigid at its centre of mass at t = 0,
    /// m_liquid (g - a_c) (eq. 82) [N].
    pub sloshing_force: Vector3<f64>,
    /// Moment of the liquid's force about the pivot `tank.reference_point` [N m].
    pub moment: Vector3<f64>,
    /// Moment minus that of the same liquid frozen rigid as it stood at t = 0 (eq. 82) [N m].
    pub sloshing_moment: Vector3<f64>,
}

/// One output row. Forces and moments act on the tank, tank axes; in 2D every extensive
/// quantity is per unit width times `tank.width`.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostics {
    pub time: f64,
    /// The loads at this instant.
    pub instant: TankLoads,
    /// The loads' mean over the last advance (a communication step, an output interval): the
    /// impulse the liquid gave the tank over it, divided by its length (eq. 81); at t = 0 the
    /// instant's.
    pub mean: TankLoads,
    pub fluid_mass: f64,
    /// Kinetic energy of the liquid relative to the tank [J].
    pub kinetic_energy: f64,
    /// Gravitational potential energy, -sum m g . x, tank frame [J].
    pub potential_energy: f64,
    /// Internal (compression) energy of the weakly compressible liquid, sum m e(rho) [J].
    pub internal_energy: f64,
    /// The work each term did on the liquid since t = 0 (solver::budget) [J].
    pub work: Terms,
    /// The change of kinetic + potential + internal energy (the potential under the gravity the
    /// body force applies) minus the sum of the works: the time integration's share [J].
    pub budget_residual: f64,
    /// Free-surface elevation above the still level at each probe [m].
    pub probes: Vec<f64>,
    pub max_velocity: f64,
    /// max |rho/rho0 - 1| over the liquid.
    pub max_density_deviation: f64,
    pub fluid_particles: usize,
    pub dt: f64,
    pub dt_limit: Limit,
    pub limits: Limits,
    pub steps: u64,
}

/// What the diagnostics need of the scene beyond the solver.
#[derive(Clone, Debug)]
pub struct Observer {
    /// tank.width in 2D, 1 in 3D.
    pub extent_factor: f64,
    pub probes: Vec<[f64; 2]>,
    /// The still surface the probes measure from, the layer compressed by its weight (eq. 47).
    pub still_level: f64,
    pub tank_height: f64,
}

impl Observer {
    pub fn new(scene: &Scene) -> Self {
        let l = scene.tank.length;
        let centre_y = 0.5 * scene.tank.width;
        let probes = scene.output.probes.clone().unwrap_or_else(|| vec![[0.05 * l, centre_y], [0.95 * l, centre_y]]);
        Self {
            extent_factor: if scene.dimension == 2 { scene.tank.width } else { 1.0 },
            probes,
            still_level: geometry::still_level(scene, &Tait::new(scene.fluid.density, scene.resolve().sound_speed)),
            tank_height: scene.tank.height,
        }
    }

    pub fn observe<const D: usize>(&self, solver: &Solver<D>) -> Diagnostics {
        let state = solver.state();
        let config = solver.config();
        let p = &state.particles;
        let fluid = p.fluid();
        let s = self.extent_factor;
        let mass: f64 = fluid.clone().map(|i| p.mass[i]).sum();
        let kinetic: f64 = fluid.clone().map(|i| 0.5 * p.mass[i] * p.velocity[i].norm_squared()).sum();
        let g: SVector<f64, D> = to_solver(&state.kinematics.to_tank_axes(&config.gravity.full));
        let potential: f64 = fluid.clone().map(|i| -p.mass[i] * g.dot(&p.position[i])).sum();
        let rho0 = config.eos.rho0;
        let max_dev = fluid.clone().map(|i| (p.density[i] / rho0 - 1.0).abs()).fold(0.0, f64::max);
        let max_velocity = fluid.clone().map(|i| p.velocity[i].norm()).fold(0.0, f64::max);
        let instant = (state.loads, config.rigid(&state.kinematics, state.time, &state.frozen));
        let mean = state.impulse.mean(state.time, instant);
        let tank_loads = |(loads, rigid): (Loads, Rigid)| TankLoads {
            force: loads.force * s,
            sloshing_force: (loads.force - rigid.acceleration * mass) * s,
            moment: loads.moment * s,
            sloshing_moment: (loads.moment - rigid.moment) * s,
        };
        Diagnostics {
            time: state.time,
            instant: tank_loads(instant),
            mean: tank_loads(mean),
            fluid_mass: mass * s,
            kinetic_energy: kinetic * s,
            potential_energy: potential * s,
            internal_energy: fluid.clone().map(|i| p.mass[i] * config.eos.internal_energy(p.density[i])).sum::<f64>()
                * s,
            work: state.budget.work.scaled(s),
            budget_residual: state.budget.residual(solver.energy()) * s,
            probes: self.elevations(solver),
            max_velocity,
            max_density_deviation: max_dev,
            fluid_particles: p.n_fluid,
            dt: state.last_dt,
            dt_limit: state.last_limit,
            limits: state.limits,
            steps: state.steps,
        }
    }

    /// The free surface at each probe: the highest point of the vertical line where the
    /// liquid's kernel colour sum_j V_j W_ij reaches 1/2, minus the still level.
    fn elevations<const D: usize>(&self, solver: &Solver<D>) -> Vec<f64> {
        let p = &solver.state().particles;
        let kernel: &WendlandC2<D> = &solver.config().kernel;
        let fluid_positions = &p.position[..p.n_fluid];
        let lower = SVector::<f64, D>::repeat(-kernel.support());
        let mut upper = solver.config().tank_extent;
        upper.add_scalar_mut(kernel.support());
        let mut grid = CellGrid::new(lower, upper, kernel.support(), solver.config().periodic_x);
        grid.build(fluid_positions, fluid_positions.len());
        let dz = 0.25 * solver.config().dx;
        let samples = (self.tank_height / dz).ceil() as usize;
        self.probes
            .iter()
            .map(|probe| {
                let colour = |k: usize| {
                    let point = to_solver::<D>(&Vector3::new(probe[0], probe[1], k as f64 * dz));
                    let mut c = 0.0;
                    grid.for_each_neighbour(fluid_positions, &point, |j, _, r| c += p.volume(j) * kernel.value(r));
                    c
                };
                let surface = match (0..=samples).rev().find(|&k| colour(k) >= 0.5) {
                    None => 0.0,
                    Some(k) if k == samples => self.tank_height,
                    Some(k) => {
                        let (below, above) = (colour(k), colour(k + 1));
                        (k as f64 + (below - 0.5) / (below - above)) * dz
                    }
                };
                surface - self.still_level
            })
            .collect()
    }
}
