//! The scene's dimensionless groups, and what they say about which terms matter (issue 6,
//! "model only what the scene needs"). Lengths are the tank length L and the fill depth h, the
//! velocity scale U the one the Mach rule sets the sound speed on.

use super::Scene;
use crate::sph::viscosity::ArtificialViscosity;
use std::f64::consts::PI;

/// Above this Bond number rho g L^2 / sigma, surface tension moves the first sloshing frequency
/// by less than 0.5 % (its share of omega_1^2 is pi^2 / (Bo + pi^2)).
pub const NEGLIGIBLE_BOND: f64 = 1e3;
/// Below this first-mode damping ratio from the Stokes layers, laminar viscosity is left out.
pub const NEGLIGIBLE_DAMPING_RATIO: f64 = 1e-3;

/// Eq. 68: omega_n of the n-th linear sloshing mode, free contact line (mode shape cos(n pi x / L)):
/// omega_n^2 = (g k + sigma k^3 / rho) tanh(k h), k = n pi / L.
pub fn sloshing_frequency(n: usize, length: f64, depth: f64, g: f64, sigma_over_rho: f64) -> f64 {
    let k = n as f64 * PI / length;
    ((g * k + sigma_over_rho * k.powi(3)) * (k * depth).tanh()).sqrt()
}

/// Bo = rho g L^2 / sigma.
pub fn bond(density: f64, gravity: f64, length: f64, sigma: f64) -> f64 {
    density * gravity * length * length / sigma
}

/// What the groups are made of, in SI units.
#[derive(Clone, Copy, Debug)]
pub struct Scales {
    pub length: f64,
    /// Breadth across the motion in 3D (its side walls add Stokes layers); `None` in 2D.
    pub breadth: Option<f64>,
    pub depth: f64,
    pub gravity: f64,
    pub density: f64,
    pub viscosity: f64,
    pub surface_tension: f64,
    pub sound_speed: f64,
    pub velocity: f64,
    pub dx: f64,
    pub smoothing_length: f64,
    pub artificial_viscosity: f64,
}

impl Scales {
    /// The scales of a scene with its resolved sigma / rho0 (0 when no surface-tension model
    /// runs), sound speed and smoothing length: the artificial viscosity when its term is on,
    /// the velocity the Mach rule takes, max(expected_velocity, sqrt(g h)).
    pub fn of(scene: &Scene, sigma_over_rho: f64, sound_speed: f64, smoothing_length: f64) -> Self {
        let gravity = scene.gravity().norm();
        Self {
            length: scene.tank.length,
            breadth: (scene.dimension == 3).then_some(scene.tank.width),
            depth: scene.fill.height,
            gravity,
            density: scene.fluid.density,
            viscosity: scene.fluid.viscosity,
            surface_tension: sigma_over_rho * scene.fluid.density,
            sound_speed,
            velocity: scene.fluid.expected_velocity.max((gravity * scene.fill.height).sqrt()),
            dx: scene.numerics.dx,
            smoothing_length,
            artificial_viscosity: if scene.physics.artificial_viscosity { scene.numerics.alpha } else { 0.0 },
        }
    }
}

/// The groups and the estimates derived from them.
#[derive(Clone, Copy, Debug)]
pub struct Groups {
    /// Bo = rho g L^2 / sigma (infinite without surface tension).
    pub bond: f64,
    /// We = rho U^2 L / sigma.
    pub weber: f64,
    /// Re = U L / nu.
    pub reynolds: f64,
    /// Oh = nu sqrt(rho / (sigma L)).
    pub ohnesorge: f64,
    /// Ma = U / c0.
    pub mach: f64,
    /// omega_1 of linear sloshing theory, with capillarity (free contact line) [rad/s].
    pub sloshing_frequency: f64,
    /// 1 - omega_1(sigma = 0) / omega_1: how much dropping surface tension lowers omega_1.
    pub frequency_change_without_surface_tension: f64,
    /// Stokes layer thickness sqrt(2 nu / omega_1) [m], and in particle spacings.
    pub stokes_layer: f64,
    pub particles_across_stokes_layer: f64,
    /// First-mode damping ratio from the laminar Stokes layers on the walls.
    pub viscous_damping_ratio: f64,
    /// The kinematic viscosity the artificial viscosity amounts to, alpha h c0 / (2 (D + 2)).
    pub artificial_viscosity_equivalent: f64,
    /// First-mode damping ratio of the liquid's viscosity in the bulk, 2 nu k^2 / omega_1 (Lamb,
    /// Hydrodynamics, sec. 348), and of the artificial viscosity taken as such a viscosity.
    pub bulk_damping_ratio: f64,
    pub artificial_damping_ratio: f64,
}

impl Groups {
    pub fn new(s: &Scales) -> Self {
        let sigma_over_rho = s.surface_tension / s.density;
        let omega = sloshing_frequency(1, s.length, s.depth, s.gravity, sigma_over_rho);
        let omega_gravity = sloshing_frequency(1, s.length, s.depth, s.gravity, 0.0);
        let stokes_layer = (2.0 * s.viscosity / omega).sqrt();
        let dimension = if s.breadth.is_some() { 3.0 } else { 2.0 };
        Self {
            bond: bond(s.density, s.gravity, s.length, s.surface_tension),
            weber: s.density * s.velocity * s.velocity * s.length / s.surface_tension,
            reynolds: s.velocity * s.length / s.viscosity,
            ohnesorge: s.viscosity * (s.density / (s.surface_tension * s.length)).sqrt(),
            mach: s.velocity / s.sound_speed,
            sloshing_frequency: omega,
            frequency_change_without_surface_tension: 1.0 - omega_gravity / omega,
            stokes_layer,
            particles_across_stokes_layer: stokes_layer / s.dx,
            viscous_damping_ratio: stokes_layer_damping(s, omega),
            // Monaghan (2005), Rep. Prog. Phys. 68, eq. 4.18: nu = alpha h c / (2 (d + 2)).
            bulk_damping_ratio: bulk_damping(s.viscosity, s.length, omega),
            artificial_damping_ratio: bulk_damping(
                s.artificial_viscosity * s.smoothing_length * s.sound_speed / (2.0 * (dimension + 2.0)),
                s.length,
                omega,
            ),
            artificial_viscosity_equivalent: s.artificial_viscosity * s.smoothing_length * s.sound_speed
                / (2.0 * (dimension + 2.0)),
        }
    }

    pub fn surface_tension_matters(&self) -> bool {
        self.bond < NEGLIGIBLE_BOND
    }

    pub fn viscosity_matters(&self) -> bool {
        self.viscous_damping_ratio >= NEGLIGIBLE_DAMPING_RATIO
    }

    /// The groups and the verdict on each term, one line each, for the run's log, with the
    /// artificial viscosity's `form`.
    pub fn report(&self, viscosity: f64, form: ArtificialViscosity) -> Vec<String> {
        let verdict = |matters: bool| if matters { "matters" } else { "negligible" };
        vec![
            format!(
                "Bond {:.3e}, Weber {:.3e}, Reynolds {:.3e}, Ohnesorge {:.3e}, Mach {:.3}",
                self.bond, self.weber, self.reynolds, self.ohnesorge, self.mach
            ),
            format!(
                "surface tension {}: without it the first sloshing frequency ({:.4} Hz) drops by {:.2} % (negligible above Bond {NEGLIGIBLE_BOND:e})",
                verdict(self.surface_tension_matters()),
                self.sloshing_frequency / (2.0 * PI),
                100.0 * self.frequency_change_without_surface_tension
            ),
            format!(
                "laminar viscosity {}: Stokes layer {:.3e} m = {:.2} particle spacings, first-mode damping ratio {:.3} % from it on no-slip walls (negligible below {} %)",
                verdict(self.viscosity_matters()),
                self.stokes_layer,
                self.particles_across_stokes_layer,
                100.0 * self.viscous_damping_ratio,
                100.0 * NEGLIGIBLE_DAMPING_RATIO
            ),
            self.artificial_viscosity_report(viscosity, form),
            format!("density error of the weakly compressible liquid about Mach^2 = {:.2e}", self.mach * self.mach),
        ]
    }

    fn artificial_viscosity_report(&self, viscosity: f64, form: ArtificialViscosity) -> String {
        let equivalent = format!(
            "nu = {:.3e} m^2/s, {:.2} times the liquid's",
            self.artificial_viscosity_equivalent,
            self.artificial_viscosity_equivalent / viscosity
        );
        match form {
            _ if self.artificial_viscosity_equivalent == 0.0 => "no artificial viscosity".into(),
            ArtificialViscosity::Monaghan => format!("artificial viscosity (eq. 17) amounts to {equivalent}"),
            ArtificialViscosity::Reconstructed => format!(
                "artificial viscosity (eq. 78) damps only what is not smooth: on a compression, an impact or the lattice's noise it amounts to {equivalent}, on a smooth incompressible flow to none"
            ),
        }
    }
}

/// 2 nu k^2 / omega of the first mode, k = pi / L: the viscous decay rate of a free-surface wave
/// away from walls over its frequency.
fn bulk_damping(viscosity: f64, length: f64, omega: f64) -> f64 {
    let k = PI / length;
    2.0 * viscosity * k * k / omega
}

/// Linear first mode, no-slip walls, clean free surface: the Stokes layers dissipate
/// (rho / 2) sqrt(nu omega / 2) U^2 per unit wall area for a slip-velocity amplitude U
/// (Landau & Lifshitz, Fluid Mechanics, sec. 24); over the mode's wall velocities, against its
/// energy (zeta = mean dissipation / (2 omega energy)), zeta = sqrt(nu / (2 omega))
/// [k / sinh 2kh + (1 - 2kh / sinh 2kh) / L] in 2D (bottom and end walls), plus
/// sqrt(nu / (2 omega)) / B for the side walls of a 3D tank. Contact-line and surface-film
/// damping, often larger in small tanks, are not in it.
fn stokes_layer_damping(s: &Scales, omega: f64) -> f64 {
    let k = PI / s.length;
    let two_kh = 2.0 * k * s.depth;
    let root = (s.viscosity / (2.0 * omega)).sqrt();
    let bottom_and_ends = k / two_kh.sinh() + (1.0 - two_kh / two_kh.sinh()) / s.length;
    root * (bottom_and_ends + s.breadth.map_or(0.0, |b| 1.0 / b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn water_tank(length: f64) -> Scales {
        let depth = 0.5 * length;
        Scales {
            length,
            breadth: None,
            depth,
            gravity: 9.81,
            density: 998.0,
            viscosity: 1e-6,
            surface_tension: 0.0728,
            sound_speed: 10.0 * (9.81 * depth).sqrt(),
            velocity: (9.81 * depth).sqrt(),
            dx: length / 40.0,
            smoothing_length: length / 20.0,
            artificial_viscosity: 0.01,
        }
    }

    /// The millimetre tank of analytic.md (L = 11.29 mm, h = L/2, 10 Hz with capillarity, 7.16 mm
    /// for 10 Hz without): capillarity sets the frequency, and the Stokes layers damp about 1 %.
    #[test]
    fn in_the_millimetre_tank_surface_tension_and_viscosity_matter() {
        let g = Groups::new(&water_tank(11.29e-3));
        assert!((g.bond - 998.0 * 9.81 * 11.29e-3f64.powi(2) / 0.0728).abs() < 1e-9);
        assert!((g.sloshing_frequency / (2.0 * PI) - 10.0).abs() < 0.01);
        // At fixed h / L the gravity-only frequency sqrt(g k tanh kh) scales as L^(-1/2), and it is
        // 10 Hz at 7.16 mm: without capillarity the 11.29 mm tank sloshes at 10 Hz sqrt(7.16 / 11.29).
        assert!((1.0 - g.frequency_change_without_surface_tension - (7.16f64 / 11.29).sqrt()).abs() < 2e-3);
        assert!(g.surface_tension_matters() && g.viscosity_matters());
        assert!(g.viscous_damping_ratio > 0.005 && g.viscous_damping_ratio < 0.02, "{}", g.viscous_damping_ratio);
    }

    /// The bulk damping of issue 13's tanks: 0.25 % in the millimetre tank, 0.004 % in the
    /// 0.2 m tank half full; alpha = 0.01 taken as a viscosity gives 1.66 and 124 times more.
    #[test]
    fn bulk_damping_matches_issue_13s_estimates() {
        let millimetre = Groups::new(&water_tank(11.3e-3));
        assert!((millimetre.bulk_damping_ratio / 0.0025 - 1.0).abs() < 0.02, "{}", millimetre.bulk_damping_ratio);
        let mut metre = water_tank(0.2);
        metre.surface_tension = 0.0;
        let g = Groups::new(&metre);
        assert!((g.bulk_damping_ratio / 4e-5 - 1.0).abs() < 0.05, "{}", g.bulk_damping_ratio);
        assert!(
            (g.artificial_damping_ratio / g.bulk_damping_ratio - g.artificial_viscosity_equivalent / 1e-6).abs() < 1e-9
        );
    }

    /// A metre-scale tank needs neither (the issue's example: Bond above 1e3).
    #[test]
    fn in_a_metre_tank_neither_matters() {
        let g = Groups::new(&water_tank(1.0));
        assert!(g.bond > 1e5 && !g.surface_tension_matters());
        assert!(g.frequency_change_without_surface_tension < 1e-4);
        assert!(!g.viscosity_matters(), "{}", g.viscous_damping_ratio);
    }

    /// Deep liquid: the bottom drops out and the end walls' Stokes layers, each over the depth
    /// the mode reaches, 1 / (2k), leave zeta = sqrt(nu / (2 omega)) / L.
    #[test]
    fn deep_liquid_damping_is_that_of_the_end_walls() {
        let mut s = water_tank(0.1);
        s.depth = 10.0 * s.length;
        let g = Groups::new(&s);
        let expected = (s.viscosity / (2.0 * g.sloshing_frequency)).sqrt() / s.length;
        assert!((g.viscous_damping_ratio / expected - 1.0).abs() < 1e-9);
        s.breadth = Some(0.05);
        assert!((Groups::new(&s).viscous_damping_ratio / (expected * (1.0 + s.length / 0.05)) - 1.0).abs() < 1e-9);
    }
}
