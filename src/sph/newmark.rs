//! Newmark time integration (docs/formulation.md eqs. 37-38) in explicit predictor-corrector form
//! (Hughes 1983, ch. 9): predict with the known acceleration, evaluate the forces at the
//! predicted state, correct with the new acceleration.
//!
//! The density is a displacement-like variable: like x for beta = 0, gamma = 1/2, it drifts over
//! the whole step with the predicted (mid-step) velocity, its rate taken at the mid-step
//! position. With the default gamma = 1/2, beta = 0 the scheme is velocity Verlet with the
//! density in the drift, which is second order and keeps acoustic modes undamped and bounded.

use nalgebra::SVector;

#[derive(Clone, Copy, Debug)]
pub struct Newmark {
    pub gamma: f64,
    pub beta: f64,
}

impl Newmark {
    /// u~ = u^n + (1 - gamma) dt a^n (eq. 37 without its unknown part).
    #[inline]
    pub fn predict_velocity<const D: usize>(
        &self,
        u: &SVector<f64, D>,
        a: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        u + a * ((1.0 - self.gamma) * dt)
    }

    /// x~ = x^n + dt u^n + (1/2 - beta) dt^2 a^n (eq. 38 without its unknown part).
    #[inline]
    pub fn predict_position<const D: usize>(
        &self,
        x: &SVector<f64, D>,
        u: &SVector<f64, D>,
        a: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        x + u * dt + a * ((0.5 - self.beta) * dt * dt)
    }

    /// The velocity at which velocity-dependent forces are evaluated: u^n + dt a^n, accurate
    /// to O(dt^2) so that viscous terms keep the scheme second order.
    #[inline]
    pub fn evaluation_velocity<const D: usize>(
        &self,
        u_predicted: &SVector<f64, D>,
        a: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        u_predicted + a * (self.gamma * dt)
    }

    /// u^{n+1} = u~ + gamma dt a^{n+1}.
    #[inline]
    pub fn correct_velocity<const D: usize>(
        &self,
        u_predicted: &SVector<f64, D>,
        a_new: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        u_predicted + a_new * (self.gamma * dt)
    }

    /// x^{n+1} = x~ + beta dt^2 a^{n+1}.
    #[inline]
    pub fn correct_position<const D: usize>(
        &self,
        x_predicted: &SVector<f64, D>,
        a_new: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        x_predicted + a_new * (self.beta * dt * dt)
    }

    /// Mid-step position for the density drift.
    #[inline]
    pub fn midpoint<const D: usize>(
        &self,
        x: &SVector<f64, D>,
        u_predicted: &SVector<f64, D>,
        dt: f64,
    ) -> SVector<f64, D> {
        x + u_predicted * (0.5 * dt)
    }

    /// rho^{n+1} = rho^n + dt [ (drho/dt)_mid + (3/2 D^n - 1/2 D^{n-1}) ]: the diffusive
    /// delta-SPH rate, known only at whole steps, is extrapolated to mid-step (Adams-Bashforth 2).
    #[inline]
    pub fn drift_density(&self, rho: f64, rate_mid: f64, diffusion: f64, diffusion_previous: f64, dt: f64) -> f64 {
        rho + dt * (rate_mid + 1.5 * diffusion - 0.5 * diffusion_previous)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    /// Harmonic oscillator x'' = -x: halving dt quarters the error.
    #[test]
    fn oscillator_converges_at_second_order() {
        let scheme = Newmark { gamma: 0.5, beta: 0.0 };
        let error = |dt: f64| {
            let (mut x, mut u) = (Vector1::new(1.0), Vector1::new(0.0));
            let mut a = -x;
            let steps = (5.0 / dt).round() as usize;
            for _ in 0..steps {
                let u_p = scheme.predict_velocity(&u, &a, dt);
                let x_p = scheme.predict_position(&x, &u, &a, dt);
                let a_new = -x_p;
                u = scheme.correct_velocity(&u_p, &a_new, dt);
                x = scheme.correct_position(&x_p, &a_new, dt);
                a = a_new;
            }
            (x[0] - 5f64.cos()).abs()
        };
        let ratio = error(0.02) / error(0.01);
        assert!((ratio - 4.0).abs() < 0.1, "ratio {ratio}");
    }
}
