//! Validation 2: the 2D dam break against the surge-front data of Martin & Moyce (1952),
//! shared/reference/dam_break.md (n^2 = 2, a = 2.25 in series).

mod common;
use slosh::reference::MARTIN_MOYCE_2_25_IN;

const G: f64 = 9.81;

/// Front Z = x_front / a against T = t sqrt(2 g / a), x_front the foremost liquid particle.
fn front(scene: &slosh::scene::Scene) -> Vec<(f64, f64)> {
    let a = scene.fill.column_length.expect("a dam-break column");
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
    let series = front(&common::scene("dam_break"));
    for &(t, z_exp) in MARTIN_MOYCE_2_25_IN.iter().filter(|(t, _)| (1.0..=3.0).contains(t)) {
        let z = interpolate(&series, t);
        eprintln!("dam break T = {t:.3}: Z = {z:.3}, Martin & Moyce {z_exp:.3} ({:+.1} %)", 100.0 * (z / z_exp - 1.0));
        assert!((z / z_exp - 1.0).abs() < 0.10, "front at T = {t}: {z} vs {z_exp}");
    }
}
