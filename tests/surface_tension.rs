//! Issue 5: surface tension and the contact angle against the analytic references of
//! shared/reference/analytic.md, at coarse resolution (docs/validation.md has the ladders).

use slosh::scene::{Scene, SurfaceTension, SurfaceTensionModel};
use slosh::studies::reference;
use slosh::studies::scenes::example_scene;
use slosh::studies::validation;

fn report_laplace(dimension: usize, r: &validation::Laplace) {
    eprintln!(
        "{dimension}D Laplace: R = {:.4e} m, p_inside {:.2} Pa vs {:.2} Pa ({:+.2} %), parasitic max |u| {:.2e} m/s, outer particles at {:.3}..{:.3} R",
        r.radius,
        r.pressure_jump,
        r.expected,
        100.0 * r.error(),
        r.max_velocity,
        r.outer_radius_range.1,
        r.outer_radius_range.0
    );
}

/// The droplet of `scene_name` relaxed over the last 30 % of its run, within `bar` of Laplace.
fn check_laplace<const D: usize>(scene_name: &str, bar: f64) {
    let scene = example_scene(scene_name);
    let r = validation::laplace::<D>(&scene, 0.7 * scene.output.end_time).unwrap();
    report_laplace(D, &r);
    assert!(r.error().abs() < bar);
}

#[test]
fn two_d_square_droplet_relaxes_to_the_laplace_pressure() {
    check_laplace::<2>("laplace_2d", 0.05);
}

#[test]
fn three_d_cube_droplet_relaxes_to_the_laplace_pressure() {
    check_laplace::<3>("laplace_3d", 0.10);
}

#[test]
fn two_d_droplet_oscillates_at_the_mode_two_frequency() {
    let (omega, expected, zeta) = validation::droplet_oscillation(&example_scene("droplet_oscillation")).unwrap();
    eprintln!(
        "2D droplet mode 2: omega {omega:.2} vs {expected:.2} rad/s ({:+.2} %), damping ratio {zeta:.4}",
        100.0 * (omega / expected - 1.0)
    );
    assert!((omega / expected - 1.0).abs() < 0.05);
}

fn sessile(model: SurfaceTensionModel, theta: f64) -> f64 {
    let mut scene = example_scene("sessile_droplet");
    scene.surface_tension.model = model;
    scene.surface_tension.contact_angle = theta;
    if model == SurfaceTensionModel::Pairwise {
        // its cohesion needs a faster sound speed than the CSF's c0 (Scene::resolve)
        scene.fluid.sound_speed = None;
        // Settled by 4 ms at that c0 (6 times the CSF's steps): 93.9-94.1 deg from 4 to 16 ms,
        // then a creep of 0.5 deg to 94.5 at 40 ms (docs/validation.md, (c)). 16 ms, averaged
        // over its last quarter, cost 40 % of the scene's 40 ms.
        scene.output.end_time = 0.016;
    }
    let angle = validation::sessile_contact_angle::<2>(&scene).unwrap();
    eprintln!("2D sessile droplet, {model:?}: contact angle {angle:.1} deg for {theta} deg");
    angle
}

#[test]
fn sessile_droplet_takes_the_contact_angle_60() {
    assert!((sessile(SurfaceTensionModel::Csf, 60.0) - 60.0).abs() < 5.0);
}

#[test]
fn sessile_droplet_takes_the_contact_angle_90() {
    assert!((sessile(SurfaceTensionModel::Csf, 90.0) - 90.0).abs() < 5.0);
}

#[test]
fn sessile_droplet_takes_the_contact_angle_120() {
    assert!((sessile(SurfaceTensionModel::Csf, 120.0) - 120.0).abs() < 5.0);
}

/// The pairwise model's wall strength s_fw = s_ff (1 + cos theta) / 2 (Young-Dupre on the
/// lattice, src/pairwise_force.rs) against the angle it is calibrated for, at the sound speed
/// the scene rule gives its cohesion.
#[test]
fn pairwise_sessile_droplet_takes_its_calibrated_angle_90() {
    assert!((sessile(SurfaceTensionModel::Pairwise, 90.0) - 90.0).abs() < 5.0);
}

/// The millimetre tank's first mode with capillarity, and without it: the frequency with
/// surface tension meets the capillary-gravity formula, and switching it off moves it toward
/// the gravity-only value.
#[test]
fn capillary_gravity_sloshing_frequency() {
    let scene = example_scene("capillary_sloshing");
    let (omega, expected, zeta) = validation::free_decay::<2>(&scene).unwrap();
    let mut off = scene.clone();
    off.surface_tension.model = SurfaceTensionModel::None;
    let (omega_off, gravity_only, _) = validation::free_decay::<2>(&off).unwrap();
    eprintln!(
        "capillary-gravity sloshing: omega_1 {omega:.3} vs {expected:.3} rad/s ({:+.2} %), damping ratio {zeta:.4}; surface tension off: {omega_off:.3} vs gravity-only {gravity_only:.3} rad/s ({:+.2} %)",
        100.0 * (omega / expected - 1.0),
        100.0 * (omega_off / gravity_only - 1.0)
    );
    assert!((omega / expected - 1.0).abs() < 0.03);
    assert!((omega_off - gravity_only).abs() < (omega - gravity_only).abs());
    assert_eq!(gravity_only, reference::sloshing_frequency(1, scene.tank.length, scene.fill.height, 9.81, 0.0));
}

/// Every output column of a run, bit for bit.
fn outputs(scene: &Scene) -> Vec<String> {
    let rows = slosh::run::standalone::run(
        scene,
        slosh::run::standalone::RunOptions { out_dir: None, on_output: Box::new(|_| {}) },
    )
    .unwrap();
    rows.iter().map(slosh::run::output::csv_row).collect()
}

/// Model off: the surface_tension section changes nothing, whatever its other values; and a
/// CSF or pairwise model at sigma = 0 (strengths 0) adds exactly nothing to a sloshing run.
#[test]
fn surface_tension_off_changes_nothing() {
    let mut base = example_scene("millimetre_tank");
    base.output.end_time = 0.02;
    base.surface_tension = SurfaceTension { model: SurfaceTensionModel::None, ..Default::default() };
    let reference = outputs(&base);
    let mut none = base.clone();
    none.surface_tension.sigma = 0.05;
    none.surface_tension.contact_angle = 30.0;
    none.surface_tension.surface_threshold = 0.6;
    assert_eq!(outputs(&none), reference);
    for model in [SurfaceTensionModel::Csf, SurfaceTensionModel::CsfDivergence, SurfaceTensionModel::Pairwise] {
        let mut zero = base.clone();
        zero.surface_tension.model = model;
        zero.surface_tension.sigma = 0.0;
        let with_zero = outputs(&zero);
        assert_eq!(with_zero, reference, "{model:?} at sigma = 0");
    }
}
