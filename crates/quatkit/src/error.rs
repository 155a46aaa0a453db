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
        "{what}: times must be strictly increasing, but times[{index}] = {value} does not \
         come after times[{previous_index}] = {previous}"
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
    #[error("{what}: time {t} is outside the keyframe range [{start}, {end}] (no extrapolation)")]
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

/// `Ok(())` when every value is finite, otherwise `Error::NonFinite` naming `what`.
pub(crate) fn check_finite<T: crate::Real>(what: &'static str, values: &[T]) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { what, value: format!("{values:?}") })
    }
}
