//! The FMU of this very build, zipped for a test as `slosh fmu` zips it. Shared, as a `#[path]`
//! module, by the tests that drive the packaged FMU (tests/fmu_import.rs, tests/coupling.rs).
//!
//! `slosh fmu` takes the `libslosh.so` beside its executable (target/<profile>/), which
//! `cargo test` does not put there: it builds the cdylib into target/<profile>/deps/, beside the
//! test's executable, and only `cargo build` copies it up.

use std::path::{Path, PathBuf};

/// The cdylib of this build: target/<profile>/deps/libslosh.so, built with this test, or else
/// target/<profile>/libslosh.so from `cargo build`.
pub fn fmu_library() -> PathBuf {
    let test_exe = std::env::current_exe().unwrap();
    let beside_test = test_exe.with_file_name("libslosh.so");
    let beside_slosh = Path::new(env!("CARGO_BIN_EXE_slosh")).with_file_name("libslosh.so");
    [&beside_test, &beside_slosh]
        .into_iter()
        .find(|p| p.is_file())
        .unwrap_or_else(|| {
            panic!(
                "no libslosh.so at {} or {}: run `cargo build --release` first",
                beside_test.display(),
                beside_slosh.display()
            )
        })
        .clone()
}

/// Zips SloshingTank.fmu into `folder` as `slosh fmu` does.
pub fn package_fmu(folder: &Path) -> PathBuf {
    let fmu = folder.join("SloshingTank.fmu");
    slosh::fmi::package::write_fmu(&fmu, &fmu_library()).unwrap();
    fmu
}
