//! Where a batch kernel writes its results: a caller's buffer, or new elements of a `Vec`.
//!
//! Every kernel in [`crate::batch`] takes its output as `impl Output<O>`:
//!
//! * `&mut [O]`, `&mut [O; N]` or `&mut Vec<O>`: an existing buffer, overwritten in place
//!   (its length is the batch length);
//! * [`Append`]: `len` new elements pushed onto a `Vec`, each written exactly once — no zero
//!   fill first (which costs ~30 % of a memory-bound kernel at 10⁶ elements), no `unsafe`
//!   (std's `extend` and rayon's `par_extend` write the spare capacity), and a failed
//!   allocation is [`Error::OutOfMemory`] instead of an abort.
//!
//! ```
//! use quatkit::batch::{self, Append};
//! let q = [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
//! let mut inplace = [[0.0; 4]; 2];
//! batch::inverse(&q, &mut inplace)?;
//! let mut fresh = Vec::new();
//! batch::inverse(&q, Append::new(&mut fresh, 2))?;
//! assert_eq!(fresh, inplace);
//! # Ok::<(), quatkit::Error>(())
//! ```

pub use super::slots::Slots;
use crate::error::Error;
use rayon::prelude::*;
use std::mem::MaybeUninit;
use std::sync::atomic::{AtomicUsize, Ordering};

/// From this many elements on, work is split across rayon's threads (its start-up costs
/// ~12–15 µs here, about 30k quaternion products).
pub const PARALLEL_THRESHOLD: usize = 32 * 1024;

/// Elements per parallel task (at least; the last may be shorter).
pub const CHUNK: usize = 8 * 1024;

/// The shortest run of work of a kernel that goes parallel from `parallel_from` elements:
/// half of that, between 1024 and [`CHUNK`] elements.
pub fn run_length(parallel_from: usize) -> usize {
    (parallel_from / 2).clamp(1024, CHUNK)
}

/// Runs `run(start, part)` over `items` cut into runs of work: the whole of it on this thread
/// below `parallel_from` elements, else runs of [`run_length`] on rayon's threads (`start`
/// is the index of a run's first element). Every output that is a slice of elements or of
/// slots splits its work this way.
///
/// ```
/// let mut v = vec![0usize; 5000];
/// quatkit::batch::in_runs(&mut v, 2048, |start, part| part.iter_mut().enumerate().for_each(|(j, x)| *x = start + j));
/// assert!(v.iter().enumerate().all(|(i, &x)| x == i));
/// ```
pub fn in_runs<E: Send>(items: &mut [E], parallel_from: usize, run: impl Fn(usize, &mut [E]) + Sync + Send) {
    if items.len() < parallel_from {
        run(0, items);
    } else {
        let chunk = run_length(parallel_from);
        items.par_chunks_mut(chunk).enumerate().for_each(|(c, part)| run(c * chunk, part));
    }
}

/// Elements per block of [`Output::write_blocks_from`]'s default and of [`Append`].
pub const BLOCK: usize = 512;

/// One block of results, kept while an output takes them one by one.
struct Block<O> {
    start: usize,
    len: usize,
    buf: [O; BLOCK],
}

impl<O: Copy + Default> Block<O> {
    fn new() -> Self {
        Block { start: 0, len: 0, buf: [O::default(); BLOCK] }
    }

    /// Element `i` of `n`, filling the block that starts at `i` first if it is not held.
    #[inline(always)]
    fn get(&mut self, i: usize, n: usize, fill: impl FnOnce(usize, &mut [O])) -> O {
        if i.wrapping_sub(self.start) >= self.len {
            let len = BLOCK.min(n - i);
            fill(i, &mut self.buf[..len]);
            (self.start, self.len) = (i, len);
        }
        self.buf[i - self.start]
    }
}

/// The output of a batch kernel: `len()` elements, each written once by [`write_each`](Self::write_each).
pub trait Output<O: Send> {
    /// The number of elements the kernel produces.
    fn len(&self) -> usize;

    /// `true` when [`len`](Self::len) is 0.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Writes `f(&mut state, i)` to element `i` for every `i < len()`, in increasing `i`
    /// within each run of work, on rayon's threads from [`PARALLEL_THRESHOLD`] elements on.
    /// Each run of work starts with a fresh `state = init()` (a random generator, say), and
    /// runs are at least [`CHUNK`] elements long except the last.
    ///
    /// # Errors
    /// [`Error::OutOfMemory`] if a new buffer cannot be allocated ([`Append`] only).
    fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error>;

    /// As [`write_each_with`](Self::write_each_with), on rayon's threads from `parallel_from`
    /// elements on instead of [`PARALLEL_THRESHOLD`] (a kernel's own threshold, measured for
    /// its cost per element), in runs of at least [`run_length`]`(parallel_from)` elements.
    /// Implementations that do not override it use
    /// [`write_each_with`](Self::write_each_with)'s threshold.
    ///
    /// # Errors
    /// As [`write_each_with`](Self::write_each_with).
    fn write_each_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        f: impl Fn(&mut S, usize) -> O + Sync + Send,
    ) -> Result<(), Error>
    where
        Self: Sized,
    {
        let _ = parallel_from;
        self.write_each_with(init, f)
    }

    /// Writes every element by blocks: `fill(start, block)` writes elements
    /// `start .. start + block.len()` (any length; blocks in increasing order within a run of
    /// work), on rayon's threads from `parallel_from` elements on. Buffers are filled in
    /// place; an [`Append`] fills a small stack block and copies it onto the `Vec`.
    ///
    /// # Errors
    /// As [`write_each_with`](Self::write_each_with).
    fn write_blocks_from(self, parallel_from: usize, fill: impl Fn(usize, &mut [O]) + Sync + Send) -> Result<(), Error>
    where
        Self: Sized,
        O: Copy + Default,
    {
        self.write_blocks_with_from(parallel_from, || (), |_, start, block| fill(start, block))
    }

    /// As [`write_blocks_from`](Self::write_blocks_from), with a state per run of work:
    /// `fill(&mut state, start, block)`, `state = init()` at the start of each run (a random
    /// generator that carries on from block to block, say). The default (for other outputs)
    /// keeps one block of [`BLOCK`] elements per run of work and hands its elements to
    /// [`write_each_with_from`](Self::write_each_with_from).
    ///
    /// # Errors
    /// As [`write_each_with`](Self::write_each_with).
    fn write_blocks_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        fill: impl Fn(&mut S, usize, &mut [O]) + Sync + Send,
    ) -> Result<(), Error>
    where
        Self: Sized,
        O: Copy + Default,
    {
        let n = self.len();
        self.write_each_with_from(parallel_from, || (init(), Block::new()), |(state, block), i| block.get(i, n, |start, part| fill(state, start, part)))
    }

    /// Writes every element by runs of [`Slots`]: `fill(start, slots)` writes elements
    /// `start .. start + slots.len()` with [`Slots::write_from`] (any slot it leaves is set to
    /// `O::default()`), on rayon's threads from `parallel_from` elements on. Uninitialised
    /// outputs ([`Uninit`]) hand out their slots as they are — no zero fill, no block copied
    /// out; the default (for the other outputs) hands out the blocks of
    /// [`write_blocks_from`](Self::write_blocks_from).
    ///
    /// # Errors
    /// As [`write_each_with`](Self::write_each_with).
    fn write_slots_from(self, parallel_from: usize, fill: impl Fn(usize, &mut Slots<'_, O>) + Sync + Send) -> Result<(), Error>
    where
        Self: Sized,
        O: Copy + Default,
    {
        self.write_blocks_from(parallel_from, |start, block| {
            let mut slots = Slots::init(block);
            fill(start, &mut slots);
            slots.finish();
        })
    }

    /// Writes `f(i)` to element `i` for every `i < len()` (see [`write_each_with`](Self::write_each_with)).
    ///
    /// # Errors
    /// As [`write_each_with`](Self::write_each_with).
    fn write_each(self, f: impl Fn(usize) -> O + Sync + Send) -> Result<(), Error>
    where
        Self: Sized,
    {
        self.write_each_with(|| (), |_, i| f(i))
    }
}

impl<O: Send> Output<O> for &mut [O] {
    fn len(&self) -> usize {
        <[O]>::len(self)
    }

    fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        self.write_each_with_from(PARALLEL_THRESHOLD, init, f)
    }

    fn write_each_with_from<S>(self, parallel_from: usize, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        let run = |base: usize, chunk: &mut [O]| {
            let mut state = init();
            chunk.iter_mut().enumerate().for_each(|(j, o)| *o = f(&mut state, base + j));
        };
        in_runs(self, parallel_from, run);
        Ok(())
    }

    fn write_blocks_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        fill: impl Fn(&mut S, usize, &mut [O]) + Sync + Send,
    ) -> Result<(), Error>
    where
        O: Copy + Default,
    {
        in_runs(self, parallel_from, |start, part| fill(&mut init(), start, part));
        Ok(())
    }
}

/// Outputs that are a slice underneath (`&mut [O; N]`, `&mut Vec<O>`): every method is the
/// slice's.
macro_rules! output_as_slice {
    ($([$($generics:tt)*] $output:ty),+) => {$(
        impl<$($generics)*> Output<O> for $output {
            fn len(&self) -> usize {
                self.as_slice().len()
            }

            fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
                self.as_mut_slice().write_each_with(init, f)
            }

            fn write_each_with_from<S>(self, parallel_from: usize, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
                self.as_mut_slice().write_each_with_from(parallel_from, init, f)
            }

            fn write_blocks_with_from<S>(
                self,
                parallel_from: usize,
                init: impl Fn() -> S + Sync + Send,
                fill: impl Fn(&mut S, usize, &mut [O]) + Sync + Send,
            ) -> Result<(), Error>
            where
                O: Copy + Default,
            {
                self.as_mut_slice().write_blocks_with_from(parallel_from, init, fill)
            }
        }
    )+};
}

output_as_slice!([O: Send, const N: usize] &mut [O; N], [O: Send] &mut Vec<O>);

/// `len` new elements to push onto `vec`: the output of a kernel when there is no buffer
/// yet. The capacity is reserved with `try_reserve_exact`, so an impossible size is
/// [`Error::OutOfMemory`], not an abort.
#[derive(Debug)]
pub struct Append<'a, O> {
    vec: &'a mut Vec<O>,
    len: usize,
}

impl<'a, O> Append<'a, O> {
    /// `len` elements to be appended to `vec`.
    pub fn new(vec: &'a mut Vec<O>, len: usize) -> Self {
        Append { vec, len }
    }
}

impl<O: Send> Output<O> for Append<'_, O> {
    fn len(&self) -> usize {
        self.len
    }

    fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        self.write_each_with_from(PARALLEL_THRESHOLD, init, f)
    }

    fn write_each_with_from<S>(self, parallel_from: usize, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        let n = self.len;
        self.vec
            .try_reserve_exact(n)
            .map_err(|_| Error::OutOfMemory { bytes: n.saturating_mul(std::mem::size_of::<O>()) })?;
        if n < parallel_from {
            let mut state = init();
            self.vec.extend((0..n).map(|i| f(&mut state, i)));
        } else {
            // an indexed parallel iterator: rayon writes it straight into the reserved capacity
            self.vec.par_extend((0..n).into_par_iter().with_min_len(run_length(parallel_from)).map_init(init, f));
        }
        Ok(())
    }

    fn write_blocks_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        fill: impl Fn(&mut S, usize, &mut [O]) + Sync + Send,
    ) -> Result<(), Error>
    where
        O: Copy + Default,
    {
        let n = self.len;
        if n >= parallel_from {
            let (vec, len) = (self.vec, self.len);
            return Append { vec, len }.write_each_with_from(parallel_from, || (init(), Block::new()), |(state, block), i| {
                block.get(i, n, |start, part| fill(state, start, part))
            });
        }
        self.vec
            .try_reserve_exact(n)
            .map_err(|_| Error::OutOfMemory { bytes: n.saturating_mul(std::mem::size_of::<O>()) })?;
        let mut buf = [O::default(); BLOCK];
        let mut state = init();
        for start in (0..n).step_by(BLOCK) {
            let part = &mut buf[..BLOCK.min(n - start)];
            fill(&mut state, start, part);
            self.vec.extend_from_slice(part);
        }
        Ok(())
    }
}

/// Uninitialised slots to fill — the spare capacity of a `Vec` whose owner sets its length
/// afterwards — written in place with no per-element bookkeeping and no zero fill first.
/// Every write method writes every slot exactly once and only then sets the `filled` flag
/// given to [`new`](Self::new); an owner that makes the slots part of its `Vec` checks that
/// flag first (a kernel that returns without writing its output leaves it `false`).
///
/// ```
/// use quatkit::batch::{self, Uninit};
/// let q = [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
/// let mut v: Vec<[f64; 4]> = Vec::with_capacity(2);
/// let mut filled = false;
/// batch::inverse(&q, Uninit::new(&mut v.spare_capacity_mut()[..2], &mut filled))?;
/// assert!(filled);
/// // SAFETY: `filled`: both slots were written
/// unsafe { v.set_len(2) };
/// assert_eq!(v, [[0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0]]);
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Debug)]
pub struct Uninit<'a, O> {
    slots: &'a mut [MaybeUninit<O>],
    filled: &'a mut bool,
}

impl<'a, O> Uninit<'a, O> {
    /// `slots` to fill; `*filled` is `false` until a write method has written all of them.
    pub fn new(slots: &'a mut [MaybeUninit<O>], filled: &'a mut bool) -> Self {
        *filled = false;
        Uninit { slots, filled }
    }
}

impl<O: Send> Output<O> for Uninit<'_, O> {
    fn len(&self) -> usize {
        self.slots.len()
    }

    fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        self.write_each_with_from(PARALLEL_THRESHOLD, init, f)
    }

    fn write_each_with_from<S>(self, parallel_from: usize, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> O + Sync + Send) -> Result<(), Error> {
        let run = |base: usize, chunk: &mut [MaybeUninit<O>]| {
            let mut state = init();
            chunk.iter_mut().enumerate().for_each(|(j, o)| {
                o.write(f(&mut state, base + j));
            });
        };
        in_runs(self.slots, parallel_from, run);
        *self.filled = true;
        Ok(())
    }

    fn write_blocks_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        fill: impl Fn(&mut S, usize, &mut [O]) + Sync + Send,
    ) -> Result<(), Error>
    where
        O: Copy + Default,
    {
        // each run of work fills a stack block at a time and copies it into its slots
        let run = |base: usize, chunk: &mut [MaybeUninit<O>]| {
            let mut state = init();
            let mut buf = [O::default(); BLOCK];
            for (b, slots) in chunk.chunks_mut(BLOCK).enumerate() {
                let part = &mut buf[..slots.len()];
                fill(&mut state, base + b * BLOCK, part);
                slots.iter_mut().zip(part.iter()).for_each(|(o, v)| {
                    o.write(*v);
                });
            }
        };
        in_runs(self.slots, parallel_from, run);
        *self.filled = true;
        Ok(())
    }

    fn write_slots_from(self, parallel_from: usize, fill: impl Fn(usize, &mut Slots<'_, O>) + Sync + Send) -> Result<(), Error>
    where
        O: Copy + Default,
    {
        // `finish` initialises whatever `fill` did not write: every slot is written
        let run = |base: usize, part: &mut [MaybeUninit<O>]| {
            let mut slots = Slots::uninit(part);
            fill(base, &mut slots);
            slots.finish();
        };
        in_runs(self.slots, parallel_from, run);
        *self.filled = true;
        Ok(())
    }
}

/// Runs `f(i)?` for every output element. On failure the error of the *lowest* failing
/// index, wrapped by [`Error::at`], whichever thread found it; failed elements are written
/// as `O::default()` and the output is not to be used.
///
/// The hot loop only notes the lowest failing index (an atomic `fetch_min`, on the error
/// path alone); the error itself is made afterwards by evaluating `f` there once more (`f` is
/// a pure function of its index), so the loop carries no error value and stays tight.
pub(crate) fn try_fill<O: Send + Default>(
    out: impl Output<O>,
    f: impl Fn(usize) -> Result<O, Error> + Sync + Send,
) -> Result<(), Error> {
    try_fill_from(out, PARALLEL_THRESHOLD, f)
}

/// [`try_fill`], on rayon's threads from `parallel_from` elements on.
pub(crate) fn try_fill_from<O: Send + Default>(
    out: impl Output<O>,
    parallel_from: usize,
    f: impl Fn(usize) -> Result<O, Error> + Sync + Send,
) -> Result<(), Error> {
    let first = AtomicUsize::new(usize::MAX);
    out.write_each_with_from(parallel_from, || (), |_, i| match f(i) {
        Ok(o) => o,
        Err(_) => {
            first.fetch_min(i, Ordering::Relaxed);
            O::default()
        }
    })?;
    match first.into_inner() {
        usize::MAX => Ok(()),
        i => Err(match f(i) {
            Err(e) => e.at(i),
            Ok(_) => Error::InvalidArgument {
                what: "batch",
                message: format!("element {i} failed once and not when evaluated again (the function is not pure)"),
            },
        }),
    }
}
