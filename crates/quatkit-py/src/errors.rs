//! Python exceptions: core errors mapped to `ValueError` / `MemoryError` with the batch index
//! as a NumPy multi-index, and the bindings' own messages (dtype mixing, shapes).
//!
//! Every message starts with the function and, where one parameter is at fault, names it:
//! `"Rotation.apply: vectors: element (1, 2) has a non-finite component …"`. Numbers print
//! short (`1e308`, not 309 digits).

use pyo3::exceptions::{PyMemoryError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::PyErr;
use quatkit::batch::shape::{element_count, format_shape, unravel_index};
use quatkit::Error;

/// `x` printed short: the shortest text that reads back as `x` (`1e308`, `0.25`, `5e-324`).
pub fn num(x: f64) -> String {
    format!("{x:?}")
}

/// The core's message without the name of the core function that failed, which the
/// caller's context `ctx` replaces (`"normalize: the quaternion is zero"` under
/// `"Rotation.from_quat: quat"`). Variants whose `what` names an argument keep it.
fn body(ctx: &str, e: &Error) -> String {
    let m = e.to_string();
    let operation = match e {
        Error::ZeroQuaternion { what }
        | Error::NonFinite { what, .. }
        | Error::ZeroAxis { what }
        | Error::ZeroVector { what }
        | Error::NotUnique { what, .. }
        | Error::TimesNotIncreasing { what, .. }
        | Error::TooFew { what, .. }
        | Error::TimeOutOfRange { what, .. }
        | Error::NotConverged { what, .. } => Some(*what),
        _ => None,
    };
    if let Some(what) = operation {
        if let Some(rest) = m.strip_prefix(what).and_then(|r| r.strip_prefix(": ")) {
            // `what` may carry a detail after the function name: "lerp (q1 = -q0 at h = 1/2)"
            return match what.split_once(" (") {
                Some((_, detail)) => format!("{rest} ({detail}"),
                None => rest.to_string(),
            };
        }
    }
    // other messages: drop a leading identifier only when it repeats the caller's function
    // (the core's `to_x` is Python's `as_x`)
    let last = ctx.rsplit(['.', ' ']).next().unwrap_or(ctx);
    match m.split_once(": ") {
        Some((head, rest))
            if !head.is_empty()
                && head.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                && (last.starts_with(head) || head.starts_with(last) || head.replacen("to_", "as_", 1) == last) =>
        {
            rest.to_string()
        }
        _ => m,
    }
}

/// A core error as a Python exception: `MemoryError` for a failed allocation, `ValueError`
/// otherwise; an element index is shown as a multi-index of `shape`.
pub fn core_error(ctx: &str, shape: &[usize], e: Error) -> PyErr {
    let msg = match &e {
        Error::OutOfMemory { .. } => return PyMemoryError::new_err(format!("{ctx}: {e}")),
        Error::AtIndex { source, .. } if shape.is_empty() => body(ctx, source),
        Error::AtIndex { index, source } => format!("element {}: {}", index_text(*index, shape), body(ctx, source)),
        e => body(ctx, e),
    };
    let msg = msg.replace("ask for orthogonalization", "pass orthogonalize=True");
    PyValueError::new_err(format!("{ctx}: {msg}"))
}

/// Flat index `i` of `shape` as NumPy prints it: `7` for 1-d, `(1, 2)` otherwise.
pub fn index_text(i: usize, shape: &[usize]) -> String {
    match shape.len() {
        0 | 1 => i.to_string(),
        _ => format_shape(&unravel_index(i, shape)),
    }
}

/// The number of elements of `shape`; `ValueError` if it cannot be counted.
pub fn count(ctx: &str, shape: &[usize]) -> Result<usize, PyErr> {
    element_count("shape", shape).map_err(|e| core_error(ctx, shape, e))
}

/// The `ValueError` for a result with more dimensions than NumPy allows.
pub fn too_many_dims(shape: &[usize], tail: &[usize]) -> PyErr {
    let n = shape.len() + tail.len();
    let what = if tail.is_empty() { String::new() } else { format!(" ({} leading and {} for the components)", shape.len(), tail.len()) };
    PyValueError::new_err(format!(
        "the result would have {n} dimensions{what}; NumPy arrays have at most {}",
        crate::output::max_dims()
    ))
}

/// A failure that the checks before it rule out (a bug in quatkit if ever seen).
pub fn internal(e: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(format!("quatkit internal error (please report it): {e}"))
}

/// `MemoryError` for a buffer of `n` elements of `E` that cannot be allocated.
pub fn out_of_memory<E>(ctx: &str, n: usize) -> PyErr {
    PyMemoryError::new_err(format!("{ctx}: cannot allocate {} bytes", n.saturating_mul(size_of::<E>())))
}

/// A new empty `Vec` with room for `n` elements; `MemoryError` if that cannot be allocated.
pub fn vec_with_capacity<E>(ctx: &str, n: usize) -> Result<Vec<E>, PyErr> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| out_of_memory::<E>(ctx, n))?;
    Ok(v)
}

/// The `TypeError` for an operation that would mix float32 and float64 data.
pub fn mixed_precision(ctx: &str, kind: &str, a: &str, b: &str) -> PyErr {
    PyTypeError::new_err(format!(
        "{ctx}: cannot combine {a} and {b} {kind}; quatkit never converts between precisions silently: use .astype()"
    ))
}

/// The `TypeError` for a float array of the other precision than the data it meets.
pub fn dtype_mismatch(what: &str, got: &str, want: &str) -> PyErr {
    PyTypeError::new_err(format!(
        "{what}: got a {got} array for {want} data; quatkit never converts between float32 and float64 \
         silently: convert the array with .astype(numpy.{want}) or the object with .astype(numpy.{got})"
    ))
}

/// A quatkit error in the context of one whole call (no batch index).
pub fn value_error(ctx: &str, e: Error) -> PyErr {
    core_error(ctx, &[], e)
}
