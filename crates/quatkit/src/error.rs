//! The one error type of quatkit: every fallible function returns `Result<_, Error>`.

use thiserror::Error as ThisError;

/// Everything that can go wrong in quatkit. Messages say what was wrong and, for a
/// batch, which element (`Error::AtIndex`) — the Python layer shows them verbatim.
#[derive(Debug, Clone, PartialEq, ThisError)]
#[non_exhaustive]
pub enum Error {
    /// A quaternion of norm zero where a unit quaternion (or an inverse) is needed.
    #[error("{what}: the quaternion is zero (norm 0), so it has no direction or inverse")]
    ZeroQuaternion {
        /// What was being computed.
        what: &'static str,
    },
    /// An input held NaN or infinity.
    #[error("{what}: the input has a non-finite component (NaN or infinity): {value}")]
    NonFinite {
        /// What was being computed.
        what: &'static str,
        /// The offending value, printed.
        value: String,
    },
    /// A rotation axis of length zero.
    #[error("{what}: the rotation axis is the zero vector, which has no direction")]
    ZeroAxis {
        /// What was being computed.
        what: &'static str,
    },
    /// A zero vector where a direction is needed.
    #[error("{what}: a vector is zero, which has no direction")]
    ZeroVector {
        /// What was being computed.
        what: &'static str,
    },
    /// A 3×3 matrix that is not a rotation matrix.
    #[error(
        "not a rotation matrix: det = {det:.3e} and ‖RᵀR − I‖_F = {orthogonality_error:.3e} \
         (a rotation has det = +1 and ‖RᵀR − I‖_F ≤ {tolerance:.1e}); \
         ask for orthogonalization to project it onto the nearest rotation"
    )]
    NotARotation {
        /// The determinant of the matrix.
        det: f64,
        /// `‖RᵀR − I‖_F`.
        orthogonality_error: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
    },
    /// An estimate (nearest rotation, Wahba's problem, mean) whose answer is not unique:
    /// the top two eigenvalues of its symmetric 4×4 matrix are equal to rounding.
    #[error(
        "{what}: the answer is not unique (the top two eigenvalues of its 4×4 matrix are \
         {top:.3e} and {second:.3e}); {hint}"
    )]
    NotUnique {
        /// What was being computed.
        what: &'static str,
        /// Why this input is degenerate, and what to do.
        hint: &'static str,
        /// Largest eigenvalue.
        top: f64,
        /// Second largest eigenvalue.
        second: f64,
    },
    /// Slices handed to a batch function that do not have matching lengths.
    #[error("{what}: length mismatch: expected {expected} elements, got {found}")]
    LengthMismatch {
        /// Which argument.
        what: &'static str,
        /// The length it should have.
        expected: usize,
        /// The length it has.
        found: usize,
    },
    /// A parameter outside the values the function accepts.
    #[error("{what}: {message}")]
    InvalidArgument {
        /// Which function or argument.
        what: &'static str,
        /// What was wrong.
        message: String,
    },
    /// Key or sample times that are not strictly increasing (unsorted or repeated).
    #[error(
        "{what}: times must be strictly increasing, but times[{index}] = {} does not \
         come after times[{previous_index}] = {}",
        num(.value),
        num(.previous)
    )]
    TimesNotIncreasing {
        /// What was being built.
        what: &'static str,
        /// The position of the first time that is not after the one before it.
        index: usize,
        /// `index − 1`.
        previous_index: usize,
        /// `times[index]`.
        value: f64,
        /// `times[index − 1]`.
        previous: f64,
    },
    /// Fewer keys, samples or times than the function needs.
    #[error("{what}: needs at least {needed} {items}, got {found}")]
    TooFew {
        /// What was being built.
        what: &'static str,
        /// What is counted ("keyframes", "samples", "times").
        items: &'static str,
        /// The minimum.
        needed: usize,
        /// How many there are.
        found: usize,
    },
    /// An evaluation time outside the interval an interpolator is defined on.
    #[error(
        "{what}: time {} is outside the keyframe range [{}, {}] (no extrapolation)",
        num(.t),
        num(.start),
        num(.end)
    )]
    TimeOutOfRange {
        /// What was being evaluated.
        what: &'static str,
        /// The offending time.
        t: f64,
        /// The first key time.
        start: f64,
        /// The last key time.
        end: f64,
    },
    /// An iterative solve that did not converge.
    #[error("{what}: did not converge ({iterations} iterations): {hint}")]
    NotConverged {
        /// What was being computed.
        what: &'static str,
        /// How many iterations were made.
        iterations: usize,
        /// How far it got, why this may happen and what to do.
        hint: String,
    },
    /// A finite input whose true result is beyond the range of the floating-point type (it
    /// would be ±∞, or NaN from ∞ − ∞): reported instead of returning a non-finite value.
    #[error("{what}: the result overflows (its magnitude is beyond the largest finite float) for {value}")]
    Overflow {
        /// What was being computed.
        what: &'static str,
        /// The input (or the quantity) that overflows, printed.
        value: String,
    },
    /// A buffer that could not be allocated (the size, in bytes, that was asked for).
    #[error("out of memory: cannot allocate {bytes} bytes")]
    OutOfMemory {
        /// The size of the allocation that failed (saturated at `usize::MAX`).
        bytes: usize,
    },
    /// Array shapes that are impossible: too many elements to count, too many dimensions,
    /// or shapes that do not broadcast together.
    #[error("{what}: {message}")]
    Shape {
        /// What was being computed.
        what: &'static str,
        /// What is wrong with the shapes.
        message: String,
    },
    /// An error at one element of a batch; the batch's output is unspecified.
    #[error("element {index}: {source}")]
    AtIndex {
        /// The position of the first failing element.
        index: usize,
        /// What failed there.
        source: Box<Error>,
    },
}

impl Error {
    /// Wraps `self` as the error of element `index` of a batch.
    pub fn at(self, index: usize) -> Error {
        Error::AtIndex { index, source: Box::new(self) }
    }

    /// The batch index this error refers to, if any.
    pub fn index(&self) -> Option<usize> {
        match self {
            Error::AtIndex { index, .. } => Some(*index),
            _ => None,
        }
    }
}

/// A number as error messages print it: the shortest digits that read back as the same
/// value, in exponent form when it is very large or very small (`1e308`, `5e-324`, `0.25`,
/// `-1`), never the 309 digits of `1e308` that `{}` alone gives.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Num<T>(pub T);

impl<T: crate::Real> core::fmt::Display for Num<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let x = self.0;
        let a = x.abs();
        if !x.is_finite() || a == T::zero() || (a >= T::lit(1e-5) && a < T::lit(1e16)) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// [`Num`] of a field, for the `#[error]` attributes.
fn num(x: &f64) -> Num<f64> {
    Num(*x)
}

/// `[a, b, c]` with each entry printed as [`Num`].
pub(crate) fn nums<T: crate::Real>(xs: &[T]) -> String {
    let parts: Vec<String> = xs.iter().map(|&x| Num(x).to_string()).collect();
    format!("[{}]", parts.join(", "))
}

/// `Ok(())` when every value is finite, otherwise `Error::NonFinite` naming `what`.
#[inline]
pub(crate) fn check_finite<T: crate::Real>(what: &'static str, values: &[T]) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(non_finite(what, values))
    }
}

/// The error of [`check_finite`], built out of line (kept off the hot loops it guards).
#[cold]
#[inline(never)]
fn non_finite<T: crate::Real>(what: &'static str, values: &[T]) -> Error {
    Error::NonFinite { what, value: nums(values) }
}

/// `Ok(())` when every value of `values`, the element `name[index]` of a list, is finite;
/// otherwise `Error::NonFinite` naming it: `"weights[1] = NaN"`, `"b[2] = [0, NaN, 1]"`.
pub(crate) fn check_finite_element<T: crate::Real>(what: &'static str, name: &str, index: usize, values: &[T]) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    let value = if values.len() == 1 { Num(values[0]).to_string() } else { nums(values) };
    Err(Error::NonFinite { what, value: format!("{name}[{index}] = {value}") })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_short() {
        let cases: [(f64, &str); 10] = [
            (1e308, "1e308"),
            (5e-324, "5e-324"),
            (0.25, "0.25"),
            (-1.0, "-1"),
            (0.0, "0"),
            (1.5, "1.5"),
            (-1.7e308, "-1.7e308"),
            (1e-7, "1e-7"),
            (123456.5, "123456.5"),
            (f64::NAN, "NaN"),
        ];
        for (x, want) in cases {
            assert_eq!(Num(x).to_string(), want);
        }
        assert_eq!(Num(0.1f32).to_string(), "0.1");
        assert_eq!(Num(3e38f32).to_string(), "3e38");
        let e = Error::TimesNotIncreasing { what: "Slerp", index: 1, previous_index: 0, value: 0.0, previous: 1e308 };
        assert_eq!(e.to_string(), "Slerp: times must be strictly increasing, but times[1] = 0 does not come after times[0] = 1e308");
        let e = Error::TimeOutOfRange { what: "Slerp", t: -1e300, start: 0.0, end: 1.0 };
        assert_eq!(e.to_string(), "Slerp: time -1e300 is outside the keyframe range [0, 1] (no extrapolation)");
        assert_eq!(check_finite("t", &[1e308, f64::INFINITY]).unwrap_err().to_string(), "t: the input has a non-finite component (NaN or infinity): [1e308, inf]");
    }
}
