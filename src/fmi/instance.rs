//! One FMU instance: the FMI 2.0 Co-Simulation state machine around the model
//! (`model::SloshingTank`), in safe Rust. `exports` turns C calls into calls of these methods.

use super::fmu_state::FmuState;
use super::model::{SloshingTank, TIME_TOLERANCE};
use super::variables::{self, Access, Causality, Variable};
use super::{GUID, LOG_CATEGORIES};
use std::ffi::CString;
use std::path::PathBuf;

/// fmi2Status, in order of severity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The log categories of `LOG_CATEGORIES`, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Category {
    StatusError,
    StatusWarning,
    Solver,
}

/// Receives (status, category, message) of each log message; `exports` forwards them to the
/// importer's logger.
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// A step failed (unstable or invalid input); the last good state is kept.
    StepFailed,
    Terminated,
    /// A panic inside the FMU: nothing but fmi2FreeInstance is safe any more.
    Fatal,
}

/// The phases in which a function may be called (the Reference FMUs' masks).
#[derive(Clone, Copy)]
struct Phases(u8);

impl Phases {
    const fn of(phases: &[Phase]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < phases.len() {
            bits |= 1 << phases[i] as u8;
            i += 1;
        }
        Self(bits)
    }

    fn contains(self, phase: Phase) -> bool {
        self.0 & (1 << phase as u8) != 0
    }
}

use Phase::*;
const BEFORE_INITIALIZATION: Phases = Phases::of(&[Instantiated]);
const INITIALIZATION: Phases = Phases::of(&[InitializationMode]);
const SETTABLE: Phases = Phases::of(&[Instantiated, InitializationMode, StepComplete]);
const READABLE: Phases = Phases::of(&[InitializationMode, StepComplete, StepFailed, Terminated]);
const STEPPING: Phases = Phases::of(&[StepComplete]);
const INITIALIZED: Phases = Phases::of(&[StepComplete, StepFailed, Terminated]);
const TERMINABLE: Phases = Phases::of(&[StepComplete, StepFailed]);
const NOT_FATAL: Phases = Phases::of(&[Instantiated, InitializationMode, StepComplete, StepFailed, Terminated]);

/// One value of any FMI type, as a variable's binding reads or takes it.
#[derive(Clone, Copy, Debug)]
pub enum Value<'a> {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'a str),
}

/// What fmi2Instantiate was given, as Rust values.
pub struct InstantiateRequest<'a> {
    pub name: &'a str,
    pub co_simulation: bool,
    pub guid: &'a str,
    pub resource_location: Option<&'a str>,
    pub logging_on: bool,
}

/// Everything fmi2Reset puts back.
#[derive(Default)]
struct Run {
    model: SloshingTank,
    start_time: f64,
    stop_time: Option<f64>,
    /// Set when a step failed: the importer must not step again (fmi2Terminated status).
    terminated: bool,
}

pub struct Instance {
    sink: LogSink,
    /// Per category of `LOG_CATEGORIES`.
    enabled: [bool; 3],
    phase: Phase,
    run: Run,
    /// What the last fmi2GetString returned; it stays owned by the instance until the next call.
    returned_strings: Vec<CString>,
}

impl Instance {
    /// The instance, or None after logging why the request is refused.
    pub fn instantiate(request: InstantiateRequest, sink: LogSink) -> Option<Self> {
        if let Err(reason) = check_request(&request) {
            sink(
                Status::Error,
                LOG_CATEGORIES[Category::StatusError as usize].0,
                &format!("fmi2Instantiate: {reason}"),
            );
            return None;
        }
        let instance = Self {
            sink,
            enabled: [true, true, request.logging_on],
            phase: Instantiated,
            run: Run::default(),
            returned_strings: Vec::new(),
        };
        match request.resource_location.map(resource_folder) {
            Some(Ok(folder)) => instance.debug(&format!("resources at {}", folder.display())),
            Some(Err(reason)) => instance.log(
                Status::Warning,
                Category::StatusWarning,
                &format!("fmi2Instantiate: resourceLocation {reason}; the FMU needs no resources"),
            ),
            None => {}
        }
        Some(instance)
    }

    fn log(&self, status: Status, category: Category, message: &str) {
        if self.enabled[category as usize] {
            (self.sink)(status, LOG_CATEGORIES[category as usize].0, message);
        }
    }

    /// Logs `message` as an error and returns fmi2Error.
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, Category::StatusError, message);
        Status::Error
    }

    fn debug(&self, message: &str) {
        self.log(Status::Ok, Category::Solver, message);
    }

    /// Refuses a call outside `phases` with "illegal call sequence".
    fn allowed(&self, function: &str, phases: Phases) -> Result<(), Status> {
        if phases.contains(self.phase) {
            Ok(())
        } else if self.phase == Fatal {
            self.log(
                Status::Fatal,
                Category::StatusError,
                &format!("{function}: the instance failed fatally earlier; only fmi2FreeInstance is allowed"),
            );
            Err(Status::Fatal)
        } else {
            Err(self.error(&format!("{function}: illegal call sequence (the instance is in {:?})", self.phase)))
        }
    }

    /// After a panic: the instance may be inconsistent, so it refuses everything from now on.
    pub fn fail_fatally(&mut self, function: &str, reason: &str) {
        self.phase = Fatal;
        self.log(Status::Fatal, Category::StatusError, &format!("{function}: internal error: {reason}"));
    }

    /// Turns categories on or off; all of them when `categories` is empty.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(status) = self.allowed("fmi2SetDebugLogging", NOT_FATAL) {
            return status;
        }
        if categories.is_empty() {
            self.enabled = [on; 3];
            return Status::Ok;
        }
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(i) => self.enabled[i] = on,
                None => return self.error(&format!("fmi2SetDebugLogging: unknown log category {name:?}")),
            }
        }
        Status::Ok
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(status) = self.allowed("fmi2SetupExperiment", BEFORE_INITIALIZATION) {
            return status;
        }
        if !start_time.is_finite() || stop_time.is_some_and(|stop| !(stop >= start_time)) {
            return self.error(&format!(
                "fmi2SetupExperiment: startTime {start_time} and stopTime {stop_time:?} do not form an interval"
            ));
        }
        self.run.start_time = start_time;
        self.run.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.allowed("fmi2EnterInitializationMode", BEFORE_INITIALIZATION) {
            return status;
        }
        self.phase = InitializationMode;
        Status::Ok
    }

    /// Validates the parameters and builds the simulation with the inputs at the start time.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.allowed("fmi2ExitInitializationMode", INITIALIZATION) {
            return status;
        }
        match self.run.model.initialise() {
            Ok(log) => log.iter().for_each(|line| self.debug(line)),
            Err(reason) => return self.error(&format!("fmi2ExitInitializationMode: {reason}")),
        }
        self.phase = StepComplete;
        self.write_snapshot_if_due()
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(status) = self.allowed("fmi2Terminate", TERMINABLE) {
            return status;
        }
        self.phase = Terminated;
        Status::Ok
    }

    /// Start values, time 0, phase Instantiated; the log settings stay.
    pub fn reset(&mut self) -> Status {
        if let Err(status) = self.allowed("fmi2Reset", NOT_FATAL) {
            return status;
        }
        self.run = Run::default();
        self.phase = Instantiated;
        Status::Ok
    }

    /// FMU time: the start time plus the simulated time.
    pub fn time(&self) -> f64 {
        self.run.start_time + self.run.model.time()
    }

    pub fn terminated(&self) -> bool {
        self.run.terminated
    }

    /// The variables `refs` as values of the type `extract` accepts.
    pub fn get<T>(&self, function: &str, refs: &[u32], extract: fn(Value) -> Option<T>) -> Result<Vec<T>, Status> {
        self.allowed(function, READABLE)?;
        refs.iter()
            .map(|&r| {
                let variable = self.variable(function, r)?;
                let value = match variable.access {
                    Access::Real { get, .. } => Value::Real(get(&self.run.model.values)),
                    Access::Integer { get, .. } => Value::Integer(get(&self.run.model.values)),
                    Access::Boolean { get, .. } => Value::Boolean(get(&self.run.model.values)),
                    Access::String { get, .. } => Value::String(get(&self.run.model.values)),
                };
                extract(value)
                    .ok_or_else(|| self.error(&format!("{function}: {} is a {}", variable.name, variable.type_name())))
            })
            .collect()
    }

    /// Strings stay owned by the instance until its next fmi2GetString.
    pub fn get_strings(&mut self, refs: &[u32]) -> Result<&[CString], Status> {
        let strings = self.get("fmi2GetString", refs, |value| match value {
            // A NUL cannot be set through the C API, so none is inside.
            Value::String(s) => CString::new(s).ok(),
            _ => None,
        })?;
        self.returned_strings = strings;
        Ok(&self.returned_strings)
    }

    pub fn set<'a>(&mut self, function: &str, refs: &[u32], values: impl IntoIterator<Item = Value<'a>>) -> Status {
        if let Err(status) = self.allowed(function, SETTABLE) {
            return status;
        }
        for (&r, value) in refs.iter().zip(values) {
            if let Err(status) = self.variable(function, r).and_then(|v| self.set_one(function, v, value)) {
                return status;
            }
        }
        Status::Ok
    }

    fn variable(&self, function: &str, value_reference: u32) -> Result<&'static Variable, Status> {
        variables::by_value_reference(value_reference)
            .ok_or_else(|| self.error(&format!("{function}: no variable has value reference {value_reference}")))
    }

    fn set_one(&mut self, function: &str, variable: &Variable, value: Value) -> Result<(), Status> {
        let name = variable.name;
        match variable.causality {
            Causality::Output => return Err(self.error(&format!("{function}: {name} is an output"))),
            Causality::Parameter if self.phase == StepComplete => {
                return Err(self.error(&format!(
                    "{function}: {name} is a fixed parameter; it can be set only before fmi2ExitInitializationMode"
                )));
            }
            _ => {}
        }
        let number = match value {
            Value::Real(x) => Some(x),
            Value::Integer(i) => Some(f64::from(i)),
            _ => None,
        };
        if let Some(x) = number {
            // Written so that NaN fails the bounds too.
            let (min, max) = variable.range();
            if min.is_some_and(|min| !(x >= min)) || max.is_some_and(|max| !(x <= max)) {
                return Err(self.error(&format!(
                    "{function}: {name} = {x} is outside [{}, {}]",
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY)
                )));
            }
        }
        let values = &mut self.run.model.values;
        match (variable.access, value) {
            (Access::Real { set: Some(set), .. }, Value::Real(x)) => set(values, x),
            (Access::Integer { set: Some(set), .. }, Value::Integer(x)) => set(values, x),
            (Access::Boolean { set: Some(set), .. }, Value::Boolean(x)) => set(values, x),
            (Access::String { set: Some(set), .. }, Value::String(x)) => set(values, x),
            _ => return Err(self.error(&format!("{function}: {name} is a {}", variable.type_name()))),
        }
        Ok(())
    }

    /// First-order input derivatives for the coming step; higher orders are refused.
    pub fn set_input_derivatives(&mut self, refs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        const FUNCTION: &str = "fmi2SetRealInputDerivatives";
        if let Err(status) = self.allowed(FUNCTION, SETTABLE) {
            return status;
        }
        for ((&r, &order), &value) in refs.iter().zip(orders).zip(values) {
            let input = variables::VARIABLES
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .position(|v| v.value_reference == r);
            match input {
                None => return self.error(&format!("{FUNCTION}: value reference {r} is not an input")),
                Some(_) if order != 1 => return self.error(&format!(
                    "{FUNCTION}: derivative order {order} is not supported; inputs are interpolated linearly (order 1)"
                )),
                Some(i) => self.run.model.input_derivatives[i] = value,
            }
        }
        Status::Ok
    }

    /// Advances from `t` by `h`, the inputs held from their values at `t` (or ramped by their
    /// derivatives).
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(status) = self.allowed("fmi2DoStep", STEPPING) {
            return status;
        }
        let now = self.time();
        if !((t - now).abs() <= TIME_TOLERANCE * now.abs().max(1.0)) {
            return self.error(&format!("fmi2DoStep: currentCommunicationPoint = {t} s but the FMU is at {now} s"));
        }
        if !(h > 0.0 && h.is_finite()) {
            return self.error(&format!("fmi2DoStep: communicationStepSize = {h} must be > 0"));
        }
        if let Some(stop) = self.run.stop_time.filter(|stop| t + h - stop > TIME_TOLERANCE * stop.abs().max(1.0)) {
            return self.error(&format!("fmi2DoStep: the step to {} s passes stopTime = {stop} s", t + h));
        }
        let start_time = self.run.start_time;
        let (line, result) = self.run.model.step(t + h - start_time, start_time);
        self.debug(&line);
        match result {
            Ok(()) => self.write_snapshot_if_due(),
            Err(e) => {
                self.phase = StepFailed;
                self.run.terminated = true;
                self.log(
                    Status::Discard,
                    Category::StatusError,
                    &format!("fmi2DoStep: {e}; the simulation ends here (fmi2Terminated)"),
                );
                Status::Discard
            }
        }
    }

    /// Writes the particle snapshot when one is due; a failure is a warning.
    fn write_snapshot_if_due(&mut self) -> Status {
        match self.run.model.write_snapshot_if_due() {
            Ok(()) => Status::Ok,
            Err(reason) => {
                self.log(Status::Warning, Category::StatusWarning, &reason);
                Status::Warning
            }
        }
    }

    pub fn get_state(&self) -> Result<FmuState, Status> {
        self.allowed("fmi2GetFMUstate", INITIALIZED)?;
        let (run, values) = (&self.run, &self.run.model.values);
        Ok(FmuState {
            guid: GUID.to_owned(),
            scene: values.scene.to_toml_string(),
            vtk_folder: values.vtk_folder.clone(),
            inputs: values.inputs,
            start_time: run.start_time,
            stop_time: run.stop_time,
            snapshot: run.model.snapshot(),
        })
    }

    /// Puts a saved state back, rebuilding the simulation when it was saved with other
    /// parameters (a state deserialised into another instance).
    pub fn set_state(&mut self, state: &FmuState) -> Status {
        const FUNCTION: &str = "fmi2SetFMUstate";
        if let Err(status) = self.allowed(FUNCTION, INITIALIZED) {
            return status;
        }
        if let Err(reason) = self.run.model.restore(&state.scene, &state.vtk_folder, state.inputs, &state.snapshot) {
            return self.error(&format!("{FUNCTION}: {reason}"));
        }
        let run = &mut self.run;
        run.start_time = state.start_time;
        run.stop_time = state.stop_time;
        run.terminated = false;
        self.phase = StepComplete;
        Status::Ok
    }

    /// Logs why a function the FMU does not support was called, and returns fmi2Error.
    pub fn unsupported(&self, function: &str, reason: &str) -> Status {
        self.error(&format!("{function} is not supported: {reason}"))
    }

    /// Checks the phase for the fmi2Get*Status functions.
    pub fn status_query(&self, function: &str) -> Result<(), Status> {
        self.allowed(function, INITIALIZED)
    }

    /// Logs that a status kind is not available and returns fmi2Discard (FMI 2.0 sec. 4.2.3).
    pub fn status_unavailable(&self, function: &str, kind: i32) -> Status {
        self.log(
            Status::Discard,
            Category::StatusError,
            &format!("{function}: status kind {kind} is not available; steps are never asynchronous"),
        );
        Status::Discard
    }
}

fn check_request(request: &InstantiateRequest) -> Result<(), String> {
    if request.name.is_empty() {
        return Err("the instance name is empty".into());
    }
    if !request.co_simulation {
        return Err("SloshingTank is a Co-Simulation FMU; fmuType ModelExchange is not supported".into());
    }
    if request.guid != GUID {
        return Err(format!("GUID {:?} does not match this FMU's {GUID}", request.guid));
    }
    Ok(())
}

/// The folder of a `file:` resource URI: `file:///a/b`, `file:/a/b` or `file://localhost/a/b`,
/// percent-decoded.
pub fn resource_folder(uri: &str) -> Result<PathBuf, String> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| format!("{uri:?} is not a file: URI"))?;
    let path = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path.find('/').unwrap_or(authority_and_path.len());
            let (host, path) = authority_and_path.split_at(slash);
            if !(host.is_empty() || host == "localhost") {
                return Err(format!("{uri:?} names a remote host"));
            }
            path
        }
        None => rest,
    };
    let decoded = percent_encoding::percent_decode_str(path)
        .decode_utf8()
        .map_err(|_| format!("{uri:?} is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(decoded.as_ref()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations_of_every_spelling_give_the_folder() {
        assert_eq!(resource_folder("file:///tmp/a%20b/resources").unwrap(), PathBuf::from("/tmp/a b/resources"));
        assert_eq!(resource_folder("file:/tmp/x").unwrap(), PathBuf::from("/tmp/x"));
        assert_eq!(resource_folder("file://localhost/tmp/x").unwrap(), PathBuf::from("/tmp/x"));
        assert!(resource_folder("http://example.org/x").is_err());
        assert!(resource_folder("file://server/x").is_err());
    }
}
