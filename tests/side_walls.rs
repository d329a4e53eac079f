//! Issue 13, validations 4-5: the Stokes layers of the walls at coarse resolution. The wall
//! model (eq. 77) damps the first mode by eq. 70's bottom and end-wall term, the front and back
//! walls of a 2D slice (eq. 76) by its side-wall term sqrt(nu / (2 omega_1)) / B (the
//! Stokes-layer energy balance of Keulegan 1959 and Mei & Liu 1973), and a 2D slice with them
//! damps as the 3D tank does. Each is an increment over a run without the walls' term, so that
//! the scheme's own dissipation (docs/validation.md 6b) cancels.

use slosh::scene::{Scene, SurfaceTensionModel, Switch, WallSlip};
use slosh::studies::scenes::default_tank_free_decay;
use slosh::studies::validation::free_decay;

/// (omega_1, damping ratio) of a free decay.
fn decay<const D: usize>(scene: &Scene) -> (f64, f64) {
    let (omega, _, zeta) = free_decay::<D>(scene).unwrap();
    (omega, zeta)
}

#[test]
fn side_walls_add_the_damping_of_their_stokes_layers() {
    let with = default_tank_free_decay(20.0, 3.0);
    let resolved = with.resolve();
    let rate = resolved.side_walls.expect("auto runs the side walls of the default tank");
    let mut without = with.clone();
    without.physics.side_walls = Switch::Off;
    let ((omega_with, zeta_with), (omega_without, zeta_without)) = (decay::<2>(&with), decay::<2>(&without));
    let (added, expected) = (zeta_with - zeta_without, resolved.stokes_layer.damping_ratio(rate));
    let shift = omega_with / omega_without - 1.0;
    eprintln!(
        "damping ratio {:.3} % -> {:.3} % with the side walls: +{:.3} % against eq. 70's {:.3} %; omega_1 {:+.3} %",
        100.0 * zeta_without,
        100.0 * zeta_with,
        100.0 * added,
        100.0 * expected,
        100.0 * shift
    );
    // Measured +1.858 % against 1.785 %, omega_1 -1.77 % (2026-12-24).
    assert!((added / expected - 1.0).abs() < 0.15, "added damping ratio {added} against {expected}");
    // The added mass lowers omega_1 by k / (2 omega_1) = zeta_walls (linear theory).
    assert!((shift / -expected - 1.0).abs() < 0.15, "frequency change {shift} against {}", -expected);
}

/// Validation 4: the model gives eq. 70 within 15 % at L/40, where the layer is 0.6 spacings
/// across. Without surface tension: the CSF's contact line moves the increment by about 20 %
/// either way from one spacing to the next (-14 % here). At the coarse preset's L/25 the model
/// overshoots by 22 % (docs/validation.md 6c).
#[test]
fn the_wall_model_adds_the_damping_of_the_bottom_and_end_walls() {
    let mut modelled = default_tank_free_decay(40.0, 3.0);
    modelled.physics.side_walls = Switch::Off;
    modelled.surface_tension.model = SurfaceTensionModel::None;
    let resolved = modelled.resolve();
    assert!(resolved.wall_model, "auto models a layer of {} spacings", resolved.groups.particles_across_stokes_layer);
    let mut free_slip = modelled.clone();
    free_slip.physics.wall_slip = WallSlip::FreeSlip;
    let ((_, zeta_modelled), (_, zeta_free)) = (decay::<2>(&modelled), decay::<2>(&free_slip));
    let (added, expected) = (zeta_modelled - zeta_free, resolved.groups.viscous_damping_ratio);
    eprintln!(
        "damping ratio {:.3} % free-slip, {:.3} % with the wall model: +{:.3} % against eq. 70's {:.3} %",
        100.0 * zeta_free,
        100.0 * zeta_modelled,
        100.0 * added,
        100.0 * expected
    );
    // Measured +0.897 % against 0.885 % (2026-12-24).
    assert!((added / expected - 1.0).abs() < 0.15, "added damping ratio {added} against {expected}");
}

/// Validation 5: the 2D slice with its side walls (eq. 76) against the 3D tank of the same
/// breadth, no-slip all round, at the same dx (L/16, the model on every wall): the same damping.
#[test]
fn a_2d_slice_with_side_walls_damps_as_the_3d_tank() {
    let slice = default_tank_free_decay(16.0, 2.0);
    let tank = Scene { dimension: 3, ..slice.clone() };
    assert!(slice.resolve().side_walls.is_some() && tank.resolve().wall_model);
    let ((_, zeta_2d), (_, zeta_3d)) = (decay::<2>(&slice), decay::<3>(&tank));
    eprintln!("damping ratio: 2D slice with side walls {:.3} %, 3D tank {:.3} %", 100.0 * zeta_2d, 100.0 * zeta_3d);
    // Measured 5.59 % and 5.83 % (2026-12-24).
    assert!((zeta_2d / zeta_3d - 1.0).abs() < 0.15, "2D {zeta_2d} against 3D {zeta_3d}");
}
