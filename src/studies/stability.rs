//! Stability at the extremes (issue 6): a run ends either bounded (finite, its mass exact, every
//! particle in the tank, its energy never above the start plus the work the tank's motion did
//! on it) or refused with the reason and the limit named, before any unsound state is output.

use crate::scene::{Axis, Motion, Scene, SurfaceTensionModel, Switch, WallSlip};
use crate::solver::budget::liquid_energy;
use crate::solver::{Solver, SolverError};
use crate::studies::reference;
use crate::studies::validation::sample;

/// The stability cases' tank, whatever `Scene::default()` is: 7.2 mm long and high, filled to
/// 3.6 mm (its gravity-only first mode 9.97 Hz), 2D, no-slip walls resolved by the laminar term
/// without the Stokes-layer terms (eqs. 76-77, which `stokes_layers` adds), no surface tension,
/// one thread.
pub fn gravity_tank(dx: f64) -> Scene {
    let mut scene = Scene { dimension: 2, ..Scene::default() };
    (scene.tank.length, scene.tank.height, scene.fill.height) = (7.2e-3, 7.2e-3, 3.6e-3);
    scene.physics.wall_slip = WallSlip::NoSlip;
    (scene.physics.side_walls, scene.physics.wall_model) = (Switch::Off, Switch::Off);
    scene.surface_tension.model = SurfaceTensionModel::None;
    scene.numerics.dx = dx;
    scene.numerics.threads = 1;
    scene
}

/// The same scene with the 2D side walls' friction (eq. 76, B = `tank.width`) and the wall
/// model (eq. 77) on, as the default millimetre tank runs them.
pub fn stokes_layers(mut scene: Scene) -> Scene {
    (scene.physics.side_walls, scene.physics.wall_model) = (Switch::On, Switch::On);
    scene
}

/// The first sloshing frequency of the scene's tank, with the surface tension of its running
/// model [Hz].
pub fn first_mode(scene: &Scene) -> f64 {
    reference::sloshing_frequency(
        1,
        scene.tank.length,
        scene.fill.height,
        scene.gravity().norm(),
        scene.resolve().sigma_over_rho,
    ) / (2.0 * std::f64::consts::PI)
}

/// Surge of `amplitude` tank lengths at `ratio` times the first mode, for `periods` periods,
/// sampled 40 times a period, ramped in over one.
pub fn surge(scene: Scene, amplitude: f64, ratio: f64, periods: f64) -> Scene {
    let amplitude = amplitude * scene.tank.length;
    harmonic(scene, ratio, periods, |frequency| Motion::Harmonic {
        amplitude,
        frequency,
        direction: [1.0, 0.0, 0.0],
        ramp_time: 1.0 / frequency,
    })
}

/// Pitch of `degrees` about the centre of the floor (the pivot) at `ratio` times the first
/// mode, for `periods` periods, sampled 40 times a period, ramped in over one.
pub fn pitch(mut scene: Scene, degrees: f64, ratio: f64, periods: f64) -> Scene {
    scene.tank.reference_point = [0.5 * scene.tank.length, 0.0, 0.0];
    harmonic(scene, ratio, periods, |frequency| Motion::HarmonicRotation {
        amplitude: degrees,
        frequency,
        axis: Axis::Y,
        ramp_time: 1.0 / frequency,
    })
}

/// The scene moved by `motion(frequency)` at `ratio` times the first mode for `periods`
/// periods, sampled 40 times a period.
fn harmonic(mut scene: Scene, ratio: f64, periods: f64, motion: impl FnOnce(f64) -> Motion) -> Scene {
    let frequency = ratio * first_mode(&scene);
    scene.motion = motion(frequency);
    scene.output.interval = 1.0 / (40.0 * frequency);
    scene.output.end_time = periods / frequency;
    scene
}

/// The same scene with the tank at rest over the same time: what it makes up there is the floor
/// a moving run's energy bookkeeping is judged above.
pub fn at_rest(scene: &Scene) -> Scene {
    let mut rest = scene.clone();
    rest.motion = Motion::None;
    rest
}

/// What a bounded run measured.
#[derive(Clone, Debug)]
pub struct Bounded {
    /// max_t (E(t) - E(0) - W(t)): energy the run made up (<= 0 when only dissipation acts),
    /// E = kinetic + potential + internal energy in the tank frame, W the work of the inertial
    /// forces on the liquid's motion relative to the tank and of gravity turning in the tank's
    /// axes (`power`) [J, per unit width in 2D].
    pub energy_excess: f64,
    /// The work done in and out, the integral of |power| dt [J].
    pub work_in_and_out: f64,
    pub mass_exact: bool,
    /// Every liquid particle within h of the walls' inner surface.
    pub inside: bool,
    pub max_velocity: f64,
    pub max_density_deviation: f64,
    pub steps: u64,
}

impl Bounded {
    /// How far the energy may rise above its start plus the work done on it: what the tank at
    /// rest makes up over the same time (`floor`), and 1 % of the work in and out (the
    /// trapezoidal rule over 40 samples a period).
    pub fn allowed_excess(&self, floor: f64) -> f64 {
        floor.max(0.0) + 1e-2 * self.work_in_and_out
    }
}

#[derive(Debug)]
pub enum Outcome {
    Bounded(Bounded),
    Refused(SolverError),
}

/// The tank-frame energy, the power put into it and the bookkeeping of one output time.
struct Sample {
    time: f64,
    energy: f64,
    power: f64,
    mass: f64,
    inside: bool,
    max_velocity: f64,
    max_density_deviation: f64,
    steps: u64,
}

/// The energy of the liquid (the budget's, eq. 75) and the power the tank's motion puts into
/// it, the work of its inertial forces and of gravity turning in tank axes
/// (`TankFrame::tank_motion_power`, eq. 82), with the bookkeeping of one output time.
fn measure<const D: usize>(solver: &Solver<D>) -> Sample {
    let (state, config) = (solver.state(), solver.config());
    let p = &state.particles;
    let frame = config.frame(&state.kinematics, state.time);
    let (eos, h) = (config.eos, config.h);
    let mut sample = Sample {
        time: state.time,
        energy: liquid_energy(config, state),
        power: 0.0,
        mass: 0.0,
        inside: true,
        max_velocity: 0.0,
        max_density_deviation: 0.0,
        steps: state.steps,
    };
    for i in p.fluid() {
        let (m, u) = (p.mass[i], &p.velocity[i]);
        sample.power += m * frame.tank_motion_power(&p.position[i], u);
        sample.mass += m;
        sample.inside &= (0..D).all(|a| p.position[i][a] >= -h && p.position[i][a] <= config.tank_extent[a] + h);
        sample.max_velocity = sample.max_velocity.max(u.norm());
        sample.max_density_deviation = sample.max_density_deviation.max((p.density[i] / eos.rho0 - 1.0).abs());
    }
    sample
}

/// Runs the scene to its end time, sampled at its output interval (which must resolve the
/// motion: the work is integrated by the trapezoidal rule over the samples).
pub fn assess<const D: usize>(scene: &Scene) -> Outcome {
    match sample::<D, _>(scene, measure) {
        Ok(samples) => Outcome::Bounded(bookkeep(&samples)),
        Err(error) => Outcome::Refused(error),
    }
}

fn bookkeep(samples: &[Sample]) -> Bounded {
    let first = &samples[0];
    let (mut work, mut work_in_and_out, mut excess) = (0.0, 0.0, f64::MIN);
    for pair in samples.windows(2) {
        let dt = pair[1].time - pair[0].time;
        work += 0.5 * dt * (pair[0].power + pair[1].power);
        work_in_and_out += 0.5 * dt * (pair[0].power.abs() + pair[1].power.abs());
        excess = excess.max(pair[1].energy - first.energy - work);
    }
    Bounded {
        energy_excess: excess,
        work_in_and_out,
        mass_exact: samples.iter().all(|s| s.mass == first.mass),
        inside: samples.iter().all(|s| s.inside),
        max_velocity: samples.iter().map(|s| s.max_velocity).fold(0.0, f64::max),
        max_density_deviation: samples.iter().map(|s| s.max_density_deviation).fold(0.0, f64::max),
        steps: samples.last().map_or(0, |s| s.steps),
    }
}
