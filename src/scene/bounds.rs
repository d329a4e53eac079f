//! The one table of the parameters' ranges: `validate` checks a scene against it, and the FMU's
//! variable table takes its min and max from it.

/// The largest value a field may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Upper {
    Value(f64),
    Unbounded,
    /// The tank's inner height (the fill depth).
    TankHeight,
    /// The tank's inner length (the dam-break column).
    TankLength,
}

/// The range of one field: finite, above `lower` (strictly when `open`), at most `upper`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    pub lower: f64,
    pub open: bool,
    pub upper: Upper,
}

/// Finite and > 0.
const POSITIVE: Bound = Bound { lower: 0.0, open: true, upper: Upper::Unbounded };
/// Finite and >= 0.
const NON_NEGATIVE: Bound = Bound { lower: 0.0, open: false, upper: Upper::Unbounded };

const fn closed(lower: f64, upper: f64) -> Bound {
    Bound { lower, open: false, upper: Upper::Value(upper) }
}

const fn up_to(upper: Upper) -> Bound {
    Bound { lower: 0.0, open: false, upper }
}

/// Every bounded field by its scene name (`section.field`).
pub const BOUNDS: &[(&str, Bound)] = &[
    ("dimension", closed(2.0, 3.0)),
    ("tank.length", POSITIVE),
    ("tank.width", POSITIVE),
    ("tank.height", POSITIVE),
    ("fill.height", up_to(Upper::TankHeight)),
    ("fill.column_length", up_to(Upper::TankLength)),
    ("fluid.density", POSITIVE),
    ("fluid.viscosity", closed(0.0, 1.0)),
    ("fluid.sound_speed", POSITIVE),
    ("fluid.expected_velocity", NON_NEGATIVE),
    ("fluid.mach_factor", POSITIVE),
    ("fluid.gravity_ramp_time", NON_NEGATIVE),
    ("numerics.dx", POSITIVE),
    ("numerics.h_over_dx", closed(1.0, 3.0)),
    ("numerics.cfl", closed(1e-3, 1.0)),
    ("numerics.force_factor", closed(1e-3, 1.0)),
    ("numerics.viscous_factor", closed(1e-3, 0.5)),
    ("numerics.capillary_factor", closed(1e-3, 1.0)),
    ("numerics.fixed_dt", POSITIVE),
    ("numerics.newmark_gamma", closed(0.5, 1.0)),
    ("numerics.newmark_beta", closed(0.0, 0.5)),
    ("numerics.delta", closed(0.0, 1.0)),
    ("numerics.alpha", closed(0.0, 10.0)),
    ("numerics.threads", NON_NEGATIVE),
    ("numerics.max_density_deviation", closed(1e-4, 0.9)),
    ("numerics.min_dt_fraction", closed(0.0, 0.5)),
    ("surface_tension.sigma", closed(0.0, 10.0)),
    ("surface_tension.contact_angle", closed(0.0, 180.0)),
    ("surface_tension.surface_threshold", closed(0.05, 1.0)),
    ("surface_tension.fluid_strength", NON_NEGATIVE),
    ("surface_tension.wall_strength", NON_NEGATIVE),
    ("output.end_time", NON_NEGATIVE),
    ("output.interval", POSITIVE),
    ("output.vtk_interval", NON_NEGATIVE),
];

/// The bound of a field, if the table has one.
pub fn of(field: &str) -> Option<&'static Bound> {
    BOUNDS.iter().find(|(name, _)| *name == field).map(|(_, bound)| bound)
}

impl Bound {
    /// The upper limit as a number: a fixed one, or one that depends on the tank; None if
    /// unbounded.
    pub fn upper_value(&self, tank_length: f64, tank_height: f64) -> Option<f64> {
        match self.upper {
            Upper::Value(v) => Some(v),
            Upper::Unbounded => None,
            Upper::TankHeight => Some(tank_height),
            Upper::TankLength => Some(tank_length),
        }
    }

    /// The fixed upper limit, for a table that cannot know the tank (the FMU's max).
    pub fn fixed_upper(&self) -> Option<f64> {
        match self.upper {
            Upper::Value(v) => Some(v),
            _ => None,
        }
    }

    /// Whether v lies in the range, with `upper` the resolved upper limit.
    pub fn admits(&self, v: f64, upper: Option<f64>) -> bool {
        let above = if self.open { v > self.lower } else { v >= self.lower };
        v.is_finite() && above && upper.is_none_or(|hi| v <= hi)
    }

    /// The rule a refused value broke, in words.
    pub fn rule(&self, upper: Option<f64>) -> String {
        match (self.open, upper) {
            (true, None) => format!("must be a finite number > {}", self.lower),
            (false, None) => format!("must be a finite number >= {}", self.lower),
            (true, Some(hi)) => format!("must lie in ({}, {hi}]", self.lower),
            (false, Some(hi)) => format!("must lie in [{}, {hi}]", self.lower),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_named_once() {
        let names: std::collections::HashSet<_> = BOUNDS.iter().map(|(name, _)| name).collect();
        assert_eq!(names.len(), BOUNDS.len());
    }

    #[test]
    fn rules_match_what_they_admit() {
        let positive = of("tank.length").unwrap();
        assert!(!positive.admits(0.0, None) && positive.admits(1e-9, None) && !positive.admits(f64::INFINITY, None));
        assert_eq!(positive.rule(None), "must be a finite number > 0");
        let fill = of("fill.height").unwrap();
        assert_eq!(fill.upper_value(2.0, 1.0), Some(1.0));
        assert!(fill.admits(1.0, Some(1.0)) && !fill.admits(1.5, Some(1.0)) && !fill.admits(f64::NAN, Some(1.0)));
        assert_eq!(fill.rule(Some(0.0113)), "must lie in [0, 0.0113]");
    }
}
