//! Validation 1 and 7: a tank at rest. Bottom pressure against rho0 g H, vertical force
//! against the weight, residual velocity against sqrt(g H), mass to round-off; 2D and 3D.

mod common;
use slosh::scene::Scene;
use slosh::solver::Solver;

const G: f64 = 9.81;

/// Floor pressure: the pressure of the liquid's bottom layer taken down to z = 0 by
/// rho0 g dz/2, averaged over the middle half of the tank (away from the corners).
fn floor_pressure<const D: usize>(solver: &Solver<D>, dz: f64, length: f64) -> f64 {
    let p = &solver.state().particles;
    let bottom: Vec<usize> = p
        .fluid()
        .filter(|&i| p.position[i][D - 1] < dz && (p.position[i][0] - 0.5 * length).abs() < 0.25 * length)
        .collect();
    bottom.iter().map(|&i| p.pressure[i] + p.density[i] * G * p.position[i][D - 1]).sum::<f64>() / bottom.len() as f64
}

struct Sample {
    time: f64,
    floor_pressure: f64,
    force_z: f64,
    weight: f64,
    max_velocity: f64,
    mass: f64,
}

fn check<const D: usize>(scene: &Scene, settled_from: f64, pressure_tol: f64, force_tol: f64, velocity_tol: f64) {
    let observer = slosh::diagnostics::Observer::new(scene);
    let samples = common::sample::<D, _>(scene, |s| {
        let d = observer.observe(s);
        Sample { time: d.time, floor_pressure: floor_pressure(s, scene.numerics.dx, scene.tank.length), force_z: d.force.z, weight: d.fluid_mass * G, max_velocity: d.max_velocity, mass: d.fluid_mass }
    });
    let settled: Vec<&Sample> = samples.iter().filter(|s| s.time >= settled_from - 1e-9).collect();
    let h = scene.fill.height;
    let expected_pressure = scene.fluid.density * G * h;
    let n = settled.len() as f64;
    let pressure = settled.iter().map(|s| s.floor_pressure).sum::<f64>() / n;
    let force = settled.iter().map(|s| -s.force_z).sum::<f64>() / n;
    let weight = samples[0].weight;
    let max_velocity = settled.iter().map(|s| s.max_velocity).fold(0.0, f64::max);
    let scale = (G * h).sqrt();
    eprintln!(
        "{D}D hydrostatic: floor pressure {:.4} % off rho0 g H, vertical force {:.4} % off the weight, max |u| {:.3e} sqrt(gH)",
        100.0 * (pressure / expected_pressure - 1.0),
        100.0 * (force / weight - 1.0),
        max_velocity / scale
    );
    assert!((pressure / expected_pressure - 1.0).abs() < pressure_tol, "floor pressure {pressure} vs {expected_pressure}");
    assert!((force / weight - 1.0).abs() < force_tol, "vertical force {force} vs weight {weight}");
    assert!(max_velocity < velocity_tol * scale, "max velocity {max_velocity}");
    assert!(samples.iter().all(|s| s.mass == samples[0].mass), "mass changed");
}

#[test]
fn two_d_tank_at_rest_is_hydrostatic() {
    check::<2>(&common::scene("hydrostatic"), 3.0, 0.01, 0.005, 1e-3);
}

/// 4 particles across the breadth: the residual velocity at this resolution is about
/// 4e-3 sqrt(gH) (docs/validation.md), so it is held to 1e-2 here.
#[test]
fn three_d_tank_at_rest_is_hydrostatic() {
    check::<3>(&common::scene("hydrostatic_3d"), 2.0, 0.01, 0.005, 1e-2);
}
