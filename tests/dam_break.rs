//! Validation 2: the 2D dam break against the surge-front data of Martin & Moyce (1952),
//! shared/reference/dam_break.md (n^2 = 2, a = 2.25 in series), for 1 <= T <= 3.

use slosh::studies::scenes::example_scene;
use slosh::studies::validation::dam_break_front;

#[test]
fn surge_front_follows_martin_and_moyce() {
    for (t, z, z_exp) in dam_break_front(&example_scene("dam_break")).unwrap().0 {
        eprintln!("dam break T = {t:.3}: Z = {z:.3}, Martin & Moyce {z_exp:.3} ({:+.1} %)", 100.0 * (z / z_exp - 1.0));
        assert!((z / z_exp - 1.0).abs() < 0.10, "front at T = {t}: {z} vs {z_exp}");
    }
}
