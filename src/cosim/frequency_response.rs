//! Stepped-sine frequency response of the structure carrying a tank (issue 4's sweep): at each
//! forcing frequency a fresh tank, the structure started from rest or on its own (bare, linear)
//! steady response, and the amplitude of the displacement at the forcing frequency fitted over
//! the run's settled part. The start decides the transient: on the bare steady response only
//! the tank's effect is transient, which suits a tank that changes the response little; from
//! rest the transient is as large as the response, which suits a damper that changes it much.

use crate::cosim::analysis;
use crate::cosim::coupling::{self, CoupledTank, CouplingError, Scheme};
use crate::cosim::oscillator::Oscillator;

/// One forcing frequency of a sweep.
#[derive(Debug)]
pub struct ResponsePoint {
    /// Omega [rad/s]
    pub angular_frequency: f64,
    /// Amplitude of x at Omega with the tank [m]; `None` if the run stopped.
    pub amplitude: Option<f64>,
    /// Amplitude of the bare linear structure's steady response [m].
    pub bare_amplitude: f64,
    /// Why the run stopped, if it did.
    pub stopped: Option<CouplingError>,
}

/// Settings shared by every frequency of a sweep.
#[derive(Clone, Copy, Debug)]
pub struct Sweep {
    /// Communication step [s].
    pub step: f64,
    pub end_time: f64,
    /// The amplitude is fitted over t >= settle_fraction * end_time.
    pub settle_fraction: f64,
    pub scheme: Scheme,
    /// Start on the bare structure's steady response (true) or from rest.
    pub start_on_steady_state: bool,
}

/// The response at each oscillator (one per forcing frequency, each with a harmonic forcing),
/// with a tank from `new_tank` for each.
pub fn sweep(
    oscillators: &[Oscillator],
    new_tank: &mut dyn FnMut() -> Result<Box<dyn CoupledTank>, CouplingError>,
    settings: &Sweep,
) -> Result<Vec<ResponsePoint>, CouplingError> {
    oscillators.iter().map(|oscillator| respond(oscillator, new_tank()?.as_mut(), settings)).collect()
}

fn respond(
    oscillator: &Oscillator,
    tank: &mut dyn CoupledTank,
    settings: &Sweep,
) -> Result<ResponsePoint, CouplingError> {
    let (angular_frequency, bare_amplitude, _) = oscillator
        .steady_response()
        .ok_or_else(|| CouplingError::Tank("a frequency sweep needs a harmonic forcing".into()))?;
    let (x0, v0) =
        if settings.start_on_steady_state { oscillator.steady_state(0.0).unwrap_or_default() } else { (0.0, 0.0) };
    let run = coupling::run(oscillator, tank, x0, v0, settings.step, settings.end_time, settings.scheme)?;
    let amplitude = match run.stopped {
        None => analysis::amplitude_at(
            &run.times(),
            &run.displacements(),
            angular_frequency,
            settings.settle_fraction * settings.end_time,
        ),
        Some(_) => None,
    };
    Ok(ResponsePoint { angular_frequency, amplitude, bare_amplitude, stopped: run.stopped })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::coupling::NoTank;
    use crate::cosim::oscillator::{Forcing, Structure};

    /// Without a tank the sweep is the bare structure's receptance, X / F0 =
    /// 1 / sqrt((K - M Omega^2)^2 + (C1 Omega)^2), to Newmark's error: started on the steady
    /// response there is no transient, and the phase lag (Omega h)^2 / 12 per radian leaves the
    /// fitted amplitude.
    #[test]
    fn the_bare_structure_sweeps_its_receptance() {
        let structure = Structure::seed();
        let omega_n = structure.natural_frequency();
        let oscillators: Vec<Oscillator> = [0.5, 0.9, 0.99, 1.0, 1.01, 1.2, 2.0]
            .iter()
            .map(|r| {
                Oscillator::new(structure, Forcing::HarmonicForce { amplitude: 0.01, angular_frequency: r * omega_n })
            })
            .collect();
        let settings = Sweep {
            step: 1e-4,
            end_time: 1.0,
            settle_fraction: 0.5,
            scheme: Scheme::Explicit,
            start_on_steady_state: true,
        };
        let points = sweep(&oscillators, &mut || Ok(Box::new(NoTank)), &settings).unwrap();
        for p in &points {
            let (k, m, c, w) = (structure.stiffness, structure.mass, structure.linear_damping, p.angular_frequency);
            let receptance = 1.0 / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
            let amplitude = p.amplitude.unwrap();
            assert!(
                (amplitude / (0.01 * receptance) - 1.0).abs() < 1e-3,
                "Omega {w}: amplitude {amplitude:e}, analytic {:e}",
                0.01 * receptance
            );
            assert!((p.bare_amplitude / (0.01 * receptance) - 1.0).abs() < 1e-12);
        }
    }
}
