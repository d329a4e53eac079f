//! Validation 3, 4 and 7: linear sloshing. Free decay of the first mode against
//! omega_1^2 = g k tanh(k h); forced surge below resonance against linear potential theory
//! (shared/reference/analytic.md).

mod common;
use slosh::scene::{Motion, Scene};
use std::f64::consts::PI;

const G: f64 = 9.81;

/// A tank 0.2 m long, filled to h/L = 0.5, with `per_length` particles along it.
fn tank(dimension: usize, per_length: f64) -> Scene {
    let mut s = Scene::default();
    s.dimension = dimension;
    s.tank.length = 0.2;
    s.tank.width = if dimension == 3 { 0.05 } else { 1.0 };
    s.tank.height = 0.2;
    s.fill.height = 0.1;
    s.numerics.dx = s.tank.length / per_length;
    s
}

fn mode_frequency(n: usize, length: f64, depth: f64) -> f64 {
    let k = n as f64 * PI / length;
    (G * k * (k * depth).tanh()).sqrt()
}

/// First-mode angular frequency from the swing of the liquid's centre of mass in free decay.
fn free_decay_frequency<const D: usize>(scene: &mut Scene, periods: f64) -> f64 {
    let omega = mode_frequency(1, scene.tank.length, scene.fill.height);
    scene.motion = Motion::FreeDecay { amplitude: 0.04 * scene.fill.height };
    scene.output.interval = 2.0 * PI / omega / 50.0;
    scene.output.end_time = periods * 2.0 * PI / omega;
    let samples = common::sample::<D, _>(scene, |s| (s.time(), common::centre_of_mass_x(s)));
    let (t, x): (Vec<f64>, Vec<f64>) = samples.into_iter().unzip();
    common::damped_frequency(&t, &x).0
}

#[test]
fn two_d_first_mode_frequency_matches_linear_theory() {
    let n = 40.0;
    let mut scene = tank(2, n);
    let expected = mode_frequency(1, scene.tank.length, scene.fill.height);
    let measured = free_decay_frequency::<2>(&mut scene, 4.0);
    eprintln!("2D linear sloshing, {n} particles along L: omega_1 {measured:.4} vs theory {expected:.4} rad/s ({:+.3} %)", 100.0 * (measured / expected - 1.0));
    assert!((measured / expected - 1.0).abs() < 0.01);
}

#[test]
fn three_d_first_mode_frequency_matches_linear_theory() {
    let mut scene = tank(3, 20.0);
    scene.numerics.h_over_dx = 1.5;
    let expected = mode_frequency(1, scene.tank.length, scene.fill.height);
    let measured = free_decay_frequency::<3>(&mut scene, 3.0);
    eprintln!("3D linear sloshing, 20 particles along L: omega_1 {measured:.4} vs theory {expected:.4} rad/s ({:+.3} %)", 100.0 * (measured / expected - 1.0));
    assert!((measured / expected - 1.0).abs() < 0.01);
}

/// F = -x'' [m_liq + sum_{n odd} m_n Omega^2/(omega_n^2 - Omega^2)], m_n/m_liq = 8 tanh(k_n h)/(k_n^3 L^2 h).
fn potential_theory_force_amplitude(length: f64, depth: f64, liquid_mass: f64, displacement: f64, omega: f64) -> (f64, f64) {
    let sloshing_mass: f64 = (1..200)
        .step_by(2)
        .map(|n| {
            let k = n as f64 * PI / length;
            let m_n = liquid_mass * 8.0 * (k * depth).tanh() / (k.powi(3) * length * length * depth);
            let w_n = mode_frequency(n, length, depth);
            m_n * omega * omega / (w_n * w_n - omega * omega)
        })
        .sum();
    let acceleration = displacement * omega * omega;
    (acceleration * (liquid_mass + sloshing_mass), acceleration * sloshing_mass)
}

#[test]
fn forced_surge_below_resonance_matches_potential_theory() {
    let mut scene = tank(2, 40.0);
    let omega = 0.5 * mode_frequency(1, scene.tank.length, scene.fill.height);
    let period = 2.0 * PI / omega;
    let amplitude = 0.005;
    scene.motion = Motion::Harmonic { amplitude, frequency: omega / (2.0 * PI), direction: [1.0, 0.0, 0.0], ramp_time: period };
    scene.output.interval = period / 50.0;
    scene.output.end_time = 3.0 * period;
    let rows = common::run(&scene);
    let t = common::times(&rows);
    let force: Vec<f64> = rows.iter().map(|d| d.force.x).collect();
    let sloshing: Vec<f64> = rows.iter().map(|d| d.sloshing_force.x).collect();
    let measured = common::amplitude_at(&t, &force, omega, period);
    let measured_sloshing = common::amplitude_at(&t, &sloshing, omega, period);
    let (expected, expected_sloshing) = potential_theory_force_amplitude(scene.tank.length, scene.fill.height, rows[0].fluid_mass, amplitude, omega);
    eprintln!(
        "forced surge at 0.5 omega_1: force amplitude {measured:.4} N vs theory {expected:.4} N ({:+.2} %); sloshing part {measured_sloshing:.4} vs {expected_sloshing:.4} N ({:+.2} %)",
        100.0 * (measured / expected - 1.0),
        100.0 * (measured_sloshing / expected_sloshing - 1.0)
    );
    assert!((measured / expected - 1.0).abs() < 0.05);
    assert!((measured_sloshing / expected_sloshing - 1.0).abs() < 0.05);
}
