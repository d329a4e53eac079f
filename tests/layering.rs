//! The layers of src/ import one way (README, Layout): sph <- scene <- solver <- run <- fmi and
//! the command line; cosim and studies on top; nothing imports studies; the SPH terms use no
//! crate beyond nalgebra and serde. This test reads every `crate::` and `slosh::` path in src/
//! and fails on one that points against that direction.

use std::path::{Path, PathBuf};

/// The layers from the bottom up, and the command line beside the FMI layer.
const LAYERS: [&str; 8] = ["sph", "scene", "solver", "run", "fmi", "cli", "cosim", "studies"];

/// What a layer may import: itself and the layers below it in `LAYERS`; studies only itself.
fn may_import(from: &str, to: &str) -> bool {
    let rank = |layer: &str| LAYERS.iter().position(|l| *l == layer).unwrap();
    if to == "studies" { from == "studies" } else { rank(to) <= rank(from) }
}

/// External crates the SPH terms may use.
const SPH_CRATES: [&str; 5] = ["nalgebra", "serde", "std", "crate", "super"];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The layer of a source file: its folder under src/, or `cli` for main.rs.
fn layer_of(src: &Path, file: &Path) -> Option<&'static str> {
    let relative = file.strip_prefix(src).unwrap();
    let first = relative.components().next()?.as_os_str().to_str()?;
    if first == "main.rs" {
        return Some("cli");
    }
    LAYERS.iter().copied().find(|l| *l == first)
}

/// Every layer named by a `crate::LAYER` or `slosh::LAYER` path in the text.
fn imported_layers(text: &str) -> Vec<&str> {
    let mut found = Vec::new();
    for prefix in ["crate::", "slosh::"] {
        for (at, _) in text.match_indices(prefix) {
            let rest = &text[at + prefix.len()..];
            let name: &str =
                &rest[..rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(rest.len())];
            if let Some(layer) = LAYERS.iter().copied().find(|l| *l == name) {
                found.push(layer);
            }
        }
    }
    found
}

/// Where the layering breaks, one line per offending path.
fn violations(src: &Path) -> Vec<String> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut broken = Vec::new();
    for file in files {
        let Some(from) = layer_of(src, &file) else { continue };
        let text = std::fs::read_to_string(&file).unwrap();
        for to in imported_layers(&text) {
            if !may_import(from, to) {
                broken.push(format!("{}: {from} imports {to}", file.display()));
            }
        }
        if from == "sph" {
            for line in text.lines().filter(|l| l.trim_start().starts_with("use ")) {
                let root = line.trim_start()[4..].split("::").next().unwrap().trim();
                if !SPH_CRATES.contains(&root) {
                    broken.push(format!("{}: the SPH terms use `{root}`", file.display()));
                }
            }
        }
    }
    broken
}

#[test]
fn layers_import_one_way() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let broken = violations(&src);
    assert!(broken.is_empty(), "imports against the layering:\n{}", broken.join("\n"));
}

/// The rule catches what it is for: a term that reaches up into the solver, a scene that uses a
/// study, the FMI layer reaching the importer.
#[test]
fn a_wrong_import_is_caught() {
    let dir = std::env::temp_dir().join(format!("slosh-layering-{}", std::process::id()));
    let write = |path: &str, text: &str| {
        let file = dir.join(path);
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(file, text).unwrap();
    };
    write("sph/eos.rs", "use crate::solver::state::State;\nuse rayon::prelude::*;\n");
    write("scene/mod.rs", "use crate::studies::reference;\nuse crate::sph::kernel;\n");
    write("fmi/instance.rs", "use crate::cosim::coupling;\nuse crate::run::simulation::Simulation;\n");
    let mut broken = violations(&dir);
    broken.sort();
    std::fs::remove_dir_all(&dir).unwrap();
    let endings: Vec<&str> = broken.iter().map(|b| b.rsplit(": ").next().unwrap()).collect();
    assert_eq!(
        endings,
        ["fmi imports cosim", "scene imports studies", "sph imports solver", "the SPH terms use `rayon`"],
        "{broken:?}"
    );
}
