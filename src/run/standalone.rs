//! A standalone run of a scene: step to each output time, write the time series and the
//! particle snapshots.

use crate::run::diagnostics::Diagnostics;
use crate::run::output;
use crate::run::simulation::Simulation;
use crate::scene::Scene;
use crate::scene::motion;
use crate::solver::SolverError;
use crate::solver::frame::TankKinematics;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Solver(#[from] SolverError),
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

/// Tank kinematics of the scene's prescribed motion.
pub fn prescribed(scene: &Scene) -> impl Fn(f64) -> TankKinematics + '_ {
    move |t| {
        let [angle, angular_velocity, angular_acceleration] = motion::tank_rotation(&scene.motion, t);
        TankKinematics {
            acceleration: motion::tank_acceleration(&scene.motion, t),
            angle,
            angular_velocity,
            angular_acceleration,
        }
    }
}

/// Output times k * interval up to end_time, computed without accumulating round-off.
pub fn output_times(scene: &Scene) -> Vec<f64> {
    let o = &scene.output;
    let n = (o.end_time / o.interval * (1.0 + 1e-12)).floor() as usize;
    (0..=n).map(|k| k as f64 * o.interval).collect()
}

/// The times a run writes: the output times, and end_time itself when it falls between two of
/// them, so that a run goes as far as it was asked.
fn row_times(scene: &Scene) -> Vec<f64> {
    let mut times = output_times(scene);
    let (last, end) = (times[times.len() - 1], scene.output.end_time);
    if end > last + 1e-12 * end {
        times.push(end);
    }
    times
}

/// Where a run writes, and how it reports progress.
pub struct RunOptions {
    pub out_dir: Option<PathBuf>,
    /// Called after each output time with the diagnostics.
    pub on_output: Box<dyn FnMut(&Diagnostics)>,
}

/// Runs a validated scene to its end time; returns every output row.
pub fn run(scene: &Scene, mut options: RunOptions) -> Result<Vec<Diagnostics>, RunError> {
    let kinematics = prescribed(scene);
    let mut sim = Simulation::new(scene, kinematics(0.0))?;
    let mut csv = match &options.out_dir {
        Some(dir) => {
            std::fs::create_dir_all(dir)?;
            let mut f = std::io::BufWriter::new(std::fs::File::create(dir.join("timeseries.csv"))?);
            writeln!(f, "{}", output::csv_header(sim.probe_count()))?;
            Some(f)
        }
        None => None,
    };
    let vtk_dir = options.out_dir.as_ref().filter(|_| scene.output.vtk_interval > 0.0).map(|d| d.join("vtk"));
    if let Some(dir) = &vtk_dir {
        std::fs::create_dir_all(dir)?;
    }
    let vtk_every = (scene.output.vtk_interval / scene.output.interval).round().max(1.0) as usize;
    let mut snapshots = Vec::new();
    let mut rows = Vec::new();
    for (k, t) in row_times(scene).into_iter().enumerate() {
        let result = sim.advance_to(t, &kinematics);
        let d = sim.diagnostics();
        if let Some(f) = csv.as_mut() {
            writeln!(f, "{}", output::csv_row(&d))?;
        }
        if let Some(dir) = vtk_dir.as_ref().filter(|_| k % vtk_every == 0 && result.is_ok()) {
            let name = format!("particles_{k:06}.vtp");
            sim.write_vtk(&dir.join(&name))?;
            snapshots.push((d.time, format!("vtk/{name}")));
        }
        (options.on_output)(&d);
        rows.push(d);
        if let Err(e) = result {
            flush(csv, options.out_dir.as_deref(), &snapshots)?;
            return Err(e.into());
        }
    }
    flush(csv, options.out_dir.as_deref(), &snapshots)?;
    Ok(rows)
}

fn flush(
    csv: Option<std::io::BufWriter<std::fs::File>>,
    dir: Option<&Path>,
    snapshots: &[(f64, String)],
) -> std::io::Result<()> {
    if let Some(mut f) = csv {
        f.flush()?;
    }
    if let Some(dir) = dir.filter(|_| !snapshots.is_empty()) {
        output::write_pvd(&dir.join("particles.pvd"), snapshots)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn times(end_time: f64, interval: f64) -> Vec<f64> {
        let mut scene = Scene::default();
        (scene.output.end_time, scene.output.interval) = (end_time, interval);
        row_times(&scene)
    }

    #[test]
    fn a_run_writes_its_rows_up_to_the_end_time() {
        assert_eq!(times(0.03, 0.01).len(), 4);
        assert_eq!(*times(0.03, 0.01).last().unwrap(), 3.0 * 0.01);
        assert_eq!(times(0.006, 0.01), vec![0.0, 0.006]);
        assert_eq!(times(0.025, 0.01), vec![0.0, 0.01, 0.02, 0.025]);
    }
}
