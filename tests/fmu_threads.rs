//! An instance's worker threads have exited once fmi2FreeInstance returns, and the solver
//! starts no others (rayon's global pool would outlive every instance). Alone in its test
//! binary, so that no other test's threads are counted.

use slosh::fmi::GUID;
use slosh::fmi::c_types::*;
use slosh::fmi::exports::*;
use slosh::fmi::variables::VARIABLES;
use std::ffi::CString;
use std::ptr::null;

extern "C" fn ignore(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
    _: fmi2String,
) {
}

fn process_threads() -> usize {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    status.lines().find_map(|l| l.strip_prefix("Threads:")).unwrap().trim().parse().unwrap()
}

/// The thread count once it reaches `expected`, or after 2 s: a joined thread has finished, but
/// the kernel takes it off the process's list a moment later (seen on a loaded CI machine).
fn threads_settling_at(expected: usize) -> usize {
    let start = std::time::Instant::now();
    loop {
        let n = process_threads();
        if n == expected || start.elapsed() > std::time::Duration::from_secs(2) {
            return n;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
}

#[test]
fn freeing_instances_leaves_no_thread_behind() {
    type Fixed = extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    // SAFETY: on this platform's C convention a variadic call with one pointer after the format
    // reaches a function with that argument fixed.
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(ignore)
    };
    let functions = fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = CString::new(GUID).unwrap();
    let (dx, threads) = (
        VARIABLES.iter().find(|v| v.name == "numerics.dx").unwrap().value_reference,
        VARIABLES.iter().find(|v| v.name == "numerics.threads").unwrap().value_reference,
    );
    let before = process_threads();
    for _ in 0..3 {
        // SAFETY: valid strings, callbacks and one-element arrays; the instance is freed once.
        unsafe {
            let c = fmi2Instantiate(
                c"tank".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                &functions,
                fmi2False,
                fmi2False,
            );
            assert_eq!(fmi2SetReal(c, &dx, 1, &4e-4), fmi2OK);
            assert_eq!(fmi2SetInteger(c, &threads, 1, &3), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), fmi2OK);
            assert_eq!(process_threads(), before + 3, "the instance's own three workers");
            fmi2FreeInstance(c);
        }
        assert_eq!(threads_settling_at(before), before);
    }
}
