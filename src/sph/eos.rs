//! Tait equation of state (docs/formulation.md eq. 22).

/// P = rho0 c0^2 / gamma [ (rho/rho0)^gamma - 1 ].
#[derive(Clone, Copy, Debug)]
pub struct Tait {
    pub rho0: f64,
    pub c0: f64,
    pub gamma: f64,
    b: f64,
}

impl Tait {
    pub const GAMMA: f64 = 7.0;

    pub fn new(rho0: f64, c0: f64) -> Self {
        let gamma = Self::GAMMA;
        Self { rho0, c0, gamma, b: rho0 * c0 * c0 / gamma }
    }

    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        self.b * ((rho / self.rho0).powi(7) - 1.0)
    }

    /// Inverse of eq. 22; pressures below the cavitation limit -B map to a vanishing density.
    #[inline]
    pub fn density(&self, p: f64) -> f64 {
        let ratio = (p / self.b + 1.0).max(f64::MIN_POSITIVE);
        self.rho0 * ratio.powf(1.0 / self.gamma)
    }

    /// Specific internal energy e(rho) with de/drho = P/rho^2 and e(rho0) = 0, so that kinetic,
    /// potential and internal energy add up to what the pressure forces conserve.
    pub fn internal_energy(&self, rho: f64) -> f64 {
        let g = self.gamma;
        let e = |r: f64| self.b * (r.powf(g - 1.0) / ((g - 1.0) * self.rho0.powf(g)) + 1.0 / r);
        e(rho) - e(self.rho0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn density_inverts_pressure_and_slope_is_c0_squared() {
        let eos = Tait::new(998.0, 20.0);
        for &p in &[-1000.0, 0.0, 50.0, 4000.0] {
            assert!((eos.pressure(eos.density(p)) - p).abs() < 1e-9 * eos.rho0 * 400.0);
        }
        let e = 1e-4;
        let slope = (eos.pressure(998.0 + e) - eos.pressure(998.0 - e)) / (2.0 * e);
        assert!((slope / 400.0 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn internal_energy_is_the_work_of_pressure() {
        let eos = Tait::new(998.0, 20.0);
        let rho = 1003.0;
        let e = 1e-3;
        let slope = (eos.internal_energy(rho + e) - eos.internal_energy(rho - e)) / (2.0 * e);
        assert!((slope / (eos.pressure(rho) / (rho * rho)) - 1.0).abs() < 1e-6);
        assert_eq!(eos.internal_energy(998.0), 0.0);
    }
}
