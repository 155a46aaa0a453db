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
/// [`Error::NonFinite`] if `k` has NaN/∞; [`Error::NotUnique`] (with `what` and `hint`) if
/// `λ1 − λ2` is within rounding of zero, when the top eigenvector is not determined.
pub(crate) fn top_eigenvector(
    k: [[f64; 4]; 4],
    what: &'static str,
    hint: &'static str,
) -> Result<([f64; 4], f64, f64), Error> {
    let flat = k.as_flattened();
    crate::error::check_finite(what, flat)?;
    let m = Matrix4::from_row_slice(flat);
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    // nalgebra 0.35's solver returns inf/NaN when entries near 1e-130 underflow inside it;
    // entries below 1e-40·‖K‖ move the eigenvector by far less than rounding, so drop them.
    let m = m.map(|x| if x.abs() < 1e-40 * scale { 0.0 } else { x });
    let eig = SymmetricEigen::try_new(m, f64::EPSILON * 0.5, 1000).ok_or(Error::InvalidArgument {
        what: "symmetric eigenproblem",
        message: "the eigen-solver did not converge".into(),
    })?;
    let mut order = [0usize, 1, 2, 3];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let (top, second) = (eig.eigenvalues[order[0]], eig.eigenvalues[order[1]]);
    if top - second <= 64.0 * f64::EPSILON * scale {
        return Err(Error::NotUnique { what, hint, top, second });
    }
    let v = eig.eigenvectors.column(order[0]).into_owned();
    if !(top.is_finite() && second.is_finite() && v.iter().all(|c| c.is_finite())) {
        return Err(Error::InvalidArgument { what, message: "the eigen-solver failed on this input".into() });
    }
    // Two steps of inverse iteration polish the eigenvector from the solver's ~ε‖K‖/(λ1 − λ2)
    // to rounding level. The shift sits 1e-9‖K‖ above λ1: every other component shrinks by
    // 1e-9‖K‖/(λ1 − λ2) per step, and K − μI stays far enough from singular to solve.
    let lu = (m - Matrix4::identity() * (top + 1e-9 * scale)).lu();
    let mut v = v;
    for _ in 0..2 {
        match lu.solve(&v).filter(|x| x.iter().all(|c| c.is_finite()) && x.amax() > 0.0) {
            Some(x) => {
                let x = x / x.amax();
                let x = x / x.norm();
                v = if x.dot(&v) < 0.0 { -x } else { x };
            }
            None => break,
        }
    }
    Ok(([v[0], v[1], v[2], v[3]], top, second))
}

/// Davenport's matrix `K` of a 3×3 `b` (row-major): `qᵀ K q = tr(R(q)ᵀ b)` for every unit
/// `q`, with `K = [[tr b, zᵀ], [z, b + bᵀ − tr(b) I]]`, `z = (b₂₁ − b₁₂, b₀₂ − b₂₀, b₁₀ − b₀₁)`.
/// Its top eigenvector is the rotation that maximises `tr(Rᵀ b)`: the nearest rotation to
/// `b`, and the solution of Wahba's problem for `b = Σ wᵢ aᵢ bᵢᵀ`.
pub(crate) fn davenport_matrix(b: [[f64; 3]; 3]) -> [[f64; 4]; 4] {
    let tr = b[0][0] + b[1][1] + b[2][2];
    let z = [b[2][1] - b[1][2], b[0][2] - b[2][0], b[1][0] - b[0][1]];
    let mut k = [[0.0; 4]; 4];
    k[0][0] = tr;
    for i in 0..3 {
        k[0][i + 1] = z[i];
        k[i + 1][0] = z[i];
        for j in 0..3 {
            k[i + 1][j + 1] = b[i][j] + b[j][i] - if i == j { tr } else { 0.0 };
        }
    }
    k
}
