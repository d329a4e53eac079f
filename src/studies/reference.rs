//! Analytic solutions and experimental data the validation compares against
//! (shared/reference/analytic.md, shared/reference/dam_break.md).

use nalgebra::DMatrix;
use std::f64::consts::PI;

/// omega_n of the n-th linear sloshing mode (eq. 68): the scene's estimate, which `auto` decides by.
pub use crate::scene::dimensionless::sloshing_frequency;

/// omega_n of a free 2D droplet's mode n, small amplitude, inviscid: omega^2 = (n^3 - n) sigma / (rho R^3).
pub fn droplet_frequency_2d(n: usize, sigma: f64, rho: f64, radius: f64) -> f64 {
    let n = n as f64;
    ((n.powi(3) - n) * sigma / (rho * radius.powi(3))).sqrt()
}

/// The radius of a circular cap (2D) of area A and contact angle theta through the liquid:
/// A = R^2 (theta - sin theta cos theta).
pub fn circular_cap_radius(theta: f64, area: f64) -> f64 {
    (area / (theta - theta.sin() * theta.cos())).sqrt()
}

/// Z^D / V of a circular cap (2D, area A = R^2 (theta - sin theta cos theta)) or a spherical
/// cap (3D, V = pi/3 R^3 (2 + cos theta)(1 - cos theta)^2) of contact angle theta through the
/// liquid, Z the height of its centroid above the base: 4 R sin^3 theta / (3 (2 theta - sin
/// 2 theta)) - R cos theta (2D), H (4 R - H) / (4 (3 R - H)) with H = R (1 - cos theta) (3D).
/// It rises monotonically from 0 to 1/pi (2D) or 3/(4 pi) (3D) as theta goes from 0 to pi.
pub fn cap_centroid_ratio<const D: usize>(theta: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    if D == 2 {
        let z = 4.0 * s.powi(3) / (3.0 * (2.0 * theta - (2.0 * theta).sin())) - c;
        z * z / (theta - s * c)
    } else {
        let h = 1.0 - c;
        let z = h * (4.0 - h) / (4.0 * (3.0 - h));
        z.powi(3) / (PI / 3.0 * (2.0 + c) * h * h)
    }
}

/// The contact angle of a cap whose centroid is Z above its base and whose volume (area in 2D)
/// is V, by bisection on `cap_centroid_ratio`.
pub fn cap_angle<const D: usize>(centroid_height: f64, volume: f64) -> f64 {
    let target = centroid_height.powi(D as i32) / volume;
    let (mut lo, mut hi) = (1e-6, PI);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if cap_centroid_ratio::<D>(mid) < target { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// Eq. 83: the moment about the pivot (p_x, p_z) of a layer of mean depth H in a tank of length
/// L pitched by theta (gravity g (sin theta, -cos theta) in tank axes), at rest with its surface
/// level in the world, z = H + tan(theta) (x - L/2), which must touch neither floor nor roof:
/// the walls carry the liquid's weight m g at its centroid x_c = L/2 + tan(theta) L^2 / (12 H),
/// z_c = H/2 + tan^2(theta) L^2 / (24 H), so M_y = m g [(z_c - p_z) sin theta + (x_c - p_x) cos theta].
pub fn tilted_layer_moment(mass: f64, g: f64, length: f64, depth: f64, theta: f64, pivot: [f64; 2]) -> f64 {
    let s = theta.tan();
    let x_c = 0.5 * length + s * length * length / (12.0 * depth);
    let z_c = 0.5 * depth + s * s * length * length / (24.0 * depth);
    mass * g * ((z_c - pivot[1]) * theta.sin() + (x_c - pivot[0]) * theta.cos())
}

/// Eq. 85 in its modal form (docs/formulation.md): a layer of depth h in a 2D rectangular tank
/// of length L pitched by a small theta about the pivot (L/2, p_z), in linear potential theory
/// (the modal equations of Faltinsen & Timokha 2009, ch. 5, with the Stokes-Joukowski potential
/// of the rectangle). Per unit width and density, the liquid's moment on the tank is
/// M = g S theta - J theta'' - sum_n a_n beta_n'', each odd mode's amplitude following
/// beta_n'' + omega_n^2 beta_n = omega_n^2 x_n theta - kappa_n psi_n theta''.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchedLayer {
    /// g S = g (L^3 / 12 + L h (h / 2 - p_z)): the hydrostatic moment per radian [m^4 / s^2].
    pub hydrostatic: f64,
    /// J: the pitch inertia of the liquid in potential flow about the pivot [m^4].
    pub inertia: f64,
    /// The odd modes n = 1, 3, ..., lowest first.
    pub modes: Vec<PitchedMode>,
}

/// One odd sloshing mode of `PitchedLayer`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchedMode {
    /// omega_n^2 = g kappa_n [1/s^2]
    pub frequency_squared: f64,
    /// kappa_n = k_n tanh(k_n h) [1/m]
    pub kappa: f64,
    /// x_n = -4 L / (n^2 pi^2): the mode's forcing by the tilt of gravity [m]
    pub tilt_forcing: f64,
    /// psi_n: its forcing by the angular acceleration about the pivot [m^2]
    pub pivot_forcing: f64,
    /// a_n = (L / 2) (x_n + kappa_n psi_n) / kappa_n: its moment per unit amplitude [m^3]
    pub moment_arm: f64,
}

impl PitchedLayer {
    /// The model with the odd modes n < 2 `modes` and the potential's series to as many terms.
    pub fn new(length: f64, depth: f64, pivot_height: f64, g: f64, modes: usize) -> Self {
        let (l, h, a) = (length, depth, 0.5 * length);
        // the pivot's height above the still surface
        let z_p = pivot_height - h;
        let odd = |count: usize| (0..count).map(|k| (2 * k + 1) as f64);
        // the Stokes-Joukowski potential Psi = -x (z - z_p) + A_0 x + sum A_m sinh(mu_m x) cos(mu_m (z + h))
        let a_0 = -h - 2.0 * z_p;
        let mu = |m: f64| m * PI / h;
        // A_m sinh(mu_m x) with A_m = -8 h / (m^2 pi^2 mu_m cosh(mu_m a)), written without overflow
        let a_sinh = |m: f64, x: f64| {
            let ratio =
                ((mu(m) * (x.abs() - a)).exp() - (-mu(m) * (x.abs() + a)).exp()) / (1.0 + (-2.0 * mu(m) * a).exp());
            -8.0 * h / (m * m * PI * PI * mu(m)) * ratio * x.signum()
        };
        let a_cosh_over_sinh = |m: f64| 1.0 / (mu(m) * a).tanh();
        // J = integral of Psi dPsi/dn over the walls: twice the right wall's plus the floor's
        let right_wall = -a * ((h + z_p).powi(3) - z_p.powi(3)) / 3.0 - a_0 * a * h * (0.5 * h + z_p)
            + odd(modes).map(|m| a_sinh(m, a) * (-2.0 / (mu(m) * mu(m)))).sum::<f64>();
        let floor = -z_p * l.powi(3) / 12.0
            + odd(modes)
                .map(|m| 2.0 * a_sinh(m, a) * (a * a_cosh_over_sinh(m) / mu(m) - 1.0 / (mu(m) * mu(m))))
                .sum::<f64>();
        let modes = odd(modes)
            .map(|n| {
                let k = n * PI / l;
                let kappa = k * (k * h).tanh();
                let tilt_forcing = -4.0 * l / (n * n * PI * PI);
                let pivot_forcing = -pivot_height * tilt_forcing
                    - 2.0 / l * odd(modes).map(|m| 16.0 * h / (m * m * PI * PI * (mu(m) * mu(m) + k * k))).sum::<f64>();
                PitchedMode {
                    frequency_squared: g * kappa,
                    kappa,
                    tilt_forcing,
                    pivot_forcing,
                    moment_arm: 0.5 * l * (tilt_forcing + kappa * pivot_forcing) / kappa,
                }
            })
            .collect();
        Self {
            hydrostatic: g * (l.powi(3) / 12.0 + l * h * (0.5 * h - pivot_height)),
            inertia: 2.0 * right_wall + floor,
            modes,
        }
    }

    /// The stiffness about the pivot that tunes a rotational structure of inertia I, carrying
    /// this layer over a breadth `density_width` / rho, to the first mode: the structure with
    /// the liquid's potential-flow inertia and hydrostatic moment, the sloshing modes left out,
    /// rings at omega_1: k = (I + rho W J) omega_1^2 + rho W g S.
    pub fn tuned_stiffness(&self, inertia: f64, density_width: f64) -> f64 {
        let first = self.modes.first().map_or(0.0, |m| m.frequency_squared);
        (inertia + density_width * self.inertia) * first + density_width * self.hydrostatic
    }

    /// The moment per unit width and per radian of a harmonic pitch theta_0 sin(Omega t), in
    /// phase with theta, undamped: rho [g S + Omega^2 J + sum_n a_n Omega^2 beta_n], with
    /// beta_n = (omega_n^2 x_n + kappa_n psi_n Omega^2) / (omega_n^2 - Omega^2).
    pub fn moment_per_radian(&self, density: f64, omega: f64) -> f64 {
        let w2 = omega * omega;
        let sloshing: f64 = self
            .modes
            .iter()
            .map(|m| {
                let beta = (m.frequency_squared * m.tilt_forcing + m.kappa * m.pivot_forcing * w2)
                    / (m.frequency_squared - w2);
                m.moment_arm * w2 * beta
            })
            .sum();
        density * (self.hydrostatic + w2 * self.inertia + sloshing)
    }
}

/// Eq. 87: the free surface of a liquid turning rigidly at omega about a vertical axis (the
/// forced vortex), z(r) = z_0 + omega^2 r^2 / (2 g); in a rectangular tank L x W about its centre
/// line, with the surface touching neither floor nor roof, the volume keeps the mean height, so
/// z_0 = h - omega^2 (L^2 + W^2) / (24 g). Returns the rise omega^2 r^2 / (2 g) at r.
pub fn forced_vortex_rise(omega: f64, g: f64, r: f64) -> f64 {
    omega * omega * r * r / (2.0 * g)
}

/// z_0 - h of eq. 87 in a rectangular tank L x W turning about its centre line.
pub fn forced_vortex_centre(omega: f64, g: f64, length: f64, width: f64) -> f64 {
    -omega * omega * (length * length + width * width) / (24.0 * g)
}

/// The inertia about the pivot (L/2, p_z) of a layer of mass m and depth h in a tank of length
/// L, frozen rigid: m (L^2 / 12 + h^2 / 12 + (h / 2 - p_z)^2).
pub fn frozen_pitch_inertia(mass: f64, length: f64, depth: f64, pivot_height: f64) -> f64 {
    mass * ((length * length + depth * depth) / 12.0 + (0.5 * depth - pivot_height).powi(2))
}

/// Eq. 85: the moment about the pivot (L/2, p_z) that a layer of depth h in a 2D rectangular
/// tank of length L gives the tank, per unit width and per radian of a small harmonic pitch
/// theta = theta_0 sin(Omega t) (positive lowering the +x end), in phase with theta
/// (`PitchedLayer::moment_per_radian` with `modes` odd modes).
pub fn pitch_moment_per_radian(
    length: f64,
    depth: f64,
    pivot_height: f64,
    g: f64,
    density: f64,
    omega: f64,
    modes: usize,
) -> f64 {
    PitchedLayer::new(length, depth, pivot_height, g, modes).moment_per_radian(density, omega)
}

/// Eq. 86: the modes (omega_n [rad/s], zeta), lower first, of a rotational structure (inertia I,
/// stiffness k of small motions and dashpot c about the pivot) carrying the pitched layer of
/// `tank` over a breadth `density_width` / rho: the equivalent mechanical model of the pitch,
/// I phi'' + c phi' + k phi = rho W (g S phi - J phi'' - sum a_n beta_n'') with the modal
/// equations of `PitchedLayer`, q = (phi, beta_1, beta_3, ...). As in `tuned_damper_modes`, the
/// first mode carries the damping ratio zeta_1 and its frequency is lowered by zeta_walls
/// omega_1 (`sloshing_damping` = (zeta_1, zeta_walls)); the higher modes are undamped.
pub fn pitched_damper_modes(
    (inertia, stiffness, damping): (f64, f64, f64),
    tank: &PitchedLayer,
    density_width: f64,
    (sloshing_damping, wall_damping): (f64, f64),
) -> [(f64, f64); 2] {
    let n = tank.modes.len() + 1;
    let (mut mass, mut damping_matrix, mut stiffness_matrix) =
        (DMatrix::zeros(n, n), DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    mass[(0, 0)] = inertia + density_width * tank.inertia;
    damping_matrix[(0, 0)] = damping;
    stiffness_matrix[(0, 0)] = stiffness - density_width * tank.hydrostatic;
    for (k, mode) in tank.modes.iter().enumerate() {
        let row = k + 1;
        let omega =
            if k == 0 { mode.frequency_squared.sqrt() * (1.0 - wall_damping) } else { mode.frequency_squared.sqrt() };
        mass[(0, row)] = density_width * mode.moment_arm;
        mass[(row, 0)] = mode.kappa * mode.pivot_forcing;
        mass[(row, row)] = 1.0;
        stiffness_matrix[(row, 0)] = -omega * omega * mode.tilt_forcing;
        stiffness_matrix[(row, row)] = omega * omega;
        if k == 0 {
            damping_matrix[(row, row)] = 2.0 * sloshing_damping * omega;
        }
    }
    lowest_modes(mass, damping_matrix, stiffness_matrix)
}

/// The two lowest modes (omega_n, zeta) of M q'' + C q' + K q = 0, from the eigenvalues
/// lambda = omega_n (-zeta +- i sqrt(1 - zeta^2)) of its first-order system.
fn lowest_modes(mass: DMatrix<f64>, damping: DMatrix<f64>, stiffness: DMatrix<f64>) -> [(f64, f64); 2] {
    let n = mass.nrows();
    let inverse_mass = mass.try_inverse().expect("a positive definite mass");
    let mut state = DMatrix::zeros(2 * n, 2 * n);
    state.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
    state.view_mut((n, 0), (n, n)).copy_from(&(-&inverse_mass * stiffness));
    state.view_mut((n, n), (n, n)).copy_from(&(-&inverse_mass * damping));
    let mut modes: Vec<(f64, f64)> =
        state.complex_eigenvalues().iter().filter(|l| l.im > 0.0).map(|l| (l.norm(), -l.re / l.norm())).collect();
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    [modes[0], modes[1]]
}

/// m_n / m_liq = 8 tanh(k_n h) / (k_n^3 L^2 h) for odd n (even modes give no net force).
pub fn sloshing_mass_fraction(n: usize, length: f64, depth: f64) -> f64 {
    if n.is_multiple_of(2) {
        return 0.0;
    }
    let k = n as f64 * PI / length;
    8.0 * (k * depth).tanh() / (k.powi(3) * length * length * depth)
}

/// Undamped angular frequencies (lower, upper) of a structure (mass M, stiffness K) carrying a
/// tank whose liquid is the first-mode equivalent mechanical model (analytic.md; Graham &
/// Rodriguez 1952): m_0 = m_liq - m_1 moves with the tank, m_1 rides on a spring
/// k_1 = m_1 omega_1^2. With y the sloshing mass's displacement relative to the tank,
/// (M + m_liq) x'' + m_1 y'' + K x = 0 and m_1 (x'' + y'') + k_1 y = 0, so omega^2 solves
/// m_1 (M + m_0) omega^4 - (K m_1 + k_1 (M + m_liq)) omega^2 + K k_1 = 0.
pub fn tuned_damper_frequencies(
    mass: f64,
    stiffness: f64,
    liquid_mass: f64,
    sloshing_mass: f64,
    sloshing_frequency: f64,
) -> (f64, f64) {
    let k1 = sloshing_mass * sloshing_frequency * sloshing_frequency;
    let a = sloshing_mass * (mass + liquid_mass - sloshing_mass);
    let b = stiffness * sloshing_mass + k1 * (mass + liquid_mass);
    let root = (b * b - 4.0 * a * stiffness * k1).sqrt();
    (((b - root) / (2.0 * a)).sqrt(), ((b + root) / (2.0 * a)).sqrt())
}

/// The two modes (omega_n [rad/s], zeta) of the 2-DOF model of `tuned_damper_frequencies`
/// with the structure's dashpot `structure_damping` = C1 [N s/m] and the sloshing mass damped
/// at the ratio `sloshing_damping` = (zeta_1, zeta_walls) of its own mode: c_1 = 2 zeta_1 m_1
/// omega_1 on y', and omega_1 lowered by zeta_walls omega_1, the part of zeta_1 from the walls'
/// Stokes layers, whose shear leads the velocity by 45 degrees (linear viscous theory): from the
/// eigenvalues lambda = omega_n (-zeta +- i sqrt(1 - zeta^2)) of M q'' + C q' + K q = 0,
/// q = (x, y), M = [[M + m_liq, m_1], [m_1, m_1]], C = diag(C1, c_1), K = diag(K, k_1). Lower
/// mode first.
pub fn tuned_damper_modes(
    (mass, stiffness, structure_damping): (f64, f64, f64),
    liquid_mass: f64,
    sloshing_mass: f64,
    sloshing_frequency: f64,
    (sloshing_damping, wall_damping): (f64, f64),
) -> [(f64, f64); 2] {
    let (m1, w1) = (sloshing_mass, sloshing_frequency * (1.0 - wall_damping));
    let matrix = |values: [f64; 4]| DMatrix::from_row_slice(2, 2, &values);
    lowest_modes(
        matrix([mass + liquid_mass, m1, m1, m1]),
        matrix([structure_damping, 0.0, 0.0, 2.0 * sloshing_damping * m1 * w1]),
        matrix([stiffness, 0.0, 0.0, m1 * w1 * w1]),
    )
}

/// Amplitude of the horizontal force under surge x = X sin(Omega t) from linear potential
/// theory, undamped: X Omega^2 [m_liq + sum_{n odd} m_n Omega^2 / (omega_n^2 - Omega^2)], with
/// the omega_n of a free contact line (whose mode shapes, and so m_n, do not depend on sigma).
/// Returns (total, sloshing part).
pub fn surge_force_amplitude(
    length: f64,
    depth: f64,
    g: f64,
    sigma_over_rho: f64,
    liquid_mass: f64,
    displacement: f64,
    omega: f64,
) -> (f64, f64) {
    let sloshing: f64 = (1..400)
        .step_by(2)
        .map(|n| {
            let w_n = sloshing_frequency(n, length, depth, g, sigma_over_rho);
            liquid_mass * sloshing_mass_fraction(n, length, depth) * omega * omega / (w_n * w_n - omega * omega)
        })
        .sum();
    let acceleration = displacement * omega * omega;
    (acceleration * (liquid_mass + sloshing), acceleration * sloshing)
}

/// Body-force-driven Poiseuille flow between plates y = 0 and y = L from rest
/// (eq. 74; Morris, Fox & Zhu 1997, their eq. 22).
pub fn poiseuille_velocity(y: f64, t: f64, width: f64, nu: f64, force: f64) -> f64 {
    let l = width;
    let steady = force / (2.0 * nu) * y * (l - y);
    let transient: f64 = (0..400)
        .map(|n| {
            let m = (2 * n + 1) as f64;
            4.0 * force * l * l / (nu * PI.powi(3) * m.powi(3))
                * (m * PI * y / l).sin()
                * (-(m * m) * PI * PI * nu * t / (l * l)).exp()
        })
        .sum();
    steady - transient
}

/// Surge front (T, Z) of Martin & Moyce (1952), n^2 = 2, a = 2.25 in (Phil. Trans. R. Soc. A 244,
/// Fig. 3); Z = z/a, T = t sqrt(2 g / a).
pub const MARTIN_MOYCE_2_25_IN: [(f64, f64); 9] = [
    (0.832, 1.217),
    (1.219, 1.474),
    (1.997, 2.292),
    (2.547, 2.995),
    (3.345, 4.134),
    (4.034, 4.944),
    (4.418, 5.881),
    (5.091, 6.980),
    (5.685, 7.945),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq. 85 at Omega = 0 is the slope of eq. 83 at theta = 0 (two derivations of the tilted
    /// layer's moment), for pivots below, in and above the liquid; and it converges in its
    /// series (200 against 400 terms).
    #[test]
    fn the_pitch_moment_at_rest_is_the_tilted_layers() {
        let (l, h, g, rho) = (0.2, 0.1, 9.81, 1000.0);
        for p_z in [-0.1, 0.0, 0.05, 0.2] {
            let theta = 1e-6;
            let slope = tilted_layer_moment(rho * l * h, g, l, h, theta, [0.5 * l, p_z]) / theta;
            let rest = pitch_moment_per_radian(l, h, p_z, g, rho, 0.0, 200);
            assert!((rest / slope - 1.0).abs() < 1e-9, "p_z = {p_z}: {rest} against {slope}");
            let omega = 1.3 * sloshing_frequency(1, l, h, g, 0.0);
            let (coarse, fine) = (
                pitch_moment_per_radian(l, h, p_z, g, rho, omega, 200),
                pitch_moment_per_radian(l, h, p_z, g, rho, omega, 400),
            );
            assert!((coarse / fine - 1.0).abs() < 1e-6, "p_z = {p_z}: {coarse} against {fine}");
        }
    }

    /// Eq. 86's modes solve eq. 85's frequency equation k - I Omega^2 - rho W H(Omega) = 0 (the
    /// modal form against the closed one); and about a pivot R far below the tank a pitch is a
    /// surge of R phi, so a structure of inertia M R^2 and stiffness K R^2 rings as the
    /// translational 2-DOF model of Graham & Rodriguez (`tuned_damper_frequencies`) with M and K
    /// (measured -1.2e-4 and -1.5e-4 at R = 1000 L: that model keeps only the first mode).
    #[test]
    fn the_pitch_model_solves_eq_85_and_far_from_the_pivot_is_the_surge_model() {
        let (l, h, g, rho, width) = (7.2e-3, 3.6e-3, 9.81, 998.0, 5e-3);
        let liquid_mass = rho * width * l * h;
        let layer = PitchedLayer::new(l, h, 0.0, g, 40);
        let inertia = 10.0 * frozen_pitch_inertia(liquid_mass, l, h, 0.0);
        let stiffness = layer.tuned_stiffness(inertia, rho * width);
        for (omega, zeta) in pitched_damper_modes((inertia, stiffness, 0.0), &layer, rho * width, (0.0, 0.0)) {
            let residual = stiffness - inertia * omega * omega - width * layer.moment_per_radian(rho, omega);
            assert!(zeta.abs() < 1e-9 && residual.abs() < 1e-9 * stiffness, "omega {omega}: residual {residual:e}");
        }
        let radius = 1e3 * l;
        let (mass, omega_1) = (liquid_mass / 0.05, sloshing_frequency(1, l, h, g, 0.0));
        let surge_stiffness = (mass + liquid_mass) * omega_1 * omega_1;
        let far = PitchedLayer::new(l, h, -radius, g, 40);
        let pitch = pitched_damper_modes(
            (mass * radius * radius, surge_stiffness * radius * radius, 0.0),
            &far,
            rho * width,
            (0.0, 0.0),
        );
        let sloshing_mass = liquid_mass * sloshing_mass_fraction(1, l, h);
        let (lower, upper) = tuned_damper_frequencies(mass, surge_stiffness, liquid_mass, sloshing_mass, omega_1);
        for (pitched, surged) in [(pitch[0].0, lower), (pitch[1].0, upper)] {
            assert!((pitched / surged - 1.0).abs() < 1e-3, "pitch {pitched} rad/s, surge {surged} rad/s");
        }
    }

    #[test]
    fn matches_the_tabulated_tank_lengths() {
        // analytic.md: water, f1 = 10 Hz, h/L = 0.5 -> L = 11.29 mm with capillarity, 7.16 mm without.
        let f = |l: f64, s: f64| sloshing_frequency(1, l, 0.5 * l, 9.81, s) / (2.0 * PI);
        assert!((f(11.29e-3, 0.0728 / 998.0) - 10.0).abs() < 0.01);
        assert!((f(7.16e-3, 0.0) - 10.0).abs() < 0.01);
    }

    /// Tuned as K = (M + m_liq) omega_1^2 the quartic factors: omega^2 = omega_1^2 / (1 -+ sqrt(mu)),
    /// mu = m_1 / (M + m_liq), the split f_1 (1 +- sqrt(mu) / 2) of analytic.md to first order.
    #[test]
    fn a_tuned_damper_splits_the_resonance_by_the_root_of_the_mass_ratio() {
        let (mass, liquid, sloshing, omega_1) = (1.0, 0.06, 0.04, 60.0);
        let mu: f64 = sloshing / (mass + liquid);
        let (lower, upper) =
            tuned_damper_frequencies(mass, (mass + liquid) * omega_1 * omega_1, liquid, sloshing, omega_1);
        assert!((lower / (omega_1 / (1.0 + mu.sqrt()).sqrt()) - 1.0).abs() < 1e-12);
        assert!((upper / (omega_1 / (1.0 - mu.sqrt()).sqrt()) - 1.0).abs() < 1e-12);
    }

    /// Undamped, the eigenvalues give the quartic's roots; with a sloshing mass a millionth of
    /// a detuned structure's, the sloshing mode keeps omega_1 and zeta_1 and the structure's
    /// stays undamped.
    #[test]
    fn the_damped_model_reduces_to_the_undamped_one_and_to_the_bare_sloshing_mode() {
        let (mass, liquid, m1, w1) = (1.0949e-3, 1.293e-4, 6.12e-5, 62.66);
        let stiffness = (mass + liquid) * w1 * w1;
        let (lower, upper) = tuned_damper_frequencies(mass, stiffness, liquid, m1, w1);
        let [(w_lower, z_lower), (w_upper, z_upper)] =
            tuned_damper_modes((mass, stiffness, 0.0), liquid, m1, w1, (0.0, 0.0));
        assert!((w_lower / lower - 1.0).abs() < 1e-9 && (w_upper / upper - 1.0).abs() < 1e-9);
        assert!(z_lower.abs() < 1e-9 && z_upper.abs() < 1e-9);
        let [(w_slosh, z_slosh), (_, z_structure)] =
            tuned_damper_modes((1.0, 4.0 * w1 * w1, 0.0), 1e-6, 1e-6, w1, (0.02, 0.0));
        assert!((w_slosh / w1 - 1.0).abs() < 1e-5 && (z_slosh / 0.02 - 1.0).abs() < 1e-4, "{w_slosh} {z_slosh}");
        assert!(z_structure < 1e-6);
    }

    /// A half disc (theta = 90 deg) of radius 1: centroid 4/(3 pi), A = pi/2; a half ball:
    /// centroid 3/8, V = 2 pi/3 (textbook centroids).
    #[test]
    fn cap_angle_inverts_the_half_disc_and_half_ball() {
        assert!((cap_angle::<2>(4.0 / (3.0 * PI), PI / 2.0) - PI / 2.0).abs() < 1e-9);
        assert!((cap_angle::<3>(3.0 / 8.0, 2.0 * PI / 3.0) - PI / 2.0).abs() < 1e-9);
        // The full disc and ball (theta = pi) sit with their centres 1 above the floor.
        assert!((cap_angle::<2>(1.0, PI) - PI).abs() < 1e-6);
        assert!((cap_angle::<3>(1.0, 4.0 * PI / 3.0) - PI).abs() < 1e-6);
    }

    #[test]
    fn poiseuille_starts_at_rest_and_reaches_the_parabola() {
        let (l, nu, f) = (1e-3, 1e-6, 2e-4);
        assert!(poiseuille_velocity(0.5 * l, 0.0, l, nu, f).abs() < 1e-6 * 2.5e-5);
        assert!((poiseuille_velocity(0.5 * l, 10.0, l, nu, f) - 2.5e-5).abs() < 1e-12);
    }
}
