//! SIMD: the batch kernels several elements at a time, with the instruction set chosen at
//! run time.
//!
//! The hot kernels of [`crate::batch`] load `lanes` records at once into registers, one per
//! field (structure of arrays: 8 `f64` / 16 `f32` lanes with AVX-512, 4 / 8 with AVX2+FMA,
//! 2 / 4 with NEON), run the same formula as the scalar method lane by lane, and store the
//! results back. The instruction set is detected once ([`Level::detected`]) through
//! [`pulp`], which enters each kernel through a `#[target_feature]` function after checking
//! the CPU — safe code, no `target-cpu=native` needed. Without a SIMD instruction set (or with
//! `QUATKIT_SIMD=scalar`) the kernels run today's scalar loop over the methods of
//! [`Rotation`](crate::Rotation) and [`Quaternion`](crate::Quaternion), which stay the
//! reference every SIMD kernel is tested against.
//!
//! Guarantees are those of the scalar methods: every rotation returned is unit to 2 ulp, and
//! finite input never gives NaN or a spurious overflow. Lanes the vector formula cannot take
//! (huge or tiny norms, a non-finite or zero input, an angle beyond the range reduction of
//! the vectorised `sin`/`cos`) are found by a cheap vector test and recomputed by the scalar method, so results
//! and errors are those of the scalar path there.
//!
//! The level can be forced, for tests and comparisons: the environment variable
//! `QUATKIT_SIMD` (`scalar`, `avx2`, `avx512`, `neon`; read once, at the first batch call),
//! or [`set_level`] from Rust.
//!
//! ```
//! use quatkit::simd::{self, Level};
//! let detected = Level::detected();
//! simd::set_level(Level::Scalar).unwrap();
//! assert_eq!(simd::level(), Level::Scalar);
//! simd::set_level(detected).unwrap();
//! ```

mod lanes;
mod layout;
mod transpose;
pub(crate) mod angles;
pub(crate) mod euler;
pub(crate) mod interp;
pub(crate) mod math;
pub(crate) mod mean;
pub(crate) mod matrix;
pub(crate) mod random;
pub(crate) mod rigid;
pub(crate) mod rotation;
pub(crate) mod run;

pub(crate) use lanes::{Lanes, M, V};

use crate::error::Error;
use std::sync::atomic::{AtomicU8, Ordering};

/// An instruction set the batch kernels can run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// One element at a time: the scalar methods.
    Scalar,
    /// x86-64 AVX2 and FMA (x86-64-v3): 4 `f64` / 8 `f32` lanes.
    Avx2,
    /// x86-64 AVX-512 (x86-64-v4): 8 `f64` / 16 `f32` lanes.
    Avx512,
    /// AArch64 NEON: 2 `f64` / 4 `f32` lanes.
    Neon,
}

impl Level {
    /// The best level this CPU supports.
    pub fn detected() -> Level {
        match pulp::Arch::new() {
            #[cfg(target_arch = "x86_64")]
            pulp::Arch::V4(_) => Level::Avx512,
            #[cfg(target_arch = "x86_64")]
            pulp::Arch::V3(_) => Level::Avx2,
            #[cfg(target_arch = "aarch64")]
            pulp::Arch::Neon(_) => Level::Neon,
            _ => Level::Scalar,
        }
    }

    /// Whether this CPU can run the level.
    pub fn is_supported(self) -> bool {
        self == Level::Scalar || Isa::of(self).is_some()
    }

    /// The level named by `QUATKIT_SIMD`'s value: `scalar`, `avx2`, `avx512`, `neon`.
    pub fn from_name(name: &str) -> Option<Level> {
        match name.trim().to_ascii_lowercase().as_str() {
            "scalar" | "none" | "off" => Some(Level::Scalar),
            "avx2" => Some(Level::Avx2),
            "avx512" => Some(Level::Avx512),
            "neon" => Some(Level::Neon),
            _ => None,
        }
    }

    fn code(self) -> u8 {
        self as u8 + 1
    }

    fn from_code(c: u8) -> Level {
        [Level::Scalar, Level::Avx2, Level::Avx512, Level::Neon][usize::from(c - 1)]
    }
}

/// 0: not chosen yet; otherwise [`Level::code`].
static LEVEL: AtomicU8 = AtomicU8::new(0);

/// The level the batch kernels use: `QUATKIT_SIMD` if set to a supported level (read once),
/// else the detected one, unless [`set_level`] changed it.
pub fn level() -> Level {
    match LEVEL.load(Ordering::Relaxed) {
        0 => {
            let forced = std::env::var("QUATKIT_SIMD").ok().and_then(|v| Level::from_name(&v)).filter(|l| l.is_supported());
            let l = forced.unwrap_or_else(Level::detected);
            // a concurrent first call may have set it: keep whichever came first
            let _ = LEVEL.compare_exchange(0, l.code(), Ordering::Relaxed, Ordering::Relaxed);
            Level::from_code(LEVEL.load(Ordering::Relaxed))
        }
        c => Level::from_code(c),
    }
}

/// Makes every later batch call (on every thread) run at `level`: for tests that compare
/// the paths, and for benchmarks.
///
/// # Errors
/// [`Error::InvalidArgument`] if this CPU does not support `level`.
pub fn set_level(level: Level) -> Result<(), Error> {
    if !level.is_supported() {
        return Err(Error::InvalidArgument { what: "simd level", message: format!("{level:?} is not supported by this CPU") });
    }
    LEVEL.store(level.code(), Ordering::Relaxed);
    Ok(())
}

/// A supported instruction set, ready to enter (pulp's proof that the features are there).
#[derive(Clone, Copy)]
pub(crate) enum Isa {
    #[cfg(target_arch = "x86_64")]
    V3(pulp::x86::V3),
    #[cfg(target_arch = "x86_64")]
    V4(pulp::x86::V4),
    #[cfg(target_arch = "aarch64")]
    Neon(pulp::aarch64::Neon),
}

impl Isa {
    /// The instruction set of `level`, if it is not scalar and the CPU has it.
    pub(crate) fn of(level: Level) -> Option<Isa> {
        match level {
            #[cfg(target_arch = "x86_64")]
            Level::Avx2 => pulp::x86::V3::try_new().map(Isa::V3),
            #[cfg(target_arch = "x86_64")]
            Level::Avx512 => pulp::x86::V4::try_new().map(Isa::V4),
            #[cfg(target_arch = "aarch64")]
            Level::Neon => pulp::aarch64::Neon::try_new().map(Isa::Neon),
            _ => None,
        }
    }

    /// The instruction set batch kernels use now ([`level`]); `None` for the scalar path.
    #[inline]
    pub(crate) fn current() -> Option<Isa> {
        Isa::of(level())
    }

    /// Runs `op` compiled for this instruction set.
    #[inline(always)]
    pub(crate) fn dispatch<Op: pulp::WithSimd>(self, op: Op) -> Op::Output {
        match self {
            #[cfg(target_arch = "x86_64")]
            Isa::V3(s) => pulp::Simd::vectorize(s, op),
            #[cfg(target_arch = "x86_64")]
            Isa::V4(s) => pulp::Simd::vectorize(s, op),
            #[cfg(target_arch = "aarch64")]
            Isa::Neon(s) => pulp::Simd::vectorize(s, op),
        }
    }
}
