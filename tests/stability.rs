//! Stability at the extremes (issue 6): a run ends bounded or with a clean refusal that names
//! the limit, and keeps its last good state.

use nalgebra::Vector3;
use slosh::frame::TankKinematics;
use slosh::scene::Scene;
use slosh::solver::{Solver, SolverError};

/// The default tank, coarse.
fn tank() -> Scene {
    let mut scene = Scene::default();
    scene.numerics.dx = 4e-4;
    scene.numerics.threads = 1;
    scene
}

/// A tank acceleration no liquid can follow (a diverging explicit coupling feeds one) makes the
/// stability limits after the step ask for less than numerics.min_dt_fraction of the CFL step:
/// the solver refuses that step, says which limit, and keeps the state before it.
#[test]
fn an_acceleration_that_would_stall_the_run_is_refused_naming_the_limit() {
    let scene = tank();
    let mut solver = Solver::<2>::new(&scene, TankKinematics::default()).unwrap();
    solver.advance_to(1e-3, &|_| TankKinematics::default()).unwrap();
    let before = solver.state().clone();
    let absurd = |_: f64| TankKinematics { acceleration: Vector3::new(1e12, 0.0, 0.0) };
    let error = solver.advance_to(2e-3, &absurd).unwrap_err();
    let SolverError::Unstable { time, reason } = &error else { panic!("expected a refusal, got {error}") };
    assert!(["cfl limit", "force limit"].iter().any(|l| reason.contains(l)) && reason.contains("min_dt_fraction"), "{reason}");
    assert_eq!(*time, before.time, "the first step under the absurd acceleration is refused");
    assert_eq!(solver.state(), &before, "the state before it is kept");
}

use slosh::reference;
use slosh::scene::Motion;
use slosh::stability::{Outcome, assess};

/// The first sloshing frequency of the scene's tank, gravity only [Hz].
fn first_mode(scene: &Scene) -> f64 {
    reference::sloshing_frequency(1, scene.tank.length, scene.fill.height, 9.81, 0.0) / (2.0 * std::f64::consts::PI)
}

/// Surge of `amplitude` tank lengths at `ratio` times the first mode, for `periods` periods,
/// sampled 40 times a period, ramped in over one.
fn surge(mut scene: Scene, amplitude: f64, ratio: f64, periods: f64) -> Scene {
    let frequency = ratio * first_mode(&scene);
    scene.motion = Motion::Harmonic { amplitude: amplitude * scene.tank.length, frequency, direction: [1.0, 0.0, 0.0], ramp_time: 1.0 / frequency };
    scene.output.interval = 1.0 / (40.0 * frequency);
    scene.output.end_time = periods / frequency;
    scene
}

/// The energy the tank at rest makes up over the same time (its walls' pressure extrapolation
/// is not a conservative force): the floor any run's energy bookkeeping is judged above.
fn energy_made_up_at_rest(scene: &Scene) -> f64 {
    let mut rest = scene.clone();
    rest.motion = Motion::None;
    match assess::<2>(&rest) {
        Outcome::Bounded(b) => b.energy_excess.max(0.0),
        Outcome::Refused(error) => panic!("the tank at rest is refused: {error}"),
    }
}

/// Bounded, or refused with a reason that names the limit; prints what it measured. Bounded
/// means: mass exact, every particle in the tank, and energy never above its start plus the
/// work done on it, beyond what the tank at rest makes up and 1 % of the work in and out (the
/// trapezoidal rule over 40 samples a period).
fn bounded_or_refused(name: &str, scene: &Scene) -> Outcome {
    let outcome = assess::<2>(scene);
    match &outcome {
        Outcome::Bounded(b) => {
            let floor = energy_made_up_at_rest(scene);
            eprintln!(
                "{name}: bounded, energy made up {:.3e} J/m (at rest {floor:.3e}), work in and out {:.3e} J/m, max |u| {:.3e} m/s, max |rho/rho0 - 1| {:.2e}, {} steps",
                b.energy_excess, b.work_in_and_out, b.max_velocity, b.max_density_deviation, b.steps
            );
            assert!(b.mass_exact && b.inside, "{name}: mass exact {}, inside {}", b.mass_exact, b.inside);
            assert!(b.energy_excess <= floor + 1e-2 * b.work_in_and_out, "{name}: the liquid made up {:.3e} J/m beyond the work done on it", b.energy_excess);
        }
        Outcome::Refused(error) => {
            eprintln!("{name}: refused: {error}");
            let SolverError::Unstable { reason, .. } = error else { panic!("{name}: {error}") };
            let limits = ["left the tank", "beyond the bound", "min_dt_fraction", "non-finite"];
            assert!(limits.iter().any(|l| reason.contains(l)), "{name}: the refusal names no limit: {reason}");
        }
    }
    outcome
}

#[test]
fn amplitude_extremes_end_bounded_or_refused() {
    let noise_floor = bounded_or_refused("A = 1e-6 L at 0.8 f1", &surge(tank(), 1e-6, 0.8, 5.0));
    assert!(matches!(noise_floor, Outcome::Bounded(_)), "the smallest motion is refused");
    bounded_or_refused("A = 0.1 L at f1 (roof impact)", &surge(tank(), 0.1, 1.0, 5.0));
}


#[test]
fn frequency_extremes_and_resonance_end_bounded_or_refused() {
    bounded_or_refused("A = 0.01 L at 0.1 f1", &surge(tank(), 0.01, 0.1, 2.0));
    bounded_or_refused("A = 1e-3 L at 10 f1", &surge(tank(), 1e-3, 10.0, 10.0));
    bounded_or_refused("A = 1e-3 L at f1, 20 periods", &surge(tank(), 1e-3, 1.0, 20.0));
}

#[test]
fn fill_extremes_end_bounded_or_refused() {
    let filled = |ratio: f64, dx: f64| {
        let mut scene = tank();
        scene.fill.height = ratio * scene.tank.height;
        scene.numerics.dx = dx;
        surge(scene, 0.01, 1.0, 5.0)
    };
    bounded_or_refused("fill 0.1 of the height", &filled(0.1, 1.8e-4));
    bounded_or_refused("fill 0.9 of the height", &filled(0.9, 4e-4));
}

#[test]
fn viscosity_and_sound_speed_extremes_end_bounded_or_refused() {
    let with = |change: &dyn Fn(&mut Scene)| {
        let mut scene = tank();
        change(&mut scene);
        surge(scene, 0.01, 1.0, 5.0)
    };
    bounded_or_refused("inviscid", &with(&|s| s.fluid.viscosity = 0.0));
    bounded_or_refused("1000 x water", &with(&|s| s.fluid.viscosity = 1e-3));
    bounded_or_refused("Mach 0.02", &with(&|s| s.fluid.mach_factor = 50.0));
    bounded_or_refused("Mach 0.3", &with(&|s| s.fluid.mach_factor = 1.0 / 0.3));
}

/// Communication steps far below the SPH step (each a single shortened step) and of 0.1 s
/// (hundreds of SPH steps each) on a free decay, where no work is done: the energy never rises
/// above its start beyond what the tank at rest makes up.
#[test]
fn communication_step_extremes_end_bounded() {
    let free_decay = |interval: f64, end_time: f64| {
        let mut scene = tank();
        scene.motion = Motion::FreeDecay { amplitude: 0.05 * scene.fill.height };
        scene.output.interval = interval;
        scene.output.end_time = end_time;
        scene
    };
    let tiny = free_decay(1e-7, 2e-3);
    let Outcome::Bounded(b) = bounded_or_refused("communication step 1e-7 s", &tiny) else { panic!("refused") };
    assert!(b.steps >= 20_000, "every communication step of 1e-7 s is at least one SPH step: {} steps", b.steps);
    let long = free_decay(0.1, 0.5);
    let Outcome::Bounded(b) = bounded_or_refused("communication step 0.1 s", &long) else { panic!("refused") };
    assert!(b.steps >= 5 * 500, "{} steps", b.steps);
}
