//! Continuum surface force (Brackbill et al. 1992), docs/formulation.md eqs. 25-36, and its
//! divergence form, eq. 40. Three gathers per liquid particle, run only when a CSF model is on:
//! normals and the surface flag, then the smoothed normal with the contact angle, then the
//! curvature and the acceleration. The solver sums the first gather's liquid part in its pair
//! walk, and the gather adds the walls and the images (`normals_from_liquid`). The second gather skips the particles with no surface particle in
//! reach (`mark_surface_cells`).
//!
//! Signs: with grad_i W_ij = F x_ij (F < 0), -sum_j grad_i W_ij V_j points out of the liquid, so
//! n_i (eq. 25) is the outward normal; eq. 33 is then +div n, which is +1/R on a convex 2D
//! droplet, and the force must be -sigma kappa n to pull it inward (eqs. 36 and 40 with the sign
//! that makes tests/surface_tension.rs pass; eq. 36 as printed has the opposite sign).
//!
//! The surface delta: the force per unit volume sigma kappa n delta_s must add up, across the
//! interface, to the pressure jump that the momentum equation's pressure term holds against it.
//! That term, -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad W_ij, gives a particle at a uniform
//! pressure P the outward push 2 P g_i / rho_i, with g_i = -sum_j grad W_ij V_j over the liquid
//! and the walls (the colour gradient; a wall is liquid to it, as to the pressure term), on every
//! particle within a kernel support of the surface, not on the surface particles alone. So the
//! surface particles carry n delta_s = 2 sum_j g_j W_ij V_j / sum_k W_jk V_k over those
//! particles j, each g_j shared among the surface particles k in its reach: the force summed
//! across the interface is then sigma kappa times what the pressure term sums to, P = sigma
//! kappa in equilibrium whatever the particle arrangement. (The renormalised normal of eq. 25
//! on the surface particles alone integrates to 0.8-0.9 across the interface, and less as the
//! surface layers pack closer.) The force keeps eq. 36's direction, the smoothed normal.
//!
//! Walls are liquid to eq. 25 too: a free surface meeting a wall has then no spurious normal
//! component into it, and the contact angle (eqs. 27-32) turns the normal from there. At a
//! 90 deg contact angle the liquid's images across the walls take the wall particles' place
//! in eq. 25 and the colour gradient, and join the sums of eqs. 26 and 33 (eq. 88, `mirror.rs`):
//! the wall particles above a contact line count as liquid, which tilts the normals there away
//! from the wall, where a liquid meeting a wall at 90 deg is symmetric about it. The surface
//! delta's shares stay the liquid's (`Smoothed::reach`). Within
//! the blending distance of eq. 31 the force loses its component along the wall normal, by the
//! weight alpha+: the wall carries that load, and pressing the contact line into a free-slip
//! wall only squeezes the liquid out along it (a film that spreads the droplet).

use crate::sph::contact_angle::{self, ContactAngle};
use crate::sph::kernel::WendlandC2;
use crate::sph::linalg;
use crate::sph::mirror::{Image, Mirrors};
use crate::sph::neighbours::CellGrid;
use crate::sph::renormalisation::SINGULAR_DETERMINANT;
use nalgebra::{SMatrix, SVector};

/// Which normal the force follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// Eq. 36: Shepard-smoothed normals, the contact angle at the walls.
    ContactAngle,
    /// Eq. 40: the renormalised normals as they are, no wall treatment.
    Divergence,
}

#[derive(Clone, Copy, Debug)]
pub struct Csf {
    pub form: Form,
    pub sigma: f64,
    pub threshold: f64,
    pub contact_angle: ContactAngle,
    /// The normals, the colour gradient and the curvature take the liquid's images across the
    /// walls in place of the wall particles (eq. 88): at a 90 deg contact angle.
    pub mirror_walls: bool,
}

impl Csf {
    /// The surface test: the smallest eigenvalue of B_i at or below the threshold.
    pub fn is_surface<const D: usize>(&self, normals: &Normals<D>) -> bool {
        normals.min_eigenvalue <= self.threshold
    }
}

/// What the first gather finds around liquid particle i.
#[derive(Clone, Copy, Debug)]
pub struct Normals<const D: usize> {
    /// Eq. 25, outward.
    pub normal: SVector<f64, D>,
    /// The colour gradient g_i over liquid and wall neighbours (module doc), outward.
    pub colour_gradient: SVector<f64, D>,
    /// Smallest eigenvalue of B_i over liquid and wall neighbours: a wall is not a free surface.
    pub min_eigenvalue: f64,
    pub wall: contact_angle::WallNormalSums<D>,
}

/// What the second gather gives a particle within a kernel support of a surface particle;
/// zero elsewhere.
#[derive(Clone, Copy, Debug)]
pub struct Smoothed<const D: usize> {
    /// lambda_i <= threshold: the particle enters the sums of eq. 33 and carries the force.
    pub surface: bool,
    /// sum_j W_ij V_j over the surface neighbours j (not their images across the walls): how
    /// the particle's share of the surface delta is split among them.
    pub reach: f64,
    /// Unit normal the force follows: eq. 26's direction (eq. 25's in the divergence form).
    pub direction: SVector<f64, D>,
    /// Unit normal the curvature is taken of: eq. 32's direction (eq. 25's in the divergence
    /// form); zero where no surface particle is in reach.
    pub curvature_normal: SVector<f64, D>,
}

impl<const D: usize> Default for Normals<D> {
    fn default() -> Self {
        Self {
            normal: SVector::zeros(),
            colour_gradient: SVector::zeros(),
            min_eigenvalue: 0.0,
            wall: contact_angle::WallNormalSums::default(),
        }
    }
}

impl<const D: usize> Default for Smoothed<D> {
    fn default() -> Self {
        Self { surface: false, reach: 0.0, direction: SVector::zeros(), curvature_normal: SVector::zeros() }
    }
}

/// Buffers of the three gathers, one entry per liquid particle.
#[derive(Clone, Debug, Default)]
pub struct Buffers<const D: usize> {
    pub normals: Vec<Normals<D>>,
    pub smoothed: Vec<Smoothed<D>>,
    /// One flag per grid cell: it holds a surface particle.
    pub surface_cells: Vec<bool>,
    pub acceleration: Vec<SVector<f64, D>>,
}

impl<const D: usize> Buffers<D> {
    pub fn new(n_fluid: usize) -> Self {
        Self {
            normals: vec![Normals::default(); n_fluid],
            smoothed: vec![Smoothed::default(); n_fluid],
            surface_cells: Vec::new(),
            acceleration: vec![SVector::zeros(); n_fluid],
        }
    }

    pub fn memory_bytes(&self) -> usize {
        self.normals.capacity() * size_of::<Normals<D>>()
            + self.smoothed.capacity() * size_of::<Smoothed<D>>()
            + self.surface_cells.capacity()
            + self.acceleration.capacity() * size_of::<SVector<f64, D>>()
    }
}

/// The particles the gathers read.
pub struct Neighbourhood<'a, const D: usize> {
    pub grid: &'a CellGrid<D>,
    pub kernel: &'a WendlandC2<D>,
    pub positions: &'a [SVector<f64, D>],
    pub mass: &'a [f64],
    pub density: &'a [f64],
    pub n_fluid: usize,
    /// The tank's walls as mirrors (eq. 88); None without walls or when the CSF does not
    /// mirror them.
    pub mirrors: Option<Mirrors<D>>,
}

impl<const D: usize> Neighbourhood<'_, D> {
    /// V_j = m_j (1 / rho_j), as the solver's neighbour record holds it.
    fn volume(&self, j: usize) -> f64 {
        self.mass[j] * (1.0 / self.density[j])
    }

    /// Calls `visit(j, x_ij, r, image)` for the images of the liquid particles j within reach of
    /// particle i, x_ij from i to j's image (eq. 88), when the walls are mirrors.
    fn for_each_image_neighbour(&self, i: usize, mut visit: impl FnMut(usize, SVector<f64, D>, f64, &Image<D>)) {
        let Some(mirrors) = self.mirrors else { return };
        mirrors.for_each_image(&self.positions[i], |image| {
            self.grid.for_each_fluid_neighbour(self.positions, &image.point, |j, x, r| {
                visit(j, image.reflect(&x), r, &image)
            });
        });
    }
}

/// The first gather's sums around liquid particle i over its liquid and wall neighbours j != i
/// (the liquid's from the solver's pair walk, `normals_from_liquid`).
#[derive(Clone, Copy, Debug)]
struct NormalSums<const D: usize> {
    b: SMatrix<f64, D, D>,
    colour_gradient: SVector<f64, D>,
    wall: contact_angle::WallNormalSums<D>,
}

impl<const D: usize> Default for NormalSums<D> {
    fn default() -> Self {
        Self { b: SMatrix::zeros(), colour_gradient: SVector::zeros(), wall: contact_angle::WallNormalSums::default() }
    }
}

impl<const D: usize> NormalSums<D> {
    /// Adds wall neighbour w at x_iw = x_i - x_w, |x_iw| = r, with grad W = F x_iw and V_w.
    #[inline]
    fn add_wall(&mut self, csf: &Csf, x_iw: &SVector<f64, D>, r: f64, gradient_factor: f64, v_w: f64) {
        let grad_v = x_iw * (gradient_factor * v_w);
        if csf.form == Form::ContactAngle {
            self.wall.add(&grad_v, r);
        }
        if !csf.mirror_walls {
            self.add_gradient(x_iw, &grad_v);
        }
    }

    #[inline]
    fn add_gradient(&mut self, x_ij: &SVector<f64, D>, grad_v: &SVector<f64, D>) {
        self.b -= x_ij * grad_v.transpose();
        self.colour_gradient -= grad_v;
    }

    /// Adds particle i's liquid images across the walls in their place (eq. 88), when the
    /// walls are mirrors.
    fn add_images(&mut self, nb: &Neighbourhood<D>, i: usize) {
        nb.for_each_image_neighbour(i, |j, x_ij, r, _| {
            self.add_gradient(&x_ij, &(x_ij * (nb.kernel.gradient_factor(r) * nb.volume(j))))
        });
    }

    /// Eq. 25 and the surface test from the sums.
    fn finish(&self) -> Normals<D> {
        let l = linalg::inverse(&self.b, SINGULAR_DETERMINANT).unwrap_or_else(SMatrix::identity);
        // eq. 25: n_i = -L_i sum_j grad W_ij V_j
        Normals {
            normal: l * self.colour_gradient,
            colour_gradient: self.colour_gradient,
            min_eigenvalue: linalg::min_eigenvalue_symmetric(&self.b),
            wall: self.wall,
        }
    }
}

/// The first gather with its liquid part given: B over the liquid neighbours (the
/// renormalisation's, eq. 21) and the colour gradient's sum over them, which the solver takes
/// from its pair walk (each liquid pair once, `liquid_colour`); the walls and the images added
/// here, eq. 25 from them.
#[inline(always)] // into the caller's instruction set (solver/instructions.rs)
pub fn normals_from_liquid<const D: usize>(
    csf: &Csf,
    nb: &Neighbourhood<D>,
    i: usize,
    liquid_b: &SMatrix<f64, D, D>,
    liquid_colour: &SVector<f64, D>,
) -> Normals<D> {
    let mut sums = NormalSums { b: *liquid_b, colour_gradient: *liquid_colour, wall: Default::default() };
    nb.grid.for_each_wall_neighbour(
        &nb.positions[i],
        #[inline(always)]
        |w, x_iw, r| sums.add_wall(csf, &x_iw, r, nb.kernel.gradient_factor(r), nb.volume(w)),
    );
    sums.add_images(nb, i);
    sums.finish()
}

/// Liquid neighbour j's term of particle i's colour gradient sum (eq. 25's -grad W V_j), with
/// x_ij and F of the pair: j's own is the same with -x_ij and V_i.
#[inline(always)]
pub fn liquid_colour<const D: usize>(x_ij: &SVector<f64, D>, gradient_factor: f64, v_j: f64) -> SVector<f64, D> {
    -(x_ij * (gradient_factor * v_j))
}

/// Marks the cells that hold a surface particle (`surface_cells`, one flag per cell of the
/// grid), so that the second gather skips the particles with none in reach.
pub fn mark_surface_cells<const D: usize>(
    csf: &Csf,
    grid: &CellGrid<D>,
    normals: &[Normals<D>],
    surface_cells: &mut Vec<bool>,
) {
    surface_cells.clear();
    surface_cells.resize(grid.n_cells(), false);
    for (i, n) in normals.iter().enumerate() {
        if csf.is_surface(n) {
            surface_cells[grid.cell_of(i)] = true;
        }
    }
}

/// Second gather: eq. 26 over the surface neighbours, then eqs. 27-32 near a wall; nothing
/// where no cell in reach holds a surface particle (`mark_surface_cells`).
#[inline(always)] // into the caller's instruction set (solver/instructions.rs)
pub fn smoothed<const D: usize>(
    csf: &Csf,
    nb: &Neighbourhood<D>,
    normals: &[Normals<D>],
    surface_cells: &[bool],
    i: usize,
) -> Smoothed<D> {
    let mut surface_in_reach = nb.grid.any_marked_in_reach(&nb.positions[i], surface_cells);
    if let Some(mirrors) = nb.mirrors {
        mirrors.for_each_image(&nb.positions[i], |image| {
            surface_in_reach |= nb.grid.any_marked_in_reach(&image.point, surface_cells)
        });
    }
    if !surface_in_reach {
        return Smoothed::default();
    }
    let is_surface = |j: usize| csf.is_surface(&normals[j]);
    let (mut sum, mut weight) = (SVector::<f64, D>::zeros(), 0.0);
    nb.grid.for_each_fluid_neighbour(
        nb.positions,
        &nb.positions[i],
        #[inline(always)]
        |j, _, r| {
            if is_surface(j) {
                let w = nb.kernel.value(r) * nb.volume(j);
                sum += normals[j].normal * w;
                weight += w;
            }
        },
    );
    // the surface delta's share (`reach`) is the liquid's alone; the normal takes the images too
    let reach = weight;
    nb.for_each_image_neighbour(i, |j, _, r, image| {
        if is_surface(j) {
            let w = nb.kernel.value(r) * nb.volume(j);
            sum += image.reflect(&normals[j].normal) * w;
            weight += w;
        }
    });
    if weight == 0.0 {
        return Smoothed::default();
    }
    let normal = match csf.form {
        Form::Divergence => normals[i].normal,
        // eq. 26: n~_i = sum_j n_j W_ij V_j / sum_j W_ij V_j (the seed's n_i is n_j)
        Form::ContactAngle => sum / weight,
    };
    let direction = normal.try_normalize(f64::MIN_POSITIVE).unwrap_or_else(SVector::zeros);
    let curvature_normal = match csf.form {
        Form::Divergence => direction,
        Form::ContactAngle => csf.contact_angle.prescribe(&direction, &normals[i].wall, nb.kernel.h()),
    };
    Smoothed { surface: is_surface(i), reach, direction, curvature_normal }
}

/// Third gather: eqs. 33-34 over the surface neighbours of a surface particle, its share of
/// the surface delta and the force of eq. 36 or 40, less its wall-normal part near a wall
/// (module doc); zero off the surface.
#[inline(always)] // into the caller's instruction set (solver/instructions.rs)
pub fn csf_acceleration<const D: usize>(
    csf: &Csf,
    nb: &Neighbourhood<D>,
    normals: &[Normals<D>],
    smoothed: &[Smoothed<D>],
    i: usize,
) -> SVector<f64, D> {
    let s_i = &smoothed[i];
    if !s_i.surface {
        return SVector::zeros();
    }
    let (mut kappa, mut shepard, mut delta) = (0.0, 0.0, SVector::<f64, D>::zeros());
    // eq. 33: kappa_i = sum_j V_j (n^_j - n^_i) . grad W_ij; eq. 34: L_i = sum_j V_j W_ij
    let curvature_terms = |j: usize, x_ij: &SVector<f64, D>, r: f64, n_j: &SVector<f64, D>| {
        let v_j = nb.volume(j);
        (v_j * (n_j - s_i.curvature_normal).dot(&(x_ij * nb.kernel.gradient_factor(r))), v_j * nb.kernel.value(r))
    };
    nb.grid.for_each_fluid_neighbour(
        nb.positions,
        &nb.positions[i],
        #[inline(always)]
        |j, x_ij, r| {
            let s_j = &smoothed[j];
            if s_j.surface {
                let (k, w) = curvature_terms(j, &x_ij, r, &s_j.curvature_normal);
                (kappa, shepard) = (kappa + k, shepard + w);
            }
            if s_j.reach > 0.0 {
                delta += normals[j].colour_gradient * (2.0 * nb.volume(j) * nb.kernel.value(r) / s_j.reach);
            }
        },
    );
    // and over the images of the surface (eq. 88)
    nb.for_each_image_neighbour(i, |j, x_ij, r, image| {
        let s_j = &smoothed[j];
        if s_j.surface {
            let (k, w) = curvature_terms(j, &x_ij, r, &image.reflect(&s_j.curvature_normal));
            (kappa, shepard) = (kappa + k, shepard + w);
        }
    });
    // eq. 36 / eq. 40: a_i = -(sigma / rho_i) kappa*_i n_i delta_s, kappa* = kappa / L (the sign
    // and n_i delta_s: module doc)
    let a = s_i.direction * (-csf.sigma / nb.density[i] * kappa / shepard * delta.dot(&s_i.direction));
    match csf.contact_angle.wall_normal(&normals[i].wall, nb.kernel.h()) {
        Some((alpha, n_w)) if csf.form == Form::ContactAngle => a - n_w * (alpha * a.dot(&n_w)),
        _ => a,
    }
}
