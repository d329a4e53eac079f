//! Validation 6: conservation and robustness. Momentum and energy of a tank left alone, the
//! wall force against the momentum balance, the order of the time integration, and results
//! that do not depend on the thread count.

use slosh::run::simulation::Simulation;
use slosh::scene::{Continuity, LaminarOperator, Motion, Scene, Switch};
use slosh::solver::Solver;
use slosh::solver::frame::{to_solver, to_world};
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::sample;

const G: f64 = 9.81;

/// The free-decay tank at rest, coarse and inviscid.
fn tank() -> Scene {
    let mut s = example_scene("free_decay");
    s.motion = Motion::None;
    s.numerics.dx = 0.01;
    s.fluid.viscosity = 0.0;
    s.output.interval = 0.02;
    s
}

/// Kinetic + gravitational + internal (Tait) energy of the liquid, per unit width.
fn total_energy(s: &Solver<2>) -> f64 {
    let p = &s.state().particles;
    let eos = s.config().eos;
    p.fluid()
        .map(|i| {
            p.mass[i] * (0.5 * p.velocity[i].norm_squared() + G * p.position[i][1] + eos.internal_energy(p.density[i]))
        })
        .sum()
}

#[test]
fn a_tank_left_alone_keeps_zero_momentum_and_does_not_gain_energy() {
    let mut scene = tank();
    scene.motion = Motion::FreeDecay { amplitude: 0.005 };
    scene.output.end_time = 1.0;
    // From the lattice as built: settled (eq. 80), the release of the hold's force sends an
    // acoustic wave through the Adami walls, whose exchange of pressure work and compression is
    // not conservative and reads +4.1e-3 of the wave energy at t = 0.02 s (issue 13).
    scene.numerics.settle = Switch::Off;
    let samples = sample::<2, _>(&scene, |s| {
        let p = &s.state().particles;
        let momentum_x: f64 = p.fluid().map(|i| p.mass[i] * p.velocity[i][0]).sum();
        let mass: f64 = p.fluid().map(|i| p.mass[i]).sum();
        (momentum_x, mass, total_energy(s))
    })
    .unwrap();
    let (_, mass, e0) = samples[0];
    // Linear wave energy rho g A^2 L / 4 per unit width: the scale energy errors are judged on.
    let wave_energy = scene.fluid.density * G * 0.005f64.powi(2) * scene.tank.length / 4.0;
    let worst_gain = samples.iter().map(|s| s.2 - e0).fold(f64::MIN, f64::max);
    eprintln!("left alone: largest energy gain {:.3e} of the wave energy", worst_gain / wave_energy);
    assert!(worst_gain <= 1e-3 * wave_energy, "energy grew by {worst_gain} J/m against a wave energy of {wave_energy}");
    // Momentum along x of a sloshing liquid in a closed tank is bounded by the wave's,
    // M omega A; at rest it must stay at round-off.
    let mut rest = tank();
    rest.output.end_time = 0.5;
    let at_rest = sample::<2, _>(&rest, |s| {
        let p = &s.state().particles;
        p.fluid().map(|i| p.mass[i] * p.velocity[i][0]).sum::<f64>()
    })
    .unwrap();
    let scale = mass * (G * rest.fill.height).sqrt();
    let worst = at_rest.iter().map(|m| m.abs()).fold(0.0, f64::max);
    eprintln!("at rest: largest |momentum_x| {:.3e} of M sqrt(gH)", worst / scale);
    assert!(worst < 1e-12 * scale);
}

#[test]
fn wall_force_equals_the_momentum_balance() {
    let mut scene = tank();
    scene.motion = Motion::Harmonic { amplitude: 0.01, frequency: 1.5, direction: [1.0, 0.0, 0.3], ramp_time: 0.2 };
    scene.output.end_time = 0.6;
    let checks = sample::<2, _>(&scene, |s| {
        let state = s.state();
        let p = &state.particles;
        let body = to_solver::<2>(&(s.config().gravity.full - state.kinematics.acceleration));
        let balance: nalgebra::Vector2<f64> = p.fluid().map(|i| (body - state.acceleration[i]) * p.mass[i]).sum();
        let wall = to_solver::<2>(&state.loads.force);
        ((wall - balance).norm(), balance.norm())
    })
    .unwrap();
    for (error, scale) in checks {
        assert!(error <= 1e-10 * scale, "wall force differs from sum m (g - a_abs) by {error} of {scale}");
    }
}

/// Eq. 81: over each output interval the mean sloshing force times the interval is the momentum
/// the liquid gave up, -Delta P, to round-off (Newton's second law across the coupling); the
/// force at the interval's end, held over it as a master would hold it, is not.
#[test]
fn mean_sloshing_force_is_the_momentum_the_liquid_gave_up() {
    let mut scene = tank();
    scene.motion = Motion::Harmonic { amplitude: 0.01, frequency: 1.5, direction: [1.0, 0.0, 0.3], ramp_time: 0.2 };
    scene.output.end_time = 0.4;
    let kinematics = slosh::run::standalone::prescribed(&scene);
    let mut simulation = Simulation::new(&scene, kinematics(0.0)).unwrap();
    let momentum = |simulation: &Simulation| {
        let p = &simulation.solver::<2>().unwrap().state().particles;
        to_world(&p.fluid().map(|i| p.velocity[i] * p.mass[i]).sum::<nalgebra::Vector2<f64>>()) * scene.tank.width
    };
    let (mut worst_mean, mut worst_instant) = (0.0_f64, 0.0_f64);
    for t in slosh::run::standalone::output_times(&scene).into_iter().skip(1) {
        let (p0, t0) = (momentum(&simulation), simulation.time());
        simulation.advance_to(t, &kinematics).unwrap();
        let given_up = momentum(&simulation) - p0;
        let d = simulation.diagnostics();
        let scale = d.fluid_mass * G * (t - t0);
        worst_mean = worst_mean.max((d.mean.sloshing_force * (t - t0) + given_up).norm() / scale);
        worst_instant = worst_instant.max((d.instant.sloshing_force * (t - t0) + given_up).norm() / scale);
    }
    eprintln!("|F_mean T + Delta P| <= {worst_mean:.2e} m g T; held instant force: {worst_instant:.2e} m g T");
    assert!(worst_mean < 1e-12, "{worst_mean}");
    assert!(worst_instant > 1e-4, "the instant force should not balance the momentum: {worst_instant}");
}

#[test]
fn halving_the_step_quarters_the_error() {
    let mut scene = tank();
    scene.motion = Motion::FreeDecay { amplitude: 0.005 };
    scene.output.interval = 0.05;
    scene.output.end_time = 0.05;
    // Every step size from the same state: settling (eq. 80) with each would start each elsewhere.
    scene.numerics.settle = Switch::Off;
    let end_state = |dt: f64| {
        let mut s = scene.clone();
        s.numerics.fixed_dt = Some(dt);
        sample::<2, _>(&s, |solver| solver.state().particles.clone()).unwrap().pop().unwrap()
    };
    let dt = 2.0e-4;
    let reference = end_state(dt / 8.0);
    let error = |dt: f64| {
        let p = end_state(dt);
        p.fluid().map(|i| (p.position[i] - reference.position[i]).norm_squared()).sum::<f64>().sqrt()
    };
    let (e1, e2, e3) = (error(dt), error(dt / 2.0), error(dt / 4.0));
    eprintln!("time-step errors {e1:.3e} {e2:.3e} {e3:.3e}: ratios {:.2} {:.2}", e1 / e2, e2 / e3);
    assert!(e1 / e2 > 3.5 && e2 / e3 > 3.5, "ratios {} {}", e1 / e2, e2 / e3);
}

#[test]
fn one_and_two_threads_give_identical_time_series() {
    let mut scene = tank();
    scene.motion = Motion::Harmonic { amplitude: 0.01, frequency: 2.0, direction: [1.0, 0.0, 0.0], ramp_time: 0.1 };
    scene.output.end_time = 0.3;
    // the walls as images (eq. 90) and the renormalised continuity (eq. 91) sum their own pairs,
    let mut renormalised = scene.clone();
    renormalised.physics.wall_images = true;
    renormalised.numerics.continuity = Continuity::Renormalised;
    // and the stress's divergence (eq. 92) beside eq. 50's pairs by the no-slip walls
    let mut stress = renormalised.clone();
    (stress.fluid.viscosity, stress.physics.laminar_viscosity) = (1.0e-4, Switch::On);
    stress.numerics.laminar_operator = LaminarOperator::Stress;
    let run = |scene: &Scene, threads: usize| {
        let mut s = scene.clone();
        s.numerics.threads = threads;
        slosh::run::standalone::run(
            &s,
            slosh::run::standalone::RunOptions { out_dir: None, on_output: Box::new(|_| {}) },
        )
        .unwrap()
    };
    for scene in [scene, renormalised, stress] {
        assert_eq!(run(&scene, 1), run(&scene, 2));
    }
}
