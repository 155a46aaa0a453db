//! Rotations estimated from data, one file each:
//!
//! | file | estimate |
//! |---|---|
//! | [`two_vectors`] | the shortest arc taking one direction to another |
//! | [`wahba`] | the rotation that best maps one set of vectors onto another (Wahba's problem) |
//! | [`mean`] | the chordal L2 mean of rotations (Markley et al. 2007), and its accumulator for sums in parts |
//! | [`constrained`] | Wahba's problem with one pair aligned exactly (an infinite weight) |
//! | `double_double` | (crate-private) ~106-bit sums and products for [`wahba`]'s Newton polish |
//! | [`sensitivity`] | the sensitivity matrix of Wahba's solution (Markley 1993) |

pub mod constrained;
pub(crate) mod double_double;
pub mod mean;
pub mod sensitivity;
pub mod two_vectors;
pub mod wahba;

use crate::error::{check_finite_element, Error, Num};
use crate::real::{exponent, Real};

/// `Ok` when `weights` is absent, or has `n` finite, non-negative entries not all zero.
/// `what` names the function, `what_weights` the argument in a length error. An error names
/// the first bad weight: `"weights[1] = -1"`.
///
/// Returns the exponent `e` of the largest weight (0 without weights): the weights divided by
/// `2^e` (exactly) lie in `[0, 2)`, so sums of them cannot overflow, `[1e308, 1e308]` included.
pub(crate) fn check_weights<T: Real>(
    what: &'static str,
    what_weights: &'static str,
    weights: Option<&[T]>,
    n: usize,
) -> Result<i32, Error> {
    weight_exponent(what, what_weights, weights, n)?.ok_or_else(|| Error::InvalidArgument {
        what,
        message: format!("all {n} weights are zero: weights must be non-negative and not all zero"),
    })
}

/// As [`check_weights`], but all-zero weights are allowed (`Ok(None)`): a part of a larger
/// sum may carry no weight. Without weights, `Ok(Some(0))`.
///
/// # Errors
/// [`Error::LengthMismatch`], [`Error::NonFinite`], or [`Error::InvalidArgument`] for a
/// negative weight.
pub(crate) fn weight_exponent<T: Real>(
    what: &'static str,
    what_weights: &'static str,
    weights: Option<&[T]>,
    n: usize,
) -> Result<Option<i32>, Error> {
    let Some(w) = weights else { return Ok(Some(0)) };
    if w.len() != n {
        return Err(Error::LengthMismatch { what: what_weights, expected: n, found: w.len() });
    }
    // branch-free passes that vectorise (finite and non-negative; the largest by its bits,
    // which order non-negative floats, +0.0 turning −0 into +0); the loop below only to name
    // the first bad weight
    if crate::batch::all_finite_non_negative(w) {
        let bits = w.iter().fold(0u64, |m, &x| m.max((x.as_f64() + 0.0).to_bits()));
        let largest = T::lit(f64::from_bits(bits));
        return Ok((largest > T::zero()).then(|| exponent(largest)));
    }
    let mut largest = T::zero();
    for (i, &x) in w.iter().enumerate() {
        check_finite_element(what, "weights", i, &[x])?;
        if x < T::zero() {
            return Err(Error::InvalidArgument {
                what,
                message: format!("weights[{i}] = {}: weights must be non-negative and not all zero", Num(x)),
            });
        }
        largest = largest.max(x);
    }
    Ok((largest > T::zero()).then(|| exponent(largest)))
}
