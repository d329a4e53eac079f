//! The reference importer of issue 4: an FMI 2.0 master that mounts a packaged SloshingTank.fmu
//! on the single-degree-of-freedom structure of `slosh::cosim::oscillator` and couples the two.
//!
//!     cargo build --release && target/release/slosh fmu --out target/fmu/SloshingTank.fmu
//!     cargo run --release --example oscillator -- [--fmu PATH] [--param NAME=VALUE ...]
//!         [--dof translation|rotation] [--mass M] [--stiffness K] [--damping-ratio ZETA] [--c2 C2]
//!         [--pendulum MGL]
//!         [--forcing none|force|base --amplitude A --frequency HZ]
//!         [--step H] [--scheme explicit|implicit [--input hold|ramp]] [--interface-force NAME]
//!         [--end-time T] [--x0 X0] [--out DIR]
//!         [--sweep F_START:F_END:COUNT]
//!
//! Without options: the seed's structure (M = 0.275 kg, K = 1100 N/m, 0.3 % damping) carrying
//! the default tank, free decay from x0 = 1 mm for 1 s. Writes DIR/coupled.csv and
//! DIR/coupled.png (top: displacement with and without the liquid, bottom: the interface force,
//! against time) and, for a free decay, prints the frequency and damping ratio of the coupled
//! and of the bare structure.
//!
//! With --dof rotation the structure pitches the tank about its pivot `tank.reference_point`
//! (issue 14): I phi'' + c phi' + k phi + m g l sin(phi) = M_sph + M_ext, --mass being I
//! [kg m^2], --stiffness k [N m/rad], --pendulum m g l [N m], --x0 phi_0 [rad] and the load
//! `moment.y`. Without --mass and --stiffness, I is ten times the frozen liquid's inertia about
//! the pivot and k tunes the structure to the first mode (`PitchedLayer::tuned_stiffness`); for
//! a free decay about (L/2, p_z) of a gravity-only tank the pitch's equivalent model (eq. 86) is
//! printed beside the fit.
//!
//! With --sweep (and a harmonic --forcing): a stepped sine at COUNT frequencies from F_START to
//! F_END Hz, each a fresh FMU and a run of --end-time from the bare structure's steady state
//! (or, with --from-rest, from rest), the amplitude fitted over the second half; writes
//! DIR/sweep.csv and DIR/sweep.png (amplitude against frequency, with the tank, bare, and with
//! the liquid frozen).

#[path = "support/figure.rs"]
mod figure;
#[path = "support/options.rs"]
mod options;

use clap::{Parser, ValueEnum};
use figure::{Curve, Panel};
use plotters::style::{BLACK, BLUE, RED, RGBColor};
use slosh::cosim::analysis;
use slosh::cosim::coupling::{self, CoupledTank, CouplingError, Implicit, Input, NoTank, Run, Scheme};
use slosh::cosim::fmu_tank::{self, Dof, FmuTank};
use slosh::cosim::frequency_response::{self, ResponsePoint, Sweep};
use slosh::cosim::oscillator::{Forcing, Oscillator, Structure};
use slosh::studies::reference::{self, PitchedLayer};
use std::f64::consts::PI;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, ValueEnum)]
enum CouplingScheme {
    Explicit,
    Implicit,
}

/// What an implicit step gives the tank (`coupling::Input`).
#[derive(Clone, Copy, Debug, ValueEnum)]
enum InputKind {
    /// the end-of-step acceleration, held: second order with force.x
    Hold,
    /// a ramp from a(t) to a(t + h) (fmi2SetRealInputDerivatives): second order with
    /// force_instant.x
    Ramp,
}

/// The structure's coordinate (`fmu_tank::Dof`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum DofKind {
    /// x along the tank's x axis, driven by force.x
    Translation,
    /// the pitch about the tank's y axis through tank.reference_point, driven by moment.y
    Rotation,
}

impl DofKind {
    fn dof(self) -> Dof {
        match self {
            DofKind::Translation => Dof::Translation,
            DofKind::Rotation => Dof::Rotation,
        }
    }

    /// The plotted displacement and load: (label, unit, scale from SI).
    fn axes(self) -> [(&'static str, &'static str, f64); 2] {
        match self {
            DofKind::Translation => [("x", "mm", 1e3), ("F_sph", "mN", 1e3)],
            DofKind::Rotation => [("phi", "mrad", 1e3), ("M_sph", "uN m", 1e6)],
        }
    }

    /// The load's step mean and its value at the communication point.
    fn loads(self) -> [&'static str; 2] {
        match self {
            DofKind::Translation => ["force.x", "force_instant.x"],
            DofKind::Rotation => ["moment.y", "moment_instant.y"],
        }
    }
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
    #[arg(long = "param", value_parser = options::parse_parameter)]
    parameters: Vec<(String, f64)>,
    /// the structure's coordinate
    #[arg(long, value_enum, default_value = "translation")]
    dof: DofKind,
    /// M [kg], or I [kg m^2] with --dof rotation (default: the seed's, or tuned)
    #[arg(long)]
    mass: Option<f64>,
    /// K [N/m], or k [N m/rad] with --dof rotation (default: the seed's, or tuned)
    #[arg(long)]
    stiffness: Option<f64>,
    /// --dof rotation: m g l [N m] of a structure hung as a pendulum, the moment m g l sin(phi)
    /// (negative for its mass above the pivot)
    #[arg(long, default_value_t = 0.0)]
    pendulum: f64,
    /// zeta, C1 = 2 zeta sqrt(K M) (default: the seed's)
    #[arg(long)]
    damping_ratio: Option<f64>,
    /// C2 [N s^2/m^2] (or N m s^2 with --dof rotation) of C2 |x'| x'
    #[arg(long, default_value_t = 0.0)]
    c2: f64,
    #[arg(long, value_enum, default_value = "none")]
    forcing: ForcingKind,
    /// forcing amplitude: N (N m with --dof rotation) for force, m (rad) for base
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
    /// implicit coupling: the tank's input over a step
    #[arg(long, value_enum, default_value = "hold")]
    input: InputKind,
    #[arg(long, default_value_t = 1.0)]
    end_time: f64,
    /// initial displacement [m], or angle [rad] with --dof rotation
    #[arg(long, default_value_t = 1e-3)]
    x0: f64,
    #[arg(long, default_value = "out/oscillator")]
    out: PathBuf,
    /// the FMU output that drives the structure (default: the dof's step mean, force.x or
    /// moment.y), e.g. force_instant.x, the force at the communication point
    #[arg(long)]
    interface_force: Option<String>,
    /// stepped-sine sweep F_START:F_END:COUNT [Hz], with a harmonic --forcing
    #[arg(long, value_parser = parse_sweep)]
    sweep: Option<(f64, f64, usize)>,
    /// sweep: start each frequency from rest instead of on the bare structure's steady response
    #[arg(long)]
    from_rest: bool,
    /// free decay: also fit two damped modes (matrix pencil) and print the 2-DOF equivalent
    /// mechanical model's frequencies (linear sloshing theory, g = 9.81 m/s^2, with capillarity
    /// when the FMU's surface-tension model is on) beside them
    #[arg(long)]
    two_modes: bool,
}

fn parse_sweep(text: &str) -> Result<(f64, f64, usize), String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [start, end, count] = parts.as_slice() else {
        return Err(format!("{text}: expected F_START:F_END:COUNT"));
    };
    let number = |s: &str| s.trim().parse::<f64>().map_err(|e| format!("{text}: {e}"));
    let count = count.trim().parse::<usize>().map_err(|e| format!("{text}: {e}"))?;
    let (start, end) = (number(start)?, number(end)?);
    if !(start > 0.0 && end >= start && count >= 1) {
        return Err(format!("{text}: expected 0 < F_START <= F_END and COUNT >= 1"));
    }
    Ok((start, end, count))
}

impl Options {
    /// The structure, its mass and stiffness defaulting to `default` = (M, K).
    fn structure_or(&self, default: (f64, f64)) -> Structure {
        let seed = Structure::seed();
        Structure::from_damping_ratio(
            self.mass.unwrap_or(default.0),
            self.stiffness.unwrap_or(default.1),
            self.damping_ratio.unwrap_or(seed.damping_ratio()),
            self.c2,
        )
        .with_pendulum(self.pendulum)
    }

    fn structure(&self) -> Structure {
        let seed = Structure::seed();
        self.structure_or((seed.mass, seed.stiffness))
    }

    /// The FMU, riding the structure's coordinate, driven by the chosen output.
    fn load_tank(&self) -> Result<FmuTank, CouplingError> {
        let tank = FmuTank::load(&self.fmu, &self.parameters, self.end_time)?.with_dof(self.dof.dof())?;
        match &self.interface_force {
            Some(name) => tank.with_interface_force(name),
            None => Ok(tank),
        }
    }

    fn forcing(&self) -> Forcing {
        self.forcing_at(self.frequency)
    }

    fn forcing_at(&self, frequency: f64) -> Forcing {
        let (amplitude, angular_frequency) = (self.amplitude, 2.0 * PI * frequency);
        match self.forcing {
            ForcingKind::None => Forcing::None,
            ForcingKind::Force => Forcing::HarmonicForce { amplitude, angular_frequency },
            ForcingKind::Base => Forcing::HarmonicBase { amplitude, angular_frequency },
        }
    }

    fn scheme(&self) -> Scheme {
        match self.scheme {
            CouplingScheme::Explicit => Scheme::Explicit,
            CouplingScheme::Implicit => Scheme::Implicit(Implicit {
                relative_tolerance: self.tolerance,
                max_iterations: self.max_iterations,
                input: match self.input {
                    InputKind::Hold => Input::Hold,
                    InputKind::Ramp => Input::Ramp,
                },
                ..Implicit::default()
            }),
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

const GREY: RGBColor = RGBColor(150, 150, 150);

fn curve<'a>(run: &Run, value: impl Fn(&coupling::Sample) -> f64, colour: RGBColor, label: &'a str) -> Curve<'a> {
    Curve { points: run.samples.iter().map(|s| (s.t, value(s))).collect(), colour, label, lines: true, markers: false }
}

/// Displacement with (and, when given, without) the liquid, top, and the interface load,
/// bottom, against time.
fn plot_run(
    path: &Path,
    title: &str,
    dof: DofKind,
    coupled: &Run,
    bare: Option<&Run>,
) -> Result<(), Box<dyn std::error::Error>> {
    let [(x_name, x_unit, x_scale), (load_name, load_unit, load_scale)] = dof.axes();
    let mut displacement: Vec<Curve> =
        bare.map(|run| curve(run, |s| x_scale * s.state.x, GREY, "bare structure")).into_iter().collect();
    displacement.push(curve(coupled, |s| x_scale * s.state.x, BLUE, "with the tank"));
    let load = vec![curve(coupled, |s| load_scale * s.force, RED, "")];
    let (x_label, load_label) = (format!("{x_name} [{x_unit}]"), format!("{load_name} [{load_unit}]"));
    figure::draw(
        path,
        title,
        &[
            Panel { x_label: "t [s]", y_label: &x_label, curves: displacement },
            Panel { x_label: "t [s]", y_label: &load_label, curves: load },
        ],
    )
}

/// Amplitude against frequency: the coupled runs' points beside the analytic curves of the bare
/// structure and of the structure with the liquid frozen (its mass added to M).
fn plot_sweep(
    path: &Path,
    title: &str,
    points: &[ResponsePoint],
    bare: &[(f64, f64)],
    frozen: &[(f64, f64)],
) -> Result<(), Box<dyn std::error::Error>> {
    let hz = |omega: f64| omega / (2.0 * PI);
    let coupled = points.iter().filter_map(|p| Some((hz(p.angular_frequency), 1e3 * p.amplitude?))).collect();
    let millimetres = |curve: &[(f64, f64)]| curve.iter().map(|&(f, x)| (f, 1e3 * x)).collect();
    let curves = vec![
        Curve {
            points: millimetres(bare),
            colour: GREY,
            label: "bare structure (analytic)",
            lines: true,
            markers: false,
        },
        Curve {
            points: millimetres(frozen),
            colour: BLACK,
            label: "liquid frozen, M + m_liq (analytic)",
            lines: true,
            markers: false,
        },
        Curve { points: coupled, colour: BLUE, label: "with the tank (SPH)", lines: true, markers: true },
    ];
    figure::draw(path, title, &[Panel { x_label: "forcing frequency [Hz]", y_label: "amplitude of x [mm]", curves }])
}

fn write_sweep_csv(path: &Path, points: &[ResponsePoint]) -> std::io::Result<()> {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(file, "frequency_hz,amplitude_m,bare_amplitude_m,stopped")?;
    for p in points {
        let amplitude = p.amplitude.map_or(String::new(), |a| format!("{a:e}"));
        let stopped = p.stopped.as_ref().map_or(String::new(), |e| format!("\"{e}\""));
        writeln!(file, "{},{amplitude},{:e},{stopped}", p.angular_frequency / (2.0 * PI), p.bare_amplitude)?;
    }
    file.flush()
}

/// The stepped-sine sweep of --sweep: one fresh FMU per frequency.
fn run_sweep(options: &Options, (start, end, count): (f64, f64, usize)) -> Result<(), Box<dyn std::error::Error>> {
    if matches!(options.forcing, ForcingKind::None) {
        return Err("--sweep needs --forcing force or base and an --amplitude".into());
    }
    let frequency = |k: usize, n: usize| {
        if n > 1 { start + (end - start) * k as f64 / (n - 1) as f64 } else { start }
    };
    let oscillators: Vec<Oscillator> =
        (0..count).map(|k| Oscillator::new(options.structure(), options.forcing_at(frequency(k, count)))).collect();
    let mut new_tank = || -> Result<Box<dyn CoupledTank>, CouplingError> { Ok(Box::new(options.load_tank()?)) };
    let settings = Sweep {
        step: options.step,
        end_time: options.end_time,
        settle_fraction: 0.5,
        scheme: options.scheme(),
        start_on_steady_state: !options.from_rest,
    };
    let started = std::time::Instant::now();
    let points = frequency_response::sweep(&oscillators, &mut new_tank, &settings)?;
    println!(
        "sweep: {count} frequencies, {} s each, in {:.1} s wall time",
        options.end_time,
        started.elapsed().as_secs_f64()
    );
    println!("| f [Hz] | amplitude with the tank [mm] | bare, analytic [mm] |");
    println!("| --- | --- | --- |");
    for p in &points {
        let amplitude = p.amplitude.map_or_else(
            || format!("stopped: {}", p.stopped.as_ref().map_or(String::new(), |e| e.to_string())),
            |a| format!("{:.5}", 1e3 * a),
        );
        println!("| {:.4} | {amplitude} | {:.5} |", p.angular_frequency / (2.0 * PI), 1e3 * p.bare_amplitude);
    }
    let liquid_mass = FmuTank::load(&options.fmu, &options.parameters, options.end_time)?.liquid_mass()?;
    let frozen = Structure { mass: options.structure().mass + liquid_mass, ..options.structure() };
    let dense = 400;
    let analytic = |structure: Structure| -> Vec<(f64, f64)> {
        (0..dense)
            .filter_map(|k| {
                let f = frequency(k, dense);
                Oscillator::new(structure, options.forcing_at(f))
                    .steady_response()
                    .map(|(_, amplitude, _)| (f, amplitude))
            })
            .collect()
    };
    std::fs::create_dir_all(&options.out)?;
    write_sweep_csv(&options.out.join("sweep.csv"), &points)?;
    plot_sweep(
        &options.out.join("sweep.png"),
        "Frequency response of the structure carrying SloshingTank.fmu",
        &points,
        &analytic(options.structure()),
        &analytic(frozen),
    )?;
    println!("wrote {} and {}", options.out.join("sweep.csv").display(), options.out.join("sweep.png").display());
    Ok(())
}

/// Where docs/coupling.md splits the force's spectrum: the sloshing modes lie below, the
/// liquid's acoustic ringing (about c0 / L = 200 Hz in the default tank) above.
const ACOUSTIC_SPLIT_HZ: f64 = 40.0;

/// The rms of the recorded loads (the step's mean and the instant's) below and above
/// `ACOUSTIC_SPLIT_HZ`, over the samples after t = 0.
fn print_load_bands(run: &Run, output_names: &[String], step: f64, dof: DofKind) {
    let [_, (_, unit, scale)] = dof.axes();
    for name in dof.loads() {
        let Some(k) = output_names.iter().position(|n| n == name) else { continue };
        let load: Vec<f64> = run.samples.iter().skip(1).map(|s| s.outputs[k]).collect();
        if load.len() < 2 {
            continue;
        }
        let (below, above) = analysis::band_rms(&load, step, ACOUSTIC_SPLIT_HZ);
        println!(
            "{name}: rms {:.4} {unit} below {ACOUSTIC_SPLIT_HZ} Hz, {:.4} {unit} above",
            scale * below,
            scale * above
        );
    }
}

/// Frequency and damping ratio of each free decay beside the bare structure's analytic values
/// and the equivalent model's two modes (`TankModel::modes`): omega_d = omega_n sqrt(1 - zeta^2),
/// and the fitted ratio lambda / omega_d = zeta / sqrt(1 - zeta^2). With `two_modes`, the coupled
/// run's two modes by the matrix pencil method.
fn print_free_decay(
    structure: &Structure,
    runs: &[(&str, &Run)],
    model: Result<(String, [(f64, f64); 2]), String>,
    two_modes: Option<&Run>,
) {
    let damped = |(omega, zeta): (f64, f64)| {
        let root = (1.0 - zeta * zeta).sqrt();
        (omega * root / (2.0 * PI), 100.0 * zeta / root)
    };
    println!("| run | f_d [Hz] | lambda / omega_d [%] |");
    println!("| --- | --- | --- |");
    let (f, ratio) = damped((structure.natural_frequency(), structure.damping_ratio()));
    println!("| bare structure, analytic | {f:.5} | {ratio:.5} |");
    for (name, run) in runs {
        match run.damped_frequency() {
            Some((omega, ratio)) => println!("| {name} | {:.5} | {:.5} |", omega / (2.0 * PI), 100.0 * ratio),
            None => println!("| {name} | no oscillation | |"),
        }
    }
    if let Some(run) = two_modes {
        let step = run.samples.get(1).map_or(0.0, |s| s.t);
        let modes = analysis::damped_modes(&run.displacements(), step, 2).unwrap_or_default();
        for (k, (omega, ratio)) in modes.iter().enumerate() {
            println!(
                "| with the tank, mode {} (matrix pencil) | {:.5} | {:.5} |",
                k + 1,
                omega / (2.0 * PI),
                100.0 * ratio
            );
        }
    }
    match model {
        Ok((name, modes)) => {
            let ((f_1, ratio_1), (f_2, ratio_2)) = (damped(modes[0]), damped(modes[1]));
            println!("| {name}, modes 1 and 2 | {f_1:.5}, {f_2:.5} | {ratio_1:.5}, {ratio_2:.5} |");
        }
        Err(why) => println!("(no equivalent model: {why})"),
    }
}

/// What linear sloshing theory needs of the tank.
#[derive(Clone, Copy)]
struct TankModel {
    liquid_mass: f64,
    length: f64,
    depth: f64,
    /// rho W: the density times the 2D slice's breadth
    density_width: f64,
    /// the pivot's x and z
    pivot: (f64, f64),
    sigma_over_rho: f64,
    /// The first-mode damping ratio the running physical terms give in theory, and the part of
    /// it from the walls' Stokes layers.
    damping_ratio: f64,
    wall_damping_ratio: f64,
}

/// Modes the potential's series keeps in the pitch model (eq. 85 converges to 1e-6 by 200).
const PITCH_MODES: usize = 40;

impl TankModel {
    fn of(tank: &mut FmuTank, parameters: &[(String, f64)]) -> Result<Self, CouplingError> {
        let scene = fmu_tank::scene_of(parameters)?;
        let resolved = scene.resolve();
        Ok(Self {
            liquid_mass: tank.liquid_mass()?,
            length: tank.real("tank.length")?,
            depth: tank.real("fill.height")?,
            density_width: tank.real("fluid.density")? * tank.real("tank.width")?,
            pivot: (tank.real("tank.reference_point.x")?, tank.real("tank.reference_point.z")?),
            sigma_over_rho: tank.sigma_over_rho()?,
            damping_ratio: resolved.physical_damping_ratio(&scene),
            wall_damping_ratio: resolved.wall_damping_ratio(&scene),
        })
    }

    fn pitched_layer(&self) -> PitchedLayer {
        PitchedLayer::new(self.length, self.depth, self.pivot.1, 9.81, PITCH_MODES)
    }

    /// The rotational structure's default (I, k): ten times the frozen liquid's inertia about
    /// the pivot, tuned to the first mode (gravity-only theory).
    fn tuned_pitch(&self) -> (f64, f64) {
        let inertia = 10.0 * reference::frozen_pitch_inertia(self.liquid_mass, self.length, self.depth, self.pivot.1);
        (inertia, self.pitched_layer().tuned_stiffness(inertia, self.density_width))
    }

    /// The equivalent mechanical model's two modes (omega_n, zeta) for the structure, the
    /// sloshing mode with the theory's damping and the walls' frequency drop: the 2-DOF model
    /// of linear sloshing theory for a translation, eq. 86 for a pitch about (L/2, p_z) of a
    /// gravity-only tank. Its name, or why there is none.
    fn modes(&self, dof: DofKind, structure: &Structure) -> Result<(String, [(f64, f64); 2]), String> {
        let damping = (self.damping_ratio, self.wall_damping_ratio);
        match dof {
            DofKind::Translation => {
                let sloshing_mass = self.liquid_mass * reference::sloshing_mass_fraction(1, self.length, self.depth);
                let omega_1 = reference::sloshing_frequency(1, self.length, self.depth, 9.81, self.sigma_over_rho);
                let modes = reference::tuned_damper_modes(
                    (structure.mass, structure.stiffness, structure.linear_damping),
                    self.liquid_mass,
                    sloshing_mass,
                    omega_1,
                    damping,
                );
                let name = format!(
                    "2-DOF equivalent model (f_1 = {:.4} Hz, m_1 = {sloshing_mass:.4e} kg, the theory's zeta_1 = {:.3} %)",
                    omega_1 * (1.0 - self.wall_damping_ratio) / (2.0 * PI),
                    100.0 * self.damping_ratio
                );
                Ok((name, modes))
            }
            DofKind::Rotation => {
                if self.sigma_over_rho != 0.0 {
                    return Err("the pitch model (eq. 85) is gravity-only; set surface_tension.model=0".into());
                }
                if (self.pivot.0 - 0.5 * self.length).abs() > 1e-9 * self.length {
                    return Err("the pitch model (eq. 85) takes a pivot at x = L/2".into());
                }
                let modes = reference::pitched_damper_modes(
                    (structure.mass, structure.small_stiffness(), structure.linear_damping),
                    &self.pitched_layer(),
                    self.density_width,
                    damping,
                );
                let name = format!(
                    "pitch equivalent model (eq. 86, pivot {:.3} mm above the floor, the theory's zeta_1 = {:.3} %)",
                    1e3 * self.pivot.1,
                    100.0 * self.damping_ratio
                );
                Ok((name, modes))
            }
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
    figure::register_system_font()?;
    let options = Options::parse();
    if let Some(sweep) = options.sweep {
        if options.dof == DofKind::Rotation {
            return Err("--sweep drives a translating structure only".into());
        }
        return run_sweep(&options, sweep);
    }
    let scheme = options.scheme();
    let mut tank = options.load_tank()?;
    let output_names = coupling::CoupledTank::output_names(&tank);
    let model = TankModel::of(&mut tank, &options.parameters)?;
    let structure = match options.dof {
        DofKind::Translation => options.structure(),
        DofKind::Rotation => {
            let (inertia, stiffness) = model.tuned_pitch();
            options.structure_or((inertia, stiffness - options.pendulum))
        }
    };
    let oscillator = Oscillator::new(structure, options.forcing());
    match options.dof {
        DofKind::Translation => {
            println!("liquid mass {:e} kg, m_liq / M = {:e}", model.liquid_mass, model.liquid_mass / structure.mass)
        }
        DofKind::Rotation => println!(
            "I = {:e} kg m^2, k = {:e} N m/rad, m g l = {:e} N m; the liquid frozen: {:e} kg m^2 about the pivot",
            structure.mass,
            structure.stiffness,
            structure.pendulum,
            reference::frozen_pitch_inertia(model.liquid_mass, model.length, model.depth, model.pivot.1)
        ),
    }
    let started = std::time::Instant::now();
    let coupled = coupling::run(&oscillator, &mut tank, options.x0, 0.0, options.step, options.end_time, scheme)?;
    println!(
        "coupled run: {} steps of {} s in {:.1} s wall time",
        coupled.iterations.len(),
        options.step,
        started.elapsed().as_secs_f64()
    );
    if let Some(error) = &coupled.stopped {
        println!(
            "the coupled run stopped: {error}; the samples up to t = {} s are kept",
            coupled.samples.last().map_or(0.0, |s| s.t)
        );
    }
    if let Scheme::Implicit(_) = scheme {
        println!(
            "implicit coupling: {:.2} iterations per step on average, {} at most",
            coupled.mean_iterations(),
            coupled.max_iterations()
        );
    }
    let bare =
        coupling::run(&oscillator, &mut NoTank, options.x0, 0.0, options.step, options.end_time, Scheme::Explicit)?
            .completed()?;
    std::fs::create_dir_all(&options.out)?;
    write_csv(&options.out.join("coupled.csv"), &coupled, &output_names)?;
    let s = &oscillator.structure;
    let structure_name = match options.dof {
        DofKind::Translation => format!("M = {:.4e} kg, K = {:.4e} N/m", s.mass, s.stiffness),
        DofKind::Rotation => format!("I = {:.4e} kg m^2, k = {:.4e} N m/rad", s.mass, s.stiffness),
    };
    let title = format!(
        "{structure_name}, zeta = {:.2} %, {:?} coupling, h = {} ms",
        100.0 * s.damping_ratio(),
        options.scheme,
        1e3 * options.step
    );
    plot_run(&options.out.join("coupled.png"), &title, options.dof, &coupled, Some(&bare))?;
    println!("wrote {} and {}", options.out.join("coupled.csv").display(), options.out.join("coupled.png").display());
    print_load_bands(&coupled, &output_names, options.step, options.dof);
    if matches!(oscillator.forcing, Forcing::None) && options.x0 != 0.0 {
        print_free_decay(
            &oscillator.structure,
            &[("bare structure, Newmark", &bare), ("with the tank", &coupled)],
            model.modes(options.dof, &oscillator.structure),
            options.two_modes.then_some(&coupled),
        );
    }
    match coupled.stopped {
        Some(error) => Err(error.into()),
        None => Ok(()),
    }
}
