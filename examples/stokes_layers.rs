//! The walls' Stokes layers at coarse resolution (issue 13, docs/validation.md 6c): the first
//! mode's damping that the bottom and end walls add, resolved and modelled (eq. 77), and the 2D
//! slice with its side walls (eq. 76) against the 3D tank, in the default millimetre tank.
//! Prints the markdown tables:
//!
//!     cargo run --release --example stokes_layers -- walls [--along 20,25,40] [--periods 3]
//!     cargo run --release --example stokes_layers -- slice [--along 12,14,16] [--periods 2]

use clap::{Parser, ValueEnum};
use slosh::scene::{Scene, Switch, WallSlip};
use slosh::studies::scenes::default_tank_free_decay;
use slosh::studies::validation::free_decay;
use std::time::Instant;

#[derive(Clone, Copy, ValueEnum)]
enum Table {
    /// Free-slip, resolved no-slip and modelled bottom and end walls (2D, side walls off).
    Walls,
    /// The 2D slice with its side walls against the 3D tank, no-slip all round.
    Slice,
}

#[derive(Parser)]
struct Options {
    table: Table,
    /// Particles along the tank length, one row each.
    #[arg(long, value_delimiter = ',', default_values_t = [20.0, 25.0, 40.0])]
    along: Vec<f64>,
    /// First-mode periods of free decay (10 Hz).
    #[arg(long, default_value_t = 3.0)]
    periods: f64,
}

/// The fitted damping ratio and the wall time of a free decay.
fn damping<const D: usize>(scene: &Scene) -> (f64, f64) {
    let started = Instant::now();
    let (_, _, zeta) = free_decay::<D>(scene).expect("the free decay runs");
    (zeta, started.elapsed().as_secs_f64())
}

fn percent(zeta: f64) -> String {
    format!("{:.3} %", 100.0 * zeta)
}

fn walls(options: &Options) {
    println!("| dx | free-slip | resolved no-slip | increment | modelled (eq. 77) | increment | theory |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for &along in &options.along {
        let with = |slip: WallSlip, model: Switch| {
            let mut s = default_tank_free_decay(along, options.periods);
            (s.physics.wall_slip, s.physics.wall_model, s.physics.side_walls) = (slip, model, Switch::Off);
            s
        };
        let free = damping::<2>(&with(WallSlip::FreeSlip, Switch::Off)).0;
        let resolved = damping::<2>(&with(WallSlip::NoSlip, Switch::Off)).0;
        let modelled_scene = with(WallSlip::NoSlip, Switch::On);
        let modelled = damping::<2>(&modelled_scene).0;
        let theory = modelled_scene.resolve().groups.viscous_damping_ratio;
        println!(
            "| L/{along} | {} | {} | +{} | {} | +{} | {} |",
            percent(free),
            percent(resolved),
            percent(resolved - free),
            percent(modelled),
            percent(modelled - free),
            percent(theory)
        );
    }
}

fn slice(options: &Options) {
    println!("| dx | periods | 2D slice, side walls (eq. 76) | 3D tank | 2D / 3D - 1 | 3D wall time |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for &along in &options.along {
        let slice = default_tank_free_decay(along, options.periods);
        let zeta_2d = damping::<2>(&slice).0;
        let (zeta_3d, seconds) = damping::<3>(&Scene { dimension: 3, ..slice });
        println!(
            "| L/{along} | {} | {} | {} | {:+.0} % | {seconds:.0} s |",
            options.periods,
            percent(zeta_2d),
            percent(zeta_3d),
            100.0 * (zeta_2d / zeta_3d - 1.0)
        );
    }
}

fn main() {
    let options = Options::parse();
    match options.table {
        Table::Walls => walls(&options),
        Table::Slice => slice(&options),
    }
}
