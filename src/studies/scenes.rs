//! The example scenes under examples/scenes, which the validation tests and studies start from,
//! read from the source tree at run time (studies run from the repository).

use crate::scene::dimensionless::sloshing_frequency;
use crate::scene::{Axis, Interpolation, Motion, Scene, Switch, WallSlip};
use std::path::PathBuf;

/// examples/scenes/NAME.toml.
pub fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/scenes").join(format!("{name}.toml"))
}

/// One of the scenes under examples/scenes, by file stem.
pub fn example_scene(name: &str) -> Scene {
    Scene::from_file(&path(name)).unwrap_or_else(|e| panic!("examples/scenes/{name}.toml: {e}"))
}

/// The default millimetre tank in free decay from a first-mode tilt of 2 % of L, at L / `along`,
/// for `periods` periods of its 10 Hz first mode, sampled every millisecond.
pub fn default_tank_free_decay(along: f64, periods: f64) -> Scene {
    let mut s = Scene::default();
    s.numerics.dx = s.tank.length / along;
    s.motion = Motion::FreeDecay { amplitude: 0.02 * s.tank.length };
    (s.output.end_time, s.output.interval) = (0.1 * periods, 1e-3);
    s
}

/// Issue 13's viscous standing wave: examples/scenes/free_decay.toml (the metre tank, 4 periods)
/// at L / `along`, free-slip, with the viscosity that makes Lamb's decay rate 2 nu k^2 the damping
/// ratio `zeta` of the first mode.
pub fn viscous_standing_wave(along: f64, zeta: f64) -> Scene {
    let mut s = example_scene("free_decay");
    let (length, depth, g) = (s.tank.length, s.fill.height, -s.fluid.gravity[2]);
    let k = std::f64::consts::PI / length;
    s.fluid.viscosity = zeta * sloshing_frequency(1, length, depth, g, 0.0) / (2.0 * k * k);
    (s.physics.wall_slip, s.physics.laminar_viscosity) = (WallSlip::FreeSlip, Switch::On);
    s.numerics.dx = length / along;
    s
}

/// Issue 14's pitched tank: the hydrostatic tank (0.2 m long, filled to 0.1 m, gravity ramped
/// in over 1 s) at L / `along`, made 0.2 m tall so that a 20 degree tilt's surface (0.136 m at the
/// wall) stays a kernel support below the roof, run for 5 s, with nine probes across the middle
/// 80 % of the length and the pivot at the floor's centre.
pub fn pitched_tank(along: f64) -> Scene {
    let mut s = example_scene("hydrostatic");
    // built level and tilted by gravity ramped in over 1 s, so that the sloshing moment is the
    // tilted layer's against the built one's (the scene itself starts settled)
    s.fluid.gravity_ramp_time = 1.0;
    s.tank.height = 0.2;
    s.numerics.dx = s.tank.length / along;
    s.tank.reference_point = [0.5 * s.tank.length, 0.0, 0.0];
    s.output.probes = Some((1..=9).map(|k| [0.1 * k as f64 * s.tank.length, 0.5]).collect());
    // 21 samples a first-mode period (0.528 s), which `validation::steady_tilt` averages over
    (s.output.end_time, s.output.interval) = (5.0, 0.025);
    s
}

/// Issue 14's pitch excitation: the metre tank (examples/scenes/free_decay.toml, L = 0.2 m,
/// h = 0.1 m) at L / `along`, pitched by 1 degree at `ratio` times its first-mode frequency about
/// the pivot (L/2, h/2) on the centre line at the liquid's mid-depth, ramped in over two forcing
/// periods and run for `periods` of them, sampled 40 times a period.
pub fn pitched_harmonically(along: f64, ratio: f64, periods: f64) -> Scene {
    let mut s = example_scene("free_decay");
    let (l, h) = (s.tank.length, s.fill.height);
    let frequency = ratio * sloshing_frequency(1, l, h, -s.fluid.gravity[2], 0.0) / (2.0 * std::f64::consts::PI);
    s.numerics.dx = l / along;
    s.tank.reference_point = [0.5 * l, 0.0, 0.5 * h];
    s.motion = Motion::HarmonicRotation { amplitude: 1.0, frequency, axis: Axis::Y, ramp_time: 2.0 / frequency };
    (s.output.end_time, s.output.interval) = (periods / frequency, 0.025 / frequency);
    s
}

/// Issue 14's steady rotation (validation 2): the metre tank (L = 0.2 m, h = 0.1 m) made 3D and
/// square (W = L), turning at `spin` rad/s about the vertical line through its centre from
/// t = 0 (a table motion held; the liquid starts at rest in the tank, already turning with it),
/// at L / `along`, with nu = 1e-2 m^2/s (10^4 times water's: the first mode's bulk damping ratio
/// 2 nu k^2 / omega_1 = 0.41, so the surface's adjustment from level dies within a period), run
/// for 1 s. Probes on the two centre lines and a diagonal reach to a kernel support from the
/// walls, beyond which the colour function that finds the surface is cut by the wall.
pub fn spinning_tank(along: f64, spin: f64) -> Scene {
    let mut s = example_scene("free_decay");
    let l = s.tank.length;
    (s.dimension, s.tank.width, s.numerics.dx, s.fluid.viscosity) = (3, l, l / along, 1e-2);
    s.tank.reference_point = [0.5 * l, 0.5 * l, 0.0];
    let mut row = vec![0.0; 13];
    row[9] = spin;
    s.motion = Motion::Table { rows: vec![row], interpolation: Interpolation::Hold };
    let reach = 0.5 * l - 2.0 * s.numerics.h_over_dx * s.numerics.dx;
    let centre = 0.5 * l;
    let along_lines = (-4..=4).map(|k| reach * k as f64 / 4.0).flat_map(|d| {
        let off_centre = (d != 0.0).then_some([[centre, centre + d], [centre + d, centre + d]]);
        std::iter::once([centre + d, centre]).chain(off_centre.into_iter().flatten())
    });
    s.output.probes = Some(along_lines.collect());
    (s.output.end_time, s.output.interval) = (1.0, 0.1);
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::bench;

    /// The benchmark builds its scenes in code, so that the shipped CLI needs no scene files:
    /// they are the example scenes.
    #[test]
    fn bench_scenes_are_the_example_scenes() {
        let mut dam_break = example_scene("dam_break");
        dam_break.numerics.dx = dam_break.fill.column_length.unwrap() / 100.0;
        assert_eq!(bench::dam_break_2d(), dam_break);
        assert_eq!(bench::forced_surge_2d(), example_scene("forced_surge"));
    }
}
