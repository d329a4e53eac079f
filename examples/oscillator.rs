//! The reference importer of issue 4: an FMI 2.0 master that mounts a packaged SloshingTank.fmu
//! on the single-degree-of-freedom structure of `slosh::oscillator` and couples the two.
//!
//!     cargo build --release && target/release/slosh fmu --out target/fmu/SloshingTank.fmu
//!     cargo run --release --example oscillator -- [--fmu PATH] [--param NAME=VALUE ...]
//!         [--mass M] [--stiffness K] [--damping-ratio ZETA] [--c2 C2]
//!         [--forcing none|force|base --amplitude A --frequency HZ]
//!         [--step H] [--scheme explicit|implicit] [--end-time T] [--x0 X0] [--out DIR]
//!
//! Without options: the seed's structure (M = 0.275 kg, K = 1100 N/m, 0.3 % damping) carrying
//! the default tank, free decay from x0 = 1 mm for 1 s. Writes DIR/coupled.csv and
//! DIR/coupled.png (top: displacement, bottom: the interface force, against time; the figure
//! has no text so that no font is needed) and, for a free decay, prints the frequency and
//! damping ratio of the coupled and of the bare structure.

#[path = "../tests/support/fmu_tank.rs"]
mod fmu_tank;

use clap::{Parser, ValueEnum};
use fmu_tank::FmuTank;
use plotters::prelude::*;
use slosh::coupling::{self, Implicit, NoTank, Run, Scheme};
use slosh::oscillator::{Forcing, Oscillator, Structure};
use std::f64::consts::PI;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, ValueEnum)]
enum CouplingScheme {
    Explicit,
    Implicit,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ForcingKind {
    None,
    /// F0 sin(2 pi f t) on the mass, --amplitude in N
    Force,
    /// base displacement Y sin(2 pi f t), --amplitude in m
    Base,
}

#[derive(Parser, Debug)]
#[command(about = "Couples SloshingTank.fmu to a spring-mass-damper structure")]
struct Options {
    #[arg(long, default_value = "target/fmu/SloshingTank.fmu")]
    fmu: PathBuf,
    /// FMU parameter NAME=VALUE, repeatable (e.g. numerics.dx=3e-4)
    #[arg(long = "param", value_parser = parse_parameter)]
    parameters: Vec<(String, f64)>,
    /// M [kg] (default: the seed's)
    #[arg(long)]
    mass: Option<f64>,
    /// K [N/m] (default: the seed's)
    #[arg(long)]
    stiffness: Option<f64>,
    /// zeta, C1 = 2 zeta sqrt(K M) (default: the seed's)
    #[arg(long)]
    damping_ratio: Option<f64>,
    /// C2 [N s^2/m^2] of C2 |x'| x'
    #[arg(long, default_value_t = 0.0)]
    c2: f64,
    #[arg(long, value_enum, default_value = "none")]
    forcing: ForcingKind,
    #[arg(long, default_value_t = 0.0)]
    amplitude: f64,
    /// forcing frequency [Hz]
    #[arg(long, default_value_t = 0.0)]
    frequency: f64,
    /// communication step [s]
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    #[arg(long, value_enum, default_value = "explicit")]
    scheme: CouplingScheme,
    /// implicit coupling: relative tolerance on the interface force
    #[arg(long, default_value_t = Implicit::default().relative_tolerance)]
    tolerance: f64,
    /// implicit coupling: iterations per step at most
    #[arg(long, default_value_t = Implicit::default().max_iterations)]
    max_iterations: usize,
    #[arg(long, default_value_t = 1.0)]
    end_time: f64,
    /// initial displacement [m]
    #[arg(long, default_value_t = 1e-3)]
    x0: f64,
    #[arg(long, default_value = "out/oscillator")]
    out: PathBuf,
}

fn parse_parameter(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text.split_once('=').ok_or_else(|| format!("{text}: expected NAME=VALUE"))?;
    let value = value.trim().parse::<f64>().map_err(|e| format!("{text}: {e}"))?;
    Ok((name.trim().to_string(), value))
}

impl Options {
    fn structure(&self) -> Structure {
        let seed = Structure::seed();
        Structure::from_damping_ratio(self.mass.unwrap_or(seed.mass), self.stiffness.unwrap_or(seed.stiffness), self.damping_ratio.unwrap_or(seed.damping_ratio()), self.c2)
    }

    fn forcing(&self) -> Forcing {
        let (amplitude, angular_frequency) = (self.amplitude, 2.0 * PI * self.frequency);
        match self.forcing {
            ForcingKind::None => Forcing::None,
            ForcingKind::Force => Forcing::HarmonicForce { amplitude, angular_frequency },
            ForcingKind::Base => Forcing::HarmonicBase { amplitude, angular_frequency },
        }
    }

    fn scheme(&self) -> Scheme {
        match self.scheme {
            CouplingScheme::Explicit => Scheme::Explicit,
            CouplingScheme::Implicit => Scheme::Implicit(Implicit { relative_tolerance: self.tolerance, max_iterations: self.max_iterations, ..Implicit::default() }),
        }
    }
}

fn write_csv(path: &Path, run: &Run, output_names: &[String]) -> std::io::Result<()> {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(file, "t,x,v,a,F,{}", output_names.join(","))?;
    for s in &run.samples {
        let outputs: Vec<String> = s.outputs.iter().map(|v| format!("{v:e}")).collect();
        writeln!(file, "{},{:e},{:e},{:e},{:e},{}", s.t, s.state.x, s.state.v, s.state.a, s.force, outputs.join(","))?;
    }
    file.flush()
}

/// Displacement (top) and interface force (bottom) against time, without text.
fn plot(path: &Path, run: &Run) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 1));
    let end = run.samples.last().map_or(1.0, |s| s.t);
    for (panel, (values, colour)) in panels.iter().zip([(run.displacements(), BLUE), (run.samples.iter().map(|s| s.force).collect(), RED)]) {
        let extent = values.iter().fold(f64::MIN_POSITIVE, |m: f64, v| m.max(v.abs()));
        let mut chart = ChartBuilder::on(panel).margin(10).build_cartesian_2d(0.0..end, -1.05 * extent..1.05 * extent)?;
        chart.configure_mesh().x_labels(0).y_labels(0).draw()?;
        chart.draw_series(LineSeries::new(run.times().into_iter().zip(values), &colour))?;
    }
    root.present()?;
    Ok(())
}

/// Frequency and damping ratio of each free decay beside the bare structure's analytic values:
/// omega_d = omega_n sqrt(1 - zeta^2), and the fitted ratio lambda / omega_d = zeta / sqrt(1 - zeta^2).
fn print_free_decay(structure: &Structure, runs: &[(&str, &Run)]) {
    let (omega_n, zeta) = (structure.natural_frequency(), structure.damping_ratio());
    let root = (1.0 - zeta * zeta).sqrt();
    println!("| run | f_d [Hz] | lambda / omega_d [%] |");
    println!("| --- | --- | --- |");
    println!("| bare structure, analytic | {:.5} | {:.5} |", omega_n * root / (2.0 * PI), 100.0 * zeta / root);
    for (name, run) in runs {
        match run.damped_frequency() {
            Some((omega, ratio)) => println!("| {name} | {:.5} | {:.5} |", omega / (2.0 * PI), 100.0 * ratio),
            None => println!("| {name} | no oscillation | |"),
        }
    }
}

/// Prints the FMU's own messages, which the fmi crate passes to `log` with the instance name as
/// target (an fmi2Discard's reason at Trace level).
struct FmuMessages;

impl log::Log for FmuMessages {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.target() == fmu_tank::INSTANCE_NAME
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            eprintln!("SloshingTank.fmu: {}", record.args());
        }
    }
    fn flush(&self) {}
}

static FMU_MESSAGES: FmuMessages = FmuMessages;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    log::set_logger(&FMU_MESSAGES).map_err(|e| e.to_string())?;
    log::set_max_level(log::LevelFilter::Trace);
    let options = Options::parse();
    let oscillator = Oscillator::new(options.structure(), options.forcing());
    let scheme = options.scheme();
    let mut tank = FmuTank::load(&options.fmu, &options.parameters, options.end_time)?;
    let output_names = coupling::Tank::output_names(&tank);
    let started = std::time::Instant::now();
    let coupled = coupling::run(&oscillator, &mut tank, options.x0, 0.0, options.step, options.end_time, scheme)?;
    println!("coupled run: {} steps of {} s in {:.1} s wall time", coupled.iterations.len(), options.step, started.elapsed().as_secs_f64());
    if let Some(error) = &coupled.stopped {
        println!("the coupled run stopped: {error}; the samples up to t = {} s are kept", coupled.samples.last().map_or(0.0, |s| s.t));
    }
    if let Scheme::Implicit(_) = scheme {
        println!("implicit coupling: {:.2} iterations per step on average, {} at most", coupled.mean_iterations(), coupled.max_iterations());
    }
    std::fs::create_dir_all(&options.out)?;
    write_csv(&options.out.join("coupled.csv"), &coupled, &output_names)?;
    plot(&options.out.join("coupled.png"), &coupled)?;
    println!("wrote {} and {}", options.out.join("coupled.csv").display(), options.out.join("coupled.png").display());
    if matches!(oscillator.forcing, Forcing::None) && options.x0 != 0.0 {
        let bare = coupling::run(&oscillator, &mut NoTank, options.x0, 0.0, options.step, options.end_time, Scheme::Explicit)?.completed()?;
        print_free_decay(&oscillator.structure, &[("bare structure, Newmark", &bare), ("with the tank", &coupled)]);
    }
    match coupled.stopped {
        Some(error) => Err(error.into()),
        None => Ok(()),
    }
}
