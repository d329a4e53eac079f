//! The passes of one force evaluation and one step, in the order the step runs them. Each pass
//! gathers per particle over its neighbours, except the continuity pass, the renormalisation and
//! the force pass's liquid pairs, which visit each pair of liquid particles once in a fixed order
//! of tasks and give its terms to both; so results do not depend on the thread count.
//!
//! | pass | computes | terms (docs/formulation.md) |
//! | --- | --- | --- |
//! | `drift` | predicted velocities u_p, the continuity rate at mid-step (the walls' part from the wall particles or the images), densities and positions at the end of the step | eqs. 18, 61-62, 90 |
//! | `evaluate`: pressures | p of each liquid particle | eq. 15 |
//! | `extrapolate_walls` | wall pressure, density and no-slip velocity | eqs. 48-49 (Adami et al. 2012) |
//! | `renormalise` | L_i and the renormalised density gradients; with eq. 78 or eq. 92 the velocity gradients' divergence-free part; with the CSF the liquid part of its normals' sums | eqs. 20-21, 25, 78, 92 |
//! | `surface_tension_pass` | the CSF normals (the walls and images on top of that liquid part), their smoothing near the surface, the CSF acceleration | eqs. 25-36, 40 |
//! | `fluid_pair_rates` | pressure, artificial and laminar viscosity, pairwise force and density diffusion of each liquid pair, once for both | eqs. 16-17, 19, 39, 50, 78-79, 92 |
//! | `fluid_rates` | the same terms from the wall neighbours or the liquid's images across the walls, body force, surface tension, the 2D side walls' friction and the wall model, the loads on the tank | eqs. 16-17, 39, 44, 50, 66, 76-79, 90 |
//! | `correct` | velocities (and positions for beta > 0) | eqs. 37-38, 61 |
//! | `limits` | the stability limits of the next step | eq. 60 |

use crate::scene::{DensityDiffusion, LaminarOperator, WallSlip};
use crate::solver::budget::Terms;
use crate::solver::config::Config;
use crate::solver::frame::{TankFrame, TankKinematics, to_world};
use crate::solver::geometry;
use crate::solver::instructions::Instructions;
use crate::solver::particles::Particles;
use crate::solver::state::{Loads, State};
use crate::sph::boundary::WallSums;
use crate::sph::continuity;
use crate::sph::eos::Tait;
use crate::sph::kernel::WendlandC2;
use crate::sph::mirror::{self, Mirrors};
use crate::sph::momentum;
use crate::sph::neighbours::CellGrid;
use crate::sph::pairwise_force::Pairwise;
use crate::sph::renormalisation;
use crate::sph::stokes_layer::StokesLayer;
use crate::sph::surface_tension::{self, Csf, Neighbourhood};
use crate::sph::timestep::Limits;
use crate::sph::viscosity;
use nalgebra::{SMatrix, SVector, Vector3};
use rayon::prelude::*;

/// Per fluid particle results of the force pass (`fluid_rates`): its liquid pairs' sums with
/// the rest added, and what the rest gives the tank and the budget.
#[derive(Clone, Copy, Debug)]
struct Rates<const D: usize> {
    acceleration: SVector<f64, D>,
    diffusion: f64,
    wall_acceleration: SVector<f64, D>,
    wall_moment: Vector3<f64>,
    /// u_i . a_i of each momentum term but the liquid pairs' [W/kg], for the energy budget
    /// (the liquid pairs' are summed per task, `fluid_pair_rates`; compression and diffusion
    /// stay 0: the drift integrates them).
    power: Terms,
}

impl<const D: usize> Default for Rates<D> {
    fn default() -> Self {
        Self {
            acceleration: SVector::zeros(),
            diffusion: 0.0,
            wall_acceleration: SVector::zeros(),
            wall_moment: Vector3::zeros(),
            power: Terms::default(),
        }
    }
}

/// Liquid particles per partial sum of the loads, the powers and the drift's energies. Fixed, so
/// that they are summed in the same order, and give the same bits, for any thread count; the
/// particles' own values are never held all at once.
const TOTALS_CHUNK: usize = 32;

/// The loads on the tank and the power of each term, summed over a run of liquid particles in
/// their order.
#[derive(Clone, Copy, Debug, Default)]
struct Totals {
    loads: Loads,
    power: Terms,
}

impl Totals {
    fn add<const D: usize>(&mut self, m: f64, r: &Rates<D>) {
        self.loads.force -= to_world(&(r.wall_acceleration * m));
        self.loads.moment += r.wall_moment;
        self.power.add_scaled(m, &r.power);
    }

    /// Both runs' sums, this one's first.
    fn merged(mut self, next: &Totals) -> Self {
        self.loads.force += next.loads.force;
        self.loads.moment += next.loads.moment;
        self.power.add_scaled(1.0, &next.power);
        self
    }
}

/// What the pair terms read of a neighbour j, packed so that a pair loads one record instead
/// of six bounds-checked arrays.
#[derive(Clone, Copy, Debug)]
struct Neighbour<const D: usize> {
    velocity: SVector<f64, D>,
    /// The density gradient the diffusion corrects for: the renormalised one, the hydrostatic
    /// one (eq. 89), or zero (walls, and the plain diffusion).
    density_gradient: SVector<f64, D>,
    mass: f64,
    density: f64,
    /// 1/rho and P/rho^2, computed once per evaluation instead of per pair.
    inv_density: f64,
    p_over_rho2: f64,
}

impl<const D: usize> Neighbour<D> {
    /// Neighbour j, with the hydrostatic density gradient under `hydrostatic`, the body
    /// acceleration, when it is given and j is liquid (eq. 89; the diffusion has no wall
    /// pairs); otherwise zero until the renormalisation (if any) fills it in.
    fn of(
        p: &Particles<D>,
        velocities: &[SVector<f64, D>],
        eos: &Tait,
        hydrostatic: Option<&SVector<f64, D>>,
        j: usize,
    ) -> Self {
        let rho = p.density[j];
        Self {
            velocity: velocities[j],
            density_gradient: hydrostatic
                .filter(|_| j < p.n_fluid)
                .map_or(SVector::zeros(), |g| continuity::hydrostatic_gradient(eos, rho, g)),
            mass: p.mass[j],
            density: rho,
            inv_density: 1.0 / rho,
            p_over_rho2: p.pressure[j] / (rho * rho),
        }
    }
    /// V = m/rho.
    #[inline(always)]
    fn volume(&self) -> f64 {
        self.mass * self.inv_density
    }
}

impl<const D: usize> Default for Neighbour<D> {
    fn default() -> Self {
        Self {
            velocity: SVector::zeros(),
            density_gradient: SVector::zeros(),
            mass: 0.0,
            density: 0.0,
            inv_density: 0.0,
            p_over_rho2: 0.0,
        }
    }
}

/// Buffers reused from step to step, so the step loop allocates nothing.
#[derive(Clone, Debug)]
pub(super) struct Scratch<const D: usize> {
    pub(super) grid: CellGrid<D>,
    pub(super) positions: Vec<SVector<f64, D>>,
    pub(super) velocities: Vec<SVector<f64, D>>,
    /// u_p of every liquid particle.
    pub(super) predicted_velocity: Vec<SVector<f64, D>>,
    pub(super) continuity_rate: Vec<f64>,
    /// The continuity rates in the mid-step grid's slot order, as the pair pass sums them.
    continuity_by_slot: Vec<f64>,
    /// m dE_internal over the drift, [by continuity, by diffusion], of each run of
    /// `TOTALS_CHUNK` liquid particles.
    pub(super) drift_energy: Vec<[f64; 2]>,
    /// The renormalisation's sums in the grid's slot order, without the CSF; empty otherwise.
    renormalisation_sums: Vec<renormalisation::Sums<D>>,
    /// The same with the liquid part of the CSF's colour gradient, with the CSF; empty
    /// otherwise. Eq. 91 sums the mid-step's in whichever of the two the run holds, which the
    /// evaluation then overwrites.
    renormalisation_csf_sums: Vec<WithColour<D>>,
    /// The divergence-free velocity gradient of each liquid particle, for eq. 78 or eq. 92
    /// (empty when neither runs), and the wall particles' normals out of the tank (eq. 78; empty
    /// when it is off).
    divergence_free_gradients: Vec<SMatrix<f64, D, D>>,
    wall_normals: Vec<SVector<f64, D>>,
    neighbours: Vec<Neighbour<D>>,
    /// The CSF gathers; empty when no CSF model is on.
    pub(super) csf: surface_tension::Buffers<D>,
    /// The force pass's sums of each liquid particle in the grid's slot order
    /// (`fluid_pair_rates`, then `fluid_rates`).
    pair_rates: Vec<PairRates<D>>,
    /// The loads and powers of each run of `TOTALS_CHUNK` slots of liquid particles.
    partials: Vec<Totals>,
}

impl<const D: usize> Scratch<D> {
    /// Buffers sized for `particles`, with the cells over their bounding box.
    pub(super) fn new(config: &Config<D>, particles: &Particles<D>) -> Self {
        let n = particles.len();
        let nf = particles.n_fluid;
        Self {
            grid: cell_grid(config, &particles.position),
            positions: particles.position.clone(),
            velocities: vec![SVector::zeros(); n],
            predicted_velocity: vec![SVector::zeros(); nf],
            continuity_rate: vec![0.0; nf],
            continuity_by_slot: vec![0.0; nf],
            drift_energy: Vec::with_capacity(nf.div_ceil(TOTALS_CHUNK)),
            renormalisation_sums: if (config.renormalises() || config.renormalised_continuity) && config.csf.is_none() {
                vec![renormalisation::Sums::default(); nf]
            } else {
                Vec::new()
            },
            renormalisation_csf_sums: if config.csf.is_some() { vec![WithColour::default(); nf] } else { Vec::new() },
            divergence_free_gradients: if config.velocity_gradients() {
                vec![SMatrix::zeros(); nf]
            } else {
                Vec::new()
            },
            wall_normals: if config.reconstructed_viscosity {
                particles.walls().map(|w| geometry::wall_normal(&particles.position[w], &config.tank_extent)).collect()
            } else {
                Vec::new()
            },
            neighbours: vec![Neighbour::default(); n],
            csf: if config.csf.is_some() {
                surface_tension::Buffers::new(nf)
            } else {
                surface_tension::Buffers::default()
            },
            pair_rates: vec![PairRates::default(); nf],
            partials: Vec::with_capacity(nf.div_ceil(TOTALS_CHUNK)),
        }
    }

    /// Heap the buffers and the cells hold.
    pub(super) fn memory_bytes(&self) -> usize {
        self.grid.memory_bytes()
            + bytes(&self.positions)
            + bytes(&self.velocities)
            + bytes(&self.predicted_velocity)
            + bytes(&self.continuity_rate)
            + bytes(&self.continuity_by_slot)
            + bytes(&self.drift_energy)
            + bytes(&self.renormalisation_sums)
            + bytes(&self.renormalisation_csf_sums)
            + bytes(&self.divergence_free_gradients)
            + bytes(&self.wall_normals)
            + bytes(&self.neighbours)
            + self.csf.memory_bytes()
            + bytes(&self.pair_rates)
            + bytes(&self.partials)
    }
}

/// Heap a vector holds.
pub(super) fn bytes<T>(v: &Vec<T>) -> usize {
    v.capacity() * std::mem::size_of::<T>()
}

/// Cells over the particles' bounding box, one support wider on each side.
pub(super) fn cell_grid<const D: usize>(config: &Config<D>, positions: &[SVector<f64, D>]) -> CellGrid<D> {
    let (lower, upper) = bounding_box(positions);
    let margin = SVector::<f64, D>::repeat(config.kernel.support());
    CellGrid::new(lower - margin, upper + margin, config.kernel.support(), config.periodic_x)
}

fn bounding_box<const D: usize>(positions: &[SVector<f64, D>]) -> (SVector<f64, D>, SVector<f64, D>) {
    positions.iter().fold((SVector::repeat(f64::MAX), SVector::repeat(f64::MIN)), |(lo, hi), x| (lo.inf(x), hi.sup(x)))
}

/// Predicts velocities, takes the continuity rate at mid-step, then drifts densities and
/// positions to the end of the step.
pub(super) fn drift<const D: usize>(config: &Config<D>, state: &mut State<D>, scratch: &mut Scratch<D>, dt: f64) {
    let nm = config.newmark;
    let p = &mut state.particles;
    let nf = p.n_fluid;
    scratch
        .predicted_velocity
        .par_iter_mut()
        .zip(p.velocity.par_iter().zip(state.acceleration.par_iter()))
        .for_each(|(u_p, (u, a))| *u_p = nm.predict_velocity(u, a, dt));
    scratch.positions.clone_from(&p.position);
    scratch.positions[..nf]
        .par_iter_mut()
        .zip(scratch.predicted_velocity.par_iter())
        .for_each(|(x, u_p)| *x = nm.midpoint(x, u_p, dt));
    wrap_periodic(config, &mut scratch.positions[..nf]);
    scratch.grid.build(&scratch.positions, nf);

    continuity_at_midstep(config, p, scratch);

    let eos = config.eos;
    let rates =
        scratch.continuity_rate.par_iter().zip(state.diffusion.par_iter().zip(state.diffusion_previous.par_iter()));
    let energy_rates = rates.clone().zip(p.density[..nf].par_iter().zip(p.mass[..nf].par_iter()));
    energy_rates
        .map(|((c, (d, d_prev)), (rho, m))| drift_energy(&eos, *rho, *m, dt * c, dt * (1.5 * d - 0.5 * d_prev)))
        .fold_chunks(TOTALS_CHUNK, || [0.0; 2], |sum, e| [sum[0] + e[0], sum[1] + e[1]])
        .collect_into_vec(&mut scratch.drift_energy);
    let (compression, diffusion) = scratch.drift_energy.iter().fold((0.0, 0.0), |(c, d), e| (c + e[0], d + e[1]));
    state.budget.add_drift(compression, diffusion);
    p.density[..nf]
        .par_iter_mut()
        .zip(rates)
        .for_each(|(rho, (c, (d, d_prev)))| *rho = nm.drift_density(*rho, *c, *d, *d_prev, dt));
    let (positions, velocities) = (&mut p.position[..nf], &p.velocity);
    positions
        .par_iter_mut()
        .zip(velocities.par_iter().zip(state.acceleration.par_iter()))
        .for_each(|(x, (u, a))| *x = nm.predict_position(x, u, a, dt));
    wrap_periodic(config, &mut p.position[..nf]);
    fold_into_tank(config, state, &mut scratch.predicted_velocity);
    std::mem::swap(&mut state.diffusion, &mut state.diffusion_previous);
}

/// Eq. 90: with the walls as the liquid's images, a liquid particle past a wall takes its
/// image's place, its position, velocities and acceleration reflected (`Mirrors::folded_in`).
/// A particle's push from its own image vanishes as it reaches the wall, so at low pressure
/// one can cross it.
fn fold_into_tank<const D: usize>(config: &Config<D>, state: &mut State<D>, predicted: &mut [SVector<f64, D>]) {
    if !config.wall_images {
        return;
    }
    let (mirrors, p) = (config.mirrors(), &mut state.particles);
    let nf = p.n_fluid;
    let vectors = p.velocity[..nf].par_iter_mut().zip(state.acceleration.par_iter_mut()).zip(predicted.par_iter_mut());
    p.position[..nf].par_iter_mut().zip(vectors).for_each(|(x, ((u, a), u_p))| {
        if let Some(image) = mirrors.folded_in(x) {
            *x = image.point;
            (*u, *a, *u_p) = (image.reflect(u), image.reflect(a), image.reflect(u_p));
        }
    });
}

/// Eq. 18's velocity divergence of each liquid particle at the mid-step positions, with the
/// predicted velocities: each liquid pair once, given to both (its term is symmetric), then
/// each particle's walls, at rest in the tank frame, or the liquid's images across them
/// (eq. 90). Eq. 91 when the scene renormalises it.
fn continuity_at_midstep<const D: usize>(config: &Config<D>, p: &Particles<D>, scratch: &mut Scratch<D>) {
    if config.renormalised_continuity {
        if config.csf.is_some() {
            let mut by_slot = std::mem::take(&mut scratch.renormalisation_csf_sums);
            renormalised_continuity(config, p, scratch, &mut by_slot);
            scratch.renormalisation_csf_sums = by_slot;
        } else {
            let mut by_slot = std::mem::take(&mut scratch.renormalisation_sums);
            renormalised_continuity(config, p, scratch, &mut by_slot);
            scratch.renormalisation_sums = by_slot;
        }
        return;
    }
    let (kernel, grid, u_p, instructions) =
        (config.kernel, &scratch.grid, scratch.predicted_velocity.as_slice(), &config.instructions);
    let mass = p.mass.as_slice();
    let by_slot = &mut scratch.continuity_by_slot;
    by_slot.fill(0.0);
    grid.for_each_fluid_pair(
        instructions,
        by_slot,
        #[inline(always)]
        |i, j, x_ij, r, rate_i, rate_j, _: &mut ()| {
            // m_j u_ij . grad_i W_ij, and for j the same dot product: u_ji and grad_j W_ji are
            // both negated.
            let divergence = (u_p[i] - u_p[j]).dot(&kernel.gradient(x_ij, r));
            *rate_i += mass[j] * divergence;
            *rate_j += mass[i] * divergence;
        },
        |_, _| (),
    );
    by_slot.par_iter_mut().enumerate().for_each(|(slot, rate)| {
        let u_i = u_p[grid.fluid_particle(slot)];
        instructions.run(
            #[inline(always)]
            || {
                for_each_wall_side(config, grid, p, u_p, slot, |k, x_ik, r, u_k| {
                    *rate += continuity::velocity_divergence(mass[k], &(u_i - u_k), &kernel.gradient(&x_ik, r))
                })
            },
        )
    });
    let continuity_rate = &mut scratch.continuity_rate;
    grid.fluid_slots_to_particles(by_slot, |i, rate| continuity_rate[i] = *rate);
}

/// Calls `visit(k, x_ik, r, u_k)` for what stands beyond the walls of the liquid particle in
/// `slot` at the mid-step: the liquid's images across them (eq. 90; k the particle imaged, its
/// offset and velocity reflected, i's own images too), or the wall particles, at rest in the
/// tank frame.
#[inline(always)]
fn for_each_wall_side<const D: usize>(
    config: &Config<D>,
    grid: &CellGrid<D>,
    p: &Particles<D>,
    u_p: &[SVector<f64, D>],
    slot: usize,
    mut visit: impl FnMut(usize, SVector<f64, D>, f64, SVector<f64, D>),
) {
    let positions = p.position.as_slice();
    if config.wall_images {
        config.mirrors().for_each_image(&positions[grid.fluid_particle(slot)], |image| {
            grid.for_each_fluid_neighbour(positions, &image.point, |j, x, r| {
                visit(j, image.reflect(&x), r, image.reflect(&u_p[j]))
            })
        })
    } else {
        grid.for_each_wall_neighbour(
            grid.fluid_position(slot),
            #[inline(always)]
            |w, x_iw, r| visit(w, x_iw, r, SVector::zeros()),
        )
    }
}

/// Eq. 91 at the mid-step positions, with the predicted velocities: B_i and the velocity
/// gradient's sum of each liquid particle, each liquid pair once (both sums change sign with
/// x_ij and u_ji together, so each side takes them with the other's volume), then its walls, at
/// rest in the tank frame, or the liquid's images across them (eq. 90); summed in `by_slot`, the
/// renormalisation's buffer, which the evaluation refills.
fn renormalised_continuity<const D: usize, T: LiquidSums<D>>(
    config: &Config<D>,
    p: &Particles<D>,
    scratch: &mut Scratch<D>,
    by_slot: &mut [T],
) {
    let (kernel, grid, u_p, instructions) =
        (config.kernel, &scratch.grid, scratch.predicted_velocity.as_slice(), &config.instructions);
    let (mass, density) = (p.mass.as_slice(), p.density.as_slice());
    let add =
        |sums: &mut renormalisation::Sums<D>, x_ij: &SVector<f64, D>, r: f64, v_j: f64, u_ji: &SVector<f64, D>| {
            let f = kernel.gradient_factor(r);
            sums.add_shape(x_ij, f, v_j);
            sums.add_velocity(x_ij, f, v_j, u_ji);
        };
    by_slot.fill(T::default());
    grid.for_each_fluid_pair(
        instructions,
        by_slot,
        #[inline(always)]
        |i, j, x_ij, r, a_i: &mut T, a_j: &mut T, _: &mut ()| {
            let (v_i, v_j, u_ji) = (mass[i] / density[i], mass[j] / density[j], u_p[j] - u_p[i]);
            add(a_i.renormalisation_mut(), x_ij, r, v_j, &u_ji);
            add(a_j.renormalisation_mut(), &-x_ij, r, v_i, &-u_ji);
        },
        |_, _| (),
    );
    let rates = by_slot.par_iter_mut().zip(scratch.continuity_by_slot.par_iter_mut());
    rates.enumerate().for_each(|(slot, (sums, rate))| {
        let i = grid.fluid_particle(slot);
        let (u_i, sums) = (u_p[i], sums.renormalisation_mut());
        instructions.run(
            #[inline(always)]
            || {
                for_each_wall_side(config, grid, p, u_p, slot, |k, x_ik, r, u_k| {
                    add(sums, &x_ik, r, mass[k] / density[k], &(u_k - u_i))
                })
            },
        );
        *rate = continuity::renormalised_rate(density[i], sums);
    });
    let continuity_rate = &mut scratch.continuity_rate;
    grid.fluid_slots_to_particles(&scratch.continuity_by_slot, |i, rate| continuity_rate[i] = *rate);
}

/// The internal energy m e(rho) that a density change by continuity and by diffusion puts in,
/// each at the slope de/drho = P / rho^2 of the step's mid-density (second order in the change).
fn drift_energy(eos: &Tait, rho: f64, m: f64, by_continuity: f64, by_diffusion: f64) -> [f64; 2] {
    let rho_mid = rho + 0.5 * (by_continuity + by_diffusion);
    let slope = m * eos.pressure(rho_mid) / (rho_mid * rho_mid);
    [slope * by_continuity, slope * by_diffusion]
}

fn wrap_periodic<const D: usize>(config: &Config<D>, positions: &mut [SVector<f64, D>]) {
    if let Some(period) = config.periodic_x {
        positions.par_iter_mut().for_each(|x| x[0] = x[0].rem_euclid(period));
    }
}

/// Corrects velocities and positions with the new accelerations (eqs. 37-38).
pub(super) fn correct<const D: usize>(config: &Config<D>, state: &mut State<D>, scratch: &mut Scratch<D>, dt: f64) {
    let nm = config.newmark;
    let nf = state.particles.n_fluid;
    let (positions, velocities) = (&mut state.particles.position[..nf], &mut state.particles.velocity);
    velocities.par_iter_mut().zip(scratch.predicted_velocity.par_iter().zip(state.acceleration.par_iter())).for_each(
        |(u, (u_p, a))| {
            *u = nm.correct_velocity(u_p, a, dt);
        },
    );
    if nm.beta != 0.0 {
        positions
            .par_iter_mut()
            .zip(state.acceleration.par_iter())
            .for_each(|(x, a)| *x = nm.correct_position(x, a, dt));
        wrap_periodic(config, positions);
        fold_into_tank(config, state, &mut scratch.predicted_velocity);
    }
}

/// Limits for the next step from the state's velocities and accelerations.
pub(super) fn limits<const D: usize>(config: &Config<D>, state: &State<D>) -> Limits {
    let p = &state.particles;
    let max_speed = p.velocity.par_iter().map(|u| u.norm()).reduce(|| 0.0, f64::max);
    let max_acceleration = state.acceleration.par_iter().map(|a| a.norm()).reduce(|| 0.0, f64::max);
    let nu = config.laminar_viscosity.then_some(config.laminar_operator.stiffest_viscosity(config.nu, D));
    Limits::new(&config.factors, config.h, config.eos.c0, max_speed, max_acceleration, nu, config.capillarity)
}

/// The force evaluation at the state's positions and densities, with `scratch.velocities` as
/// the velocities of velocity-dependent terms: walls, renormalisation, then accelerations,
/// density diffusion and the loads on the tank.
pub(super) fn evaluate<const D: usize>(
    config: &Config<D>,
    state: &mut State<D>,
    scratch: &mut Scratch<D>,
    kinematics: &TankKinematics,
    t: f64,
) -> Terms {
    let frame = config.frame(kinematics, t);
    let p = &mut state.particles;
    let nf = p.n_fluid;
    let eos = config.eos;
    p.pressure[..nf].par_iter_mut().zip(p.density[..nf].par_iter()).for_each(|(pr, rho)| *pr = eos.pressure(*rho));
    scratch.grid.build(&p.position, nf);
    extrapolate_walls(config, &frame, p, scratch);
    let p: &Particles<D> = p;
    let velocities = &scratch.velocities;
    let hydrostatic =
        (config.density_diffusion == DensityDiffusion::Hydrostatic).then(|| frame.uniform_body_acceleration());
    let neighbours = scratch.neighbours.par_iter_mut().enumerate();
    neighbours.for_each(|(j, n)| *n = Neighbour::of(p, velocities, &eos, hydrostatic.as_ref(), j));
    if config.renormalises() {
        renormalise(config, scratch);
    }
    if let Some(csf) = &config.csf {
        surface_tension_pass(config, csf, p, scratch);
    }
    let terms = PairTerms::of(config);
    let mut by_slot = std::mem::take(&mut scratch.pair_rates);
    let pair_power = fluid_pair_rates(&terms, &config.instructions, &p.position, scratch, &mut by_slot);
    let mut partials = std::mem::take(&mut scratch.partials);
    let scratch_view: &Scratch<D> = scratch;
    let instructions = config.instructions;
    by_slot
        .par_iter_mut()
        .enumerate()
        .fold_chunks(TOTALS_CHUNK, Totals::default, |mut totals, (slot, rates)| {
            let r = instructions.run(
                #[inline(always)]
                || fluid_rates(config, &terms, &frame, p, scratch_view, slot, rates),
            );
            (rates.acceleration, rates.diffusion) = (r.acceleration, r.diffusion);
            totals.add(p.mass[scratch_view.grid.fluid_particle(slot)], &r);
            totals
        })
        .collect_into_vec(&mut partials);
    let Totals { loads, mut power } = partials.iter().fold(Totals::default(), Totals::merged);
    power.add_scaled(1.0, &pair_power);
    scratch.grid.fluid_slots_to_particles(&by_slot, |i, rates| {
        (state.acceleration[i], state.diffusion[i]) = (rates.acceleration, rates.diffusion)
    });
    scratch.pair_rates = by_slot;
    scratch.partials = partials;
    state.loads = loads;
    state.kinematics = *kinematics;
    power
}

/// Wall pressure, density and no-slip velocity from the liquid around each wall particle.
fn extrapolate_walls<const D: usize>(
    config: &Config<D>,
    frame: &TankFrame<D>,
    p: &mut Particles<D>,
    scratch: &mut Scratch<D>,
) {
    let nf = p.n_fluid;
    let (kernel, grid, instructions) = (&config.kernel, &scratch.grid, config.instructions);
    // the pairwise force's cohesion the walls do not match (pairwise_force.rs, walls)
    let pressure_offset = config.pairwise.map_or(0.0, |pairwise| pairwise.wall_pressure_offset::<D>(config.dx));
    // The walls' values are written in place beside the liquid's that they are made of.
    let positions = &p.position;
    let (liquid_pressure, wall_pressure) = p.pressure.split_at_mut(nf);
    let (liquid_density, wall_density) = p.density.split_at_mut(nf);
    let (liquid_velocity, wall_velocity) = scratch.velocities.split_at_mut(nf);
    let (liquid_pressure, liquid_density, liquid_velocity) = (&*liquid_pressure, &*liquid_density, &*liquid_velocity);
    let walls = wall_pressure.par_iter_mut().zip(wall_density.par_iter_mut()).zip(wall_velocity.par_iter_mut());
    walls.enumerate().for_each(|(k, ((pressure, density), velocity))| {
        let x_w = &positions[nf + k];
        let sums = instructions.run(
            #[inline(always)]
            || {
                let mut sums = WallSums::default();
                grid.for_each_fluid_neighbour(
                    positions,
                    x_w,
                    #[inline(always)]
                    |f, x_wf, r| {
                        sums.add(kernel.value(r), liquid_pressure[f], liquid_density[f], &x_wf, &liquid_velocity[f]);
                    },
                );
                sums
            },
        );
        let wall = sums.finish(
            &frame.body_acceleration(x_w, &SVector::zeros()),
            &config.eos,
            config.wall_slip,
            pressure_offset,
        );
        (*pressure, *density, *velocity) = (wall.pressure, wall.density, wall.velocity);
    });
}

/// L_i and the renormalised density gradient of each liquid particle, over liquid neighbours,
/// and with eq. 78 the divergence-free part of its velocity gradient, each liquid pair once
/// (`CellGrid::for_each_fluid_pair`); with the CSF also the liquid part of its first gather
/// (eq. 25), which `surface_tension_pass` completes. B's term x_ij x_ij^T F is the same from
/// both sides, and the density and velocity differences and the colour gradient's term change
/// sign with x_ij, so each side takes them with the other's volume: the terms of its own gather,
/// summed in the walk's order. The sums, kept in slot order, are finished in place and handed
/// to the particles.
fn renormalise<const D: usize>(config: &Config<D>, scratch: &mut Scratch<D>) {
    if config.csf.is_some() {
        let mut by_slot = std::mem::take(&mut scratch.renormalisation_csf_sums);
        renormalise_into(config, scratch, &mut by_slot);
        scratch.renormalisation_csf_sums = by_slot;
    } else {
        let mut by_slot = std::mem::take(&mut scratch.renormalisation_sums);
        renormalise_into(config, scratch, &mut by_slot);
        scratch.renormalisation_sums = by_slot;
    }
}

/// `renormalise` into `by_slot`, one accumulator per liquid slot.
fn renormalise_into<const D: usize, T: LiquidSums<D>>(config: &Config<D>, scratch: &mut Scratch<D>, by_slot: &mut [T]) {
    let (kernel, velocity, neighbours) = (config.kernel, config.velocity_gradients(), scratch.neighbours.as_slice());
    by_slot.fill(T::default());
    scratch.grid.for_each_fluid_pair(
        &config.instructions,
        by_slot,
        #[inline(always)]
        |i, j, x_ij, r, a_i: &mut T, a_j: &mut T, _: &mut ()| {
            let (me, n, f) = (&neighbours[i], &neighbours[j], kernel.gradient_factor(r));
            let (v_i, v_j) = (me.volume(), n.volume());
            let (sums_i, sums_j) = (a_i.renormalisation_mut(), a_j.renormalisation_mut());
            sums_i.add(x_ij, f, v_j, me.density, n.density);
            sums_j.add(&-x_ij, f, v_i, n.density, me.density);
            if velocity {
                sums_i.add_velocity(x_ij, f, v_j, &(n.velocity - me.velocity));
                sums_j.add_velocity(&-x_ij, f, v_i, &(me.velocity - n.velocity));
            }
            a_i.add_colour(x_ij, f, v_j);
            a_j.add_colour(&-x_ij, f, v_i);
        },
        |_, _| (),
    );
    let diffusion = config.density_diffusion == DensityDiffusion::Renormalised;
    if !(diffusion || velocity) {
        // the CSF's sums alone: its normals finish them
        return;
    }
    // in place: the density gradient renormalised, the velocity gradient's divergence-free part
    by_slot.par_iter_mut().for_each(|a| {
        let sums = a.renormalisation_mut();
        let l = renormalisation::matrix(sums);
        sums.density_gradient = l * sums.density_gradient;
        if velocity {
            sums.velocity_gradient = viscosity::divergence_free_part(&renormalisation::velocity_gradient(sums, &l));
        }
    });
    // to the particles, each reading its own slot
    let (grid, by_slot) = (&scratch.grid, &*by_slot);
    let sums_of = |i: usize| by_slot[grid.fluid_slot(i)].renormalisation();
    if diffusion {
        let records = scratch.neighbours[..by_slot.len()].par_iter_mut().enumerate();
        records.for_each(|(i, n)| n.density_gradient = sums_of(i).density_gradient);
    }
    if velocity {
        let gradients = scratch.divergence_free_gradients.par_iter_mut().enumerate();
        gradients.for_each(|(i, g)| *g = sums_of(i).velocity_gradient);
    }
}

/// What the renormalisation's pair walk sums for each liquid particle: the renormalisation's
/// sums and, with the CSF, the liquid part of eq. 25's colour gradient.
trait LiquidSums<const D: usize>: Clone + Default + Send + Sync {
    fn renormalisation(&self) -> &renormalisation::Sums<D>;
    fn renormalisation_mut(&mut self) -> &mut renormalisation::Sums<D>;
    /// Adds a liquid neighbour's term of the colour gradient, where it is summed.
    #[inline(always)]
    fn add_colour(&mut self, _x_ij: &SVector<f64, D>, _gradient_factor: f64, _v_j: f64) {}
}

impl<const D: usize> LiquidSums<D> for renormalisation::Sums<D> {
    #[inline(always)]
    fn renormalisation(&self) -> &renormalisation::Sums<D> {
        self
    }
    #[inline(always)]
    fn renormalisation_mut(&mut self) -> &mut renormalisation::Sums<D> {
        self
    }
}

/// The renormalisation's sums with the liquid part of the CSF's colour gradient.
#[derive(Clone, Copy, Debug)]
struct WithColour<const D: usize> {
    sums: renormalisation::Sums<D>,
    colour: SVector<f64, D>,
}

impl<const D: usize> Default for WithColour<D> {
    fn default() -> Self {
        Self { sums: renormalisation::Sums::default(), colour: SVector::zeros() }
    }
}

impl<const D: usize> LiquidSums<D> for WithColour<D> {
    #[inline(always)]
    fn renormalisation(&self) -> &renormalisation::Sums<D> {
        &self.sums
    }
    #[inline(always)]
    fn renormalisation_mut(&mut self) -> &mut renormalisation::Sums<D> {
        &mut self.sums
    }
    #[inline(always)]
    fn add_colour(&mut self, x_ij: &SVector<f64, D>, gradient_factor: f64, v_j: f64) {
        self.colour += surface_tension::liquid_colour(x_ij, gradient_factor, v_j);
    }
}

/// The three CSF gathers into `scratch.csf.acceleration`; the first is the renormalisation's
/// when that runs.
fn surface_tension_pass<const D: usize>(config: &Config<D>, csf: &Csf, p: &Particles<D>, scratch: &mut Scratch<D>) {
    let buffers = &mut scratch.csf;
    let (nb, instructions) = (csf_neighbourhood(config, p, &scratch.grid), config.instructions);
    // the liquid part from the renormalisation's pair walk
    let (grid, liquid) = (&scratch.grid, &scratch.renormalisation_csf_sums);
    buffers.normals.par_iter_mut().enumerate().for_each(|(i, out)| {
        let a = &liquid[grid.fluid_slot(i)];
        *out = instructions.run(
            #[inline(always)]
            || surface_tension::normals_from_liquid(csf, &nb, i, &a.sums.b, &a.colour),
        )
    });
    let normals = &buffers.normals;
    surface_tension::mark_surface_cells(csf, &scratch.grid, normals, &mut buffers.surface_cells);
    let surface_cells = &buffers.surface_cells;
    buffers.smoothed.par_iter_mut().enumerate().for_each(|(i, out)| {
        *out = instructions.run(
            #[inline(always)]
            || surface_tension::smoothed(csf, &nb, normals, surface_cells, i),
        )
    });
    let smoothed = &buffers.smoothed;
    buffers.acceleration.par_iter_mut().enumerate().for_each(|(i, out)| {
        *out = instructions.run(
            #[inline(always)]
            || surface_tension::csf_acceleration(csf, &nb, normals, smoothed, i),
        )
    });
}

/// What the CSF gathers read of the particles.
fn csf_neighbourhood<'a, const D: usize>(
    config: &'a Config<D>,
    p: &'a Particles<D>,
    grid: &'a CellGrid<D>,
) -> Neighbourhood<'a, D> {
    Neighbourhood {
        grid,
        kernel: &config.kernel,
        positions: &p.position,
        mass: &p.mass,
        density: &p.density,
        n_fluid: p.n_fluid,
        mirrors: (config.walls && config.csf.is_some_and(|csf| csf.mirror_walls)).then(|| config.mirrors()),
    }
}

/// Eqs. 76-77 on a liquid particle, after every other term so that the law's added mass takes
/// their acceleration: the 2D side walls' friction and the modelled walls' shear, with their
/// drag on the tank in the load and each one's power by its share of each component's rate.
fn stokes_layers<const D: usize>(
    config: &Config<D>,
    law: &StokesLayer,
    x_i: &SVector<f64, D>,
    u_i: &SVector<f64, D>,
    m_i: f64,
    rates: &mut Rates<D>,
) {
    let side = SVector::<f64, D>::repeat(config.side_wall_rate);
    let walls = law.in_box(x_i, &config.tank_extent, &config.modelled_walls, config.dx);
    let rate = side + walls;
    let a_w = law.acceleration(&rate, u_i, &rates.acceleration);
    rates.acceleration += a_w;
    supplied_by_tank(rates, &config.reference_point, x_i, &a_w, m_i);
    for b in (0..D).filter(|&b| rate[b] > 0.0) {
        let power = u_i[b] * a_w[b] / rate[b];
        rates.power.side_walls += power * side[b];
        rates.power.wall_model += power * walls[b];
    }
}

/// An acceleration at x that the tank gives the liquid: the loads take it back, at x.
fn supplied_by_tank<const D: usize>(
    rates: &mut Rates<D>,
    reference: &Vector3<f64>,
    x: &SVector<f64, D>,
    a: &SVector<f64, D>,
    m: f64,
) {
    rates.wall_acceleration += a;
    rates.wall_moment += (to_world(x) - reference).cross(&to_world(&(-a * m)));
}

/// The constants of the force pass's pair terms (eqs. 16-17, 19, 39, 50, 78-79). A move
/// closure holds its own copy, which the compiler keeps in registers; through captured
/// references it would reload them at every pair.
#[derive(Clone, Copy)]
struct PairTerms<const D: usize> {
    kernel: WendlandC2<D>,
    h: f64,
    c0: f64,
    nu: f64,
    alpha: f64,
    eta2: f64,
    pressure: bool,
    artificial: bool,
    laminar: bool,
    laminar_walls: bool,
    reconstructed: bool,
    monaghan_cleary: bool,
    /// Eq. 92 on the liquid pairs away from no-slip walls.
    stress: bool,
    /// The no-slip walls, which eq. 92's pairs keep their distance from; None without walls or
    /// at free-slip ones, free of shear as eq. 92 takes a surface without neighbours.
    mirrors: Option<Mirrors<D>>,
    pairwise: Option<Pairwise>,
    diffusion: DensityDiffusion,
}

/// What the two sides of a pair share: the same seen from i as from j.
struct Shared {
    f: f64,
    /// 1/((r^2 + eta^2) rho_ij).
    inv_r2_rho: f64,
    /// u_ij . x_ij.
    approach: f64,
    /// P_i/rho_i^2 + P_j/rho_j^2.
    pressures: f64,
    /// Eq. 17's Pi_ij without the neighbour's mass.
    viscous: f64,
    /// Eq. 50's coefficient without the neighbour's mass, nu (1/rho_i + 1/rho_j) F r^2/(r^2 + eta^2),
    /// when it runs.
    morris: f64,
}

/// One side's acceleration and the powers u . a of its terms [W/kg].
struct Side<const D: usize> {
    acceleration: SVector<f64, D>,
    pressure: f64,
    artificial_viscosity: f64,
    laminar_viscosity: f64,
}

impl<const D: usize> PairTerms<D> {
    fn of(config: &Config<D>) -> Self {
        let h = config.h;
        Self {
            kernel: config.kernel,
            h,
            c0: config.eos.c0,
            nu: config.nu,
            alpha: config.alpha,
            eta2: viscosity::REGULARISER * h * h,
            pressure: config.pressure,
            artificial: config.artificial_viscosity,
            laminar: config.laminar_viscosity,
            laminar_walls: config.laminar_viscosity && config.wall_slip != WallSlip::FreeSlip,
            reconstructed: config.reconstructed_viscosity,
            monaghan_cleary: config.laminar_operator == LaminarOperator::MonaghanCleary,
            stress: config.stress_viscosity(),
            mirrors: (config.walls && config.wall_slip != WallSlip::FreeSlip).then(|| config.mirrors()),
            pairwise: config.pairwise,
            diffusion: config.density_diffusion,
        }
    }

    /// Whether the liquid pair at x_i, x_j takes eq. 92: neither is within a kernel support of
    /// a no-slip wall, where eq. 50 takes the shear (docs/validation.md 6g).
    #[inline(always)]
    fn stress_pair(&self, x_i: &SVector<f64, D>, x_j: &SVector<f64, D>) -> bool {
        self.stress && !self.mirrors.is_some_and(|m| m.within_reach(x_i) || m.within_reach(x_j))
    }

    /// The shared part of pair i, j at x_ij = x_i - x_j, |x_ij| = r, with `approach_seen` the
    /// approach eq. 17 damps (u_ij . x_ij, or eq. 78's, or a wall's normal one).
    #[inline(always)]
    fn shared(&self, r: f64, me: &Neighbour<D>, n: &Neighbour<D>, approach: f64, approach_seen: f64) -> Shared {
        let f = self.kernel.gradient_factor(r);
        // One division serves both viscous terms: 1/((r^2 + eta^2) rho_ij) and, times rho_ij,
        // 1/(r^2 + eta^2).
        let rho_ij = 0.5 * (me.density + n.density);
        let r2_eta2 = r * r + self.eta2;
        let inv_r2_rho = 1.0 / (r2_eta2 * rho_ij);
        let viscous = if self.artificial {
            viscosity::artificial_viscosity(self.alpha, self.c0, self.h, approach_seen, inv_r2_rho)
        } else {
            0.0
        };
        let morris = if self.laminar && !self.monaghan_cleary {
            viscosity::laminar_viscosity_coefficient(self.nu, me.inv_density + n.inv_density, f, r, inv_r2_rho * rho_ij)
        } else {
            0.0
        };
        Shared { f, inv_r2_rho, approach, pressures: me.p_over_rho2 + n.p_over_rho2, viscous, morris }
    }

    /// Particle i's side of the pair: its acceleration from neighbour j of mass m_j, with
    /// x_ij, u_ij and u_i seen from i; the laminar term only where `laminar_pair`. (The
    /// pairwise force is apart: `fluid_pair_rates`, `pairwise_from_wall`.)
    #[inline(always)]
    fn side(
        &self,
        s: &Shared,
        x_ij: &SVector<f64, D>,
        u_i: &SVector<f64, D>,
        u_ij: &SVector<f64, D>,
        m_j: f64,
        laminar_pair: bool,
    ) -> Side<D> {
        let pressure_part = if self.pressure { momentum::pressure_coefficient(m_j, s.pressures) } else { 0.0 };
        let viscous_part = m_j * s.viscous;
        let mut acceleration = x_ij * (s.f * (pressure_part - viscous_part));
        let u_dot_x = u_i.dot(x_ij);
        let mut side = Side {
            acceleration: SVector::zeros(),
            pressure: s.f * pressure_part * u_dot_x,
            artificial_viscosity: -(s.f * viscous_part * u_dot_x),
            laminar_viscosity: 0.0,
        };
        if laminar_pair {
            let term = if self.monaghan_cleary {
                x_ij * (s.f * viscosity::monaghan_cleary_coefficient::<D>(self.nu, m_j, s.approach, s.inv_r2_rho))
            } else {
                u_ij * (m_j * s.morris)
            };
            acceleration += term;
            side.laminar_viscosity = u_i.dot(&term);
        }
        side.acceleration = acceleration;
        side
    }

    /// Eq. 39 on liquid particle i of mass m_i from wall particle w at x_iw, as an
    /// acceleration, and its power u_i . a; zero when the pairwise force is off.
    #[inline(always)]
    fn pairwise_from_wall(
        &self,
        x_iw: &SVector<f64, D>,
        r: f64,
        u_i: &SVector<f64, D>,
        m_i: f64,
    ) -> (SVector<f64, D>, f64) {
        match &self.pairwise {
            Some(pairwise) => {
                let a = pairwise.pair_force(true, x_iw, r) / m_i;
                (a, u_i.dot(&a))
            }
            None => (SVector::zeros(), 0.0),
        }
    }
}

/// The liquid-pair sums of one liquid particle: eq. 16's acceleration and eq. 19's diffusion
/// sum, then the whole of both once `fluid_rates` has added the rest.
#[derive(Clone, Copy, Debug)]
struct PairRates<const D: usize> {
    acceleration: SVector<f64, D>,
    diffusion: f64,
}

impl<const D: usize> Default for PairRates<D> {
    fn default() -> Self {
        Self { acceleration: SVector::zeros(), diffusion: 0.0 }
    }
}

/// Eq. 16's terms and the delta-SPH sum of every pair of liquid particles, each pair once and
/// given to both (its terms are symmetric: the coefficients with the masses swapped, and
/// psi_ji = -psi_ij), into `by_slot` in the grid's slot order. Returns the pairs' powers, each
/// times its particle's mass.
fn fluid_pair_rates<const D: usize>(
    terms: &PairTerms<D>,
    instructions: &Instructions,
    positions: &[SVector<f64, D>],
    scratch: &Scratch<D>,
    by_slot: &mut [PairRates<D>],
) -> Terms {
    // a copy for the move closure (see PairTerms)
    let terms = *terms;
    let (neighbours, gradients) = (scratch.neighbours.as_slice(), scratch.divergence_free_gradients.as_slice());
    by_slot.fill(PairRates::default());
    scratch.grid.for_each_fluid_pair(
        instructions,
        by_slot,
        #[inline(always)]
        move |i, j, x_ij, r, a_i, a_j, power: &mut Terms| {
            let (me, n) = (&neighbours[i], &neighbours[j]);
            let u_ij = me.velocity - n.velocity;
            let approach = u_ij.dot(x_ij);
            let approach_seen = if terms.reconstructed {
                let strain = |gradient: &SMatrix<f64, D, D>| x_ij.dot(&(gradient * x_ij));
                viscosity::reconstructed_approach(approach, strain(&gradients[i]), strain(&gradients[j]))
            } else {
                approach
            };
            let s = terms.shared(r, me, n, approach, approach_seen);
            let (m_i, m_j) = (me.mass, n.mass);
            let stress_pair = terms.stress_pair(&positions[i], &positions[j]);
            // eq. 92's pairs keep eq. 50 on what the gradients do not see
            let u_seen = if stress_pair {
                viscosity::unresolved_velocity(&u_ij, &gradients[i], &gradients[j], x_ij)
            } else {
                u_ij
            };
            let side_i = terms.side(&s, x_ij, &me.velocity, &u_seen, m_j, terms.laminar);
            let side_j = terms.side(&s, &-x_ij, &n.velocity, &-u_seen, m_i, terms.laminar);
            a_i.acceleration += side_i.acceleration;
            a_j.acceleration += side_j.acceleration;
            power.pressure += m_i * side_i.pressure + m_j * side_j.pressure;
            power.artificial_viscosity += m_i * side_i.artificial_viscosity + m_j * side_j.artificial_viscosity;
            power.laminar_viscosity += m_i * side_i.laminar_viscosity + m_j * side_j.laminar_viscosity;
            if stress_pair {
                // eq. 92: m_j (tau_i / rho_i^2 + tau_j / rho_j^2) grad_i W_ij, j the same with
                // m_i and grad_j W_ji = -grad_i W_ij
                let stresses = viscosity::stress_over_rho2(terms.nu, &gradients[i], me.inv_density)
                    + viscosity::stress_over_rho2(terms.nu, &gradients[j], n.inv_density);
                let a = stresses * (x_ij * s.f);
                let (a_to_i, a_to_j) = (a * m_j, a * -m_i);
                (a_i.acceleration, a_j.acceleration) = (a_i.acceleration + a_to_i, a_j.acceleration + a_to_j);
                power.laminar_viscosity += m_i * me.velocity.dot(&a_to_i) + m_j * n.velocity.dot(&a_to_j);
            }
            if let Some(pairwise) = &terms.pairwise {
                // eq. 39 is antisymmetric: j takes -F exactly
                let force = pairwise.pair_force(false, x_ij, r);
                let (a, b) = (force / m_i, -force / m_j);
                (a_i.acceleration, a_j.acceleration) = (a_i.acceleration + a, a_j.acceleration + b);
                power.surface_tension += m_i * me.velocity.dot(&a) + m_j * n.velocity.dot(&b);
            }
            if terms.diffusion != DensityDiffusion::Off {
                let psi = continuity::psi(
                    terms.diffusion,
                    me.density,
                    n.density,
                    &me.density_gradient,
                    &n.density_gradient,
                    x_ij,
                );
                a_i.diffusion += continuity::diffusion_pair(psi, s.f, n.volume());
                a_j.diffusion += continuity::diffusion_pair(-psi, s.f, me.volume());
            }
        },
        |mut a, b| {
            a.add_scaled(1.0, &b);
            a
        },
    )
}

/// The rest of eq. 16 and the delta-SPH rate of the liquid particle in `slot`, on top of its
/// liquid pairs' sums: its wall neighbours or the liquid's images across the walls (eq. 90;
/// and what they take), the body force, the surface tension, eqs. 76-77. Inlined into the
/// instruction set's clone (`Instructions::run`).
#[inline(always)]
fn fluid_rates<const D: usize>(
    config: &Config<D>,
    terms: &PairTerms<D>,
    frame: &TankFrame<D>,
    p: &Particles<D>,
    scratch: &Scratch<D>,
    slot: usize,
    pairs: &PairRates<D>,
) -> Rates<D> {
    let i = scratch.grid.fluid_particle(slot);
    let (x_i, me) = (p.position[i], scratch.neighbours[i]);
    let (u_i, m_i, reference) = (me.velocity, me.mass, config.reference_point);
    let mut rates = Rates { acceleration: pairs.acceleration, diffusion: pairs.diffusion, ..Rates::default() };
    if config.wall_images {
        image_pairs(config, terms, frame, p, scratch, i, &mut rates);
        if terms.laminar_walls {
            // eq. 90 at a no-slip wall: the laminar term alone from the wall particles (eq. 48)
            let laminar = PairTerms { pressure: false, artificial: false, pairwise: None, ..*terms };
            wall_pairs(&laminar, p, scratch, slot, reference, &mut rates);
        }
    } else {
        wall_pairs(terms, p, scratch, slot, reference, &mut rates);
    }
    let (body, tank_motion) = frame.body_acceleration_and_power(&x_i, &u_i);
    rates.acceleration += body;
    rates.power.tank_motion = tank_motion;
    if config.csf.is_some() {
        let a_csf = scratch.csf.acceleration[i];
        rates.acceleration += a_csf;
        rates.power.surface_tension += u_i.dot(&a_csf);
        if config.walls {
            // The CSF does not sum to zero: its net is the walls' hold on the contact lines (and
            // the discrete remainder), which only the tank can give a liquid inside it.
            supplied_by_tank(&mut rates, &reference, &x_i, &a_csf, m_i);
        }
    }
    if let Some(law) = &config.stokes_layer {
        stokes_layers(config, law, &x_i, &u_i, m_i, &mut rates);
    }
    rates.diffusion = continuity::diffusion_rate(config.delta, config.h, config.eos.c0, rates.diffusion);
    rates
}

impl<const D: usize> Rates<D> {
    /// What a wall pair's (or an image's) side gives liquid particle i of mass m_i: its
    /// acceleration `a` and powers to i, the reaction to the tank at `at`.
    #[inline(always)]
    fn add_from_wall(
        &mut self,
        side: &Side<D>,
        a: &SVector<f64, D>,
        at: &SVector<f64, D>,
        reference: &Vector3<f64>,
        m_i: f64,
    ) {
        self.power.pressure += side.pressure;
        self.power.artificial_viscosity += side.artificial_viscosity;
        self.power.laminar_viscosity += side.laminar_viscosity;
        self.acceleration += a;
        self.wall_acceleration += a;
        self.wall_moment += (to_world(at) - reference).cross(&to_world(&(-a * m_i)));
    }
}

/// Eqs. 16-17, 39, 50, 78-79 on the liquid particle in `slot` from its wall neighbours, whose
/// state `extrapolate_walls` made (eqs. 48-49).
#[inline(always)]
fn wall_pairs<const D: usize>(
    terms: &PairTerms<D>,
    p: &Particles<D>,
    scratch: &Scratch<D>,
    slot: usize,
    reference: Vector3<f64>,
    rates: &mut Rates<D>,
) {
    let (nf, terms) = (p.n_fluid, *terms);
    let (neighbours, wall_normals) = (scratch.neighbours.as_slice(), scratch.wall_normals.as_slice());
    let grid = &scratch.grid;
    let i = grid.fluid_particle(slot);
    let (x_i, me) = (p.position[i], neighbours[i]);
    let (u_i, m_i) = (me.velocity, me.mass);
    grid.for_each_wall_neighbour(
        grid.fluid_position(slot),
        #[inline(always)]
        move |w, x_iw, r| {
            let n = &neighbours[w];
            let u_iw = u_i - n.velocity;
            // Walls are at rest in the tank frame. Choosing the scalar u . x rather than the
            // vector u: without AVX a vector select costs 7 instructions.
            let approach_seen = if terms.reconstructed {
                // the wall's tangential velocity is the liquid's: only the normal approach
                let normal = &wall_normals[w - nf];
                u_i.dot(normal) * x_iw.dot(normal)
            } else {
                u_i.dot(&x_iw)
            };
            let s = terms.shared(r, &me, n, u_iw.dot(&x_iw), approach_seen);
            let side = terms.side(&s, &x_iw, &u_i, &u_iw, n.mass, terms.laminar_walls);
            let (pairwise, pairwise_power) = terms.pairwise_from_wall(&x_iw, r, &u_i, m_i);
            rates.power.surface_tension += pairwise_power;
            rates.add_from_wall(&side, &(side.acceleration + pairwise), &(x_i - x_iw), &reference, m_i);
        },
    );
}

/// Eq. 90: eqs. 16-17 and 78 on liquid particle i from the images of the liquid across the
/// walls, which stand for them. Image j' carries j's mass and density, its velocity and
/// velocity gradient reflected, and its pressure continued along the body force. What they give
/// i the walls take, at the image. No laminar term (a no-slip wall's stays the wall particles',
/// `fluid_rates`) and no density diffusion: across the walls, as with wall particles, the
/// liquid exchanges none.
#[inline(always)]
fn image_pairs<const D: usize>(
    config: &Config<D>,
    terms: &PairTerms<D>,
    frame: &TankFrame<D>,
    p: &Particles<D>,
    scratch: &Scratch<D>,
    i: usize,
    rates: &mut Rates<D>,
) {
    let terms = *terms;
    let (neighbours, gradients) = (scratch.neighbours.as_slice(), scratch.divergence_free_gradients.as_slice());
    let (x_i, me) = (p.position[i], neighbours[i]);
    let (u_i, m_i, reference) = (me.velocity, me.mass, config.reference_point);
    config.mirrors().for_each_image(&x_i, |image| {
        // the body acceleration at the wall, as eq. 49 takes it at a wall particle
        let body = frame.body_acceleration(&((x_i + image.point) * 0.5), &SVector::zeros());
        scratch.grid.for_each_fluid_neighbour(&p.position, &image.point, |j, x, r| {
            let x_ij = image.reflect(&x);
            let mut n = neighbours[j];
            n.velocity = image.reflect(&n.velocity);
            let at = x_i - x_ij;
            let pressure = mirror::continued_pressure(p.pressure[j], n.density, &body, &(at - p.position[j]));
            n.p_over_rho2 = pressure * n.inv_density * n.inv_density;
            let u_ij = u_i - n.velocity;
            let approach = u_ij.dot(&x_ij);
            let approach_seen = if terms.reconstructed {
                // the image's velocity gradient is F G_j F: its strain along x_ij' is G_j's along x
                viscosity::reconstructed_approach(
                    approach,
                    x_ij.dot(&(gradients[i] * x_ij)),
                    x.dot(&(gradients[j] * x)),
                )
            } else {
                approach
            };
            let s = terms.shared(r, &me, &n, approach, approach_seen);
            let side = terms.side(&s, &x_ij, &u_i, &u_ij, n.mass, false);
            rates.add_from_wall(&side, &side.acceleration, &at, &reference, m_i);
        })
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;
    use crate::solver::Solver;

    /// The default tank (the CSF and renormalised delta-SPH) after its start, which has
    /// evaluated every buffer, and what the CSF gathers read.
    fn default_tank() -> Solver<2> {
        Solver::<2>::new(&Scene::default(), TankKinematics::default()).unwrap()
    }

    fn neighbourhood(solver: &Solver<2>) -> Neighbourhood<'_, 2> {
        csf_neighbourhood(&solver.config, &solver.state.particles, &solver.scratch.grid)
    }

    /// The second gather skips the particles with no cell in reach that holds a surface
    /// particle: it must give what the gather over every particle gives.
    #[test]
    fn the_second_csf_gather_skips_only_particles_out_of_the_surface_reach() {
        let solver = default_tank();
        let csf = solver.config.csf.as_ref().expect("the default tank runs the CSF");
        let (nb, buffers) = (neighbourhood(&solver), &solver.scratch.csf);
        let every_cell = vec![true; solver.scratch.grid.n_cells()];
        let grid = &solver.scratch.grid;
        let positions = &solver.state.particles.position[..buffers.smoothed.len()];
        let skipped = positions.iter().filter(|x| !grid.any_marked_in_reach(x, &buffers.surface_cells)).count();
        assert!(skipped > positions.len() / 4, "{skipped} particles skipped");
        for (i, kept) in buffers.smoothed.iter().enumerate() {
            let full = surface_tension::smoothed(csf, &nb, &buffers.normals, &every_cell, i);
            assert_eq!(
                (kept.surface, kept.reach, kept.direction, kept.curvature_normal),
                (full.surface, full.reach, full.direction, full.curvature_normal),
                "particle {i}"
            );
        }
    }

    /// Eq. 88: a liquid meeting a wall at 90 deg is symmetric about it, so on the level lattice
    /// as built the raw normal (eq. 25) of the surface particle at the wall points straight up,
    /// as everywhere along the surface. The wall particles above the surface, which eq. 25 takes
    /// as liquid at other angles, tilt it away from the wall.
    #[test]
    fn at_90_degrees_the_walls_mirror_the_liquid_and_leave_the_contact_line_normal_level() {
        let tilt = |contact_angle: f64| {
            let mut scene = Scene::default();
            (scene.numerics.settle, scene.surface_tension.contact_angle) = (crate::scene::Switch::Off, contact_angle);
            let solver = Solver::<2>::new(&scene, TankKinematics::default()).unwrap();
            let p = &solver.state.particles;
            let corner = p
                .fluid()
                .filter(|&i| p.position[i][0] < 0.5 * solver.config.dx + 1e-12)
                .max_by(|&a, &b| p.position[a][1].total_cmp(&p.position[b][1]))
                .unwrap();
            let n = solver.scratch.csf.normals[corner].normal;
            n[0] / n.norm()
        };
        assert!(tilt(90.0).abs() < 1e-12, "{}", tilt(90.0));
        assert!(tilt(89.0) > 0.05, "{}", tilt(89.0));
    }
}
