//! The `slosh` command line: run a scene, or benchmark the solver.

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use slosh::run::{RunOptions, run};
use slosh::scene::Scene;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "slosh", version, about = "SPH model of a small sloshing tank")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scene and write DIR/timeseries.csv (and VTK snapshots when output.vtk_interval > 0).
    Run {
        scene: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Override numerics.threads.
        #[arg(long)]
        threads: Option<usize>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run { scene, out, threads } => run_command(&scene, out, threads),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("slosh: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run_command(path: &PathBuf, out: PathBuf, threads: Option<usize>) -> Result<(), String> {
    let mut scene = Scene::from_file(path).map_err(|e| e.to_string())?;
    if let Some(t) = threads {
        scene.numerics.threads = t;
    }
    eprintln!(
        "slosh: {}D, dx = {} m, h = {} m, c0 = {} m/s{}",
        scene.dimension,
        scene.numerics.dx,
        scene.smoothing_length(),
        scene.sound_speed(),
        if scene.fluid.sound_speed.is_none() { " (Mach rule)" } else { "" }
    );
    let end = scene.output.end_time;
    let bar = ProgressBar::new(1_000_000);
    bar.set_style(ProgressStyle::with_template("{bar:40} t = {msg} s  [{elapsed_precise} elapsed, ETA {eta}]").expect("valid template"));
    let progress = bar.clone();
    let options = RunOptions {
        out_dir: Some(out.clone()),
        on_output: Box::new(move |d| {
            progress.set_position((d.time / end.max(f64::MIN_POSITIVE) * 1e6) as u64);
            progress.set_message(format!("{:.4}", d.time));
        }),
    };
    let started = std::time::Instant::now();
    let rows = run(&scene, options).map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let last = rows.last().expect("a run has at least the initial row");
    eprintln!(
        "slosh: {} fluid particles, {} steps in {:.2} s wall time; wrote {}",
        last.fluid_particles,
        last.steps,
        started.elapsed().as_secs_f64(),
        out.join("timeseries.csv").display()
    );
    Ok(())
}
