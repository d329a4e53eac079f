//! The validation cases as measurements: each runs a scene and returns the numbers that are
//! compared with a reference (shared/reference). The tests assert on them at coarse
//! resolution; `examples/validation_study.rs` runs them on resolution ladders for docs/.

use crate::cosim::analysis;
use crate::run::diagnostics::Observer;
use crate::run::simulation::Simulation;
use crate::run::simulation::{KinematicsAt, TankKinematics};
use crate::run::standalone::{output_times, prescribed};
use crate::scene::{Motion, Scene};
use crate::solver::{Solver, SolverError};
use crate::studies::reference;

/// Steps a simulation of the scene through its output times, calling `sample` with its solver
/// at each; D must be the scene's dimension.
pub fn sample<const D: usize, T>(scene: &Scene, sample: impl FnMut(&Solver<D>) -> T) -> Result<Vec<T>, SolverError> {
    sample_moving(scene, &prescribed(scene), sample)
}

/// `sample` with the tank moved by `kinematics` instead of the scene's motion.
pub fn sample_moving<const D: usize, T>(
    scene: &Scene,
    kinematics: &KinematicsAt<'_>,
    mut sample: impl FnMut(&Solver<D>) -> T,
) -> Result<Vec<T>, SolverError> {
    let mut sim = Simulation::new(scene, kinematics(0.0))?;
    fn solver<'a, const D: usize>(sim: &'a Simulation, scene: &Scene) -> Result<&'a Solver<D>, SolverError> {
        sim.solver::<D>().ok_or(SolverError::Dimension { scene: scene.dimension, solver: D })
    }
    let mut out = vec![sample(solver(&sim, scene)?)];
    for t in output_times(scene).into_iter().skip(1) {
        sim.advance_to(t, &kinematics)?;
        out.push(sample(solver(&sim, scene)?));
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
            .filter(|&i| {
                p.position[i][D - 1] < scene.numerics.dx && (p.position[i][0] / scene.tank.length - 0.5).abs() < 0.25
            })
            .collect();
        // The bottom layer's pressure taken down to z = 0.
        let floor = bottom.iter().map(|&i| p.pressure[i] + p.density[i] * g * p.position[i][D - 1]).sum::<f64>()
            / bottom.len() as f64;
        (d.time, floor, -d.instant.force.z, d.max_velocity, d.fluid_mass, d.instant.moment.y)
    })?;
    let settled: Vec<_> = samples.iter().filter(|s| s.0 >= settled_from - 1e-9).collect();
    let n = settled.len() as f64;
    let weight = samples[0].4 * g;
    Ok(Hydrostatic {
        floor_pressure_error: settled.iter().map(|s| s.1).sum::<f64>()
            / n
            / (scene.fluid.density * g * scene.fill.height)
            - 1.0,
        vertical_force_error: settled.iter().map(|s| s.2).sum::<f64>() / n / weight - 1.0,
        moment_error: settled.iter().map(|s| s.5).sum::<f64>() / n / (weight * 0.5 * scene.tank.length) - 1.0,
        max_velocity: settled.iter().map(|s| s.3).fold(0.0, f64::max) / (g * scene.fill.height).sqrt(),
        mass_constant: samples.iter().all(|s| s.4 == samples[0].4),
    })
}

/// A 2D layer at rest in a tank pitched by a steady angle (issue 14, validation 1).
#[derive(Clone, Debug)]
pub struct SteadyTilt {
    /// The free surface's slope in tank axes, least squares over the probes, time-averaged.
    pub slope: f64,
    /// tan(theta): level in the world.
    pub expected_slope: f64,
    /// Moment about the pivot `tank.reference_point`, y, time-averaged [N m].
    pub moment: f64,
    /// Eq. 83.
    pub expected_moment: f64,
    /// The sloshing moment, y: the moment less the frozen layer's, time-averaged [N m].
    pub sloshing_moment: f64,
    /// Eq. 83 less the moment of the layer as built (its centroid at (L/2, H/2)) under the
    /// turned gravity.
    pub expected_sloshing_moment: f64,
}

/// Pitches the tank of a 2D layer scene by `theta` about y, held from t = 0 (gravity turned into
/// tank axes, eq. 82), and averages the surface slope and the moment over the whole first-mode
/// periods of the outputs from `settled_from` on; the scene's probes measure the surface.
pub fn steady_tilt(scene: &Scene, theta: f64, settled_from: f64) -> Result<SteadyTilt, SolverError> {
    let tilt = TankKinematics { angle: nalgebra::Vector3::new(0.0, theta, 0.0), ..TankKinematics::default() };
    let observer = Observer::new(scene);
    let xs: Vec<f64> = observer.probes.iter().map(|p| p[0]).collect();
    let samples = sample_moving::<2, _>(scene, &|_| tilt, |s| {
        let d = observer.observe(s);
        let slope = analysis::line_fit(&xs, &d.probes).1;
        (d.time, [slope, d.instant.moment.y, d.instant.sloshing_moment.y], d.fluid_mass)
    })?;
    let (l, mass, g) = (scene.tank.length, samples[0].2, vertical_gravity(scene));
    let depth = mass / (scene.fluid.density * l * scene.tank.width);
    // The ramp's sloshing outlives the run (the liquid's own damping is a few 1e-5 of critical):
    // the mean over whole first-mode periods leaves that mode out.
    let period = 2.0 * std::f64::consts::PI / reference::sloshing_frequency(1, l, depth, g, 0.0);
    let periods = ((samples.last().map_or(0.0, |s| s.0) - settled_from) / period + 1e-9).floor().max(1.0);
    let window = settled_from - 1e-9..settled_from + periods * period - 1e-9;
    let settled: Vec<_> = samples.iter().filter(|s| window.contains(&s.0)).collect();
    let mean = |k: usize| settled.iter().map(|s| s.1[k]).sum::<f64>() / settled.len() as f64;
    let [p_x, _, p_z] = scene.tank.reference_point;
    let expected_moment = reference::tilted_layer_moment(mass, g, l, depth, theta, [p_x, p_z]);
    let as_built = mass * g * ((0.5 * depth - p_z) * theta.sin() + (0.5 * l - p_x) * theta.cos());
    Ok(SteadyTilt {
        slope: mean(0),
        expected_slope: theta.tan(),
        moment: mean(1),
        expected_moment,
        sloshing_moment: mean(2),
        expected_sloshing_moment: expected_moment - as_built,
    })
}

/// The free surface of a 3D tank turning steadily about its vertical centre line (issue 14,
/// validation 2), against the forced vortex of eq. 87, at the last output.
#[derive(Clone, Debug)]
pub struct ForcedVortex {
    /// The largest |z - z_0 - omega^2 r^2 / (2 g)| over the probes, z_0 fitted (their mean of
    /// z - omega^2 r^2 / (2 g)) [m].
    pub worst_deviation: f64,
    /// omega^2 R^2 / (2 g) at the wall, R = L / 2: the rise the deviation is judged against [m].
    pub wall_rise: f64,
    /// The least-squares slope of z against r^2 over omega^2 / (2 g).
    pub curvature: f64,
    /// The fitted z_0, less the probes' mean reading at rest at t = 0 (their bias), and eq.
    /// 87's, both from the still level [m].
    pub centre: f64,
    pub expected_centre: f64,
}

/// Runs a 3D scene turning at a constant rate about z through the pivot (its motion's rate at
/// the end) and fits its probes' elevations at the last output.
pub fn forced_vortex(scene: &Scene) -> Result<ForcedVortex, SolverError> {
    let observer = Observer::new(scene);
    let outputs = sample::<3, _>(scene, |solver| observer.observe(solver))?;
    let (start, end) = (&outputs[0], outputs.last().expect("one output at least"));
    let bias = start.probes.iter().sum::<f64>() / start.probes.len() as f64;
    let omega = prescribed(scene)(end.time).angular_velocity.z;
    let (g, [p_x, p_y, _]) = (vertical_gravity(scene), scene.tank.reference_point);
    let radii: Vec<f64> = observer.probes.iter().map(|p| (p[0] - p_x).hypot(p[1] - p_y)).collect();
    let offsets: Vec<f64> =
        radii.iter().zip(&end.probes).map(|(&r, z)| z - reference::forced_vortex_rise(omega, g, r)).collect();
    let centre = offsets.iter().sum::<f64>() / offsets.len() as f64;
    let squares: Vec<f64> = radii.iter().map(|r| r * r).collect();
    Ok(ForcedVortex {
        worst_deviation: offsets.iter().map(|z| (z - centre).abs()).fold(0.0, f64::max),
        wall_rise: reference::forced_vortex_rise(omega, g, 0.5 * scene.tank.length),
        curvature: analysis::line_fit(&squares, &end.probes).1 / reference::forced_vortex_rise(omega, g, 1.0),
        centre: centre - bias,
        expected_centre: reference::forced_vortex_centre(omega, g, scene.tank.length, scene.tank.width),
    })
}

/// The moment of a 2D layer in a tank pitched harmonically about the centre of its floor line
/// (issue 14, validation 3).
#[derive(Clone, Debug)]
pub struct PitchResponse {
    /// The moment about the pivot, y, in phase with the pitch theta_0 sin(Omega t) [N m].
    pub in_phase: f64,
    /// Its component in quadrature (the damping's) [N m].
    pub quadrature: f64,
    /// Eq. 85 times theta_0 and tank.width.
    pub expected: f64,
}

/// Runs a 2D scene whose motion is a harmonic rotation about y, with the pivot at x = L/2, and
/// fits the moment about the pivot at the forcing frequency over the run's second half, the
/// free first mode that the ramp starts (at linear theory's omega_1) fitted out beside it.
pub fn pitch_response(scene: &Scene) -> Result<PitchResponse, SolverError> {
    let Motion::HarmonicRotation { amplitude, frequency, .. } = scene.motion else {
        panic!("the pitch response needs a harmonic rotation");
    };
    let observer = Observer::new(scene);
    let samples = sample::<2, _>(scene, |s| (s.time(), observer.observe(s).instant.moment.y))?;
    let (t, moment): (Vec<f64>, Vec<f64>) = samples.into_iter().unzip();
    let omega = 2.0 * std::f64::consts::PI * frequency;
    let (l, h, g, p_z) = (scene.tank.length, scene.fill.height, vertical_gravity(scene), scene.tank.reference_point[2]);
    let omega_1 = reference::sloshing_frequency(1, l, h, g, 0.0);
    let (in_phase, quadrature) =
        analysis::forced_components(&t, &moment, omega, omega_1, 0.5 * scene.output.end_time).expect("enough samples");
    let per_radian = reference::pitch_moment_per_radian(l, h, p_z, g, scene.fluid.density, omega, 200);
    Ok(PitchResponse { in_phase, quadrature, expected: per_radian * amplitude.to_radians() * scene.tank.width })
}

/// (T, Z, Z_exp): the dimensionless time, the front measured and the experiment's.
pub type FrontPoint = (f64, f64, f64);

/// Dam-break front against Martin & Moyce at their points with 1 <= T <= 3: (T, Z, Z_exp),
/// and the steps the run took.
pub fn dam_break_front(scene: &Scene) -> Result<(Vec<FrontPoint>, u64), SolverError> {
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
    Ok((
        reference::MARTIN_MOYCE_2_25_IN
            .iter()
            .filter(|(t, _)| (1.0..=3.0).contains(t))
            .map(|&(t, z)| (t, at(t), z))
            .collect(),
        steps,
    ))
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
    Ok((
        omega,
        reference::sloshing_frequency(
            1,
            scene.tank.length,
            scene.fill.height,
            vertical_gravity(scene),
            scene.resolve().sigma_over_rho,
        ),
        zeta,
    ))
}

/// Centre of mass and equivalent radius (of the circle or sphere of the liquid's volume at rest
/// density) of a droplet.
fn droplet_centre_radius<const D: usize>(s: &Solver<D>) -> (nalgebra::SVector<f64, D>, f64) {
    let p = &s.state().particles;
    let mass: f64 = p.fluid().map(|i| p.mass[i]).sum();
    let centre = p.fluid().map(|i| p.position[i] * p.mass[i]).sum::<nalgebra::SVector<f64, D>>() / mass;
    let volume = mass / s.config().eos.rho0;
    let radius = if D == 2 {
        (volume / std::f64::consts::PI).sqrt()
    } else {
        (3.0 * volume / (4.0 * std::f64::consts::PI)).cbrt()
    };
    (centre, radius)
}

/// A free droplet relaxed to rest: the pressure inside against Laplace's sigma/R (2D) or
/// 2 sigma/R (3D).
#[derive(Clone, Debug)]
pub struct Laplace {
    pub radius: f64,
    /// Mean pressure of the particles within R/2 of the centre, averaged over the outputs from
    /// `settled_from` on.
    pub pressure_jump: f64,
    pub expected: f64,
    /// Largest liquid speed over the same outputs (the parasitic currents).
    pub max_velocity: f64,
    /// Largest and smallest distance of the outermost particles from the centre, over R, at the end.
    pub outer_radius_range: (f64, f64),
}

impl Laplace {
    pub fn error(&self) -> f64 {
        self.pressure_jump / self.expected - 1.0
    }
}

pub fn laplace<const D: usize>(scene: &Scene, settled_from: f64) -> Result<Laplace, SolverError> {
    let samples = sample::<D, _>(scene, |s| {
        let (centre, radius) = droplet_centre_radius(s);
        let p = &s.state().particles;
        let inner: Vec<usize> = p.fluid().filter(|&i| (p.position[i] - centre).norm() < 0.5 * radius).collect();
        let pressure = inner.iter().map(|&i| p.pressure[i]).sum::<f64>() / inner.len() as f64;
        let speed = p.fluid().map(|i| p.velocity[i].norm()).fold(0.0, f64::max);
        let distances: Vec<f64> = p.fluid().map(|i| (p.position[i] - centre).norm() / radius).collect();
        (s.time(), radius, pressure, speed, distances)
    })?;
    let settled: Vec<_> = samples.iter().filter(|s| s.0 >= settled_from - 1e-9).collect();
    let radius = samples[0].1;
    // The outermost particles: those beyond R - dx.
    let shell = 1.0 - scene.numerics.dx / radius;
    let last = &samples[samples.len() - 1].4;
    let outer = last.iter().filter(|&&d| d > shell);
    Ok(Laplace {
        radius,
        pressure_jump: settled.iter().map(|s| s.2).sum::<f64>() / settled.len() as f64,
        expected: (D - 1) as f64 * scene.surface_tension.sigma / radius,
        max_velocity: settled.iter().map(|s| s.3).fold(0.0, f64::max),
        outer_radius_range: (outer.clone().copied().fold(0.0, f64::max), outer.copied().fold(f64::MAX, f64::min)),
    })
}

/// Mode-2 oscillation of a free 2D droplet, read off the swing of its second moment
/// sum m (x^2 - z^2): (measured omega, omega_2 of (n^3 - n) sigma / (rho R^3), damping ratio).
pub fn droplet_oscillation(scene: &Scene) -> Result<(f64, f64, f64), SolverError> {
    let series = sample::<2, _>(scene, |s| {
        let (centre, radius) = droplet_centre_radius(s);
        let p = &s.state().particles;
        let moment = p.fluid().map(|i| {
            let d = p.position[i] - centre;
            p.mass[i] * (d[0] * d[0] - d[1] * d[1])
        });
        (s.time(), moment.sum::<f64>(), radius)
    })?;
    let radius = series[0].2;
    let (t, v): (Vec<f64>, Vec<f64>) = series.into_iter().map(|(t, v, _)| (t, v)).unzip();
    let (omega, zeta) = analysis::damped_frequency(&t, &v).unwrap_or((f64::NAN, f64::NAN));
    Ok((omega, reference::droplet_frequency_2d(2, scene.surface_tension.sigma, scene.fluid.density, radius), zeta))
}

/// Contact angle [radians] of particles of volumes V_i at heights z_i above the floor, taken as
/// a cap: from the centroid height sum V_i z_i / sum V_i and the volume sum V_i through
/// reference::cap_centroid_ratio. A moment of every particle, not the top one alone, whose
/// height is known only to a spacing (tests below).
pub fn cap_contact_angle<const D: usize>(heights_and_volumes: impl Iterator<Item = (f64, f64)>) -> f64 {
    let (moment, volume) = heights_and_volumes.fold((0.0, 0.0), |(m, v), (z, dv)| (m + z * dv, v + dv));
    reference::cap_angle::<D>(moment / volume, volume)
}

/// Contact angle [degrees] of a sessile droplet on the floor, averaged over the outputs from
/// 75 % of the run on (the residual capillary oscillation), volumes at rest density.
pub fn sessile_contact_angle<const D: usize>(scene: &Scene) -> Result<f64, SolverError> {
    let samples = sample::<D, _>(scene, |s| {
        let p = &s.state().particles;
        let rho0 = s.config().eos.rho0;
        (s.time(), cap_contact_angle::<D>(p.fluid().map(|i| (p.position[i][D - 1], p.mass[i] / rho0))))
    })?;
    let settled: Vec<f64> =
        samples.iter().filter(|s| s.0 >= 0.75 * scene.output.end_time - 1e-9).map(|s| s.1).collect();
    Ok((settled.iter().sum::<f64>() / settled.len() as f64).to_degrees())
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
    let Motion::Harmonic { amplitude, frequency, ramp_time, .. } = scene.motion else {
        panic!("forced_surge needs a harmonic scene")
    };
    let omega = 2.0 * std::f64::consts::PI * frequency;
    let observer = Observer::new(scene);
    let rows = sample::<2, _>(scene, |s| observer.observe(s))?;
    let t: Vec<f64> = rows.iter().map(|d| d.time).collect();
    let amplitude_of = |v: Vec<f64>| analysis::amplitude_at(&t, &v, omega, ramp_time).unwrap_or(f64::NAN);
    let (expected_force, expected_sloshing_force) = reference::surge_force_amplitude(
        scene.tank.length,
        scene.fill.height,
        vertical_gravity(scene),
        scene.resolve().sigma_over_rho,
        rows[0].fluid_mass,
        amplitude,
        omega,
    );
    Ok(Surge {
        force: amplitude_of(rows.iter().map(|d| d.instant.force.x).collect()),
        expected_force,
        sloshing_force: amplitude_of(rows.iter().map(|d| d.instant.sloshing_force.x).collect()),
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
        let worst = p
            .fluid()
            .map(|i| (p.velocity[i][0] - reference::poiseuille_velocity(p.position[i][1], t, width, nu, force)).abs())
            .fold(0.0, f64::max);
        (t, worst / u_max)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The measurement on lattices (spacing R/20, rows dx/2 above the floor as the solver starts
    /// them) that fill exact circular caps of 60, 90 and 120 deg, the apex swept through a
    /// spacing and the columns through half a spacing: within 1.2 deg of the cap's angle.
    #[test]
    fn cap_contact_angle_recovers_lattice_caps() {
        let dx = 1.0 / 20.0;
        for theta in [60f64, 90.0, 120.0].map(f64::to_radians) {
            for k in 0..10 {
                let radius = 1.0 + 0.1 * k as f64 * dx / (1.0 - theta.cos());
                let centre = -radius * theta.cos();
                for shift in [0.0, 0.5] {
                    let n = (3.0 * radius / dx) as i64;
                    let points = (-n..n)
                        .flat_map(|i| (0..n).map(move |m| (((i as f64) + 0.5 + shift) * dx, (m as f64 + 0.5) * dx)));
                    let inside = points
                        .filter(|&(x, z)| x * x + (z - centre).powi(2) < radius * radius)
                        .map(|(_, z)| (z, dx * dx));
                    let error = (cap_contact_angle::<2>(inside) - theta).to_degrees();
                    assert!(
                        error.abs() < 1.2,
                        "theta {} deg, R {radius}, shift {shift}: {error:+.2} deg",
                        theta.to_degrees()
                    );
                }
            }
        }
    }
}
