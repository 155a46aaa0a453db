//! The loops that run a lane kernel over a batch: the batch's [`Output`] hands out blocks
//! ([`Output::write_blocks_from`]: a buffer's own runs of work, or a small stack block copied
//! onto a new `Vec`), and each block is computed `lanes` at a time inside one dispatch into
//! the vector code (the last group padded with its last element, so every element goes
//! through the same vector formula wherever it sits).
//!
//! A kernel returns, with its lanes, a mask of the lanes its vector formula is valid for;
//! the other lanes (rare: huge or tiny norms, zero or non-finite input) are recomputed by
//! the kernel's scalar reference, whose errors are reported as the scalar maps report them
//! (the lowest failing index, [`Error::AtIndex`]).

use super::layout::{Elem, MAX_LANES};
use super::{Isa, Lanes, M};
use crate::batch::kernel::Arg;
use crate::batch::{try_fill_from, Output, PARALLEL_THRESHOLD};
use crate::error::Error;
use pulp::{Simd, WithSimd};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Batches shorter than this run the scalar method: for one or a few elements, entering the
/// vector code (dispatch, padding a lane group) costs more than it saves (a single Python
/// `apply` took 0.53 µs through the lanes, 0.36 µs scalar).
pub(crate) const SIMD_FROM: usize = 16;

/// The registers of a record type `A` for instruction set `S`.
pub(crate) type Regs<S, T, A> = <A as Elem<T>>::R<S>;

/// A lane kernel of one input.
pub(crate) trait Kernel1<T: Lanes>: Sync {
    /// From this many elements on, the batch runs on rayon's threads (measured per kernel:
    /// bench/README.md).
    const PARALLEL_FROM: usize = PARALLEL_THRESHOLD;
    type A: Elem<T>;
    type O: Elem<T> + Default + Send;
    /// `lanes` results, and the lanes for which they are valid.
    fn lanes<S: Simd>(&self, s: S, a: Regs<S, T, Self::A>) -> (Regs<S, T, Self::O>, M<S, T>);
    /// The scalar reference, for the lanes the vector formula cannot take and the scalar level.
    fn scalar(&self, a: Self::A) -> Result<Self::O, Error>;
}

/// A lane kernel of two inputs.
pub(crate) trait Kernel2<T: Lanes>: Sync {
    /// From this many elements on, the batch runs on rayon's threads (measured per kernel:
    /// bench/README.md).
    const PARALLEL_FROM: usize = PARALLEL_THRESHOLD;
    type A: Elem<T>;
    type B: Elem<T>;
    type O: Elem<T> + Default + Send;
    fn lanes<S: Simd>(&self, s: S, a: Regs<S, T, Self::A>, b: Regs<S, T, Self::B>) -> (Regs<S, T, Self::O>, M<S, T>);
    fn scalar(&self, a: Self::A, b: Self::B) -> Result<Self::O, Error>;
}

/// A lane kernel of three inputs.
pub(crate) trait Kernel3<T: Lanes>: Sync {
    /// From this many elements on, the batch runs on rayon's threads (measured per kernel:
    /// bench/README.md).
    const PARALLEL_FROM: usize = PARALLEL_THRESHOLD;
    type A: Elem<T>;
    type B: Elem<T>;
    type C: Elem<T>;
    type O: Elem<T> + Default + Send;
    fn lanes<S: Simd>(&self, s: S, a: Regs<S, T, Self::A>, b: Regs<S, T, Self::B>, c: Regs<S, T, Self::C>) -> (Regs<S, T, Self::O>, M<S, T>);
    fn scalar(&self, a: Self::A, b: Self::B, c: Self::C) -> Result<Self::O, Error>;
}

impl<A: Copy> Arg<'_, A> {
    /// The registers of elements `i .. i + lanes`; of `i .. i + m` padded with element
    /// `i + m − 1` when `m < lanes`.
    #[inline(always)]
    fn regs<S: Simd, T: Lanes>(&self, s: S, i: usize, m: usize) -> A::R<S>
    where
        A: Elem<T>,
    {
        let l = T::lanes::<S>();
        match *self {
            Arg::One(x) => A::splat(s, x),
            Arg::Each(xs) if m == l => A::load(s, &xs[i..i + l]),
            Arg::Each(xs) => {
                let mut pad = [xs[i + m - 1]; MAX_LANES];
                pad[..m].copy_from_slice(&xs[i..i + m]);
                A::load(s, &pad[..l])
            }
        }
    }
}

/// Writes `lanes` results `r` (valid where `ok`) to `out` (the first `m` of them), and
/// recomputes the invalid lanes with `scalar`, noting failures in `first`.
#[inline(always)]
fn put<S: Simd, T: Lanes, O: Elem<T> + Default>(
    s: S,
    r: O::R<S>,
    ok: M<S, T>,
    out: &mut [O],
    base: usize,
    first: &AtomicUsize,
    scalar: impl Fn(usize) -> Result<O, Error>,
) {
    let (l, m) = (T::lanes::<S>(), out.len());
    if m == l {
        O::store(s, r, out);
    } else {
        let mut tmp = [O::default(); MAX_LANES];
        O::store(s, r, &mut tmp[..l]);
        out.copy_from_slice(&tmp[..m]);
    }
    if !ok.all() {
        fix_lanes(ok, out, base, first, scalar);
    }
}

/// The slow path of [`put`]: the records whose lane's vector result is not valid.
#[cold]
#[inline(never)]
fn fix_lanes<S: Simd, T: Lanes, O: Copy + Default>(ok: M<S, T>, out: &mut [O], base: usize, first: &AtomicUsize, scalar: impl Fn(usize) -> Result<O, Error>) {
    for (k, o) in out.iter_mut().enumerate() {
        if !ok.lane(k) {
            *o = match scalar(base + k) {
                Ok(v) => v,
                Err(_) => {
                    first.fetch_min(base + k, Ordering::Relaxed);
                    O::default()
                }
            };
        }
    }
}

/// The error at the lowest failing index, remade by the scalar reference.
fn failure<O>(first: AtomicUsize, scalar: impl Fn(usize) -> Result<O, Error>) -> Result<(), Error> {
    match first.into_inner() {
        usize::MAX => Ok(()),
        i => Err(match scalar(i) {
            Err(e) => e.at(i),
            Ok(_) => Error::InvalidArgument { what: "batch", message: format!("element {i} failed once and not when evaluated again") },
        }),
    }
}

macro_rules! runner {
    ($(#[$doc:meta])* $run:ident, $kernel:ident, $block:ident, $($arg:ident: $ty:ident),+) => {
        struct $block<'a, T: Lanes, K: $kernel<T>> {
            k: &'a K,
            $($arg: Arg<'a, K::$ty>,)+
            start: usize,
            out: &'a mut [K::O],
            first: &'a AtomicUsize,
        }

        impl<T: Lanes, K: $kernel<T>> WithSimd for $block<'_, T, K> {
            type Output = ();
            #[inline(always)]
            fn with_simd<S: Simd>(self, s: S) {
                let l = T::lanes::<S>();
                let $block { k, $($arg,)+ start, out, first } = self;
                // two groups of lanes per step, both computed before either is stored: their
                // dependency chains (atan2's divisions and polynomial, sin/cos) overlap
                let mut pairs = out.chunks_exact_mut(2 * l);
                let mut i = start;
                for pair in &mut pairs {
                    let (lo, hi) = pair.split_at_mut(l);
                    let (r0, ok0) = k.lanes(s, $($arg.regs::<S, T>(s, i, l)),+);
                    let (r1, ok1) = k.lanes(s, $($arg.regs::<S, T>(s, i + l, l)),+);
                    put(s, r0, ok0, lo, i, first, |j| k.scalar($($arg.at(j)),+));
                    put(s, r1, ok1, hi, i + l, first, |j| k.scalar($($arg.at(j)),+));
                    i += 2 * l;
                }
                for chunk in pairs.into_remainder().chunks_mut(l) {
                    let m = chunk.len();
                    let (r, ok) = k.lanes(s, $($arg.regs::<S, T>(s, i, m)),+);
                    put(s, r, ok, chunk, i, first, |j| k.scalar($($arg.at(j)),+));
                    i += m;
                }
            }
        }

        $(#[$doc])*
        pub(crate) fn $run<T: Lanes, K: $kernel<T>>(k: K, $($arg: (&'static str, &[K::$ty]),)+ out: impl Output<K::O>) -> Result<(), Error> {
            let n = out.len();
            $(let $arg = Arg::new($arg.0, $arg.1, n)?;)+
            let isa = if n < SIMD_FROM { None } else { Isa::current() };
            let Some(isa) = isa else {
                return try_fill_from(out, K::PARALLEL_FROM, |i| k.scalar($($arg.at(i)),+));
            };
            let first = AtomicUsize::new(usize::MAX);
            out.write_blocks_from(K::PARALLEL_FROM, |start, part| {
                isa.dispatch($block { k: &k, $($arg,)+ start, out: part, first: &first });
            })?;
            failure(first, |i| k.scalar($($arg.at(i)),+))
        }
    };
}

runner!(
    /// `out[i] = k(a[i])`, `lanes` at a time on the current [`Isa`], or the scalar reference.
    run1, Kernel1, Block1, a: A
);
runner!(
    /// `out[i] = k(a[i], b[i])`, broadcasting length-1 inputs.
    run2, Kernel2, Block2, a: A, b: B
);
runner!(
    /// `out[i] = k(a[i], b[i], c[i])`, broadcasting length-1 inputs.
    run3, Kernel3, Block3, a: A, b: B, c: C
);

/// `out[i] = k(a[i])` for one block on `isa`, every element through the lanes whatever the
/// block's length (the last group padded): for a kernel whose results must not depend on
/// how a batch is cut into blocks (the random rotations, whose blocks follow the
/// generator's streams, [`crate::batch::random`]).
///
/// # Panics
/// If `a` and `out` differ in length (the caller sizes both).
pub(crate) fn lanes1<T: Lanes, K: Kernel1<T>>(isa: Isa, k: &K, a: &[K::A], out: &mut [K::O]) -> Result<(), Error> {
    assert_eq!(a.len(), out.len(), "lanes1: input and output lengths");
    let first = AtomicUsize::new(usize::MAX);
    isa.dispatch(Block1 { k, a: Arg::Each(a), start: 0, out, first: &first });
    failure(first, |i| k.scalar(a[i]))
}
