//! Zips `SloshingTank.fmu`: the model description, the shared library built next to the
//! `slosh` executable, and the documentation.

use super::{MODEL_IDENTIFIER, documentation, model_description};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    #[error(
        "cannot find the FMU library {0}: build it with `cargo build --release` (the cdylib is built next to the slosh executable)"
    )]
    MissingLibrary(PathBuf),
    #[error("cannot write {path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("cannot write {path}: {source}")]
    Zip { path: PathBuf, source: zip::result::ZipError },
}

/// The cdylib cargo builds beside the running executable (target/release/libslosh.so).
pub fn library_next_to_executable() -> Result<PathBuf, PackageError> {
    let exe = std::env::current_exe()
        .map_err(|source| PackageError::Io { path: PathBuf::from("the slosh executable"), source })?;
    let library = exe.with_file_name("libslosh.so");
    if library.is_file() { Ok(library) } else { Err(PackageError::MissingLibrary(library)) }
}

/// Writes the FMU archive at `out` with `library` as its linux64 binary.
pub fn write_fmu(out: &Path, library: &Path) -> Result<(), PackageError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PackageError::Io { path, source }
    };
    let zip_error = |source| PackageError::Zip { path: out.to_path_buf(), source };
    let binary = std::fs::read(library).map_err(io(library))?;
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(folder).map_err(io(folder))?;
    }
    let file = std::fs::File::create(out).map_err(io(out))?;
    let mut zip = zip::ZipWriter::new(file);
    let entries = [
        ("modelDescription.xml".to_owned(), model_description::model_description().into_bytes()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), binary),
        ("documentation/index.html".to_owned(), documentation::index_html().into_bytes()),
    ];
    for (name, bytes) in entries {
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        zip.start_file(name, options).map_err(zip_error)?;
        zip.write_all(&bytes).map_err(io(out))?;
    }
    zip.finish().map_err(zip_error)?;
    Ok(())
}
