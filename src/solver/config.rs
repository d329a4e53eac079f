//! The constants of a run, derived once from the scene and its resolved values.

use crate::scene::motion::Gravity;
use crate::scene::{
    ArtificialViscosity, Continuity, DensityDiffusion, LaminarOperator, Scene, SurfaceTensionModel, WallSlip,
};
use crate::solver::frame::{Hold, TankFrame, TankKinematics, to_solver, to_world};
use crate::solver::geometry;
use crate::solver::instructions::Instructions;
use crate::solver::settling;
use crate::solver::state::{Frozen, Rigid};
use crate::sph::contact_angle::ContactAngle;
use crate::sph::eos::Tait;
use crate::sph::kernel::WendlandC2;
use crate::sph::mirror::Mirrors;
use crate::sph::newmark::Newmark;
use crate::sph::pairwise_force::Pairwise;
use crate::sph::stokes_layer::StokesLayer;
use crate::sph::surface_tension::{Csf, Form};
use crate::sph::timestep::Factors;
use nalgebra::{SVector, Vector3};

/// Constants of a run, derived once from the scene.
#[derive(Clone, Debug)]
pub struct Config<const D: usize> {
    pub kernel: WendlandC2<D>,
    pub eos: Tait,
    pub newmark: Newmark,
    pub factors: Factors,
    pub h: f64,
    pub dx: f64,
    pub nu: f64,
    pub alpha: f64,
    pub laminar_operator: LaminarOperator,
    pub delta: f64,
    pub density_diffusion: DensityDiffusion,
    pub pressure: bool,
    pub artificial_viscosity: bool,
    /// The artificial viscosity runs in its reconstructed form (eq. 78).
    pub reconstructed_viscosity: bool,
    pub laminar_viscosity: bool,
    pub body_force: bool,
    pub wall_slip: WallSlip,
    /// The Stokes-layer law of the side walls and the wall model (eqs. 76-77); None when
    /// neither runs.
    pub stokes_layer: Option<StokesLayer>,
    /// The friction rate of a 2D slice's front and back walls (eq. 76) [1/s]; 0 when off.
    pub side_wall_rate: f64,
    /// The axes whose walls the wall model stands for (eq. 77); none when it is off.
    pub modelled_walls: [bool; D],
    pub gravity: Gravity,
    pub fixed_dt: Option<f64>,
    pub max_density_deviation: f64,
    /// The smallest step a stability limit may ask for [s].
    pub min_dt: f64,
    pub tank_extent: SVector<f64, D>,
    /// Whether the tank has wall particles (false: a free droplet).
    pub walls: bool,
    /// Whether the liquid's images stand for the wall particles in continuity and momentum
    /// (eq. 90; `mirrors`).
    pub wall_images: bool,
    /// Eq. 91: the continuity's velocity divergence renormalised.
    pub renormalised_continuity: bool,
    pub periodic_x: Option<f64>,
    /// The CSF models (eqs. 25-36, 40); None when off.
    pub csf: Option<Csf>,
    /// The pairwise force (eq. 39); None when off.
    pub pairwise: Option<Pairwise>,
    /// sigma / rho0 of the surface-tension model that is on, for the capillary step limit.
    pub capillarity: Option<f64>,
    pub reference_point: Vector3<f64>,
    /// The hold of the settled start before t = 0 (eq. 80); None without one.
    pub settle: Option<Hold>,
    /// What holds the liquid while it settles (eq. 80); None when it runs free.
    pub hold: Option<Hold>,
    /// The instruction set the pair loops run on.
    pub instructions: Instructions,
}

impl<const D: usize> Config<D> {
    pub fn new(scene: &Scene) -> Self {
        let n = &scene.numerics;
        let resolved = scene.resolve();
        let (h, c0) = (resolved.smoothing_length, resolved.sound_speed);
        Self {
            kernel: WendlandC2::new(h),
            eos: Tait::new(scene.fluid.density, c0),
            newmark: Newmark { gamma: n.newmark_gamma, beta: n.newmark_beta },
            factors: Factors {
                cfl: n.cfl,
                force: n.force_factor,
                viscous: n.viscous_factor,
                capillary: n.capillary_factor,
            },
            h,
            dx: n.dx,
            nu: scene.fluid.viscosity,
            alpha: n.alpha,
            laminar_operator: n.laminar_operator,
            delta: n.delta,
            density_diffusion: if n.delta > 0.0 { n.density_diffusion } else { DensityDiffusion::Off },
            pressure: scene.physics.pressure,
            artificial_viscosity: scene.physics.artificial_viscosity && n.alpha > 0.0,
            reconstructed_viscosity: scene.physics.artificial_viscosity
                && n.alpha > 0.0
                && n.artificial_viscosity == ArtificialViscosity::Reconstructed,
            laminar_viscosity: resolved.laminar_viscosity,
            body_force: scene.physics.body_force,
            // the model replaces the resolved layer: free-slip walls, no laminar wall pairs
            wall_slip: if resolved.wall_model { WallSlip::FreeSlip } else { scene.physics.wall_slip },
            stokes_layer: (resolved.side_walls.is_some() || resolved.wall_model).then_some(resolved.stokes_layer),
            side_wall_rate: resolved.side_walls.unwrap_or(0.0),
            modelled_walls: std::array::from_fn(|axis| resolved.wall_model && !(axis == 0 && scene.tank.periodic_x)),
            gravity: Gravity::of(scene),
            fixed_dt: n.fixed_dt,
            max_density_deviation: n.max_density_deviation,
            min_dt: n.min_dt_fraction * n.cfl * h / c0,
            tank_extent: geometry::tank_extent(scene),
            walls: scene.tank.walls,
            wall_images: scene.physics.wall_images,
            renormalised_continuity: n.continuity == Continuity::Renormalised,
            periodic_x: scene.tank.periodic_x.then_some(scene.tank.length),
            csf: csf(scene, resolved.surface_tension),
            pairwise: resolved.pairwise,
            capillarity: Some(resolved.sigma_over_rho).filter(|&s| s > 0.0),
            reference_point: Vector3::from(scene.tank.reference_point),
            settle: settling::plan(scene, &resolved),
            hold: None,
            instructions: Instructions::choose(n.vector_code),
        }
    }

    /// Whether a pass needs the renormalisation's sums: the renormalised gradients (eqs. 20-21,
    /// 78), or B_i over the liquid and the colour gradient of the CSF's normals (eq. 25).
    pub fn renormalises(&self) -> bool {
        self.density_diffusion == DensityDiffusion::Renormalised || self.velocity_gradients() || self.csf.is_some()
    }

    /// Whether a pass needs each liquid particle's renormalised velocity gradient: eq. 78's
    /// reconstruction, or eq. 92's stress.
    pub fn velocity_gradients(&self) -> bool {
        self.reconstructed_viscosity || self.stress_viscosity()
    }

    /// Whether the laminar term runs as eq. 92, the viscous stress's divergence.
    pub fn stress_viscosity(&self) -> bool {
        self.laminar_viscosity && self.laminar_operator == LaminarOperator::Stress
    }

    /// The tank's plane walls as mirrors within the kernel's reach (eqs. 88, 90); a periodic
    /// axis has none.
    pub fn mirrors(&self) -> Mirrors<D> {
        Mirrors {
            extent: self.tank_extent,
            walled: std::array::from_fn(|axis| !(axis == 0 && self.periodic_x.is_some())),
            reach: self.kernel.support(),
        }
    }

    /// What the liquid `frozen` rigid would feel and give at time t (the rigid part of the
    /// sloshing loads, eqs. 66 and 82): g - a at its centre, and its moment about the pivot,
    /// m r_c x (g - a_p) - I dw/dt - w x (I w), in the solver's plane.
    pub fn rigid(&self, kinematics: &TankKinematics, t: f64, frozen: &Frozen) -> Rigid {
        let in_plane = |v: &Vector3<f64>| to_world(&to_solver::<D>(v));
        let gravity = in_plane(&kinematics.to_tank_axes(&self.gravity.at(t)));
        let arm = frozen.centre - self.reference_point;
        let acceleration = gravity - in_plane(&kinematics.point_acceleration(&arm));
        let mut moment = arm.cross(&(gravity - in_plane(&kinematics.acceleration))) * frozen.mass;
        if kinematics.rotates() {
            let (w, inertia) = (&kinematics.angular_velocity, &frozen.inertia);
            moment -= inertia * kinematics.angular_acceleration + w.cross(&(inertia * w));
        }
        Rigid { acceleration, moment }
    }

    /// The body forces of the tank frame at time t (none with `physics.body_force` off).
    pub fn frame(&self, kinematics: &TankKinematics, t: f64) -> TankFrame<D> {
        let gravity = if self.body_force { self.gravity.at(t) } else { Vector3::zeros() };
        let kinematics = if self.body_force { *kinematics } else { TankKinematics::default() };
        TankFrame::new(&gravity, &kinematics, &self.reference_point).held(self.hold, t)
    }
}

/// The CSF model of eqs. 25-36 or 40 when it is the running `model`.
fn csf(scene: &Scene, model: SurfaceTensionModel) -> Option<Csf> {
    let st = &scene.surface_tension;
    let form = match model {
        SurfaceTensionModel::Csf => Form::ContactAngle,
        SurfaceTensionModel::CsfDivergence => Form::Divergence,
        _ => return None,
    };
    let (dx, threshold) = (scene.numerics.dx, st.surface_threshold);
    Some(Csf {
        form,
        sigma: st.sigma,
        threshold,
        contact_angle: ContactAngle::new(st.contact_angle, dx),
        // eq. 88: a 90 deg contact angle makes a plane wall the liquid's mirror
        mirror_walls: form == Form::ContactAngle && st.contact_angle == 90.0,
    })
}
