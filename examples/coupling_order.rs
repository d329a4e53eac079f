//! The implicit coupling's order in the communication step h (issue 16, item 4;
//! docs/coupling.md): the tank's input held at the end-of-step acceleration, or ramped from
//! a(t) to a(t + h) through fmi2SetRealInputDerivatives, each with the step's mean force and
//! with the force at the communication point as the interface force.
//!
//!     cargo build --release && target/release/slosh fmu --out target/fmu/SloshingTank.fmu
//!     cargo run --release --example coupling_order -- [--fmu PATH] [--param NAME=VALUE ...]
//!         [--ratio 1] [--steps 2e-3,1e-3,5e-4,2.5e-4] [--v0 6e-4] [--end-time 0.1]
//!
//! The structure: mass M = m_liq / ratio, K = M (2 pi 10 Hz)^2, undamped, in free vibration
//! from x = 0 at velocity v0. Halving h from each step to the next, the change of the displacement history
//! d(h) = max_t |x_h(t) - x_{h/2}(t)| (at the coarser run's communication points) falls as h^p:
//! p = log2(d(h) / d(h/2)) is the observed order. Prints a Markdown table.

#[path = "support/options.rs"]
mod options;

use clap::Parser;
use slosh::cosim::coupling::{self, Implicit, Input, Scheme};
use slosh::cosim::fmu_tank::{FmuTank, INTERFACE_FORCE};
use slosh::cosim::oscillator::{Forcing, Oscillator, Structure};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(about = "Measures the implicit coupling's order in the communication step")]
struct Options {
    #[arg(long, default_value = "target/fmu/SloshingTank.fmu")]
    fmu: PathBuf,
    /// FMU parameter NAME=VALUE, repeatable
    #[arg(long = "param", value_parser = options::parse_parameter)]
    parameters: Vec<(String, f64)>,
    /// liquid-to-structure mass ratio m_liq / M
    #[arg(long, default_value_t = 1.0)]
    ratio: f64,
    /// communication steps [s], each half the one before
    #[arg(long, value_delimiter = ',', default_value = "2e-3,1e-3,5e-4,2.5e-4")]
    steps: Vec<f64>,
    /// initial velocity [m/s], from x = 0: the acceleration then starts at 0 and the tank's
    /// input has no jump at t = 0 for the ramp to smooth over
    #[arg(long, default_value_t = 6e-4)]
    v0: f64,
    #[arg(long, default_value_t = 0.1)]
    end_time: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let options = Options::parse();
    let liquid_mass = FmuTank::load(&options.fmu, &options.parameters, options.end_time)?.liquid_mass()?;
    let mass = liquid_mass / options.ratio;
    let omega = 2.0 * std::f64::consts::PI * 10.0;
    let oscillator =
        Oscillator::new(Structure::from_damping_ratio(mass, mass * omega * omega, 0.0, 0.0), Forcing::None);
    eprintln!("m_liq = {liquid_mass:e} kg, M = {mass:e} kg, structure at 10 Hz, v0 = {} m/s", options.v0);
    println!(
        "| input | interface force | h [ms] | d(h) = max abs(x_h - x_h/2) [m] | observed order | iterations per step |"
    );
    println!("| --- | --- | --- | --- | --- | --- |");
    for input in [Input::Hold, Input::Ramp] {
        for force in [INTERFACE_FORCE, "force_instant.x"] {
            let scheme = Scheme::Implicit(Implicit { input, ..Implicit::default() });
            let runs = options
                .steps
                .iter()
                .map(|&h| {
                    let mut tank = FmuTank::load(&options.fmu, &options.parameters, options.end_time)?
                        .with_interface_force(force)?;
                    coupling::run(&oscillator, &mut tank, 0.0, options.v0, h, options.end_time, scheme)?.completed()
                })
                .collect::<Result<Vec<_>, _>>()?;
            let changes: Vec<f64> = runs.windows(2).map(|pair| pair[0].change_on_halving(&pair[1])).collect();
            for (k, d) in changes.iter().enumerate() {
                let order = changes
                    .get(k.wrapping_sub(1))
                    .map_or(String::new(), |previous| format!("{:.2}", (previous / d).log2()));
                println!(
                    "| {input:?} | `{force}` | {} | {d:.3e} | {order} | {:.2} |",
                    options.steps[k] * 1e3,
                    runs[k].mean_iterations()
                );
            }
        }
    }
    Ok(())
}
