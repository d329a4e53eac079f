//! Validation 5: body-force-driven Poiseuille flow between plates at y = 0 and y = L, periodic
//! along the flow, against the series solution of Morris, Fox & Zhu (1997).

mod common;
use slosh::reference::poiseuille_velocity;

#[test]
fn velocity_profile_matches_the_series_solution() {
    let scene = common::scene("poiseuille");
    let (width, nu, force) = (scene.tank.height, scene.fluid.viscosity, scene.fluid.gravity[0]);
    let u_max = force * width * width / (8.0 * nu);
    let errors = common::sample::<2, _>(&scene, |s| {
        let p = &s.state().particles;
        let t = s.time();
        let worst = p.fluid().map(|i| (p.velocity[i][0] - poiseuille_velocity(p.position[i][1], t, width, nu, force)).abs()).fold(0.0, f64::max);
        (t, worst / u_max)
    });
    for &(t, e) in errors.iter().filter(|(t, _)| [0.1, 0.2, 0.4, 1.0].iter().any(|c| (t - c).abs() < 1e-9)) {
        eprintln!("Poiseuille t = {t:.2} s: max |v - v_Morris| = {:.3} % of u_max", 100.0 * e);
        let tolerance = if t >= 1.0 - 1e-9 { 0.02 } else { 0.05 };
        assert!(e < tolerance, "t = {t}: error {e}");
    }
}
