//! Presets for the speed-accuracy trade (`numerics.resolution`): particles along the tank length,
//! chosen from the ladder docs/accuracy.md measured, with what each rung measured there.

use super::Scene;
use serde::{Deserialize, Serialize};

/// `numerics.resolution`: a preset sets numerics.dx = tank.length / its particles along the tank;
/// `custom` keeps numerics.dx as given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Resolution {
    Draft,
    Standard,
    Fine,
    #[default]
    Custom,
}

/// One rung of docs/accuracy.md's ladder: the 2D millimetre tank with capillarity (free decay
/// and surge at omega_1 / 2), two cores.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rung {
    pub particles_along: f64,
    /// First-mode frequency against capillary-gravity theory.
    pub frequency_error: f64,
    /// Surge force amplitude against linear potential theory.
    pub force_error: f64,
    /// Wall time per simulated second, the two runs of the rung (free decay, surge) [s].
    pub wall_time_per_second: (f64, f64),
}

/// docs/accuracy.md, "Millimetre tank, 2D": L/25, L/50, L/100. The errors are the ladder's of
/// 2026-12-21 (the default numerics since: eq. 78's artificial viscosity, eq. 88's mirrors at
/// 90 deg); the wall times are the quiet machine's of the ladder before eq. 78, taken at the
/// former CFL factor 0.25 and divided by the steps' ratio at 0.5 (2 at L/25 and L/50; 1.65 at
/// L/100, where the capillary limit of eq. 60 bound first) and again by that from 0.5 to
/// today's 0.75 with the capillary factor 0.35 (1.57, 1.50, 1.38).
pub const LADDER: [Rung; 3] = [
    Rung { particles_along: 25.0, frequency_error: -0.02709, force_error: 0.00853, wall_time_per_second: (2.0, 4.1) },
    Rung { particles_along: 50.0, frequency_error: -0.00747, force_error: 0.00177, wall_time_per_second: (12.0, 24.0) },
    Rung {
        particles_along: 100.0,
        frequency_error: -0.00100,
        force_error: 0.00122,
        wall_time_per_second: (106.0, 157.0),
    },
];

impl Resolution {
    /// The rung a preset runs at; None for `custom`.
    pub fn rung(self) -> Option<&'static Rung> {
        match self {
            Self::Draft => Some(&LADDER[0]),
            Self::Standard => Some(&LADDER[1]),
            Self::Fine => Some(&LADDER[2]),
            Self::Custom => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Draft => "draft",
            Self::Standard => "standard",
            Self::Fine => "fine",
            Self::Custom => "custom",
        }
    }
}

impl Scene {
    /// numerics.dx of the preset, tank.length / its particles along; None for `custom`.
    pub fn preset_dx(&self) -> Option<f64> {
        self.numerics.resolution.rung().map(|rung| self.tank.length / rung.particles_along)
    }

    /// Sets numerics.dx from the preset (nothing for `custom`): where a scene is read, before
    /// it is validated.
    pub fn apply_resolution(&mut self) {
        if let Some(dx) = self.preset_dx() {
            self.numerics.dx = dx;
        }
    }

    /// The start-up line: the preset (or the custom dx), the liquid particles it gives, and what
    /// the ladder measured there (custom: at the rungs either side).
    pub fn resolution_report(&self) -> String {
        let n = &self.numerics;
        let along = self.tank.length / n.dx;
        let mut liquid = along * self.fill.height / n.dx;
        if self.dimension == 3 {
            liquid *= self.tank.width / n.dx;
        }
        let measured = |rung: &Rung| {
            format!(
                "L/{}: first-mode frequency {:+.1} %, surge force {:+.1} %, {:.0}-{:.0} s of wall time per simulated second on two cores",
                rung.particles_along,
                100.0 * rung.frequency_error,
                100.0 * rung.force_error,
                rung.wall_time_per_second.0,
                rung.wall_time_per_second.1
            )
        };
        let expected = match n.resolution.rung() {
            Some(rung) => format!("measured at {}", measured(rung)),
            None => {
                let below = LADDER.iter().rev().find(|r| r.particles_along <= along);
                let above = LADDER.iter().find(|r| r.particles_along >= along);
                let rungs: Vec<String> = below.into_iter().chain(above).map(measured).collect();
                format!("measured at the nearest rungs, {}", rungs.join("; "))
            }
        };
        format!(
            "resolution {} (numerics.resolution): dx = {:.4e} m = L/{along:.1}, about {liquid:.0} liquid particles; docs/accuracy.md (2D millimetre tank) {expected}",
            n.resolution.name(),
            n.dx
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_preset_sets_dx_from_the_tank_length_and_custom_keeps_it() {
        let mut scene = Scene::default();
        let custom = scene.numerics.dx;
        scene.apply_resolution();
        assert_eq!(scene.numerics.dx, custom);
        scene.numerics.resolution = Resolution::Draft;
        scene.apply_resolution();
        assert_eq!(scene.numerics.dx, scene.tank.length / 25.0);
        assert!(scene.resolution_report().contains("resolution draft"), "{}", scene.resolution_report());
    }

    #[test]
    fn a_preset_with_another_dx_is_refused() {
        let mut scene = Scene::default();
        scene.numerics.resolution = Resolution::Fine;
        let message = scene.validate().unwrap_err().to_string();
        assert!(message.contains("numerics.resolution = fine"), "{message}");
        scene.apply_resolution();
        assert!(scene.validate().is_ok());
    }
}
