//! Validation 3, 4 and 7: linear sloshing. Free decay of the first mode against
//! omega_1^2 = g k tanh(k h); forced surge below resonance against linear potential theory
//! (shared/reference/analytic.md); the viscous standing wave against Lamb's decay rate 2 nu k^2.

use slosh::scene::{ArtificialViscosity, Continuity, LaminarOperator, Scene, SurfaceTensionModel, Switch, WallSlip};
use slosh::studies::reference;
use slosh::studies::scenes::{example_scene, viscous_standing_wave};
use slosh::studies::validation::{forced_surge, free_decay};

fn check_free_decay(dimension: usize, (measured, expected, zeta): (f64, f64, f64)) {
    eprintln!(
        "{dimension}D linear sloshing: omega_1 {measured:.6} vs theory {expected:.6} rad/s ({:+.4} %), damping ratio {zeta:.4}",
        100.0 * (measured / expected - 1.0)
    );
    assert!((measured / expected - 1.0).abs() < 0.01);
}

#[test]
fn two_d_first_mode_frequency_matches_linear_theory() {
    check_free_decay(2, free_decay::<2>(&example_scene("free_decay")).unwrap());
}

#[test]
fn three_d_first_mode_frequency_matches_linear_theory() {
    check_free_decay(3, free_decay::<3>(&example_scene("free_decay_3d")).unwrap());
}

/// The wave probes 5 % in from each wall read the initial tilt eta = A cos(pi x / L) to a
/// twentieth of a particle spacing.
#[test]
fn probes_read_the_initial_free_surface() {
    let scene = example_scene("free_decay");
    let slosh::scene::Motion::FreeDecay { amplitude } = scene.motion else { panic!("free-decay scene") };
    let sim = slosh::run::simulation::Simulation::new(&scene, Default::default()).unwrap();
    let d = sim.diagnostics();
    let expected = amplitude * (0.05 * std::f64::consts::PI).cos();
    for (probe, sign) in d.probes.iter().zip([1.0, -1.0]) {
        assert!((probe - sign * expected).abs() < 0.05 * scene.numerics.dx, "probe {probe} vs {}", sign * expected);
    }
}

#[test]
fn forced_surge_below_resonance_matches_potential_theory() {
    let scene = example_scene("forced_surge");
    let r = forced_surge(&scene).unwrap();
    let (total, sloshing) = r.errors();
    eprintln!(
        "forced surge at omega_1/2: force amplitude {:.4} N vs theory {:.4} N ({:+.2} %); sloshing part {:.4} vs {:.4} N ({:+.2} %)",
        r.force,
        r.expected_force,
        100.0 * total,
        r.sloshing_force,
        r.expected_sloshing_force,
        100.0 * sloshing
    );
    assert!(total.abs() < 0.05);
    assert!(sloshing.abs() < 0.05);
}

/// Issue 13, validation 2: a standing wave in a free-slip tank decays at 2 nu k^2 (Lamb,
/// Hydrodynamics, sec. 348; the SPH study of Colagrossi et al. 2013, Phys. Rev. E 87, 023302),
/// the viscosity raised so that this is 1 % of critical. The decay is the bulk's only where the
/// laminar term dissipates 2 mu e:e (Monaghan & Cleary, eq. 79; Morris' form, eq. 50, gives half
/// in an irrotational flow) and the artificial viscosity leaves the smooth flow alone (eq. 78).
#[test]
fn viscous_standing_wave_decays_at_lambs_rate() {
    let zeta = 0.01;
    let mut scene = viscous_standing_wave(40.0, zeta);
    scene.numerics.artificial_viscosity = ArtificialViscosity::Reconstructed;
    scene.numerics.laminar_operator = LaminarOperator::MonaghanCleary;
    let (_, _, measured) = free_decay::<2>(&scene).unwrap();
    eprintln!(
        "viscous standing wave (nu = {:.4e} m^2/s, L/40): damping ratio {:.4} % vs Lamb's {:.4} % ({:+.1} %)",
        scene.fluid.viscosity,
        100.0 * measured,
        100.0 * zeta,
        100.0 * (measured / zeta - 1.0)
    );
    assert!((measured / zeta - 1.0).abs() < 0.10);
}

/// The scene with the walls as the liquid's images (eq. 90) and the continuity's divergence
/// renormalised (eq. 91), run for `periods` first-mode periods of gravity waves, sampled 40
/// times a period.
fn with_images_and_eq_91(mut scene: Scene, periods: f64) -> Scene {
    scene.physics.wall_images = true;
    scene.numerics.continuity = Continuity::Renormalised;
    let (length, depth) = (scene.tank.length, scene.fill.height);
    let omega = reference::sloshing_frequency(1, length, depth, scene.gravity().norm(), 0.0);
    scene.output.end_time = periods * 2.0 * std::f64::consts::PI / omega;
    scene.output.interval = scene.output.end_time / (40.0 * periods);
    scene
}

/// The millimetre tank (capillary_sloshing.toml, 11.3 mm, L/40) without surface tension, free
/// decay over 10 periods with eqs. 90-92 and the laminar term on: (fitted damping ratio, the
/// theory's) with `slip` walls: the bulk's 2 nu k^2 / omega, and no-slip the bottom and end
/// walls' Stokes layers (eq. 70) too, resolved.
fn gravity_millimetre_tank(slip: WallSlip) -> (f64, f64) {
    let mut scene = example_scene("capillary_sloshing");
    scene.surface_tension.model = SurfaceTensionModel::None;
    (scene.physics.wall_slip, scene.physics.laminar_viscosity) = (slip, Switch::On);
    (scene.physics.side_walls, scene.physics.wall_model) = (Switch::Off, Switch::Off);
    scene.numerics.laminar_operator = LaminarOperator::Stress;
    let scene = with_images_and_eq_91(scene, 10.0);
    let groups = scene.resolve().groups;
    let walls = if slip == WallSlip::FreeSlip { 0.0 } else { groups.viscous_damping_ratio };
    let (_, _, zeta) = free_decay::<2>(&scene).unwrap();
    eprintln!(
        "gravity millimetre tank, {slip:?}, eqs. 90-92, L/40, 10 periods: damping ratio {:.4} % against {:.4} %",
        100.0 * zeta,
        100.0 * (groups.bulk_damping_ratio + walls)
    );
    (zeta, groups.bulk_damping_ratio + walls)
}

/// Issue 13, validation 3 without the CSF (docs/validation.md 6g): free-slip, the bulk's decay
/// within 0.1 % of critical.
#[test]
fn with_images_eq_91_and_the_stress_operator_the_free_slip_millimetre_tank_decays_at_the_bulks_rate() {
    let (zeta, theory) = gravity_millimetre_tank(WallSlip::FreeSlip);
    // Measured 0.316 % against 0.309 %.
    assert!((zeta - theory).abs() < 1e-3, "damping ratio {zeta} against {theory}");
}

/// Issue 13, validation 4 without the CSF (docs/validation.md 6g): no-slip, the layers resolved
/// (0.6 spacings across), the bulk's and the walls' decay within 15 %.
#[test]
fn with_images_eq_91_and_the_stress_operator_the_no_slip_millimetre_tank_decays_at_eq_70s_rate() {
    let (zeta, theory) = gravity_millimetre_tank(WallSlip::NoSlip);
    // Measured 1.091 % against 1.194 % (-8.6 %).
    assert!((zeta / theory - 1.0).abs() < 0.15, "damping ratio {zeta} against {theory}");
}

/// Issue 13, validation 1: the metre tank of water, free-slip, L/40, decays over 10 periods at
/// most at 0.1 % of critical, where its bulk gives 2 nu k^2 / omega = 0.004 % (Lamb, above).
/// With the walls as the liquid's images (eq. 90) and the continuity's divergence renormalised
/// (eq. 91), which makes no sound of the smooth mode (docs/validation.md 6f); a decay that grows
/// would read below 0.
#[test]
fn with_images_and_the_renormalised_continuity_the_metre_tank_meets_validation_1() {
    let mut scene = example_scene("free_decay");
    scene.physics.wall_slip = WallSlip::FreeSlip;
    let scene = with_images_and_eq_91(scene, 10.0);
    let (_, _, zeta) = free_decay::<2>(&scene).unwrap();
    let bulk = scene.resolve().groups.bulk_damping_ratio;
    eprintln!("metre tank, L/40, 10 periods: damping ratio {:.4} % (the bulk's {:.4} %)", 100.0 * zeta, 100.0 * bulk);
    // Measured 0.083 % (0.238 % with eq. 18, 0.276 % with the wall particles too).
    assert!(zeta > 0.0 && zeta <= 1e-3, "damping ratio {zeta}");
}
