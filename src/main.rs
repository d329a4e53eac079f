//! The `slosh` command line: run a scene, benchmark the solver, or package the FMU.

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use slosh::run::standalone::{RunOptions, run};
use slosh::scene::{Scene, VectorCode};
use slosh::solver::instructions::Instructions;
use std::path::{Path, PathBuf};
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
        /// Override output.end_time [s].
        #[arg(long)]
        end_time: Option<f64>,
    },
    /// Time the solver on a 2D dam break (about 20k particles), the FMU's default tank (800
    /// liquid particles), the dam break at 1.5k particles and a 3D tank (about 100k) and print a
    /// markdown table of particle-steps and neighbour interactions per second.
    Bench {
        /// Thread counts to measure.
        #[arg(long, value_delimiter = ',', default_values_t = [1, 2])]
        threads: Vec<usize>,
        /// Steps per timed run.
        #[arg(long, default_value_t = 20)]
        steps: u64,
        /// Timed runs per row; the table gives their median.
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Untimed steps before the timed runs, so that they time the flow as it runs rather than
        /// the lattice as built, whose branches the CPU predicts well (docs/performance.md,
        /// change 12).
        #[arg(long, value_name = "STEPS", default_value_t = 0)]
        warm_up: u64,
        /// Leave out the 3D tank.
        #[arg(long)]
        only_2d: bool,
        /// Override h/dx in every case (DualSPHysics' dam break: 1.414).
        #[arg(long)]
        h_over_dx: Option<f64>,
        /// Also time the 2D case without each term in turn (the cost of each term).
        #[arg(long)]
        terms: bool,
        /// Save the measurements to FILE (TOML), for a later --baseline.
        #[arg(long, value_name = "FILE")]
        save: Option<PathBuf>,
        /// Compare with the measurements saved in FILE: each row's speed-up, the baseline's
        /// time per step over this run's (measure both on one machine, in one session).
        #[arg(long, value_name = "FILE")]
        baseline: Option<PathBuf>,
        /// Run the pair loops on the baseline x86-64 instructions (numerics.vector_code =
        /// "off") instead of the widest vector instructions the CPU offers.
        #[arg(long)]
        no_vector_code: bool,
    },
    /// Package SloshingTank.fmu (FMI 2.0 Co-Simulation) from the libslosh.so built beside this
    /// executable (`cargo build --release` builds both).
    Fmu {
        #[arg(long, default_value = "target/fmu/SloshingTank.fmu")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run { scene, out, threads, end_time } => run_command(&scene, out, threads, end_time),
        Command::Bench {
            threads,
            steps,
            repeats,
            warm_up,
            only_2d,
            h_over_dx,
            terms,
            save,
            baseline,
            no_vector_code,
        } => {
            let vector_code = if no_vector_code { VectorCode::Off } else { VectorCode::Auto };
            bench_command(
                &threads,
                steps,
                repeats,
                warm_up,
                &slosh::run::bench::Selection { only_2d, h_over_dx, terms, vector_code },
                save.as_deref(),
                baseline.as_deref(),
            )
        }
        Command::Fmu { out } => fmu_command(&out),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("slosh: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run_command(path: &Path, out: PathBuf, threads: Option<usize>, end_time: Option<f64>) -> Result<(), String> {
    let mut scene = Scene::from_file(path).map_err(|e| e.to_string())?;
    if let Some(t) = threads {
        scene.numerics.threads = t;
    }
    if let Some(t) = end_time {
        scene.output.end_time = t;
        scene.validate().map_err(|e| e.to_string())?;
    }
    eprintln!(
        "slosh: {}D, dx = {} m, h = {} m, c0 = {} m/s{}, pair loops on {}",
        scene.dimension,
        scene.numerics.dx,
        scene.resolve().smoothing_length,
        scene.resolve().sound_speed,
        if scene.fluid.sound_speed.is_none() { " (Mach rule)" } else { "" },
        Instructions::choose(scene.numerics.vector_code).name()
    );
    for line in scene.report() {
        eprintln!("slosh: {line}");
    }
    let end = scene.output.end_time;
    let bar = ProgressBar::new(1_000_000);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} t = {msg} s  [{elapsed_precise} elapsed, ETA {eta}]")
            .expect("valid template"),
    );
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

fn fmu_command(out: &std::path::Path) -> Result<(), String> {
    use slosh::fmi::package;
    let library = package::library_next_to_executable().map_err(|e| e.to_string())?;
    package::write_fmu(out, &library).map_err(|e| e.to_string())?;
    eprintln!("slosh: wrote {} with {}", out.display(), library.display());
    Ok(())
}

fn bench_command(
    threads: &[usize],
    steps: u64,
    repeats: usize,
    warm_up: u64,
    selection: &slosh::run::bench::Selection,
    save: Option<&Path>,
    baseline: Option<&Path>,
) -> Result<(), String> {
    use slosh::run::bench;
    let baseline = baseline.map(bench::load).transpose()?;
    // on stderr, like the run's log: stdout is the markdown table
    eprintln!("slosh: pair loops on {}", Instructions::choose(selection.vector_code).name());
    let compared = if baseline.is_some() { " speed-up vs baseline |" } else { "" };
    let rule = if baseline.is_some() { " --- |" } else { "" };
    println!(
        "| case | threads | fluid | walls | ms/step | M particle-steps/s | M interactions/s | bytes/particle |{compared}"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |{rule}");
    let mut measurements = Vec::new();
    for case in bench::cases(selection) {
        for &t in threads {
            let m = bench::measure(&case, t, steps, repeats, warm_up);
            let ratio = match (&baseline, baseline.as_ref().and_then(|b| bench::speedup(&m, b))) {
                (None, _) => String::new(),
                (Some(_), Some(ratio)) => format!(" {ratio:.3} |"),
                (Some(_), None) => " not in the baseline |".into(),
            };
            println!(
                "| {} | {} | {} | {} | {:.2} | {:.3} | {:.1} | {:.0} |{ratio}",
                m.case,
                m.threads,
                m.fluid,
                m.walls,
                1e3 * m.seconds_per_step,
                1e-6 * m.particle_steps_per_second(),
                1e-6 * m.interactions_per_second(),
                m.bytes_per_particle
            );
            measurements.push(m);
        }
    }
    match save {
        Some(path) => bench::save(path, &measurements),
        None => Ok(()),
    }
}
