//! `Scene::resolve`: the one place where the `auto` switches and the derived constants become
//! concrete values, in the order each needs the last.

use super::dimensionless::{self, Groups, Scales};
use super::{ArtificialViscosity, Continuity, LaminarOperator, Scene, SurfaceTensionModel, WallSlip};
use crate::sph::kernel;
use crate::sph::pairwise_force::Pairwise;
use crate::sph::stokes_layer::StokesLayer;

/// `auto` models the walls' Stokes layers (eq. 77) where they are thinner than this many
/// particle spacings, sqrt(2 nu / omega_1) / dx; thicker ones the laminar term resolves.
pub const WALL_MODEL_BELOW: f64 = 1.0;

/// The settled start (eq. 80) drags the liquid at full strength for this many first-mode
/// periods,
pub const SETTLING_PERIODS: f64 = 1.0;
/// then lets it go over this many more: about five acoustic periods in the default tank.
pub const FADE_PERIODS: f64 = 0.5;

/// The settled start (eq. 80): a drag of `drag_rate` over `duration`, then fading to nothing
/// over `fade`, before t = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settling {
    pub duration: f64,
    pub fade: f64,
    /// 2 omega_1: critical damping for the first mode [1/s].
    pub drag_rate: f64,
}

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
    /// The Stokes-layer law at the first-mode frequency (eqs. 76-77).
    pub stokes_layer: StokesLayer,
    /// The friction rate of a 2D slice's front and back walls (eq. 76) [1/s], when it runs.
    pub side_walls: Option<f64>,
    /// Whether the tank's no-slip walls are modelled by their Stokes layers (eq. 77) instead
    /// of resolved by the laminar term's wall pairs.
    pub wall_model: bool,
    /// How the liquid settles before t = 0, when it does.
    pub settling: Option<Settling>,
}

impl Scene {
    /// Resolves, in order: h; the surface-tension model (`auto` by the Bond number of the
    /// given sigma) and its sigma / rho0; the pairwise force's calibration; the sound speed
    /// (which the pairwise force's cohesive pressure can raise); the dimensionless groups; the
    /// laminar viscosity (`auto` by the Stokes-layer damping ratio, never without a viscosity);
    /// the side walls' friction (`auto` likewise, with the laminar term and no-slip walls); the
    /// wall model (`auto` by the Stokes layer's thickness in spacings).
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
        let laminar_on = self.physics.laminar_viscosity.is_on(|| groups.viscosity_matters());
        let laminar_viscosity = laminar_on && self.fluid.viscosity > 0.0;
        let stokes_layer = StokesLayer::new(self.fluid.viscosity, groups.sloshing_frequency);
        let viscous_walls = laminar_viscosity && self.tank.walls && self.physics.wall_slip != WallSlip::FreeSlip;
        Resolved {
            smoothing_length,
            surface_tension,
            sigma_over_rho,
            pairwise,
            sound_speed,
            groups,
            laminar_viscosity,
            stokes_layer,
            side_walls: self.side_walls(&stokes_layer, viscous_walls),
            wall_model: self.wall_model(&groups, viscous_walls),
            settling: self.settling(groups.sloshing_frequency),
        }
    }

    /// `auto`: for a layer across a walled tank under full gravity from t = 0 (`settles`);
    /// the drag critically damps the first mode of angular frequency `omega`.
    fn settling(&self, omega: f64) -> Option<Settling> {
        self.numerics.settle.is_on(|| self.can_settle()).then(|| Settling {
            duration: SETTLING_PERIODS * 2.0 * std::f64::consts::PI / omega,
            fade: FADE_PERIODS * 2.0 * std::f64::consts::PI / omega,
            drag_rate: 2.0 * omega,
        })
    }

    /// Whether the liquid has an equilibrium to settle to: a layer, alone, in a walled tank,
    /// under gravity that is on from the start.
    pub fn can_settle(&self) -> bool {
        self.sloshes()
            && self.fill.column_length.is_none()
            && self.fill.droplet.is_none()
            && self.fluid.gravity_ramp_time == 0.0
            && self.gravity().norm() > 0.0
            && self.physics.body_force
    }

    /// `auto`: on in 2D with no-slip tank walls and the laminar term where the side walls damp
    /// the first mode by `dimensionless::NEGLIGIBLE_DAMPING_RATIO` or more; never in 3D, whose
    /// side walls are particles, nor without a viscosity.
    fn side_walls(&self, law: &StokesLayer, viscous_walls: bool) -> Option<f64> {
        let rate = law.between_walls(self.tank.width);
        let on = self
            .physics
            .side_walls
            .is_on(|| viscous_walls && law.damping_ratio(rate) >= dimensionless::NEGLIGIBLE_DAMPING_RATIO);
        (on && self.dimension == 2 && self.fluid.viscosity > 0.0).then_some(rate)
    }

    /// `auto`: on with no-slip tank walls and the laminar term where the Stokes layer is thinner
    /// than `WALL_MODEL_BELOW` spacings; never without walls or a viscosity.
    fn wall_model(&self, groups: &Groups, viscous_walls: bool) -> bool {
        let on =
            self.physics.wall_model.is_on(|| viscous_walls && groups.particles_across_stokes_layer < WALL_MODEL_BELOW);
        on && self.tank.walls && self.fluid.viscosity > 0.0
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

impl Scene {
    /// The run log's lines on the scene: the dimensionless groups and their verdicts, the
    /// first-mode damping that each running term is expected to give, and how the run starts.
    pub fn report(&self) -> Vec<String> {
        let resolved = self.resolve();
        let mut lines = vec![self.resolution_report()];
        lines.extend(resolved.groups.report(self.fluid.viscosity, self.numerics.artificial_viscosity));
        if self.sloshes() {
            lines.push(resolved.damping_report(self));
        }
        if self.physics.wall_images {
            lines.push("walls: the liquid's images across them in continuity and momentum (eq. 90)".into());
        }
        if self.numerics.continuity == Continuity::Renormalised {
            lines.push("continuity: the velocity divergence renormalised (eq. 91)".into());
        }
        if resolved.laminar_viscosity && self.numerics.laminar_operator == LaminarOperator::Stress {
            lines.push(
                "laminar term: the viscous stress's divergence (eq. 92), eq. 50 within a support of no-slip walls"
                    .into(),
            );
        }
        lines.push(match resolved.settling {
            Some(s) => format!(
                "settled start (eq. 80): {:.4} s under a drag of {:.1} /s, let go over {:.4} s, before t = 0",
                s.duration, s.drag_rate, s.fade
            ),
            None => "start as built: the lattice is not settled (numerics.settle)".into(),
        });
        lines
    }

    /// Whether the liquid has a sloshing first mode: a layer in a closed tank.
    fn sloshes(&self) -> bool {
        self.tank.walls && !self.tank.periodic_x && self.fill.height > 0.0
    }
}

impl Resolved {
    /// Each physical damping term by name with the first-mode damping ratio that theory gives
    /// it, None where it does not run: the bulk viscosity (Lamb), the tank walls' Stokes layers
    /// (eq. 70), the 2D side walls' (eq. 76).
    fn damping_terms(&self, scene: &Scene) -> [(String, Option<f64>); 3] {
        let g = &self.groups;
        let walls = if scene.dimension == 3 { "bottom, end and side walls" } else { "bottom and end walls" };
        let no_slip_walls = scene.tank.walls && scene.physics.wall_slip != WallSlip::FreeSlip;
        [
            ("bulk viscosity (Lamb)".to_string(), self.laminar_viscosity.then_some(g.bulk_damping_ratio)),
            (
                format!("{walls} (eq. 70, {})", if self.wall_model { "modelled, eq. 77" } else { "resolved" }),
                (self.laminar_viscosity && no_slip_walls || self.wall_model).then_some(g.viscous_damping_ratio),
            ),
            (
                "2D front and back walls (eq. 76)".to_string(),
                self.side_walls.map(|k| self.stokes_layer.damping_ratio(k)),
            ),
        ]
    }

    /// The first-mode damping ratio that theory gives the physical terms that run, summed.
    pub fn physical_damping_ratio(&self, scene: &Scene) -> f64 {
        self.damping_terms(scene).iter().filter_map(|(_, zeta)| *zeta).sum()
    }

    /// The part of it from the walls' Stokes layers, which also lower omega_1 by as much
    /// (their shear leads the velocity by 45 degrees, eq. 76), unlike the bulk viscosity's.
    pub fn wall_damping_ratio(&self, scene: &Scene) -> f64 {
        self.damping_terms(scene)[1..].iter().filter_map(|(_, zeta)| *zeta).sum()
    }

    /// The first-mode damping ratio of each physical damping term, "off" where it does not
    /// run, their sum, and what the artificial viscosity adds.
    fn damping_report(&self, scene: &Scene) -> String {
        let each: Vec<String> = self
            .damping_terms(scene)
            .iter()
            .map(|(name, zeta)| match zeta {
                Some(zeta) => format!("{name} {:.3} %", 100.0 * zeta),
                None => format!("{name} off"),
            })
            .collect();
        let artificial = match scene.numerics.artificial_viscosity {
            _ if self.groups.artificial_damping_ratio == 0.0 => "no artificial viscosity".to_string(),
            ArtificialViscosity::Monaghan => format!(
                "the artificial viscosity taken as a viscosity adds {:.3} % (a lower bound)",
                100.0 * self.groups.artificial_damping_ratio
            ),
            ArtificialViscosity::Reconstructed => {
                "the artificial viscosity damps only what is not smooth (eq. 78)".into()
            }
        };
        format!(
            "first-mode damping ratio expected: {}; physical total {:.3} %; {artificial}; the run's work.* outputs say what each term dissipates (docs/validation.md 6b)",
            each.join(", "),
            100.0 * self.physical_damping_ratio(scene),
        )
    }

    /// Wall layers of spacing `step` that fill the kernel support; a sliver under 5 % of a
    /// layer, where W < 1e-6 W(0), is left.
    pub fn wall_layers(&self, step: f64) -> usize {
        (kernel::support_radius(self.smoothing_length) / step - 0.05).ceil() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Switch;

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

    /// `auto` runs the side walls of the default 5 mm slice (eq. 70's 1/B term, 1.8 %), not of
    /// a 1 m wide one (0.02 %), nor with free-slip walls, nor in 3D.
    #[test]
    fn auto_side_walls_follow_their_damping() {
        let mut scene = Scene::default();
        let resolved = scene.resolve();
        let zeta = resolved.stokes_layer.damping_ratio(resolved.side_walls.expect("side walls in the default slice"));
        assert!((zeta - 0.0178).abs() < 5e-4, "{zeta}");
        scene.tank.width = 1.0;
        assert_eq!(scene.resolve().side_walls, None);
        scene.tank.width = 5e-3;
        scene.physics.wall_slip = WallSlip::FreeSlip;
        assert_eq!(scene.resolve().side_walls, None);
        scene.physics.side_walls = Switch::On;
        assert!(scene.resolve().side_walls.is_some(), "on when asked for");
        scene.dimension = 3;
        assert_eq!(scene.resolve().side_walls, None);
    }
}
