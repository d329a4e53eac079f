//! The single-degree-of-freedom structure that carries the tank (issue 4, the founding document's reference
//! importer): M x'' + C1 x' + C2 |x'| x' + K x = F_sph + F_ext(t), integrated by Newmark
//! (docs/formulation.md eqs. 37-38) with a Newton iteration on the end-of-step acceleration for the nonlinear
//! C2 term.
//!
//! The coordinate is a translation or a rotation (issue 14): for a rotation x is the pitch angle
//! phi [rad] about the pivot, M the inertia I [kg m^2], K, C1 and C2 the torsional stiffness and
//! dashpots and the force a moment, I phi'' + c phi' + k phi + m g l sin(phi) = M_sph + M_ext, where
//! m g l (`Structure::pendulum`) is the gravity stiffness of a pendulum-like structure.
//!
//! Harmonic base motion y(t) = Y sin(Omega t) is written in the relative coordinate x = x_abs - y
//! (spring and dashpots connect the mass to the moving base): M x'' + C1 x' + C2 |x'| x' + K x =
//! F_sph - M y''(t), i.e. the equivalent force -M y'' = M Y Omega^2 sin(Omega t). The tank rides
//! on the mass, so the motion it rides is the absolute one, x + y and its derivatives
//! (`absolute_motion`).

use crate::sph::newmark::Newmark;
use nalgebra::Vector1;

/// Newmark's average-acceleration (trapezoidal) rule, gamma = 1/2, beta = 1/4: unconditionally
/// stable, second order, no numerical damping.
pub const AVERAGE_ACCELERATION: Newmark = Newmark { gamma: 0.5, beta: 0.25 };

/// Mass, damping and stiffness of the structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Structure {
    /// M [kg]
    pub mass: f64,
    /// K [N/m]
    pub stiffness: f64,
    /// C1 [N s/m], linear viscous damping
    pub linear_damping: f64,
    /// C2 [N s^2/m^2], quadratic damping C2 |x'| x'
    pub quadratic_damping: f64,
    /// m g l [N m] of a rotational structure hanging as a pendulum: the restoring moment
    /// m g l sin(phi) beside K phi (negative for its mass above the pivot). 0 for a translation.
    pub pendulum: f64,
}

impl Structure {
    /// The seed's structure: M = 0.275 kg, K = 1100 N/m, 0.3 % damping, C2 = 0.
    pub fn seed() -> Self {
        Self::from_damping_ratio(0.275, 1100.0, 0.003, 0.0)
    }

    /// C1 from the damping ratio zeta of the linear oscillator: C1 = 2 zeta sqrt(K M).
    pub fn from_damping_ratio(mass: f64, stiffness: f64, damping_ratio: f64, quadratic_damping: f64) -> Self {
        let linear_damping = 2.0 * damping_ratio * (stiffness * mass).sqrt();
        Self { mass, stiffness, linear_damping, quadratic_damping, pendulum: 0.0 }
    }

    /// The same structure hung as a pendulum of gravity stiffness m g l, C1 raised to keep its
    /// damping ratio at the stiffer small-angle frequency.
    pub fn with_pendulum(self, pendulum: f64) -> Self {
        let damped = Self { pendulum, ..self };
        Self { linear_damping: 2.0 * self.damping_ratio() * (damped.small_stiffness() * self.mass).sqrt(), ..damped }
    }

    /// The stiffness of small motions: K + m g l.
    pub fn small_stiffness(&self) -> f64 {
        self.stiffness + self.pendulum
    }

    /// Undamped natural frequency of small motions, omega_n = sqrt((K + m g l) / M).
    pub fn natural_frequency(&self) -> f64 {
        (self.small_stiffness() / self.mass).sqrt()
    }

    /// zeta = C1 / (2 sqrt((K + m g l) M)).
    pub fn damping_ratio(&self) -> f64 {
        self.linear_damping / (2.0 * (self.small_stiffness() * self.mass).sqrt())
    }

    /// Internal (spring, pendulum and dashpot) force C1 v + C2 |v| v + K x + m g l sin(x).
    fn internal_force(&self, x: f64, v: f64) -> f64 {
        self.linear_damping * v + self.quadratic_damping * v.abs() * v + self.stiffness * x + self.pendulum * x.sin()
    }

    /// d(internal force)/dx = K + m g l cos(x).
    fn tangent_stiffness(&self, x: f64) -> f64 {
        self.stiffness + self.pendulum * x.cos()
    }

    /// Acceleration that satisfies the equation of motion at (x, v) under the force f:
    /// a = (f - C1 v - C2 |v| v - K x) / M.
    pub fn equilibrium_acceleration(&self, x: f64, v: f64, force: f64) -> f64 {
        (force - self.internal_force(x, v)) / self.mass
    }
}

/// External forcing F_ext(t).
#[derive(Clone, Debug, PartialEq)]
pub enum Forcing {
    None,
    /// F0 sin(Omega t) on the mass.
    HarmonicForce {
        amplitude: f64,
        angular_frequency: f64,
    },
    /// Base displacement y(t) = Y sin(Omega t); the state is relative to the base.
    HarmonicBase {
        amplitude: f64,
        angular_frequency: f64,
    },
    /// Force (t_k, F_k), linear between the samples (t increasing), the end values outside.
    Table(Vec<(f64, f64)>),
}

impl Forcing {
    /// F_ext(t) in the structure's coordinate (relative to the base for base motion).
    pub fn force(&self, structure: &Structure, t: f64) -> f64 {
        match self {
            Forcing::None => 0.0,
            Forcing::HarmonicForce { amplitude, angular_frequency } => amplitude * (angular_frequency * t).sin(),
            // Equivalent force of the base motion: -M y''.
            Forcing::HarmonicBase { .. } => -structure.mass * self.base_acceleration(t),
            Forcing::Table(samples) => interpolate(samples, t),
        }
    }

    /// y''(t) = -Y Omega^2 sin(Omega t) for base motion, 0 otherwise.
    pub fn base_acceleration(&self, t: f64) -> f64 {
        self.base_motion(t).acceleration
    }

    /// The base's displacement, velocity and acceleration: Y sin(Omega t) and its derivatives for
    /// base motion, 0 otherwise.
    pub fn base_motion(&self, t: f64) -> MountMotion {
        match self {
            Forcing::HarmonicBase { amplitude, angular_frequency: w } => MountMotion {
                displacement: amplitude * (w * t).sin(),
                velocity: amplitude * w * (w * t).cos(),
                acceleration: -amplitude * w * w * (w * t).sin(),
            },
            _ => MountMotion::default(),
        }
    }
}

/// The motion of the structure's coordinate where the tank is mounted (absolute: the base's
/// included), or its rate of change over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MountMotion {
    pub displacement: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl MountMotion {
    /// The rate of each component from `self` at t to `end` at t + h.
    pub fn ramp_to(&self, end: &MountMotion, h: f64) -> MountMotion {
        MountMotion {
            displacement: (end.displacement - self.displacement) / h,
            velocity: (end.velocity - self.velocity) / h,
            acceleration: (end.acceleration - self.acceleration) / h,
        }
    }
}

/// Piecewise-linear interpolation of (t, F) samples, held constant past either end.
fn interpolate(samples: &[(f64, f64)], t: f64) -> f64 {
    let after = samples.partition_point(|&(tk, _)| tk <= t);
    match (after, samples.get(after)) {
        (0, _) => samples.first().map_or(0.0, |s| s.1),
        (_, None) => samples[after - 1].1,
        (_, Some(&(t1, f1))) => {
            let (t0, f0) = samples[after - 1];
            f0 + (f1 - f0) * (t - t0) / (t1 - t0)
        }
    }
}

/// Displacement, velocity and acceleration at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StructureState {
    pub x: f64,
    pub v: f64,
    pub a: f64,
}

#[derive(Clone, Debug, thiserror::Error, PartialEq)]
pub enum StepError {
    #[error("the Newton iteration on the acceleration did not converge in {0} iterations")]
    NotConverged(usize),
    #[error("non-finite state or force in the structure's step")]
    NonFinite,
}

/// The structure with its forcing and time integrator.
#[derive(Clone, Debug)]
pub struct Oscillator {
    pub structure: Structure,
    pub forcing: Forcing,
    pub scheme: Newmark,
}

const NEWTON_MAX_ITERATIONS: usize = 50;
/// Newton stops when the acceleration update is below this fraction of the acceleration scale.
const NEWTON_TOLERANCE: f64 = 1e-13;

impl Oscillator {
    pub fn new(structure: Structure, forcing: Forcing) -> Self {
        Self { structure, forcing, scheme: AVERAGE_ACCELERATION }
    }

    /// StructureState at t from x and v, the acceleration from the equation of motion under the
    /// interface force.
    pub fn state_at(&self, t: f64, x: f64, v: f64, interface_force: f64) -> StructureState {
        let force = interface_force + self.forcing.force(&self.structure, t);
        StructureState { x, v, a: self.structure.equilibrium_acceleration(x, v, force) }
    }

    /// Angular frequency and amplitude F0 of a harmonic forcing, in the structure's coordinate
    /// (base motion Y gives F0 = M Y Omega^2); `None` for other forcings.
    pub fn harmonic_force(&self) -> Option<(f64, f64)> {
        match self.forcing {
            Forcing::HarmonicForce { amplitude, angular_frequency } => Some((angular_frequency, amplitude)),
            Forcing::HarmonicBase { amplitude, angular_frequency } => {
                Some((angular_frequency, self.structure.mass * amplitude * angular_frequency * angular_frequency))
            }
            _ => None,
        }
    }

    /// Omega, amplitude X and phase lag phi of the steady response of the linear structure (C2
    /// ignored) to its harmonic forcing F0 sin(Omega t) (Clough & Penzien eq. 3-11):
    /// x = X sin(Omega t - phi), X = F0 / sqrt((K - M Omega^2)^2 + (C1 Omega)^2),
    /// tan phi = C1 Omega / (K - M Omega^2).
    pub fn steady_response(&self) -> Option<(f64, f64, f64)> {
        let (omega, force) = self.harmonic_force()?;
        let s = &self.structure;
        let (elastic, viscous) = (s.stiffness - s.mass * omega * omega, s.linear_damping * omega);
        Some((omega, force / elastic.hypot(viscous), viscous.atan2(elastic)))
    }

    /// (x, v) at t on the steady response (`steady_response`).
    pub fn steady_state(&self, t: f64) -> Option<(f64, f64)> {
        let (omega, amplitude, phase) = self.steady_response()?;
        Some((amplitude * (omega * t - phase).sin(), amplitude * omega * (omega * t - phase).cos()))
    }

    /// Absolute motion of the mass, the one the tank rides: the state plus the base's motion.
    pub fn absolute_motion(&self, state: &StructureState, t: f64) -> MountMotion {
        let base = self.forcing.base_motion(t);
        MountMotion {
            displacement: state.x + base.displacement,
            velocity: state.v + base.velocity,
            acceleration: state.a + base.acceleration,
        }
    }

    /// The state at t + h from the state at t, the equation of motion enforced at t + h under
    /// the interface force `interface_force` (the tank's force at the end of the step).
    /// Pure: on failure nothing changes and the caller keeps its state.
    pub fn step(
        &self,
        state: &StructureState,
        t: f64,
        h: f64,
        interface_force: f64,
    ) -> Result<StructureState, StepError> {
        let force = interface_force + self.forcing.force(&self.structure, t + h);
        let (x, v, a) = (Vector1::new(state.x), Vector1::new(state.v), Vector1::new(state.a));
        // Predictors x~ = x + h v + (1/2 - beta) h^2 a, v~ = v + (1 - gamma) h a (eqs. 37-38).
        let (x_p, v_p) = (self.scheme.predict_position(&x, &v, &a, h)[0], self.scheme.predict_velocity(&v, &a, h)[0]);
        let at = |a_new: f64| {
            let a_new = Vector1::new(a_new);
            (
                self.scheme.correct_position(&Vector1::new(x_p), &a_new, h)[0],
                self.scheme.correct_velocity(&Vector1::new(v_p), &a_new, h)[0],
            )
        };
        let s = &self.structure;
        let scale = state.a.abs() + (force.abs() + s.internal_force(x_p, v_p).abs()) / s.mass;
        let mut a_new = state.a;
        for _ in 0..NEWTON_MAX_ITERATIONS {
            let (x_new, v_new) = at(a_new);
            // Residual of the equation of motion at t + h, R = M a + C1 v + C2 |v| v + K x - F,
            // with x = x~ + beta h^2 a, v = v~ + gamma h a;
            // dR/da = M + (C1 + 2 C2 |v|) gamma h + (K + m g l cos x) beta h^2.
            let residual = s.mass * a_new + s.internal_force(x_new, v_new) - force;
            let slope = s.mass
                + (s.linear_damping + 2.0 * s.quadratic_damping * v_new.abs()) * self.scheme.gamma * h
                + s.tangent_stiffness(x_new) * self.scheme.beta * h * h;
            let update = residual / slope;
            a_new -= update;
            if !a_new.is_finite() {
                return Err(StepError::NonFinite);
            }
            if update.abs() <= NEWTON_TOLERANCE * scale {
                let (x_new, v_new) = at(a_new);
                return Ok(StructureState { x: x_new, v: v_new, a: a_new });
            }
        }
        Err(StepError::NotConverged(NEWTON_MAX_ITERATIONS))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps from `initial` over `steps` steps of h with no interface force; the states at k h.
    fn march(oscillator: &Oscillator, initial: StructureState, h: f64, steps: usize) -> Vec<StructureState> {
        let mut states = vec![initial];
        for k in 0..steps {
            let next = oscillator.step(&states[k], k as f64 * h, h, 0.0).unwrap();
            states.push(next);
        }
        states
    }

    /// Underdamped free response from x0 at rest (e.g. Clough & Penzien, Dynamics of Structures,
    /// eq. 2-49): x = x0 e^{-zeta w t} (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t),
    /// w_d = w sqrt(1 - zeta^2).
    fn free_response(structure: &Structure, x0: f64, t: f64) -> f64 {
        let (w, zeta) = (structure.natural_frequency(), structure.damping_ratio());
        let root = (1.0 - zeta * zeta).sqrt();
        let wd = w * root;
        x0 * (-zeta * w * t).exp() * ((wd * t).cos() + zeta / root * (wd * t).sin())
    }

    fn free_decay_error(structure: Structure, h: f64, end: f64) -> f64 {
        let oscillator = Oscillator::new(structure, Forcing::None);
        let x0 = 1e-3;
        let steps = (end / h).round() as usize;
        let states = march(&oscillator, oscillator.state_at(0.0, x0, 0.0, 0.0), h, steps);
        states
            .iter()
            .enumerate()
            .map(|(k, s)| (s.x - free_response(&structure, x0, k as f64 * h)).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn seed_structure() {
        let s = Structure::seed();
        assert!((s.natural_frequency() - (1100.0f64 / 0.275).sqrt()).abs() < 1e-12);
        assert!((s.damping_ratio() - 0.003).abs() < 1e-15);
    }

    #[test]
    fn free_decay_follows_the_underdamped_response() {
        // The average-acceleration rule keeps the amplitude and lengthens the period by
        // (w h)^2 / 12 (Hughes 1983, sec. 9.1.3): over t the phase lags w t (w h)^2 / 12, so
        // |x - x_exact| <= x0 w t (w h)^2 / 12 to leading order.
        let (structure, h, end) = (Structure::seed(), 1e-4, 1.0);
        let w = structure.natural_frequency();
        let bound = 1e-3 * w * end * (w * h).powi(2) / 12.0;
        let error = free_decay_error(structure, h, end);
        assert!(error < bound, "error {error:e} over the phase-lag bound {bound:e}");
    }

    #[test]
    fn halving_the_step_quarters_the_error() {
        let ratio = free_decay_error(Structure::seed(), 2e-4, 0.5) / free_decay_error(Structure::seed(), 1e-4, 0.5);
        assert!((ratio - 4.0).abs() < 0.1, "ratio {ratio}");
    }

    #[test]
    fn harmonic_force_gives_the_steady_state_amplitude_and_phase() {
        // Steady state of the linear oscillator under F0 sin(W t), r = W / w (Clough & Penzien
        // eq. 3-11): x = X sin(W t - phi), X = (F0 / K) / sqrt((1 - r^2)^2 + (2 zeta r)^2),
        // tan phi = 2 zeta r / (1 - r^2). Started on it, the response has no transient.
        let structure = Structure::seed();
        let (f0, r) = (0.1, 0.8);
        let w = r * structure.natural_frequency();
        let zeta = structure.damping_ratio();
        let amplitude = f0 / structure.stiffness / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        let phase = (2.0 * zeta * r).atan2(1.0 - r * r);
        let exact = |t: f64| amplitude * (w * t - phase).sin();
        let oscillator = Oscillator::new(structure, Forcing::HarmonicForce { amplitude: f0, angular_frequency: w });
        let (h, end) = (1e-4, 1.0);
        let initial = oscillator.state_at(0.0, exact(0.0), amplitude * w * (-phase).cos(), 0.0);
        let (x_steady, v_steady) = oscillator.steady_state(0.0).unwrap();
        assert!(
            (x_steady - initial.x).abs() < 1e-15 * amplitude && (v_steady - initial.v).abs() < 1e-15 * amplitude * w
        );
        let states = march(&oscillator, initial, h, (end / h).round() as usize);
        // Same phase-lag bound as the free decay, at the forcing frequency.
        let bound = amplitude * w * end * (w * h).powi(2) / 12.0;
        let error = states.iter().enumerate().map(|(k, s)| (s.x - exact(k as f64 * h)).abs()).fold(0.0, f64::max);
        assert!(error < bound, "error {error:e}, bound {bound:e}");
    }

    #[test]
    fn base_motion_is_the_equivalent_force_and_the_tank_sees_the_absolute_acceleration() {
        let structure = Structure::seed();
        let (y, w) = (1e-3, 50.0);
        let oscillator = Oscillator::new(structure, Forcing::HarmonicBase { amplitude: y, angular_frequency: w });
        let t = 0.01;
        // With no relative displacement or velocity, spring and dashpot exert nothing: the mass's
        // absolute acceleration is 0 and its acceleration relative to the base is -y''.
        let state = oscillator.state_at(t, 0.0, 0.0, 0.0);
        assert!((state.a - y * w * w * (w * t).sin()).abs() < 1e-12);
        let motion = oscillator.absolute_motion(&state, t);
        assert!(motion.acceleration.abs() < 1e-12);
        assert_eq!(motion.displacement, y * (w * t).sin());
    }

    #[test]
    fn quadratic_damping_step_satisfies_the_equation_of_motion() {
        let structure = Structure::from_damping_ratio(0.275, 1100.0, 0.003, 50.0);
        let oscillator = Oscillator::new(structure, Forcing::None);
        let start = oscillator.state_at(0.0, 1e-3, 0.2, 0.01);
        let h = 1e-3;
        let end = oscillator.step(&start, 0.0, h, 0.01).unwrap();
        let residual = structure.mass * end.a + structure.internal_force(end.x, end.v) - 0.01;
        assert!(residual.abs() < 1e-12 * structure.stiffness * 1e-3, "residual {residual:e}");
        // Newmark's update (eqs. 37-38) with gamma = 1/2, beta = 1/4.
        assert!((end.v - (start.v + 0.5 * h * (start.a + end.a))).abs() < 1e-15);
        assert!((end.x - (start.x + h * start.v + 0.25 * h * h * (start.a + end.a))).abs() < 1e-15);
    }

    #[test]
    fn a_failed_step_reports_and_leaves_the_state() {
        let oscillator = Oscillator::new(Structure::seed(), Forcing::None);
        let start = oscillator.state_at(0.0, 1e-3, 0.0, 0.0);
        assert_eq!(oscillator.step(&start, 0.0, 1e-3, f64::NAN), Err(StepError::NonFinite));
    }

    #[test]
    fn table_interpolates_linearly_and_holds_its_ends() {
        let table = Forcing::Table(vec![(0.0, 1.0), (1.0, 3.0)]);
        let s = Structure::seed();
        assert_eq!([table.force(&s, -1.0), table.force(&s, 0.25), table.force(&s, 2.0)], [1.0, 1.5, 3.0]);
    }
}
