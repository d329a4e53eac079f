//! The shear of an oscillating Stokes layer on a wall, as a body force on the liquid beside it
//! (docs/formulation.md eqs. 76-77): the front and back walls of a 2D slice, which the slice
//! does not resolve, and the tank's walls where the layer is thinner than the particles.
//!
//! For a wall-parallel outer velocity U(t) the wall shear is tau_w = rho sqrt(nu / pi)
//! int U'(s) / sqrt(t - s) ds (Stokes' second problem; Landau & Lifshitz, Fluid Mechanics,
//! sec. 24). At one frequency omega it is rho sqrt(nu omega) U with a 45 degree phase lead,
//! tau_w = rho v (U + U' / omega), v = sqrt(nu omega / 2): a friction in phase with the velocity
//! and an added mass in phase with the acceleration. Spread over the liquid beside the wall it is
//! the acceleration -k (u + u' / omega) of a friction rate k [1/s].

use nalgebra::SVector;

/// The harmonic Stokes-layer law at the frequency `omega`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StokesLayer {
    /// omega [rad/s], the frequency at which the law is exact.
    pub omega: f64,
    /// v = sqrt(nu omega / 2) [m/s]: the wall shear over rho per unit slip velocity.
    pub shear_velocity: f64,
}

impl StokesLayer {
    pub fn new(nu: f64, omega: f64) -> Self {
        Self { omega, shear_velocity: (0.5 * nu * omega).sqrt() }
    }

    /// Eq. 76: two walls `breadth` apart, each acting on the half of the liquid beside it (the
    /// front and back walls of a 2D slice): k = 2 v / B on every velocity component.
    pub fn between_walls(&self, breadth: f64) -> f64 {
        2.0 * self.shear_velocity / breadth
    }

    /// Eq. 77: one wall on a particle `distance` from it, its shear spread over the liquid within
    /// two spacings, k = v (1 - d / (2 dx)) / dx: three quarters of it on the lattice layer at
    /// dx / 2 and a quarter on the one at 3 dx / 2, so that the layers take the whole shear.
    pub fn beside_wall(&self, distance: f64, dx: f64) -> f64 {
        self.shear_velocity * (1.0 - distance / (2.0 * dx)).max(0.0) / dx
    }

    /// The friction rate on each velocity component of a particle at `x` from the walls of the
    /// box [0, extent] on the axes in `walled`: a wall normal to axis a acts on the other
    /// components.
    pub fn in_box<const D: usize>(
        &self,
        x: &SVector<f64, D>,
        extent: &SVector<f64, D>,
        walled: &[bool; D],
        dx: f64,
    ) -> SVector<f64, D> {
        let mut rate = SVector::zeros();
        for axis in (0..D).filter(|&a| walled[a]) {
            let k = self.beside_wall(x[axis], dx) + self.beside_wall(extent[axis] - x[axis], dx);
            if k > 0.0 {
                rate += SVector::from_fn(|b, _| if b == axis { 0.0 } else { k });
            }
        }
        rate
    }

    /// Eqs. 76-77: the walls' acceleration a_w = -k (u + (a + a_w) / omega) of liquid with velocity
    /// `u` and acceleration `a` from every other term, per component with its rate k, solved for
    /// a_w so that the added mass takes the total acceleration:
    /// a_w = -k (u + a / omega) / (1 + k / omega).
    pub fn acceleration<const D: usize>(
        &self,
        rate: &SVector<f64, D>,
        u: &SVector<f64, D>,
        a: &SVector<f64, D>,
    ) -> SVector<f64, D> {
        SVector::from_fn(|b, _| {
            let k_over_omega = rate[b] / self.omega;
            -(rate[b] * u[b] + k_over_omega * a[b]) / (1.0 + k_over_omega)
        })
    }

    /// The first-mode damping ratio of a friction rate on all of the liquid: the kinetic energy
    /// is half the mode's energy on average, so the energy decays at k and the amplitude at k / 2.
    pub fn damping_ratio(&self, rate: f64) -> f64 {
        0.5 * rate / self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;
    use std::f64::consts::PI;

    fn ten_hertz() -> StokesLayer {
        StokesLayer::new(1e-6, 2.0 * PI * 10.0)
    }

    /// Liquid sloshing u = U cos(omega t) between two walls: the law dissipates on average
    /// what two Stokes layers do, (rho / 2) sqrt(nu omega / 2) U^2 per wall area (Landau &
    /// Lifshitz sec. 24); the added-mass part, in phase with the acceleration, does no work
    /// over a period.
    #[test]
    fn mean_dissipation_is_that_of_two_stokes_layers() {
        let (law, breadth, amplitude) = (ten_hertz(), 5e-3, 0.01);
        let omega = law.omega;
        let rate = Vector2::repeat(law.between_walls(breadth));
        let samples = 10_000;
        let mean_power: f64 = (0..samples)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / (omega * samples as f64);
                let u = Vector2::new(amplitude * (omega * t).cos(), 0.0);
                let a_total = Vector2::new(-amplitude * omega * (omega * t).sin(), 0.0);
                // the acceleration of the other terms that, with the walls', gives a_total
                let a_rest = a_total + rate.component_mul(&(u + a_total / omega));
                u.dot(&law.acceleration(&rate, &u, &a_rest))
            })
            .sum::<f64>()
            / samples as f64;
        // per unit mass: two walls' (rho/2) sqrt(nu omega / 2) U^2 over rho B
        let expected = -2.0 * 0.5 * law.shear_velocity * amplitude * amplitude / breadth;
        assert!((mean_power / expected - 1.0).abs() < 1e-9, "{mean_power} vs {expected}");
    }

    /// Eq. 70's side-wall term, sqrt(nu / (2 omega)) / B: 1.78 % in issue 13's 5 mm tank at 10 Hz.
    #[test]
    fn damping_ratio_is_eq_70s_side_wall_term() {
        let (law, breadth) = (ten_hertz(), 5e-3);
        let zeta = law.damping_ratio(law.between_walls(breadth));
        assert!((zeta - (1e-6 / (2.0 * law.omega)).sqrt() / breadth).abs() < 1e-15);
        assert!((zeta - 0.0178).abs() < 1e-4, "{zeta}");
    }

    /// The two lattice layers beside a wall, at dx / 2 and 3 dx / 2, take the whole wall shear:
    /// their rates times the spacing sum to v.
    #[test]
    fn the_first_two_layers_take_the_wall_shear() {
        let (law, dx) = (ten_hertz(), 2e-4);
        let sum = dx * (law.beside_wall(0.5 * dx, dx) + law.beside_wall(1.5 * dx, dx));
        assert!((sum / law.shear_velocity - 1.0).abs() < 1e-12);
        assert_eq!(law.beside_wall(2.0 * dx, dx), 0.0);
    }

    /// In a corner of the box both walls act, each on the component along it; an axis without
    /// walls (periodic) adds none.
    #[test]
    fn box_walls_act_along_themselves() {
        let (law, dx) = (ten_hertz(), 2e-4);
        let extent = Vector2::new(1e-2, 1e-2);
        let corner = Vector2::new(0.5 * dx, 0.5 * dx);
        let k = law.beside_wall(0.5 * dx, dx);
        assert_eq!(law.in_box(&corner, &extent, &[true, true], dx), Vector2::new(k, k));
        assert_eq!(law.in_box(&corner, &extent, &[false, true], dx), Vector2::new(k, 0.0));
        let middle = Vector2::new(5e-3, 5e-3);
        assert_eq!(law.in_box(&middle, &extent, &[true, true], dx), Vector2::zeros());
    }
}
