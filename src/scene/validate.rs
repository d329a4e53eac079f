//! `Scene::validate`: every field against its range in `bounds`, and the rules that tie fields
//! together (resolution against the fill, memory, droplet in the tank, the capillary speed, the
//! motion).

use super::bounds;
use super::resolve::Resolved;
use super::{Axis, Continuity, Motion, Scene, SceneError, Switch};
use nalgebra::Vector3;

/// Upper bound of the solver's memory per particle, used to refuse scenes that cannot fit.
pub const BYTES_PER_PARTICLE_BOUND: usize = 1024;

fn invalid(field: &'static str, value: impl std::fmt::Display, rule: impl Into<String>) -> SceneError {
    SceneError::Invalid { field, value: value.to_string(), rule: rule.into() }
}

impl Scene {
    /// Refuses `field = v` unless it lies in the range `bounds` gives it.
    fn check(&self, field: &'static str, v: f64) -> Result<(), SceneError> {
        let bound = bounds::of(field).unwrap_or_else(|| panic!("bounds::BOUNDS has no entry for {field}"));
        let upper = bound.upper_value(self.tank.length, self.tank.height);
        if bound.admits(v, upper) { Ok(()) } else { Err(invalid(field, v, bound.rule(upper))) }
    }

    pub fn validate(&self) -> Result<(), SceneError> {
        self.check("dimension", self.dimension as f64)?;
        self.check("tank.length", self.tank.length)?;
        self.check("tank.width", self.tank.width)?;
        self.check("tank.height", self.tank.height)?;
        self.check("fill.height", self.fill.height)?;
        if self.tank.reference_point.iter().any(|x| !x.is_finite()) {
            return Err(invalid("tank.reference_point", format!("{:?}", self.tank.reference_point), "must be finite"));
        }
        if let Some(c) = self.fill.column_length {
            self.check("fill.column_length", c)?;
        }
        let f = &self.fluid;
        self.check("fluid.density", f.density)?;
        self.check("fluid.viscosity", f.viscosity)?;
        if let Some(c0) = f.sound_speed {
            self.check("fluid.sound_speed", c0)?;
        }
        self.check("fluid.expected_velocity", f.expected_velocity)?;
        self.check("fluid.mach_factor", f.mach_factor)?;
        if f.gravity.iter().any(|g| !g.is_finite()) {
            return Err(invalid("fluid.gravity", format!("{:?}", f.gravity), "must be finite"));
        }
        self.check("fluid.gravity_ramp_time", f.gravity_ramp_time)?;
        let resolved = self.resolve();
        let sound_speed = resolved.sound_speed;
        if !(sound_speed > 0.0) {
            return Err(invalid(
                "fluid.sound_speed",
                sound_speed,
                "is 0 by the Mach rule (no gravity and no expected_velocity): give fluid.sound_speed",
            ));
        }
        self.validate_numerics()?;
        self.validate_resolution(&resolved)?;
        self.validate_droplet()?;
        self.validate_surface_tension(&resolved)?;
        self.validate_motion()?;
        if self.dimension == 3 && self.physics.side_walls == Switch::On {
            return Err(invalid(
                "physics.side_walls",
                "true",
                "is for a 2D slice: a 3D tank has its side walls as particles (use \"auto\" or false)",
            ));
        }
        if self.physics.wall_images && (resolved.pairwise.is_some() || !self.tank.walls) {
            return Err(invalid(
                "physics.wall_images",
                "true",
                "needs the tank's walls and no pairwise force, whose walls pull the liquid as particles",
            ));
        }
        if self.numerics.continuity == Continuity::Renormalised && self.tank.walls && !self.physics.wall_images {
            return Err(invalid(
                "numerics.continuity",
                "\"renormalised\"",
                "needs the walls as the liquid's images (physics.wall_images): beside wall particles the walls' pressure, which no energy matches, feeds the sloshing mode (docs/validation.md 6f)",
            ));
        }
        if self.numerics.settle == Switch::On && !self.can_settle() {
            return Err(invalid(
                "numerics.settle",
                "true",
                "needs a layer alone in a walled tank under gravity on from t = 0 (no column, droplet or gravity ramp): it has no rest to settle to",
            ));
        }
        let o = &self.output;
        self.check("output.end_time", o.end_time)?;
        self.check("output.interval", o.interval)?;
        self.check("output.vtk_interval", o.vtk_interval)?;
        if let Some(probes) = &o.probes {
            for p in probes {
                if !(p[0] >= 0.0 && p[0] <= self.tank.length && p[1] >= 0.0 && p[1] <= self.tank.width) {
                    return Err(invalid(
                        "output.probes",
                        format!("{p:?}"),
                        format!("must lie in the tank, x in [0, {}], y in [0, {}]", self.tank.length, self.tank.width),
                    ));
                }
            }
        }
        Ok(())
    }

    fn validate_numerics(&self) -> Result<(), SceneError> {
        let n = &self.numerics;
        self.check("numerics.dx", n.dx)?;
        if let Some(dx) = self.preset_dx().filter(|&dx| dx != n.dx) {
            return Err(invalid(
                "numerics.dx",
                n.dx,
                format!(
                    "numerics.resolution = {} sets it to {dx:e} (Scene::apply_resolution); choose custom to set dx",
                    n.resolution.name()
                ),
            ));
        }
        self.check("numerics.h_over_dx", n.h_over_dx)?;
        self.check("numerics.cfl", n.cfl)?;
        self.check("numerics.force_factor", n.force_factor)?;
        self.check("numerics.viscous_factor", n.viscous_factor)?;
        self.check("numerics.capillary_factor", n.capillary_factor)?;
        if let Some(dt) = n.fixed_dt {
            self.check("numerics.fixed_dt", dt)?;
        }
        self.check("numerics.newmark_gamma", n.newmark_gamma)?;
        self.check("numerics.newmark_beta", n.newmark_beta)?;
        self.check("numerics.delta", n.delta)?;
        self.check("numerics.alpha", n.alpha)?;
        self.check("numerics.threads", n.threads as f64)?;
        self.check("numerics.max_density_deviation", n.max_density_deviation)?;
        self.check("numerics.min_dt_fraction", n.min_dt_fraction)
    }

    /// Enough particles across the fill and the tank, a periodic channel longer than three
    /// supports, and memory for the particles.
    fn validate_resolution(&self, resolved: &Resolved) -> Result<(), SceneError> {
        let dx = self.numerics.dx;
        let layers = self.fill.height / dx;
        if self.fill.height > 0.0 && layers < 3.5 {
            return Err(invalid(
                "numerics.dx",
                dx,
                format!(
                    "leaves {layers:.1} particles across the fill depth {} m; at least 4 are needed",
                    self.fill.height
                ),
            ));
        }
        for (field, extent) in [("tank.length", self.tank.length), ("tank.height", self.tank.height)] {
            if extent / dx < 3.5 {
                return Err(invalid(field, extent, format!("spans fewer than 4 particles of dx = {dx}")));
            }
        }
        if self.dimension == 3 && self.tank.width / dx < 3.5 {
            return Err(invalid("tank.width", self.tank.width, format!("spans fewer than 4 particles of dx = {dx}")));
        }
        let h = resolved.smoothing_length;
        if self.tank.periodic_x && self.tank.length < 6.0 * h {
            return Err(invalid(
                "tank.length",
                self.tank.length,
                format!("must be at least 3 kernel supports (6 h = {}) when tank.periodic_x is set", 6.0 * h),
            ));
        }
        let particles = self.estimated_particles(resolved);
        let memory = available_memory_bytes() as f64;
        if particles * BYTES_PER_PARTICLE_BOUND as f64 > memory {
            return Err(invalid(
                "numerics.dx",
                dx,
                format!(
                    "gives about {particles:.3e} particles, which need more than the {:.1} GiB of memory available",
                    memory / 2f64.powi(30)
                ),
            ));
        }
        Ok(())
    }

    /// Particle count the scene will create, fluid and wall together.
    fn estimated_particles(&self, resolved: &Resolved) -> f64 {
        let dx = self.numerics.dx;
        let layers = if self.tank.walls { resolved.wall_layers(dx) as f64 } else { 0.0 };
        let wall = if self.tank.periodic_x { 0.0 } else { 2.0 * layers };
        let along = |extent: f64, walls: f64| (extent / dx).round() + walls;
        let (nx, nz) = (along(self.tank.length, wall), along(self.tank.height, 2.0 * layers));
        if self.dimension == 3 { nx * along(self.tank.width, 2.0 * layers) * nz } else { nx * nz }
    }

    fn validate_droplet(&self) -> Result<(), SceneError> {
        let Some(d) = &self.fill.droplet else { return Ok(()) };
        if d.centre.iter().any(|c| !c.is_finite()) {
            return Err(invalid("fill.droplet.centre", format!("{:?}", d.centre), "must be finite"));
        }
        let extents = [self.tank.length, self.tank.width, self.tank.height];
        let axes: &[usize] = if self.dimension == 3 { &[0, 1, 2] } else { &[0, 2] };
        for &a in axes {
            let s = d.semi_axes[a];
            if !(s.is_finite() && s >= self.numerics.dx) {
                return Err(invalid(
                    "fill.droplet.semi_axes",
                    format!("{:?}", d.semi_axes),
                    format!("must be at least dx = {} along x, z (and y in 3D)", self.numerics.dx),
                ));
            }
            if !(d.centre[a] - s >= 0.0 && d.centre[a] + s <= extents[a]) {
                return Err(invalid(
                    "fill.droplet.centre",
                    format!("{:?}", d.centre),
                    format!(
                        "with fill.droplet.semi_axes {:?} must keep the droplet in the tank [0, {}] x [0, {}] x [0, {}]",
                        d.semi_axes, extents[0], extents[1], extents[2]
                    ),
                ));
            }
        }
        Ok(())
    }

    fn validate_surface_tension(&self, resolved: &Resolved) -> Result<(), SceneError> {
        let st = &self.surface_tension;
        self.check("surface_tension.sigma", st.sigma)?;
        self.check("surface_tension.contact_angle", st.contact_angle)?;
        self.check("surface_tension.surface_threshold", st.surface_threshold)?;
        if let Some(s) = st.fluid_strength {
            self.check("surface_tension.fluid_strength", s)?;
        }
        if let Some(s) = st.wall_strength {
            self.check("surface_tension.wall_strength", s)?;
        }
        // The weakly compressible liquid needs sound to outrun the waves it resolves, and the Mach
        // rule sizes c0 on gravity waves alone. A capillary wave of the kernel scale travels at
        // sqrt(2 pi sigma / (rho0 h)), the speed whose CFL step the capillary limit (Brackbill et
        // al. 1992) is: where it outruns the Mach rule's c0, the tank at rest makes up energy
        // (docs/stability.md, surface tension), so such a scene must give its sound speed.
        let capillary_speed = (2.0 * std::f64::consts::PI * resolved.sigma_over_rho / resolved.smoothing_length).sqrt();
        if self.fluid.sound_speed.is_none() && capillary_speed > resolved.sound_speed {
            return Err(invalid(
                "surface_tension.sigma",
                st.sigma,
                format!(
                    "sends capillary waves of the kernel scale at sqrt(2 pi sigma / (rho h)) = {capillary_speed:.4} m/s, faster than the Mach rule's sound speed c0 = {:.4} m/s (the capillary step limit below the CFL step): give fluid.sound_speed, at least {capillary_speed:.4} m/s",
                    resolved.sound_speed
                ),
            ));
        }
        Ok(())
    }

    fn validate_motion(&self) -> Result<(), SceneError> {
        match &self.motion {
            Motion::None => Ok(()),
            Motion::Harmonic { amplitude, frequency, direction, ramp_time } => {
                if !amplitude.is_finite() {
                    return Err(invalid("motion.amplitude", amplitude, "must be finite"));
                }
                if !(frequency.is_finite() && *frequency > 0.0) {
                    return Err(invalid("motion.frequency", frequency, "must be a finite number > 0"));
                }
                if !(Vector3::from(*direction).norm() > 0.0) {
                    return Err(invalid("motion.direction", format!("{direction:?}"), "must be a non-zero vector"));
                }
                if !(ramp_time.is_finite() && *ramp_time >= 0.0) {
                    return Err(invalid("motion.ramp_time", ramp_time, "must be >= 0"));
                }
                Ok(())
            }
            Motion::HarmonicRotation { amplitude, frequency, axis, ramp_time } => {
                if !amplitude.is_finite() {
                    return Err(invalid("motion.amplitude", amplitude, "must be finite (degrees)"));
                }
                if !(frequency.is_finite() && *frequency > 0.0) {
                    return Err(invalid("motion.frequency", frequency, "must be a finite number > 0"));
                }
                if !(ramp_time.is_finite() && *ramp_time >= 0.0) {
                    return Err(invalid("motion.ramp_time", ramp_time, "must be >= 0"));
                }
                if self.dimension == 2 && *axis != Axis::Y {
                    return Err(invalid(
                        "motion.axis",
                        format!("{axis:?}").to_lowercase(),
                        "must be y in 2D: the x-z slice turns about y only",
                    ));
                }
                Ok(())
            }
            Motion::Table { rows, .. } => {
                if rows.is_empty() {
                    return Err(invalid("motion.rows", "[]", "needs at least one row [t, a_x, a_y, a_z]"));
                }
                if let Some(row) = rows.iter().find(|r| r.len() != rows[0].len() || ![4, 13].contains(&r.len())) {
                    return Err(invalid(
                        "motion.rows",
                        format!("a row of {} columns", row.len()),
                        "every row needs [t, a_x, a_y, a_z] (4 columns) or those and the angles, angular velocity and angular acceleration, each x, y, z (13)",
                    ));
                }
                if rows.iter().flatten().any(|v| !v.is_finite()) {
                    return Err(invalid("motion.rows", "non-finite entry", "must be finite"));
                }
                if rows.windows(2).any(|w| w[1][0] <= w[0][0]) {
                    return Err(invalid("motion.rows", "times", "must increase strictly"));
                }
                Ok(())
            }
            Motion::FreeDecay { amplitude } => {
                let limit = 0.5 * self.fill.height.min(self.tank.height - self.fill.height);
                if !(amplitude.is_finite() && amplitude.abs() <= limit) {
                    return Err(invalid(
                        "motion.amplitude",
                        amplitude,
                        format!("must lie in [-{limit}, {limit}] (half the distance to the floor or lid)"),
                    ));
                }
                Ok(())
            }
        }
    }
}

/// Memory the operating system reports as available, or 16 GiB where it cannot be read.
fn available_memory_bytes() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
            let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
            Some(kib * 1024)
        })
        .unwrap_or(16 << 30)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::SurfaceTensionModel;

    #[test]
    fn the_walls_as_images_refuse_the_pairwise_force() {
        let mut scene = Scene::default();
        scene.physics.wall_images = true;
        assert!(scene.validate().is_ok());
        scene.surface_tension.model = SurfaceTensionModel::Pairwise;
        let error = scene.validate().unwrap_err().to_string();
        assert!(error.contains("physics.wall_images"), "{error}");
    }

    #[test]
    fn the_renormalised_continuity_asks_for_the_walls_as_images() {
        let mut scene = Scene::default();
        scene.numerics.continuity = Continuity::Renormalised;
        let error = scene.validate().unwrap_err().to_string();
        assert!(error.contains("numerics.continuity"), "{error}");
        scene.physics.wall_images = true;
        assert!(scene.validate().is_ok());
    }
}
