//! A packaged SloshingTank.fmu as the tank of `cosim::coupling`, driven through the fmi crate
//! (rust-fmi 0.8, FMI 2.0 Co-Simulation; its raw binding through `fmi2_slave`, for the input
//! derivatives) as a third-party master drives it: the reference importer's side of the FMI
//! boundary (examples/oscillator.rs, tests/coupling.rs).

use crate::cosim::coupling::{CoupledTank, CouplingError};
use crate::cosim::fmi2_slave::Slave;
use crate::cosim::oscillator::MountMotion;
use crate::fmi::variables::Values;
use crate::scene::Scene;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;
use std::path::Path;

/// The instance name, which the fmi crate gives as the `log` target of the FMU's messages.
pub const INSTANCE_NAME: &str = "tank";

/// The FMU outputs recorded beside the structure's state.
pub const RECORDED_OUTPUTS: [&str; 10] = [
    "force.x",
    "force_instant.x",
    "sloshing_force.x",
    "moment.y",
    "moment_instant.y",
    "sloshing_moment.y",
    "kinetic_energy",
    "probe_left.elevation",
    "probe_right.elevation",
    "solver.dt",
];

/// The output that drives a translating structure: the force's mean over the communication
/// step, the impulse the liquid gave the tank over it divided by the step (docs/coupling.md).
pub const INTERFACE_FORCE: &str = "force.x";

/// The structure's coordinate the tank rides on: which FMU inputs its motion drives and which
/// output is the load on it (docs/coupling.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Dof {
    /// x along the tank's x axis: its acceleration is `tank.acceleration.x`, the load `force.x`.
    #[default]
    Translation,
    /// The pitch phi about the tank's y axis through the pivot `tank.reference_point`: phi,
    /// phi' and phi'' are `tank.angle.y`, `tank.angular_velocity.y` and
    /// `tank.angular_acceleration.y`, the load `moment.y` (the step's mean, about the pivot).
    Rotation,
}

impl Dof {
    /// The FMU inputs the motion drives.
    fn inputs(self) -> &'static [&'static str] {
        match self {
            Dof::Translation => &["tank.acceleration.x"],
            Dof::Rotation => &["tank.angle.y", "tank.angular_velocity.y", "tank.angular_acceleration.y"],
        }
    }

    /// The components of a motion (or of its rate) that go to `inputs`, in their order.
    fn values(self, motion: &MountMotion) -> Vec<f64> {
        match self {
            Dof::Translation => vec![motion.acceleration],
            Dof::Rotation => vec![motion.displacement, motion.velocity, motion.acceleration],
        }
    }

    /// The output that drives the structure by default: the step's mean load.
    pub fn interface_load(self) -> &'static str {
        match self {
            Dof::Translation => INTERFACE_FORCE,
            Dof::Rotation => "moment.y",
        }
    }
}

pub struct FmuTank {
    instance: Slave,
    /// Declared after the instance so that it drops after it: it owns the unpacked FMU.
    import: Fmi2Import,
    dof: Dof,
    inputs: Vec<u32>,
    force: u32,
    outputs: Vec<u32>,
}

/// The scene SloshingTank.fmu runs with `parameters` (its defaults for the rest), for what
/// linear theory needs of it: the damping its physical terms are expected to give.
pub fn scene_of(parameters: &[(String, f64)]) -> Result<Scene, CouplingError> {
    let mut values = Values::default();
    for (name, value) in parameters {
        values.set_parameter(name, *value).map_err(tank_error)?;
    }
    Ok(values.scene)
}

fn tank_error(what: impl std::fmt::Display) -> CouplingError {
    CouplingError::Tank(what.to_string())
}

impl FmuTank {
    /// Unpacks and instantiates the FMU (its errors and discards logged, not its solver's
    /// progress), sets `parameters` (by name; an Integer variable takes the value rounded), and
    /// initialises it for a run from t = 0 to `stop_time`.
    pub fn load(fmu: &Path, parameters: &[(String, f64)], stop_time: f64) -> Result<Self, CouplingError> {
        let import: Fmi2Import =
            fmi::import::from_path(fmu).map_err(|e| tank_error(format!("{}: {e}", fmu.display())))?;
        let mut instance = Slave::instantiate(&import, INSTANCE_NAME).map_err(tank_error)?;
        for (name, value) in parameters {
            set_parameter(&import, &mut instance, name, *value)?;
        }
        instance.initialise(0.0, stop_time).map_err(tank_error)?;
        let vr = |name: &str| value_reference(&import, name);
        Ok(Self {
            dof: Dof::Translation,
            inputs: vec![vr("tank.acceleration.x")?],
            force: vr(INTERFACE_FORCE)?,
            outputs: RECORDED_OUTPUTS.iter().map(|name| vr(name)).collect::<Result<_, _>>()?,
            instance,
            import,
        })
    }

    /// Rides the structure's coordinate `dof` (a translation after `load`), driven by its
    /// `Dof::interface_load`.
    pub fn with_dof(mut self, dof: Dof) -> Result<Self, CouplingError> {
        self.inputs = dof.inputs().iter().map(|name| value_reference(&self.import, name)).collect::<Result<_, _>>()?;
        self.force = value_reference(&self.import, dof.interface_load())?;
        self.dof = dof;
        Ok(self)
    }

    /// Drives the structure with another Real output than the dof's interface load (e.g.
    /// `force_instant.x`, the force at the communication point, to compare).
    pub fn with_interface_force(mut self, name: &str) -> Result<Self, CouplingError> {
        self.force = value_reference(&self.import, name)?;
        Ok(self)
    }

    /// The present value of a Real variable, by name.
    pub fn real(&mut self, name: &str) -> Result<f64, CouplingError> {
        let vr = value_reference(&self.import, name)?;
        self.get_real(vr)
    }

    /// sigma / rho0 when the FMU's surface-tension model is on (surface_tension.model != 0), else 0.
    /// `auto` counts as on: where it leaves surface tension out, sigma moves omega_1 by < 0.5 %.
    pub fn sigma_over_rho(&mut self) -> Result<f64, CouplingError> {
        let vr = value_reference(&self.import, "surface_tension.model")?;
        let mut model = [0];
        self.instance.get_integer(&[vr], &mut model).map_err(tank_error)?;
        Ok(if model[0] == 0 { 0.0 } else { self.real("surface_tension.sigma")? / self.real("fluid.density")? })
    }

    /// rho0 L W h of the tank's parameters: the liquid mass, which the lattice fill gives exactly.
    pub fn liquid_mass(&mut self) -> Result<f64, CouplingError> {
        ["fluid.density", "tank.length", "tank.width", "fill.height"]
            .iter()
            .try_fold(1.0, |product, name| Ok(product * self.real(name)?))
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, CouplingError> {
        let mut value = [f64::NAN];
        self.instance.get_real(&[vr], &mut value).map_err(tank_error)?;
        Ok(value[0])
    }
}

fn value_reference(import: &Fmi2Import, name: &str) -> Result<u32, CouplingError> {
    import
        .model_description()
        .model_variable_by_name(name)
        .map(|v| v.value_reference)
        .map_err(|e| tank_error(format!("{name}: {e}")))
}

fn set_parameter(import: &Fmi2Import, instance: &mut Slave, name: &str, value: f64) -> Result<(), CouplingError> {
    let variable = import
        .model_description()
        .model_variable_by_name(name)
        .map_err(|e| tank_error(format!("--param {name}: {e}")))?;
    let vr = [variable.value_reference];
    let set = match variable.elem {
        ScalarVariableElement::Real(_) => instance.set_real(&vr, &[value]),
        ScalarVariableElement::Integer(_) => instance.set_integer(&vr, &[value.round() as i32]),
        _ => {
            return Err(tank_error(format!("--param {name}: only Real and Integer variables take a number")));
        }
    };
    set.map_err(|e| tank_error(format!("setting {name} = {value}: {e}")))
}

impl CoupledTank for FmuTank {
    fn output_names(&self) -> Vec<String> {
        RECORDED_OUTPUTS.iter().map(|s| s.to_string()).collect()
    }

    fn set_motion(&mut self, motion: &MountMotion, rate: &MountMotion) -> Result<(), CouplingError> {
        let inputs = || self.dof.inputs().join(", ");
        self.instance
            .set_real(&self.inputs, &self.dof.values(motion))
            .map_err(|e| tank_error(format!("{e} ({})", inputs())))?;
        // A held input needs no call: the FMU drops the rates after each step.
        let rates = self.dof.values(rate);
        if rates.iter().any(|&r| r != 0.0) {
            self.instance
                .set_input_rates(&self.inputs, &rates)
                .map_err(|e| tank_error(format!("{e} ({})", inputs())))?;
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CouplingError> {
        self.instance.do_step(t, h).map_err(|e| tank_error(format!("{e} at t = {t} s")))
    }

    fn force(&mut self) -> Result<f64, CouplingError> {
        self.get_real(self.force)
    }

    fn outputs(&mut self) -> Result<Vec<f64>, CouplingError> {
        let mut values = vec![f64::NAN; self.outputs.len()];
        self.instance.get_real(&self.outputs, &mut values).map_err(tank_error)?;
        Ok(values)
    }

    fn save_state(&mut self) -> Result<(), CouplingError> {
        self.instance.save_state().map_err(tank_error)
    }

    fn restore_state(&mut self) -> Result<(), CouplingError> {
        self.instance.restore_state().map_err(tank_error)
    }
}
