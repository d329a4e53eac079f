//! Issue 15, target 4: the pair loops compiled for the CPU's vector instructions (AVX-512, or
//! AVX2 with FMA, chosen at run time) give the baseline x86-64 build's results bit for bit.
//! Each operation is the same correctly rounded IEEE operation in either encoding and every sum
//! keeps its order, so anything short of equality is a defect: a contracted multiply-add, or a
//! sum reordered for the vector unit (src/solver/instructions.rs).
//!
//! The scenes cover every pair term: the default tank (the CSF with the walls as mirrors,
//! eq. 78, the renormalised density diffusion, the 2D side walls and the wall model, a surge),
//! the dam break (eq. 17), a sessile droplet (the CSF's contact angle at 60 deg, free-slip
//! walls), a no-slip tank with eq. 79 and the pairwise force, and a 3D tank.

use slosh::run::standalone::prescribed;
use slosh::scene::{LaminarOperator, Scene, SurfaceTensionModel, Switch, VectorCode, WallSlip};
use slosh::solver::Solver;
use slosh::solver::instructions::Instructions;
use slosh::studies::scenes::example_scene;

/// The bits of every particle's position, velocity and density after a run to `end` [s].
fn final_state<const D: usize>(scene: &Scene, vector_code: VectorCode, end: f64) -> Vec<u64> {
    let mut scene = scene.clone();
    scene.numerics.vector_code = vector_code;
    let kinematics = prescribed(&scene);
    let mut solver = Solver::<D>::new(&scene, kinematics(0.0)).unwrap();
    solver.advance_to(end, &kinematics).unwrap();
    let p = &solver.state().particles;
    let vectors = p.position.iter().chain(&p.velocity).flat_map(|v| v.iter().copied());
    vectors.chain(p.density.iter().copied()).map(f64::to_bits).collect()
}

fn assert_identical<const D: usize>(name: &str, scene: &Scene, end: f64) {
    let vector = final_state::<D>(scene, VectorCode::Auto, end);
    let baseline = final_state::<D>(scene, VectorCode::Off, end);
    let differing = vector.iter().zip(&baseline).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{name}: {differing} of {} values differ", vector.len());
}

#[test]
fn the_vector_pair_loops_give_the_baseline_results_bit_for_bit() {
    eprintln!("vector code on this CPU: {}", Instructions::choose(VectorCode::Auto).name());

    let mut default_tank = Scene::default();
    default_tank.numerics.dx = default_tank.tank.length / 20.0;
    assert_identical::<2>("default tank", &default_tank, 0.01);

    let mut dam_break = example_scene("dam_break");
    dam_break.numerics.dx *= 4.0;
    assert_identical::<2>("dam break", &dam_break, 0.02);

    let mut droplet = example_scene("sessile_droplet");
    (droplet.numerics.dx, droplet.surface_tension.contact_angle) = (1e-4, 60.0);
    assert_identical::<2>("sessile droplet at 60 deg", &droplet, 1e-3);

    let mut pairwise = Scene::default();
    pairwise.numerics.dx = pairwise.tank.length / 20.0;
    pairwise.surface_tension.model = SurfaceTensionModel::Pairwise;
    (pairwise.physics.wall_slip, pairwise.physics.laminar_viscosity) = (WallSlip::NoSlip, Switch::On);
    (pairwise.physics.side_walls, pairwise.physics.wall_model) = (Switch::Off, Switch::Off);
    pairwise.numerics.laminar_operator = LaminarOperator::MonaghanCleary;
    assert_identical::<2>("pairwise force, no-slip, eq. 79", &pairwise, 0.01);

    let mut tank_3d = example_scene("free_decay_3d");
    tank_3d.numerics.dx = tank_3d.tank.length / 10.0;
    assert_identical::<3>("3D tank", &tank_3d, 0.02);
}
