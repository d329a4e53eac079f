//! Speed against accuracy (issue 6, part 1): resolution ladders of the millimetre tank (first-mode
//! frequency and damping ratio in free decay, force amplitude in surge at omega_1 / 2) and of
//! the dam break, the sound-speed trade, and 2D against a coarse 3D tank. Prints the tables of
//! docs/accuracy.md and writes DIR/accuracy.png (error against wall time, log-log).
//!
//!     cargo run --release --example accuracy_study -- [--scene examples/scenes/capillary_sloshing.toml]
//!         [--along 25,50,100] [--dam-break 10,20,40] [--three-d-along 25] [--out DIR]
//!
//! The tank's default is the millimetre water tank with surface tension (L = 11.3 mm, h = L/2,
//! CSF, 90 degrees, free-slip walls), whose first mode is 10 Hz by capillary-gravity theory.

#[path = "support/figure.rs"]
mod figure;

use clap::Parser;
use figure::{Curve, Panel};
use plotters::style::{BLUE, RED, RGBColor};
use slosh::cosim::analysis;
use slosh::run::diagnostics::Diagnostics;
use slosh::run::standalone::{RunOptions, run};
use slosh::scene::{Motion, Scene};
use slosh::studies::reference;
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::dam_break_front;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Parser, Debug)]
struct Options {
    /// the tank of the free-decay and surge ladders (its dx is replaced)
    #[arg(long, default_value = "examples/scenes/capillary_sloshing.toml")]
    scene: PathBuf,
    /// particles along the default tank
    #[arg(long, value_delimiter = ',', default_value = "25,50,100")]
    along: Vec<usize>,
    /// particles across the dam-break column
    #[arg(long, value_delimiter = ',', default_value = "10,20,40")]
    dam_break: Vec<usize>,
    /// particles along the tank of the 2D-against-3D comparison
    #[arg(long, default_value_t = 25)]
    three_d_along: usize,
    #[arg(long, default_value = "out/accuracy_study")]
    out: PathBuf,
}

/// One run: its size, cost and error.
struct Row {
    label: String,
    liquid_particles: usize,
    steps: u64,
    wall_time: f64,
    error: f64,
    /// A second figure of the run (the damping ratio, the density error), printed beside it.
    extra: f64,
    /// max |rho/rho0 - 1| over the run.
    density_error: f64,
}

impl Row {
    fn particle_steps_per_second(&self) -> f64 {
        self.liquid_particles as f64 * self.steps as f64 / self.wall_time
    }
}

const G: f64 = 9.81;

/// omega_1 of the scene's tank by linear theory, with capillarity when a surface-tension model
/// is on.
fn first_mode(scene: &Scene) -> f64 {
    reference::sloshing_frequency(1, scene.tank.length, scene.fill.height, G, scene.resolve().sigma_over_rho)
}

fn density_error(rows: &[Diagnostics]) -> f64 {
    rows.iter().map(|d| d.max_density_deviation).fold(0.0, f64::max)
}

fn timed_run(scene: &Scene) -> (Vec<Diagnostics>, f64) {
    let started = Instant::now();
    let rows =
        run(scene, RunOptions { out_dir: None, on_output: Box::new(|_| {}) }).expect("the study's runs are stable");
    (rows, started.elapsed().as_secs_f64())
}

/// The study's tank with `along` particles along it.
fn tank(base: &Scene, dimension: usize, along: usize) -> Scene {
    let mut scene = base.clone();
    scene.dimension = dimension;
    scene.numerics.dx = scene.tank.length / along as f64;
    scene
}

/// Free decay from the first mode's shape, 4 periods: the frequency error against linear
/// theory, and the damping ratio (`extra`), read off the left probe.
fn free_decay(label: String, mut scene: Scene) -> Row {
    let period = 2.0 * PI / first_mode(&scene);
    scene.motion = Motion::FreeDecay { amplitude: 0.05 * scene.fill.height };
    scene.output.end_time = 4.0 * period;
    scene.output.interval = period / 50.0;
    let (rows, wall_time) = timed_run(&scene);
    let t: Vec<f64> = rows.iter().map(|d| d.time).collect();
    let probe: Vec<f64> = rows.iter().map(|d| d.probes[0]).collect();
    let (omega, zeta) = analysis::damped_frequency(&t, &probe).unwrap_or((f64::NAN, f64::NAN));
    let last = rows.last().expect("a run has rows");
    Row {
        label,
        liquid_particles: last.fluid_particles,
        steps: last.steps,
        wall_time,
        error: omega / first_mode(&scene) - 1.0,
        extra: zeta,
        density_error: density_error(&rows),
    }
}

/// Surge X = 0.05 h at omega_1 / 2, ramped in over a period, 4 periods: the force amplitude
/// against linear potential theory (`reference::surge_force_amplitude`).
fn surge(label: String, mut scene: Scene) -> Row {
    let omega = 0.5 * first_mode(&scene);
    let (period, amplitude) = (2.0 * PI / omega, 0.05 * scene.fill.height);
    scene.motion =
        Motion::Harmonic { amplitude, frequency: 1.0 / period, direction: [1.0, 0.0, 0.0], ramp_time: period };
    scene.output.end_time = 4.0 * period;
    scene.output.interval = period / 100.0;
    let (rows, wall_time) = timed_run(&scene);
    let t: Vec<f64> = rows.iter().map(|d| d.time).collect();
    let force: Vec<f64> = rows.iter().map(|d| d.instant.force.x).collect();
    let measured = analysis::amplitude_at(&t, &force, omega, period).unwrap_or(f64::NAN);
    let (expected, _) = reference::surge_force_amplitude(
        scene.tank.length,
        scene.fill.height,
        G,
        scene.resolve().sigma_over_rho,
        rows[0].fluid_mass,
        amplitude,
        omega,
    );
    let last = rows.last().expect("a run has rows");
    Row {
        label,
        liquid_particles: last.fluid_particles,
        steps: last.steps,
        wall_time,
        error: measured / expected - 1.0,
        extra: f64::NAN,
        density_error: density_error(&rows),
    }
}

/// The dam break with `across` particles across the column: the largest front deviation
/// from Martin & Moyce over 1 <= T <= 3.
fn dam_break(across: usize) -> Row {
    let mut scene = example_scene("dam_break");
    scene.numerics.dx = scene.fill.column_length.expect("a column") / across as f64;
    let started = Instant::now();
    let (points, steps) = dam_break_front(&scene).expect("the dam break is stable");
    let wall_time = started.elapsed().as_secs_f64();
    let error =
        points.iter().map(|(_, z, z_exp)| z / z_exp - 1.0).fold(0.0, |m: f64, e| if e.abs() > m.abs() { e } else { m });
    let liquid = (scene.fill.column_length.unwrap() / scene.numerics.dx).round()
        * (scene.fill.height / scene.numerics.dx).round();
    Row {
        label: format!("a/{across}"),
        liquid_particles: liquid as usize,
        steps,
        wall_time,
        error,
        extra: f64::NAN,
        density_error: f64::NAN,
    }
}

/// log2 of the ratio of successive errors: the observed order of convergence.
fn orders(rows: &[Row]) -> Vec<String> {
    std::iter::once(String::new())
        .chain(rows.windows(2).map(|w| format!("{:.2}", (w[0].error.abs() / w[1].error.abs()).log2())))
        .collect()
}

/// A table of runs; `ladder`: the rows refine one resolution, so the observed order is shown.
fn print_table(title: &str, error_name: &str, extra_name: Option<&str>, rows: &[Row], ladder: bool) {
    println!("### {title}\n");
    let extra_header = extra_name.map_or(String::new(), |n| format!(" {n} |"));
    println!(
        "| run | liquid particles | steps | wall time [s] | M particle-steps/s | {error_name} | observed order |{extra_header}"
    );
    println!("|{}", " --- |".repeat(6 + usize::from(extra_name.is_some()) + 1));
    let orders = if ladder { orders(rows) } else { vec![String::new(); rows.len()] };
    for (row, order) in rows.iter().zip(orders) {
        let extra = extra_name.map_or(String::new(), |_| format!(" {:.4} |", 100.0 * row.extra));
        println!(
            "| {} | {} | {} | {:.1} | {:.3} | {:+.3} % | {order} |{extra}",
            row.label,
            row.liquid_particles,
            row.steps,
            row.wall_time,
            1e-6 * row.particle_steps_per_second(),
            100.0 * row.error
        );
    }
    println!();
}

/// The coarsest run of the ladder whose frequency error is within each bar.
fn print_recommendation(rows: &[Row]) {
    println!("### Which resolution for which accuracy on the frequency\n");
    for bar in [0.05, 0.02, 0.01] {
        match rows.iter().find(|r| r.error.abs() <= bar) {
            Some(r) => println!(
                "- {:.0} %: {} ({} liquid particles, {} steps, {:.1} s)",
                100.0 * bar,
                r.label,
                r.liquid_particles,
                r.steps,
                r.wall_time
            ),
            None => println!("- {:.0} %: not reached by this ladder", 100.0 * bar),
        }
    }
    println!();
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    figure::register_system_font()?;
    let options = Options::parse();
    let base = Scene::from_file(&options.scene)?;
    let frequency: Vec<Row> = options.along.iter().map(|&n| free_decay(format!("L/{n}"), tank(&base, 2, n))).collect();
    print_table(
        "Millimetre tank, 2D: first-mode frequency in free decay",
        "frequency error",
        Some("damping ratio [%]"),
        &frequency,
        true,
    );
    print_recommendation(&frequency);
    let surge_rows: Vec<Row> = options.along.iter().map(|&n| surge(format!("L/{n}"), tank(&base, 2, n))).collect();
    print_table("Millimetre tank, 2D: force amplitude in surge at omega_1 / 2", "force error", None, &surge_rows, true);
    let dam: Vec<Row> = options.dam_break.iter().map(|&n| dam_break(n)).collect();
    print_table("Dam break: largest front deviation from Martin & Moyce, 1 <= T <= 3", "front error", None, &dam, true);
    let middle = options.along[options.along.len() / 2];
    let sound: Vec<Row> = [20.0, 10.0, 5.0]
        .iter()
        .map(|&factor| {
            let mut scene = tank(&base, 2, middle);
            scene.fluid.mach_factor = factor;
            let row = free_decay(format!("Mach {:.2}, L/{middle}", 1.0 / factor), scene);
            Row { extra: row.density_error, ..row }
        })
        .collect();
    print_table(
        "Sound speed: time step against density error (free decay)",
        "frequency error",
        Some("max \\|rho/rho0 - 1\\| [%]"),
        &sound,
        false,
    );
    let along = options.three_d_along;
    let dimensions = vec![
        free_decay(format!("2D, L/{along}"), tank(&base, 2, along)),
        free_decay(format!("3D, L/{along}"), tank(&base, 3, along)),
    ];
    print_table("2D against 3D (free decay)", "frequency error", Some("damping ratio [%]"), &dimensions, false);
    std::fs::create_dir_all(&options.out)?;
    plot(
        &options.out.join("accuracy.png"),
        &[
            (&frequency, "tank frequency", BLUE),
            (&surge_rows, "surge force", RGBColor(0, 150, 0)),
            (&dam, "dam-break front", RED),
        ],
    )?;
    println!("wrote {}", options.out.join("accuracy.png").display());
    Ok(())
}

/// log10 |error| against log10 wall time, one curve per ladder.
fn plot(path: &std::path::Path, ladders: &[(&Vec<Row>, &str, RGBColor)]) -> Result<(), Box<dyn std::error::Error>> {
    let curves = ladders
        .iter()
        .map(|(rows, label, colour)| Curve {
            points: rows.iter().map(|r| (r.wall_time.log10(), r.error.abs().log10())).collect(),
            colour: *colour,
            label,
            lines: true,
            markers: true,
        })
        .collect();
    figure::draw(
        path,
        "Error against wall time (2 cores)",
        &[Panel { x_label: "log10 wall time [s]", y_label: "log10 |relative error|", curves }],
    )
}
