//! The FMU through its C functions, called as an importer calls them: instantiation and its
//! refusals, the state machine, stepping a coarse default tank, FMU state round trips, invalid
//! parameters and inputs.

use slosh::fmi::GUID;
use slosh::fmi::c_types::*;
use slosh::fmi::exports::*;
use slosh::fmi::variables::VARIABLES;
use std::ffi::{CStr, CString, c_char};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

/// Messages logged to one instance: (status, category, message).
type Log = Mutex<Vec<(fmi2Status, String, String)>>;

/// A logger with the logger's fixed arguments and the one string the FMU passes for "%s".
extern "C" fn record(
    environment: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    // SAFETY: the environment is the Log of `Fmu::instantiate`, which outlives the instance;
    // the strings are NUL-terminated for the call.
    unsafe {
        assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
        let log = &*(environment as *const Log);
        let text = |s: fmi2String| CStr::from_ptr(s).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, text(category), text(message)));
    }
}

fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed = extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    // SAFETY: on the C calling convention of this platform a variadic call with one pointer
    // argument after the format reaches a function with that argument fixed (as ctypes-based
    // importers such as fmpy rely on).
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(record)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut _,
    }
}

fn vr(name: &str) -> fmi2ValueReference {
    VARIABLES.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

const OUTPUTS: [&str; 13] = [
    "force.x",
    "force.y",
    "force.z",
    "sloshing_force.x",
    "sloshing_force.y",
    "sloshing_force.z",
    "moment.x",
    "moment.y",
    "moment.z",
    "kinetic_energy",
    "probe_left.elevation",
    "probe_right.elevation",
    "solver.dt",
];

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
}

impl Fmu {
    fn instantiate(name: &str, guid: &str, fmu_type: fmi2Type) -> (fmi2Component, Box<Log>) {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        let resources = c"file:///tmp/slosh%20fmu/resources";
        // SAFETY: valid strings and callbacks; the log outlives the instance.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &functions,
                fmi2False,
                fmi2False,
            )
        };
        (c, log)
    }

    fn new() -> Self {
        let (c, log) = Self::instantiate("tank", GUID, fmi2CoSimulation);
        assert!(!c.is_null());
        Self { c, log }
    }

    /// A coarse default tank (162 fluid particles), initialised at t = 0 with a_x = `a_x`.
    fn initialised(a_x: f64) -> Self {
        Self::initialised_with(&[], a_x)
    }

    /// As `initialised`, with the Real `parameters` set first.
    fn initialised_with(parameters: &[(&str, f64)], a_x: f64) -> Self {
        let fmu = Self::new();
        assert_eq!(fmu.set_real("numerics.dx", 4e-4), fmi2OK);
        for &(name, value) in parameters {
            assert_eq!(fmu.set_real(name, value), fmi2OK, "{name}");
        }
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        }
        assert_eq!(fmu.set_real("tank.acceleration.x", a_x), fmi2OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK, "{:?}", fmu.messages());
        fmu
    }

    fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        // SAFETY: one-element arrays.
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    fn get_real(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        // SAFETY: one-element arrays.
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut value) }, fmi2OK);
        value
    }

    fn outputs(&self) -> Vec<f64> {
        OUTPUTS.iter().map(|name| self.get_real(name)).collect()
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    /// Steps of 1 ms from `t0`, a_x set to `a_x(k)` before step k; the outputs after each.
    fn run(&self, t0: f64, steps: usize, a_x: impl Fn(usize) -> f64) -> Vec<Vec<f64>> {
        (0..steps)
            .map(|k| {
                assert_eq!(self.set_real("tank.acceleration.x", a_x(k)), fmi2OK);
                assert_eq!(self.step(t0 + k as f64 * 1e-3, 1e-3), fmi2OK, "{:?}", self.messages());
                self.outputs()
            })
            .collect()
    }

    fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().iter().map(|(_, category, message)| format!("[{category}] {message}")).collect()
    }

    fn logged(&self, text: &str) -> bool {
        self.messages().iter().any(|m| m.contains(text))
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn version_and_platform() {
    // SAFETY: the functions return static C strings.
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()), c"2.0");
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()), c"default");
    }
}

#[test]
fn instantiate_refuses_what_it_cannot_serve_and_says_why() {
    let (c, log) = Fmu::instantiate("tank", "{00000000-0000-0000-0000-000000000000}", fmi2CoSimulation);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("GUID"));
    let (c, log) = Fmu::instantiate("", GUID, fmi2CoSimulation);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("instance name is empty"));
    let (c, log) = Fmu::instantiate("tank", GUID, 0);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("ModelExchange"));
    // SAFETY: NULL callbacks are what is being refused.
    let c = unsafe {
        fmi2Instantiate(
            c"tank".as_ptr(),
            fmi2CoSimulation,
            CString::new(GUID).unwrap().as_ptr(),
            null(),
            null(),
            fmi2False,
            fmi2False,
        )
    };
    assert!(c.is_null());
}

#[test]
fn steps_give_the_loads_of_the_tank() {
    let fmu = Fmu::initialised(0.0);
    let weight = fmu.get_real("force.z");
    assert!(weight < 0.0, "the liquid presses the floor down: {weight}");
    let rows = fmu.run(0.0, 3, |_| 2.0);
    let last = rows.last().unwrap();
    assert!(last.iter().all(|v| v.is_finite()));
    assert!(fmu.get_real("force.x") < 0.0, "accelerated in +x, the liquid pushes the tank back");
    let mut steps = 0;
    // SAFETY: one-element arrays.
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr("solver.steps"), 1, &mut steps) }, fmi2OK);
    assert!(steps >= 3);
    let mut time = 0.0;
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut time) }, fmi2OK);
    assert!((time - 3e-3).abs() < 1e-15);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2OK);
}

#[test]
fn a_restored_state_repeats_the_outputs_bit_for_bit() {
    let fmu = Fmu::initialised(1.0);
    fmu.run(0.0, 1, |_| 1.0);
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: `state` is NULL, so a new state is made.
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let a_x = |k: usize| [0.5, -1.5][k];
    let first = fmu.run(1e-3, 2, a_x);
    // SAFETY: a state of this instance.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    assert_eq!(fmu.run(1e-3, 2, a_x), first);

    // The serialised state, deserialised into another instance, continues the same way.
    let mut size = 0;
    // SAFETY: a state of this instance; `bytes` has the size asked for.
    let bytes = unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, state, &mut size), fmi2OK);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(fmi2SerializeFMUstate(fmu.c, state, bytes.as_mut_ptr(), size), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK);
        assert!(state.is_null());
        bytes
    };
    // Another instance, of other parameters: the state brings its own.
    let other = Fmu::new();
    assert_eq!(other.set_real("fill.height", 3e-3), fmi2OK);
    assert_eq!(other.set_real("numerics.dx", 5e-4), fmi2OK);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(other.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(other.c), fmi2OK);
    }
    let mut restored: fmi2FMUstate = null_mut();
    // SAFETY: the bytes of fmi2SerializeFMUstate; `restored` is NULL, so a new state is made.
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored), fmi2OK);
        assert_eq!(fmi2SetFMUstate(other.c, restored), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(other.c, &mut restored), fmi2OK);
    }
    assert_eq!(other.run(1e-3, 2, a_x), first);
    assert_eq!(other.get_real("fill.height"), 5.65e-3);
    // SAFETY: three bytes are not a state.
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), 3, &mut restored) }, fmi2Error);
}

#[test]
fn calls_out_of_sequence_are_refused() {
    let fmu = Fmu::new();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2Error);
    assert!(fmu.logged("fmi2DoStep: illegal call sequence"), "{:?}", fmu.messages());
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Error);
    let fmu = Fmu::initialised(0.0);
    assert_eq!(fmu.set_real("tank.length", 0.01), fmi2Error);
    assert!(fmu.logged("tank.length is a fixed parameter"));
    assert_eq!(fmu.set_real("force.x", 1.0), fmi2Error);
    assert_eq!(fmu.step(0.5, 1e-3), fmi2Error);
    assert!(fmu.logged("currentCommunicationPoint = 0.5 s but the FMU is at 0 s"));
    assert_eq!(fmu.step(0.0, 0.0), fmi2Error);
    // SAFETY: one-element arrays; Unsupported functions say so.
    unsafe {
        assert_eq!(fmi2SetRealInputDerivatives(fmu.c, &vr("tank.acceleration.x"), 1, &2, &1.0), fmi2Error);
        assert_eq!(fmi2CancelStep(fmu.c), fmi2Error);
        assert_eq!(fmi2GetDirectionalDerivative(fmu.c, null(), 0, null(), 0, null(), null_mut()), fmi2Error);
        assert_eq!(fmi2GetRealOutputDerivatives(fmu.c, null(), 0, null(), null_mut()), fmi2Error);
    }
    assert!(fmu.logged("fmi2CancelStep is not supported"));
}

#[test]
fn an_invalid_parameter_fails_initialisation_naming_the_variable() {
    for (name, value) in [("fill.height", 0.02), ("motion.free_decay_amplitude", 0.01)] {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_real(name, value), fmi2OK);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Error);
        }
        assert!(fmu.logged(&format!("invalid parameter {name} = {value}")), "{:?}", fmu.messages());
    }
    let fmu = Fmu::new();
    let four = 4;
    // SAFETY: one-element arrays.
    assert_eq!(unsafe { fmi2SetInteger(fmu.c, &vr("dimension"), 1, &four) }, fmi2Error);
    assert!(fmu.logged("dimension = 4 is outside [2, 3]"));
}

#[test]
fn a_nan_input_discards_the_step_and_terminates() {
    let fmu = Fmu::initialised(0.0);
    fmu.run(0.0, 1, |_| 0.0);
    let before = fmu.outputs();
    assert_eq!(fmu.set_real("tank.acceleration.x", f64::NAN), fmi2OK);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2Discard);
    assert!(fmu.logged("not finite"), "{:?}", fmu.messages());
    let (mut terminated, mut time) = (fmi2False, f64::NAN);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut terminated), fmi2OK);
        assert_eq!(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut time), fmi2OK);
    }
    assert_eq!(terminated, fmi2True);
    assert_eq!(time, 1e-3);
    assert_eq!(fmu.outputs(), before, "the last good state is kept");
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2Error, "no step after a failed one");
}

#[test]
fn reset_restores_the_start_values() {
    let fmu = Fmu::initialised(0.0);
    fmu.run(0.0, 1, |_| 0.0);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2OK);
    assert_eq!(fmu.get_real("numerics.dx"), 2.825e-4);
    assert_eq!(fmu.get_real("tank.acceleration.x"), 0.0);
}

#[test]
fn strings_are_copied_in_and_owned_by_the_instance_out() {
    let fmu = Fmu::new();
    let folder = CString::new("/tmp/slosh-vtk").unwrap();
    // SAFETY: one-element arrays; the string lives through the call.
    assert_eq!(unsafe { fmi2SetString(fmu.c, &vr("output.vtk_folder"), 1, &folder.as_ptr()) }, fmi2OK);
    drop(folder);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2OK);
    let mut value: fmi2String = null();
    // SAFETY: one-element arrays; the returned string is the instance's until its next call.
    unsafe {
        assert_eq!(fmi2GetString(fmu.c, &vr("output.vtk_folder"), 1, &mut value), fmi2OK);
        assert_eq!(CStr::from_ptr(value), c"/tmp/slosh-vtk");
    }
}

#[test]
fn debug_logging_reports_each_step_under_log_solver() {
    let fmu = Fmu::initialised(0.0);
    let categories = [c"logSolver".as_ptr()];
    // SAFETY: one category string.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, categories.as_ptr()) }, fmi2OK);
    fmu.run(0.0, 1, |_| 0.0);
    assert!(fmu.logged("[logSolver] step to t = 0.001 s"), "{:?}", fmu.messages());
    let unknown = [c"logNothing".as_ptr()];
    // SAFETY: one category string.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, unknown.as_ptr()) }, fmi2Error);
}

#[test]
fn input_derivatives_ramp_the_input_over_one_step_only() {
    use slosh::run::simulation::{Simulation, TankKinematics};
    let (a0, rate) = (1.0, 400.0);
    let fmu = Fmu::initialised(a0);
    // SAFETY: one-element arrays.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("tank.acceleration.x"), 1, &1, &rate) }, fmi2OK);
    let ramped = fmu.run(0.0, 1, |_| a0).remove(0);
    let held = fmu.run(1e-3, 1, |_| a0).remove(0);

    let mut scene = slosh::scene::Scene::default();
    scene.numerics.dx = 4e-4;
    let at = |a: f64| TankKinematics::translation(nalgebra::Vector3::new(a, 0.0, 0.0));
    let mut simulation = Simulation::new(&scene, at(a0)).unwrap();
    simulation.advance_to(1e-3, &|t| at(a0 + rate * t)).unwrap();
    assert_eq!(ramped[0], simulation.diagnostics().mean.force.x);
    simulation.advance_to(2e-3, &|_| at(a0)).unwrap();
    assert_eq!(held[0], simulation.diagnostics().mean.force.x, "the derivative is cleared after its step");
}

/// The rotation inputs (eq. 82) about the pivot parameter: ramped by their derivatives they
/// give the loads of the solver driven by the same motion, bit for bit; a restored state repeats
/// a turning run; a 2D slice refuses a roll, discarding the step.
#[test]
fn rotation_inputs_turn_the_tank_about_the_pivot() {
    use nalgebra::Vector3;
    use slosh::run::simulation::{Simulation, TankKinematics};
    let (angle, rate, acceleration, jerk) = (0.05, 0.5, 2.0, 300.0);
    let fmu = Fmu::new();
    for (name, value) in [("numerics.dx", 4e-4), ("tank.reference_point.x", 2.5e-3), ("tank.reference_point.z", -0.01)]
    {
        assert_eq!(fmu.set_real(name, value), fmi2OK);
    }
    // SAFETY: a live instance; one-element arrays.
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
    }
    for (name, value) in
        [("tank.angle.y", angle), ("tank.angular_velocity.y", rate), ("tank.angular_acceleration.y", acceleration)]
    {
        assert_eq!(fmu.set_real(name, value), fmi2OK);
    }
    // SAFETY: a live instance; one-element arrays.
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK, "{:?}", fmu.messages());
        assert_eq!(fmi2SetRealInputDerivatives(fmu.c, &vr("tank.angular_acceleration.y"), 1, &1, &jerk), fmi2OK);
    }
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "{:?}", fmu.messages());
    let turned = fmu.outputs();

    let mut scene = slosh::scene::Scene::default();
    scene.numerics.dx = 4e-4;
    scene.tank.reference_point = [2.5e-3, 0.0, -0.01];
    let motion = |t: f64| TankKinematics {
        angle: Vector3::new(0.0, angle, 0.0),
        angular_velocity: Vector3::new(0.0, rate, 0.0),
        angular_acceleration: Vector3::new(0.0, acceleration + jerk * t, 0.0),
        ..TankKinematics::default()
    };
    let mut simulation = Simulation::new(&scene, motion(0.0)).unwrap();
    simulation.advance_to(1e-3, &motion).unwrap();
    let d = simulation.diagnostics();
    assert_eq!(turned[0..3], [d.mean.force.x, d.mean.force.y, d.mean.force.z]);
    assert_eq!(
        turned[3..9],
        [
            d.mean.sloshing_force.x,
            d.mean.sloshing_force.y,
            d.mean.sloshing_force.z,
            d.mean.moment.x,
            d.mean.moment.y,
            d.mean.moment.z
        ]
    );

    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: `state` is NULL, so a new state is made.
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let turning = |fmu: &Fmu| {
        (1..3)
            .map(|k| {
                assert_eq!(fmu.set_real("tank.angular_velocity.y", rate + 0.1 * k as f64), fmi2OK);
                assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi2OK);
                fmu.outputs()
            })
            .collect::<Vec<_>>()
    };
    let first = turning(&fmu);
    // SAFETY: a state of this instance, freed once.
    unsafe {
        assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK);
    }
    assert_eq!(fmu.get_real("tank.angular_velocity.y"), rate, "the state holds the inputs");
    assert_eq!(turning(&fmu), first);

    assert_eq!(fmu.set_real("tank.angle.x", 0.1), fmi2OK);
    assert_eq!(fmu.step(3e-3, 1e-3), fmi2Discard);
    assert!(fmu.logged("a 2D slice turns about y only, but angle.x = 0.1"), "{:?}", fmu.messages());
}

/// numerics.resolution = 0 (draft) sets dx = tank.length / 25 at initialisation, which
/// numerics.dx then reads back, and the solver log names the preset.
/// `numerics.cfl` and `numerics.capillary_factor` set their limits of eq. 60 (Brackbill et al.
/// 1992 for the capillary one): no internal step exceeds the limit, and a communication step
/// takes as many as the limit asks, and at most the two of its landing more.
#[test]
fn the_step_factors_set_the_internal_step() {
    let c0 = 2.5;
    let capillary = |fmu: &Fmu, h: f64| {
        let (rho, sigma) = (fmu.get_real("fluid.density"), fmu.get_real("surface_tension.sigma"));
        (rho * h.powi(3) / (2.0 * std::f64::consts::PI * sigma)).sqrt()
    };
    for (name, factor) in [("numerics.cfl", 0.25), ("numerics.capillary_factor", 0.05)] {
        let fmu = Fmu::initialised_with(&[("fluid.sound_speed", c0), (name, factor)], 0.0);
        let h = fmu.get_real("numerics.h_over_dx") * fmu.get_real("numerics.dx");
        // the liquid starts settled, so |u|max is a small part of c0
        let limit = if name == "numerics.cfl" { factor * h / c0 } else { factor * capillary(&fmu, h) };
        let communication_step = 1e-3;
        assert_eq!(fmu.step(0.0, communication_step), fmi2OK, "{:?}", fmu.messages());
        let mut steps = 0;
        // SAFETY: a one-element array; a live instance.
        assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr("solver.steps"), 1, &mut steps) }, fmi2OK);
        let (dt, fewest) = (fmu.get_real("solver.dt"), communication_step / limit);
        assert!(dt <= limit, "{name} = {factor}: dt = {dt:e} s, its limit {limit:e} s");
        assert!(
            (fewest..=fewest + 2.0).contains(&f64::from(steps)),
            "{name} = {factor}: {steps} steps, the limit of {limit:e} s asks for {fewest:.2}"
        );
    }
}

#[test]
fn a_resolution_preset_sets_the_spacing() {
    let fmu = Fmu::new();
    let (draft, categories) = (0, [c"logSolver".as_ptr()]);
    // SAFETY: one-element arrays, one category string; a live instance.
    unsafe {
        assert_eq!(fmi2SetDebugLogging(fmu.c, fmi2True, 1, categories.as_ptr()), fmi2OK);
        assert_eq!(fmi2SetInteger(fmu.c, &vr("numerics.resolution"), 1, &draft), fmi2OK);
        assert_eq!(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    }
    assert_eq!(fmu.get_real("numerics.dx"), fmu.get_real("tank.length") / 25.0);
    assert!(fmu.logged("resolution draft (numerics.resolution): dx = 4.5200e-4 m = L/25.0"), "{:?}", fmu.messages());
}

#[test]
fn particle_snapshots_are_written_at_their_interval() {
    let folder = std::env::temp_dir().join(format!("slosh-fmu-vtk-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    let fmu = Fmu::new();
    let path = CString::new(folder.to_str().unwrap()).unwrap();
    // SAFETY: one-element arrays; the string lives through the call.
    assert_eq!(unsafe { fmi2SetString(fmu.c, &vr("output.vtk_folder"), 1, &path.as_ptr()) }, fmi2OK);
    assert_eq!(fmu.set_real("output.vtk_interval", 2e-3), fmi2OK);
    assert_eq!(fmu.set_real("numerics.dx", 4e-4), fmi2OK);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    }
    fmu.run(0.0, 4, |_| 0.0);
    let mut names: Vec<String> =
        std::fs::read_dir(&folder).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names, ["particles.pvd", "particles_000000.vtp", "particles_000001.vtp", "particles_000002.vtp"]);
    // the time collection lists each snapshot with its time, as the CLI's does
    let pvd = std::fs::read_to_string(folder.join("particles.pvd")).unwrap();
    let entries: Vec<(f64, &str)> = pvd
        .split("<DataSet timestep=\"")
        .skip(1)
        .map(|entry| {
            let time = entry.split('"').next().unwrap().parse().unwrap();
            (time, entry.split("file=\"").nth(1).unwrap().split('"').next().unwrap())
        })
        .collect();
    assert_eq!(entries.len(), 3, "{pvd}");
    for (k, (time, file)) in entries.iter().enumerate() {
        assert!((time - 2e-3 * k as f64).abs() < 1e-12, "{pvd}");
        assert_eq!(*file, names[k + 1]);
    }
}
