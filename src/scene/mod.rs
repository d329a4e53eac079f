//! The scene: every parameter of a run in one serde table with its defaults, read from TOML
//! and validated. `bounds` is the one table of the parameters' ranges, `validate` checks a scene
//! against it, `resolve` turns the `auto` switches and derived constants into concrete values,
//! `dimensionless` holds the groups that `auto` decides by, `motion` the prescribed tank motion.

pub mod bounds;
pub mod dimensionless;
pub mod motion;
pub mod resolution;
pub mod resolve;
pub mod validate;

pub use crate::sph::boundary::WallSlip;
pub use crate::sph::continuity::{Continuity, DensityDiffusion};
pub use crate::sph::viscosity::{ArtificialViscosity, LaminarOperator};
use nalgebra::Vector3;
pub use resolution::Resolution;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("cannot read scene {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("scene is not valid TOML for slosh: {0}")]
    Parse(String),
    #[error("{field} = {value}: {rule}")]
    Invalid { field: &'static str, value: String, rule: String },
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scene {
    /// 2 (a vertical x-z slice, per unit width) or 3.
    pub dimension: usize,
    pub tank: Tank,
    pub fill: Fill,
    pub fluid: Fluid,
    pub numerics: Numerics,
    pub physics: Physics,
    pub surface_tension: SurfaceTension,
    pub motion: Motion,
    pub output: Output,
}

/// Closed rectangular tank: x along `length`, y along `width`, z up along `height`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Tank {
    pub length: f64,
    /// Breadth in 3D; in 2D the out-of-plane width that turns per-width forces into forces.
    pub width: f64,
    pub height: f64,
    /// The pivot, tank axes [m]: the point whose acceleration the motion gives, about which the
    /// tank turns and the moment is reported.
    pub reference_point: [f64; 3],
    /// Periodic along x instead of side walls (channel flows).
    pub periodic_x: bool,
    /// Wall particles around the tank; false leaves the liquid free in space (droplets).
    pub walls: bool,
}

/// Liquid region at t = 0: a layer of `height`, or a block `[0, column_length]` against the left
/// wall (dam break) when `column_length` is set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Fill {
    pub height: f64,
    pub column_length: Option<f64>,
    /// A droplet of liquid in addition to the layer (set `height = 0` for the droplet alone).
    pub droplet: Option<Droplet>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DropletShape {
    /// A rectangle (2D) or box (3D) of half-sizes `semi_axes`.
    Box,
    /// An ellipse or ellipsoid of semi-axes `semi_axes`.
    Ellipsoid,
}

/// Liquid on the lattice points inside a shape centred at `centre` (tank frame, x y z), at
/// rest density; it must lie in the tank box, walls or not.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Droplet {
    pub shape: DropletShape,
    pub centre: [f64; 3],
    pub semi_axes: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Fluid {
    pub density: f64,
    /// Kinematic viscosity nu [m^2/s].
    pub viscosity: f64,
    /// Sound speed c0 [m/s]; when absent, c0 = mach_factor * max(expected_velocity, sqrt(|g| H_fill)).
    pub sound_speed: Option<f64>,
    pub expected_velocity: f64,
    pub mach_factor: f64,
    /// Gravity in the tank frame [m/s^2].
    pub gravity: [f64; 3],
    /// Gravity ramped in from 0 over this time [s] (0 = on from the start, with a hydrostatic
    /// initial density).
    pub gravity_ramp_time: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// A preset for the speed-accuracy trade, which sets dx from the tank length; `custom`
    /// (the default) keeps dx as given.
    pub resolution: Resolution,
    pub dx: f64,
    pub h_over_dx: f64,
    pub cfl: f64,
    pub force_factor: f64,
    pub viscous_factor: f64,
    /// The capillary step limit's factor (eq. 60).
    pub capillary_factor: f64,
    /// A fixed time step instead of the adaptive one (convergence studies).
    pub fixed_dt: Option<f64>,
    pub newmark_gamma: f64,
    pub newmark_beta: f64,
    pub delta: f64,
    pub density_diffusion: DensityDiffusion,
    /// How the continuity equation takes the velocity divergence: eq. 18 or, renormalised, eq. 91.
    pub continuity: Continuity,
    /// Monaghan artificial viscosity alpha (eq. 17).
    pub alpha: f64,
    /// What the artificial viscosity damps: the whole approach (eq. 17) or the approach less
    /// its linear part (eq. 78).
    pub artificial_viscosity: ArtificialViscosity,
    /// How the laminar term discretises nu lap u: Morris et al. (eq. 50) or Monaghan & Cleary
    /// (eq. 79).
    pub laminar_operator: LaminarOperator,
    /// Worker threads; 0 uses every core.
    pub threads: usize,
    /// The instructions the pair loops run on: the widest vector instructions the CPU offers,
    /// or the baseline x86-64 build's. Both give bit-identical results.
    pub vector_code: VectorCode,
    /// A step whose |rho/rho0 - 1| exceeds this is refused as unstable.
    pub max_density_deviation: f64,
    /// A stability limit asking for a step below this fraction of the CFL step at rest,
    /// cfl h / c0, is refused as unstable (a run would otherwise crawl on without end).
    pub min_dt_fraction: f64,
    /// Settle the liquid before t = 0 (eq. 80), so that it starts at rest in equilibrium.
    /// `auto`: for a layer across a walled tank under full gravity; never for a dam-break
    /// column or a droplet, which are not at rest in equilibrium.
    pub settle: Switch,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SurfaceTensionModel {
    None,
    /// Continuum surface force with contact angle (docs/formulation.md eqs. 25-36).
    Csf,
    /// Pairwise inter-particle force (docs/formulation.md eq. 39).
    Pairwise,
    /// CSF in divergence form (docs/formulation.md eq. 40).
    CsfDivergence,
    /// CSF where surface tension matters, none where it does not: by the Bond number
    /// rho g L^2 / sigma against `dimensionless::NEGLIGIBLE_BOND` (issue 6).
    Auto,
}

/// Surface tension and wetting (issue 5). Nothing of it runs when `model = "none"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SurfaceTension {
    pub model: SurfaceTensionModel,
    /// Surface tension sigma [N/m].
    pub sigma: f64,
    /// Static contact angle on the walls, measured through the liquid [degrees].
    pub contact_angle: f64,
    /// A liquid particle is on the free surface when the smallest eigenvalue of B_i is at or
    /// below this (Marrone et al. 2010).
    pub surface_threshold: f64,
    /// Pairwise fluid-fluid strength s_ff [N in 3D, N/m in 2D]; absent = calibrated from sigma.
    pub fluid_strength: Option<f64>,
    /// Pairwise fluid-wall strength s_fw; absent = from the contact angle by Young's law.
    pub wall_strength: Option<f64>,
}

/// Which instructions the pair loops run on (issue 15, target 4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VectorCode {
    /// The widest the CPU offers, found at run time: AVX-512, else AVX2 with FMA, else the
    /// baseline's.
    #[default]
    Auto,
    /// The baseline x86-64 build's (SSE2), whatever the CPU offers.
    Off,
}

/// A term's switch: on, off, or `auto`, on where the scene's dimensionless groups say the term
/// matters (issue 6). Written `true`, `false` or `"auto"` in a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "SwitchValue", into = "SwitchValue")]
pub enum Switch {
    Off,
    On,
    Auto,
}

impl Switch {
    /// Whether the term runs: `auto` asks `matters`, the scene's verdict on it.
    pub fn is_on(self, matters: impl FnOnce() -> bool) -> bool {
        match self {
            Switch::Off => false,
            Switch::On => true,
            Switch::Auto => matters(),
        }
    }
}

#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum SwitchValue {
    Flag(bool),
    Word(String),
}

impl TryFrom<SwitchValue> for Switch {
    type Error = String;

    fn try_from(value: SwitchValue) -> Result<Self, String> {
        match value {
            SwitchValue::Flag(on) => Ok(if on { Switch::On } else { Switch::Off }),
            SwitchValue::Word(word) if word == "auto" => Ok(Switch::Auto),
            SwitchValue::Word(word) => Err(format!("expected true, false or \"auto\", found \"{word}\"")),
        }
    }
}

impl From<Switch> for SwitchValue {
    fn from(switch: Switch) -> Self {
        match switch {
            Switch::Off => SwitchValue::Flag(false),
            Switch::On => SwitchValue::Flag(true),
            Switch::Auto => SwitchValue::Word("auto".into()),
        }
    }
}

/// One switch per term of the momentum equation (eq. 16).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Physics {
    pub pressure: bool,
    pub artificial_viscosity: bool,
    /// `auto`: on where the Stokes layers damp the first mode by at least
    /// `dimensionless::NEGLIGIBLE_DAMPING_RATIO`.
    pub laminar_viscosity: Switch,
    /// The front and back walls of a 2D slice, `tank.width` apart, as the friction of their
    /// Stokes layers (eq. 76). `auto`: on in 2D with no-slip walls and the laminar term running,
    /// where they damp the first mode by at least `dimensionless::NEGLIGIBLE_DAMPING_RATIO`.
    /// A 3D tank resolves its side walls and refuses `true`.
    pub side_walls: Switch,
    /// The no-slip walls' Stokes layers as a wall shear on the liquid beside them (eq. 77)
    /// instead of resolved by the laminar term. `auto`: where the layer is thinner than
    /// `resolve::WALL_MODEL_BELOW` particle spacings.
    pub wall_model: Switch,
    /// The liquid's images across the tank's plane walls take the wall particles' place in
    /// continuity and momentum (eq. 90), so that the walls' pressure does work only through the
    /// liquid's own compression; off (the default), the wall particles' extrapolated state
    /// (eqs. 48-49). Not a default yet: six CI checks miss their bars with it
    /// (docs/validation.md 6e).
    pub wall_images: bool,
    pub body_force: bool,
    pub wall_slip: WallSlip,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Interpolation {
    Linear,
    Hold,
}

/// Prescribed tank motion for standalone runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Motion {
    None,
    /// Surge x(t) = amplitude sin(2 pi f t) along `direction`, acceleration ramped in over `ramp_time`.
    Harmonic {
        amplitude: f64,
        frequency: f64,
        #[serde(default = "default_direction")]
        direction: [f64; 3],
        #[serde(default)]
        ramp_time: f64,
    },
    /// Rotation theta(t) = amplitude sin(2 pi f t) about the tank's `axis` through the pivot
    /// `tank.reference_point`, ramped in over `ramp_time` (docs/formulation.md eq. 84).
    HarmonicRotation {
        /// [degrees]
        amplitude: f64,
        frequency: f64,
        #[serde(default)]
        axis: Axis,
        #[serde(default)]
        ramp_time: f64,
    },
    /// Rows of [t, a_x, a_y, a_z], or of those and the angles, the angular velocity and the
    /// angular acceleration, each x, y, z (13 columns; eq. 82).
    Table {
        rows: Vec<Vec<f64>>,
        interpolation: Interpolation,
    },
    /// Tank at rest, free surface tilted as the first mode: eta(x) = amplitude cos(pi x / L).
    FreeDecay {
        amplitude: f64,
    },
}

/// A tank axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    X,
    #[default]
    Y,
    Z,
}

impl Axis {
    /// 0, 1, 2 for x, y, z.
    pub fn index(self) -> usize {
        self as usize
    }
}

fn default_direction() -> [f64; 3] {
    [1.0, 0.0, 0.0]
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Output {
    pub end_time: f64,
    pub interval: f64,
    /// Wave probes at (x, y) in the tank frame; absent = 5 % of the length in from each side wall.
    pub probes: Option<Vec<[f64; 2]>>,
    /// Particle snapshots every this many seconds; 0 = off.
    pub vtk_interval: f64,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            dimension: 2,
            tank: Tank::default(),
            fill: Fill::default(),
            fluid: Fluid::default(),
            numerics: Numerics::default(),
            physics: Physics::default(),
            surface_tension: SurfaceTension::default(),
            motion: Motion::None,
            output: Output::default(),
        }
    }
}

/// Default tank: the millimetre water tank, 11.3 mm long at h = L/2, whose first mode with
/// capillarity (free contact line) is 10 Hz (shared/reference/analytic.md; gravity alone puts
/// 10 Hz at 7.2 mm).
impl Default for Tank {
    fn default() -> Self {
        Self {
            length: 11.3e-3,
            width: 5.0e-3,
            height: 11.3e-3,
            reference_point: [0.0; 3],
            periodic_x: false,
            walls: true,
        }
    }
}

impl Default for Fill {
    fn default() -> Self {
        Self { height: 5.65e-3, column_length: None, droplet: None }
    }
}

impl Default for Fluid {
    fn default() -> Self {
        Self {
            density: 998.0,
            viscosity: 1.0e-6,
            sound_speed: None,
            expected_velocity: 0.0,
            mach_factor: 10.0,
            gravity: [0.0, 0.0, -9.81],
            gravity_ramp_time: 0.0,
        }
    }
}

impl Default for Numerics {
    fn default() -> Self {
        Self {
            resolution: Resolution::Custom,
            // L / 40 of the default tank, between the ladder's L/25 and L/50 (docs/accuracy.md)
            dx: 2.825e-4,
            h_over_dx: 2.0,
            // about half the acoustic limit measured with velocity Verlet, 1.4-1.5 on the default
            // tank (docs/stability.md, the time step)
            cfl: 0.75,
            force_factor: 0.25,
            viscous_factor: 0.125,
            // Brackbill et al.'s dt < sqrt(rho dx^3 / (2 pi sigma)) at h = 2 dx is 0.354; the
            // droplet's mode 2 runs bounded to 1 (docs/stability.md, the time step)
            capillary_factor: 0.35,
            fixed_dt: None,
            newmark_gamma: 0.5,
            newmark_beta: 0.0,
            delta: 0.1,
            density_diffusion: DensityDiffusion::Renormalised,
            continuity: Continuity::Standard,
            alpha: 0.01,
            // eq. 78: a smooth flow's strain goes undamped (docs/validation.md 6d)
            artificial_viscosity: ArtificialViscosity::Reconstructed,
            // eq. 50: eq. 79 dissipates 2 mu e:e at a free surface but does not converge on a
            // resolved wall shear (Poiseuille, docs/validation.md 5)
            laminar_operator: LaminarOperator::Morris,
            threads: 0,
            vector_code: VectorCode::Auto,
            max_density_deviation: 0.2,
            min_dt_fraction: 1e-3,
            settle: Switch::Auto,
        }
    }
}

impl Default for Physics {
    fn default() -> Self {
        Self {
            pressure: true,
            artificial_viscosity: true,
            laminar_viscosity: Switch::On,
            side_walls: Switch::Auto,
            wall_model: Switch::Auto,
            wall_images: false,
            body_force: true,
            wall_slip: WallSlip::NoSlip,
        }
    }
}

/// Water on a wall it meets at 90 degrees; `auto` runs CSF in a millimetre tank, nothing at a metre.
impl Default for SurfaceTension {
    fn default() -> Self {
        Self {
            model: SurfaceTensionModel::Auto,
            sigma: 0.0728,
            contact_angle: 90.0,
            surface_threshold: 0.75,
            fluid_strength: None,
            wall_strength: None,
        }
    }
}

impl Default for Output {
    fn default() -> Self {
        Self { end_time: 1.0, interval: 1.0e-3, probes: None, vtk_interval: 0.0 }
    }
}

impl Scene {
    pub fn from_toml_str(text: &str) -> Result<Self, SceneError> {
        let mut scene: Scene = toml::from_str(text).map_err(|e| SceneError::Parse(e.to_string()))?;
        scene.apply_resolution();
        scene.validate()?;
        Ok(scene)
    }

    pub fn from_file(path: &Path) -> Result<Self, SceneError> {
        let text = std::fs::read_to_string(path)
            .map_err(|source| SceneError::Io { path: path.display().to_string(), source })?;
        Self::from_toml_str(&text)
    }

    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a scene always serialises")
    }

    /// Gravity at full strength, tank frame [m/s^2].
    pub fn gravity(&self) -> Vector3<f64> {
        Vector3::from(self.fluid.gravity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rejected(toml: &str) -> String {
        Scene::from_toml_str(toml).unwrap_err().to_string()
    }

    #[test]
    fn default_scene_is_valid_and_round_trips() {
        let scene = Scene::default();
        scene.validate().unwrap();
        assert_eq!(Scene::from_toml_str(&scene.to_toml_string()).unwrap(), scene);
    }

    #[test]
    fn invalid_fields_are_named_with_their_range() {
        assert!(rejected("[fill]\nheight = 1.0").contains("fill.height = 1: must lie in [0, 0.0113]"));
        assert!(rejected("[numerics]\ndx = 0.002").contains("numerics.dx"));
        assert!(rejected("[numerics]\ndx = 1e-7").contains("memory"));
        assert!(rejected("dimension = 4").contains("dimension"));
        assert!(rejected("[tank]\nlenght = 1.0").contains("lenght"));
        assert!(rejected("[motion]\nkind = \"free-decay\"\namplitude = 0.01").contains("motion.amplitude"));
        assert!(rejected("[fill]\ncolumn_length = 0.005\n[numerics]\nsettle = true").contains("numerics.settle"));
    }
}
