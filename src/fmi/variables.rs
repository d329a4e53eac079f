//! The one table of the FMU's variables: the model description, the documentation and the
//! get/set functions are all generated from it.

use crate::run::diagnostics::Diagnostics;
use crate::scene::bounds;
use crate::scene::{
    ArtificialViscosity, Continuity, LaminarOperator, Motion, Resolution, Scene, SurfaceTensionModel, Switch,
};

/// Everything a variable can be bound to: the scene (parameters), the VTK folder, the inputs
/// and the outputs of the last communication point.
#[derive(Clone, Debug, Default)]
pub struct Values {
    pub scene: Scene,
    /// Folder for particle snapshots; empty = none.
    pub vtk_folder: String,
    /// The inputs in the order of their value references (100-111): the tank's acceleration,
    /// attitude angles, angular velocity and angular acceleration, each x, y, z (tank axes).
    pub inputs: Inputs,
    /// None until the simulation is built at ExitInitializationMode.
    pub outputs: Option<Diagnostics>,
}

impl Values {
    /// Sets the parameter `name` from a number as a master sets it (an Integer rounded, a
    /// Boolean true when nonzero), unchecked: for studies that need the scene an FMU runs
    /// with the parameters they give it.
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), String> {
        let variable = VARIABLES
            .iter()
            .find(|v| v.name == name && v.causality == Causality::Parameter)
            .ok_or_else(|| format!("no parameter {name}"))?;
        match variable.access {
            Access::Real { set: Some(set), .. } => set(self, value),
            Access::Integer { set: Some(set), .. } => set(self, value.round() as i32),
            Access::Boolean { set: Some(set), .. } => set(self, value != 0.0),
            _ => return Err(format!("{name} is not set from a number")),
        }
        Ok(())
    }

    /// An output of the last communication point; 0 before the first one.
    fn output(&self, read: impl Fn(&Diagnostics) -> f64) -> f64 {
        self.outputs.as_ref().map_or(0.0, read)
    }
}

/// How many Real inputs the FMU has.
pub const INPUTS: usize = 12;

/// The inputs' values, in the order of the table's input rows.
pub type Inputs = [f64; INPUTS];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

/// How a variable is read and written; `set` is None for outputs.
#[derive(Clone, Copy)]
pub enum Access {
    Real { get: fn(&Values) -> f64, set: Option<fn(&mut Values, f64)> },
    Integer { get: fn(&Values) -> i32, set: Option<fn(&mut Values, i32)> },
    Boolean { get: fn(&Values) -> bool, set: Option<fn(&mut Values, bool)> },
    String { get: fn(&Values) -> &str, set: Option<fn(&mut Values, &str)> },
}

pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    /// The range of an enumeration's codes; a scene field's range is in `scene::bounds`.
    pub codes: Option<(f64, f64)>,
    pub description: &'static str,
    /// The `Scene::validate` field name when it differs from `name`.
    pub scene_field: Option<&'static str>,
    pub access: Access,
}

impl Variable {
    /// The FMI `initial` attribute: parameters are exact, outputs calculated, inputs have none.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            Causality::Input => None,
        }
    }

    /// The start value as XML text, read from the default values; outputs have none.
    pub fn start(&self) -> Option<String> {
        if self.causality == Causality::Output {
            return None;
        }
        let defaults = Values::default();
        Some(match self.access {
            Access::Real { get, .. } => get(&defaults).to_string(),
            Access::Integer { get, .. } => get(&defaults).to_string(),
            Access::Boolean { get, .. } => get(&defaults).to_string(),
            Access::String { get, .. } => get(&defaults).to_string(),
        })
    }

    /// (min, max): the scene's bound of the field it sets (scene::bounds, whose upper limits
    /// that depend on the tank are left to initialisation), or an enumeration's codes.
    pub fn range(&self) -> (Option<f64>, Option<f64>) {
        match (bounds::of(self.scene_field.unwrap_or(self.name)), self.codes) {
            (Some(bound), _) if self.causality == Causality::Parameter => (Some(bound.lower), bound.fixed_upper()),
            (_, Some((min, max))) => (Some(min), Some(max)),
            _ => (None, None),
        }
    }

    pub fn type_name(&self) -> &'static str {
        match self.access {
            Access::Real { .. } => "Real",
            Access::Integer { .. } => "Integer",
            Access::Boolean { .. } => "Boolean",
            Access::String { .. } => "String",
        }
    }
}

/// A fixed parameter.
const fn parameter(
    name: &'static str,
    value_reference: u32,
    unit: Option<&'static str>,
    description: &'static str,
    access: Access,
) -> Variable {
    Variable {
        name,
        value_reference,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit,
        codes: None,
        description,
        scene_field: None,
        access,
    }
}

/// A fixed Integer parameter that encodes one of `count` choices as 0 to count - 1.
const fn enumeration(
    name: &'static str,
    value_reference: u32,
    count: u8,
    description: &'static str,
    access: Access,
) -> Variable {
    Variable { codes: Some((0.0, (count - 1) as f64)), ..parameter(name, value_reference, None, description, access) }
}

const fn input(
    name: &'static str,
    value_reference: u32,
    unit: &'static str,
    description: &'static str,
    access: Access,
) -> Variable {
    Variable {
        name,
        value_reference,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit: Some(unit),
        codes: None,
        description,
        scene_field: None,
        access,
    }
}

const fn output(
    name: &'static str,
    value_reference: u32,
    unit: Option<&'static str>,
    description: &'static str,
    access: Access,
) -> Variable {
    let variability =
        if matches!(access, Access::Real { .. }) { Variability::Continuous } else { Variability::Discrete };
    Variable {
        name,
        value_reference,
        causality: Causality::Output,
        variability,
        unit,
        codes: None,
        description,
        scene_field: None,
        access,
    }
}

/// Read-write access to a place in `Values` of type f64, i32-convertible or bool.
macro_rules! real {
    ($($place:tt)+) => { Access::Real { get: |v| v.$($place)+, set: Some(|v, x| v.$($place)+ = x) } };
}
macro_rules! boolean {
    ($($place:tt)+) => { Access::Boolean { get: |v| v.$($place)+, set: Some(|v, x| v.$($place)+ = x) } };
}
/// A `Switch` as an enumeration: 0 off, 1 on, 2 auto. The table's min/max has been checked
/// before a setter runs, so x is 0 to 2.
macro_rules! switch {
    ($($place:tt)+) => {
        Access::Integer {
            get: |v| match v.$($place)+ {
                Switch::Off => 0,
                Switch::On => 1,
                Switch::Auto => 2,
            },
            set: Some(|v, x| v.$($place)+ = [Switch::Off, Switch::On, Switch::Auto][x as usize]),
        }
    };
}
/// A field-less enum as an enumeration of its variants' codes, in declaration order. The table's
/// min/max has been checked before a setter runs, so x indexes the list.
macro_rules! choice {
    ($variants:expr, $($place:tt)+) => {
        Access::Integer { get: |v| v.$($place)+ as i32, set: Some(|v, x| v.$($place)+ = $variants[x as usize]) }
    };
}
/// A read-only Real output of the diagnostics.
macro_rules! real_output {
    ($($field:tt)+) => { Access::Real { get: |v| v.output(|d| d.$($field)+), set: None } };
}

const M: Option<&str> = Some("m");
const NO_UNIT: Option<&str> = None;

pub static VARIABLES: &[Variable] = &[
    parameter(
        "dimension",
        1,
        NO_UNIT,
        "2: a vertical x-z slice (forces per unit width times tank.width); 3: the full tank",
        Access::Integer {
            get: |v| v.scene.dimension as i32,
            // The table's min/max has been checked before a setter runs, so x is 2 or 3.
            set: Some(|v, x| v.scene.dimension = x as usize),
        },
    ),
    parameter("tank.length", 2, M, "inner length of the tank along x", real!(scene.tank.length)),
    parameter(
        "tank.width",
        3,
        M,
        "inner breadth along y (in 2D the width the per-width forces are scaled by)",
        real!(scene.tank.width),
    ),
    parameter("tank.height", 4, M, "inner height along z", real!(scene.tank.height)),
    Variable {
        scene_field: Some("tank.reference_point"),
        ..parameter(
            "tank.reference_point.x",
            35,
            M,
            "the pivot, x (tank axes, from the inner corner x = 0): the point whose acceleration tank.acceleration gives, about which the tank turns and moment is taken",
            real!(scene.tank.reference_point[0]),
        )
    },
    Variable {
        scene_field: Some("tank.reference_point"),
        ..parameter("tank.reference_point.y", 36, M, "the pivot, y (tank axes)", real!(scene.tank.reference_point[1]))
    },
    Variable {
        scene_field: Some("tank.reference_point"),
        ..parameter(
            "tank.reference_point.z",
            37,
            M,
            "the pivot, z (tank axes, up from the floor z = 0)",
            real!(scene.tank.reference_point[2]),
        )
    },
    parameter("fill.height", 5, M, "still liquid depth", real!(scene.fill.height)),
    parameter("fluid.density", 6, Some("kg/m3"), "liquid density rho0", real!(scene.fluid.density)),
    parameter("fluid.viscosity", 7, Some("m2/s"), "kinematic viscosity nu", real!(scene.fluid.viscosity)),
    parameter(
        "fluid.sound_speed",
        8,
        Some("m/s"),
        "artificial sound speed c0; 0 = the Mach rule c0 = fluid.mach_factor sqrt(g fill.height)",
        Access::Real {
            get: |v| v.scene.fluid.sound_speed.unwrap_or(0.0),
            set: Some(|v, x| v.scene.fluid.sound_speed = (x != 0.0).then_some(x)),
        },
    ),
    parameter(
        "fluid.mach_factor",
        9,
        NO_UNIT,
        "c0 over the largest expected liquid speed (Mach rule)",
        real!(scene.fluid.mach_factor),
    ),
    enumeration(
        "numerics.resolution",
        33,
        4,
        "a preset for the speed-accuracy trade, measured on the 2D millimetre tank (docs/accuracy.md): 0 draft, 25 particles along the tank (first-mode frequency -2.7 %, surge force +0.9 %, 2-4 s of wall time per simulated second on two cores); 1 standard, 50 (-0.7 %, +0.2 %, 12-24 s); 2 fine, 100 (-0.1 %, +0.1 %, 106-157 s); 3 custom, numerics.dx as set (the default tank's L/40: -1.3 %, +0.3 %)",
        choice!(
            [Resolution::Draft, Resolution::Standard, Resolution::Fine, Resolution::Custom],
            scene.numerics.resolution
        ),
    ),
    parameter(
        "numerics.dx",
        10,
        M,
        "initial particle spacing (numerics.resolution = custom; a preset sets it to tank.length / its particles along the tank)",
        real!(scene.numerics.dx),
    ),
    parameter(
        "numerics.h_over_dx",
        11,
        NO_UNIT,
        "smoothing length over particle spacing",
        real!(scene.numerics.h_over_dx),
    ),
    parameter(
        "numerics.delta",
        12,
        NO_UNIT,
        "delta-SPH density diffusion coefficient (0 = off)",
        real!(scene.numerics.delta),
    ),
    parameter("numerics.alpha", 13, NO_UNIT, "Monaghan artificial viscosity coefficient", real!(scene.numerics.alpha)),
    enumeration(
        "numerics.artificial_viscosity",
        30,
        2,
        "what the artificial viscosity damps: 0 the pairs' whole approach (formulation eq. 17), 1 the approach less its linear part, and at walls the normal approach only (eq. 78)",
        choice!(
            [ArtificialViscosity::Monaghan, ArtificialViscosity::Reconstructed],
            scene.numerics.artificial_viscosity
        ),
    ),
    enumeration(
        "numerics.laminar_operator",
        31,
        3,
        "how the laminar term discretises nu lap u: 0 Morris et al. (formulation eq. 50; half the dissipation of an irrotational flow), 1 Monaghan & Cleary (eq. 79), 2 the viscous stress's divergence (eq. 92; eq. 50 by no-slip walls)",
        choice!(
            [LaminarOperator::Morris, LaminarOperator::MonaghanCleary, LaminarOperator::Stress],
            scene.numerics.laminar_operator
        ),
    ),
    enumeration(
        "numerics.continuity",
        41,
        2,
        "how the continuity equation takes the velocity divergence: 0 as formulation eq. 18, 1 renormalised (eq. 91), exact for a linear flow on any particle arrangement, so that a smooth sloshing mode makes no sound of its own (with physics.wall_images; docs/validation.md 6f)",
        choice!([Continuity::Standard, Continuity::Renormalised], scene.numerics.continuity),
    ),
    parameter(
        "numerics.threads",
        14,
        NO_UNIT,
        "worker threads of this instance; 0 = every core",
        Access::Integer {
            get: |v| v.scene.numerics.threads as i32,
            // min = 0 has been checked before a setter runs.
            set: Some(|v, x| v.scene.numerics.threads = x as usize),
        },
    ),
    parameter(
        "numerics.fixed_dt",
        34,
        Some("s"),
        "a fixed internal time step instead of the adaptive one (0 = adaptive), for convergence studies in the communication step: a step that divides every communication step makes the internal steps of runs at different steps the same; it is not held to the stability limits, and a step that goes unstable is refused",
        Access::Real {
            get: |v| v.scene.numerics.fixed_dt.unwrap_or(0.0),
            set: Some(|v, x| v.scene.numerics.fixed_dt = (x != 0.0).then_some(x)),
        },
    ),
    parameter(
        "numerics.cfl",
        38,
        NO_UNIT,
        "acoustic CFL factor of the time step, cfl h / (c0 + |u|max) (formulation eq. 60; 0.75 is about half the default tank's measured limit of 1.4-1.5, docs/stability.md; a smaller factor takes more steps and moves the sloshing force by parts in 10^4)",
        real!(scene.numerics.cfl),
    ),
    parameter(
        "numerics.capillary_factor",
        39,
        NO_UNIT,
        "factor of the capillary step limit, capillary_factor sqrt(rho h^3 / (2 pi sigma)) (formulation eq. 60; 0.35 is Brackbill et al.'s limit at h = 2 dx), with surface tension on",
        real!(scene.numerics.capillary_factor),
    ),
    parameter("physics.pressure", 15, NO_UNIT, "pressure gradient term", boolean!(scene.physics.pressure)),
    parameter(
        "physics.artificial_viscosity",
        16,
        NO_UNIT,
        "artificial viscosity term",
        boolean!(scene.physics.artificial_viscosity),
    ),
    enumeration(
        "physics.laminar_viscosity",
        17,
        3,
        "laminar viscosity term: 0 off, 1 on, 2 auto (on where the Stokes layers damp the first mode by 0.1 % or more)",
        switch!(scene.physics.laminar_viscosity),
    ),
    parameter(
        "physics.body_force",
        18,
        NO_UNIT,
        "gravity and the tank's inertial force",
        boolean!(scene.physics.body_force),
    ),
    parameter(
        "output.vtk_folder",
        19,
        NO_UNIT,
        "folder for ParaView particle snapshots particles_NNNNNN.vtp, NNNNNN = t / output.vtk_interval, and their time collection particles.pvd; empty = none",
        Access::String { get: |v| &v.vtk_folder, set: Some(|v, x| v.vtk_folder = x.to_owned()) },
    ),
    parameter(
        "output.vtk_interval",
        20,
        Some("s"),
        "time between particle snapshots; 0 = none",
        real!(scene.output.vtk_interval),
    ),
    Variable {
        scene_field: Some("motion.amplitude"),
        ..parameter(
            "motion.free_decay_amplitude",
            21,
            M,
            "initial free-surface tilt eta = A cos(pi x / tank.length) of a free-decay test; 0 = liquid at rest",
            Access::Real {
                get: |v| match v.scene.motion {
                    Motion::FreeDecay { amplitude } => amplitude,
                    _ => 0.0,
                },
                set: Some(|v, x| {
                    v.scene.motion = if x == 0.0 { Motion::None } else { Motion::FreeDecay { amplitude: x } }
                }),
            },
        )
    },
    enumeration(
        "surface_tension.model",
        22,
        5,
        "surface-tension model: 0 none, 1 CSF with contact angle (formulation eqs. 25-36), 2 pairwise force (eq. 39), 3 CSF in divergence form (eq. 40), 4 auto (CSF below Bond 1e3, none above)",
        Access::Integer {
            get: |v| match v.scene.surface_tension.model {
                SurfaceTensionModel::None => 0,
                SurfaceTensionModel::Csf => 1,
                SurfaceTensionModel::Pairwise => 2,
                SurfaceTensionModel::CsfDivergence => 3,
                SurfaceTensionModel::Auto => 4,
            },
            // The table's min/max has been checked before a setter runs, so x is 0 to 4.
            set: Some(|v, x| {
                v.scene.surface_tension.model = [
                    SurfaceTensionModel::None,
                    SurfaceTensionModel::Csf,
                    SurfaceTensionModel::Pairwise,
                    SurfaceTensionModel::CsfDivergence,
                    SurfaceTensionModel::Auto,
                ][x as usize]
            }),
        },
    ),
    parameter("surface_tension.sigma", 23, Some("N/m"), "surface tension sigma", real!(scene.surface_tension.sigma)),
    parameter(
        "surface_tension.contact_angle",
        24,
        NO_UNIT,
        "static contact angle on the walls, through the liquid, in degrees",
        real!(scene.surface_tension.contact_angle),
    ),
    parameter(
        "surface_tension.surface_threshold",
        25,
        NO_UNIT,
        "a particle is on the free surface when the smallest eigenvalue of B_i is at or below this",
        real!(scene.surface_tension.surface_threshold),
    ),
    parameter(
        "surface_tension.fluid_strength",
        26,
        NO_UNIT,
        "pairwise fluid-fluid strength s_ff (N in 3D, N/m in 2D); 0 = calibrated from sigma on the lattice",
        Access::Real {
            get: |v| v.scene.surface_tension.fluid_strength.unwrap_or(0.0),
            set: Some(|v, x| v.scene.surface_tension.fluid_strength = (x != 0.0).then_some(x)),
        },
    ),
    parameter(
        "surface_tension.wall_strength",
        27,
        NO_UNIT,
        "pairwise fluid-wall strength s_fw; 0 = s_ff (1 + cos theta) / 2 (Young)",
        Access::Real {
            get: |v| v.scene.surface_tension.wall_strength.unwrap_or(0.0),
            set: Some(|v, x| v.scene.surface_tension.wall_strength = (x != 0.0).then_some(x)),
        },
    ),
    enumeration(
        "physics.side_walls",
        28,
        3,
        "friction of the front and back walls, tank.width apart, on a 2D slice (formulation eq. 76): 0 off, 1 on (2D only), 2 auto (on in 2D with no-slip walls and the laminar term where they damp the first mode by 0.1 % or more)",
        switch!(scene.physics.side_walls),
    ),
    enumeration(
        "physics.wall_model",
        29,
        3,
        "the no-slip walls' Stokes layers as a wall shear on the liquid beside them (formulation eq. 77) instead of resolved by the laminar term: 0 off, 1 on, 2 auto (on where the layer is thinner than one particle spacing)",
        switch!(scene.physics.wall_model),
    ),
    parameter(
        "physics.wall_images",
        40,
        NO_UNIT,
        "the liquid's images across the tank's walls stand for the wall particles in continuity and momentum (formulation eq. 90), so that the walls' pressure does work only through the liquid's compression; false: the wall particles' extrapolated state (eqs. 48-49). For smooth sloshing (docs/validation.md 6e)",
        boolean!(scene.physics.wall_images),
    ),
    enumeration(
        "numerics.settle",
        32,
        3,
        "settle the liquid at initialisation so that it starts at rest in hydrostatic equilibrium (formulation eq. 80; one first-mode period under a drag, let go over half a period more, then the clock starts at 0): 0 off, 1 on, 2 auto (on for a layer in a walled tank under gravity on from the start)",
        switch!(scene.numerics.settle),
    ),
    input(
        "tank.acceleration.x",
        100,
        "m/s2",
        "acceleration of the tank's reference point (the pivot, tank.reference_point) relative to an inertial frame, along x (tank axes)",
        real!(inputs[0]),
    ),
    input(
        "tank.acceleration.y",
        101,
        "m/s2",
        "acceleration of the reference point along y (tank axes; no effect in 2D)",
        real!(inputs[1]),
    ),
    input(
        "tank.acceleration.z",
        102,
        "m/s2",
        "acceleration of the reference point along z, up (tank axes)",
        real!(inputs[2]),
    ),
    input(
        "tank.angle.x",
        103,
        "rad",
        "roll: the tank's attitude angle about its x axis; tank to world R = Rz(angle.z) Ry(angle.y) Rx(angle.x), which turns gravity into tank axes (must be 0 in 2D)",
        real!(inputs[3]),
    ),
    input(
        "tank.angle.y",
        104,
        "rad",
        "pitch: the attitude angle about y; positive lowers the +x end (gravity in tank axes g (sin, 0, -cos))",
        real!(inputs[4]),
    ),
    input("tank.angle.z", 105, "rad", "yaw: the attitude angle about z (must be 0 in 2D)", real!(inputs[5])),
    input(
        "tank.angular_velocity.x",
        106,
        "rad/s",
        "angular velocity of the tank about x (tank axes, about the pivot; must be 0 in 2D)",
        real!(inputs[6]),
    ),
    input("tank.angular_velocity.y", 107, "rad/s", "angular velocity about y (tank axes)", real!(inputs[7])),
    input(
        "tank.angular_velocity.z",
        108,
        "rad/s",
        "angular velocity about z (tank axes; must be 0 in 2D)",
        real!(inputs[8]),
    ),
    input(
        "tank.angular_acceleration.x",
        109,
        "rad/s2",
        "angular acceleration of the tank about x (tank axes; must be 0 in 2D)",
        real!(inputs[9]),
    ),
    input("tank.angular_acceleration.y", 110, "rad/s2", "angular acceleration about y (tank axes)", real!(inputs[10])),
    input(
        "tank.angular_acceleration.z",
        111,
        "rad/s2",
        "angular acceleration about z (tank axes; must be 0 in 2D)",
        real!(inputs[11]),
    ),
    output(
        "force.x",
        200,
        Some("N"),
        "total force of the liquid on the tank along x, mean over the last communication step (its impulse / the step)",
        real_output!(mean.force.x),
    ),
    output(
        "force.y",
        201,
        Some("N"),
        "total force of the liquid on the tank along y, mean over the last communication step",
        real_output!(mean.force.y),
    ),
    output(
        "force.z",
        202,
        Some("N"),
        "total force of the liquid on the tank along z, mean over the last communication step",
        real_output!(mean.force.z),
    ),
    output(
        "sloshing_force.x",
        203,
        Some("N"),
        "force.x minus that of the liquid frozen rigid at its centre of mass at t = 0, m (g - a_c) (formulation eq. 82), mean over the last communication step",
        real_output!(mean.sloshing_force.x),
    ),
    output(
        "sloshing_force.y",
        204,
        Some("N"),
        "force.y minus that of the liquid frozen rigid",
        real_output!(mean.sloshing_force.y),
    ),
    output(
        "sloshing_force.z",
        205,
        Some("N"),
        "force.z minus that of the liquid frozen rigid",
        real_output!(mean.sloshing_force.z),
    ),
    output(
        "moment.x",
        206,
        Some("N.m"),
        "moment of the liquid's force about the pivot tank.reference_point, x (tank axes), mean over the last communication step",
        real_output!(mean.moment.x),
    ),
    output(
        "moment.y",
        207,
        Some("N.m"),
        "moment of the liquid's force about the pivot, y",
        real_output!(mean.moment.y),
    ),
    output(
        "moment.z",
        208,
        Some("N.m"),
        "moment of the liquid's force about the pivot, z",
        real_output!(mean.moment.z),
    ),
    output(
        "kinetic_energy",
        209,
        Some("J"),
        "kinetic energy of the liquid relative to the tank",
        real_output!(kinetic_energy),
    ),
    output(
        "probe_left.elevation",
        210,
        M,
        "free-surface elevation above the still level 5 % of the length in from the left wall (x = 0)",
        real_output!(probes[0]),
    ),
    output(
        "probe_right.elevation",
        211,
        M,
        "free-surface elevation above the still level 5 % of the length in from the right wall",
        real_output!(probes[1]),
    ),
    output("solver.dt", 212, Some("s"), "size of the last internal time step", real_output!(dt)),
    output(
        "solver.steps",
        213,
        NO_UNIT,
        "internal time steps since the start",
        Access::Integer {
            get: |v| v.outputs.as_ref().map_or(0, |d| i32::try_from(d.steps).unwrap_or(i32::MAX)),
            set: None,
        },
    ),
    output(
        "energy.internal",
        214,
        Some("J"),
        "internal (compression) energy of the weakly compressible liquid, sum m e(rho)",
        real_output!(internal_energy),
    ),
    output(
        "work.pressure",
        215,
        Some("J"),
        "work of the pressure forces on the liquid since the start (liquid and wall neighbours)",
        real_output!(work.pressure),
    ),
    output(
        "work.compression",
        216,
        Some("J"),
        "internal energy the continuity equation put into the liquid since the start; with work.pressure it cancels in the liquid, their sum is what the walls and the discretisation exchange",
        real_output!(work.compression),
    ),
    output(
        "work.artificial_viscosity",
        217,
        Some("J"),
        "work of the artificial viscosity since the start (<= 0: its dissipation)",
        real_output!(work.artificial_viscosity),
    ),
    output(
        "work.laminar_viscosity",
        218,
        Some("J"),
        "work of the laminar viscosity since the start (<= 0: its dissipation)",
        real_output!(work.laminar_viscosity),
    ),
    output(
        "work.surface_tension",
        219,
        Some("J"),
        "work of the surface-tension force since the start",
        real_output!(work.surface_tension),
    ),
    output(
        "work.tank_motion",
        220,
        Some("J"),
        "work of the tank's motion on the liquid since the start: its inertial forces (eq. 82) and gravity turning in tank axes",
        real_output!(work.tank_motion),
    ),
    output(
        "work.density_diffusion",
        221,
        Some("J"),
        "internal energy the delta-SPH density diffusion put into the liquid since the start",
        real_output!(work.density_diffusion),
    ),
    output(
        "work.side_walls",
        223,
        Some("J"),
        "work of the 2D slice's front and back walls (physics.side_walls) on the liquid since the start (<= 0 over a period: their dissipation)",
        real_output!(work.side_walls),
    ),
    output(
        "work.wall_model",
        224,
        Some("J"),
        "work of the modelled Stokes layers of the tank's walls (physics.wall_model) on the liquid since the start (<= 0 over a period: their dissipation)",
        real_output!(work.wall_model),
    ),
    output(
        "energy.budget_residual",
        222,
        Some("J"),
        "change of kinetic + potential + internal energy since the start minus the sum of the works: the time integration's share",
        real_output!(budget_residual),
    ),
    output("force_instant.x", 225, Some("N"), "force.x at the communication point", real_output!(instant.force.x)),
    output("force_instant.y", 226, Some("N"), "force.y at the communication point", real_output!(instant.force.y)),
    output("force_instant.z", 227, Some("N"), "force.z at the communication point", real_output!(instant.force.z)),
    output(
        "sloshing_force_instant.x",
        228,
        Some("N"),
        "sloshing_force.x at the communication point",
        real_output!(instant.sloshing_force.x),
    ),
    output(
        "sloshing_force_instant.y",
        229,
        Some("N"),
        "sloshing_force.y at the communication point",
        real_output!(instant.sloshing_force.y),
    ),
    output(
        "sloshing_force_instant.z",
        230,
        Some("N"),
        "sloshing_force.z at the communication point",
        real_output!(instant.sloshing_force.z),
    ),
    output("moment_instant.x", 231, Some("N.m"), "moment.x at the communication point", real_output!(instant.moment.x)),
    output("moment_instant.y", 232, Some("N.m"), "moment.y at the communication point", real_output!(instant.moment.y)),
    output("moment_instant.z", 233, Some("N.m"), "moment.z at the communication point", real_output!(instant.moment.z)),
    output(
        "sloshing_moment.x",
        234,
        Some("N.m"),
        "moment.x minus that of the liquid frozen rigid as it stood at t = 0, m r_c x (g - a) - I dw/dt - w x (I w) about the pivot (formulation eq. 82), mean over the last communication step",
        real_output!(mean.sloshing_moment.x),
    ),
    output(
        "sloshing_moment.y",
        235,
        Some("N.m"),
        "moment.y minus that of the liquid frozen rigid",
        real_output!(mean.sloshing_moment.y),
    ),
    output(
        "sloshing_moment.z",
        236,
        Some("N.m"),
        "moment.z minus that of the liquid frozen rigid",
        real_output!(mean.sloshing_moment.z),
    ),
    output(
        "sloshing_moment_instant.x",
        237,
        Some("N.m"),
        "sloshing_moment.x at the communication point",
        real_output!(instant.sloshing_moment.x),
    ),
    output(
        "sloshing_moment_instant.y",
        238,
        Some("N.m"),
        "sloshing_moment.y at the communication point",
        real_output!(instant.sloshing_moment.y),
    ),
    output(
        "sloshing_moment_instant.z",
        239,
        Some("N.m"),
        "sloshing_moment.z at the communication point",
        real_output!(instant.sloshing_moment.z),
    ),
];

pub fn by_value_reference(value_reference: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.value_reference == value_reference)
}

/// The FMI variable that sets a field named by `Scene::validate`.
pub fn name_of_scene_field(field: &str) -> Option<&'static str> {
    VARIABLES.iter().find(|v| v.scene_field.unwrap_or(v.name) == field).map(|v| v.name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_value_references_are_unique() {
        assert_eq!(VARIABLES.iter().map(|v| v.name).collect::<HashSet<_>>().len(), VARIABLES.len());
        assert_eq!(VARIABLES.iter().map(|v| v.value_reference).collect::<HashSet<_>>().len(), VARIABLES.len());
    }

    #[test]
    fn setters_write_what_getters_read() {
        let mut values = Values::default();
        for v in VARIABLES {
            match v.access {
                Access::Real { get, set: Some(set) } => {
                    set(&mut values, 0.5);
                    assert_eq!(get(&values), 0.5, "{}", v.name);
                }
                Access::Integer { get, set: Some(set) } => {
                    // the largest value the variable allows, or 3 where it has no maximum
                    let x = v.range().1.map_or(3, |max| max as i32);
                    set(&mut values, x);
                    assert_eq!(get(&values), x, "{}", v.name);
                }
                Access::Boolean { get, set: Some(set) } => {
                    set(&mut values, false);
                    assert!(!get(&values), "{}", v.name);
                }
                Access::String { get, set: Some(set) } => {
                    set(&mut values, "out");
                    assert_eq!(get(&values), "out", "{}", v.name);
                }
                _ => assert_eq!(v.causality, Causality::Output, "{} has no setter", v.name),
            }
        }
    }

    /// The presets' description quotes the ladder the scene's report quotes.
    #[test]
    fn the_resolution_presets_are_described_with_the_ladders_numbers() {
        let description = VARIABLES.iter().find(|v| v.name == "numerics.resolution").unwrap().description;
        for rung in crate::scene::resolution::LADDER {
            let (fast, slow) = rung.wall_time_per_second;
            for quoted in [
                format!("{}", rung.particles_along),
                format!("{:+.1} %", 100.0 * rung.frequency_error),
                format!("{:+.1} %", 100.0 * rung.force_error),
                format!("{fast:.0}-{slow:.0} s"),
            ] {
                assert!(description.contains(&quoted), "{quoted} in {description}");
            }
        }
    }

    #[test]
    fn every_parameter_of_the_scene_is_named_back() {
        assert_eq!(name_of_scene_field("tank.length"), Some("tank.length"));
        assert_eq!(name_of_scene_field("motion.amplitude"), Some("motion.free_decay_amplitude"));
        assert_eq!(name_of_scene_field("numerics.force_factor"), None);
    }
}
