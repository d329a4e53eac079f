//! Helpers shared by the validation tests: running a scene and reading frequencies and
//! amplitudes off its time series.
#![allow(dead_code)]

use slosh::frame::TankKinematics;
use slosh::run::{RunOptions, prescribed};
use slosh::scene::Scene;
use slosh::solver::Solver;

pub use slosh::diagnostics::Diagnostics;

/// Runs a scene to its end time without writing files.
pub fn run(scene: &Scene) -> Vec<Diagnostics> {
    scene.validate().expect("test scene is valid");
    slosh::run::run(scene, RunOptions { out_dir: None, on_output: Box::new(|_| {}) }).expect("run succeeds")
}

/// Steps a 2D or 3D solver through the output times, calling `sample` at each.
pub fn sample<const D: usize, T>(scene: &Scene, mut sample: impl FnMut(&Solver<D>) -> T) -> Vec<T> {
    scene.validate().expect("test scene is valid");
    let kinematics = prescribed(scene);
    let mut solver = Solver::<D>::new(scene, kinematics(0.0)).expect("solver starts");
    let mut out = vec![sample(&solver)];
    for t in slosh::run::output_times(scene).into_iter().skip(1) {
        solver.advance_to(t, &kinematics).expect("step succeeds");
        out.push(sample(&solver));
    }
    out
}

/// Horizontal position of the liquid's centre of mass.
pub fn centre_of_mass_x<const D: usize>(solver: &Solver<D>) -> f64 {
    let p = &solver.state().particles;
    let m: f64 = p.fluid().map(|i| p.mass[i]).sum();
    p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / m
}

/// Mean period between upward zero crossings of (v - mean), crossings linearly interpolated.
pub fn period_from_crossings(t: &[f64], v: &[f64]) -> f64 {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let crossings: Vec<f64> = (1..v.len())
        .filter(|&k| v[k - 1] - mean < 0.0 && v[k] - mean >= 0.0)
        .map(|k| {
            let (a, b) = (v[k - 1] - mean, v[k] - mean);
            t[k - 1] + (t[k] - t[k - 1]) * (-a / (b - a))
        })
        .collect();
    assert!(crossings.len() >= 2, "need two upward crossings, found {}", crossings.len());
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// Residual and coefficients of the least-squares fit of
/// v(t) = exp(-lambda t) (a cos(omega t) + b sin(omega t)) + c.
fn damped_fit(t: &[f64], v: &[f64], omega: f64, lambda: f64) -> (f64, nalgebra::Vector3<f64>) {
    let basis = |ti: f64| nalgebra::Vector3::new((-lambda * ti).exp() * (omega * ti).cos(), (-lambda * ti).exp() * (omega * ti).sin(), 1.0);
    let mut ata = nalgebra::Matrix3::<f64>::zeros();
    let mut atb = nalgebra::Vector3::<f64>::zeros();
    for (&ti, &vi) in t.iter().zip(v) {
        let r = basis(ti);
        ata += r * r.transpose();
        atb += r * vi;
    }
    let c = ata.try_inverse().expect("well-posed fit") * atb;
    let residual = t.iter().zip(v).map(|(&ti, &vi)| (basis(ti).dot(&c) - vi).powi(2)).sum();
    (residual, c)
}

/// Minimiser of a unimodal f on [lo, hi] by golden-section search.
fn golden(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (a, b) = (hi - r * (hi - lo), lo + r * (hi - lo));
        if f(a) < f(b) { hi = b } else { lo = a }
    }
    0.5 * (lo + hi)
}

/// Angular frequency and damping ratio of a damped oscillation, by least squares around the
/// zero-crossing estimate.
pub fn damped_frequency(t: &[f64], v: &[f64]) -> (f64, f64) {
    let guess = 2.0 * std::f64::consts::PI / period_from_crossings(t, v);
    let best_lambda = |omega: f64| golden(0.0, 0.3 * omega, |l| damped_fit(t, v, omega, l).0);
    let omega = golden(0.85 * guess, 1.15 * guess, |w| damped_fit(t, v, w, best_lambda(w)).0);
    (omega, best_lambda(omega) / omega)
}

/// Amplitude of the component at angular frequency omega, by least squares on
/// {sin, cos, 1} over the samples with t >= t_from.
pub fn amplitude_at(t: &[f64], v: &[f64], omega: f64, t_from: f64) -> f64 {
    let rows: Vec<[f64; 3]> = t.iter().filter(|&&ti| ti >= t_from).map(|&ti| [(omega * ti).sin(), (omega * ti).cos(), 1.0]).collect();
    let values: Vec<f64> = t.iter().zip(v).filter(|(ti, _)| **ti >= t_from).map(|(_, vi)| *vi).collect();
    let mut ata = nalgebra::Matrix3::<f64>::zeros();
    let mut atb = nalgebra::Vector3::<f64>::zeros();
    for (r, y) in rows.iter().zip(&values) {
        let r = nalgebra::Vector3::from(*r);
        ata += r * r.transpose();
        atb += r * *y;
    }
    let c = ata.try_inverse().expect("well-posed fit") * atb;
    c[0].hypot(c[1])
}

pub fn times(rows: &[Diagnostics]) -> Vec<f64> {
    rows.iter().map(|d| d.time).collect()
}

/// The motion function of a tank at rest.
pub fn at_rest(_t: f64) -> TankKinematics {
    TankKinematics::default()
}
