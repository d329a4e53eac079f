//! Resolution ladders of the validation cases, printed as the markdown tables of
//! docs/validation.md:
//!
//!     cargo run --release --example validation_study [CASE]
//!
//! CASE is one of hydrostatic, dam_break, sloshing, surge, poiseuille, hydrostatic_3d_fine,
//! surface_tension, surface_tension_cost; without it all run (about an hour and a half on 2 cores).

use slosh::run::standalone::prescribed;
use slosh::scene::{Motion, Scene, SurfaceTensionModel};
use slosh::solver::Solver;
use slosh::studies::reference;
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::{
    dam_break_front, droplet_oscillation, forced_surge, free_decay, hydrostatic, laplace, poiseuille,
    sessile_contact_angle,
};
use std::time::Instant;

fn with_dx(scene: &Scene, dx: f64) -> Scene {
    let mut s = scene.clone();
    s.numerics.dx = dx;
    s
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed().as_secs_f64())
}

fn hydrostatic_ladder() {
    println!("## Hydrostatic tank\n");
    println!(
        "| case | dx [m] | h/dx | floor pressure error | vertical force error | moment error | max \\|u\\| / sqrt(gH), t >= 3 s | wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    let two = example_scene("hydrostatic");
    for dx in [0.01, 0.005, 0.0025] {
        let (r, secs) = timed(|| hydrostatic::<2>(&with_dx(&two, dx), 3.0).unwrap());
        println!(
            "| 2D | {dx} | 2 | {:+.3} % | {:+.4} % | {:+.4} % | {:.2e} | {secs:.0} |",
            100.0 * r.floor_pressure_error,
            100.0 * r.vertical_force_error,
            100.0 * r.moment_error,
            r.max_velocity
        );
    }
    hydrostatic_3d_ladder(&[(0.01, 1.5), (0.01, 2.0)]);
    println!();
}

/// 3D rows: (dx, h/dx).
fn hydrostatic_3d_ladder(rows: &[(f64, f64)]) {
    let three = example_scene("hydrostatic_3d");
    for &(dx, h) in rows {
        let mut s = with_dx(&three, dx);
        s.numerics.h_over_dx = h;
        s.output.end_time = 4.0;
        let (r, secs) = timed(|| hydrostatic::<3>(&s, 3.0).unwrap());
        println!(
            "| 3D | {dx} | {h} | {:+.3} % | {:+.4} % | {:+.4} % | {:.2e} | {secs:.0} |",
            100.0 * r.floor_pressure_error,
            100.0 * r.vertical_force_error,
            100.0 * r.moment_error,
            r.max_velocity
        );
    }
}

/// The finer 3D tank at rest, apart because it takes about 20 minutes on 2 cores.
fn hydrostatic_3d_fine() {
    println!("## Hydrostatic tank, finer 3D\n");
    hydrostatic_3d_ladder(&[(0.005, 1.5)]);
    println!();
}

fn dam_break_ladder() {
    println!("## Dam break (Martin & Moyce 1952, a = 2.25 in)\n");
    println!("| particles across a | T | Z (SPH) | Z (experiment) | deviation |");
    println!("| --- | --- | --- | --- | --- |");
    let scene = example_scene("dam_break");
    let a = scene.fill.column_length.unwrap();
    for n in [20.0, 40.0, 80.0] {
        for (t, z, z_exp) in dam_break_front(&with_dx(&scene, a / n)).unwrap().0 {
            println!("| {n} | {t:.3} | {z:.3} | {z_exp:.3} | {:+.1} % |", 100.0 * (z / z_exp - 1.0));
        }
    }
    println!();
}

fn sloshing_ladder() {
    println!("## Linear sloshing, free decay of the first mode (h/L = 0.5)\n");
    println!(
        "| case | particles along L | h/dx | amplitude / h | omega_1 [rad/s] | theory | error | damping ratio | wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let two = example_scene("free_decay");
    let length = two.tank.length;
    let amplitude = |s: &Scene| match s.motion {
        Motion::FreeDecay { amplitude } => amplitude / s.fill.height,
        _ => f64::NAN,
    };
    for (n, a) in [(20.0, 0.04), (40.0, 0.04), (80.0, 0.04), (40.0, 0.01), (80.0, 0.01)] {
        let mut s = with_dx(&two, length / n);
        s.motion = Motion::FreeDecay { amplitude: a * s.fill.height };
        let ((w, w0, zeta), secs) = timed(|| free_decay::<2>(&s).unwrap());
        println!(
            "| 2D | {n} | 2 | {:.2} | {w:.4} | {w0:.4} | {:+.3} % | {zeta:.4} | {secs:.0} |",
            amplitude(&s),
            100.0 * (w / w0 - 1.0)
        );
    }
    let three = example_scene("free_decay_3d");
    for n in [20.0, 40.0] {
        let s = with_dx(&three, length / n);
        let ((w, w0, zeta), secs) = timed(|| free_decay::<3>(&s).unwrap());
        println!(
            "| 3D | {n} | {} | {:.2} | {w:.4} | {w0:.4} | {:+.3} % | {zeta:.4} | {secs:.0} |",
            s.numerics.h_over_dx,
            amplitude(&s),
            100.0 * (w / w0 - 1.0)
        );
    }
    println!();
}

fn surge_ladder() {
    println!("## Forced surge at Omega = omega_1 / 2\n");
    println!("| particles along L | force amplitude [N/m] | theory | error | sloshing part [N/m] | theory | error |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    let scene = example_scene("forced_surge");
    for n in [20.0, 40.0, 80.0] {
        let r = forced_surge(&with_dx(&scene, scene.tank.length / n)).unwrap();
        let (total, sloshing) = r.errors();
        println!(
            "| {n} | {:.4} | {:.4} | {:+.2} % | {:.4} | {:.4} | {:+.2} % |",
            r.force,
            r.expected_force,
            100.0 * total,
            r.sloshing_force,
            r.expected_sloshing_force,
            100.0 * sloshing
        );
    }
    println!();
}

fn poiseuille_ladder() {
    println!("## Poiseuille flow (Morris et al. 1997)\n");
    println!("| particles across | max error t = 0.1 s | 0.2 s | 0.4 s | 1.0 s (steady) |");
    println!("| --- | --- | --- | --- | --- |");
    let scene = example_scene("poiseuille");
    for n in [10.0, 20.0, 40.0] {
        let mut s = with_dx(&scene, scene.tank.height / n);
        s.tank.length = (16.0 * s.numerics.dx).max(scene.tank.length);
        let errors = poiseuille(&s).unwrap();
        let at = |t: f64| errors.iter().find(|(ti, _)| (ti - t).abs() < 1e-9).map_or(f64::NAN, |e| 100.0 * e.1);
        println!("| {n} | {:.2} % | {:.2} % | {:.2} % | {:.2} % |", at(0.1), at(0.2), at(0.4), at(1.0));
    }
    println!();
}

/// The surface-tension checks of tests/surface_tension.rs at CI resolution and finer.
fn surface_tension_ladder() {
    println!("## Surface tension (CSF unless noted)\n");
    println!("| case | resolution | measured | reference | error | wall time [s] |");
    println!("| --- | --- | --- | --- | --- | --- |");
    let two = example_scene("laplace_2d");
    for n in [20.0, 40.0] {
        let s = with_dx(&two, 1.0e-3 / n);
        let (r, secs) = timed(|| laplace::<2>(&s, 0.7 * s.output.end_time).unwrap());
        println!(
            "| 2D Laplace p_inside [Pa] (parasitic max \\|u\\| {:.1e} m/s) | R/{n} | {:.2} | {:.2} | {:+.2} % | {secs:.0} |",
            r.max_velocity,
            r.pressure_jump,
            r.expected,
            100.0 * r.error()
        );
    }
    let three = example_scene("laplace_3d");
    let (r, secs) = timed(|| laplace::<3>(&three, 0.7 * three.output.end_time).unwrap());
    println!(
        "| 3D Laplace p_inside [Pa] (parasitic max \\|u\\| {:.1e} m/s) | R/8, h = 1.5 dx | {:.2} | {:.2} | {:+.2} % | {secs:.0} |",
        r.max_velocity,
        r.pressure_jump,
        r.expected,
        100.0 * r.error()
    );
    let ((w, w0, _), secs) = timed(|| droplet_oscillation(&example_scene("droplet_oscillation")).unwrap());
    println!(
        "| 2D droplet mode 2, omega [rad/s] | R/20 | {w:.2} | {w0:.2} | {:+.2} % | {secs:.0} |",
        100.0 * (w / w0 - 1.0)
    );
    let sessile = example_scene("sessile_droplet");
    // the 2D box's area 4 a c = R^2 (theta - sin theta cos theta) gives the cap radius R
    let area = sessile.fill.droplet.as_ref().map_or(f64::NAN, |d| 4.0 * d.semi_axes[0] * d.semi_axes[2]);
    let csf =
        [60.0, 90.0, 120.0].map(|theta| (SurfaceTensionModel::Csf, theta, vec![5.0e-5, sessile.numerics.dx, 2.5e-5]));
    for (model, theta, spacings) in
        csf.into_iter().chain([(SurfaceTensionModel::Pairwise, 90.0, vec![5.0e-5, sessile.numerics.dx])])
    {
        for dx in spacings {
            let mut s = with_dx(&sessile, dx);
            s.surface_tension.model = model;
            s.surface_tension.contact_angle = theta;
            if model == SurfaceTensionModel::Pairwise {
                s.fluid.sound_speed = None;
            }
            let cap_radius = reference::circular_cap_radius(theta.to_radians(), area);
            let (angle, secs) = timed(|| sessile_contact_angle::<2>(&s).unwrap_or(f64::NAN));
            println!(
                "| 2D sessile contact angle [deg], {model:?} | dx = {:.1} um, R/{:.0} | {angle:.1} | {theta} | {:+.1} deg | {secs:.0} |",
                1e6 * dx,
                cap_radius / dx,
                angle - theta
            );
        }
    }
    let slosh = example_scene("capillary_sloshing");
    let ((w, w0, _), secs) = timed(|| free_decay::<2>(&slosh).unwrap());
    println!(
        "| capillary-gravity sloshing omega_1 [rad/s] | L/40 | {w:.3} | {w0:.3} | {:+.2} % | {secs:.0} |",
        100.0 * (w / w0 - 1.0)
    );
    let mut off = slosh.clone();
    off.surface_tension.model = SurfaceTensionModel::None;
    let ((w, w0, _), secs) = timed(|| free_decay::<2>(&off).unwrap());
    println!(
        "| same, surface tension off, vs gravity only | L/40 | {w:.3} | {w0:.3} | {:+.2} % | {secs:.0} |",
        100.0 * (w / w0 - 1.0)
    );
    println!();
}

/// Particle-steps per second of the millimetre tank (2D, capillary_sloshing.toml at L/80)
/// with each surface-tension model, 2 threads, median of 5 runs of 50 steps.
fn surface_tension_cost() {
    println!("## Cost of the surface-tension models\n");
    println!("| model | fluid | ms/step | M particle-steps/s |");
    println!("| --- | --- | --- | --- |");
    let mut base = example_scene("capillary_sloshing");
    base.numerics.dx = base.tank.length / 80.0;
    base.numerics.threads = 2;
    for model in [
        SurfaceTensionModel::None,
        SurfaceTensionModel::Csf,
        SurfaceTensionModel::CsfDivergence,
        SurfaceTensionModel::Pairwise,
    ] {
        let mut s = base.clone();
        s.surface_tension.model = model;
        let kinematics = prescribed(&s);
        let mut solver = Solver::<2>::new(&s, kinematics(0.0)).unwrap();
        let mut times: Vec<f64> = (0..5)
            .map(|_| {
                let (dt, _) = solver.stable_dt();
                let t0 = solver.time();
                let (_, secs) = timed(|| solver.advance_to(t0 + 50.0 * dt, &kinematics).unwrap());
                secs / 50.0
            })
            .collect();
        times.sort_by(f64::total_cmp);
        let n = solver.state().particles.n_fluid;
        println!("| {model:?} | {n} | {:.2} | {:.3} |", 1e3 * times[2], n as f64 / times[2] / 1e6);
    }
    println!();
}

fn main() {
    let only = std::env::args().nth(1);
    let cases: [(&str, fn()); 8] = [
        ("hydrostatic", hydrostatic_ladder),
        ("dam_break", dam_break_ladder),
        ("sloshing", sloshing_ladder),
        ("surge", surge_ladder),
        ("poiseuille", poiseuille_ladder),
        ("hydrostatic_3d_fine", hydrostatic_3d_fine),
        ("surface_tension", surface_tension_ladder),
        ("surface_tension_cost", surface_tension_cost),
    ];
    for (name, run) in cases {
        if only.as_deref().is_none_or(|o| o == name) {
            run();
        }
    }
}
