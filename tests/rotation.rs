//! Issue 14: the tank's rotation. A layer in a pitched tank at rest (validation 1), the forced
//! vortex of a 3D tank turning steadily (validation 2), the pitch moment against linear theory
//! (validation 3), a rotation about a far pivot against the translation it approximates
//! (validation 4), and the 2D slice's refusal of rotation out of its plane.

use nalgebra::Vector3;
use slosh::run::simulation::{KinematicsAt, Simulation, SolverError, TankKinematics};
use slosh::scene::{Scene, Switch};
use slosh::studies::scenes::{example_scene, pitched_harmonically, pitched_tank, spinning_tank};
use slosh::studies::validation::{forced_vortex, pitch_response, steady_tilt};

/// Validation 1 at 5 and 20 degrees, in the pitched tank at L/20: the surface is level in the world (slope tan theta in tank
/// axes), the moment about the pivot is the tilted layer's hydrostatic moment (eq. 83) and the
/// sloshing moment is that less the built layer's (the frozen liquid of eq. 82), each within 2 %,
/// averaged over the whole first-mode periods from t = 4 s, 3 s after the 1 s gravity ramp:
/// the ramp's sloshing outlives the run (water damps it by about 4e-5 of critical), and with
/// eq. 78 the artificial viscosity no longer does, so the mean must not see it.
#[test]
fn a_layer_in_a_pitched_tank_is_level_in_the_world() {
    for degrees in [5.0_f64, 20.0] {
        let r = steady_tilt(&pitched_tank(20.0), degrees.to_radians(), 4.0).unwrap();
        let slope_error = r.slope / r.expected_slope - 1.0;
        let moment_error = r.moment / r.expected_moment - 1.0;
        let sloshing_error = r.sloshing_moment / r.expected_sloshing_moment - 1.0;
        eprintln!(
            "{degrees} deg: slope {:.5} against tan theta {:.5} ({:+.3} %), moment {:.5} N m against {:.5} ({:+.3} %), sloshing moment {:.5} against {:.5} ({:+.3} %)",
            r.slope,
            r.expected_slope,
            100.0 * slope_error,
            r.moment,
            r.expected_moment,
            100.0 * moment_error,
            r.sloshing_moment,
            r.expected_sloshing_moment,
            100.0 * sloshing_error
        );
        assert!(slope_error.abs() < 0.02);
        assert!(moment_error.abs() < 0.02);
        assert!(sloshing_error.abs() < 0.02);
    }
}

/// Validation 2: the 3D metre tank, square, turning at 6 rad/s about its vertical centre line
/// at L/12 with nu = 1e-2 m^2/s (`scenes::spinning_tank`): after 1 s its surface is the forced
/// vortex z_0 + omega^2 r^2 / (2 g) (eq. 87) within 5 % of the rise at the wall (18.3 mm), z_0
/// fitted. Measured 0.26 %, the curvature -1.24 %; z_0 sits 1.63 mm above the volume's (eq. 87),
/// 1.00 mm at L/16 and 0.55 mm at L/24 (docs/validation.md section 9).
#[test]
fn a_spinning_tank_has_the_forced_vortex_surface() {
    let v = forced_vortex(&spinning_tank(12.0, 6.0)).unwrap();
    eprintln!(
        "worst deviation {:.3e} m against the rise {:.3e} m at the wall ({:.2} %), curvature {:+.2} %, z_0 {:.3e} m (eq. 87 {:.3e} m)",
        v.worst_deviation,
        v.wall_rise,
        100.0 * v.worst_deviation / v.wall_rise,
        100.0 * (v.curvature - 1.0),
        v.centre,
        v.expected_centre
    );
    assert!(v.worst_deviation < 0.05 * v.wall_rise, "the surface is {:.3e} m off the forced vortex", v.worst_deviation);
}

/// Validation 3: the metre tank pitched by 1 degree about the liquid's mid-depth on the centre
/// line, below the first resonance (Omega = 0.5 omega_1, 16 periods) and above it (1.3 omega_1,
/// 12 periods), at L/20: the moment about the pivot in phase with the pitch, the free first mode
/// fitted out, against linear potential theory (eq. 85) within 5 % (measured -3.2 % and +3.3 %).
/// About the floor's centre, where the theory is three times steeper, the 1.3 omega_1 case
/// needs L/40 (+15 % at L/20, +1.95 % at L/40), as forced surge above resonance does
/// (docs/validation.md section 9).
#[test]
fn the_pitch_moment_is_linear_theorys() {
    for (ratio, periods) in [(0.5, 16.0), (1.3, 12.0)] {
        let r = pitch_response(&pitched_harmonically(20.0, ratio, periods)).unwrap();
        let error = r.in_phase / r.expected - 1.0;
        eprintln!(
            "Omega = {ratio} omega_1: moment in phase {:.5} N m, in quadrature {:.5}, theory {:.5} ({:+.2} %)",
            r.in_phase,
            r.quadrature,
            r.expected,
            100.0 * error
        );
        assert!(error.abs() < 0.05);
    }
}

/// The metre tank's layer, tilted to its first mode and released, run for `seconds` from the
/// lattice as built (the runs compared start from the same state either way).
fn layer(seconds: f64) -> Scene {
    let mut s = example_scene("free_decay");
    s.numerics.settle = Switch::Off;
    s.output.end_time = seconds;
    s
}

/// Runs `scene` to its end time under `kinematics`; the force and sloshing force on the tank.
fn loads(scene: &Scene, kinematics: &KinematicsAt<'_>) -> (Vector3<f64>, Vector3<f64>) {
    let mut sim = Simulation::new(scene, kinematics(0.0)).unwrap();
    sim.advance_to(scene.output.end_time, kinematics).unwrap();
    let d = sim.diagnostics();
    (d.instant.force, d.instant.sloshing_force)
}

/// Validation 4: about a pivot R = 1e6 m below the tank, an angular acceleration a / R gives the
/// tank the tangential acceleration a; with the rate and the angle it builds up (alpha t, alpha
/// t^2 / 2) the liquid feels a (1 + z / R) and a centrifugal a^2 t^2 / R: the force and the
/// sloshing force equal the translation's to 1e-6 relative.
#[test]
fn a_turn_about_a_far_pivot_is_the_translation() {
    let (a, radius) = (2.0, 1e6);
    let mut turning = layer(0.05);
    turning.tank.reference_point = [0.0, 0.0, -radius];
    let alpha = a / radius;
    let turn = |t: f64| TankKinematics {
        acceleration: Vector3::zeros(),
        angle: Vector3::new(0.0, 0.5 * alpha * t * t, 0.0),
        angular_velocity: Vector3::new(0.0, alpha * t, 0.0),
        angular_acceleration: Vector3::new(0.0, alpha, 0.0),
    };
    let (force, sloshing) = loads(&turning, &turn);
    let (force_0, sloshing_0) = loads(&layer(0.05), &|_| TankKinematics::translation(Vector3::new(a, 0.0, 0.0)));
    let force_error = (force - force_0).norm() / force_0.norm();
    let sloshing_error = (sloshing - sloshing_0).norm() / sloshing_0.norm();
    eprintln!("force {force:?} against {force_0:?}: {force_error:.2e}; sloshing force {sloshing_error:.2e}");
    assert!(force_error < 1e-6);
    assert!(sloshing_error < 1e-6);
}

/// A 2D slice turns about y only: roll, yaw or their rates are refused with the components named.
#[test]
fn a_two_d_slice_refuses_rotation_out_of_its_plane() {
    let scene = layer(0.01);
    let rolled = TankKinematics { angle: Vector3::new(0.1, 0.0, 0.0), ..TankKinematics::default() };
    match Simulation::new(&scene, rolled) {
        Err(SolverError::InvalidInput { reason, .. }) => assert!(reason.contains("angle.x = 0.1"), "{reason}"),
        other => panic!("a rolled 2D slice was not refused: {:?}", other.err()),
    }
    let mut sim = Simulation::new(&scene, TankKinematics::default()).unwrap();
    let yawing = |_: f64| TankKinematics { angular_velocity: Vector3::new(0.0, 0.0, 1.0), ..TankKinematics::default() };
    let before = sim.diagnostics();
    match sim.advance_to(0.01, &yawing) {
        Err(SolverError::InvalidInput { reason, .. }) => assert!(reason.contains("angular_velocity.z = 1"), "{reason}"),
        other => panic!("a yawing 2D slice was not refused: {other:?}"),
    }
    assert_eq!(sim.diagnostics().time, before.time, "the refused advance kept the last state");
}

/// The frozen liquid's loads (eq. 82) in closed form, m (g - a_c) and
/// m r_c x (g - a_p) - I dw/dt - w x (I w), against their definitions summed particle by
/// particle, sum m_i (g - a_i) and sum r_i x m_i (g - a_i) with a_i = a_p + dw/dt x r_i +
/// w x (w x r_i): a 3D tank at its built state, a pitch, a rate and an acceleration about a
/// tilted axis, so that every term counts.
#[test]
fn the_frozen_liquid_is_the_sum_of_its_particles() {
    let mut scene = example_scene("hydrostatic_3d");
    scene.numerics.settle = Switch::Off;
    scene.fluid.gravity_ramp_time = 0.0;
    scene.tank.reference_point = [0.03, -0.02, 0.25];
    let k = TankKinematics {
        acceleration: Vector3::new(0.7, -0.4, 1.1),
        angle: Vector3::new(0.1, -0.3, 0.2),
        angular_velocity: Vector3::new(0.8, -1.3, 0.5),
        angular_acceleration: Vector3::new(-2.0, 0.6, 1.7),
    };
    let sim = Simulation::new(&scene, k).unwrap();
    let solver = sim.solver::<3>().unwrap();
    let (state, config) = (solver.state(), solver.config());
    let rigid = config.rigid(&k, 0.0, &state.frozen);
    let g = k.to_tank_axes(&Vector3::from(scene.fluid.gravity));
    let pivot = Vector3::from(scene.tank.reference_point);
    let p = &state.particles;
    let (mut force, mut moment, mut mass) = (Vector3::zeros(), Vector3::zeros(), 0.0);
    for i in p.fluid() {
        let r = Vector3::new(p.position[i][0], p.position[i][1], p.position[i][2]) - pivot;
        let f = (g - k.point_acceleration(&r)) * p.mass[i];
        (force, moment, mass) = (force + f, moment + r.cross(&f), mass + p.mass[i]);
    }
    let force_error = (rigid.acceleration * mass - force).norm() / force.norm();
    let moment_error = (rigid.moment - moment).norm() / moment.norm();
    eprintln!("frozen force {force_error:.2e}, moment {moment_error:.2e} relative");
    assert!(force_error < 1e-12 && moment_error < 1e-12);
}
