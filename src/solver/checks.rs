//! The checks that refuse an unsound step, so that the state before it is kept.

use crate::solver::config::Config;
use crate::solver::frame::to_world;
use crate::solver::state::State;
use crate::sph::timestep::Limits;
use rayon::prelude::*;

/// Refuses a drift that took a particle out of the tank or a density past its bound. A particle
/// counts as out once it is past the middle of the wall layers (h beyond the wall surface):
/// grazing a wall by a fraction of a spacing happens in violent flow and is not yet escape.
pub(super) fn check_drift<const D: usize>(config: &Config<D>, state: &State<D>) -> Result<(), String> {
    let p = &state.particles;
    let tolerance = config.h;
    let outside = p.position[..p.n_fluid].par_iter().position_first(|x| {
        config.walls
            && (0..D).any(|a| {
                !(config.periodic_x.is_some() && a == 0
                    || x[a] >= -tolerance && x[a] <= config.tank_extent[a] + tolerance)
            })
    });
    if let Some(i) = outside {
        return Err(format!("fluid particle {i} left the tank at {:?}", to_world(&p.position[i]).as_slice()));
    }
    let rho0 = config.eos.rho0;
    let bound = config.max_density_deviation;
    if let Some(i) = p.density[..p.n_fluid].par_iter().position_first(|rho| !((rho / rho0 - 1.0).abs() <= bound)) {
        return Err(format!(
            "density of fluid particle {i} is {} kg/m^3, beyond the bound |rho/rho0 - 1| <= {bound}",
            p.density[i]
        ));
    }
    Ok(())
}

/// Refuses a step after which a stability limit asks for less than `min_dt`: its accelerations
/// are beyond what the liquid can follow, and the run would crawl on without end.
pub(super) fn check_limits<const D: usize>(config: &Config<D>, limits: &Limits) -> Result<(), String> {
    let (dt, limit) = limits.smallest();
    match config.fixed_dt {
        None if dt < config.min_dt => Err(format!(
            "after it the {limit} limit asks for a step of {dt:e} s, below numerics.min_dt_fraction of the CFL step at rest ({:e} s)",
            config.min_dt
        )),
        _ => Ok(()),
    }
}

pub(super) fn check_finite<const D: usize>(state: &State<D>) -> Result<(), String> {
    let p = &state.particles;
    let bad = (0..p.n_fluid).into_par_iter().position_first(|i| {
        !(p.velocity[i].iter().all(|v| v.is_finite())
            && p.position[i].iter().all(|v| v.is_finite())
            && state.acceleration[i].iter().all(|v| v.is_finite()))
    });
    match bad {
        Some(i) => Err(format!("fluid particle {i} has a non-finite position, velocity or acceleration")),
        None => Ok(()),
    }
}
