//! `Scene::resolve`: the one place where the `auto` switches and the derived constants become
//! concrete values, in the order each needs the last.

use super::dimensionless::{self, Groups, Scales};
use super::{Scene, SurfaceTensionModel, Switch};
use crate::sph::kernel;
use crate::sph::pairwise_force::Pairwise;

/// What a scene's run uses, every `auto` decided.
#[derive(Clone, Copy, Debug)]
pub struct Resolved {
    /// h = h_over_dx dx [m].
    pub smoothing_length: f64,
    /// The surface-tension model that runs (never `Auto`).
    pub surface_tension: SurfaceTensionModel,
    /// sigma / rho0 of that model, 0 when none runs.
    pub sigma_over_rho: f64,
    /// The pairwise force (eq. 39), calibrated, when it is the model that runs.
    pub pairwise: Option<Pairwise>,
    /// c0 as given, or by the Mach rule (eq. 43).
    pub sound_speed: f64,
    /// The dimensionless groups of the scene with these values.
    pub groups: Groups,
    /// Whether the laminar viscosity term runs.
    pub laminar_viscosity: bool,
}

impl Scene {
    /// Resolves, in order: h; the surface-tension model (`auto` by the Bond number of the
    /// given sigma) and its sigma / rho0; the pairwise force's calibration; the sound speed
    /// (which the pairwise force's cohesive pressure can raise); the dimensionless groups; the
    /// laminar viscosity (`auto` by the Stokes-layer damping ratio, never without a viscosity).
    pub fn resolve(&self) -> Resolved {
        let smoothing_length = self.numerics.h_over_dx * self.numerics.dx;
        let surface_tension = self.surface_tension_model();
        let sigma_over_rho = if surface_tension == SurfaceTensionModel::None {
            0.0
        } else {
            self.surface_tension.sigma / self.fluid.density
        };
        let pairwise =
            (surface_tension == SurfaceTensionModel::Pairwise).then(|| self.pairwise_force(smoothing_length));
        let sound_speed = self.sound_speed(pairwise);
        let groups = Groups::new(&Scales::of(self, sigma_over_rho, sound_speed, smoothing_length));
        let laminar_on = match self.physics.laminar_viscosity {
            Switch::Off => false,
            Switch::On => true,
            Switch::Auto => groups.viscosity_matters(),
        };
        Resolved {
            smoothing_length,
            surface_tension,
            sigma_over_rho,
            pairwise,
            sound_speed,
            groups,
            laminar_viscosity: laminar_on && self.fluid.viscosity > 0.0,
        }
    }

    /// `auto`: CSF where the Bond number rho g L^2 / sigma is below
    /// `dimensionless::NEGLIGIBLE_BOND`, none above.
    fn surface_tension_model(&self) -> SurfaceTensionModel {
        match self.surface_tension.model {
            SurfaceTensionModel::Auto => {
                let bond = dimensionless::bond(
                    self.fluid.density,
                    self.gravity().norm(),
                    self.tank.length,
                    self.surface_tension.sigma,
                );
                if bond < dimensionless::NEGLIGIBLE_BOND { SurfaceTensionModel::Csf } else { SurfaceTensionModel::None }
            }
            model => model,
        }
    }

    /// The pairwise force calibrated on the scene's lattice, range R = the kernel support.
    fn pairwise_force(&self, h: f64) -> Pairwise {
        let (st, dx, range) = (&self.surface_tension, self.numerics.dx, kernel::support_radius(h));
        match self.dimension {
            2 => Pairwise::calibrated::<2>(st.sigma, st.contact_angle, dx, range, st.fluid_strength, st.wall_strength),
            _ => Pairwise::calibrated::<3>(st.sigma, st.contact_angle, dx, range, st.fluid_strength, st.wall_strength),
        }
    }

    /// c0 as given, or from the Mach rule c0 = mach_factor * max(U, sqrt(|g| H), sqrt(|P| / rho0)),
    /// P the pairwise force's cohesive bulk pressure: the liquid carries it by compressing
    /// |P| / (rho0 c0^2), which the factor keeps as small as for gravity (Morris et al. 1997; P of
    /// Tartakovsky & Panchenko 2016).
    fn sound_speed(&self, pairwise: Option<Pairwise>) -> f64 {
        self.fluid.sound_speed.unwrap_or_else(|| {
            let dx = self.numerics.dx;
            let bulk_pressure = pairwise
                .map_or(0.0, |p| if self.dimension == 2 { p.bulk_pressure::<2>(dx) } else { p.bulk_pressure::<3>(dx) });
            let wave_speed = (self.gravity().norm() * self.fill.height).sqrt();
            let cohesion_speed = (-bulk_pressure / self.fluid.density).sqrt();
            self.fluid.mach_factor * self.fluid.expected_velocity.max(wave_speed).max(cohesion_speed)
        })
    }
}

impl Resolved {
    /// Wall layers of spacing `step` that fill the kernel support; a sliver under 5 % of a
    /// layer, where W < 1e-6 W(0), is left.
    pub fn wall_layers(&self, step: f64) -> usize {
        (kernel::support_radius(self.smoothing_length) / step - 0.05).ceil() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `auto` takes CSF in the millimetre tank (Bond 17) and leaves it out at a metre (Bond 1.3e5).
    #[test]
    fn auto_surface_tension_follows_the_bond_number() {
        let mut scene = Scene::default();
        assert_eq!(scene.surface_tension.model, SurfaceTensionModel::Auto);
        assert_eq!(scene.resolve().surface_tension, SurfaceTensionModel::Csf);
        scene.tank.length = 1.0;
        assert_eq!(scene.resolve().surface_tension, SurfaceTensionModel::None);
        scene.surface_tension.sigma = 0.0;
        scene.tank.length = 11.3e-3;
        assert_eq!(scene.resolve().surface_tension, SurfaceTensionModel::None, "no sigma, no surface tension");
    }

    /// `auto` keeps the laminar term in the millimetre tank (Stokes-layer damping 0.79 %) and
    /// drops it at a metre (0.031 %); a scene writes the switch as a flag or "auto".
    #[test]
    fn auto_laminar_viscosity_follows_the_stokes_layer_damping() {
        let mut scene = Scene::from_toml_str("[physics]\nlaminar_viscosity = \"auto\"").unwrap();
        assert_eq!(scene.physics.laminar_viscosity, Switch::Auto);
        assert!(scene.resolve().laminar_viscosity);
        (scene.tank.length, scene.tank.height, scene.fill.height, scene.numerics.dx) = (1.0, 1.0, 0.5, 0.02);
        assert!(!scene.resolve().laminar_viscosity);
        assert_eq!(Scene::from_toml_str(&scene.to_toml_string()).unwrap(), scene);
        assert_eq!(
            Scene::from_toml_str("[physics]\nlaminar_viscosity = false").unwrap().physics.laminar_viscosity,
            Switch::Off
        );
        let rejected = Scene::from_toml_str("[physics]\nlaminar_viscosity = \"sometimes\"").unwrap_err().to_string();
        assert!(rejected.contains("expected true, false or \"auto\""));
    }
}
