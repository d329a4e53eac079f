//! Files a run writes: the time-series CSV and ParaView particle snapshots (.vtp + .pvd).

use crate::run::diagnostics::Diagnostics;
use crate::solver::budget::Terms;
use crate::solver::frame::to_world;
use crate::solver::particles::{Kind, Particles};
use std::io::Write;
use std::path::Path;
use vtkio::model::{Attribute, Attributes, ByteOrder, DataArray, DataSet, PolyDataPiece, Version, VertexNumbers, Vtk};

/// Column names of timeseries.csv, in order (documented in the README).
pub fn csv_header(probes: usize) -> String {
    let mut cols: Vec<String> = ["time"].iter().map(|s| s.to_string()).collect();
    for name in [
        "force",
        "sloshing_force",
        "moment",
        "sloshing_moment",
        "force_instant",
        "sloshing_force_instant",
        "moment_instant",
        "sloshing_moment_instant",
    ] {
        cols.extend(["x", "y", "z"].iter().map(|a| format!("{name}_{a}")));
    }
    cols.extend(["fluid_mass", "kinetic_energy", "potential_energy"].iter().map(|s| s.to_string()));
    cols.extend((0..probes).map(|k| format!("probe_{k}")));
    cols.extend(
        [
            "max_velocity",
            "max_density_deviation",
            "fluid_particles",
            "dt",
            "dt_limit",
            "dt_cfl",
            "dt_force",
            "dt_viscous",
            "dt_capillary",
            "steps",
            "internal_energy",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    cols.extend(Terms::default().named().iter().map(|(name, _)| format!("work_{name}")));
    cols.push("budget_residual".into());
    cols.join(",")
}

pub fn csv_row(d: &Diagnostics) -> String {
    let mut cols: Vec<String> = vec![format!("{:e}", d.time)];
    let (mean, instant) = (&d.mean, &d.instant);
    for v in [
        mean.force,
        mean.sloshing_force,
        mean.moment,
        mean.sloshing_moment,
        instant.force,
        instant.sloshing_force,
        instant.moment,
        instant.sloshing_moment,
    ] {
        cols.extend(v.iter().map(|c| format!("{c:e}")));
    }
    cols.extend([d.fluid_mass, d.kinetic_energy, d.potential_energy].iter().map(|c| format!("{c:e}")));
    cols.extend(d.probes.iter().map(|c| format!("{c:e}")));
    cols.push(format!("{:e}", d.max_velocity));
    cols.push(format!("{:e}", d.max_density_deviation));
    cols.push(d.fluid_particles.to_string());
    cols.push(format!("{:e}", d.dt));
    cols.push(d.dt_limit.to_string());
    cols.extend([d.limits.cfl, d.limits.force, d.limits.viscous, d.limits.capillary].iter().map(|c| format!("{c:e}")));
    cols.push(d.steps.to_string());
    cols.push(format!("{:e}", d.internal_energy));
    cols.extend(d.work.named().iter().map(|(_, w)| format!("{w:e}")));
    cols.push(format!("{:e}", d.budget_residual));
    cols.join(",")
}

/// One snapshot as VTK PolyData: a vertex per particle with velocity, pressure, density and
/// kind (0 fluid, 1 wall).
pub fn write_vtp<const D: usize>(path: &Path, p: &Particles<D>) -> std::io::Result<()> {
    let n = p.len();
    let points: Vec<f64> =
        p.position.iter().flat_map(|x| to_world(x).into_iter().copied().collect::<Vec<_>>()).collect();
    let velocity: Vec<f64> = (0..n)
        .flat_map(|i| {
            let u = if p.kind(i) == Kind::Fluid { to_world(&p.velocity[i]) } else { nalgebra::Vector3::zeros() };
            [u.x, u.y, u.z]
        })
        .collect();
    let kind: Vec<i32> = (0..n).map(|i| if p.kind(i) == Kind::Fluid { 0 } else { 1 }).collect();
    let piece = PolyDataPiece {
        points: points.into(),
        verts: Some(VertexNumbers::XML { connectivity: (0..n as u64).collect(), offsets: (1..=n as u64).collect() }),
        lines: None,
        polys: None,
        strips: None,
        data: Attributes {
            point: vec![
                Attribute::DataArray(DataArray::vectors("velocity").with_data(velocity)),
                Attribute::DataArray(DataArray::scalars("pressure", 1).with_data(p.pressure.clone())),
                Attribute::DataArray(DataArray::scalars("density", 1).with_data(p.density.clone())),
                Attribute::DataArray(DataArray::scalars("kind", 1).with_data(kind)),
            ],
            cell: vec![],
        },
    };
    let vtk = Vtk {
        version: Version::new((1, 0)),
        title: "slosh particles".into(),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    vtk.export(path).map_err(|e| std::io::Error::other(format!("writing {}: {e}", path.display())))
}

/// The ParaView time collection of snapshots: (time, file name relative to the .pvd).
pub fn write_pvd(path: &Path, snapshots: &[(f64, String)]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, "<?xml version=\"1.0\"?>")?;
    writeln!(f, "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">")?;
    writeln!(f, "  <Collection>")?;
    for (t, file) in snapshots {
        writeln!(f, "    <DataSet timestep=\"{t:e}\" group=\"\" part=\"0\" file=\"{file}\"/>")?;
    }
    writeln!(f, "  </Collection>")?;
    writeln!(f, "</VTKFile>")?;
    f.flush()
}
