//! Validation 1 and 7: a tank at rest. Floor pressure against rho0 g H, vertical force against
//! the weight, moment against W L/2, residual velocity against sqrt(g H), mass to round-off;
//! 2D and 3D.

use slosh::scene::DensityDiffusion;
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::Hydrostatic;

/// The bars of the issue: pressure 1 %, force and moment 0.5 %, mass exact; the velocity bound
/// is the caller's (none: not asserted).
fn check(dimension: usize, r: Hydrostatic, velocity_bound: Option<f64>) {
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
    assert!(velocity_bound.is_none_or(|bound| r.max_velocity < bound));
    assert!(r.mass_constant);
}

#[test]
fn two_d_tank_at_rest_is_hydrostatic() {
    check(2, slosh::studies::validation::hydrostatic::<2>(&example_scene("hydrostatic"), 3.0).unwrap(), Some(1e-3));
}

/// The hydrostatic diffusion (eq. 89), which leaves out the renormalisation pass, meets the bars
/// of pressure, force, moment and mass. Its residual velocity is not held to the bar: at this
/// resolution it is 2.2e-3 sqrt(gH), against 7.3e-4 with the renormalised diffusion
/// (docs/validation.md 1), so that option is not the default.
#[test]
fn two_d_tank_at_rest_is_hydrostatic_with_the_hydrostatic_diffusion() {
    let mut scene = example_scene("hydrostatic");
    scene.numerics.density_diffusion = DensityDiffusion::Hydrostatic;
    check(2, slosh::studies::validation::hydrostatic::<2>(&scene, 3.0).unwrap(), None);
}

/// 10 layers deep, 5 across: the residual velocity at this resolution is about 6e-3 sqrt(gH)
/// (docs/validation.md), so it is held to 1e-2 here; pressure, force and moment meet the bars.
#[test]
fn three_d_tank_at_rest_is_hydrostatic() {
    check(3, slosh::studies::validation::hydrostatic::<3>(&example_scene("hydrostatic_3d"), 2.0).unwrap(), Some(1e-2));
}
