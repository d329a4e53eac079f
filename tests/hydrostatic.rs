//! Validation 1 and 7: a tank at rest. Floor pressure against rho0 g H, vertical force against
//! the weight, residual velocity against sqrt(g H), mass to round-off; 2D and 3D.

use slosh::validation::{Hydrostatic, example_scene, hydrostatic};

fn report(dimension: usize, r: &Hydrostatic) {
    eprintln!(
        "{dimension}D hydrostatic: floor pressure {:+.3} % of rho0 g H, vertical force {:+.4} % of the weight, moment {:+.4} % of W L/2, max |u| {:.2e} sqrt(gH)",
        100.0 * r.floor_pressure_error,
        100.0 * r.vertical_force_error,
        100.0 * r.moment_error,
        r.max_velocity
    );
}

#[test]
fn two_d_tank_at_rest_is_hydrostatic() {
    let r = hydrostatic::<2>(&example_scene("hydrostatic"), 3.0).unwrap();
    report(2, &r);
    assert!(r.floor_pressure_error.abs() < 0.01);
    assert!(r.vertical_force_error.abs() < 0.005);
    assert!(r.moment_error.abs() < 0.005);
    assert!(r.max_velocity < 1e-3);
    assert!(r.mass_constant);
}

/// 10 layers deep, 5 across: the residual velocity at this resolution is about 7e-3 sqrt(gH)
/// (docs/validation.md), so it is held to 1e-2 here; pressure and force meet the full bars.
#[test]
fn three_d_tank_at_rest_is_hydrostatic() {
    let r = hydrostatic::<3>(&example_scene("hydrostatic_3d"), 2.0).unwrap();
    report(3, &r);
    assert!(r.floor_pressure_error.abs() < 0.01);
    assert!(r.vertical_force_error.abs() < 0.005);
    assert!(r.moment_error.abs() < 0.005);
    assert!(r.max_velocity < 1e-2);
    assert!(r.mass_constant);
}
