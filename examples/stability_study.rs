//! The long-run row of docs/stability.md: a million internal steps of the default tank, coarse,
//! in free decay, and the drift of its mass, energy and mean particle spacing.
//!
//!     cargo run --release --example stability_study -- [--steps 1000000] [--dx 4e-4]

use clap::Parser;
use slosh::frame::to_world;
use slosh::run::prescribed;
use slosh::scene::{Motion, Scene};
use slosh::solver::Solver;
use std::time::Instant;

#[derive(Parser, Debug)]
struct Options {
    #[arg(long, default_value_t = 1_000_000)]
    steps: u64,
    #[arg(long, default_value_t = 4e-4)]
    dx: f64,
    /// rows printed along the run
    #[arg(long, default_value_t = 10)]
    rows: u64,
}

/// Liquid mass, energy (kinetic + potential + internal, tank frame) and the mean spacing
/// (m / rho)^(1/D) of the liquid particles.
fn measure(solver: &Solver<2>) -> (f64, f64, f64) {
    let (state, config) = (solver.state(), solver.config());
    let p = &state.particles;
    let (mut mass, mut energy, mut spacing) = (0.0, 0.0, 0.0);
    for i in p.fluid() {
        mass += p.mass[i];
        energy += p.mass[i] * (0.5 * p.velocity[i].norm_squared() - config.gravity.dot(&to_world(&p.position[i])) + config.eos.internal_energy(p.density[i]));
        spacing += (p.mass[i] / p.density[i]).sqrt();
    }
    (mass, energy, spacing / p.n_fluid as f64)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let options = Options::parse();
    let mut scene = Scene::default();
    scene.numerics.dx = options.dx;
    scene.motion = Motion::FreeDecay { amplitude: 0.05 * scene.fill.height };
    let kinematics = prescribed(&scene);
    let mut solver = Solver::<2>::new(&scene, kinematics(0.0))?;
    let (mass0, energy0, spacing0) = measure(&solver);
    let potential = scene.fluid.density * scene.tank.length * scene.fill.height * 9.81 * scene.fill.height / 2.0;
    println!("| steps | t [s] | mass - m(0) | (E - E(0)) / E_pot | mean spacing / its start - 1 | max \\|u\\| [m/s] | wall time [s] |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    let started = Instant::now();
    let chunk = options.steps / options.rows;
    while solver.state().steps < options.steps {
        let target = solver.state().steps + chunk;
        while solver.state().steps < target {
            let t = solver.time() + 1e-3;
            solver.advance_to(t, &kinematics)?;
        }
        let (mass, energy, spacing) = measure(&solver);
        let max_u = solver.state().particles.velocity[..solver.state().particles.n_fluid].iter().map(|u| u.norm()).fold(0.0, f64::max);
        println!("| {} | {:.2} | {:e} | {:+.3e} | {:+.3e} | {max_u:.2e} | {:.0} |", solver.state().steps, solver.time(), mass - mass0, (energy - energy0) / potential, spacing / spacing0 - 1.0, started.elapsed().as_secs_f64());
    }
    Ok(())
}
