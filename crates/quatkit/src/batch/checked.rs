//! Elementwise maps whose results are checked for overflow without the cost of a `Result`
//! per element: the hot kernels (`apply`, `+ − ×`, `norm`) write every result, note the
//! lowest index whose result is not finite although its inputs are, and report that element
//! as [`Error::Overflow`] (wrapped in [`Error::AtIndex`]) once the batch is done. The output
//! is then partly written, as for every failing kernel.
//!
//! Broadcasting and length errors are those of the other kernels: an input of length 1 is
//! broadcast, any other length must be the output's ([`Error::LengthMismatch`]).

use super::output::{run_length, Output, Slots, PARALLEL_THRESHOLD};
use rayon::prelude::*;
use crate::error::Error;
use crate::real::Real;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `true` when every value is finite: a branch-free pass (it vectorises; an early-exit
/// search does not), block by block, on rayon's threads from [`PARALLEL_THRESHOLD`] values on
/// (one thread's pass over the 3·10⁶ angles of 10⁶ Euler triples was 8 % of a two-thread
/// `from_euler`).
///
/// ```
/// assert!(quatkit::batch::all_finite(&[1.0, -2.0, f64::MAX]));
/// assert!(!quatkit::batch::all_finite(&[1.0, f64::NAN]));
/// ```
pub fn all_finite<T: Real>(values: &[T]) -> bool {
    all_in_blocks(values, |v| v.all_finite_flag())
}

/// `true` when every value is finite and not negative (weights), by the same passes as
/// [`all_finite`].
///
/// ```
/// assert!(quatkit::batch::all_finite_non_negative(&[0.0, -0.0, 2.0, f64::MAX]));
/// assert!(!quatkit::batch::all_finite_non_negative(&[1.0, -1e-300]));
/// assert!(!quatkit::batch::all_finite_non_negative(&[f64::NAN]));
/// ```
pub fn all_finite_non_negative<T: Real>(values: &[T]) -> bool {
    all_in_blocks(values, |v| (v >= T::zero()) & (v <= T::max_value()))
}

/// `flag` of every value, combined with `&` without a branch (so that it vectorises) over
/// blocks of 256, the blocks on rayon's threads from [`PARALLEL_THRESHOLD`] values on.
#[inline]
fn all_in_blocks<T: Real>(values: &[T], flag: impl Fn(T) -> bool + Sync) -> bool {
    let blocks = |c: &[T]| c.chunks(256).all(|b| b.iter().fold(true, |ok, &v| ok & flag(v)));
    if values.len() < PARALLEL_THRESHOLD {
        blocks(values)
    } else {
        values.par_chunks(run_length(PARALLEL_THRESHOLD)).all(blocks)
    }
}

/// Values whose finiteness is checked: scalars and arrays of them.
pub(crate) trait AllFinite: Copy {
    /// `true` when every component is finite.
    fn all_finite(&self) -> bool;
    /// The same answer without a branch (`|c| ≤ max` for every component, combined with `&`):
    /// a loop over a block of results tests them all in vector registers.
    fn all_finite_flag(&self) -> bool;
}

impl<T: Real> AllFinite for T {
    #[inline]
    fn all_finite(&self) -> bool {
        self.is_finite()
    }
    #[inline]
    fn all_finite_flag(&self) -> bool {
        self.abs() <= T::max_value()
    }
}

impl<T: Real, const N: usize> AllFinite for [T; N] {
    #[inline]
    fn all_finite(&self) -> bool {
        // one test on the sum first (∞ and NaN propagate; a finite sum of finite values is
        // the common case), the components only when it fails
        let s = self.iter().fold(T::zero(), |s, &c| s + c);
        s.is_finite() || self.iter().all(|c| c.is_finite())
    }
    #[inline]
    fn all_finite_flag(&self) -> bool {
        self.iter().fold(true, |ok, c| ok & c.all_finite_flag())
    }
}

/// `data` against an output of length `n`: length 1 or `n`.
fn check_len<A>(what: &'static str, data: &[A], n: usize) -> Result<(), Error> {
    match data.len() {
        l if l == n || l == 1 => Ok(()),
        found => Err(Error::LengthMismatch { what, expected: n, found }),
    }
}

/// Element `i` of a broadcast input.
#[inline(always)]
fn at<A: Copy>(data: &[A], i: usize) -> A {
    if data.len() == 1 {
        data[0]
    } else {
        data[i]
    }
}

/// The lowest index noted, across threads.
struct FirstBad(AtomicUsize);

impl FirstBad {
    fn new() -> Self {
        FirstBad(AtomicUsize::new(usize::MAX))
    }

    #[cold]
    fn note(&self, i: usize) {
        self.0.fetch_min(i, Ordering::Relaxed);
    }

    fn get(self) -> Option<usize> {
        Some(self.0.into_inner()).filter(|&i| i != usize::MAX)
    }
}

/// Writes `out` by runs of [`Slots`], `fill(start, slots)` writing elements `start ..` and
/// returning whether all of them are finite (tested without a branch, as they are written),
/// and notes in `bad` the first element `i` of a run for which `overflowed(i)` holds; only a
/// run with a non-finite result is searched (`overflowed` recomputes the element: failures
/// are rare and the results are not read back).
fn fill_checked<O>(
    out: impl Output<O>,
    bad: &FirstBad,
    fill: impl Fn(usize, &mut Slots<'_, O>) -> bool + Sync + Send,
    overflowed: impl Fn(usize) -> bool + Sync + Send,
) -> Result<(), Error>
where
    O: AllFinite + Default + Send,
{
    out.write_slots_from(super::output::PARALLEL_THRESHOLD, |start, slots| {
        let m = slots.len();
        if !fill(start, slots) {
            if let Some(i) = (start..start + m).find(|&i| overflowed(i)) {
                bad.note(i);
            }
        }
    })
}

/// Elements `start .. start + len` of an input that is not broadcast. (The callers test
/// for a broadcast input, `len() == 1`, once per run rather than once per element, so that
/// each loop runs over plain slices and vectorises.)
#[inline(always)]
fn run_of<A>(data: &[A], start: usize, len: usize) -> &[A] {
    &data[start..start + len]
}

/// `out[i] = f(a[i])`; the first `i` whose result is not finite although `a[i]` is, is
/// `overflow(a[i])` at `i`.
pub(crate) fn map1_finite<A, O>(
    a: (&'static str, &[A]),
    out: impl Output<O>,
    f: impl Fn(A) -> O + Sync + Send,
    overflow: impl Fn(A) -> Error,
) -> Result<(), Error>
where
    A: AllFinite + Sync,
    O: AllFinite + Default + Send,
{
    let (name, a) = a;
    check_len(name, a, out.len())?;
    let bad = FirstBad::new();
    let finite = |r: &O| r.all_finite_flag();
    let fill = |start: usize, slots: &mut Slots<'_, O>| {
        let m = slots.len();
        if a.len() == 1 {
            slots.write_from(std::iter::repeat_n(f(a[0]), m), finite)
        } else {
            slots.write_from(run_of(a, start, m).iter().map(|&x| f(x)), finite)
        }
    };
    fill_checked(out, &bad, fill, |i| !f(at(a, i)).all_finite() && at(a, i).all_finite())?;
    match bad.get() {
        None => Ok(()),
        Some(i) => Err(overflow(at(a, i)).at(i)),
    }
}

/// `out[i] = f(a[i], b[i])`; the first `i` whose result is not finite although its inputs
/// are, is `overflow(a[i], b[i])` at `i`.
pub(crate) fn map2_finite<A, B, O>(
    a: (&'static str, &[A]),
    b: (&'static str, &[B]),
    out: impl Output<O>,
    f: impl Fn(A, B) -> O + Sync + Send,
    overflow: impl Fn(A, B) -> Error,
) -> Result<(), Error>
where
    A: AllFinite + Sync,
    B: AllFinite + Sync,
    O: AllFinite + Default + Send,
{
    let ((na, a), (nb, b)) = (a, b);
    let n = out.len();
    check_len(na, a, n)?;
    check_len(nb, b, n)?;
    let bad = FirstBad::new();
    let finite = |r: &O| r.all_finite_flag();
    let fill = |start: usize, slots: &mut Slots<'_, O>| {
        let m = slots.len();
        match (a.len() == 1, b.len() == 1) {
            (true, true) => slots.write_from(std::iter::repeat_n(f(a[0], b[0]), m), finite),
            (true, false) => slots.write_from(run_of(b, start, m).iter().map(|&y| f(a[0], y)), finite),
            (false, true) => slots.write_from(run_of(a, start, m).iter().map(|&x| f(x, b[0])), finite),
            (false, false) => slots.write_from(run_of(a, start, m).iter().zip(run_of(b, start, m)).map(|(&x, &y)| f(x, y)), finite),
        }
    };
    let overflowed = |i: usize| {
        let (x, y) = (at(a, i), at(b, i));
        !f(x, y).all_finite() && x.all_finite() && y.all_finite()
    };
    fill_checked(out, &bad, fill, overflowed)?;
    match bad.get() {
        None => Ok(()),
        Some(i) => Err(overflow(at(a, i), at(b, i)).at(i)),
    }
}

#[cfg(test)]
mod tests {
    use super::super::output::{Append, PARALLEL_THRESHOLD};
    use super::*;

    #[test]
    fn the_first_overflow_is_reported_in_parallel_too() {
        let n = PARALLEL_THRESHOLD * 3;
        let mut x = vec![1.0f64; n];
        for i in [n - 5, 40_000, 70_001] {
            x[i] = 1e308;
        }
        let overflow = |v: f64| Error::Overflow { what: "t", value: format!("{v:e}") };
        let mut out = vec![0.0; n];
        let err = map1_finite(("x", &x), &mut out, |v| v * 10.0, overflow).unwrap_err();
        assert_eq!(err.index(), Some(40_000));
        assert_eq!(err.to_string(), "element 40000: t: the result overflows (its magnitude is beyond the largest finite float) for 1e308");
        let mut fresh = Vec::new();
        let err = map2_finite(("x", &x), ("y", &[10.0]), Append::new(&mut fresh, n), |v, s| v * s, |v, _| overflow(v)).unwrap_err();
        assert_eq!(err.index(), Some(40_000));
        // non-finite input is not an overflow; lengths are checked as in the other kernels
        map1_finite(("x", &[f64::NAN]), &mut [0.0], |v| v, overflow).unwrap();
        let e = map2_finite(("x", &x[..2]), ("y", &[1.0]), &mut out, |v, s| v * s, |v, _| overflow(v)).unwrap_err();
        assert_eq!(e, Error::LengthMismatch { what: "x", expected: n, found: 2 });
        assert!([1e308f64, 1e308, 0.0].all_finite() && ![1e308f64, f64::INFINITY].all_finite());
        // a NaN input earlier in the same block is passed through, the overflow after it found
        let y = [1.0, f64::NAN, 2.0, 1e308, 1e308];
        let err = map1_finite(("y", &y), &mut [0.0; 5], |v| v * 10.0, overflow).unwrap_err();
        assert_eq!(err.index(), Some(3));
        assert!([f64::MAX, -f64::MAX].all_finite_flag() && ![0.0, f64::NAN].all_finite_flag() && !f64::NEG_INFINITY.all_finite_flag());
    }

    #[test]
    fn every_output_gets_the_same_values_and_errors() {
        use super::super::output::Uninit;
        let n = PARALLEL_THRESHOLD + 77;
        let x: Vec<f64> = (0..n).map(|i| i as f64 - 3.5).collect();
        let overflow = |v: f64| Error::Overflow { what: "t", value: format!("{v:e}") };
        for y in [&x[..], &[2.5][..]] {
            let mut slice = vec![0.0; n];
            map2_finite(("x", &x), ("y", y), &mut slice[..], |a, b| a * b, |a, _| overflow(a)).unwrap();
            let mut appended = Vec::new();
            map2_finite(("x", &x), ("y", y), Append::new(&mut appended, n), |a, b| a * b, |a, _| overflow(a)).unwrap();
            let mut spare: Vec<f64> = Vec::with_capacity(n);
            let mut filled = false;
            map2_finite(("x", &x), ("y", y), Uninit::new(&mut spare.spare_capacity_mut()[..n], &mut filled), |a, b| a * b, |a, _| overflow(a)).unwrap();
            assert!(filled);
            assert_eq!(slice, appended);
            assert!(slice.iter().enumerate().all(|(i, v)| *v == x[i] * y[if y.len() == 1 { 0 } else { i }]));
        }
        let mut big = x.clone();
        big[n - 3] = 1e308;
        let mut spare: Vec<f64> = Vec::with_capacity(n);
        let mut filled = false;
        let err = map1_finite(("x", &big), Uninit::new(&mut spare.spare_capacity_mut()[..n], &mut filled), |v| v * 10.0, overflow).unwrap_err();
        assert_eq!(err.index(), Some(n - 3));
    }
}
