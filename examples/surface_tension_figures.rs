//! The figures of docs/validation.md's surface-tension section, from the validation scenes at
//! their committed resolutions: the sessile droplet's particles against the circular cap of its
//! contact angle, the relaxed 2D droplet's pressure against Laplace's jump, the mode-2
//! droplet's second moment, and the capillary tank's free decay with and without surface
//! tension.
//!
//!     cargo run --release --example surface_tension_figures -- [--out docs/figures]

#[path = "support/figure.rs"]
mod figure;

use clap::Parser;
use figure::{Curve, Panel};
use plotters::style::{BLACK, BLUE, RED, RGBColor};
use slosh::run::standalone::{RunOptions, run};
use slosh::scene::{Scene, SurfaceTensionModel};
use slosh::solver::Solver;
use slosh::studies::reference;
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::sample;
use std::error::Error;
use std::path::{Path, PathBuf};

#[derive(Parser, Debug)]
struct Options {
    #[arg(long, default_value = "docs/figures")]
    out: PathBuf,
}

/// Liquid particles (x, z) and volumes m / rho0 of a solver.
fn liquid<const D: usize>(solver: &Solver<D>) -> Vec<(f64, f64, f64)> {
    let p = &solver.state().particles;
    let rho0 = solver.config().eos.rho0;
    p.fluid().map(|i| (p.position[i][0], p.position[i][D - 1], p.mass[i] / rho0)).collect()
}

/// The liquid's area (volume per unit width) and its centroid (x, z).
fn area_and_centroid(particles: &[(f64, f64, f64)]) -> (f64, f64, f64) {
    let area: f64 = particles.iter().map(|p| p.2).sum();
    (
        area,
        particles.iter().map(|p| p.0 * p.2).sum::<f64>() / area,
        particles.iter().map(|p| p.1 * p.2).sum::<f64>() / area,
    )
}

/// The solver at the scene's end time.
fn settled<const D: usize>(scene: &Scene) -> Result<Solver<D>, Box<dyn Error>> {
    let kinematics = slosh::run::standalone::prescribed(scene);
    let mut solver = Solver::<D>::new(scene, kinematics(0.0))?;
    solver.advance_to(scene.output.end_time, &kinematics)?;
    Ok(solver)
}

/// The 2D circular cap of contact angle theta and area `area` on the floor, centred at x_c:
/// R^2 (theta - sin theta cos theta) = A (shared/reference/analytic.md).
fn cap_outline(theta: f64, area: f64, x_c: f64) -> Vec<(f64, f64)> {
    let radius = reference::circular_cap_radius(theta, area);
    (0..=100)
        .map(|k| -theta + 2.0 * theta * k as f64 / 100.0)
        .map(|phi| (x_c + radius * phi.sin(), radius * (phi.cos() - theta.cos())))
        .collect()
}

/// Two invisible corners that give a panel the aspect of its plotting area, so that a circle
/// looks round: x over [x_c - w/2, x_c + w/2], z from 0.
fn true_aspect(x_c: f64, width: f64) -> Curve<'static> {
    const PLOT_ASPECT: f64 = 2.85;
    Curve {
        points: vec![(x_c - 0.5 * width, 0.0), (x_c + 0.5 * width, width / PLOT_ASPECT)],
        colour: BLACK,
        label: "",
        lines: false,
        markers: false,
    }
}

fn sessile(out: &Path) -> Result<(), Box<dyn Error>> {
    let mut panels = Vec::new();
    for theta in [60.0f64, 90.0, 120.0] {
        let mut scene = example_scene("sessile_droplet");
        scene.surface_tension.contact_angle = theta;
        let particles = liquid(&settled::<2>(&scene)?);
        let (area, x_c, _) = area_and_centroid(&particles);
        let mm = |points: Vec<(f64, f64)>| points.into_iter().map(|(x, z)| (1e3 * x, 1e3 * z)).collect();
        let label = if theta == 60.0 { "circular cap of the prescribed angle" } else { "" };
        panels.push(Panel {
            x_label: "x [mm]",
            y_label: "z [mm]",
            curves: vec![
                Curve {
                    points: mm(particles.iter().map(|p| (p.0, p.1)).collect()),
                    colour: BLUE,
                    label: "",
                    lines: false,
                    markers: true,
                },
                Curve {
                    points: mm(cap_outline(theta.to_radians(), area, x_c)),
                    colour: RED,
                    label,
                    lines: true,
                    markers: false,
                },
                true_aspect(1e3 * x_c, 4.2),
            ],
        });
        eprintln!("sessile droplet at {theta} deg drawn");
    }
    let dx = example_scene("sessile_droplet").numerics.dx;
    let title = format!("Sessile droplets, CSF, 60 / 90 / 120 degrees, dx = {:.0} um, t = 40 ms", 1e6 * dx);
    figure::draw(&out.join("surface_tension_sessile.png"), &title, &panels)
}

fn laplace(out: &Path) -> Result<(), Box<dyn Error>> {
    let scene = example_scene("laplace_2d");
    let solver = settled::<2>(&scene)?;
    let particles = liquid(&solver);
    let (area, x_c, z_c) = area_and_centroid(&particles);
    let radius = (area / std::f64::consts::PI).sqrt();
    let p = &solver.state().particles;
    let profile: Vec<(f64, f64)> = p
        .fluid()
        .map(|i| (((p.position[i][0] - x_c).powi(2) + (p.position[i][1] - z_c).powi(2)).sqrt() / radius, p.pressure[i]))
        .collect();
    let jump = scene.surface_tension.sigma / radius;
    let laplace = vec![(0.0, jump), (1.0, jump), (1.0, 0.0), (1.1, 0.0)];
    let panels = [Panel {
        x_label: "r / R",
        y_label: "pressure [Pa]",
        curves: vec![
            Curve { points: profile, colour: BLUE, label: "particles", lines: false, markers: true },
            Curve { points: laplace, colour: RED, label: "Laplace: sigma / R inside", lines: true, markers: false },
        ],
    }];
    figure::draw(&out.join("surface_tension_laplace.png"), "2D droplet relaxed from a square, CSF, R/20", &panels)
}

fn droplet_mode_two(out: &Path) -> Result<(), Box<dyn Error>> {
    let scene = example_scene("droplet_oscillation");
    let series = sample::<2, _>(&scene, |s| {
        let particles = liquid(s);
        let (area, x_c, z_c) = area_and_centroid(&particles);
        let moment = particles.iter().map(|p| p.2 * ((p.0 - x_c).powi(2) - (p.1 - z_c).powi(2))).sum::<f64>() / area;
        (1e3 * s.time(), 1e6 * moment)
    })?;
    let (area, _, _) = area_and_centroid(&liquid(&Solver::<2>::new(&scene, Default::default())?));
    let omega = reference::droplet_frequency_2d(
        2,
        scene.surface_tension.sigma,
        scene.fluid.density,
        (area / std::f64::consts::PI).sqrt(),
    );
    let start = series[0].1;
    let theory = series.iter().map(|&(t, _)| (t, start * (omega * 1e-3 * t).cos())).collect();
    let panels = [Panel {
        x_label: "t [ms]",
        y_label: "<x^2 - z^2> [mm^2]",
        curves: vec![
            Curve { points: series, colour: BLUE, label: "SPH", lines: true, markers: false },
            Curve {
                points: theory,
                colour: RED,
                label: "omega_2^2 = 6 sigma / (rho R^3), undamped",
                lines: true,
                markers: false,
            },
        ],
    }];
    figure::draw(&out.join("surface_tension_droplet_mode2.png"), "2D droplet, mode n = 2 from an ellipse, CSF", &panels)
}

fn capillary_sloshing(out: &Path) -> Result<(), Box<dyn Error>> {
    let with = example_scene("capillary_sloshing");
    let mut without = with.clone();
    without.surface_tension.model = SurfaceTensionModel::None;
    let elevation = |scene: &Scene| -> Result<Vec<(f64, f64)>, Box<dyn Error>> {
        let rows = run(scene, RunOptions { out_dir: None, on_output: Box::new(|_| {}) })?;
        Ok(rows.iter().map(|d| (1e3 * d.time, 1e3 * d.probes[0])).collect())
    };
    let panels = [Panel {
        x_label: "t [ms]",
        y_label: "elevation at the left probe [mm]",
        curves: vec![
            Curve {
                points: elevation(&with)?,
                colour: BLUE,
                label: "sigma = 0.0728 N/m, 90 degrees",
                lines: true,
                markers: false,
            },
            Curve {
                points: elevation(&without)?,
                colour: RGBColor(0, 150, 0),
                label: "surface tension off",
                lines: true,
                markers: false,
            },
        ],
    }];
    figure::draw(
        &out.join("surface_tension_capillary_sloshing.png"),
        "Free decay of the 11.3 mm tank, L/40, free-slip walls",
        &panels,
    )
}

fn main() -> Result<(), Box<dyn Error>> {
    figure::register_system_font()?;
    let options = Options::parse();
    std::fs::create_dir_all(&options.out)?;
    sessile(&options.out)?;
    laplace(&options.out)?;
    droplet_mode_two(&options.out)?;
    capillary_sloshing(&options.out)?;
    eprintln!("wrote the surface-tension figures under {}", options.out.display());
    Ok(())
}
