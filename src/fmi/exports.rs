//! The C boundary: every FMI 2.0 common and Co-Simulation function, exported unmangled.
//!
//! Each function turns its C arguments into Rust values and calls the `Instance`. This is the
//! only module with `unsafe`; no panic leaves it (a panic becomes fmi2Fatal, or NULL from
//! fmi2Instantiate).

#![allow(non_snake_case)]

use super::c_types::*;
use super::fmu_state::FmuState;
use super::instance::{Instance, InstantiateRequest, LogSink, Status, Value};
use std::any::Any;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::null_mut;

fn to_c(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

fn panic_message(payload: &Box<dyn Any + Send>) -> String {
    match (payload.downcast_ref::<&str>(), payload.downcast_ref::<String>()) {
        (Some(s), _) => (*s).to_owned(),
        (_, Some(s)) => s.clone(),
        _ => "panic".to_owned(),
    }
}

/// Runs `body` on the instance behind `c`; a panic makes the instance fatal and returns
/// fmi2Fatal.
///
/// # Safety
/// `c` is NULL or a component returned by fmi2Instantiate and not yet freed, used by one
/// thread at a time (the importer's obligations, FMI 2.0 sec. 2.1.5).
unsafe fn with_instance(c: fmi2Component, function: &str, body: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: by this function's contract, a non-NULL `c` is a live, unaliased Instance.
    let Some(instance) = (unsafe { c.cast::<Instance>().as_mut() }) else {
        return fmi2Error;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(status) => to_c(status),
        Err(payload) => {
            instance.fail_fatally(function, &panic_message(&payload));
            fmi2Fatal
        }
    }
}

/// The importer's array of `n` elements.
///
/// # Safety
/// `ptr` points to `n` initialised elements that stay valid and unchanged during the call, or
/// `n` is 0.
unsafe fn array<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    match n {
        0 => Some(&[]),
        // SAFETY: non-NULL with n elements, by this function's contract.
        _ => (!ptr.is_null()).then(|| unsafe { std::slice::from_raw_parts(ptr, n) }),
    }
}

/// The importer's output array of `n` elements.
///
/// # Safety
/// `ptr` points to `n` writable elements not otherwise referenced during the call, or `n` is 0.
unsafe fn array_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    match n {
        0 => Some(&mut []),
        // SAFETY: non-NULL with n writable elements, by this function's contract.
        _ => (!ptr.is_null()).then(|| unsafe { std::slice::from_raw_parts_mut(ptr, n) }),
    }
}

/// A C string argument as Rust text; None for NULL or text that is not UTF-8.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string valid during the call.
unsafe fn text<'a>(s: fmi2String) -> Option<&'a str> {
    // SAFETY: NULL or NUL-terminated, by this function's contract.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_str().ok()).flatten()
}

/// A C string that holds `s`, with any NUL replaced so that it cannot be cut short.
fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

type Logger = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);

fn log_sink(logger: Logger, environment: fmi2ComponentEnvironment, instance_name: &str) -> LogSink {
    let name = c_string(instance_name);
    Box::new(move |status, category, message| {
        let (category, message) = (c_string(category), c_string(message));
        // SAFETY: the logger and its environment are the importer's, valid for the instance's
        // life (FMI 2.0 sec. 2.1.5); every string lives through the call, and the format "%s"
        // makes the logger read exactly the one string argument passed.
        unsafe {
            logger(environment, name.as_ptr(), to_c(status), category.as_ptr(), c"%s".as_ptr(), message.as_ptr())
        };
    })
}

/// Logs a NULL array argument.
fn null_argument(instance: &Instance, function: &str) -> Status {
    instance.error(&format!("{function}: an array argument is NULL"))
}

/// Returns a static string: nothing here can panic, so no catch_unwind is needed.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// Returns a static string: nothing here can panic.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0: every string is NULL or NUL-terminated; `functions` is NULL or points to the
/// importer's callbacks, which outlive the instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let instantiate = || {
        // SAFETY: `functions` is NULL or points to a valid callback struct, which is copied.
        let Some(callbacks) = (unsafe { functions.as_ref() }).copied() else {
            return null_mut();
        };
        let Some(logger) = callbacks.logger else {
            return null_mut();
        };
        // SAFETY: NULL or NUL-terminated strings, valid during the call; each is copied.
        let (name, guid, resources) = unsafe {
            (text(instance_name).unwrap_or_default(), text(guid).unwrap_or_default(), text(resource_location))
        };
        let sink = log_sink(logger, callbacks.componentEnvironment, name);
        let request = InstantiateRequest {
            name,
            co_simulation: fmu_type == fmi2CoSimulation,
            guid,
            resource_location: resources,
            logging_on: logging_on != fmi2False,
        };
        Instance::instantiate(request, sink).map_or(null_mut(), |instance| Box::into_raw(Box::new(instance)).cast())
    };
    catch_unwind(AssertUnwindSafe(instantiate)).unwrap_or(null_mut())
}

/// # Safety
/// `c` is NULL or a component of fmi2Instantiate, freed once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed only here, once.
    let instance = unsafe { Box::from_raw(c.cast::<Instance>()) };
    // Dropping joins the instance's worker threads; a panic there must not cross into C.
    let _ = catch_unwind(AssertUnwindSafe(|| drop(instance)));
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `categories` holds `n` C strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes `n` strings, NUL-terminated, valid during the call.
        let names: Option<Vec<&str>> =
            unsafe { array(categories, n).and_then(|a| a.iter().map(|&s| text(s)).collect()) };
        match names {
            Some(names) => instance.set_debug_logging(logging_on != fmi2False, &names),
            None => instance.error(&format!("{F}: a category is NULL or not UTF-8")),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe {
        with_instance(c, "fmi2SetupExperiment", |instance| {
            instance.setup_experiment(start_time, (stop_time_defined != fmi2False).then_some(stop_time))
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, "fmi2EnterInitializationMode", Instance::enter_initialization_mode) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, "fmi2ExitInitializationMode", Instance::exit_initialization_mode) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, "fmi2Terminate", Instance::terminate) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, "fmi2Reset", Instance::reset) }
}

/// Reads `nvr` variables into `value` as the type `extract` accepts.
///
/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
unsafe fn get_values<T: Copy>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    extract: fn(Value) -> Option<T>,
) -> fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 sec. 2.1.7).
        let (Some(refs), Some(out)) = (unsafe { array(vr, nvr) }, unsafe { array_mut(value, nvr) }) else {
            return null_argument(instance, function);
        };
        match instance.get(function, refs, extract) {
            Ok(values) => {
                out.copy_from_slice(&values);
                Status::Ok
            }
            Err(status) => status,
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, function, body) }
}

/// Sets `nvr` variables from `value`, each turned into a `Value` by `wrap`.
///
/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    wrap: fn(T) -> Value<'static>,
) -> fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 sec. 2.1.7).
        let (Some(refs), Some(values)) = (unsafe { array(vr, nvr) }, unsafe { array(value, nvr) }) else {
            return null_argument(instance, function);
        };
        instance.set(function, refs, values.iter().map(|&x| wrap(x)))
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, function, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_values' contract.
    unsafe {
        get_values(c, "fmi2GetReal", vr, nvr, value, |v| match v {
            Value::Real(x) => Some(x),
            _ => None,
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_values' contract.
    unsafe {
        get_values(c, "fmi2GetInteger", vr, nvr, value, |v| match v {
            Value::Integer(x) => Some(x),
            _ => None,
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_values' contract.
    unsafe {
        get_values(c, "fmi2GetBoolean", vr, nvr, value, |v| match v {
            Value::Boolean(b) => Some(if b { fmi2True } else { fmi2False }),
            _ => None,
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 sec. 2.1.7).
        let (Some(refs), Some(out)) = (unsafe { array(vr, nvr) }, unsafe { array_mut(value, nvr) }) else {
            return null_argument(instance, F);
        };
        match instance.get_strings(refs) {
            Ok(strings) => {
                // The strings stay owned by the instance until its next fmi2GetString.
                out.iter_mut().zip(strings).for_each(|(o, s)| *o = s.as_ptr());
                Status::Ok
            }
            Err(status) => status,
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's contract is set_values' contract.
    unsafe { set_values(c, "fmi2SetReal", vr, nvr, value, Value::Real) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's contract is set_values' contract.
    unsafe { set_values(c, "fmi2SetInteger", vr, nvr, value, Value::Integer) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract is set_values' contract.
    unsafe { set_values(c, "fmi2SetBoolean", vr, nvr, value, |b| Value::Boolean(b != fmi2False)) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `vr` and `value` hold `nvr` elements, the strings
/// NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 sec. 2.1.7).
        let (Some(refs), Some(values)) = (unsafe { array(vr, nvr) }, unsafe { array(value, nvr) }) else {
            return null_argument(instance, F);
        };
        // SAFETY: each string is NUL-terminated and valid during the call; the instance
        // copies what it keeps.
        let texts: Option<Vec<&str>> = values.iter().map(|&s| unsafe { text(s) }).collect();
        match texts {
            Some(texts) => instance.set(F, refs, texts.into_iter().map(Value::String)),
            None => instance.error(&format!("{F}: a value is NULL or not UTF-8")),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// Puts `state` where the importer keeps its FMU state: into the object `*slot` names, or a
/// new one.
///
/// # Safety
/// `slot` is valid for writes and `*slot` is NULL or a state of this FMU not yet freed.
unsafe fn store_state(slot: *mut fmi2FMUstate, state: FmuState) {
    // SAFETY: by this function's contract.
    unsafe {
        match (*slot).cast::<FmuState>().as_mut() {
            Some(existing) => *existing = state,
            None => *slot = Box::into_raw(Box::new(state)).cast(),
        }
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `state` is valid for writes, `*state` NULL or a state
/// of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    let body = |instance: &mut Instance| {
        if state.is_null() {
            return null_argument(instance, F);
        }
        match instance.get_state() {
            // SAFETY: `state` is non-NULL and, by the caller's contract, valid.
            Ok(saved) => {
                unsafe { store_state(state, saved) };
                Status::Ok
            }
            Err(status) => status,
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `state` is NULL or a state of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    let body = |instance: &mut Instance| {
        // SAFETY: NULL or a live FmuState made by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        match unsafe { state.cast::<FmuState>().as_ref() } {
            Some(saved) => instance.set_state(saved),
            None => null_argument(instance, F),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `state` is NULL or valid, `*state` NULL or a state of
/// this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let body = |_: &mut Instance| {
        // SAFETY: `state` is NULL or valid; a non-NULL `*state` came from Box::into_raw in
        // store_state and is freed here once, then cleared.
        unsafe {
            if let Some(slot) = state.as_mut().filter(|slot| !slot.is_null()) {
                drop(Box::from_raw(slot.cast::<FmuState>()));
                *slot = null_mut();
            }
        }
        Status::Ok
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, "fmi2FreeFMUstate", body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `state` a state of this FMU; `size` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    let body = |instance: &mut Instance| {
        // SAFETY: `state` is NULL or a live FmuState; `size` NULL or writable.
        match unsafe { (state.cast::<FmuState>().as_ref(), size.as_mut()) } {
            (Some(saved), Some(size)) => {
                *size = saved.to_bytes().len();
                Status::Ok
            }
            _ => null_argument(instance, F),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `state` a state of this FMU; `bytes` holds `size`
/// writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    let body = |instance: &mut Instance| {
        // SAFETY: `state` is NULL or a live FmuState; `bytes` holds `size` writable bytes.
        let (Some(saved), Some(out)) =
            (unsafe { (state.cast::<FmuState>().as_ref(), array_mut(bytes.cast::<u8>(), size)) })
        else {
            return null_argument(instance, F);
        };
        let serialised = saved.to_bytes();
        if serialised.len() != size {
            return instance.error(&format!(
                "{F}: size is {size} bytes, the state needs {} (fmi2SerializedFMUstateSize)",
                serialised.len()
            ));
        }
        out.copy_from_slice(&serialised);
        Status::Ok
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `bytes` holds `size` bytes; `state` is valid for
/// writes, `*state` NULL or a state of this FMU not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    let body = |instance: &mut Instance| {
        // SAFETY: `bytes` holds `size` readable bytes.
        let Some(input) = unsafe { array(bytes.cast::<u8>(), size) }.filter(|_| !state.is_null()) else {
            return null_argument(instance, F);
        };
        match FmuState::from_bytes(input) {
            // SAFETY: `state` is non-NULL and, by the caller's contract, valid.
            Ok(saved) => {
                unsafe { store_state(state, saved) };
                Status::Ok
            }
            Err(reason) => instance.error(&format!("{F}: {reason}")),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown_refs: *const fmi2ValueReference,
    _n_unknown: usize,
    _known_refs: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, |instance| instance.unsupported(F, "the FMU provides no directional derivatives")) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; the arrays hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    let body = |instance: &mut Instance| {
        // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 sec. 4.2.1).
        let (Some(refs), Some(orders), Some(values)) =
            (unsafe { (array(vr, nvr), array(order, nvr), array(value, nvr)) })
        else {
            return null_argument(instance, F);
        };
        instance.set_input_derivatives(refs, orders, values)
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, |instance| instance.unsupported(F, "maxOutputDerivativeOrder is 0")) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe {
        with_instance(c, "fmi2DoStep", |instance| {
            instance.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, F, |instance| instance.unsupported(F, "fmi2DoStep always completes before it returns")) }
}

/// A status query: `read` gives the value for the kinds it knows, None for the others.
///
/// # Safety
/// `c` is a component of fmi2Instantiate; `value` is NULL or valid for writes.
unsafe fn get_status<T>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    read: impl FnOnce(&Instance, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    let body = |instance: &mut Instance| {
        if let Err(status) = instance.status_query(function) {
            return status;
        }
        // SAFETY: `value` is NULL or valid for writes, by the caller's contract.
        let Some(out) = (unsafe { value.as_mut() }) else {
            return null_argument(instance, function);
        };
        match read(instance, kind) {
            Some(v) => {
                *out = v;
                Status::Ok
            }
            None => instance.status_unavailable(function, kind),
        }
    };
    // SAFETY: `c` is the importer's live component (with_instance's contract).
    unsafe { with_instance(c, function, body) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `value` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: the caller's contract is get_status' contract.
    unsafe { get_status(c, "fmi2GetStatus", kind, value, |_, _| None) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `value` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: the caller's contract is get_status' contract.
    unsafe {
        get_status(c, "fmi2GetRealStatus", kind, value, |instance, kind| {
            (kind == fmi2LastSuccessfulTime).then(|| instance.time())
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `value` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_status' contract.
    unsafe { get_status(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `value` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_status' contract.
    unsafe {
        get_status(c, "fmi2GetBooleanStatus", kind, value, |instance, kind| {
            (kind == fmi2Terminated).then(|| if instance.terminated() { fmi2True } else { fmi2False })
        })
    }
}

/// # Safety
/// `c` is a component of fmi2Instantiate; `value` valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the caller's contract is get_status' contract.
    unsafe { get_status(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}
