//! Validation 3, 4 and 7: linear sloshing. Free decay of the first mode against
//! omega_1^2 = g k tanh(k h); forced surge below resonance against linear potential theory
//! (shared/reference/analytic.md).

mod common;
use slosh::analysis;
use slosh::reference;
use slosh::scene::Scene;

fn first_mode(scene: &Scene) -> f64 {
    reference::sloshing_frequency(1, scene.tank.length, scene.fill.height, -scene.fluid.gravity[2], 0.0)
}

/// First-mode angular frequency from the swing of the liquid's centre of mass.
fn free_decay_frequency<const D: usize>(scene: &Scene) -> f64 {
    let (t, x): (Vec<f64>, Vec<f64>) = common::sample::<D, _>(scene, |s| (s.time(), common::centre_of_mass_x(s))).into_iter().unzip();
    analysis::damped_frequency(&t, &x).expect("an oscillation").0
}

#[test]
fn two_d_first_mode_frequency_matches_linear_theory() {
    let scene = common::scene("free_decay");
    let (measured, expected) = (free_decay_frequency::<2>(&scene), first_mode(&scene));
    eprintln!("2D linear sloshing: omega_1 {measured:.4} vs theory {expected:.4} rad/s ({:+.3} %)", 100.0 * (measured / expected - 1.0));
    assert!((measured / expected - 1.0).abs() < 0.01);
}

#[test]
fn three_d_first_mode_frequency_matches_linear_theory() {
    let scene = common::scene("free_decay_3d");
    let (measured, expected) = (free_decay_frequency::<3>(&scene), first_mode(&scene));
    eprintln!("3D linear sloshing: omega_1 {measured:.4} vs theory {expected:.4} rad/s ({:+.3} %)", 100.0 * (measured / expected - 1.0));
    assert!((measured / expected - 1.0).abs() < 0.01);
}

#[test]
fn forced_surge_below_resonance_matches_potential_theory() {
    let scene = common::scene("forced_surge");
    let slosh::scene::Motion::Harmonic { amplitude, frequency, ramp_time, .. } = scene.motion else { panic!("harmonic scene") };
    let omega = 2.0 * std::f64::consts::PI * frequency;
    assert!((omega / first_mode(&scene) - 0.5).abs() < 1e-4, "the scene forces at half the first mode");
    let rows = common::run(&scene);
    let t = common::times(&rows);
    let amplitude_of = |v: Vec<f64>| analysis::amplitude_at(&t, &v, omega, ramp_time).expect("a fit");
    let measured = amplitude_of(rows.iter().map(|d| d.force.x).collect());
    let measured_sloshing = amplitude_of(rows.iter().map(|d| d.sloshing_force.x).collect());
    let (expected, expected_sloshing) =
        reference::surge_force_amplitude(scene.tank.length, scene.fill.height, -scene.fluid.gravity[2], rows[0].fluid_mass, amplitude, omega);
    eprintln!(
        "forced surge at 0.5 omega_1: force amplitude {measured:.4} N vs theory {expected:.4} N ({:+.2} %); sloshing part {measured_sloshing:.4} vs {expected_sloshing:.4} N ({:+.2} %)",
        100.0 * (measured / expected - 1.0),
        100.0 * (measured_sloshing / expected_sloshing - 1.0)
    );
    assert!((measured / expected - 1.0).abs() < 0.05);
    assert!((measured_sloshing / expected_sloshing - 1.0).abs() < 0.05);
}
