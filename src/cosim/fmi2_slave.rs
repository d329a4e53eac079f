//! An FMI 2.0 Co-Simulation instance on the fmi crate's raw binding (the importer's side of the
//! FMI boundary). The crate's safe `InstanceCS` keeps its component pointer private and wraps no
//! fmi2SetRealInputDerivatives, so a master that ramps its inputs (FMI 2.0 section 4.2.1) needs
//! an instance of its own; this one wraps the calls the reference master makes, each status
//! turned into a `Result` that names the call.

use fmi::fmi2::binding;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::{CallbackFunctions, Fmi2Status};
use fmi::traits::{FmiImport, FmiStatus};
use std::ffi::CString;

/// One instantiated FMU. It must be dropped before the `Fmi2Import` it came from, which owns the
/// unpacked files the loaded library and its resources live in.
pub struct Slave {
    binding: binding::Fmi2Binding,
    component: binding::fmi2Component,
    /// The callbacks the FMU keeps a pointer to until fmi2FreeInstance: boxed, so they stay put.
    _callbacks: Box<CallbackFunctions>,
    /// The one FMU state this master keeps (null until the first save), overwritten by each save.
    saved: binding::fmi2FMUstate,
}

/// A failed call: the function's name and the status or the reason.
pub type CallError = String;

fn checked(function: &str, status: binding::fmi2Status) -> Result<(), CallError> {
    Fmi2Status::from(status).ok().map(|_| ()).map_err(|e| format!("{function}: {e}"))
}

fn c_string(what: &str, text: &str) -> Result<CString, CallError> {
    CString::new(text).map_err(|_| format!("fmi2Instantiate: the {what} holds a NUL byte"))
}

impl Slave {
    /// fmi2Instantiate for Co-Simulation, not visible, logging off (the FMU still logs its errors
    /// and discards through the crate's logger, whose `log` target is the instance name).
    pub fn instantiate(import: &Fmi2Import, name: &str) -> Result<Self, CallError> {
        let description = import.model_description();
        let identifier = &description
            .co_simulation
            .as_ref()
            .ok_or("fmi2Instantiate: the FMU has no Co-Simulation interface")?
            .model_identifier;
        let binding = import.binding(identifier).map_err(|e| format!("loading {identifier}: {e}"))?;
        let callbacks = Box::<CallbackFunctions>::default();
        let name = c_string("instance name", name)?;
        let guid = c_string("GUID", &description.guid)?;
        let resources = c_string("resource location", &import.canonical_resource_path_string())?;
        // SAFETY: the strings are NUL-terminated and outlive the call (the FMU copies what it
        // keeps); the callbacks are the crate's, valid C functions, boxed so that the pointer the
        // FMU keeps stays valid until fmi2FreeInstance in `drop`.
        let component = unsafe {
            binding.fmi2Instantiate(
                name.as_ptr(),
                binding::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks as *const CallbackFunctions as *const binding::fmi2CallbackFunctions,
                binding::fmi2False as binding::fmi2Boolean,
                binding::fmi2False as binding::fmi2Boolean,
            )
        };
        if component.is_null() {
            return Err("fmi2Instantiate returned no instance (the FMU's log says why)".into());
        }
        Ok(Self { binding, component, _callbacks: callbacks, saved: std::ptr::null_mut() })
    }

    /// fmi2SetupExperiment (no tolerance), fmi2EnterInitializationMode and
    /// fmi2ExitInitializationMode: the parameters set before this call are the run's.
    pub fn initialise(&mut self, start_time: f64, stop_time: f64) -> Result<(), CallError> {
        // SAFETY (this block and every one below): `component` is the live instance this
        // struct made and frees only in `drop`, `binding` holds its loaded library, and each
        // pointer passed points to as many elements as the count passed beside it.
        let (no, yes) = (binding::fmi2False as binding::fmi2Boolean, binding::fmi2True as binding::fmi2Boolean);
        checked("fmi2SetupExperiment", unsafe {
            self.binding.fmi2SetupExperiment(self.component, no, 0.0, start_time, yes, stop_time)
        })?;
        checked("fmi2EnterInitializationMode", unsafe { self.binding.fmi2EnterInitializationMode(self.component) })?;
        checked("fmi2ExitInitializationMode", unsafe { self.binding.fmi2ExitInitializationMode(self.component) })
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<(), CallError> {
        assert_eq!(vr.len(), values.len());
        checked("fmi2SetReal", unsafe {
            self.binding.fmi2SetReal(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        })
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<(), CallError> {
        assert_eq!(vr.len(), values.len());
        checked("fmi2SetInteger", unsafe {
            self.binding.fmi2SetInteger(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        })
    }

    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<(), CallError> {
        assert_eq!(vr.len(), values.len());
        checked("fmi2GetReal", unsafe {
            self.binding.fmi2GetReal(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        })
    }

    pub fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Result<(), CallError> {
        assert_eq!(vr.len(), values.len());
        checked("fmi2GetInteger", unsafe {
            self.binding.fmi2GetInteger(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        })
    }

    /// The first time derivatives of Real inputs over the coming step (order 1): the FMU then
    /// ramps each input from the value set at the communication point (FMI 2.0 section 4.2.1).
    pub fn set_input_rates(&mut self, vr: &[u32], rates: &[f64]) -> Result<(), CallError> {
        assert_eq!(vr.len(), rates.len());
        let orders = vec![1; vr.len()];
        checked("fmi2SetRealInputDerivatives", unsafe {
            self.binding.fmi2SetRealInputDerivatives(
                self.component,
                vr.as_ptr(),
                vr.len(),
                orders.as_ptr(),
                rates.as_ptr(),
            )
        })
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        checked("fmi2DoStep", unsafe {
            self.binding.fmi2DoStep(self.component, t, h, binding::fmi2True as binding::fmi2Boolean)
        })
    }

    /// fmi2GetFMUstate: allocates the state on the first call, overwrites it afterwards.
    pub fn save_state(&mut self) -> Result<(), CallError> {
        checked("fmi2GetFMUstate", unsafe { self.binding.fmi2GetFMUstate(self.component, &mut self.saved) })
    }

    /// fmi2SetFMUstate with the state last saved.
    pub fn restore_state(&mut self) -> Result<(), CallError> {
        if self.saved.is_null() {
            return Err("fmi2SetFMUstate: no FMU state saved to restore".into());
        }
        checked("fmi2SetFMUstate", unsafe { self.binding.fmi2SetFMUstate(self.component, self.saved) })
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: as above; the saved state belongs to this instance and is freed before it,
        // and nothing uses the component after fmi2FreeInstance.
        unsafe {
            if !self.saved.is_null() {
                self.binding.fmi2FreeFMUstate(self.component, &mut self.saved);
            }
            self.binding.fmi2FreeInstance(self.component);
        }
    }
}
