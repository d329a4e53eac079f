//! Throughput benchmark: particle-steps and neighbour interactions per second on a 2D dam break,
//! the FMU's default tank and a 3D sloshing tank, median of repeated runs; saved to a file and
//! compared with a later run, so that a change's effect is one command.

use crate::run::simulation::Simulation;
use crate::run::standalone::prescribed;
use crate::scene::{ArtificialViscosity, DensityDiffusion, Motion, Scene, Switch, VectorCode};
use crate::solver::frame::KinematicsAt;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// A benchmark case: a scene and its name.
pub struct Case {
    pub name: String,
    pub scene: Scene,
}

/// The 2D dam break of Martin & Moyce, examples/scenes/dam_break.toml (the studies' test
/// `bench_scenes_are_the_example_scenes` holds them equal), with 20k liquid particles.
pub fn dam_break_2d() -> Scene {
    let mut s = Scene::default();
    (s.tank.length, s.tank.width, s.tank.height) = (0.28575, 1.0, 0.17145);
    (s.fill.height, s.fill.column_length) = (0.1143, Some(0.05715));
    s.fluid.expected_velocity = 2.118;
    // DualSPHysics' own artificial viscosity, in its form (eq. 17)
    (s.numerics.alpha, s.numerics.artificial_viscosity) = (0.02, ArtificialViscosity::Monaghan);
    (s.output.end_time, s.output.interval) = (0.1673, 2.0e-3);
    s.numerics.dx = s.fill.column_length.expect("a column") / 100.0;
    s
}

/// The dam break at 27 x 54 = 1,458 liquid particles, about as many as the FMU's default tank
/// holds with its walls (800 + 704).
fn small_dam_break_2d() -> Scene {
    let mut s = dam_break_2d();
    s.numerics.dx = s.fill.column_length.expect("a column") / 27.0;
    s
}

/// The forced-surge tank of examples/scenes/forced_surge.toml in 3D, 0.1 m wide, about 100k
/// particles with the walls, timed from the lattice as built: settling it (eq. 80, a first-mode
/// period, about 5,600 steps) would take the benchmark a quarter of an hour per thread count.
pub fn sloshing_tank_3d() -> Scene {
    let mut s = forced_surge_2d();
    s.dimension = 3;
    s.tank.width = 0.1;
    s.numerics.dx = 0.0036;
    s.numerics.h_over_dx = 1.5;
    s.numerics.settle = Switch::Off;
    s
}

/// examples/scenes/forced_surge.toml: surge at half the first mode of a 0.2 m tank half full.
pub fn forced_surge_2d() -> Scene {
    let mut s = Scene::default();
    (s.tank.length, s.tank.width, s.tank.height, s.fill.height) = (0.2, 1.0, 0.2, 0.1);
    s.numerics.dx = 5.0e-3;
    s.motion =
        Motion::Harmonic { amplitude: 5.0e-3, frequency: 0.94603, direction: [1.0, 0.0, 0.0], ramp_time: 1.05705 };
    (s.output.end_time, s.output.interval) = (3.1712, 0.021141);
    s
}

/// What `cases` builds.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// Leave out the 3D tank.
    pub only_2d: bool,
    /// Overrides h/dx in every case (DualSPHysics' dam break uses h = 1.414 dp).
    pub h_over_dx: Option<f64>,
    /// Adds the 2D case once with each term switched off, so that the difference in time is
    /// that term's cost.
    pub terms: bool,
    /// The pair loops' instructions in every case (`numerics.vector_code`). The case names
    /// stay, so that a run saved with one compares with a run of the other.
    pub vector_code: VectorCode,
}

pub fn cases(selection: &Selection) -> Vec<Case> {
    let mut cases = vec![
        Case { name: "2D dam break".into(), scene: dam_break_2d() },
        // The FMU's regime (issue 15, target 3): its default scene, 800 liquid particles, and
        // the dam break at about as many, whose rate per particle-step against the full dam
        // break's is the cost of running small, the physics being the same.
        Case { name: "2D default tank (the FMU's)".into(), scene: Scene::default() },
        Case { name: "2D dam break, 1.5k particles".into(), scene: small_dam_break_2d() },
    ];
    if selection.terms {
        cases.extend(without_each_term(&dam_break_2d()));
    }
    if !selection.only_2d {
        cases.push(Case { name: "3D sloshing tank".into(), scene: sloshing_tank_3d() });
    }
    if let Some(ratio) = selection.h_over_dx {
        for case in &mut cases {
            case.scene.numerics.h_over_dx = ratio;
            case.name = format!("{}, h = {ratio} dx", case.name);
        }
    }
    for case in &mut cases {
        case.scene.numerics.vector_code = selection.vector_code;
    }
    cases
}

/// The scene once without each term that can be switched off (the Adami walls cannot).
fn without_each_term(full: &Scene) -> Vec<Case> {
    let variant = |name: &str, change: fn(&mut Scene)| {
        let mut scene = full.clone();
        change(&mut scene);
        Case { name: format!("2D dam break without {name}"), scene }
    };
    vec![
        variant("pressure", |s| s.physics.pressure = false),
        variant("artificial viscosity", |s| s.physics.artificial_viscosity = false),
        variant("laminar viscosity", |s| s.physics.laminar_viscosity = Switch::Off),
        variant("the density-gradient correction", |s| s.numerics.density_diffusion = DensityDiffusion::Plain),
        variant("density diffusion", |s| s.numerics.delta = 0.0),
    ]
}

/// One row of the benchmark table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    pub case: String,
    pub threads: usize,
    pub fluid: usize,
    pub walls: usize,
    pub steps: u64,
    /// Untimed steps before the timed runs (`slosh bench --warm-up`; 0 in runs saved before it).
    #[serde(default)]
    pub warm_up_steps: u64,
    /// Median wall time of one step [s].
    pub seconds_per_step: f64,
    /// Pair visits within the support in one step, all passes together.
    pub interactions_per_step: usize,
    /// Heap the solver holds, per particle (liquid and wall).
    pub bytes_per_particle: f64,
}

impl Measurement {
    /// Liquid particles advanced per second (each step evaluates their forces once).
    pub fn particle_steps_per_second(&self) -> f64 {
        self.fluid as f64 / self.seconds_per_step
    }

    pub fn interactions_per_second(&self) -> f64 {
        self.interactions_per_step as f64 / self.seconds_per_step
    }
}

/// A saved benchmark run (`slosh bench --save`), TOML.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct Saved {
    measurement: Vec<Measurement>,
}

/// Writes the measurements to `path` (TOML, one `[[measurement]]` table each).
pub fn save(path: &Path, measurements: &[Measurement]) -> Result<(), String> {
    let text = toml::to_string(&Saved { measurement: measurements.to_vec() }).map_err(|e| e.to_string())?;
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Reads the measurements `save` wrote.
pub fn load(path: &Path) -> Result<Vec<Measurement>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    toml::from_str::<Saved>(&text).map(|s| s.measurement).map_err(|e| format!("{}: {e}", path.display()))
}

/// The baseline's time per step over this measurement's, for the same case, thread count and
/// warm-up (above 1: faster than the baseline); None when the baseline has no such row.
pub fn speedup(measurement: &Measurement, baseline: &[Measurement]) -> Option<f64> {
    baseline
        .iter()
        .find(|b| {
            b.case == measurement.case
                && b.threads == measurement.threads
                && b.warm_up_steps == measurement.warm_up_steps
        })
        .map(|b| b.seconds_per_step / measurement.seconds_per_step)
}

/// Advances `steps` steps of the stable step at the start (a step or two more where it shrinks).
fn advance_steps(sim: &mut Simulation, kinematics: &KinematicsAt<'_>, steps: u64) {
    let (t0, (dt, _)) = (sim.time(), sim.stable_dt());
    sim.advance_to(t0 + dt * steps as f64, kinematics).expect("benchmark steps stay stable");
}

fn run_steps(scene: &Scene, steps: u64, repeats: usize, warm_up: u64) -> (usize, usize, Vec<f64>, usize, f64) {
    let kinematics = prescribed(scene);
    let mut sim = Simulation::new(scene, kinematics(0.0)).expect("benchmark scene starts");
    if warm_up > 0 {
        advance_steps(&mut sim, &kinematics, warm_up);
    }
    let (fluid_all, fluid_fluid, wall_fluid) = sim.interaction_counts();
    let (fluid, walls) = sim.particle_count();
    let bytes = sim.memory_bytes() as f64 / (fluid + walls) as f64;
    let mut times = Vec::new();
    for _ in 0..repeats {
        let start = Instant::now();
        let steps0 = sim.steps();
        advance_steps(&mut sim, &kinematics, steps);
        // The time step shrinks as the column collapses, so landing on the end takes a step or
        // two more than asked: divide by the steps taken.
        times.push(start.elapsed().as_secs_f64() / (sim.steps() - steps0) as f64);
    }
    (fluid, walls, times, 2 * fluid_all + fluid_fluid + wall_fluid, bytes)
}

/// Times `steps` steps `repeats` times for the case on `threads` threads, after `warm_up`
/// untimed steps.
pub fn measure(case: &Case, threads: usize, steps: u64, repeats: usize, warm_up: u64) -> Measurement {
    let mut scene = case.scene.clone();
    scene.numerics.threads = threads;
    let (fluid, walls, mut times, interactions, bytes) = run_steps(&scene, steps, repeats, warm_up);
    times.sort_by(f64::total_cmp);
    Measurement {
        case: case.name.clone(),
        threads,
        fluid,
        walls,
        steps,
        warm_up_steps: warm_up,
        seconds_per_step: times[times.len() / 2],
        interactions_per_step: interactions,
        bytes_per_particle: bytes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(case: &str, threads: usize, seconds_per_step: f64) -> Measurement {
        Measurement {
            case: case.into(),
            threads,
            fluid: 100,
            walls: 50,
            steps: 20,
            warm_up_steps: 0,
            seconds_per_step,
            interactions_per_step: 4000,
            bytes_per_particle: 400.0,
        }
    }

    #[test]
    fn a_saved_run_reads_back_and_compares_row_by_row() {
        let baseline = vec![row("dam break", 1, 2e-3), row("dam break", 2, 1e-3)];
        let path = std::env::temp_dir().join(format!("slosh-bench-{}.toml", std::process::id()));
        save(&path, &baseline).unwrap();
        assert_eq!(load(&path).unwrap(), baseline);
        std::fs::remove_file(&path).ok();
        assert_eq!(speedup(&row("dam break", 2, 5e-4), &baseline), Some(2.0));
        assert_eq!(speedup(&row("dam break", 4, 5e-4), &baseline), None);
        assert_eq!(speedup(&row("3D tank", 1, 5e-4), &baseline), None);
        let warmed = Measurement { warm_up_steps: 100, ..row("dam break", 2, 5e-4) };
        assert_eq!(speedup(&warmed, &baseline), None, "a run after a warm-up is not the lattice's");
    }
}
