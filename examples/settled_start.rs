//! Issue 16, item 2: the start of a tank at rest with and without the settled start (eq. 80).
//! For each case, |F_slosh| against the liquid's weight m g at t = 0 and over the first 50 ms
//! (rms and largest), the largest speed against sqrt(g H), and what settling cost. Prints the
//! markdown table of docs/coupling.md (settled start):
//!
//!     cargo run --release --example settled_start

use slosh::run::simulation::{Simulation, TankKinematics};
use slosh::scene::{Scene, Switch};
use slosh::studies::scenes::example_scene;
use std::time::Instant;

/// How long after t = 0 to watch, sampled every millisecond [s].
const WINDOW: f64 = 0.05;

struct Start {
    force_at_zero: f64,
    force_rms: f64,
    force_max: f64,
    speed_max: f64,
    settling_steps: u64,
    settling_seconds: f64,
}

fn watch(scene: &Scene) -> Start {
    let clock = Instant::now();
    let mut sim = Simulation::new(scene, TankKinematics::default()).expect("the scene starts");
    let settling_seconds = clock.elapsed().as_secs_f64();
    let g = scene.gravity().norm();
    let samples: Vec<(f64, f64)> = (0..=(WINDOW / 1e-3).round() as usize)
        .map(|k| {
            sim.advance_to(k as f64 * 1e-3, &|_| TankKinematics::default()).expect("the tank at rest runs");
            let d = sim.diagnostics();
            (d.instant.sloshing_force.norm() / (d.fluid_mass * g), d.max_velocity / (g * scene.fill.height).sqrt())
        })
        .collect();
    let after = &samples[1..];
    Start {
        force_at_zero: samples[0].0,
        force_rms: (after.iter().map(|s| s.0 * s.0).sum::<f64>() / after.len() as f64).sqrt(),
        force_max: after.iter().map(|s| s.0).fold(0.0, f64::max),
        speed_max: after.iter().map(|s| s.1).fold(0.0, f64::max),
        settling_steps: sim.settling_steps(),
        settling_seconds,
    }
}

fn main() {
    let metre_at_rest = example_scene("hydrostatic");
    let mut default_3d = Scene { dimension: 3, ..Scene::default() };
    default_3d.numerics.dx = default_3d.tank.length / 16.0;
    let cases = [
        ("the FMU's default tank (11.3 mm, CSF, L/40)", Scene::default()),
        ("the same tank in 3D (5 mm breadth, L/16)", default_3d),
        ("metre tank at rest (hydrostatic.toml, H/20)", metre_at_rest),
        ("metre tank, free decay (free_decay.toml, L/40)", example_scene("free_decay")),
    ];
    println!(
        "| case | start | \\|F_slosh\\| / m g at t = 0 | rms over 50 ms | largest over 50 ms | largest \\|u\\| / sqrt(g H) | settling steps | settling wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for (name, base) in cases {
        for settle in [Switch::Off, Switch::Auto] {
            let mut scene = base.clone();
            scene.numerics.settle = settle;
            let s = watch(&scene);
            let start = if settle == Switch::Off { "as built" } else { "settled (eq. 80)" };
            println!(
                "| {name} | {start} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {} | {:.1} |",
                s.force_at_zero, s.force_rms, s.force_max, s.speed_max, s.settling_steps, s.settling_seconds
            );
        }
    }
}
