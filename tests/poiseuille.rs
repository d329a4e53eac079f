//! Validation 5: body-force-driven Poiseuille flow between plates at y = 0 and y = L, periodic
//! along the flow, against the series solution of Morris, Fox & Zhu (1997).

mod common;
use slosh::scene::Scene;
use std::f64::consts::PI;

const L: f64 = 1e-3;
const NU: f64 = 1e-6;
const F: f64 = 2e-4;

/// v(y, t) = F/(2 nu) y (L - y) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2).
fn morris(y: f64, t: f64) -> f64 {
    let steady = F / (2.0 * NU) * y * (L - y);
    let transient: f64 = (0..200)
        .map(|n| {
            let m = (2 * n + 1) as f64;
            4.0 * F * L * L / (NU * PI.powi(3) * m.powi(3)) * (m * PI * y / L).sin() * (-(m * m) * PI * PI * NU * t / (L * L)).exp()
        })
        .sum();
    steady - transient
}

fn channel() -> Scene {
    let mut s = Scene::default();
    s.tank.length = 0.8e-3;
    s.tank.height = L;
    s.tank.width = 1.0;
    s.tank.periodic_x = true;
    s.fill.height = L;
    s.fluid.viscosity = NU;
    s.fluid.gravity = [F, 0.0, 0.0];
    s.fluid.expected_velocity = F * L * L / (8.0 * NU);
    s.physics.artificial_viscosity = false;
    s.numerics.dx = L / 20.0;
    s.output.interval = 0.05;
    s.output.end_time = 1.0;
    s
}

#[test]
fn velocity_profile_matches_the_series_solution() {
    let scene = channel();
    let u_max = F * L * L / (8.0 * NU);
    let errors = common::sample::<2, _>(&scene, |s| {
        let p = &s.state().particles;
        let t = s.time();
        let worst = p.fluid().map(|i| (p.velocity[i][0] - morris(p.position[i][1], t)).abs()).fold(0.0, f64::max);
        (t, worst / u_max)
    });
    for &(t, e) in errors.iter().filter(|(t, _)| [0.1, 0.2, 0.4, 1.0].iter().any(|c| (t - c).abs() < 1e-9)) {
        eprintln!("Poiseuille t = {t:.2} s: max |v - v_Morris| = {:.3} % of u_max", 100.0 * e);
        let tolerance = if t >= 1.0 - 1e-9 { 0.02 } else { 0.05 };
        assert!(e < tolerance, "t = {t}: error {e}");
    }
}
