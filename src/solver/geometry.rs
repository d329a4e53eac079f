//! Initial particle layout: the liquid lattice, the tank's wall layers and the initial state
//! (hydrostatic density, optional first-mode tilt).

use crate::scene::motion::Gravity;
use crate::scene::{Droplet, DropletShape, Motion, Scene};
use crate::solver::frame::{to_solver, vertical_axis};
use crate::solver::particles::Particles;
use crate::sph::eos::Tait;
use nalgebra::{SVector, Vector3};
use std::f64::consts::PI;

/// One lattice coordinate along an axis and whether it lies inside the tank.
#[derive(Clone, Copy)]
struct Coordinate {
    value: f64,
    inside: bool,
}

/// The tank's inner extent along each solver axis.
pub fn tank_extent<const D: usize>(scene: &Scene) -> SVector<f64, D> {
    SVector::<f64, D>::from_fn(|a, _| match (D, a) {
        (_, 0) => scene.tank.length,
        (3, 1) => scene.tank.width,
        _ => scene.tank.height,
    })
}

/// The unit normal out of the tank at a wall particle at `x`: along the axes on which it lies
/// outside the tank's inner box [0, extent] (diagonal at a corner).
pub fn wall_normal<const D: usize>(x: &SVector<f64, D>, extent: &SVector<f64, D>) -> SVector<f64, D> {
    let outside = x - x.sup(&SVector::zeros()).inf(extent);
    outside.try_normalize(0.0).unwrap_or_else(SVector::zeros)
}

/// Lattice spacing along each solver axis. Horizontal spacings divide the tank exactly; the
/// vertical one divides the fill depth exactly, so the liquid volume is the scene's.
pub fn spacing<const D: usize>(scene: &Scene) -> SVector<f64, D> {
    let dx = scene.numerics.dx;
    let divide = |extent: f64| extent / (extent / dx).round().max(1.0);
    let fill = scene.fill.height;
    SVector::<f64, D>::from_fn(|axis, _| match (D, axis) {
        (_, 0) => divide(scene.tank.length),
        (3, 1) => divide(scene.tank.width),
        _ if fill > 0.0 => divide(fill),
        _ => dx,
    })
}

fn axis_coordinates(extent: f64, step: f64, layers: usize, walls: bool) -> Vec<Coordinate> {
    let wall = |value| Coordinate { value, inside: false };
    let mut coords: Vec<Coordinate> = Vec::new();
    if walls {
        coords.extend((0..layers).rev().map(|k| wall(-(k as f64 + 0.5) * step)));
    }
    let inside = (0..).map(|k| (k as f64 + 0.5) * step).take_while(|&v| v < extent);
    coords.extend(inside.map(|value| Coordinate { value, inside: true }));
    if walls {
        coords.extend((0..layers).map(|k| wall(extent + (k as f64 + 0.5) * step)));
    }
    coords
}

/// Calls `visit(position, inside)` for every point of the product lattice.
fn for_each_point<const D: usize>(axes: &[Vec<Coordinate>], mut visit: impl FnMut(SVector<f64, D>, bool)) {
    let mut index = [0usize; D];
    loop {
        let position = SVector::<f64, D>::from_fn(|a, _| axes[a][index[a]].value);
        visit(position, (0..D).all(|a| axes[a][index[a]].inside));
        let mut a = 0;
        while a < D {
            index[a] += 1;
            if index[a] < axes[a].len() {
                break;
            }
            index[a] = 0;
            a += 1;
        }
        if a == D {
            return;
        }
    }
}

/// The slopes (dz/dx, dz/dy) of a free surface level under `gravity` given in tank axes,
/// -g_x / g_z and -g_y / g_z (a pitch theta gives tan theta along x); none without a downward
/// component.
pub fn level_slopes(gravity: &Vector3<f64>) -> [f64; 2] {
    if gravity.z < 0.0 { [-gravity.x / gravity.z, -gravity.y / gravity.z] } else { [0.0; 2] }
}

/// The free surface the liquid is built with, above the fill height at the lattice point `p`
/// (solver axes): eta = A cos(pi x / L) of a free-decay scene, and the plane through the tank's
/// centre line with `slopes` (`level_slopes`; the y slope in 3D only).
fn initial_elevation<const D: usize>(scene: &Scene, slopes: [f64; 2], p: &SVector<f64, D>) -> f64 {
    let mode = match scene.motion {
        Motion::FreeDecay { amplitude } => amplitude * (PI * p[0] / scene.tank.length).cos(),
        _ => 0.0,
    };
    if slopes == [0.0; 2] {
        return mode;
    }
    let across = if D == 3 { slopes[1] * (p[1] - 0.5 * scene.tank.width) } else { 0.0 };
    mode + slopes[0] * (p[0] - 0.5 * scene.tank.length) + across
}

/// Whether lattice point p (solver axes) lies strictly inside the droplet.
fn in_droplet<const D: usize>(droplet: &Droplet, p: &SVector<f64, D>) -> bool {
    let centre: SVector<f64, D> = to_solver(&Vector3::from(droplet.centre));
    let semi: SVector<f64, D> = to_solver(&Vector3::from(droplet.semi_axes));
    let d = (p - centre).component_div(&semi);
    match droplet.shape {
        DropletShape::Box => d.amax() < 1.0,
        DropletShape::Ellipsoid => d.norm_squared() < 1.0,
    }
}

/// Eq. 47: the height of liquid at mass coordinate `below` (its height at rho0) in a column
/// under gravity `g` whose surface is at mass coordinate `surface`, compressed as its weight
/// says: int_0^below rho0 / rho(rho0 g (surface - s)) ds, by Simpson's rule. Each particle's
/// volume m / rho is then the cell it fills, as after a gravity ramp.
fn compressed_height(eos: &Tait, g: f64, surface: f64, below: f64) -> f64 {
    const INTERVALS: usize = 16;
    let volume_ratio = |s: f64| eos.rho0 / eos.density(eos.rho0 * g * (surface - s));
    let step = below / INTERVALS as f64;
    let weight = |k: usize| match k {
        0 | INTERVALS => 1.0,
        k if k % 2 == 1 => 4.0,
        _ => 2.0,
    };
    (0..=INTERVALS).map(|k| weight(k) * volume_ratio(k as f64 * step)).sum::<f64>() * step / 3.0
}

/// The height of the still free surface, the layer compressed by its weight under full gravity
/// (eq. 47): below `fill.height` by half the floor's compression, 1/200 of it by the Mach rule.
pub fn still_level(scene: &Scene, eos: &Tait) -> f64 {
    let (fill, g) = (scene.fill.height, -scene.fluid.gravity[2]);
    compressed_height(eos, g.max(0.0), fill, fill)
}

/// Builds the particles of a scene: fluid at rest with hydrostatic density, compressed by its
/// weight (eq. 47), walls around it; its surface tilted by `slopes` (`level_slopes`, zero for a
/// surface level in the tank).
pub fn build<const D: usize>(scene: &Scene, eos: &Tait, slopes: [f64; 2]) -> Particles<D> {
    let step = spacing::<D>(scene);
    let layers = scene.resolve().wall_layers(step.min());
    let z = vertical_axis::<D>();
    let extents = tank_extent::<D>(scene);
    let axes: Vec<Vec<Coordinate>> = (0..D)
        .map(|a| axis_coordinates(extents[a], step[a], layers, scene.tank.walls && !(a == 0 && scene.tank.periodic_x)))
        .collect();
    let cell_volume = step.product();
    let fill = scene.fill.height;
    let column = scene.fill.column_length.unwrap_or(scene.tank.length);
    let g_vertical = Gravity::of(scene).at(0.0)[2];
    let rho0 = scene.fluid.density;

    let mut fluid: Vec<(SVector<f64, D>, f64, f64)> = Vec::new();
    let mut walls: Vec<SVector<f64, D>> = Vec::new();
    for_each_point::<D>(&axes, |p, inside| {
        if !inside {
            walls.push(p);
        } else if p[z] < fill && p[0] < column {
            // Stretch each column to the tilted surface; mass follows the stretched volume.
            let stretch = 1.0 + initial_elevation(scene, slopes, &p) / fill;
            let (surface, below) = (fill * stretch, p[z] * stretch);
            let mut q = p;
            q[z] = compressed_height(eos, -g_vertical, surface, below);
            let pressure = -rho0 * g_vertical * (surface - below);
            fluid.push((q, eos.density(pressure), rho0 * cell_volume * stretch));
        } else if scene.fill.droplet.as_ref().is_some_and(|d| in_droplet(d, &p)) {
            fluid.push((p, rho0, rho0 * cell_volume));
        }
    });

    let n_fluid = fluid.len();
    let n = n_fluid + walls.len();
    let mut particles = Particles {
        n_fluid,
        position: Vec::with_capacity(n),
        velocity: vec![SVector::zeros(); n_fluid],
        density: Vec::with_capacity(n),
        pressure: vec![0.0; n],
        mass: Vec::with_capacity(n),
    };
    for (p, rho, m) in fluid {
        particles.position.push(p);
        particles.density.push(rho);
        particles.mass.push(m);
    }
    for p in walls {
        particles.position.push(p);
        particles.density.push(rho0);
        particles.mass.push(rho0 * cell_volume);
    }
    for i in 0..n {
        particles.pressure[i] = eos.pressure(particles.density[i]);
    }
    particles
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn liquid_volume_and_wall_layers_match_the_scene() {
        let scene = Scene::default();
        let eos = Tait::new(998.0, 10.0);
        let p: Particles<2> = build(&scene, &eos, [0.0; 2]);
        let volume: f64 = p.fluid().map(|i| p.mass[i] / scene.fluid.density).sum();
        assert!((volume / (scene.tank.length * scene.fill.height) - 1.0).abs() < 1e-12);
        let min_x = p.walls().map(|i| p.position[i][0]).fold(f64::MAX, f64::min);
        let dx = spacing::<2>(&scene)[0];
        let depth = -min_x + 0.5 * dx;
        let support = crate::sph::kernel::support_radius(scene.resolve().smoothing_length);
        assert!(depth >= support - 1e-12 && depth < support + dx);
    }

    /// Built under a tilt, the layer keeps its mass, and its centre of mass is the tilted
    /// trapezoid's of formulation eq. 83, x_c = L/2 + s L^2 / (12 H) for the slope s = tan theta
    /// that a pitch gives (`level_slopes`), to the lattice's resolution (a column per dx).
    #[test]
    fn a_tilted_build_is_the_trapezoid_level_in_the_world() {
        let scene = Scene::default();
        let eos = Tait::new(998.0, 10.0);
        let theta = 5f64.to_radians();
        let slopes = level_slopes(&Vector3::new(9.81 * theta.sin(), 0.0, -9.81 * theta.cos()));
        assert!((slopes[0] - theta.tan()).abs() < 1e-15 && slopes[1] == 0.0);
        let mass_and_centre = |p: &Particles<2>| {
            let m: f64 = p.fluid().map(|i| p.mass[i]).sum();
            (m, p.fluid().map(|i| p.mass[i] * p.position[i][0]).sum::<f64>() / m)
        };
        let (level, tilted) = (build::<2>(&scene, &eos, [0.0; 2]), build::<2>(&scene, &eos, slopes));
        let ((m0, x0), (m1, x1)) = (mass_and_centre(&level), mass_and_centre(&tilted));
        let (l, h) = (scene.tank.length, scene.fill.height);
        let expected = slopes[0] * l * l / (12.0 * h);
        assert!((m1 / m0 - 1.0).abs() < 1e-12, "mass {m1} against {m0}");
        assert!(((x1 - x0) / expected - 1.0).abs() < 0.01, "centre shift {} against {expected}", x1 - x0);
    }

    /// Tait's liquid compressed by its weight: a column of mass height H stands at
    /// int_0^H (1 + rho0 g (H - s) / B)^(-1/7) ds, in closed form; c0 by the Mach rule
    /// (10 sqrt(g H)). Simpson's error bound over 16 intervals, (1/16)^4 max|f''''| H / 180, is
    /// 2e-12 of the height here.
    #[test]
    fn columns_are_compressed_by_their_weight() {
        let (g, height): (f64, f64) = (9.81, 0.1);
        let c0 = 10.0 * (g * height).sqrt();
        let eos = Tait::new(998.0, c0);
        let b = 998.0 * c0 * c0 / 7.0;
        let top = |p: f64| (1.0 + p / b).powf(6.0 / 7.0);
        let exact = b / (998.0 * g) * 7.0 / 6.0 * (top(998.0 * g * height) - top(0.0));
        let simpson = compressed_height(&eos, g, height, height);
        assert!((simpson / exact - 1.0).abs() < 1e-11, "{simpson} against {exact}");
        assert!(simpson < 0.996 * height, "the column shortens by half its floor's compression, 1/100");
    }
}
