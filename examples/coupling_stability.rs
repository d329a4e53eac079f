//! The stability map of issue 4 (docs/coupling.md): explicit and implicit coupling of a
//! structure to SloshingTank.fmu over liquid/structure mass ratios and communication steps.
//!
//!     cargo build --release && target/release/slosh fmu --out target/fmu/SloshingTank.fmu
//!     cargo run --release --example coupling_stability -- [--fmu PATH] [--param NAME=VALUE ...]
//!         [--ratios 0.1,0.3,1,3,10] [--steps 2.5e-4,5e-4,1e-3,2e-3,3e-3,5e-3] [--x0 1e-5]
//!         [--end-time 0.3] [--ramp] [--out DIR]
//!
//! Each case is a free decay from x0 of a structure of mass M = m_liq / ratio and stiffness
//! K = M (2 pi 10 Hz)^2, undamped, with the liquid at rest: nothing can raise |x| above x0,
//! so a run is "bounded" when max |x| <= x0 (to 1e-3, the coupling's own energy error), "grew"
//! when it stays below 2 x0, and "diverged" above, when the FMU refused a step, or when the
//! structure's acceleration passed 1000 omega^2 x0. Writes
//! DIR/stability.csv and DIR/stability.png and prints the map as a Markdown table.

#[path = "support/figure.rs"]
mod figure;
#[path = "support/options.rs"]
mod options;

use clap::Parser;
use figure::{Curve, Panel};
use plotters::style::RGBColor;
use slosh::cosim::coupling::{self, CoupledTank, CouplingError, Implicit, Input, Run, Scheme};
use slosh::cosim::fmu_tank::{self, FmuTank};
use slosh::cosim::oscillator::{Forcing, MountMotion, Oscillator, Structure};
use std::io::Write;
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(about = "Maps where explicit and implicit coupling stay bounded")]
struct Options {
    #[arg(long, default_value = "target/fmu/SloshingTank.fmu")]
    fmu: PathBuf,
    /// FMU parameter NAME=VALUE, repeatable
    #[arg(long = "param", value_parser = options::parse_parameter)]
    parameters: Vec<(String, f64)>,
    /// liquid-to-structure mass ratios m_liq / M
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.3,1,3,10")]
    ratios: Vec<f64>,
    /// communication steps [s]
    #[arg(long, value_delimiter = ',', default_value = "2.5e-4,5e-4,1e-3,2e-3,3e-3,5e-3")]
    steps: Vec<f64>,
    #[arg(long, default_value_t = 1e-5)]
    x0: f64,
    #[arg(long, default_value_t = 0.3)]
    end_time: f64,
    /// implicit steps ramp the tank's input from a(t) to a(t + h) and read the force at t + h
    /// (force_instant.x) instead of holding a(t + h) against the step's mean force
    #[arg(long)]
    ramp: bool,
    #[arg(long, default_value = "out/coupling_stability")]
    out: PathBuf,
}

#[derive(Clone, Copy, PartialEq)]
enum Outcome {
    Bounded,
    Grew,
    Diverged,
}

impl Outcome {
    fn of(run: &Run, x0: f64) -> (Self, f64) {
        let largest = run.displacements().iter().fold(0.0, |m: f64, x| m.max(x.abs())) / x0;
        let outcome = match (&run.stopped, largest) {
            (Some(_), _) => Outcome::Diverged,
            (None, r) if r > 2.0 => Outcome::Diverged,
            (None, r) if r > 1.0 + 1e-3 => Outcome::Grew,
            _ => Outcome::Bounded,
        };
        (outcome, largest)
    }

    fn name(self) -> &'static str {
        match self {
            Outcome::Bounded => "bounded",
            Outcome::Grew => "grew",
            Outcome::Diverged => "diverged",
        }
    }

    fn colour(self) -> RGBColor {
        match self {
            Outcome::Bounded => RGBColor(0, 150, 0),
            Outcome::Grew => RGBColor(230, 150, 0),
            Outcome::Diverged => RGBColor(210, 0, 0),
        }
    }
}

struct Case {
    ratio: f64,
    step: f64,
    scheme: &'static str,
    outcome: Outcome,
    largest: f64,
    /// Time reached [s] and the largest internal SPH step [s].
    reached: f64,
    sph_step: f64,
    iterations: f64,
}

/// The tank of one case, which refuses accelerations beyond `limit`: left to run, a diverged
/// explicit coupling feeds the FMU accelerations that shrink its time step without end.
struct Guarded {
    tank: FmuTank,
    limit: f64,
}

impl CoupledTank for Guarded {
    fn output_names(&self) -> Vec<String> {
        self.tank.output_names()
    }
    fn set_motion(&mut self, motion: &MountMotion, rate: &MountMotion) -> Result<(), CouplingError> {
        let acceleration = motion.acceleration;
        if acceleration.abs() > self.limit {
            return Err(CouplingError::Tank(format!(
                "diverged: tank acceleration {acceleration:e} m/s^2, beyond {:e}",
                self.limit
            )));
        }
        self.tank.set_motion(motion, rate)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CouplingError> {
        self.tank.do_step(t, h)
    }
    fn force(&mut self) -> Result<f64, CouplingError> {
        self.tank.force()
    }
    fn outputs(&mut self) -> Result<Vec<f64>, CouplingError> {
        self.tank.outputs()
    }
    fn save_state(&mut self) -> Result<(), CouplingError> {
        self.tank.save_state()
    }
    fn restore_state(&mut self) -> Result<(), CouplingError> {
        self.tank.restore_state()
    }
}

/// Accelerations above this many times the structure's initial omega^2 x0 end a case as diverged.
const DIVERGED_ACCELERATION: f64 = 1e3;

fn run_case(
    options: &Options,
    liquid_mass: f64,
    ratio: f64,
    step: f64,
    (scheme_name, scheme): (&'static str, Scheme),
) -> Result<Case, Box<dyn std::error::Error>> {
    let mass = liquid_mass / ratio;
    let omega = 2.0 * std::f64::consts::PI * 10.0;
    let oscillator =
        Oscillator::new(Structure::from_damping_ratio(mass, mass * omega * omega, 0.0, 0.0), Forcing::None);
    let mut tank = Guarded {
        tank: FmuTank::load(&options.fmu, &options.parameters, options.end_time)?
            .with_interface_force(if options.ramp { "force_instant.x" } else { fmu_tank::INTERFACE_FORCE })?,
        limit: DIVERGED_ACCELERATION * omega * omega * options.x0,
    };
    let run = coupling::run(&oscillator, &mut tank, options.x0, 0.0, step, options.end_time, scheme)?;
    let (outcome, largest) = Outcome::of(&run, options.x0);
    let dt = fmu_tank::RECORDED_OUTPUTS.iter().position(|name| *name == "solver.dt").expect("solver.dt is recorded");
    let sph_step = run.samples.iter().fold(0.0, |m: f64, s| m.max(s.outputs[dt]));
    Ok(Case {
        ratio,
        step,
        scheme: scheme_name,
        outcome,
        largest,
        reached: run.samples.last().map_or(0.0, |s| s.t),
        sph_step,
        iterations: run.mean_iterations(),
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    figure::register_system_font()?;
    let options = Options::parse();
    let mut probe = FmuTank::load(&options.fmu, &options.parameters, options.end_time)?;
    let liquid_mass = probe.liquid_mass()?;
    let (length, depth) = (probe.real("tank.length")?, probe.real("fill.height")?);
    let f1 = slosh::studies::reference::sloshing_frequency(1, length, depth, 9.81, probe.sigma_over_rho()?)
        / (2.0 * std::f64::consts::PI);
    eprintln!("tank: m_liq = {liquid_mass:e} kg, first sloshing mode {f1:.3} Hz by linear theory; structures at 10 Hz");
    let input = if options.ramp { Input::Ramp } else { Input::Hold };
    let schemes =
        [("explicit", Scheme::Explicit), ("implicit", Scheme::Implicit(Implicit { input, ..Implicit::default() }))];
    let mut cases = Vec::new();
    for &ratio in &options.ratios {
        for &step in &options.steps {
            for scheme in schemes {
                let case = run_case(&options, liquid_mass, ratio, step, scheme)?;
                eprintln!(
                    "m_liq/M = {ratio}, h = {step} s, {}: {} (max |x| / x0 = {:.4}, t = {} s)",
                    case.scheme,
                    case.outcome.name(),
                    case.largest,
                    case.reached
                );
                cases.push(case);
            }
        }
    }
    std::fs::create_dir_all(&options.out)?;
    let mut csv = std::io::BufWriter::new(std::fs::File::create(options.out.join("stability.csv"))?);
    writeln!(
        csv,
        "mass_ratio,communication_step_s,scheme,outcome,max_abs_x_over_x0,time_reached_s,largest_sph_step_s,mean_iterations"
    )?;
    for c in &cases {
        writeln!(
            csv,
            "{},{},{},{},{:e},{},{:e},{}",
            c.ratio,
            c.step,
            c.scheme,
            c.outcome.name(),
            c.largest,
            c.reached,
            c.sph_step,
            c.iterations
        )?;
    }
    csv.flush()?;
    print_table(&options, &cases);
    plot(&options, &cases)?;
    println!(
        "wrote {} and {}",
        options.out.join("stability.csv").display(),
        options.out.join("stability.png").display()
    );
    Ok(())
}

/// One row per mass ratio, one column per step; each cell the explicit / implicit outcome.
fn print_table(options: &Options, cases: &[Case]) {
    let cell = |ratio: f64, step: f64, scheme: &str| {
        cases
            .iter()
            .find(|c| c.ratio == ratio && c.step == step && c.scheme == scheme)
            .map_or("-".to_string(), |c| format!("{} {:.3}", c.outcome.name(), c.largest))
    };
    let header: Vec<String> = options.steps.iter().map(|h| format!("h = {} ms", 1e3 * h)).collect();
    println!("| m_liq / M | {} |", header.join(" | "));
    println!("|{}", " --- |".repeat(header.len() + 1));
    for &ratio in &options.ratios {
        let cells: Vec<String> = options
            .steps
            .iter()
            .map(|&h| format!("E: {}<br>I: {}", cell(ratio, h, "explicit"), cell(ratio, h, "implicit")))
            .collect();
        println!("| {ratio} | {} |", cells.join(" | "));
    }
}

/// Two panels (explicit, implicit) of log10 m_liq/M against log10 h, a marker per case
/// coloured by its outcome.
fn plot(options: &Options, cases: &[Case]) -> Result<(), Box<dyn std::error::Error>> {
    let panel = |scheme: &'static str, x_label: &'static str| Panel {
        x_label,
        y_label: "log10 m_liq / M",
        curves: [Outcome::Bounded, Outcome::Grew, Outcome::Diverged]
            .into_iter()
            .map(|outcome| Curve {
                points: cases
                    .iter()
                    .filter(|c| c.scheme == scheme && c.outcome == outcome)
                    .map(|c| (c.step.log10(), c.ratio.log10()))
                    .collect(),
                colour: outcome.colour(),
                label: outcome.name(),
                markers: true,
                lines: false,
            })
            .collect(),
    };
    let title = "Coupled free decay: explicit (top) and implicit (bottom) coupling";
    figure::draw(
        &options.out.join("stability.png"),
        title,
        &[
            panel("explicit", "log10 communication step [s], explicit"),
            panel("implicit", "log10 communication step [s], implicit"),
        ],
    )
}
