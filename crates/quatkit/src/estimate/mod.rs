//! Rotations estimated from data, one file each:
//!
//! | file | estimate |
//! |---|---|
//! | [`two_vectors`] | the shortest arc taking one direction to another |
//! | [`wahba`] | the rotation that best maps one set of vectors onto another (Wahba's problem) |
//! | [`mean`] | the chordal L2 mean of rotations (Markley et al. 2007) |

pub mod mean;
pub mod two_vectors;
pub mod wahba;

use crate::error::{check_finite, Error};
use crate::real::Real;

/// `Ok` when `weights` is absent, or has `n` finite, non-negative entries not all zero.
/// `what` names the function, `what_weights` the argument in a length error.
pub(crate) fn check_weights<T: Real>(
    what: &'static str,
    what_weights: &'static str,
    weights: Option<&[T]>,
    n: usize,
) -> Result<(), Error> {
    let Some(w) = weights else { return Ok(()) };
    if w.len() != n {
        return Err(Error::LengthMismatch { what: what_weights, expected: n, found: w.len() });
    }
    check_finite(what, w)?;
    if w.iter().any(|x| *x < T::zero()) || w.iter().all(|x| *x == T::zero()) {
        return Err(Error::InvalidArgument { what, message: "weights must be non-negative and not all zero".into() });
    }
    Ok(())
}
