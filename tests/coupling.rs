//! The structure of `slosh::cosim::oscillator` coupled to the packaged SloshingTank.fmu through the fmi
//! crate, by the master of `slosh::cosim::coupling` that examples/oscillator.rs runs. The tuned-damper
//! and added-mass checks use the gravity-only 7.2 mm tank (its first mode is also near 10 Hz;
//! surface tension off), coarse particles (dx = 0.3 mm, 12 across its 3.6 mm fill) and short
//! runs keep them fast.

#[path = "support/packaged_fmu.rs"]
mod packaged_fmu;

use slosh::cosim::analysis;
use slosh::cosim::coupling::{self, Implicit, Input, NoTank, Run, Scheme};
use slosh::cosim::fmu_tank::{self, Dof, FmuTank};
use slosh::cosim::oscillator::{Forcing, Oscillator, Structure};
use slosh::studies::reference::{self, PitchedLayer};
use std::path::{Path, PathBuf};

const DX: f64 = 3e-4;
const STEP: f64 = 1e-3;
const X0: f64 = 1e-3;

/// The packaged FMU in a folder of this test process; `name` keeps tests running side by side apart.
fn packaged(name: &str) -> PathBuf {
    let folder = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("coupling-{name}-{}", std::process::id()));
    packaged_fmu::package_fmu(&folder)
}

fn parameters(extra: &[(&str, f64)]) -> Vec<(String, f64)> {
    [("numerics.dx", DX), ("numerics.threads", 1.0)].iter().chain(extra).map(|(n, v)| (n.to_string(), *v)).collect()
}

/// With no liquid (fill.height = 0) the tank exerts no load and the coupled free decay from x0
/// is the bare structure's: its fit gives the analytic damped frequency omega_n sqrt(1 - zeta^2)
/// and lambda / omega_d = zeta / sqrt(1 - zeta^2), to the 0.1 % of the issues (Newmark's period
/// error at this step is (omega h)^2 / 12 = 0.03 % at the seed's omega_n).
fn empty_tank_free_decay(name: &str, structure: Structure, dof: Dof, x0: f64) {
    let fmu = packaged(name);
    // Without liquid the Mach rule gives c0 = 0: the sound speed is given, that of the default fill.
    let c0 = 10.0 * (9.81f64 * 3.6e-3).sqrt();
    let end_time = 0.5;
    let mut tank = FmuTank::load(&fmu, &parameters(&[("fill.height", 0.0), ("fluid.sound_speed", c0)]), end_time)
        .and_then(|tank| tank.with_dof(dof))
        .unwrap();
    let oscillator = Oscillator::new(structure, Forcing::None);
    let run = coupling::run(&oscillator, &mut tank, x0, 0.0, STEP, end_time, Scheme::Explicit)
        .and_then(Run::completed)
        .unwrap();
    assert!(run.samples.iter().all(|s| s.force == 0.0), "an empty tank pushes with no load");
    let (omega, ratio) = run.damped_frequency().unwrap();
    let (omega_n, zeta) = (structure.natural_frequency(), structure.damping_ratio());
    let root = (1.0 - zeta * zeta).sqrt();
    println!(
        "omega_d {omega} rad/s (analytic {}), lambda / omega_d {ratio} (analytic {})",
        omega_n * root,
        zeta / root
    );
    assert!((omega / (omega_n * root) - 1.0).abs() < 1e-3, "omega_d {omega}, analytic {}", omega_n * root);
    assert!((ratio / (zeta / root) - 1.0).abs() < 1e-3, "lambda / omega_d {ratio}, analytic {}", zeta / root);
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}

#[test]
fn an_empty_tank_leaves_the_structures_free_decay() {
    empty_tank_free_decay("empty", Structure::seed(), Dof::Translation, X0);
}

/// Issue 14, validation 5: the same for a rotational structure pitching the tank about its
/// pivot, hung as a pendulum (I = 1e-3 kg m^2, k = 2 N m/rad, m g l = 0.5 N m, zeta = 0.3 %:
/// omega_n = sqrt((k + m g l) / I) = 50 rad/s). From 1 mrad the pendulum's sin(phi) lowers
/// omega_n by (m g l / (k + m g l)) phi_0^2 / 16 = 1.25e-8.
#[test]
fn an_empty_tank_leaves_the_rotational_structures_free_decay() {
    let structure = Structure::from_damping_ratio(1e-3, 2.0, 0.003, 0.0).with_pendulum(0.5);
    empty_tank_free_decay("empty-rotation", structure, Dof::Rotation, 1e-3);
}

/// The largest |x_a - x_b| over the common samples of two runs.
fn largest_difference(a: &Run, b: &Run) -> f64 {
    a.samples.iter().zip(&b.samples).map(|(p, q)| (p.state.x - q.state.x).abs()).fold(0.0, f64::max)
}

/// At the default tank's liquid-to-structure mass ratio mu = m_liq / M = 4.7e-4, over one
/// period of the structure. Were the liquid rigid it would lower the frequency by mu / 2 and
/// shift the free decay by up to x0 omega_n t mu / 2. Explicit coupling feeds the tank the
/// structure's acceleration at t, implicit that at t + h: their difference vanishes at first
/// order in h, so halving the communication step halves it, a ratio of 2 once h is small (bar:
/// 1.8). Measured from h = 1 ms to 0.5 ms: 2.00 with the walls' Stokes layers (eqs. 76-77);
/// 2.5 before them, and 2.1 from 0.5 ms to 0.25 ms, approaching first order from above.
#[test]
fn explicit_and_implicit_coupling_agree_at_a_small_mass_ratio() {
    let fmu = packaged("schemes");
    let end_time = 0.1;
    let structure = Structure::seed();
    let oscillator = Oscillator::new(structure, Forcing::None);
    let mass_ratio = FmuTank::load(&fmu, &parameters(&[]), end_time).and_then(|mut tank| tank.liquid_mass()).unwrap()
        / structure.mass;
    let coupled = |scheme: Scheme, step: f64| {
        let mut tank = FmuTank::load(&fmu, &parameters(&[]), end_time).unwrap();
        coupling::run(&oscillator, &mut tank, X0, 0.0, step, end_time, scheme).and_then(Run::completed).unwrap()
    };
    let bare = coupling::run(&oscillator, &mut NoTank, X0, 0.0, STEP, end_time, Scheme::Explicit)
        .and_then(Run::completed)
        .unwrap();
    let [explicit, implicit] =
        [Scheme::Explicit, Scheme::Implicit(Implicit::default())].map(|scheme| coupled(scheme, STEP));
    let [explicit_half, implicit_half] =
        [Scheme::Explicit, Scheme::Implicit(Implicit::default())].map(|scheme| coupled(scheme, 0.5 * STEP));
    let liquid_effect = largest_difference(&implicit, &bare);
    let rigid_estimate = X0 * structure.natural_frequency() * end_time * mass_ratio / 2.0;
    // Compare at the coarse step's communication points, every second one of the fine run's.
    let every_second = |run: &Run| Run {
        samples: run.samples.iter().step_by(2).cloned().collect(),
        iterations: Vec::new(),
        stopped: None,
    };
    let (difference, difference_half) = (
        largest_difference(&explicit, &implicit),
        largest_difference(&every_second(&explicit_half), &every_second(&implicit_half)),
    );
    let ratio = difference / difference_half;
    println!(
        "mu = {mass_ratio:e}: liquid effect {liquid_effect:e} m (rigid estimate {rigid_estimate:e} m); |x_explicit - x_implicit| = {difference:e} m at h, {difference_half:e} m at h/2 (ratio {ratio}); implicit iterations {:.2} mean, {} max",
        implicit.mean_iterations(),
        implicit.max_iterations()
    );
    assert!(
        liquid_effect > 0.0 && liquid_effect < rigid_estimate,
        "the liquid moves the structure by {liquid_effect:e} m, rigid estimate {rigid_estimate:e} m"
    );
    assert!(
        difference < liquid_effect,
        "explicit and implicit differ by {difference:e} m, the liquid's effect is {liquid_effect:e} m"
    );
    assert!(ratio > 1.8, "halving h divides the scheme difference by only {ratio}");
    assert!(implicit.max_iterations() < Implicit::default().max_iterations);
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}

/// The gravity-only 7.2 mm tank, half full.
const GRAVITY_TANK: [(&str, f64); 5] = [
    ("tank.length", 7.2e-3),
    ("tank.width", 5.0e-3),
    ("tank.height", 7.2e-3),
    ("fill.height", 3.6e-3),
    ("surface_tension.model", 0.0),
];

/// An undamped structure at 10 Hz whose mass is the liquid's in the tank of `tank_parameters`.
fn structure_as_heavy_as_the_liquid(fmu: &Path, tank_parameters: &[(&str, f64)], end_time: f64) -> Oscillator {
    let mass =
        FmuTank::load(fmu, &parameters(tank_parameters), end_time).and_then(|mut tank| tank.liquid_mass()).unwrap();
    let stiffness = mass * (2.0 * std::f64::consts::PI * 10.0f64).powi(2);
    Oscillator::new(Structure::from_damping_ratio(mass, stiffness, 0.0, 0.0), Forcing::None)
}

/// Issue 16, item 4: the structure takes the interface force as its force at t + h, so an
/// implicit step is second order in h when the tank's input is centred with that force: the
/// acceleration ramped from a(t) to a(t + h) (fmi2SetRealInputDerivatives) with the force at
/// t + h, and first order with that acceleration held (the liquid's answer then lags by h / 2).
/// Observed order p = log2(d(h) / d(h/2)), d(h) = max |x_h - x_{h/2}|, from h = 2, 1 and 0.5 ms
/// at a mass ratio of 1 over 0.05 s (measured 1.97 ramped, 0.98 held; docs/coupling.md has
/// the 0.1 s table). The
/// internal step is fixed (numerics.fixed_dt divides every h) and the structure starts from
/// x = 0 at speed v0, so that neither the liquid's own time step nor a jump of the input at
/// t = 0 enters the differences.
#[test]
fn a_ramped_input_makes_the_implicit_coupling_second_order() {
    let fmu = packaged("order");
    let end_time = 0.05;
    let tank_parameters: Vec<_> = GRAVITY_TANK.into_iter().chain([("numerics.fixed_dt", 5e-5)]).collect();
    let oscillator = structure_as_heavy_as_the_liquid(&fmu, &tank_parameters, end_time);
    let orders = |input: Input| {
        let runs: Vec<Run> = [2e-3, 1e-3, 5e-4]
            .iter()
            .map(|&step| {
                let mut tank = FmuTank::load(&fmu, &parameters(&tank_parameters), end_time)
                    .and_then(|tank| tank.with_interface_force("force_instant.x"))
                    .unwrap();
                let scheme = Scheme::Implicit(Implicit { input, ..Implicit::default() });
                coupling::run(&oscillator, &mut tank, 0.0, 6e-4, step, end_time, scheme)
                    .and_then(Run::completed)
                    .unwrap()
            })
            .collect();
        let (d, d_half) = (runs[0].change_on_halving(&runs[1]), runs[1].change_on_halving(&runs[2]));
        println!("{input:?}: d(2 ms) = {d:e} m, d(1 ms) = {d_half:e} m, order {}", (d / d_half).log2());
        (d / d_half).log2()
    };
    let (ramped, held) = (orders(Input::Ramp), orders(Input::Hold));
    assert!(ramped > 1.8, "ramped input: observed order {ramped}");
    assert!(held < 1.2, "held input: observed order {held}");
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}

/// The two damped modes (omega, lambda / omega) of the structure's explicitly coupled free
/// decay from x0, by the matrix pencil method on every second sample.
fn free_decay_modes(tank: &mut FmuTank, structure: Structure, x0: f64, end_time: f64) -> Vec<(f64, f64)> {
    let oscillator = Oscillator::new(structure, Forcing::None);
    let run =
        coupling::run(&oscillator, tank, x0, 0.0, STEP, end_time, Scheme::Explicit).and_then(Run::completed).unwrap();
    let decimation = 2;
    let x: Vec<f64> = run.displacements().into_iter().step_by(decimation).collect();
    analysis::damped_modes(&x, decimation as f64 * STEP, 2).unwrap()
}

/// Issue 4, validation 3: a structure tuned to the tank's first sloshing mode, with the mode's
/// mass 5 % of the structure and liquid, rings in two modes whose frequencies are those of the
/// 2-DOF equivalent mechanical model (linear sloshing theory's m_1 and omega_1 of the same tank)
/// within 2 %. The model's sloshing mode carries the damping ratio zeta_1 that theory gives the
/// running physical terms and the frequency drop zeta_walls omega_1 of the walls' Stokes layers
/// (`reference::tuned_damper_modes`). Both modes are read off the coupled free decay by the
/// matrix pencil method; their damping ratios are printed beside the model's (the scheme adds
/// its own, docs/validation.md 6b).
#[test]
fn a_tuned_tank_splits_the_resonance_as_the_two_dof_model() {
    let fmu = packaged("tuned");
    let (length, width, depth, g) = (7.2e-3, 5.0e-3, 3.6e-3, 9.81);
    let end_time = 1.5;
    let tank_parameters = [
        ("tank.length", length),
        ("tank.width", width),
        ("tank.height", 2.0 * depth),
        ("fill.height", depth),
        ("surface_tension.model", 0.0),
    ];
    let mut tank = FmuTank::load(&fmu, &parameters(&tank_parameters), end_time).unwrap();
    let liquid_mass = tank.liquid_mass().unwrap();
    let sloshing_mass = liquid_mass * reference::sloshing_mass_fraction(1, length, depth);
    let omega_1 = reference::sloshing_frequency(1, length, depth, g, tank.sigma_over_rho().unwrap());
    let mu = 0.05;
    let mass = sloshing_mass / mu - liquid_mass;
    let stiffness = (mass + liquid_mass) * omega_1 * omega_1;
    let (lower, upper) = reference::tuned_damper_frequencies(mass, stiffness, liquid_mass, sloshing_mass, omega_1);
    let scene = fmu_tank::scene_of(&parameters(&tank_parameters)).unwrap();
    let resolved = scene.resolve();
    let (zeta_1, zeta_walls) = (resolved.physical_damping_ratio(&scene), resolved.wall_damping_ratio(&scene));
    let damped = reference::tuned_damper_modes(
        (mass, stiffness, 0.0),
        liquid_mass,
        sloshing_mass,
        omega_1,
        (zeta_1, zeta_walls),
    );
    let modes = free_decay_modes(&mut tank, Structure::from_damping_ratio(mass, stiffness, 0.0, 0.0), 5e-5, end_time);
    println!(
        "M = {mass:e} kg, K = {stiffness} N/m, m_1 = {sloshing_mass:e} kg; 2-DOF model {lower} and {upper} rad/s; with the theory's zeta_1 = {zeta_1} (omega_n, zeta) {damped:?}; coupled SPH {modes:?} (omega, lambda / omega)"
    );
    for ((omega, _), (expected, _)) in modes.iter().zip(damped) {
        assert!((omega / expected - 1.0).abs() < 0.02, "coupled mode at {omega} rad/s, 2-DOF model {expected} rad/s");
    }
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}

/// Issue 14, validation 5: a rotational structure pitching the gravity tank about the centre of
/// its floor, its inertia ten times the frozen liquid's about that pivot, tuned to the first
/// mode (`PitchedLayer::tuned_stiffness`: with the liquid's potential-flow inertia and
/// hydrostatic moment, the sloshing modes left out, it rings at omega_1), rings in
/// two modes whose frequencies are those of the pitch's equivalent mechanical model (eq. 86, the
/// modal equations of eq. 85) within 3 %, its first mode damped and lowered as in the
/// translational test above. Released from phi_0 = 0.02 rad, whose tilt of gravity forces the
/// liquid as the translational test's x0 does (g phi_0 against K x0 / M).
#[test]
fn a_tuned_pitching_tank_splits_the_resonance_as_the_pitch_model() {
    let fmu = packaged("tuned-pitch");
    let (length, depth, g) = (7.2e-3, 3.6e-3, 9.81);
    let end_time = 1.5;
    let tank_parameters: Vec<_> = GRAVITY_TANK
        .into_iter()
        .chain([("tank.reference_point.x", 0.5 * length), ("tank.reference_point.z", 0.0)])
        .collect();
    let mut tank = FmuTank::load(&fmu, &parameters(&tank_parameters), end_time)
        .and_then(|tank| tank.with_dof(Dof::Rotation))
        .unwrap();
    let liquid_mass = tank.liquid_mass().unwrap();
    let density_width = tank.real("fluid.density").unwrap() * tank.real("tank.width").unwrap();
    let layer = PitchedLayer::new(length, depth, 0.0, g, 40);
    let inertia = 10.0 * reference::frozen_pitch_inertia(liquid_mass, length, depth, 0.0);
    let stiffness = layer.tuned_stiffness(inertia, density_width);
    let scene = fmu_tank::scene_of(&parameters(&tank_parameters)).unwrap();
    let resolved = scene.resolve();
    let sloshing_damping = (resolved.physical_damping_ratio(&scene), resolved.wall_damping_ratio(&scene));
    let model = reference::pitched_damper_modes((inertia, stiffness, 0.0), &layer, density_width, sloshing_damping);
    let modes =
        free_decay_modes(&mut tank, Structure::from_damping_ratio(inertia, stiffness, 0.0, 0.0), 0.02, end_time);
    println!(
        "I = {inertia:e} kg m^2 (10 I_frozen), k = {stiffness:e} N m/rad; pitch model (omega_n, zeta) {model:?}; coupled SPH {modes:?} (omega, lambda / omega)"
    );
    for ((omega, _), (expected, _)) in modes.iter().zip(model) {
        assert!((omega / expected - 1.0).abs() < 0.03, "coupled mode at {omega} rad/s, pitch model {expected} rad/s");
    }
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}

/// Issue 4, validation 4: with as much liquid as structure and a communication step far above
/// the SPH step, explicit coupling goes unstable (the added-mass effect) and implicit coupling
/// does not. A free decay from x0 with the liquid at rest cannot raise |x| above x0: the
/// structure's energy K x0^2 / 2 is all the system has. The explicit run breaks that bound
/// (or the FMU refuses a step); the implicit run keeps it.
#[test]
fn at_a_mass_ratio_of_one_explicit_coupling_diverges_and_implicit_does_not() {
    let fmu = packaged("added-mass");
    let (x0, step, end_time) = (1e-5, 2e-3, 0.3);
    let oscillator = structure_as_heavy_as_the_liquid(&fmu, &GRAVITY_TANK, end_time);
    let coupled = |scheme: Scheme| {
        let mut tank = FmuTank::load(&fmu, &parameters(&GRAVITY_TANK), end_time).unwrap();
        coupling::run(&oscillator, &mut tank, x0, 0.0, step, end_time, scheme).unwrap()
    };
    let dt = fmu_tank::RECORDED_OUTPUTS.iter().position(|name| *name == "solver.dt").unwrap();
    let largest_sph_step = |run: &Run| run.samples.iter().fold(0.0, |m: f64, s| m.max(s.outputs[dt]));
    let largest = |run: &Run| run.displacements().iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let (explicit, implicit) = (coupled(Scheme::Explicit), coupled(Scheme::Implicit(Implicit::default())));
    let sph_step = largest_sph_step(&implicit);
    println!(
        "communication step {step} s = {:.0} SPH steps; explicit: max |x| / x0 = {}, stopped: {:?}; implicit: max |x| / x0 = {}, {:.2} iterations per step, {} at most",
        step / sph_step,
        largest(&explicit) / x0,
        explicit.stopped,
        largest(&implicit) / x0,
        implicit.mean_iterations(),
        implicit.max_iterations()
    );
    assert!(step > 10.0 * sph_step);
    assert!(
        explicit.stopped.is_some() || largest(&explicit) > 2.0 * x0,
        "explicit coupling stayed bounded: max |x| = {:e} m",
        largest(&explicit)
    );
    let implicit = implicit.completed().unwrap();
    assert!(
        largest(&implicit) <= x0,
        "implicit coupling raised |x| to {:e} m, above x0 = {x0:e} m",
        largest(&implicit)
    );
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}
