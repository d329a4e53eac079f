//! Validation 6 (delta-SPH): on a regular lattice away from walls the renormalised diffusion
//! term of Antuono et al. (2010) vanishes for a linear density field and damps a bump. The same
//! renormalised gradient, taken of the velocity, is exact for a linear velocity field, so eq. 78's
//! reconstructed approach leaves a smooth incompressible strain undamped, and a compression and a
//! jump damped.

use nalgebra::{Matrix2, Vector2};
use slosh::scene::DensityDiffusion;
use slosh::sph::continuity;
use slosh::sph::eos::Tait;
use slosh::sph::kernel::WendlandC2;
use slosh::sph::renormalisation::{self, Renormalised, Sums};
use slosh::sph::viscosity;

const N: i64 = 25;
const DX: f64 = 1e-3;
const RHO0: f64 = 1000.0;
/// Low enough that the column's density departs from a linear profile: g H / c0^2 = 0.06 over
/// the lattice's height H.
const C0: f64 = 2.0;
const G: Vector2<f64> = Vector2::new(0.0, -9.81);

fn water() -> Tait {
    Tait::new(RHO0, C0)
}

/// The density at `depth` in a Tait liquid at rest under gravity: dp/dz = -rho g with
/// dp/drho = c0^2 (rho/rho0)^(gamma - 1) gives rho = rho0 (1 + (gamma - 1) g depth / c0^2)^(1/(gamma - 1)).
fn column_at_rest(depth: f64) -> f64 {
    let n = Tait::GAMMA - 1.0;
    RHO0 * (1.0 + n * 9.81 * depth / (C0 * C0)).powf(1.0 / n)
}

struct Lattice {
    x: Vec<Vector2<f64>>,
    rho: Vec<f64>,
    u: Vec<Vector2<f64>>,
    volume: f64,
    kernel: WendlandC2<2>,
}

fn lattice(density: impl Fn(&Vector2<f64>) -> f64) -> Lattice {
    flow(density, |_| Vector2::zeros())
}

fn flow(density: impl Fn(&Vector2<f64>) -> f64, velocity: impl Fn(&Vector2<f64>) -> Vector2<f64>) -> Lattice {
    let x: Vec<Vector2<f64>> = (0..N * N).map(|k| Vector2::new((k % N) as f64 * DX, (k / N) as f64 * DX)).collect();
    let rho = x.iter().map(&density).collect();
    let u = x.iter().map(&velocity).collect();
    Lattice { x, rho, u, volume: DX * DX, kernel: WendlandC2::new(2.0 * DX) }
}

impl Lattice {
    fn neighbours(&self, i: usize) -> impl Iterator<Item = (usize, Vector2<f64>, f64)> + '_ {
        (0..self.x.len()).filter(move |&j| j != i).filter_map(move |j| {
            let x_ij = self.x[i] - self.x[j];
            let r = x_ij.norm();
            (r < self.kernel.support()).then_some((j, x_ij, r))
        })
    }

    fn renormalised(&self, i: usize) -> Renormalised<2> {
        let mut sums = Sums::default();
        for (j, x_ij, r) in self.neighbours(i) {
            sums.add(&x_ij, self.kernel.gradient_factor(r), self.volume, self.rho[i], self.rho[j]);
        }
        renormalisation::finish(&sums)
    }

    /// The renormalised velocity gradient at particle i.
    fn velocity_gradient(&self, i: usize) -> Matrix2<f64> {
        let mut sums = Sums::default();
        for (j, x_ij, r) in self.neighbours(i) {
            let f = self.kernel.gradient_factor(r);
            sums.add(&x_ij, f, self.volume, self.rho[i], self.rho[j]);
            sums.add_velocity(&x_ij, f, self.volume, &(self.u[j] - self.u[i]));
        }
        renormalisation::velocity_gradient(&sums, &renormalisation::finish(&sums).l)
    }

    /// The density gradient that `mode` corrects for at particle k: the renormalised one, or
    /// the hydrostatic one under gravity (eq. 89).
    fn corrected_gradient(&self, k: usize, mode: DensityDiffusion) -> Vector2<f64> {
        match mode {
            DensityDiffusion::Hydrostatic => continuity::hydrostatic_gradient(&water(), self.rho[k], &G),
            _ => self.renormalised(k).density_gradient,
        }
    }

    /// D_i of eq. 19 at particle i.
    fn diffusion(&self, i: usize, mode: DensityDiffusion) -> f64 {
        let grad_i = self.corrected_gradient(i, mode);
        self.neighbours(i)
            .map(|(j, x_ij, r)| {
                let psi =
                    continuity::psi(mode, self.rho[i], self.rho[j], &grad_i, &self.corrected_gradient(j, mode), &x_ij);
                continuity::diffusion_pair(psi, self.kernel.gradient_factor(r), self.volume)
            })
            .sum()
    }

    /// Particles whose support and whose neighbours' supports lie inside the lattice.
    fn interior(&self) -> impl Iterator<Item = usize> + '_ {
        let margin = 2.0 * self.kernel.support();
        let extent = (N - 1) as f64 * DX;
        (0..self.x.len())
            .filter(move |&i| self.x[i].iter().all(|&c| c >= margin - 1e-12 && c <= extent - margin + 1e-12))
    }
}

#[test]
fn renormalised_diffusion_vanishes_for_a_linear_field() {
    let lat = lattice(|x| 1000.0 * (1.0 + 3.0 * x.x - 2.0 * x.y));
    let scale = 1000.0 * 3.0 * DX / (DX * DX);
    for i in lat.interior() {
        let d = lat.diffusion(i, DensityDiffusion::Renormalised);
        assert!(d.abs() < 1e-9 * scale, "D = {d} at {:?}", lat.x[i]);
        let g = lat.renormalised(i).density_gradient;
        assert!((g - Vector2::new(3000.0, -2000.0)).norm() < 1e-8 * 3000.0, "gradient {g:?}");
    }
    // At a truncated support (a free surface) the renormalised gradients stay exact, so the
    // renormalised term still vanishes; the plain form of Molteni & Colagrossi does not, which
    // is why it disturbs a hydrostatic column.
    let edge = (N / 2) as usize;
    let renormalised = lat.diffusion(edge, DensityDiffusion::Renormalised);
    let plain = lat.diffusion(edge, DensityDiffusion::Plain);
    assert!(renormalised.abs() < 1e-9 * scale, "renormalised D at the edge = {renormalised}");
    assert!(plain.abs() > 1e-3 * scale, "plain D at the edge = {plain}");
}

#[test]
fn hydrostatic_diffusion_vanishes_for_a_column_at_rest() {
    // The Tait column at rest, p = rho0 g (H - y), whose density is not linear in y (Fourtakas et
    // al. 2019 take it linear; eq. 89 takes the gradient at each particle's density).
    let height = (N - 1) as f64 * DX;
    let lat = lattice(|x| column_at_rest(height - x.y));
    let top = (N * N - N / 2 - 1) as usize;
    let plain = lat.diffusion(top, DensityDiffusion::Plain);
    // Every particle, the top rows' truncated supports (the free surface) and the bottom rows'
    // (beside a floor, where the diffusion has no wall neighbours) included. Eq. 89's gradients
    // leave a trapezoid's third-order remainder: at most 7e-5 of the plain term at the surface
    // (measured). The gradient taken at rho0 for every particle, as Fourtakas et al. linearise
    // it, leaves 0.22 of it at the bottom row.
    for i in 0..lat.x.len() {
        let d = lat.diffusion(i, DensityDiffusion::Hydrostatic);
        assert!(d.abs() < 1e-3 * plain.abs(), "D = {d} at {:?} against the plain {plain}", lat.x[i]);
    }
}

#[test]
fn diffusion_damps_a_density_bump() {
    let centre = Vector2::new(12.0 * DX, 12.0 * DX);
    let lat = lattice(|x| 1000.0 + 5.0 * (-(x - centre).norm_squared() / (3.0 * DX).powi(2)).exp());
    let interior: Vec<usize> = lat.interior().collect();
    let peak = interior.iter().copied().find(|&i| (lat.x[i] - centre).norm() < 1e-12).unwrap();
    for mode in [DensityDiffusion::Renormalised, DensityDiffusion::Plain, DensityDiffusion::Hydrostatic] {
        assert!(lat.diffusion(peak, mode) < 0.0, "{mode:?} must lower the peak");
        let variance_rate: f64 = interior.iter().map(|&i| (lat.rho[i] - 1000.0) * lat.diffusion(i, mode)).sum();
        assert!(variance_rate < 0.0, "{mode:?} must shrink the bump's variance");
    }
}

/// Eq. 78's approach of pair (i, j).
fn reconstructed_approach(lat: &Lattice, i: usize, j: usize) -> (f64, f64) {
    let x_ij = lat.x[i] - lat.x[j];
    let strain = |k: usize| x_ij.dot(&(viscosity::divergence_free_part(&lat.velocity_gradient(k)) * x_ij));
    let approach = (lat.u[i] - lat.u[j]).dot(&x_ij);
    (approach, viscosity::reconstructed_approach(approach, strain(i), strain(j)))
}

#[test]
fn reconstructed_viscosity_leaves_a_linear_flow_undamped() {
    // A pure strain with a rotation: half the pairs approach, and eq. 17 damps them all.
    let gradient = Matrix2::new(2.0, 0.5, -1.5, -2.0);
    let lat = flow(|_| 1000.0, |x| gradient * x);
    let edge = (N / 2) as usize;
    let mut approaching = 0;
    for i in lat.interior().chain([edge]) {
        let g = lat.velocity_gradient(i);
        assert!((g - gradient).norm() < 1e-9 * gradient.norm(), "gradient {g:?} at {:?}", lat.x[i]);
        for (j, _, r) in lat.neighbours(i).filter(|&(j, _, _)| lat.interior().any(|k| k == j)) {
            let (approach, reconstructed) = reconstructed_approach(&lat, i, j);
            approaching += usize::from(approach < 0.0);
            assert!(reconstructed.min(0.0).abs() < 1e-9 * gradient.norm() * r * r, "pair ({i}, {j}): {reconstructed}");
        }
    }
    assert!(approaching > 0);
}

#[test]
fn reconstructed_viscosity_still_damps_compression() {
    // The same strain in a liquid that compresses uniformly: eq. 78 keeps the compression's
    // approach -c r^2 (the acoustic modes the artificial viscosity is there to damp).
    let compression = 0.7;
    let gradient = Matrix2::new(2.0, 0.5, -1.5, -2.0) - Matrix2::identity() * compression;
    let lat = flow(|_| 1000.0, |x| gradient * x);
    for i in lat.interior() {
        for (j, _, r) in lat.neighbours(i).filter(|&(j, _, _)| lat.interior().any(|k| k == j)) {
            let (approach, reconstructed) = reconstructed_approach(&lat, i, j);
            let expected = approach.max(-compression * r * r);
            assert!(
                (reconstructed - expected).abs() < 1e-9 * gradient.norm() * r * r,
                "pair ({i}, {j}): {reconstructed}"
            );
        }
    }
}

#[test]
fn reconstructed_viscosity_keeps_most_of_a_jump() {
    // Two halves that collide obliquely: u jumps by (1, 1) m/s between two lattice rows.
    let (centre, jump) = (12.5 * DX, Vector2::new(1.0, 1.0));
    let lat = flow(|_| 1000.0, |x| if x.y > centre { -0.5 * jump } else { 0.5 * jump });
    let i = (12 * N + 12) as usize;
    let j = i + N as usize;
    let (approach, reconstructed) = reconstructed_approach(&lat, i, j);
    assert!(approach < 0.0);
    // the kernel-smoothed gradient spreads the jump over the support (2h = 4 dx), so the pair
    // across it keeps most of its approach (0.66 measured)
    let kept = reconstructed / approach;
    assert!(kept >= 0.5, "kept {kept} of the approach");
}
