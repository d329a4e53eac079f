//! The `slosh` command line: every example scene runs, the time series has its documented
//! columns, VTK snapshots load back, and an invalid scene is refused with the field named.

use std::path::{Path, PathBuf};
use std::process::Command;

fn slosh() -> Command {
    Command::new(env!("CARGO_BIN_EXE_slosh"))
}

fn scenes() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("slosh-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn every_example_scene_runs_and_writes_its_time_series() {
    for scene in scenes() {
        let stem = scene.file_stem().unwrap().to_string_lossy().to_string();
        let out = out_dir(&stem);
        let status = slosh()
            .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "--end-time", "0"])
            .output()
            .unwrap();
        assert!(status.status.success(), "{stem}: {}", String::from_utf8_lossy(&status.stderr));
        let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header[..4], ["time", "force_x", "force_y", "force_z"], "{stem}");
        assert!(
            header.contains(&"probe_1")
                && header.contains(&"dt_limit")
                && header.contains(&"steps")
                && header.contains(&"work_artificial_viscosity")
                && header.last() == Some(&"budget_residual"),
            "{stem}"
        );
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(row.len(), header.len(), "{stem}");
        let stderr = String::from_utf8_lossy(&status.stderr);
        assert!(stderr.contains("c0 ="), "{stem}: the run logs its sound speed");
    }
}

#[test]
fn vtk_snapshots_and_their_collection_load_in_a_vtk_reader() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/table_motion.toml");
    let out = out_dir("vtk");
    let status = slosh()
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "--end-time", "0.02"])
        .output()
        .unwrap();
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let pvd = std::fs::read_to_string(out.join("particles.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet ").count(), 3, "snapshots at t = 0, 0.01, 0.02");
    let vtk = vtkio::Vtk::import(out.join("vtk/particles_000010.vtp")).expect("a valid .vtp");
    let vtkio::model::DataSet::PolyData { pieces, .. } = vtk.data else { panic!("PolyData expected") };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else { panic!("inline piece expected") };
    let names: Vec<String> = piece
        .data
        .point
        .iter()
        .map(|a| match a {
            vtkio::model::Attribute::DataArray(d) => d.name.clone(),
            vtkio::model::Attribute::Field { name, .. } => name.clone(),
        })
        .collect();
    assert_eq!(names, ["velocity", "pressure", "density", "kind"]);
}

#[test]
fn an_invalid_scene_is_refused_naming_the_field() {
    let dir = out_dir("invalid");
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("bad.toml");
    std::fs::write(&scene, "[tank]\nheight = 0.01\n[fill]\nheight = 0.02\n").unwrap();
    let status =
        slosh().args(["run", scene.to_str().unwrap(), "--out", dir.join("o").to_str().unwrap()]).output().unwrap();
    assert!(!status.status.success());
    let stderr = String::from_utf8_lossy(&status.stderr);
    assert!(stderr.contains("fill.height = 0.02: must lie in [0, 0.01]"), "{stderr}");
}

/// Issue 15, item 6: `slosh bench --save FILE` keeps a run, `--baseline FILE` prints each row's
/// speed-up against it (only against a row with the same warm-up), and a baseline that cannot
/// be read fails before any case runs.
#[test]
fn bench_saves_a_run_and_compares_a_later_one_with_it() {
    let out = out_dir("bench");
    std::fs::create_dir_all(&out).unwrap();
    let saved = out.join("baseline.toml");
    let quick = ["bench", "--only-2d", "--threads", "1", "--steps", "1", "--repeats", "1"];
    let first = slosh().args(quick).args(["--save", saved.to_str().unwrap()]).output().unwrap();
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let second = slosh().args(quick).args(["--baseline", saved.to_str().unwrap()]).output().unwrap();
    assert!(second.status.success(), "{}", String::from_utf8_lossy(&second.stderr));
    let table = String::from_utf8_lossy(&second.stdout);
    let header = table.lines().next().unwrap();
    assert!(header.ends_with("| speed-up vs baseline |"), "{header}");
    let row = table.lines().nth(2).unwrap();
    let ratio: f64 = row.trim_end_matches(" |").rsplit("| ").next().unwrap().parse().unwrap();
    assert!(ratio > 0.0 && ratio.is_finite(), "{row}");
    // timed after untimed steps, a row is not the lattice's of the baseline
    let warmed = slosh().args(quick).args(["--warm-up", "2", "--baseline", saved.to_str().unwrap()]).output().unwrap();
    assert!(warmed.status.success(), "{}", String::from_utf8_lossy(&warmed.stderr));
    let warmed_table = String::from_utf8_lossy(&warmed.stdout);
    let warmed_row = warmed_table.lines().nth(2).unwrap();
    assert!(warmed_row.ends_with("| not in the baseline |"), "{warmed_row}");
    let missing = slosh().args(quick).args(["--baseline", out.join("none.toml").to_str().unwrap()]).output().unwrap();
    assert!(!missing.status.success() && missing.stdout.is_empty());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("none.toml"));
    std::fs::remove_dir_all(&out).ok();
}
