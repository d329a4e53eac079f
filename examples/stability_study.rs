//! The long rows of docs/stability.md: a million internal steps of the 7.2 mm tank, coarse, in
//! free decay, and the drift of its mass, energy and mean particle spacing; or, with
//! `--resonance-periods`, that many periods of surge at 1e-3 L at its first mode, judged as
//! tests/stability.rs judges its cases.
//!
//!     cargo run --release --example stability_study -- [--steps 1000000] [--dx 4e-4]
//!     cargo run --release --example stability_study -- --resonance-periods 50

use clap::Parser;
use slosh::run::standalone::prescribed;
use slosh::scene::Motion;
use slosh::solver::Solver;
use slosh::solver::frame::to_world;
use slosh::studies::stability::{Outcome, assess, at_rest, gravity_tank, surge};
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
    /// run this many periods at resonance instead of the long free decay
    #[arg(long)]
    resonance_periods: Option<f64>,
}

/// Liquid mass, energy (kinetic + potential + internal, tank frame) and the mean spacing
/// (m / rho)^(1/D) of the liquid particles.
fn measure(solver: &Solver<2>) -> (f64, f64, f64) {
    let (state, config) = (solver.state(), solver.config());
    let p = &state.particles;
    let (mut mass, mut energy, mut spacing) = (0.0, 0.0, 0.0);
    for i in p.fluid() {
        mass += p.mass[i];
        energy += p.mass[i]
            * (0.5 * p.velocity[i].norm_squared() - config.gravity.full.dot(&to_world(&p.position[i]))
                + config.eos.internal_energy(p.density[i]));
        spacing += (p.mass[i] / p.density[i]).sqrt();
    }
    (mass, energy, spacing / p.n_fluid as f64)
}

/// Surge of 1e-3 L at the first mode for `periods` periods, and the same time at rest: the
/// table row of docs/stability.md.
fn resonance(dx: f64, periods: f64) -> Result<(), Box<dyn std::error::Error>> {
    let scene = surge(gravity_tank(dx), 1e-3, 1.0, periods);
    let started = Instant::now();
    let (Outcome::Bounded(b), Outcome::Bounded(rest)) = (assess::<2>(&scene), assess::<2>(&at_rest(&scene))) else {
        return Err("refused".into());
    };
    println!(
        "| resonance | A = 1e-3 L at f1 | {periods} | bounded: {} | {:.3e} ({:.3e}) | {:.2e} | {:.3e} | {:.2e} | {} |",
        b.mass_exact && b.inside && b.energy_excess <= b.allowed_excess(rest.energy_excess),
        b.energy_excess,
        rest.energy_excess,
        b.work_in_and_out,
        b.max_velocity,
        b.max_density_deviation,
        b.steps
    );
    println!("{:.0} s for both runs", started.elapsed().as_secs_f64());
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let options = Options::parse();
    if let Some(periods) = options.resonance_periods {
        return resonance(options.dx, periods);
    }
    let mut scene = gravity_tank(options.dx);
    scene.numerics.threads = 0;
    scene.motion = Motion::FreeDecay { amplitude: 0.05 * scene.fill.height };
    let kinematics = prescribed(&scene);
    let mut solver = Solver::<2>::new(&scene, kinematics(0.0))?;
    let (mass0, energy0, spacing0) = measure(&solver);
    let potential = scene.fluid.density * scene.tank.length * scene.fill.height * 9.81 * scene.fill.height / 2.0;
    println!(
        "| steps | t [s] | mass - m(0) | (E - E(0)) / E_pot | mean spacing / its start - 1 | max \\|u\\| [m/s] | wall time [s] |"
    );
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
        let max_u = solver.state().particles.velocity[..solver.state().particles.n_fluid]
            .iter()
            .map(|u| u.norm())
            .fold(0.0, f64::max);
        println!(
            "| {} | {:.2} | {:e} | {:+.3e} | {:+.3e} | {max_u:.2e} | {:.0} |",
            solver.state().steps,
            solver.time(),
            mass - mass0,
            (energy - energy0) / potential,
            spacing / spacing0 - 1.0,
            started.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
