//! The liquid's energy budget (docs/formulation.md eq. 75): the work each term of the momentum
//! equation but gravity does on the liquid, and the internal energy the continuity equation and
//! the density diffusion put in, integrated over the run, so that
//! Delta(kinetic + potential + internal energy) = the sum of the works (gravity's work is the
//! potential energy's change), up to the time integration's error, which `Budget::residual`
//! reports.

use crate::solver::config::Config;
use crate::solver::state::State;
use serde::{Deserialize, Serialize};

/// Kinetic, potential and internal energy of the liquid in the tank frame, the potential with
/// the gravity the body force applies at the state's time, so that its change is the work of
/// that gravity [J, per unit width in 2D]. Summed in particle order: the same for any thread
/// count.
pub fn liquid_energy<const D: usize>(config: &Config<D>, state: &State<D>) -> f64 {
    let p = &state.particles;
    let g = config.frame(&state.kinematics, state.time).gravity();
    let eos = &config.eos;
    p.fluid()
        .map(|i| {
            p.mass[i] * (0.5 * p.velocity[i].norm_squared() - g.dot(&p.position[i]) + eos.internal_energy(p.density[i]))
        })
        .sum()
}

/// One number per term [J, per unit width in 2D].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Terms {
    /// The pressure gradient, liquid and wall neighbours (eqs. 15, 49).
    pub pressure: f64,
    /// The internal energy the continuity rate puts in, sum m P / rho^2 (drho/dt)_continuity:
    /// against the liquid's pressure work it cancels, so pressure + compression is what the
    /// walls and the discretisation exchange.
    pub compression: f64,
    /// Monaghan's artificial viscosity (eq. 17).
    pub artificial_viscosity: f64,
    /// The laminar viscosity (eq. 50), liquid and no-slip wall neighbours.
    pub laminar_viscosity: f64,
    /// The surface-tension force: CSF (eqs. 36, 40) or the pairwise force (eq. 39).
    pub surface_tension: f64,
    /// The tank's motion: the work of its inertial forces (eq. 82; -a_tank . u for a
    /// translation) and, when it turns, of gravity turning in its axes.
    pub tank_motion: f64,
    /// The internal energy the delta-SPH diffusion puts in, sum m P / rho^2 (drho/dt)_diffusion.
    pub density_diffusion: f64,
    /// The friction of a 2D slice's front and back walls (eq. 76).
    pub side_walls: f64,
    /// The modelled Stokes layers of the tank's walls (eq. 77).
    pub wall_model: f64,
}

impl Terms {
    /// Each term by name, in the order of the output columns.
    pub fn named(&self) -> [(&'static str, f64); 9] {
        [
            ("pressure", self.pressure),
            ("compression", self.compression),
            ("artificial_viscosity", self.artificial_viscosity),
            ("laminar_viscosity", self.laminar_viscosity),
            ("surface_tension", self.surface_tension),
            ("tank_motion", self.tank_motion),
            ("density_diffusion", self.density_diffusion),
            ("side_walls", self.side_walls),
            ("wall_model", self.wall_model),
        ]
    }

    /// Every term times `factor` (2D: per unit width to the tank's width).
    pub fn scaled(&self, factor: f64) -> Self {
        let s = |v: f64| v * factor;
        Self {
            pressure: s(self.pressure),
            compression: s(self.compression),
            artificial_viscosity: s(self.artificial_viscosity),
            laminar_viscosity: s(self.laminar_viscosity),
            surface_tension: s(self.surface_tension),
            tank_motion: s(self.tank_motion),
            density_diffusion: s(self.density_diffusion),
            side_walls: s(self.side_walls),
            wall_model: s(self.wall_model),
        }
    }

    /// Adds `factor` times each of `other`'s terms.
    pub fn add_scaled(&mut self, factor: f64, other: &Terms) {
        self.pressure += factor * other.pressure;
        self.compression += factor * other.compression;
        self.artificial_viscosity += factor * other.artificial_viscosity;
        self.laminar_viscosity += factor * other.laminar_viscosity;
        self.surface_tension += factor * other.surface_tension;
        self.tank_motion += factor * other.tank_motion;
        self.density_diffusion += factor * other.density_diffusion;
        self.side_walls += factor * other.side_walls;
        self.wall_model += factor * other.wall_model;
    }

    /// In the order of `named`.
    pub fn sum(&self) -> f64 {
        self.named().iter().map(|(_, work)| work).sum()
    }
}

/// The works since t = 0 and the powers of the momentum terms at the last evaluation, from
/// which the next step's works are integrated by the trapezoidal rule.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Budget {
    pub work: Terms,
    /// The momentum terms' powers at the last force evaluation [W]; compression and diffusion
    /// are integrated in the drift, where their rates are known, and stay 0 here.
    pub power: Terms,
    /// Kinetic, potential and internal energy at t = 0 [J].
    pub initial_energy: f64,
}

impl Budget {
    /// Adds the works of the momentum terms over a step of `dt` whose end has the powers `power`.
    pub fn add_step(&mut self, power: &Terms, dt: f64) {
        let w = &mut self.work;
        let (old, new) = (&self.power, power);
        let trapezoid = |a: f64, b: f64| 0.5 * dt * (a + b);
        w.pressure += trapezoid(old.pressure, new.pressure);
        w.artificial_viscosity += trapezoid(old.artificial_viscosity, new.artificial_viscosity);
        w.laminar_viscosity += trapezoid(old.laminar_viscosity, new.laminar_viscosity);
        w.surface_tension += trapezoid(old.surface_tension, new.surface_tension);
        w.tank_motion += trapezoid(old.tank_motion, new.tank_motion);
        w.side_walls += trapezoid(old.side_walls, new.side_walls);
        w.wall_model += trapezoid(old.wall_model, new.wall_model);
        self.power = *power;
    }

    /// Adds the internal energy the drift put in by continuity and by diffusion.
    pub fn add_drift(&mut self, compression: f64, diffusion: f64) {
        self.work.compression += compression;
        self.work.density_diffusion += diffusion;
    }

    /// Delta(energy) minus the sum of the works: what the time integration made up (> 0) or
    /// lost (< 0) beyond the terms.
    pub fn residual(&self, energy: f64) -> f64 {
        energy - self.initial_energy - self.work.sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant power integrates exactly, and the residual is what the works do not explain.
    #[test]
    fn works_integrate_the_powers() {
        let mut budget = Budget { initial_energy: 1.0, ..Budget::default() };
        let power = Terms { artificial_viscosity: -2.0, tank_motion: 0.5, ..Terms::default() };
        budget.power = power;
        budget.add_step(&power, 0.1);
        budget.add_drift(0.25, -0.125);
        assert_eq!(budget.work.artificial_viscosity, -0.2);
        assert_eq!(budget.work.tank_motion, 0.05);
        assert_eq!(budget.work.sum(), -0.2 + 0.25 + 0.05 - 0.125);
        assert!((budget.residual(1.0 + budget.work.sum() + 1e-3) - 1e-3).abs() < 1e-15);
    }
}
