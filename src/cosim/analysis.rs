//! Reading frequencies, damping and amplitudes off sampled time series.

/// Mean period between upward zero crossings of (v - mean), crossings linearly interpolated;
/// `None` with fewer than two crossings.
pub fn period_from_crossings(t: &[f64], v: &[f64]) -> Option<f64> {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let crossings: Vec<f64> = (1..v.len())
        .filter(|&k| v[k - 1] - mean < 0.0 && v[k] - mean >= 0.0)
        .map(|k| {
            let (a, b) = (v[k - 1] - mean, v[k] - mean);
            t[k - 1] + (t[k] - t[k - 1]) * (-a / (b - a))
        })
        .collect();
    (crossings.len() >= 2).then(|| (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64)
}

/// Least-squares fit of v(t) ~ sum_k c_k basis_k(t); returns the coefficients and the residual.
fn least_squares<const N: usize>(
    t: &[f64],
    v: &[f64],
    basis: impl Fn(f64) -> nalgebra::SVector<f64, N>,
) -> Option<(nalgebra::SVector<f64, N>, f64)> {
    let mut ata = nalgebra::SMatrix::<f64, N, N>::zeros();
    let mut atb = nalgebra::SVector::<f64, N>::zeros();
    for (&ti, &vi) in t.iter().zip(v) {
        let r = basis(ti);
        ata += r * r.transpose();
        atb += r * vi;
    }
    let c = ata.try_inverse()? * atb;
    let residual = t.iter().zip(v).map(|(&ti, &vi)| (basis(ti).dot(&c) - vi).powi(2)).sum();
    Some((c, residual))
}

/// The straight line v ~ c + s x through the points by least squares: (c, s); NaN when the
/// points do not fix it.
pub fn line_fit(x: &[f64], v: &[f64]) -> (f64, f64) {
    least_squares(x, v, |xi| nalgebra::Vector2::new(1.0, xi)).map_or((f64::NAN, f64::NAN), |(c, _)| (c[0], c[1]))
}

/// Minimiser of a unimodal f on [lo, hi] by golden-section search.
fn golden(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (a, b) = (hi - r * (hi - lo), lo + r * (hi - lo));
        if f(a) < f(b) { hi = b } else { lo = a }
    }
    0.5 * (lo + hi)
}

/// Angular frequency and damping ratio of a damped oscillation
/// v = exp(-zeta omega t)(a cos omega t + b sin omega t) + c, by least squares started from
/// the zero-crossing period. A growing oscillation reads a negative zeta (the search spans
/// -0.3 to 0.3), so that a bar on the damping cannot pass a mode that the scheme feeds.
pub fn damped_frequency(t: &[f64], v: &[f64]) -> Option<(f64, f64)> {
    let guess = 2.0 * std::f64::consts::PI / period_from_crossings(t, v)?;
    let residual = |omega: f64, lambda: f64| {
        least_squares(t, v, |ti| {
            nalgebra::Vector3::new(
                (-lambda * ti).exp() * (omega * ti).cos(),
                (-lambda * ti).exp() * (omega * ti).sin(),
                1.0,
            )
        })
        .map_or(f64::INFINITY, |(_, r)| r)
    };
    let best_lambda = |omega: f64| golden(-0.3 * omega, 0.3 * omega, |l| residual(omega, l));
    let omega = golden(0.85 * guess, 1.15 * guess, |w| residual(w, best_lambda(w)));
    Some((omega, best_lambda(omega) / omega))
}

/// Amplitude of the component at angular frequency omega, by least squares on
/// {sin, cos, 1} over the samples with t >= t_from.
pub fn amplitude_at(t: &[f64], v: &[f64], omega: f64, t_from: f64) -> Option<f64> {
    let (t, v): (Vec<f64>, Vec<f64>) = t.iter().zip(v).filter(|(ti, _)| **ti >= t_from).map(|(a, b)| (*a, *b)).unzip();
    let (c, _) = least_squares(&t, &v, |ti| nalgebra::Vector3::new((omega * ti).sin(), (omega * ti).cos(), 1.0))?;
    Some(c[0].hypot(c[1]))
}

/// (a, b) of the forced response a sin(omega t) + b cos(omega t) in
/// v ~ a sin(omega t) + b cos(omega t) + c + d sin(omega_free t) + e cos(omega_free t): the free
/// oscillation at `omega_free` that a start leaves is fitted out, least squares over t >= t_from.
pub fn forced_components(t: &[f64], v: &[f64], omega: f64, omega_free: f64, t_from: f64) -> Option<(f64, f64)> {
    let (t, v): (Vec<f64>, Vec<f64>) = t.iter().zip(v).filter(|(ti, _)| **ti >= t_from).map(|(a, b)| (*a, *b)).unzip();
    let basis = |ti: f64| {
        let ((s, c), (s_free, c_free)) = ((omega * ti).sin_cos(), (omega_free * ti).sin_cos());
        nalgebra::SVector::<f64, 5>::from([s, c, 1.0, s_free, c_free])
    };
    let (c, _) = least_squares(&t, &v, basis)?;
    Some((c[0], c[1]))
}

/// Angular frequency and damping ratio lambda / omega of the `count` oscillatory modes of a
/// signal sampled every `dt`, v_k = c + sum_m Re(a_m z_m^k), by the matrix pencil method (Hua &
/// Sarkar, IEEE Trans. ASSP 38, 1990): the signal space of the Hankel matrix of the samples,
/// truncated to the 2 count + 1 exponentials (the constant included), shifted by one sample, is
/// a pencil whose eigenvalues are z_m = exp((-lambda_m + i omega_m) dt). Sorted by frequency;
/// `None` with too few samples or fewer modes than asked for.
pub fn damped_modes(v: &[f64], dt: f64, count: usize) -> Option<Vec<(f64, f64)>> {
    let exponentials = 2 * count + 1;
    let n = v.len();
    let pencil = n / 3;
    if pencil <= exponentials || n - pencil <= exponentials {
        return None;
    }
    let hankel = nalgebra::DMatrix::from_fn(n - pencil, pencil + 1, |i, j| v[i + j]);
    let v_t = hankel.svd(false, true).v_t?;
    // The leading right singular vectors (nalgebra sorts singular values in decreasing order).
    let signal = v_t.rows(0, exponentials).transpose();
    let (unshifted, shifted) = (signal.rows(0, pencil), signal.rows(1, pencil));
    let pencil_matrix = unshifted.pseudo_inverse(1e-14).ok()? * shifted;
    let mut modes: Vec<(f64, f64)> = pencil_matrix
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| {
            let s = z.ln() / dt;
            (s.im, -s.re / s.im)
        })
        .collect();
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    (modes.len() == count).then_some(modes)
}

/// The rms of a signal sampled every `dt` below and above `split` Hz, its mean removed: the
/// one-sided power spectrum of the Hann-windowed samples, summed by Parseval's theorem on each
/// side and divided by the window's mean square. A direct DFT: the signals are a few thousand
/// samples (milliseconds at O(N^2)), which spares the FMU's build an FFT crate.
pub fn band_rms(v: &[f64], dt: f64, split: f64) -> (f64, f64) {
    let n = v.len();
    let mean = v.iter().sum::<f64>() / n as f64;
    let window: Vec<f64> = (0..n).map(|j| (std::f64::consts::PI * j as f64 / n as f64).sin().powi(2)).collect();
    let windowed: Vec<f64> = v.iter().zip(&window).map(|(x, w)| (x - mean) * w).collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let (mut below, mut above) = (0.0, 0.0);
    for k in 1..=n / 2 {
        let phase = -2.0 * std::f64::consts::PI * k as f64 / n as f64;
        let (re, im) = windowed.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, x)| {
            let (sin, cos) = (phase * j as f64).sin_cos();
            (re + x * cos, im + x * sin)
        });
        // bins k and n - k carry the same power, save the Nyquist bin of an even n
        let copies = if 2 * k == n { 1.0 } else { 2.0 };
        let power = copies * (re * re + im * im) / (n as f64 * window_power);
        if k as f64 / (n as f64 * dt) > split { above += power } else { below += power }
    }
    (below.sqrt(), above.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A forced response at omega beside a free one at omega_free and an offset: the forced
    /// components come back to round-off; without the free term in the fit they would not.
    #[test]
    fn the_forced_response_is_fitted_apart_from_the_free_one() {
        let (omega, omega_free) = (15.0, 11.9);
        let t: Vec<f64> = (0..2000).map(|k| k as f64 * 1e-3).collect();
        let v: Vec<f64> = t
            .iter()
            .map(|&t| 0.3 * (omega * t).sin() - 0.05 * (omega * t).cos() + 0.2 + 0.4 * (omega_free * t + 0.7).sin())
            .collect();
        let (a, b) = forced_components(&t, &v, omega, omega_free, 0.0).unwrap();
        assert!((a - 0.3).abs() < 1e-10 && (b + 0.05).abs() < 1e-10, "{a} {b}");
        assert!((amplitude_at(&t, &v, omega, 0.0).unwrap() - 0.3_f64.hypot(0.05)).abs() > 1e-3);
    }

    /// Two tones, one either side of the split, at amplitudes whose rms is a / sqrt(2).
    #[test]
    fn band_rms_splits_two_tones() {
        let dt = 1e-3;
        let v: Vec<f64> = (0..1000)
            .map(|j| {
                let t = j as f64 * dt;
                0.3 + 2.0 * (2.0 * std::f64::consts::PI * 10.2 * t).sin()
                    + 0.5 * (2.0 * std::f64::consts::PI * 187.0 * t).cos()
            })
            .collect();
        let (below, above) = band_rms(&v, dt, 40.0);
        assert!((below / (2.0 / 2f64.sqrt()) - 1.0).abs() < 2e-3, "{below}");
        assert!((above / (0.5 / 2f64.sqrt()) - 1.0).abs() < 2e-3, "{above}");
    }

    #[test]
    fn recovers_a_damped_sinusoid() {
        let t: Vec<f64> = (0..400).map(|k| k as f64 * 0.01).collect();
        let (omega, zeta) = (7.0, 0.02);
        let v: Vec<f64> = t.iter().map(|&ti| 0.3 + (-zeta * omega * ti).exp() * (omega * ti + 0.4).cos()).collect();
        let (w, z) = damped_frequency(&t, &v).unwrap();
        assert!((w / omega - 1.0).abs() < 1e-6 && (z / zeta - 1.0).abs() < 1e-4, "{w} {z}");
        // Over whole periods the harmonic at 2 omega is orthogonal and drops out.
        let periods: Vec<f64> = (0..400).map(|k| k as f64 * 4.0 * 2.0 * std::f64::consts::PI / omega / 400.0).collect();
        let a: Vec<f64> =
            periods.iter().map(|&ti| 2.0 * (omega * ti - 1.0).sin() + 0.5 * (2.0 * omega * ti).sin()).collect();
        assert!((amplitude_at(&periods, &a, omega, 0.0).unwrap() - 2.0).abs() < 1e-9);
    }

    #[test]
    fn a_growing_sinusoid_reads_a_negative_damping_ratio() {
        let t: Vec<f64> = (0..400).map(|k| k as f64 * 0.01).collect();
        let (omega, zeta) = (7.0, -0.005);
        let v: Vec<f64> = t.iter().map(|&ti| 0.3 + (-zeta * omega * ti).exp() * (omega * ti + 0.4).cos()).collect();
        let (w, z) = damped_frequency(&t, &v).unwrap();
        assert!((w / omega - 1.0).abs() < 1e-6 && (z / zeta - 1.0).abs() < 1e-4, "{w} {z}");
    }

    #[test]
    fn separates_two_damped_modes_and_an_offset() {
        let dt = 4e-3;
        let modes = [(55.0, 0.01), (70.0, 0.03)];
        let v: Vec<f64> = (0..600)
            .map(|k| {
                let t = k as f64 * dt;
                let mode = |(omega, ratio): (f64, f64), amplitude: f64, phase: f64| {
                    amplitude * (-ratio * omega * t).exp() * (omega * t + phase).cos()
                };
                1e-3 + mode(modes[0], 1.0, 0.3) + mode(modes[1], 0.7, -1.1)
            })
            .collect();
        let found = damped_modes(&v, dt, 2).unwrap();
        for ((omega, ratio), (w, r)) in modes.iter().zip(&found) {
            assert!(
                (w / omega - 1.0).abs() < 1e-9 && (r / ratio - 1.0).abs() < 1e-6,
                "found {w} rad/s, {r}; expected {omega}, {ratio}"
            );
        }
        assert!(damped_modes(&v[..12], dt, 2).is_none());
    }
}
