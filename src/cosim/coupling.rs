//! The co-simulation master of issue 4: the structure of `oscillator` carries a tank that some
//! co-simulation slave (the packaged SloshingTank.fmu, through any FMI importer) steps. The tank
//! is a trait object so that the master knows nothing of FMI.
//!
//! Per communication step [t, t + h]:
//! - explicit (sequential staggered): the tank gets the structure's absolute motion at t,
//!   steps, and its force at t + h drives the structure's step;
//! - implicit: the interface force over the step is iterated to a fixed point, the tank rolled
//!   back to t before each retry, with Aitken's dynamic relaxation.

use crate::cosim::oscillator::{MountMotion, Oscillator, StepError, StructureState};

#[derive(Clone, Debug, thiserror::Error)]
pub enum CouplingError {
    #[error("tank: {0}")]
    Tank(String),
    #[error("structure at t = {t} s: {source}")]
    Structure { t: f64, source: StepError },
    #[error(
        "implicit coupling did not converge at t = {t} s in {iterations} iterations (force residual {residual:e} N)"
    )]
    NotConverged { t: f64, iterations: usize, residual: f64 },
}

/// What the master needs of the tank: the motion of the structure's one coordinate in (a
/// translation along x or a rotation about y), the liquid's generalized force on that
/// coordinate out (a force or a moment), a few outputs to record, and a roll-back point.
pub trait CoupledTank {
    /// Names of the values `outputs` returns, in order.
    fn output_names(&self) -> Vec<String>;
    /// The structure's motion at the communication point t and its rate over the coming step:
    /// the tank is to move with each component c(s) = c + rate (s - t) until t + h (a tank
    /// driven by the acceleration alone reads only that).
    fn set_motion(&mut self, motion: &MountMotion, rate: &MountMotion) -> Result<(), CouplingError>;
    /// Advances the tank from t to t + h.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CouplingError>;
    /// Generalized force of the liquid on the structure's coordinate: the force along x [N], or
    /// the moment about the pivot [N m].
    fn force(&mut self) -> Result<f64, CouplingError>;
    fn outputs(&mut self) -> Result<Vec<f64>, CouplingError>;
    /// Remembers the present state, replacing the one remembered before.
    fn save_state(&mut self) -> Result<(), CouplingError>;
    /// Returns to the state last saved.
    fn restore_state(&mut self) -> Result<(), CouplingError>;
}

/// No tank: the bare structure, through the same master loop.
pub struct NoTank;

impl CoupledTank for NoTank {
    fn output_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn set_motion(&mut self, _: &MountMotion, _: &MountMotion) -> Result<(), CouplingError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64) -> Result<(), CouplingError> {
        Ok(())
    }
    fn force(&mut self) -> Result<f64, CouplingError> {
        Ok(0.0)
    }
    fn outputs(&mut self) -> Result<Vec<f64>, CouplingError> {
        Ok(Vec::new())
    }
    fn save_state(&mut self) -> Result<(), CouplingError> {
        Ok(())
    }
    fn restore_state(&mut self) -> Result<(), CouplingError> {
        Ok(())
    }
}

/// Settings of the implicit coupling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Implicit {
    /// Converged when |F_tank - F| <= relative_tolerance |F_tank| + absolute_tolerance.
    pub relative_tolerance: f64,
    pub absolute_tolerance: f64,
    pub max_iterations: usize,
    /// Relaxation factor of each step's first update, before Aitken has two residuals.
    pub initial_relaxation: f64,
    pub input: Input,
}

impl Default for Implicit {
    fn default() -> Self {
        Self {
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-12,
            max_iterations: 50,
            initial_relaxation: 0.5,
            input: Input::Hold,
        }
    }
}

/// The motion an implicit step gives the tank over [t, t + h]. The structure takes the
/// interface force as its force at t + h, so each input is second order in h with its own
/// interface force and first order with the other (docs/coupling.md, examples/coupling_order.rs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// The structure's motion at t + h, held over the step (zero-order hold): the tank's
    /// answer is then centred on t + h / 2, as is the step's mean force (`force.x`).
    Hold,
    /// A linear ramp from the motion at t to that at t + h, through the FMU's input
    /// derivatives (fmi2SetRealInputDerivatives): pairs with the force at t + h
    /// (`force_instant.x`).
    Ramp,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scheme {
    Explicit,
    Implicit(Implicit),
}

/// One communication point.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub state: StructureState,
    /// The tank's force at t [N]: the one the structure was stepped with (explicit), or within
    /// the coupling tolerance of it (implicit).
    pub force: f64,
    /// The tank's outputs (`CoupledTank::output_names`).
    pub outputs: Vec<f64>,
}

/// A coupled run: the samples from t = 0 and the coupling iterations of each step (1 for
/// explicit); a run that failed on the way keeps the samples up to the last good step and the
/// reason in `stopped`.
#[derive(Clone, Debug, Default)]
pub struct Run {
    pub samples: Vec<Sample>,
    pub iterations: Vec<usize>,
    pub stopped: Option<CouplingError>,
}

impl Run {
    /// The run if it reached its end time, else why it stopped.
    pub fn completed(self) -> Result<Self, CouplingError> {
        match self.stopped {
            Some(error) => Err(error),
            None => Ok(self),
        }
    }
    pub fn mean_iterations(&self) -> f64 {
        self.iterations.iter().sum::<usize>() as f64 / self.iterations.len().max(1) as f64
    }
    pub fn max_iterations(&self) -> usize {
        self.iterations.iter().copied().max().unwrap_or(0)
    }
    pub fn times(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.t).collect()
    }
    pub fn displacements(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.state.x).collect()
    }
    /// The largest |x - x_fine| at this run's communication points, `fine` a run with half
    /// the communication step (every second of its samples): the change of a step halving.
    pub fn change_on_halving(&self, fine: &Run) -> f64 {
        let every_second = fine.samples.iter().step_by(2);
        self.samples.iter().zip(every_second).map(|(c, f)| (c.state.x - f.state.x).abs()).fold(0.0, f64::max)
    }
    /// Damped angular frequency and damping ratio of the displacement
    /// (`analysis::damped_frequency`), for a free decay.
    pub fn damped_frequency(&self) -> Option<(f64, f64)> {
        crate::cosim::analysis::damped_frequency(&self.times(), &self.displacements())
    }
}

/// Runs the structure and the tank from x0, v0 at t = 0 to `end_time` with communication step h.
/// The tank must be initialised at t = 0. Fails only if the tank cannot be read at t = 0; a
/// failure later stops the run (`Run::stopped`).
pub fn run(
    oscillator: &Oscillator,
    tank: &mut dyn CoupledTank,
    x0: f64,
    v0: f64,
    h: f64,
    end_time: f64,
    scheme: Scheme,
) -> Result<Run, CouplingError> {
    let force = tank.force()?;
    let mut sample = Sample { t: 0.0, state: oscillator.state_at(0.0, x0, v0, force), force, outputs: tank.outputs()? };
    let steps = (end_time / h).round() as usize;
    let mut run = Run { samples: Vec::with_capacity(steps + 1), iterations: Vec::with_capacity(steps), stopped: None };
    for k in 0..steps {
        match communication_step(oscillator, tank, &sample, k as f64 * h, h, scheme) {
            Ok((next, iterations)) => {
                run.samples.push(std::mem::replace(&mut sample, next));
                run.iterations.push(iterations);
            }
            Err(error) => {
                run.stopped = Some(error);
                break;
            }
        }
    }
    run.samples.push(sample);
    Ok(run)
}

/// The sample at t + h from that at t, and the coupling iterations it took.
fn communication_step(
    oscillator: &Oscillator,
    tank: &mut dyn CoupledTank,
    sample: &Sample,
    t: f64,
    h: f64,
    scheme: Scheme,
) -> Result<(Sample, usize), CouplingError> {
    let (state, force, iterations) = match scheme {
        Scheme::Explicit => explicit_step(oscillator, tank, &sample.state, t, h)?,
        Scheme::Implicit(settings) => implicit_step(oscillator, tank, &sample.state, sample.force, t, h, &settings)?,
    };
    Ok((Sample { t: t + h, state, force, outputs: tank.outputs()? }, iterations))
}

fn structure_step(
    oscillator: &Oscillator,
    state: &StructureState,
    t: f64,
    h: f64,
    force: f64,
) -> Result<StructureState, CouplingError> {
    oscillator.step(state, t, h, force).map_err(|source| CouplingError::Structure { t, source })
}

/// Sequential staggered step: the tank moves with the structure's acceleration at t, the
/// structure then steps with the tank's force at t + h.
fn explicit_step(
    oscillator: &Oscillator,
    tank: &mut dyn CoupledTank,
    state: &StructureState,
    t: f64,
    h: f64,
) -> Result<(StructureState, f64, usize), CouplingError> {
    tank.set_motion(&oscillator.absolute_motion(state, t), &MountMotion::default())?;
    tank.do_step(t, h)?;
    let force = tank.force()?;
    Ok((structure_step(oscillator, state, t, h, force)?, force, 1))
}

/// Fixed-point iteration on the interface force F of the step, predicted by the force at t.
/// Each iterate steps the structure with F; the tank, rolled back to t, steps with the
/// structure's motion at t + h, and returns F_tank; the residual r = F_tank - F updates
/// F += omega r. The end-of-step acceleration makes the converged step the monolithic Newmark
/// step of structure and tank for a tank whose force follows its acceleration at once (an added
/// mass). The liquid responds to the whole acceleration history: each `Input` gives it to
/// second order in h with the interface force it pairs with, and to first with the other.
fn implicit_step(
    oscillator: &Oscillator,
    tank: &mut dyn CoupledTank,
    state: &StructureState,
    force_at_t: f64,
    t: f64,
    h: f64,
    settings: &Implicit,
) -> Result<(StructureState, f64, usize), CouplingError> {
    tank.save_state()?;
    let mut force = force_at_t;
    let mut relaxation = settings.initial_relaxation;
    let mut previous_residual = None;
    let mut residual = f64::NAN;
    let start = oscillator.absolute_motion(state, t);
    for iteration in 1..=settings.max_iterations {
        let trial = structure_step(oscillator, state, t, h, force)?;
        if iteration > 1 {
            tank.restore_state()?;
        }
        let end = oscillator.absolute_motion(&trial, t + h);
        match settings.input {
            Input::Hold => tank.set_motion(&end, &MountMotion::default())?,
            Input::Ramp => tank.set_motion(&start, &start.ramp_to(&end, h))?,
        }
        tank.do_step(t, h)?;
        let tank_force = tank.force()?;
        residual = tank_force - force;
        if residual.abs() <= settings.relative_tolerance * tank_force.abs() + settings.absolute_tolerance {
            return Ok((trial, tank_force, iteration));
        }
        if let Some(previous) = previous_residual {
            relaxation = aitken(relaxation, previous, residual);
        }
        force += relaxation * residual;
        previous_residual = Some(residual);
    }
    Err(CouplingError::NotConverged { t, iterations: settings.max_iterations, residual })
}

/// Aitken's dynamic relaxation (docs/formulation.md eq. 67; Irons & Tuck 1969; Küttler & Wall 2008, their eq. 44), scalar form:
/// omega_{k+1} = -omega_k r_k / (r_{k+1} - r_k). Keeps omega when the residual did not change.
fn aitken(relaxation: f64, previous_residual: f64, residual: f64) -> f64 {
    let change = residual - previous_residual;
    if change == 0.0 { relaxation } else { -relaxation * previous_residual / change }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::oscillator::{Forcing, Structure};

    /// A rigid mass m riding on the structure, F = -m a: the coupled system is the structure
    /// with mass M + m, whose frequency is sqrt(K / (M + m)).
    struct RigidMass {
        mass: f64,
        acceleration: f64,
        rate: f64,
        saved: f64,
    }

    impl CoupledTank for RigidMass {
        fn output_names(&self) -> Vec<String> {
            vec!["acceleration".into()]
        }
        fn set_motion(&mut self, motion: &MountMotion, rate: &MountMotion) -> Result<(), CouplingError> {
            (self.acceleration, self.rate) = (motion.acceleration, rate.acceleration);
            Ok(())
        }
        fn do_step(&mut self, _: f64, h: f64) -> Result<(), CouplingError> {
            self.acceleration += self.rate * h;
            Ok(())
        }
        fn force(&mut self) -> Result<f64, CouplingError> {
            Ok(-self.mass * self.acceleration)
        }
        fn outputs(&mut self) -> Result<Vec<f64>, CouplingError> {
            Ok(vec![self.acceleration])
        }
        fn save_state(&mut self) -> Result<(), CouplingError> {
            self.saved = self.acceleration;
            Ok(())
        }
        fn restore_state(&mut self) -> Result<(), CouplingError> {
            self.acceleration = self.saved;
            Ok(())
        }
    }

    /// With a rigid mass m on board, the converged implicit steps are the Newmark steps of the
    /// monolithic structure of mass M + m (same equations at t + h), started consistently
    /// (a(0) = -K x0 / (M + m)). Each step's force is off by at most the relative tolerance, and
    /// the stable scheme adds such errors up at most linearly: |x - x_monolithic| <= N tol x0.
    #[test]
    fn implicit_coupling_with_a_rigid_mass_is_the_monolithic_structure() {
        let structure = Structure::from_damping_ratio(0.275, 1100.0, 0.003, 0.0);
        let added = 0.5 * structure.mass;
        let monolithic = Oscillator::new(Structure { mass: structure.mass + added, ..structure }, Forcing::None);
        let (x0, h, steps) = (1e-3, 1e-4, 2000);
        let expected = super::run(&monolithic, &mut NoTank, x0, 0.0, h, steps as f64 * h, Scheme::Explicit)
            .and_then(Run::completed)
            .unwrap();
        let a0 = expected.samples[0].state.a;
        let mut tank = RigidMass { mass: added, acceleration: a0, rate: 0.0, saved: a0 };
        let settings = Implicit { relative_tolerance: 1e-12, absolute_tolerance: 0.0, ..Implicit::default() };
        let coupled = super::run(
            &Oscillator::new(structure, Forcing::None),
            &mut tank,
            x0,
            0.0,
            h,
            steps as f64 * h,
            Scheme::Implicit(settings),
        )
        .and_then(Run::completed)
        .unwrap();
        let bound = steps as f64 * settings.relative_tolerance * x0;
        for (c, m) in coupled.samples.iter().zip(&expected.samples) {
            assert!(
                (c.state.x - m.state.x).abs() <= bound,
                "t = {}: x = {:e}, monolithic {:e}",
                c.t,
                c.state.x,
                m.state.x
            );
        }
        assert!(
            coupled.max_iterations() > 1 && coupled.max_iterations() < settings.max_iterations,
            "{}",
            coupled.max_iterations()
        );
    }

    #[test]
    fn aitken_solves_a_linear_fixed_point_in_one_update() {
        // F -> T(F) = c F + d has r(F) = (c - 1) F + d; two residuals give the secant root.
        let (c, d) = (-3.0, 2.0);
        let residual = |f: f64| c * f + d - f;
        let (f0, omega0) = (0.0, 0.5);
        let f1 = f0 + omega0 * residual(f0);
        let omega1 = aitken(omega0, residual(f0), residual(f1));
        let f2 = f1 + omega1 * residual(f1);
        assert!((f2 - d / (1.0 - c)).abs() < 1e-15, "{f2}");
    }

    #[test]
    fn no_tank_is_the_bare_structure() {
        let oscillator = Oscillator::new(Structure::seed(), Forcing::None);
        let run =
            run(&oscillator, &mut NoTank, 1e-3, 0.0, 1e-3, 0.01, Scheme::Explicit).and_then(Run::completed).unwrap();
        let mut state = oscillator.state_at(0.0, 1e-3, 0.0, 0.0);
        for k in 0..10 {
            state = oscillator.step(&state, k as f64 * 1e-3, 1e-3, 0.0).unwrap();
        }
        assert_eq!(run.samples.last().unwrap().state, state);
        assert_eq!(run.iterations, vec![1; 10]);
    }
}
