//! Validation 2: the 2D dam break against the surge-front data of Martin & Moyce (1952),
//! shared/reference/dam_break.md (n^2 = 2, a = 2.25 in series).

mod common;
use slosh::scene::Scene;

const G: f64 = 9.81;
/// (T, Z) of Martin & Moyce (1952), a = 2.25 in, Fig. 3.
const MARTIN_MOYCE: [(f64, f64); 9] = [
    (0.832, 1.217),
    (1.219, 1.474),
    (1.997, 2.292),
    (2.547, 2.995),
    (3.345, 4.134),
    (4.034, 4.944),
    (4.418, 5.881),
    (5.091, 6.980),
    (5.685, 7.945),
];

/// A column a wide and 2a high against the left wall of a tank 5a long and 3a high.
fn dam_break(particles_across_column: f64) -> Scene {
    let a = 2.25 * 0.0254;
    let mut s = Scene::default();
    s.tank.length = 5.0 * a;
    s.tank.height = 3.0 * a;
    s.tank.width = 1.0;
    s.fill.height = 2.0 * a;
    s.fill.column_length = Some(a);
    // Ritter's front speed 2 sqrt(g H) sets the Mach rule.
    s.fluid.expected_velocity = 2.0 * (G * 2.0 * a).sqrt();
    s.numerics.dx = a / particles_across_column;
    // The artificial viscosity of DualSPHysics' own dam-break validation case.
    s.numerics.alpha = 0.02;
    s.output.interval = 0.002;
    s.output.end_time = 3.1 * (a / (2.0 * G)).sqrt();
    s
}

/// Front position Z = x_front / a at each output, T = t sqrt(2 g / a).
fn front(scene: &Scene) -> Vec<(f64, f64)> {
    let a = scene.fill.column_length.unwrap();
    common::sample::<2, _>(scene, |s| {
        let p = &s.state().particles;
        let x_front = p.fluid().map(|i| p.position[i][0]).fold(f64::MIN, f64::max);
        (s.time() * (2.0 * G / a).sqrt(), x_front / a)
    })
}

fn interpolate(series: &[(f64, f64)], t: f64) -> f64 {
    let k = series.partition_point(|&(ti, _)| ti < t);
    let ((t0, z0), (t1, z1)) = (series[k - 1], series[k]);
    z0 + (z1 - z0) * (t - t0) / (t1 - t0)
}

#[test]
fn surge_front_follows_martin_and_moyce() {
    let scene = dam_break(20.0);
    let series = front(&scene);
    for &(t, z_exp) in MARTIN_MOYCE.iter().filter(|(t, _)| (1.0..=3.0).contains(t)) {
        let z = interpolate(&series, t);
        eprintln!("dam break T = {t:.3}: Z = {z:.3}, Martin & Moyce {z_exp:.3} ({:+.1} %)", 100.0 * (z / z_exp - 1.0));
        assert!((z / z_exp - 1.0).abs() < 0.10, "front at T = {t}: {z} vs {z_exp}");
    }
}
