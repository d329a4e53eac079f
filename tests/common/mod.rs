//! Helpers shared by the validation tests: loading the example scenes and running them.
#![allow(dead_code)]

use slosh::run::{RunOptions, prescribed};
use slosh::scene::Scene;
use slosh::solver::Solver;

pub use slosh::diagnostics::Diagnostics;

/// One of the scenes under examples/scenes, by file stem.
pub fn scene(name: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes").join(format!("{name}.toml"));
    Scene::from_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Runs a scene to its end time without writing files.
pub fn run(scene: &Scene) -> Vec<Diagnostics> {
    scene.validate().expect("test scene is valid");
    slosh::run::run(scene, RunOptions { out_dir: None, on_output: Box::new(|_| {}) }).expect("run succeeds")
}

/// Steps a 2D or 3D solver through the output times, calling `sample` at each.
pub fn sample<const D: usize, T>(scene: &Scene, mut sample: impl FnMut(&Solver<D>) -> T) -> Vec<T> {
    scene.validate().expect("test scene is valid");
    let kinematics = prescribed(scene);
    let mut solver = Solver::<D>::new(scene, kinematics(0.0)).expect("solver starts");
    let mut out = vec![sample(&solver)];
    for t in slosh::run::output_times(scene).into_iter().skip(1) {
        solver.advance_to(t, &kinematics).expect("step succeeds");
        out.push(sample(&solver));
    }
    out
}

/// Horizontal position of the liquid's centre of mass.
pub fn centre_of_mass_x<const D: usize>(solver: &Solver<D>) -> f64 {
    let p = &solver.state().particles;
    let m: f64 = p.fluid().map(|i| p.mass[i]).sum();
    p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / m
}

pub fn times(rows: &[Diagnostics]) -> Vec<f64> {
    rows.iter().map(|d| d.time).collect()
}
