//! Validation 5: body-force-driven Poiseuille flow between plates, periodic along the flow,
//! against the series solution of Morris, Fox & Zhu (1997): 2 % at steady state, 5 % during
//! the transient.

use slosh::scene::{LaminarOperator, Scene};
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::poiseuille;

/// The channel's profile against the series solution at t = 0.1, 0.2, 0.4 and 1 s.
fn meets_the_series_solution(scene: &Scene, operator: &str) {
    let errors = poiseuille(scene).unwrap();
    for &(t, e) in errors.iter().filter(|(t, _)| [0.1, 0.2, 0.4, 1.0].iter().any(|c| (t - c).abs() < 1e-9)) {
        eprintln!("Poiseuille, {operator}, t = {t:.2} s: max |v - v_Morris| = {:.3} % of u_max", 100.0 * e);
        let tolerance = if t >= 1.0 - 1e-9 { 0.02 } else { 0.05 };
        assert!(e < tolerance, "t = {t}: error {e}");
    }
}

#[test]
fn velocity_profile_matches_the_series_solution() {
    meets_the_series_solution(&example_scene("poiseuille"), "eq. 50");
}

/// Eq. 92 takes the middle of the channel (12 of its 20 rows are farther than a kernel support
/// from both plates) and eq. 50 the rows by the plates; docs/validation.md 6g.
#[test]
fn with_the_stress_operator_the_velocity_profile_matches_the_series_solution() {
    let mut scene = example_scene("poiseuille");
    scene.numerics.laminar_operator = LaminarOperator::Stress;
    meets_the_series_solution(&scene, "eq. 92");
}

/// Eq. 79 tends to nu lap u + 2 nu grad div u (Monaghan 2005), so its longitudinal modes diffuse
/// at 3 nu and its explicit step is a third of eq. 50's (`LaminarOperator::stiffest_viscosity`,
/// eq. 60). At eq. 50's step this channel was refused at t = 0.131 s (a density 20 % low). Its
/// profile misses the series solution's 2 % bar (3.7 % at 20 across, 3.8 % at 40,
/// docs/validation.md 5), so the test asserts that the run reaches steady state, not its error.
#[test]
fn the_monaghan_cleary_operator_runs_the_channel_within_its_step_limit() {
    let mut scene = example_scene("poiseuille");
    scene.numerics.laminar_operator = LaminarOperator::MonaghanCleary;
    let errors = poiseuille(&scene).expect("eq. 79 runs at a third of eq. 50's viscous step");
    let (end, error) = *errors.last().expect("samples");
    eprintln!("eq. 79: t = {end:.2} s, max |v - v_Morris| = {:.3} % of u_max", 100.0 * error);
    assert!((end - scene.output.end_time).abs() < 1e-9, "the run ended at {end} s");
}
