//! Where the sloshing energy goes: the first mode's free decay in the tanks of issue 13, each
//! term's work over the run as a share of the mode's initial energy and as the damping ratio it
//! amounts to, beside the damping ratio fitted to the swing. Prints the markdown table of
//! docs/validation.md (energy budget):
//!
//!     cargo run --release --example energy_budget [-- --along 40]
//!     cargo run --release --example energy_budget -- --along 40 --only 3,5 [--amplitude 0.01]
//!     cargo run --release --example energy_budget -- --along 25 --artificial-viscosity reconstructed --laminar-operator monaghan-cleary
//!     cargo run --release --example energy_budget -- --along 25 --artificial-viscosity reconstructed --laminar-operator monaghan-cleary --surface-tension none [--delta 0.03]
//!     cargo run --release --example energy_budget -- --along 40 --only 1,3 --density-diffusion hydrostatic
//!     cargo run --release --example energy_budget -- --along 40 --wall-images
//!     cargo run --release --example energy_budget -- --along 40 --only 2 --wall-images --delta 0 --cfl 0.25 --windows 2
//!     cargo run --release --example energy_budget -- --along 40 --wall-images --renormalised-continuity
//!
//! The damping ratio of a term is zeta = -W / (2 omega_1 int E_s dt), since a mode that decays as
//! exp(-zeta omega t) loses 2 zeta omega E_s per unit time, with the mode's energy
//! E_s(t) = E_s(0) exp(-2 zeta_fit omega_1 t) from the fitted decay and
//! E_s(0) = (rho g + sigma k^2) A^2 L W / 4 of the initial tilt A cos(k x), k = pi / L (linear
//! theory; sigma (1/2) eta_x^2 per length is the surface energy). The surface-tension column is
//! the surface force's work: the surface energy it released, plus what it made up.

use clap::Parser;
use slosh::cosim::analysis;
use slosh::run::diagnostics::Observer;
use slosh::scene::{
    ArtificialViscosity, Continuity, DensityDiffusion, LaminarOperator, Motion, Scene, SurfaceTensionModel, Switch,
    WallSlip,
};
use slosh::studies::scenes::{example_scene, viscous_standing_wave};
use slosh::studies::stability;
use slosh::studies::validation::sample;

#[derive(Parser)]
struct Options {
    /// Particles along the tank length.
    #[arg(long, default_value_t = 40.0)]
    along: f64,
    /// First-mode periods to run.
    #[arg(long, default_value_t = 10.0)]
    periods: f64,
    /// The artificial viscosity's form in every case: eq. 17 or eq. 78 (the scenes' default).
    #[arg(long, value_enum, default_value_t = Form::Reconstructed)]
    artificial_viscosity: Form,
    /// The laminar term's operator in every case: eq. 50, eq. 79 or eq. 92 (Lamb's wave takes
    /// eq. 79 unless eq. 92 is asked for).
    #[arg(long, value_enum, default_value_t = Operator::Morris)]
    laminar_operator: Operator,
    /// The millimetre tank's surface tension: its CSF, or none (gravity alone, omega_1 = 50.0
    /// rad/s and 2 nu k^2 / omega = 0.309 %).
    #[arg(long, value_enum, default_value_t = Capillarity::Csf)]
    surface_tension: Capillarity,
    /// The CSF's free-surface threshold on the smallest eigenvalue of B_i.
    #[arg(long)]
    surface_threshold: Option<f64>,
    /// The density diffusion's delta in every case (eq. 19; the scenes' 0.1 when absent).
    #[arg(long)]
    delta: Option<f64>,
    /// The density diffusion's form (the scenes': renormalised).
    #[arg(long, value_enum)]
    density_diffusion: Option<Diffusion>,
    /// The acoustic CFL factor of eq. 60 in every case (the scenes' default, 0.75, when absent).
    #[arg(long)]
    cfl: Option<f64>,
    /// The smoothing length over the spacing in every case (the scenes' 2 when absent).
    #[arg(long)]
    h_over_dx: Option<f64>,
    /// The initial tilt's amplitude, a fraction of the tank length.
    #[arg(long, default_value_t = 0.02)]
    amplitude: f64,
    /// The liquid's images stand for the walls in continuity and momentum (eq. 90) in every case.
    #[arg(long)]
    wall_images: bool,
    /// The continuity's velocity divergence renormalised (eq. 91) in every case.
    #[arg(long)]
    renormalised_continuity: bool,
    /// Run only the cases numbered so, counted from 1 in the table's order (every case when absent).
    #[arg(long, value_delimiter = ',')]
    only: Vec<usize>,
    /// Also fit the damping ratio over consecutive windows of this many periods, in a second
    /// table: whether the decay is one exponential.
    #[arg(long)]
    windows: Option<f64>,
}

#[derive(Clone, Copy, PartialEq, clap::ValueEnum)]
enum Capillarity {
    Csf,
    None,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Form {
    Monaghan,
    Reconstructed,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Diffusion {
    Plain,
    Renormalised,
    Hydrostatic,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Operator {
    Morris,
    MonaghanCleary,
    Stress,
}

/// The scene's numerics with the options' forms, delta, CFL factor and h / dx.
fn with_numerics(s: &mut Scene, options: &Options) {
    if let Some(delta) = options.delta {
        s.numerics.delta = delta;
    }
    if let Some(form) = options.density_diffusion {
        s.numerics.density_diffusion = match form {
            Diffusion::Plain => DensityDiffusion::Plain,
            Diffusion::Renormalised => DensityDiffusion::Renormalised,
            Diffusion::Hydrostatic => DensityDiffusion::Hydrostatic,
        };
    }
    if let Some(cfl) = options.cfl {
        s.numerics.cfl = cfl;
    }
    if let Some(h_over_dx) = options.h_over_dx {
        s.numerics.h_over_dx = h_over_dx;
    }
    s.physics.wall_images = options.wall_images;
    if options.renormalised_continuity {
        s.numerics.continuity = Continuity::Renormalised;
    }
    s.numerics.artificial_viscosity = match options.artificial_viscosity {
        Form::Monaghan => ArtificialViscosity::Monaghan,
        Form::Reconstructed => ArtificialViscosity::Reconstructed,
    };
    s.numerics.laminar_operator = match options.laminar_operator {
        Operator::Morris => LaminarOperator::Morris,
        Operator::MonaghanCleary => LaminarOperator::MonaghanCleary,
        Operator::Stress => LaminarOperator::Stress,
    };
}

struct Case {
    name: String,
    scene: Scene,
}

fn cases(options: &Options) -> Vec<Case> {
    let (along, periods) = (options.along, options.periods);
    let free_decay = |mut s: Scene| {
        s.numerics.dx = s.tank.length / along;
        with_numerics(&mut s, options);
        s.motion = Motion::FreeDecay { amplitude: options.amplitude * s.tank.length };
        let omega = first_mode(&s);
        s.output.end_time = periods * 2.0 * std::f64::consts::PI / omega;
        s.output.interval = s.output.end_time / (40.0 * periods);
        s
    };
    let mut metre = example_scene("free_decay");
    metre.physics.wall_slip = WallSlip::FreeSlip;
    let mut metre_without_artificial = metre.clone();
    metre_without_artificial.numerics.alpha = 0.0;
    let mut millimetre = example_scene("capillary_sloshing");
    let mut capillarity = "CSF 90 deg";
    if options.surface_tension == Capillarity::None {
        millimetre.surface_tension.model = SurfaceTensionModel::None;
        capillarity = "gravity alone";
    }
    if let Some(threshold) = options.surface_threshold {
        millimetre.surface_tension.surface_threshold = threshold;
    }
    let mut no_artificial = millimetre.clone();
    no_artificial.numerics.alpha = 0.0;
    let mut no_slip = millimetre.clone();
    no_slip.physics.wall_slip = WallSlip::NoSlip;
    no_slip.physics.laminar_viscosity = Switch::On;
    (no_slip.physics.side_walls, no_slip.physics.wall_model) = (Switch::Off, Switch::Off);
    let mut modelled = no_slip.clone();
    modelled.physics.wall_model = Switch::On;
    let mut side_walls = modelled.clone();
    side_walls.physics.side_walls = Switch::On;
    // validation 2's wave, whose bulk decay eq. 79 gives, and eq. 92 (docs/validation.md 6d, 6g)
    let mut lamb = free_decay(viscous_standing_wave(along, 0.01));
    if lamb.numerics.laminar_operator != LaminarOperator::Stress {
        lamb.numerics.laminar_operator = LaminarOperator::MonaghanCleary;
    }
    vec![
        Case { name: "metre tank, free-slip".into(), scene: free_decay(metre) },
        Case { name: "same, alpha = 0".into(), scene: free_decay(metre_without_artificial) },
        Case { name: format!("millimetre tank ({capillarity}), free-slip"), scene: free_decay(millimetre) },
        Case { name: "same, alpha = 0".into(), scene: free_decay(no_artificial) },
        Case { name: "same, no-slip, laminar on, walls resolved".into(), scene: free_decay(no_slip) },
        Case { name: "same, walls modelled (eq. 77)".into(), scene: free_decay(modelled) },
        Case { name: "same, and the 2D side walls (eq. 76, B = 5 mm)".into(), scene: free_decay(side_walls) },
        Case { name: "Lamb's wave: metre tank, free-slip, 2 nu k^2 / omega = 1 %, eq. 79".into(), scene: lamb },
    ]
}

/// omega_1 [rad/s] of the scene's tank with its running surface tension.
fn first_mode(scene: &Scene) -> f64 {
    2.0 * std::f64::consts::PI * stability::first_mode(scene)
}

fn main() {
    let options = Options::parse();
    println!(
        "| case | dx | zeta fitted | zeta of the dissipation | artificial viscosity | laminar viscosity | density diffusion | pressure + compression | wall model | side walls | surface tension | residual | steps |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut by_window = Vec::new();
    for (number, case) in cases(&options).into_iter().enumerate() {
        if !options.only.is_empty() && !options.only.contains(&(number + 1)) {
            continue;
        }
        let scene = &case.scene;
        let observer = Observer::new(scene);
        let rows = sample::<2, _>(scene, |s| {
            let p = &s.state().particles;
            let m: f64 = p.fluid().map(|i| p.mass[i]).sum();
            let x = p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / m;
            (observer.observe(s), x)
        })
        .unwrap();
        let Motion::FreeDecay { amplitude } = scene.motion else { unreachable!() };
        let k = std::f64::consts::PI / scene.tank.length;
        let stiffness = scene.fluid.density * (scene.gravity().norm() + scene.resolve().sigma_over_rho * k * k);
        let initial = stiffness * amplitude * amplitude * scene.tank.length * scene.tank.width / 4.0;
        let (t, x): (Vec<f64>, Vec<f64>) = rows.iter().map(|(d, x)| (d.time, *x)).unzip();
        let fitted = analysis::damped_frequency(&t, &x).map_or(f64::NAN, |(_, z)| z);
        let omega = first_mode(scene);
        if let Some(periods) = options.windows {
            by_window.push((case.name.clone(), windowed_damping(&t, &x, periods * 2.0 * std::f64::consts::PI / omega)));
        }
        let end = scene.output.end_time;
        let integral = initial * (1.0 - (-2.0 * fitted * omega * end).exp()) / (2.0 * fitted * omega);
        let zeta = |work: f64| -work / (2.0 * omega * integral);
        let energy =
            |d: &slosh::run::diagnostics::Diagnostics| d.kinetic_energy + d.potential_energy + d.internal_energy;
        let last = &rows.last().unwrap().0;
        let w = &last.work;
        let percent = |z: f64| format!("{:.3} %", 100.0 * z);
        println!(
            "| {} | L/{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            case.name,
            options.along,
            percent(fitted),
            percent(zeta(energy(last) - energy(&rows[0].0) - w.surface_tension)),
            percent(zeta(w.artificial_viscosity)),
            percent(zeta(w.laminar_viscosity)),
            percent(zeta(w.density_diffusion)),
            percent(zeta(w.pressure + w.compression)),
            percent(zeta(w.wall_model)),
            percent(zeta(w.side_walls)),
            percent(zeta(w.surface_tension)),
            percent(zeta(last.budget_residual)),
            last.steps
        );
    }
    if let Some(periods) = options.windows {
        print_windows(periods, &by_window);
    }
}

/// The damping ratio fitted over each whole window of `window` seconds from t = 0.
fn windowed_damping(t: &[f64], x: &[f64], window: f64) -> Vec<f64> {
    let end = t.last().copied().unwrap_or(0.0);
    let count = ((end + 1e-9 * window) / window).floor() as usize;
    (0..count)
        .map(|k| {
            let (from, to) = (k as f64 * window, (k + 1) as f64 * window * (1.0 + 1e-9));
            let (t, x): (Vec<f64>, Vec<f64>) =
                t.iter().zip(x).filter(|(ti, _)| (from..=to).contains(*ti)).map(|(a, b)| (*a, *b)).unzip();
            analysis::damped_frequency(&t, &x).map_or(f64::NAN, |(_, z)| z)
        })
        .collect()
}

fn print_windows(periods: f64, by_window: &[(String, Vec<f64>)]) {
    let count = by_window.iter().map(|(_, z)| z.len()).max().unwrap_or(0);
    let heads: String =
        (0..count).map(|k| format!(" periods {}-{} |", k as f64 * periods, (k + 1) as f64 * periods)).collect();
    println!("\n| case (zeta fitted per window) |{heads}");
    println!("| --- |{}", " --- |".repeat(count));
    for (name, zetas) in by_window {
        let cells: String = zetas.iter().map(|z| format!(" {:.3} % |", 100.0 * z)).collect();
        println!("| {name} |{cells}");
    }
}
