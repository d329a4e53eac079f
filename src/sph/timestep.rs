//! Explicit WCSPH time-step limits (Morris et al. 1997; Adami et al. 2012): the step is the
//! smallest of the acoustic CFL, body-force, viscous and capillary (Brackbill et al. 1992) limits.

use serde::{Deserialize, Serialize};
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Limit {
    Cfl,
    Force,
    Viscous,
    Capillary,
    Fixed,
    /// Shortened to land on the end of the communication or output interval.
    Landing,
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Limit::Cfl => "cfl",
            Limit::Force => "force",
            Limit::Viscous => "viscous",
            Limit::Capillary => "capillary",
            Limit::Fixed => "fixed",
            Limit::Landing => "landing",
        })
    }
}

/// Each limit of one step, kept so the diagnostics can show them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    pub cfl: f64,
    pub force: f64,
    pub viscous: f64,
    pub capillary: f64,
}

#[derive(Clone, Copy, Debug)]
pub struct Factors {
    pub cfl: f64,
    pub force: f64,
    pub viscous: f64,
    pub capillary: f64,
}

impl Limits {
    /// cfl h/(c0 + |u|max), force sqrt(h/|a|max), viscous h^2/nu (the scene's factors; nu that
    /// of the laminar term's stiffest modes), and capillary sqrt(rho h^3 / (2 pi sigma)) with
    /// `sigma_over_rho` when surface tension is on.
    pub fn new(
        factors: &Factors,
        h: f64,
        c0: f64,
        max_speed: f64,
        max_acceleration: f64,
        nu: Option<f64>,
        sigma_over_rho: Option<f64>,
    ) -> Self {
        let force = if max_acceleration > 0.0 { factors.force * (h / max_acceleration).sqrt() } else { f64::INFINITY };
        let viscous = match nu {
            Some(nu) if nu > 0.0 => factors.viscous * h * h / nu,
            _ => f64::INFINITY,
        };
        let capillary = sigma_over_rho
            .map_or(f64::INFINITY, |s| factors.capillary * (h.powi(3) / (2.0 * std::f64::consts::PI * s)).sqrt());
        Self { cfl: factors.cfl * h / (c0 + max_speed), force, viscous, capillary }
    }

    pub fn smallest(&self) -> (f64, Limit) {
        [
            (self.cfl, Limit::Cfl),
            (self.force, Limit::Force),
            (self.viscous, Limit::Viscous),
            (self.capillary, Limit::Capillary),
        ]
        .into_iter()
        .fold((f64::INFINITY, Limit::Cfl), |best, next| if next.0 < best.0 { next } else { best })
    }
}

/// The sub-step that advances from `t` towards `t_end` without overshooting: the whole rest
/// when it fits (within round-off of jittering communication steps), half of it when less than
/// two steps remain (no sliver of a last step), the stable step otherwise.
pub fn landing_step(t: f64, t_end: f64, stable: f64) -> (f64, bool) {
    let remaining = t_end - t;
    if remaining <= stable * (1.0 + 1e-9) {
        (remaining, true)
    } else if remaining < 2.0 * stable {
        (0.5 * remaining, false)
    } else {
        (stable, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_limit_wins_and_is_named() {
        let f = Factors { cfl: 0.25, force: 0.25, viscous: 0.125, capillary: 0.25 };
        let l = Limits::new(&f, 1e-3, 10.0, 0.0, 9.81, Some(1e-6), None);
        assert_eq!(l.smallest(), (l.cfl, Limit::Cfl));
        assert!((l.cfl - 2.5e-5).abs() < 1e-18);
        assert_eq!(l.capillary, f64::INFINITY);
        let l = Limits::new(&f, 1e-3, 10.0, 0.0, 9.81, Some(1.0), None);
        assert_eq!(l.smallest().1, Limit::Viscous);
        // Water, h = 1 mm: 0.25 sqrt(998e-9 / (2 pi 0.0728)) = 3.6927e-4 s, below the CFL step at c0 = 0.5 m/s.
        let l = Limits::new(&f, 1e-3, 0.5, 0.0, 0.0, None, Some(0.0728 / 998.0));
        assert_eq!(l.smallest().1, Limit::Capillary);
        assert!((l.capillary / 3.6927e-4 - 1.0).abs() < 1e-4, "{}", l.capillary);
    }

    #[test]
    fn landing_never_overshoots_and_absorbs_jitter() {
        assert_eq!(landing_step(0.0, 0.009999999999999998, 0.01), (0.009999999999999998, true));
        assert_eq!(landing_step(0.0, 0.015, 0.01), (0.0075, false));
        assert_eq!(landing_step(0.0, 0.05, 0.01), (0.01, false));
    }
}
