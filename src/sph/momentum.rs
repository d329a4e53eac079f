//! Momentum equation (docs/formulation.md eq. 16): the symmetric pressure gradient (eqs. 13-15).

/// Eq. 15 pair coefficient: -m_j (P_i/rho_i^2 + P_j/rho_j^2), from the pair's sum of P/rho^2
/// (the same from either side); times grad W gives du_i/dt.
#[inline]
pub fn pressure_coefficient(m_j: f64, p_over_rho2_sum: f64) -> f64 {
    -m_j * p_over_rho2_sum
}
