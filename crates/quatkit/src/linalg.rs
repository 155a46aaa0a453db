//! The one piece of dense linear algebra quatkit needs: the top eigenpair of a symmetric
//! 4×4 matrix (Davenport's q-method and its relatives: the nearest rotation to a matrix,
//! Wahba's problem, the chordal mean). Solved in `f64` by nalgebra's symmetric
//! eigen-decomposition.

use crate::error::Error;
use nalgebra::{Matrix4, SymmetricEigen};

/// The eigenvector of the largest eigenvalue of the symmetric matrix `k` (row-major), as a
/// unit 4-vector, with the two largest eigenvalues `(λ1, λ2)`.
///
/// # Errors
/// [`Error::NonFinite`] if `k` has NaN/∞; [`Error::NoUniqueNearestRotation`] if `λ1 − λ2`
/// is within rounding of zero, when the top eigenvector is not determined.
pub(crate) fn top_eigenvector(k: [[f64; 4]; 4]) -> Result<([f64; 4], f64, f64), Error> {
    let flat: Vec<f64> = k.iter().flatten().copied().collect();
    crate::error::check_finite("symmetric eigenproblem", &flat)?;
    let m = Matrix4::from_row_slice(&flat);
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    let eig = SymmetricEigen::try_new(m, f64::EPSILON * 0.5, 1000).ok_or(Error::InvalidArgument {
        what: "symmetric eigenproblem",
        message: "the eigen-solver did not converge".into(),
    })?;
    let mut order = [0usize, 1, 2, 3];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let (top, second) = (eig.eigenvalues[order[0]], eig.eigenvalues[order[1]]);
    if top - second <= 64.0 * f64::EPSILON * scale {
        return Err(Error::NoUniqueNearestRotation { top, second });
    }
    let v = eig.eigenvectors.column(order[0]);
    Ok(([v[0], v[1], v[2], v[3]], top, second))
}
