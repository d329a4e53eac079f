//! Issue 13, validation 5 (the 2D part): the front and back walls of a 2D slice (eq. 76) damp its
//! first mode by eq. 70's side-wall term, sqrt(nu / (2 omega_1)) / B, the Stokes-layer energy
//! balance of Keulegan (1959) and Mei & Liu (1973), and lower its frequency by about as much.

use slosh::scene::{Motion, Scene, Switch};
use slosh::studies::validation::free_decay;

/// The default millimetre tank (B = 5 mm, no-slip, laminar on) in free decay, coarse (L/20),
/// three periods of the first mode, with the side walls on or off.
fn default_tank(side_walls: Switch) -> Scene {
    let mut s = Scene::default();
    s.numerics.dx = s.tank.length / 20.0;
    s.physics.side_walls = side_walls;
    s.motion = Motion::FreeDecay { amplitude: 0.02 * s.tank.length };
    (s.output.end_time, s.output.interval) = (0.3, 1e-3);
    s
}

#[test]
fn side_walls_add_the_damping_of_their_stokes_layers() {
    let with = default_tank(Switch::Auto);
    let law = with.resolve().side_walls.expect("auto runs the side walls of the default tank");
    let (omega_with, _, zeta_with) = free_decay::<2>(&with).unwrap();
    let (omega_without, _, zeta_without) = free_decay::<2>(&default_tank(Switch::Off)).unwrap();
    let (added, expected) = (zeta_with - zeta_without, law.damping_ratio());
    let shift = omega_with / omega_without - 1.0;
    eprintln!(
        "damping ratio {:.3} % -> {:.3} % with the side walls: +{:.3} % against eq. 70's {:.3} %; omega_1 {:+.3} %",
        100.0 * zeta_without,
        100.0 * zeta_with,
        100.0 * added,
        100.0 * expected,
        100.0 * shift
    );
    assert!((added / expected - 1.0).abs() < 0.15, "added damping ratio {added} against {expected}");
    // The added mass lowers omega_1 by c / (2 omega_1) = zeta_walls (linear theory).
    assert!((shift / -expected - 1.0).abs() < 0.15, "frequency change {shift} against {}", -expected);
}
