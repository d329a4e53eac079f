//! The shear of an oscillating Stokes layer on a wall, as a body force on the liquid beside it
//! (docs/formulation.md eq. 76): the front and back walls of a 2D slice, which the slice does
//! not resolve.
//!
//! For a wall-parallel outer velocity U(t) the wall shear is tau_w = rho sqrt(nu / pi)
//! int U'(s) / sqrt(t - s) ds (Stokes' second problem; Landau & Lifshitz, Fluid Mechanics,
//! sec. 24). At one frequency omega it is rho sqrt(nu omega) U with a 45 degree phase lead,
//! tau_w = rho sqrt(nu omega / 2) (U + U' / omega): a friction in phase with the velocity and an
//! added mass in phase with the acceleration. Spread over a layer of liquid of thickness `b`
//! beside the wall, it is the acceleration -c (u + u' / omega), c = sqrt(nu omega / 2) / b.

use nalgebra::SVector;

/// The harmonic Stokes-layer law at the frequency `omega`, spread over liquid of thickness `b`
/// per wall: c = sqrt(nu omega / 2) / b.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StokesLayer {
    /// omega [rad/s], the frequency at which the law is exact.
    pub omega: f64,
    /// c [1/s], the friction rate on the velocity.
    pub coefficient: f64,
}

impl StokesLayer {
    /// Two walls `breadth` apart on either side of the liquid (the front and back walls of a
    /// 2D slice): each acts on half the breadth, c = (2 / B) sqrt(nu omega / 2).
    pub fn between_walls(nu: f64, omega: f64, breadth: f64) -> Self {
        Self { omega, coefficient: (0.5 * nu * omega).sqrt() / (0.5 * breadth) }
    }

    /// Eq. 76: the wall's acceleration a_w = -c (u + (a + a_w) / omega) of liquid with velocity
    /// `u` and acceleration `a` from every other term, solved for a_w so that the added mass
    /// takes the total acceleration: a_w = -c (u + a / omega) / (1 + c / omega).
    pub fn acceleration<const D: usize>(&self, u: &SVector<f64, D>, a: &SVector<f64, D>) -> SVector<f64, D> {
        let c_over_omega = self.coefficient / self.omega;
        -(u * self.coefficient + a * c_over_omega) / (1.0 + c_over_omega)
    }

    /// The first-mode damping ratio the law gives in a liquid all of which it acts on: the
    /// kinetic energy is half the mode's energy on average, so the energy decays at c and the
    /// amplitude at c / 2 (eq. 70's 1/B term for the two walls of a 2D slice).
    pub fn damping_ratio(&self) -> f64 {
        0.5 * self.coefficient / self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;
    use std::f64::consts::PI;

    /// Liquid sloshing u = U cos(omega t) between two walls: the law dissipates on average
    /// what two Stokes layers do, (rho / 2) sqrt(nu omega / 2) U^2 per wall area (Landau &
    /// Lifshitz sec. 24); the added-mass part, in phase with the acceleration, does no work
    /// over a period.
    #[test]
    fn mean_dissipation_is_that_of_two_stokes_layers() {
        let (nu, omega, breadth, amplitude) = (1e-6, 2.0 * PI * 10.0, 5e-3, 0.01);
        let law = StokesLayer::between_walls(nu, omega, breadth);
        let samples = 10_000;
        let mean_power: f64 = (0..samples)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / (omega * samples as f64);
                let u = Vector2::new(amplitude * (omega * t).cos(), 0.0);
                let a_total = Vector2::new(-amplitude * omega * (omega * t).sin(), 0.0);
                // the acceleration from the other terms that, with the wall's, gives a_total
                let a_rest = a_total + (u * law.coefficient + a_total * (law.coefficient / omega));
                u.dot(&law.acceleration(&u, &a_rest))
            })
            .sum::<f64>()
            / samples as f64;
        // per unit mass: two walls' (rho/2) sqrt(nu omega / 2) U^2 over rho B
        let expected = -2.0 * 0.5 * (0.5 * nu * omega).sqrt() * amplitude * amplitude / breadth;
        assert!((mean_power / expected - 1.0).abs() < 1e-9, "{mean_power} vs {expected}");
    }

    /// Eq. 70's side-wall term, sqrt(nu / (2 omega)) / B: 1.78 % in issue 13's 5 mm tank at 10 Hz.
    #[test]
    fn damping_ratio_is_eq_70s_side_wall_term() {
        let (nu, omega, breadth) = (1e-6, 2.0 * PI * 10.0, 5e-3);
        let zeta = StokesLayer::between_walls(nu, omega, breadth).damping_ratio();
        assert!((zeta - (nu / (2.0 * omega)).sqrt() / breadth).abs() < 1e-15);
        assert!((zeta - 0.0178).abs() < 1e-4, "{zeta}");
    }
}
