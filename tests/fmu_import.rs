//! The packaged SloshingTank.fmu driven as a third-party FMI 2.0 master drives it: the zip is
//! unpacked, its modelDescription.xml parsed and its library dlopened by the `fmi` crate
//! (rust-fmi), the value references looked up by name, and a Co-Simulation instance stepped.
//!
//! The FMU is zipped by `slosh::fmi::package::write_fmu`, the code `slosh fmu` runs, around the
//! cdylib of this very build (tests/support/packaged_fmu.rs).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};
use slosh::studies::reference::{sloshing_frequency, sloshing_mass_fraction};
use std::path::Path;

#[path = "support/packaged_fmu.rs"]
mod packaged_fmu;
use packaged_fmu::package_fmu;

/// The value reference of a variable, looked up by name in the parsed model description.
fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import.model_description().model_variable_by_name(name).unwrap_or_else(|e| panic!("{name}: {e}")).value_reference
}

fn get_real(instance: &mut InstanceCS, vr: u32) -> f64 {
    let mut value = [f64::NAN];
    instance.get_real(&[vr], &mut value).unwrap();
    value[0]
}

/// Horizontal force on a 2D rectangular tank (length L, depth h) whose acceleration steps from
/// 0 to a_x at t = 0, from linear potential theory (the step response of the transfer function of
/// `slosh::studies::reference::surge_force_amplitude`): F_x(t) = -a_x [m - sum_{n odd} m_n cos(omega_n t)].
/// At t = 0+ only the impulsive mass m - sum m_n (about m/2 at h = L/2) follows the tank; the
/// rigid value -m a_x is the average over the sloshing periods.
fn step_response_force(t: f64, a_x: f64, mass: f64, length: f64, depth: f64, g: f64) -> f64 {
    let sloshing: f64 = (1..400)
        .step_by(2)
        .map(|n| sloshing_mass_fraction(n, length, depth) * (sloshing_frequency(n, length, depth, g, 0.0) * t).cos())
        .sum();
    -a_x * mass * (1.0 - sloshing)
}

#[test]
fn the_packaged_fmu_runs_under_the_fmi_crate() {
    let fmu = package_fmu(&Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fmu_import-{}", std::process::id())));
    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("the fmi crate unpacks and parses the FMU");
    let description = import.model_description();
    assert_eq!(description.fmi_version, "2.0");
    assert_eq!(description.model_name, "SloshingTank");
    assert_eq!(description.co_simulation.as_ref().map(|cs| cs.model_identifier.as_str()), Some("SloshingTank"));

    let mut tank = import.instantiate_cs("tank", false, true).expect("fmi2Instantiate");
    // Default tank, 11.3 x 11.3 mm, filled 5.65 mm deep, 5 mm wide (2D slice); dx = 0.47 mm
    // leaves 12 particles across the depth, 24 x 12 = 288 fluid particles.
    let (length, width, depth, density, dx, a_x) = (11.3e-3, 5.0e-3, 5.65e-3, 998.0, 4.7e-4, 2.0);
    tank.set_real(&[vr(&import, "numerics.dx")], &[dx]).unwrap();
    tank.set_integer(&[vr(&import, "numerics.threads")], &[1]).unwrap();
    let dt = 1e-3;
    let steps = 10;
    Common::setup_experiment(&mut tank, None, 0.0, Some(steps as f64 * dt)).unwrap();
    Common::enter_initialization_mode(&mut tank).unwrap();
    Common::exit_initialization_mode(&mut tank).unwrap();

    for (name, value) in [
        ("tank.length", length),
        ("tank.width", width),
        ("fill.height", depth),
        ("fluid.density", density),
        ("numerics.dx", dx),
    ] {
        assert_eq!(get_real(&mut tank, vr(&import, name)), value, "{name}");
    }
    let mass = density * depth * length * width;
    let g = 9.81;
    let (fx, fz) = (vr(&import, "force_instant.x"), vr(&import, "force_instant.z"));
    let weight = get_real(&mut tank, fz);
    println!("m = {mass:e} kg, force.z at t = 0: {weight:e} N, -m g = {:e} N", -mass * g);
    // Hydrostatics: the liquid at rest weighs on the floor, within 5 % at 12 particles per depth.
    assert!((weight / (-mass * g) - 1.0).abs() < 0.05, "force.z = {weight:e} N at rest, -m g = {:e} N", -mass * g);

    tank.set_real(&[vr(&import, "tank.acceleration.x")], &[a_x]).unwrap();
    // The loads at each communication point, which the potential theory below is sampled at
    // (force.* are their means over the step, formulation eq. 81).
    let outputs: Vec<u32> = [
        "force_instant.x",
        "force_instant.y",
        "force_instant.z",
        "sloshing_force_instant.x",
        "sloshing_force_instant.z",
        "moment_instant.y",
        "kinetic_energy",
        "probe_left.elevation",
        "probe_right.elevation",
        "solver.dt",
    ]
    .iter()
    .map(|name| vr(&import, name))
    .collect();
    let mut forces = Vec::new();
    let mut saved = None;
    for k in 0..steps {
        let t = k as f64 * dt;
        if k == steps / 2 {
            saved = Some(tank.get_fmu_state().expect("fmi2GetFMUstate"));
        }
        tank.do_step(t, dt, true).unwrap_or_else(|e| panic!("fmi2DoStep at t = {t}: {e}"));
        let mut values = vec![f64::NAN; outputs.len()];
        tank.get_real(&outputs, &mut values).unwrap();
        assert!(values.iter().all(|v| v.is_finite()), "outputs at t = {}: {values:?}", t + dt);
        let reference = step_response_force(t + dt, a_x, mass, length, depth, g);
        println!(
            "t = {:.3} s: force.x = {:+.4e} N, potential theory {reference:+.4e} N, force.z = {:+.4e} N",
            t + dt,
            values[0],
            values[2]
        );
        assert!(
            values[0] < 0.0,
            "accelerated along +x, the liquid pushes the tank back: force.x = {:e} at t = {}",
            values[0],
            t + dt
        );
        assert!(
            (values[2] / (-mass * g) - 1.0).abs() < 0.05,
            "force.z = {:e} at t = {}, -m g = {:e}",
            values[2],
            t + dt,
            -mass * g
        );
        // sloshing_force = force - m (g - a): along x, force.x + m a_x.
        assert!(
            (values[3] - (values[0] + mass * a_x)).abs() < 0.01 * mass * a_x,
            "sloshing_force.x = {:e}, force.x = {:e}",
            values[3],
            values[0]
        );
        forces.push((values[0], reference));
    }

    // The weakly compressible liquid (c0 = 10 sqrt(g h) = 2.35 m/s) meets the step in a_x with a
    // pressure wave: its force starts at 0 and oscillates about the incompressible response with
    // the lowest acoustic mode of the layer, omega_a = c0 sqrt((pi/L)^2 + (pi/2h)^2), a 6.8 ms
    // period. Over the ten samples t_k = k ms a factor 1 - cos(omega_a t_k)
    // averages to 1 + e, e in [-0.07, 0.15] for any period of 4 to 8 ms; 0.1 more for the coarse
    // dx = h/12 (the wall force at t = 0 is 2 % below m g) gives [0.75, 1.35]. The rigid limit
    // -m a_x, which only the average over the 100 ms sloshing period reaches, is 1.84 times the
    // reference mean here and lies well outside.
    let mean = |f: fn(&(f64, f64)) -> f64| forces.iter().map(f).sum::<f64>() / forces.len() as f64;
    let (mean_force, mean_reference) = (mean(|f| f.0), mean(|f| f.1));
    let ratio = mean_force / mean_reference;
    println!(
        "mean force.x {mean_force:e} N, potential theory {mean_reference:e} N (ratio {ratio:.3}), rigid -m a_x = {:e} N",
        -mass * a_x
    );
    assert!(
        (0.75..1.35).contains(&ratio),
        "mean force.x {mean_force:e} N is {ratio:.3} times the potential theory's {mean_reference:e} N"
    );

    // Back to the state saved at t = 5 ms: the same step gives the same force.
    let saved = saved.unwrap();
    tank.set_fmu_state(&saved).ok().expect("fmi2SetFMUstate");
    let t = (steps / 2) as f64 * dt;
    tank.do_step(t, dt, true).unwrap();
    assert_eq!(get_real(&mut tank, fx), forces[steps / 2].0, "force.x of the step from t = {t} again");
    Common::terminate(&mut tank).unwrap();
    drop(tank); // fmi2FreeInstance
    drop(import); // removes the unpacked FMU
    std::fs::remove_dir_all(fmu.parent().unwrap()).ok();
}
