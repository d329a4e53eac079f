//! Validation 5: body-force-driven Poiseuille flow between plates, periodic along the flow,
//! against the series solution of Morris, Fox & Zhu (1997): 2 % at steady state, 5 % during
//! the transient.

use slosh::studies::scenes::example_scene;
use slosh::studies::validation::poiseuille;

#[test]
fn velocity_profile_matches_the_series_solution() {
    let errors = poiseuille(&example_scene("poiseuille")).unwrap();
    for &(t, e) in errors.iter().filter(|(t, _)| [0.1, 0.2, 0.4, 1.0].iter().any(|c| (t - c).abs() < 1e-9)) {
        eprintln!("Poiseuille t = {t:.2} s: max |v - v_Morris| = {:.3} % of u_max", 100.0 * e);
        let tolerance = if t >= 1.0 - 1e-9 { 0.02 } else { 0.05 };
        assert!(e < tolerance, "t = {t}: error {e}");
    }
}
