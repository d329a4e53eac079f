//! Issue 16, item 2: a tank settled before t = 0 (formulation eq. 80) starts at rest in
//! hydrostatic equilibrium: the bar is the issue's, |F_slosh| <= 1e-4 m g, at t = 0 and as the
//! level of what follows over the first 50 ms; a free decay starts from its mode, held.

use slosh::run::simulation::{Simulation, TankKinematics};
use slosh::scene::{Motion, Scene, SurfaceTensionModel, Switch};
use slosh::studies::scenes::example_scene;

const BAR: f64 = 1e-4;

/// |F_slosh| / m g at t = 0 and every millisecond of the first 50 ms.
fn sloshing_force_over_the_start(scene: &Scene) -> Vec<f64> {
    let mut sim = Simulation::new(scene, TankKinematics::default()).unwrap();
    let g = scene.gravity().norm();
    (0..=50)
        .map(|k| {
            sim.advance_to(k as f64 * 1e-3, &|_| TankKinematics::default()).unwrap();
            let d = sim.diagnostics();
            d.instant.sloshing_force.norm() / (d.fluid_mass * g)
        })
        .collect()
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// The scene settled meets the bar at t = 0 and over the first 50 ms; as built it rings far
/// above it, so the bar tells the two starts apart.
fn starts_in_equilibrium(label: &str, mut scene: Scene) {
    let settled = sloshing_force_over_the_start(&scene);
    scene.numerics.settle = Switch::Off;
    let as_built = sloshing_force_over_the_start(&scene);
    let (max, rms_settled) = (settled[1..].iter().cloned().fold(0.0, f64::max), rms(&settled[1..]));
    eprintln!(
        "{label}, |F_slosh| / m g: settled {:.2e} at t = 0, rms {rms_settled:.2e} and max {max:.2e} over 50 ms; as built {:.2e} at t = 0, rms {:.2e}",
        settled[0],
        as_built[0],
        rms(&as_built[1..])
    );
    assert!(settled[0] <= BAR);
    assert!(rms_settled <= BAR);
    assert!(rms(&as_built[1..]) > 10.0 * BAR);
}

/// The FMU's default tank (CSF on) at its default spacing, L/40.
#[test]
fn the_default_tank_starts_in_equilibrium() {
    starts_in_equilibrium("2D", Scene::default());
}

/// The same tank in 3D (5 mm breadth, its front and back walls as particles), at L/16 so that
/// a CI run can afford it.
#[test]
fn the_default_tank_in_3d_starts_in_equilibrium() {
    let mut scene = Scene { dimension: 3, ..Scene::default() };
    scene.numerics.dx = scene.tank.length / 16.0;
    starts_in_equilibrium("3D", scene);
}

/// Issue 14: started at a pitch of 5 degrees (the FMU's `tank.angle.y` at initialisation),
/// the default tank without surface tension settles level in the world, built as the tilted
/// layer of formulation eq. 83 and held under gravity in tank axes: at rest under the tilt its
/// sloshing force meets the same bar, and its surface slope between the two probes is
/// tan(theta) within 2 % (issue 14's validation 1 bar). The lattice as built, level in the tank,
/// is released tilted against gravity and sloshes far above the bar. With the CSF on, the plane
/// is not the equilibrium (the 90 degree contact angle bends it over the capillary length,
/// 2.7 mm in this 11 mm tank): docs/coupling.md, settled start.
#[test]
fn a_tank_pitched_at_the_start_settles_level_in_the_world() {
    let theta = 5f64.to_radians();
    let pitched = TankKinematics { angle: nalgebra::Vector3::new(0.0, theta, 0.0), ..TankKinematics::default() };
    let start = |scene: &Scene| {
        let mut sim = Simulation::new(scene, pitched).unwrap();
        let g = scene.gravity().norm();
        // the default probes, 5 % of the length in from each end wall
        let slope = |sim: &Simulation| {
            let d = sim.diagnostics();
            (d.probes[1] - d.probes[0]) / (0.9 * scene.tank.length)
        };
        let slope_at_start = slope(&sim);
        let forces: Vec<f64> = (0..=50)
            .map(|k| {
                sim.advance_to(k as f64 * 1e-3, &|_| pitched).unwrap();
                let d = sim.diagnostics();
                d.instant.sloshing_force.norm() / (d.fluid_mass * g)
            })
            .collect();
        (slope_at_start, forces)
    };
    let mut scene = Scene::default();
    scene.surface_tension.model = SurfaceTensionModel::None;
    let (slope, settled) = start(&scene);
    scene.numerics.settle = Switch::Off;
    let (_, as_built) = start(&scene);
    eprintln!(
        "pitched 5 deg: surface slope {slope:.5} against tan theta {:.5}; |F_slosh| / m g settled {:.2e} at t = 0, rms {:.2e} over 50 ms; as built, rms {:.2e}",
        theta.tan(),
        settled[0],
        rms(&settled[1..]),
        rms(&as_built[1..])
    );
    assert!((slope / theta.tan() - 1.0).abs() < 0.02);
    assert!(settled[0] <= BAR && rms(&settled[1..]) <= BAR);
    assert!(rms(&as_built[1..]) > 10.0 * BAR);
}

/// The liquid's centre of mass, from the tank's middle along x [m].
fn centre_of_mass_shift(scene: &Scene) -> (f64, u64) {
    let sim = Simulation::new(scene, TankKinematics::default()).unwrap();
    let p = &sim.solver::<2>().unwrap().state().particles;
    let mass: f64 = p.fluid().map(|i| p.mass[i]).sum();
    let x = p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / mass;
    (x - 0.5 * scene.tank.length, sim.settling_steps())
}

/// A free decay starts from the mode it was built with: the hold of eq. 80 keeps the surface
/// at eta = A cos(pi x / L) while the lattice settles. The measure is the centre of mass, which
/// the mode shifts by -2 A L / (pi^2 H) (linear theory: int x eta dx / (L H)); the metre tank of
/// examples/scenes/free_decay.toml (no surface tension).
#[test]
fn a_free_decay_starts_from_its_mode() {
    let mut scene = example_scene("free_decay");
    let Motion::FreeDecay { amplitude } = scene.motion else { panic!("free_decay.toml is a free decay") };
    let mode = -2.0 * amplitude * scene.tank.length / (std::f64::consts::PI.powi(2) * scene.fill.height);
    let (settled, steps) = centre_of_mass_shift(&scene);
    scene.numerics.settle = Switch::Off;
    let (as_built, _) = centre_of_mass_shift(&scene);
    eprintln!("centre of mass shift: settled {settled:.4e} m, as built {as_built:.4e} m, linear theory {mode:.4e} m");
    assert!(steps > 0, "the free decay settles");
    assert!((as_built / mode - 1.0).abs() < 0.005);
    assert!((settled / mode - 1.0).abs() < 0.02);
}
