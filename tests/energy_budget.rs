//! The energy budget (issue 13, docs/formulation.md eq. 75): the change of the liquid's kinetic,
//! potential and internal energy is the sum of the works of its terms, up to the time
//! integration's error, which falls at second order in the time step; the dissipative terms
//! only take energy out.

use slosh::run::diagnostics::Diagnostics;
use slosh::run::standalone::{RunOptions, run};
use slosh::scene::{Axis, Motion, Scene, Switch, WallSlip};

/// The default millimetre tank in free decay from a first-mode tilt, every term on: CSF with
/// its contact angle, no-slip walls with the laminar viscosity, artificial viscosity and
/// density diffusion. Coarse (L/20), one period of the first mode.
fn capillary_tank(cfl: f64) -> Scene {
    let mut s = Scene::default();
    s.numerics.dx = s.tank.length / 20.0;
    s.numerics.cfl = cfl;
    s.physics.wall_slip = WallSlip::NoSlip;
    s.physics.laminar_viscosity = Switch::On;
    s.motion = Motion::FreeDecay { amplitude: 0.02 * s.tank.length };
    (s.output.end_time, s.output.interval) = (0.1, 2e-3);
    s
}

fn rows(scene: &Scene) -> Vec<Diagnostics> {
    run(scene, RunOptions { out_dir: None, on_output: Box::new(|_| {}) }).unwrap()
}

/// The gravity part of the energy the first mode holds at t = 0, the potential energy above the
/// level surface, rho g A^2 L W / 4 for eta = A cos(pi x / L) (linear theory).
fn sloshing_energy(scene: &Scene) -> f64 {
    let Motion::FreeDecay { amplitude } = scene.motion else { unreachable!() };
    scene.fluid.density * 9.81 * amplitude * amplitude * scene.tank.length * scene.tank.width / 4.0
}

fn largest_residual(rows: &[Diagnostics]) -> f64 {
    rows.iter().map(|d| d.budget_residual.abs()).fold(0.0, f64::max)
}

#[test]
fn the_budget_closes_and_its_residual_falls_at_second_order() {
    let coarse = capillary_tank(0.25);
    let (rows_coarse, rows_fine) = (rows(&coarse), rows(&capillary_tank(0.125)));
    let scale = sloshing_energy(&coarse);
    let (r_coarse, r_fine) = (largest_residual(&rows_coarse), largest_residual(&rows_fine));
    let last = rows_coarse.last().unwrap();
    let dissipated = -(last.work.artificial_viscosity + last.work.laminar_viscosity);
    println!(
        "sloshing energy {scale:e} J, dissipated {dissipated:e} J, residual {r_coarse:e} J (cfl 0.25), {r_fine:e} J (cfl 0.125)"
    );
    println!("works at the end: {:?}", last.work);
    // Measured 5e-4 of the mode's energy over the period at cfl 0.25: a quarter of 2e-3.
    assert!(r_coarse < 2e-3 * scale, "residual {r_coarse:e} J against a sloshing energy of {scale:e} J");
    // Second order: a quarter (measured 0.24); first order would halve it.
    assert!(r_fine < 0.35 * r_coarse, "halving dt: residual {r_coarse:e} -> {r_fine:e} J");
}

/// Issue 14: in a tank pitched about the centre of its floor (eq. 84, 2 degrees at the first
/// mode, ramped in over a period) the budget closes too, its `tank_motion` work holding the
/// Euler and centrifugal forces' and gravity turning in tank axes (eq. 82): the residual is a
/// small part of the work done in and out, and falls at second order in dt.
#[test]
fn the_budget_of_a_pitched_tank_closes() {
    let pitched = |cfl: f64| {
        let mut s = capillary_tank(cfl);
        let frequency = slosh::scene::dimensionless::sloshing_frequency(1, s.tank.length, s.fill.height, 9.81, 0.0)
            / (2.0 * std::f64::consts::PI);
        s.tank.reference_point = [0.5 * s.tank.length, 0.0, 0.0];
        s.motion = Motion::HarmonicRotation { amplitude: 2.0, frequency, axis: Axis::Y, ramp_time: 1.0 / frequency };
        s
    };
    let (rows_coarse, rows_fine) = (rows(&pitched(0.25)), rows(&pitched(0.125)));
    let (r_coarse, r_fine) = (largest_residual(&rows_coarse), largest_residual(&rows_fine));
    let work = rows_coarse.iter().map(|d| d.work.tank_motion.abs()).fold(0.0, f64::max);
    println!(
        "largest |work of the tank's motion| {work:e} J, residual {r_coarse:e} J (cfl 0.25), {r_fine:e} J (cfl 0.125)"
    );
    assert!(r_coarse < 2e-3 * work, "residual {r_coarse:e} J against the tank's work {work:e} J");
    assert!(r_fine < 0.35 * r_coarse, "halving dt: residual {r_coarse:e} -> {r_fine:e} J");
}

/// Viscous terms only dissipate: their works never rise.
#[test]
fn viscosity_only_takes_energy_out() {
    let rows = rows(&capillary_tank(0.25));
    for pair in rows.windows(2) {
        let (a, b) = (&pair[0].work, &pair[1].work);
        assert!(b.artificial_viscosity <= a.artificial_viscosity, "{} s: {a:?} -> {b:?}", pair[1].time);
        assert!(b.laminar_viscosity <= a.laminar_viscosity, "{} s: {a:?} -> {b:?}", pair[1].time);
    }
    assert!(rows.last().unwrap().work.laminar_viscosity < 0.0);
}

/// Every work is summed in particle order: bit-identical for any thread count.
#[test]
fn the_budget_is_the_same_for_any_thread_count() {
    let run_with = |threads: usize| {
        let mut scene = capillary_tank(0.25);
        scene.numerics.threads = threads;
        scene.output.end_time = 0.02;
        let last = rows(&scene).pop().unwrap();
        (last.work, last.budget_residual, last.internal_energy)
    };
    assert_eq!(run_with(1), run_with(2));
}

/// Eq. 90: with the walls as the liquid's images the budget closes, and the walls' pressure does
/// work only through the liquid's compression. An image's density is its particle's, so each
/// image pair's pressure work is matched by the continuity term of the same pair, as a liquid
/// pair's is; what is left is the pressure's continuation along gravity and the time
/// integration. With wall particles the walls' share m_w p_w / rho_w^2 does work that no
/// internal energy matches (eq. 49: the walls' density is not evolved; docs/validation.md 6d).
/// The metre tank, free-slip, L/20, two periods of its free decay at the CFL factor of the
/// closure test above.
#[test]
fn with_the_walls_as_images_the_pressure_works_through_the_compression_alone() {
    let tank = |images: bool| {
        let mut s = slosh::studies::scenes::example_scene("free_decay");
        s.physics.wall_slip = WallSlip::FreeSlip;
        s.physics.wall_images = images;
        s.numerics.dx = s.tank.length / 20.0;
        s.numerics.cfl = 0.25;
        s.output.end_time = 2.0 * 2.0 * std::f64::consts::PI / 11.888;
        s.output.interval = s.output.end_time / 40.0;
        s
    };
    let unmatched =
        |rows: &[Diagnostics]| rows.iter().map(|d| (d.work.pressure + d.work.compression).abs()).fold(0.0, f64::max);
    let (particles, images) = (rows(&tank(false)), rows(&tank(true)));
    let scale = sloshing_energy(&tank(true));
    let (by_particles, by_images) = (unmatched(&particles), unmatched(&images));
    let (residual, residual_particles) = (largest_residual(&images), largest_residual(&particles));
    println!(
        "sloshing energy {scale:e} J; largest |pressure + compression| {by_particles:e} J with wall particles, {by_images:e} J with images; residual {residual_particles:e} and {residual:e} J"
    );
    assert!(residual < 2e-3 * scale, "residual {residual:e} J against a sloshing energy of {scale:e} J");
    assert!(by_images < 0.1 * by_particles, "{by_images:e} J against {by_particles:e} J");
}
