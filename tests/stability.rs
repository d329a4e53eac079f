//! Stability at the extremes (issue 6): a run ends bounded or with a clean refusal that names
//! the limit, and keeps its last good state.

use nalgebra::Vector3;
use slosh::frame::TankKinematics;
use slosh::scene::Scene;
use slosh::solver::{Solver, SolverError};

/// The default tank, coarse.
fn tank() -> Scene {
    let mut scene = Scene::default();
    scene.numerics.dx = 4e-4;
    scene.numerics.threads = 1;
    scene
}

/// A tank acceleration no liquid can follow (a diverging explicit coupling feeds one) makes the
/// stability limits after the step ask for less than numerics.min_dt_fraction of the CFL step:
/// the solver refuses that step, says which limit, and keeps the state before it.
#[test]
fn an_acceleration_that_would_stall_the_run_is_refused_naming_the_limit() {
    let scene = tank();
    let mut solver = Solver::<2>::new(&scene, TankKinematics::default()).unwrap();
    solver.advance_to(1e-3, &|_| TankKinematics::default()).unwrap();
    let before = solver.state().clone();
    let absurd = |_: f64| TankKinematics { acceleration: Vector3::new(1e12, 0.0, 0.0) };
    let error = solver.advance_to(2e-3, &absurd).unwrap_err();
    let SolverError::Unstable { time, reason } = &error else { panic!("expected a refusal, got {error}") };
    assert!(["cfl limit", "force limit"].iter().any(|l| reason.contains(l)) && reason.contains("min_dt_fraction"), "{reason}");
    assert_eq!(*time, before.time, "the first step under the absurd acceleration is refused");
    assert_eq!(solver.state(), &before, "the state before it is kept");
}
