//! A packaged SloshingTank.fmu as the tank of `cosim::coupling`, driven through the fmi crate
//! (rust-fmi 0.8, FMI 2.0 Co-Simulation; its raw binding through `fmi2_slave`, for the input
//! derivatives) as a third-party master drives it: the reference importer's side of the FMI
//! boundary (examples/oscillator.rs, tests/coupling.rs).

use crate::cosim::coupling::{CoupledTank, CouplingError};
use crate::cosim::fmi2_slave::Slave;
use crate::fmi::variables::Values;
use crate::scene::Scene;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;
use std::path::Path;

/// The instance name, which the fmi crate gives as the `log` target of the FMU's messages.
pub const INSTANCE_NAME: &str = "tank";

/// The FMU outputs recorded beside the structure's state.
pub const RECORDED_OUTPUTS: [&str; 7] = [
    "force.x",
    "force_instant.x",
    "sloshing_force.x",
    "kinetic_energy",
    "probe_left.elevation",
    "probe_right.elevation",
    "solver.dt",
];

/// The output that drives the structure: the force's mean over the communication step, the
/// impulse the liquid gave the tank over it divided by the step (docs/coupling.md).
pub const INTERFACE_FORCE: &str = "force.x";

pub struct FmuTank {
    instance: Slave,
    /// Declared after the instance so that it drops after it: it owns the unpacked FMU.
    import: Fmi2Import,
    acceleration: u32,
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
            acceleration: vr("tank.acceleration.x")?,
            force: vr(INTERFACE_FORCE)?,
            outputs: RECORDED_OUTPUTS.iter().map(|name| vr(name)).collect::<Result<_, _>>()?,
            instance,
            import,
        })
    }

    /// Drives the structure with another Real output than `INTERFACE_FORCE` (e.g.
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

    fn set_acceleration(&mut self, acceleration: f64, rate: f64) -> Result<(), CouplingError> {
        let vr = [self.acceleration];
        self.instance.set_real(&vr, &[acceleration]).map_err(|e| tank_error(format!("{e} (tank.acceleration.x)")))?;
        // A held input needs no call: the FMU drops the rates after each step.
        if rate != 0.0 {
            self.instance
                .set_input_rates(&vr, &[rate])
                .map_err(|e| tank_error(format!("{e} (tank.acceleration.x)")))?;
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
