//! Generalised wall boundary condition of Adami, Hu & Adams (2012, JCP 231): wall particles get a
//! pressure extrapolated from the liquid including the body-force term, the matching density, and
//! (no-slip) a velocity mirroring the liquid's for the viscous term: docs/formulation.md eqs. 48-49.

use crate::sph::eos::Tait;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
/// Whether the walls hold the liquid by no-slip (the laminar term sees their mirrored
/// velocity) or let it slide.
#[serde(rename_all = "kebab-case")]
pub enum WallSlip {
    NoSlip,
    FreeSlip,
}

/// Kernel-weighted sums over the liquid neighbours f of one wall particle w.
#[derive(Clone, Copy, Debug)]
pub struct WallSums<const D: usize> {
    weight: f64,
    pressure: f64,
    density_offset: SVector<f64, D>,
    velocity: SVector<f64, D>,
}

impl<const D: usize> Default for WallSums<D> {
    fn default() -> Self {
        Self { weight: 0.0, pressure: 0.0, density_offset: SVector::zeros(), velocity: SVector::zeros() }
    }
}

/// What a wall particle carries into the liquid's equations.
#[derive(Clone, Copy, Debug)]
pub struct WallState<const D: usize> {
    pub pressure: f64,
    pub density: f64,
    pub velocity: SVector<f64, D>,
}

impl<const D: usize> WallSums<D> {
    /// Adds liquid neighbour f; x_wf = x_w - x_f.
    #[inline]
    pub fn add(&mut self, w_wf: f64, p_f: f64, rho_f: f64, x_wf: &SVector<f64, D>, u_f: &SVector<f64, D>) {
        self.weight += w_wf;
        self.pressure += p_f * w_wf;
        self.density_offset += x_wf * (rho_f * w_wf);
        self.velocity += u_f * w_wf;
    }

    /// Eq. 49 (Adami et al. eq. 27): p_w = (sum p_f W + (g - a_w) . sum rho_f x_wf W) / sum W, where g - a_w is
    /// the body acceleration at the wall in the tank frame; eq. 48 (Adami eqs. 22-23): u_w = 2 u_wall - u~_w,
    /// with the wall at rest in the tank frame; a positive p_w is lowered by `-pressure_offset`
    /// (the pairwise force's cohesion the wall does not match, pairwise_force.rs), not below 0.
    /// A wall with no liquid nearby stays at p = 0.
    pub fn finish(
        &self,
        body_acceleration: &SVector<f64, D>,
        eos: &Tait,
        slip: WallSlip,
        pressure_offset: f64,
    ) -> WallState<D> {
        if self.weight <= 0.0 {
            return WallState { pressure: 0.0, density: eos.rho0, velocity: SVector::zeros() };
        }
        let extrapolated = (self.pressure + body_acceleration.dot(&self.density_offset)) / self.weight;
        // The offset (<= 0) takes back repulsion that the walls' weaker cohesion does not balance,
        // down to zero at most: a wall pulls through the pair force alone. Walls above the free
        // surface, where the liquid is barely compressed, pulled the contact line up and shook
        // the capillary tank at 0.2-0.8 m/s when the offset took them below zero.
        let pressure = if extrapolated > 0.0 { (extrapolated + pressure_offset).max(0.0) } else { extrapolated };
        let velocity = match slip {
            WallSlip::NoSlip => -self.velocity / self.weight,
            WallSlip::FreeSlip => SVector::zeros(),
        };
        WallState { pressure, density: eos.density(pressure), velocity }
    }
}
