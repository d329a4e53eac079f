//! Validation 1 and 7: a tank at rest. Floor pressure against rho0 g H, vertical force against
//! the weight, moment against W L/2, residual velocity against sqrt(g H), mass to round-off;
//! 2D and 3D.

use slosh::studies::scenes::example_scene;
use slosh::studies::validation::Hydrostatic;

/// The bars of the issue: pressure 1 %, force and moment 0.5 %, mass exact; the velocity bound
/// is the caller's.
fn check(dimension: usize, r: Hydrostatic, velocity_bound: f64) {
    eprintln!(
        "{dimension}D hydrostatic: floor pressure {:+.3} % of rho0 g H, vertical force {:+.4} % of the weight, moment {:+.4} % of W L/2, max |u| {:.2e} sqrt(gH)",
        100.0 * r.floor_pressure_error,
        100.0 * r.vertical_force_error,
        100.0 * r.moment_error,
        r.max_velocity
    );
    assert!(r.floor_pressure_error.abs() < 0.01);
    assert!(r.vertical_force_error.abs() < 0.005);
    assert!(r.moment_error.abs() < 0.005);
    assert!(r.max_velocity < velocity_bound);
    assert!(r.mass_constant);
}

#[test]
fn two_d_tank_at_rest_is_hydrostatic() {
    check(2, slosh::studies::validation::hydrostatic::<2>(&example_scene("hydrostatic"), 3.0).unwrap(), 1e-3);
}

/// 10 layers deep, 5 across: the residual velocity at this resolution is about 6e-3 sqrt(gH)
/// (docs/validation.md), so it is held to 1e-2 here; pressure, force and moment meet the bars.
#[test]
fn three_d_tank_at_rest_is_hydrostatic() {
    check(3, slosh::studies::validation::hydrostatic::<3>(&example_scene("hydrostatic_3d"), 2.0).unwrap(), 1e-2);
}
