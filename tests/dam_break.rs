//! Validation 2: the 2D dam break against the surge-front data of Martin & Moyce (1952),
//! shared/reference/dam_break.md (n^2 = 2, a = 2.25 in series), for 1 <= T <= 3.

use slosh::scene::{DensityDiffusion, Scene};
use slosh::studies::scenes::example_scene;
use slosh::studies::validation::dam_break_front;

fn front_follows_martin_and_moyce(scene: &Scene) {
    for (t, z, z_exp) in dam_break_front(scene).unwrap().0 {
        eprintln!("dam break T = {t:.3}: Z = {z:.3}, Martin & Moyce {z_exp:.3} ({:+.1} %)", 100.0 * (z / z_exp - 1.0));
        assert!((z / z_exp - 1.0).abs() < 0.10, "front at T = {t}: {z} vs {z_exp}");
    }
}

#[test]
fn surge_front_follows_martin_and_moyce() {
    front_follows_martin_and_moyce(&example_scene("dam_break"));
}

/// The same with the hydrostatic diffusion of eq. 89, the speed option for such flows.
#[test]
fn surge_front_follows_martin_and_moyce_with_the_hydrostatic_diffusion() {
    let mut scene = example_scene("dam_break");
    scene.numerics.density_diffusion = DensityDiffusion::Hydrostatic;
    front_follows_martin_and_moyce(&scene);
}
