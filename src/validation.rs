//! The validation cases as measurements: each runs a scene and returns the numbers that are
//! compared with a reference (shared/reference). The tests assert on them at coarse
//! resolution; `examples/validation_study.rs` runs them on resolution ladders for docs/.

use crate::analysis;
use crate::diagnostics::Observer;
use crate::reference;
use crate::run::{output_times, prescribed};
use crate::scene::{Motion, Scene};
use crate::solver::{Solver, SolverError};

/// Steps a solver through the scene's output times, calling `sample` at each.
pub fn sample<const D: usize, T>(scene: &Scene, mut sample: impl FnMut(&Solver<D>) -> T) -> Result<Vec<T>, SolverError> {
    let kinematics = prescribed(scene);
    let mut solver = Solver::<D>::new(scene, kinematics(0.0))?;
    let mut out = vec![sample(&solver)];
    for t in output_times(scene).into_iter().skip(1) {
        solver.advance_to(t, &kinematics)?;
        out.push(sample(&solver));
    }
    Ok(out)
}

fn vertical_gravity(scene: &Scene) -> f64 {
    -scene.fluid.gravity[2]
}

/// A tank at rest, averaged over the outputs from `settled_from` on.
#[derive(Clone, Debug)]
pub struct Hydrostatic {
    /// Floor pressure / (rho0 g H) - 1, middle half of the floor.
    pub floor_pressure_error: f64,
    /// Vertical force / weight - 1.
    pub vertical_force_error: f64,
    /// Moment about the tank origin / (weight x L/2) - 1: the weight acts at mid-length.
    pub moment_error: f64,
    /// Largest liquid speed / sqrt(g H).
    pub max_velocity: f64,
    /// Whether the liquid mass stayed the same to the last bit.
    pub mass_constant: bool,
}

pub fn hydrostatic<const D: usize>(scene: &Scene, settled_from: f64) -> Result<Hydrostatic, SolverError> {
    let g = vertical_gravity(scene);
    let observer = Observer::new(scene);
    let samples = sample::<D, _>(scene, |s| {
        let d = observer.observe(s);
        let p = &s.state().particles;
        let bottom: Vec<usize> = p
            .fluid()
            .filter(|&i| p.position[i][D - 1] < scene.numerics.dx && (p.position[i][0] / scene.tank.length - 0.5).abs() < 0.25)
            .collect();
        // The bottom layer's pressure taken down to z = 0.
        let floor = bottom.iter().map(|&i| p.pressure[i] + p.density[i] * g * p.position[i][D - 1]).sum::<f64>() / bottom.len() as f64;
        (d.time, floor, -d.force.z, d.max_velocity, d.fluid_mass, d.moment.y)
    })?;
    let settled: Vec<_> = samples.iter().filter(|s| s.0 >= settled_from - 1e-9).collect();
    let n = settled.len() as f64;
    let weight = samples[0].4 * g;
    Ok(Hydrostatic {
        floor_pressure_error: settled.iter().map(|s| s.1).sum::<f64>() / n / (scene.fluid.density * g * scene.fill.height) - 1.0,
        vertical_force_error: settled.iter().map(|s| s.2).sum::<f64>() / n / weight - 1.0,
        moment_error: settled.iter().map(|s| s.5).sum::<f64>() / n / (weight * 0.5 * scene.tank.length) - 1.0,
        max_velocity: settled.iter().map(|s| s.3).fold(0.0, f64::max) / (g * scene.fill.height).sqrt(),
        mass_constant: samples.iter().all(|s| s.4 == samples[0].4),
    })
}

/// Dam-break front against Martin & Moyce at their points with 1 <= T <= 3: (T, Z, Z_exp),
/// and the steps the run took.
pub fn dam_break_front(scene: &Scene) -> Result<(Vec<(f64, f64, f64)>, u64), SolverError> {
    let a = scene.fill.column_length.expect("a dam-break scene has a column");
    let g = vertical_gravity(scene);
    let mut steps = 0;
    let series = sample::<2, _>(scene, |s| {
        let p = &s.state().particles;
        let front = p.fluid().map(|i| p.position[i][0]).fold(f64::MIN, f64::max);
        steps = s.state().steps;
        (s.time() * (2.0 * g / a).sqrt(), front / a)
    })?;
    let at = |t: f64| {
        let k = series.partition_point(|&(ti, _)| ti < t);
        let ((t0, z0), (t1, z1)) = (series[k - 1], series[k]);
        z0 + (z1 - z0) * (t - t0) / (t1 - t0)
    };
    Ok((reference::MARTIN_MOYCE_2_25_IN.iter().filter(|(t, _)| (1.0..=3.0).contains(t)).map(|&(t, z)| (t, at(t), z)).collect(), steps))
}

/// First-mode free decay: (measured omega, linear theory omega, damping ratio), read off the
/// swing of the liquid's centre of mass.
pub fn free_decay<const D: usize>(scene: &Scene) -> Result<(f64, f64, f64), SolverError> {
    let series = sample::<D, _>(scene, |s| {
        let p = &s.state().particles;
        let m: f64 = p.fluid().map(|i| p.mass[i]).sum();
        (s.time(), p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / m)
    })?;
    let (t, x): (Vec<f64>, Vec<f64>) = series.into_iter().unzip();
    let (omega, zeta) = analysis::damped_frequency(&t, &x).unwrap_or((f64::NAN, f64::NAN));
    Ok((omega, reference::sloshing_frequency(1, scene.tank.length, scene.fill.height, vertical_gravity(scene), 0.0), zeta))
}

/// Forced surge: amplitudes of the total and the sloshing force at the forcing frequency,
/// measured after the ramp, with linear potential theory's.
#[derive(Clone, Debug)]
pub struct Surge {
    pub force: f64,
    pub expected_force: f64,
    pub sloshing_force: f64,
    pub expected_sloshing_force: f64,
}

impl Surge {
    /// Relative errors of the total and the sloshing amplitude.
    pub fn errors(&self) -> (f64, f64) {
        (self.force / self.expected_force - 1.0, self.sloshing_force / self.expected_sloshing_force - 1.0)
    }
}

pub fn forced_surge(scene: &Scene) -> Result<Surge, SolverError> {
    let Motion::Harmonic { amplitude, frequency, ramp_time, .. } = scene.motion else { panic!("forced_surge needs a harmonic scene") };
    let omega = 2.0 * std::f64::consts::PI * frequency;
    let observer = Observer::new(scene);
    let rows = sample::<2, _>(scene, |s| observer.observe(s))?;
    let t: Vec<f64> = rows.iter().map(|d| d.time).collect();
    let amplitude_of = |v: Vec<f64>| analysis::amplitude_at(&t, &v, omega, ramp_time).unwrap_or(f64::NAN);
    let (expected_force, expected_sloshing_force) =
        reference::surge_force_amplitude(scene.tank.length, scene.fill.height, vertical_gravity(scene), rows[0].fluid_mass, amplitude, omega);
    Ok(Surge {
        force: amplitude_of(rows.iter().map(|d| d.force.x).collect()),
        expected_force,
        sloshing_force: amplitude_of(rows.iter().map(|d| d.sloshing_force.x).collect()),
        expected_sloshing_force,
    })
}

/// Poiseuille flow: at each output, max |v - v_Morris| / u_max over the liquid.
pub fn poiseuille(scene: &Scene) -> Result<Vec<(f64, f64)>, SolverError> {
    let (width, nu, force) = (scene.tank.height, scene.fluid.viscosity, scene.fluid.gravity[0]);
    let u_max = force * width * width / (8.0 * nu);
    sample::<2, _>(scene, |s| {
        let p = &s.state().particles;
        let t = s.time();
        let worst = p.fluid().map(|i| (p.velocity[i][0] - reference::poiseuille_velocity(p.position[i][1], t, width, nu, force)).abs()).fold(0.0, f64::max);
        (t, worst / u_max)
    })
}

/// The scenes under examples/scenes, built into the library so tools find them anywhere.
const EXAMPLE_SCENES: [(&str, &str); 9] = [
    ("dam_break", include_str!("../examples/scenes/dam_break.toml")),
    ("forced_surge", include_str!("../examples/scenes/forced_surge.toml")),
    ("free_decay", include_str!("../examples/scenes/free_decay.toml")),
    ("free_decay_3d", include_str!("../examples/scenes/free_decay_3d.toml")),
    ("hydrostatic", include_str!("../examples/scenes/hydrostatic.toml")),
    ("hydrostatic_3d", include_str!("../examples/scenes/hydrostatic_3d.toml")),
    ("millimetre_tank", include_str!("../examples/scenes/millimetre_tank.toml")),
    ("poiseuille", include_str!("../examples/scenes/poiseuille.toml")),
    ("table_motion", include_str!("../examples/scenes/table_motion.toml")),
];

/// One of the scenes under examples/scenes, by file stem.
pub fn example_scene(name: &str) -> Scene {
    let (_, text) = EXAMPLE_SCENES.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("no example scene {name}"));
    Scene::from_toml_str(text).unwrap_or_else(|e| panic!("examples/scenes/{name}.toml: {e}"))
}
