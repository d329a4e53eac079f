//! The instruction set the pair loops run on, chosen at run time (issue 15, target 4).
//!
//! The shipped library is built for baseline x86-64 (SSE2), so that it loads on any x86-64
//! CPU. Each pass runs its per-particle gather through `Instructions::run`, which calls it
//! inside a function compiled for the widest instruction set the CPU has (pulp's dispatch: a
//! `#[target_feature]` clone per set, picked by the features detected once), and the gather,
//! inlined there, is compiled for that set.
//!
//! The results are bit-identical whatever the set: every pair sum keeps its order, and each
//! operation is the same IEEE operation, correctly rounded, in any encoding (Rust does not fuse
//! a multiply and an add into an FMA unless the code asks for one). `tests/vector_code.rs`
//! checks it on the default tank and the dam break.
//!
//! The unsafety of calling a function compiled for features the CPU may lack is pulp's: its
//! dispatch only calls the clone whose features it detected.

use crate::scene::VectorCode;
use crate::sph::neighbours::Dispatch;

/// The instruction set of a run's pair loops.
#[derive(Clone, Copy, Debug)]
pub struct Instructions(pulp::Arch);

impl Instructions {
    /// The widest set the CPU offers for `auto`, the baseline for `off`.
    pub fn choose(vector_code: VectorCode) -> Self {
        Self(match vector_code {
            VectorCode::Auto => pulp::Arch::new(),
            VectorCode::Off => pulp::Arch::Scalar,
        })
    }

    /// The set's name, for the run log.
    pub fn name(&self) -> &'static str {
        match self.0 {
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            pulp::Arch::V4(_) => "AVX-512",
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            pulp::Arch::V3(_) => "AVX2 with FMA",
            pulp::Arch::Scalar => "baseline",
            // another CPU family's vector set (pulp's Arch is non-exhaustive)
            _ => "the CPU's vector instructions",
        }
    }

    /// Runs `gather` compiled for the set. The gather must be inlined into the set's clone to
    /// be compiled for it: callers mark theirs `#[inline(always)]`.
    #[inline(always)]
    pub fn run<R>(&self, gather: impl FnOnce() -> R) -> R {
        self.0.dispatch(gather)
    }
}

impl Dispatch for Instructions {
    #[inline(always)]
    fn run<R>(&self, task: impl FnOnce() -> R) -> R {
        Instructions::run(self, task)
    }
}
