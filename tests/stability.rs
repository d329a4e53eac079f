//! Stability at the extremes (issue 6): a run ends bounded or with a clean refusal that names
//! the limit, and keeps its last good state.

use nalgebra::Vector3;
use slosh::scene::{Scene, SurfaceTensionModel};
use slosh::solver::frame::TankKinematics;
use slosh::solver::{Solver, SolverError};
use slosh::studies::stability::{at_rest, gravity_tank, pitch, stokes_layers, surge};

/// The 7.2 mm gravity-only tank, coarse.
fn tank() -> Scene {
    gravity_tank(4e-4)
}

/// The scene started from the lattice as built. Settled (eq. 80), the tank at rest makes up
/// only its slow creep, which the run at the noise floor crosses by round-off, and a free
/// decay's release sends an acoustic wave through the walls' non-conservative exchange at once;
/// from the lattice as built both share the floor's start-up transient (issue 16 notes).
fn as_built(mut scene: Scene) -> Scene {
    scene.numerics.settle = slosh::scene::Switch::Off;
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
    let absurd = |_: f64| TankKinematics::translation(Vector3::new(1e12, 0.0, 0.0));
    let error = solver.advance_to(2e-3, &absurd).unwrap_err();
    let SolverError::Unstable { time, reason } = &error else { panic!("expected a refusal, got {error}") };
    assert!(
        ["cfl limit", "force limit"].iter().any(|l| reason.contains(l)) && reason.contains("min_dt_fraction"),
        "{reason}"
    );
    assert_eq!(*time, before.time, "the first step under the absurd acceleration is refused");
    assert_eq!(solver.state(), &before, "the state before it is kept");
}

use slosh::scene::Motion;
use slosh::studies::stability::{Outcome, assess};

/// The energy the tank at rest makes up over the same time (its walls' pressure extrapolation
/// is not a conservative force, nor is the CSF): the floor any run's energy bookkeeping is
/// judged above.
fn energy_made_up_at_rest(scene: &Scene) -> f64 {
    match assess::<2>(&at_rest(scene)) {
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
            assert!(
                b.energy_excess <= b.allowed_excess(floor),
                "{name}: the liquid made up {:.3e} J/m beyond the work done on it",
                b.energy_excess
            );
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

/// A case the scheme fails today, kept so that its fix shows: the run ends in the tank with its
/// mass exact, but makes up more energy than `bounded_or_refused` allows, for the reason `why`
/// (docs/stability.md). Fails when the case is fixed or refused, so that the fix moves it back.
fn makes_up_energy(name: &str, scene: &Scene, why: &str) {
    let Outcome::Bounded(b) = assess::<2>(scene) else { panic!("{name}: refused, no longer the known defect") };
    let floor = energy_made_up_at_rest(scene);
    eprintln!(
        "{name}: known defect ({why}): made up {:.3e} J/m against an allowance of {:.3e} (at rest {floor:.3e}, work in and out {:.3e} J/m)",
        b.energy_excess,
        b.allowed_excess(floor),
        b.work_in_and_out
    );
    assert!(b.mass_exact && b.inside, "{name}: mass exact {}, inside {}", b.mass_exact, b.inside);
    assert!(b.energy_excess > b.allowed_excess(floor), "{name}: within the allowance now; make it bounded_or_refused");
}

#[test]
fn amplitude_extremes_end_bounded_or_refused() {
    let noise_floor = bounded_or_refused("A = 1e-6 L at 0.8 f1", &surge(as_built(tank()), 1e-6, 0.8, 5.0));
    assert!(matches!(noise_floor, Outcome::Bounded(_)), "the smallest motion is refused");
    bounded_or_refused("A = 0.1 L at f1 (roof impact)", &surge(tank(), 0.1, 1.0, 5.0));
}

#[test]
fn frequency_extremes_and_resonance_end_bounded_or_refused() {
    bounded_or_refused("A = 0.01 L at 0.1 f1", &surge(tank(), 0.01, 0.1, 2.0));
    bounded_or_refused("A = 1e-3 L at 10 f1", &surge(tank(), 1e-3, 10.0, 10.0));
    bounded_or_refused("A = 1e-3 L at f1, 20 periods", &surge(tank(), 1e-3, 1.0, 20.0));
}

/// Issue 14, validation 6: pitch about the floor's centre (eq. 84) to 30 degrees and to 10
/// omega_1, where the Euler, centrifugal and Coriolis terms and gravity turning in tank axes
/// (eq. 82) are largest: a quasi-static tilt to 30 degrees, 30 degrees at resonance (the roof
/// and the floor struck), and 1 degree at 10 f1 (an angular acceleration of 25 g / L), which
/// makes up 1.1 % of its work in and out in its first two periods (the bar is 1 %).
#[test]
fn pitch_extremes_end_bounded_or_refused() {
    bounded_or_refused("pitch 30 deg at 0.1 f1", &pitch(tank(), 30.0, 0.1, 2.0));
    bounded_or_refused("pitch 10 deg at f1", &pitch(tank(), 10.0, 1.0, 5.0));
    bounded_or_refused("pitch 30 deg at f1", &pitch(tank(), 30.0, 1.0, 5.0));
    bounded_or_refused("pitch 0.3 deg at 10 f1", &pitch(tank(), 0.3, 10.0, 10.0));
    makes_up_energy(
        "pitch 1 deg at 10 f1",
        &pitch(tank(), 1.0, 10.0, 20.0),
        "the walls' pressure exchange in the start-up acoustic wave under 2.5 g",
    );
}

/// The walls' Stokes layers (eqs. 76-77) at the extremes where their added mass meets the
/// largest accelerations: roof impact, 20 periods at resonance, and water's surface tension.
#[test]
fn stokes_layer_terms_end_bounded_or_refused() {
    bounded_or_refused("Stokes layers, A = 0.1 L at f1 (roof impact)", &stokes_layers(surge(tank(), 0.1, 1.0, 5.0)));
    bounded_or_refused("Stokes layers, A = 1e-3 L at f1, 20 periods", &stokes_layers(surge(tank(), 1e-3, 1.0, 20.0)));
    bounded_or_refused("Stokes layers, Bond 6.97 (water), Mach rule", &stokes_layers(capillary(6.97, None)));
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
        let mut scene = as_built(tank());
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
    // No SPH step may be longer than the CFL step at rest, cfl h / c0 (eq. 60), however long
    // the communication step.
    let resolved = long.resolve();
    let cfl_step = long.numerics.cfl * resolved.smoothing_length / resolved.sound_speed;
    let fewest = long.output.end_time / cfl_step;
    assert!(b.steps as f64 >= fewest, "{} steps, fewer than the {fewest:.0} CFL steps at rest", b.steps);
}

/// The 7.2 mm tank with the CSF, 90 degrees at its no-slip walls, at Bond number rho g L^2 / sigma
/// (src/dimensionless.rs), surged by 1e-3 L at its capillary-gravity first mode for 5 periods,
/// with the sound speed `sound_speed` or, where `None`, the Mach rule's.
fn capillary(bond: f64, sound_speed: Option<f64>) -> Scene {
    let mut scene = tank();
    scene.surface_tension.model = SurfaceTensionModel::Csf;
    scene.surface_tension.contact_angle = 90.0;
    scene.surface_tension.sigma = scene.fluid.density * scene.gravity().norm() * scene.tank.length.powi(2) / bond;
    scene.fluid.sound_speed = sound_speed;
    surge(scene, 1e-3, 1.0, 5.0)
}

/// The speed of a capillary wave of the kernel scale, sqrt(2 pi sigma / (rho h)): the capillary
/// step limit is the CFL step of it.
fn capillary_speed(scene: &Scene) -> f64 {
    (2.0 * std::f64::consts::PI * scene.surface_tension.sigma
        / (scene.fluid.density * scene.resolve().smoothing_length))
        .sqrt()
}

/// Surface tension from water's (Bond 6.97 in this tank) to Bond 0.1. The Mach rule's sound
/// speed, 1.88 m/s, outruns the capillary waves of the kernel scale with water (0.76 m/s) and the
/// run is bounded; at Bond 1 (2.0 m/s) and 0.1 (6.3 m/s) it does not, and the scene is refused
/// naming the limit and the sound speed that lifts it, before any step. Given just that sound
/// speed, Bond 1 is bounded; Bond 0.1 needs 3 times it (docs/stability.md). A sound speed the
/// scene gives is not checked against it (the 2D Laplace droplet at R/40 runs at 0.99 times it).
#[test]
fn surface_tension_up_to_bond_0_1_ends_bounded_or_refused() {
    let water = capillary(6.97, None);
    water.validate().unwrap();
    bounded_or_refused("Bond 6.97 (water), Mach rule", &water);
    for bond in [1.0, 0.1] {
        let refused = capillary(bond, None).validate().unwrap_err().to_string();
        eprintln!("Bond {bond}, Mach rule: refused: {refused}");
        assert!(
            refused.contains("surface_tension.sigma")
                && refused.contains("the capillary step limit below the CFL step")
                && refused.contains("give fluid.sound_speed, at least"),
            "{refused}"
        );
    }
    let bond_1 = capillary(1.0, None);
    let bond_1 = capillary(1.0, Some(1.05 * capillary_speed(&bond_1)));
    bond_1.validate().unwrap();
    assert!(matches!(bounded_or_refused("Bond 1, c0 = 1.05 sqrt(2 pi sigma / (rho h))", &bond_1), Outcome::Bounded(_)));
    let bond_0_1 = capillary(0.1, None);
    let bond_0_1 = capillary(0.1, Some(3.0 * capillary_speed(&bond_0_1)));
    bond_0_1.validate().unwrap();
    assert!(matches!(
        bounded_or_refused("Bond 0.1, c0 = 3 sqrt(2 pi sigma / (rho h))", &bond_0_1),
        Outcome::Bounded(_)
    ));
}
