//! Rotation matrices, row-major `[[T; 3]; 3]` acting on column vectors (`p' = R p`),
//! so that `R(q1 q0) = R(q1) R(q0)`.
//!
//! The lecture derives `R(q)` and, for the way back, the ten products `s², x², …, sx, …, yz`
//! — then asks "Now what?". The answer used here (Shepperd 1978, in the normalised form
//! of Markley 2008): the largest of `s², x², y², z²` is the best-conditioned; pick the row of
//! the symmetric 4×4 matrix `4 q qᵀ` that it heads, which is `4 q_i q`, and normalise it.
//! Every entry of that row is a sum of matrix entries, so no square root meets a
//! cancellation and no branch divides by a small number: the result is exact to rounding
//! at every angle, 180° included, and never NaN for a rotation matrix.

use crate::error::{check_finite, Error};
use crate::linalg::{davenport_matrix, top_eigenvector};
use crate::quaternion::Quaternion;
use crate::real::{ldexp, max_exponent, Real};
use crate::Rotation;

/// A 3×3 matrix, row-major: `m[row][col]`.
pub type Matrix3<T> = [[T; 3]; 3];

impl<T: Real> Rotation<T> {
    /// The rotation matrix of the lecture,
    /// ```text
    /// ⎡ 1 − 2(y² + z²)   2(xy − sz)       2(xz + sy)     ⎤
    /// ⎢ 2(xy + sz)       1 − 2(x² + z²)   2(yz − sx)     ⎥
    /// ⎣ 2(xz − sy)       2(yz + sx)       1 − 2(x² + y²) ⎦
    /// ```
    /// evaluated with `2/‖q‖²` in place of `2`, which is the same for a unit `q` and makes the
    /// result the exact `R(q/‖q‖)` (to rounding) when `q` is off unit norm by an ulp or two:
    /// `1 − 2(y² + z²)` alone is off by `4δ` when `‖q‖ = 1 + δ`. The diagonal is taken in the
    /// equal form `((s² + x²) − (y² + z²))/‖q‖²`, whose two sums round to half the error of
    /// `2(y² + z²)`: the largest entry error over the mpmath vectors fell from 5.0e-16 to
    /// 3.1e-16, and the q → R → q round trip's worst over 10⁵ rotations (tests/accuracy.rs,
    /// seeds 1–8) from 9.0e-16 … 1.09e-15 to 7.4e-16 … 9.0e-16, at the same speed.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
    /// let m = r.to_matrix();
    /// assert!((m[0][1] + 1.0).abs() < 1e-15 && (m[1][0] - 1.0).abs() < 1e-15);
    /// ```
    pub fn to_matrix(self) -> Matrix3<T> {
        let q = self.quaternion();
        let (s, x, y, z) = (q.w, q.x, q.y, q.z);
        let two = T::lit(2.0) / q.dot(q);
        let (ss, xx, yy, zz) = (s * s, x * x, y * y, z * z);
        let (xy, xz, yz) = (x * y, x * z, y * z);
        let (sx, sy, sz) = (s * x, s * y, s * z);
        // 1 − 2(b² + c²)/|q|² = ((s² + a²) − (b² + c²))/|q|²: the two pairs' sums, each at most
        // |q|², round to half the error of 2(b² + c²), and their difference is exact (Sterbenz)
        // where it is small
        let half = two * T::lit(0.5);
        let diagonal = |pair: T, rest: T| (pair - rest) * half;
        [
            [diagonal(ss + xx, yy + zz), two * (xy - sz), two * (xz + sy)],
            [two * (xy + sz), diagonal(ss + yy, xx + zz), two * (yz - sx)],
            [two * (xz - sy), two * (yz + sx), diagonal(ss + zz, xx + yy)],
        ]
    }

    /// The rotation of the rotation matrix `m`, checked: `det m > 0` and
    /// `‖mᵀm − I‖_F ≤` [`Real::ORTHOGONALITY_TOLERANCE`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/∞ entries, [`Error::NotARotation`] for a matrix that fails
    /// the check (use [`from_matrix_orthogonalized`](Self::from_matrix_orthogonalized) to
    /// project it onto the nearest rotation instead).
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    /// assert_eq!(r.to_array(), [0.0, 0.0, 0.0, 1.0]); // exactly 180° about z
    /// let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    /// assert!(Rotation::from_matrix(mirror).is_err());
    /// ```
    pub fn from_matrix(m: Matrix3<T>) -> Result<Self, Error> {
        Self::from_matrix_with_tolerance(m, T::ORTHOGONALITY_TOLERANCE)
    }

    /// As [`from_matrix`](Self::from_matrix) with the tolerance on `‖mᵀm − I‖_F` given.
    ///
    /// # Errors
    /// As [`from_matrix`](Self::from_matrix).
    pub fn from_matrix_with_tolerance(m: Matrix3<T>, tolerance: T) -> Result<Self, Error> {
        check_matrix(m, tolerance)?;
        Ok(Self::from_matrix_unchecked(m))
    }

    /// Shepperd's method on `m` without the rotation check (the fast path for matrices known
    /// to be rotations). For a non-rotation the result is a unit quaternion that means little.
    pub fn from_matrix_unchecked(m: Matrix3<T>) -> Self {
        let one = T::one();
        let tr = m[0][0] + m[1][1] + m[2][2];
        let diag = [tr, m[0][0], m[1][1], m[2][2]];
        let mut best = 0;
        for i in 1..4 {
            if diag[i] > diag[best] {
                best = i;
            }
        }
        // Row `best` of 4 q qᵀ, written with matrix entries only; its diagonal entry, a sum
        // of four terms, is summed with compensation (Knuth's TwoSum) to half an ulp.
        let (a, b, c) = (m[0][0], m[1][1], m[2][2]);
        let v = match best {
            0 => [sum4(one, a, b, c), m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]],
            1 => [m[2][1] - m[1][2], sum4(one, a, -b, -c), m[0][1] + m[1][0], m[0][2] + m[2][0]],
            2 => [m[0][2] - m[2][0], m[0][1] + m[1][0], sum4(one, -a, b, -c), m[1][2] + m[2][1]],
            _ => [m[1][0] - m[0][1], m[0][2] + m[2][0], m[1][2] + m[2][1], sum4(one, -a, -b, c)],
        };
        let q = Quaternion::from_array(v);
        let q = q.is_finite().then(|| q.unit_or_none()).flatten().unwrap_or(Quaternion::identity());
        // Canonical sign: only a half turn (w = 0) needs the full tie-break rule.
        if q.w > T::zero() {
            Rotation::from_quaternion_unchecked(q)
        } else if q.w < T::zero() {
            Rotation::from_quaternion_unchecked(-q)
        } else {
            Rotation::from_quaternion_unchecked(q).canonical()
        }
    }

    /// The rotation nearest to `m` in the Frobenius norm, for any 3×3 matrix (noisy,
    /// scaled, or even a reflection): it maximises `tr(R(q)ᵀ m) = qᵀ K q`, where
    /// `K = [[tr m, zᵀ], [z, m + mᵀ − tr(m) I]]`, `z = (m₂₁ − m₁₂, m₀₂ − m₂₀, m₁₀ − m₀₁)`, so `q` is
    /// the top eigenvector of `K` (Davenport's q-method; Bar-Itzhack 2000). For a proper
    /// matrix near SO(3) this is the orthogonal factor of its polar decomposition.
    ///
    /// Any finite matrix is accepted, however large or small its entries: a matrix whose
    /// largest entry is outside `[2^-500, 2^500]` is first scaled by an exact power of two,
    /// which does not move its nearest rotation (so `K` cannot overflow). A matrix dominated
    /// by one entry — `diag(1e308, 1, 1)`, whose `K` has two top eigenvalues `1e308 ± 2`, equal
    /// in floating point — is solved by deflation instead: the dominant entry fixes where one
    /// axis goes, and the rest of the matrix the rotation about it (the identity here). The
    /// result is unit to 2 ulp.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/∞ entries; [`Error::NotUnique`] when no
    /// single rotation is nearest (e.g. the zero matrix).
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let noisy: [[f64; 3]; 3] = [[1.0, 1e-3, 0.0], [-1e-3, 1.0, 0.0], [0.0, 0.0, 1.001]];
    /// assert!(Rotation::from_matrix(noisy).is_err());
    /// let r = Rotation::from_matrix_orthogonalized(noisy).unwrap();
    /// assert!((r.angle() - 1e-3).abs() < 1e-9);
    /// ```
    pub fn from_matrix_orthogonalized(m: Matrix3<T>) -> Result<Self, Error> {
        check_finite("from_matrix_orthogonalized", m.as_flattened())?;
        let mut m64 = m.map(|row| row.map(<T as Real>::as_f64));
        if let Some(e) = max_exponent(m64.as_flattened()) {
            // K sums entries (tr m, m + mᵀ): keep them far from overflow and underflow
            if e.abs() > 500 {
                m64 = m64.map(|row| row.map(|x| ldexp(x, -e)));
            }
        }
        let k = davenport_matrix(m64);
        let v = match top_eigenvector(k, "from_matrix_orthogonalized", "the matrix is too far from any rotation") {
            Ok((v, _, _)) => v,
            Err(e @ Error::NotUnique { .. }) => dominant_entry_rotation(m64).ok_or(e)?,
            Err(e) => return Err(e),
        };
        let q = Quaternion::new(T::lit(v[0]), T::lit(v[1]), T::lit(v[2]), T::lit(v[3]));
        Ok(Rotation::from_product(q.normalize_unchecked()).canonical())
    }
}

/// The nearest rotation to a matrix dominated by one entry, where the q-method cannot see the
/// rest: `m_pq` with every other entry of row `p` and column `q` at most `ε/2 |m_pq|`, and the
/// remaining 2×2 block `B` (rows ≠ p, columns ≠ q) also far below it (`diag(1e308, 1, 1)`:
/// Davenport's `K` then has two top eigenvalues `1e308 ± 2`, equal in floating point). The
/// rotation must map `e_q` to `sign(m_pq) e_p` (to within `ε`), which leaves a rotation or
/// reflection `R_B` of the plane, its kind fixed by `det R = 1`, maximising `tr(R_Bᵀ B)`:
/// `R_B` by the angle `atan2(b₁₀ − b₀₁, b₀₀ + b₁₁)` (or the reflection at
/// `atan2(b₀₁ + b₁₀, b₀₀ − b₁₁)`), unique unless that pair is `(0, 0)`. `None` when `m` is
/// not of this form or the answer is not unique; else the quaternion, `[w, x, y, z]`.
fn dominant_entry_rotation(m: Matrix3<f64>) -> Option<[f64; 4]> {
    let (mut p, mut q) = (0, 0);
    for i in 0..3 {
        for j in 0..3 {
            if m[i][j].abs() > m[p][q].abs() {
                (p, q) = (i, j);
            }
        }
    }
    let big = m[p][q].abs();
    if big == 0.0 || (0..3).any(|k| (k != q && m[p][k].abs() > 0.5 * f64::EPSILON * big) || (k != p && m[k][q].abs() > 0.5 * f64::EPSILON * big)) {
        return None;
    }
    let (rows, cols) = (others(p), others(q));
    let b = [[m[rows[0]][cols[0]], m[rows[0]][cols[1]]], [m[rows[1]][cols[0]], m[rows[1]][cols[1]]]];
    let sign = m[p][q].signum();
    for reflection in [false, true] {
        let (y, x) = if reflection { (b[0][1] + b[1][0], b[0][0] - b[1][1]) } else { (b[1][0] - b[0][1], b[0][0] + b[1][1]) };
        let (s, c) = y.atan2(x).sin_cos();
        let rb = if reflection { [[c, s], [s, -c]] } else { [[c, -s], [s, c]] };
        let mut r = [[0.0; 3]; 3];
        r[p][q] = sign;
        for i in 0..2 {
            for j in 0..2 {
                r[rows[i]][cols[j]] = rb[i][j];
            }
        }
        if determinant(r) > 0.0 {
            if x == 0.0 && y == 0.0 {
                return None;
            }
            return Some(Rotation::from_matrix_unchecked(r).to_array());
        }
    }
    None
}

/// The two indices of `0, 1, 2` other than `i`, in increasing order.
fn others(i: usize) -> [usize; 2] {
    match i {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    }
}

/// `a + b` and its rounding error, exactly (Knuth's TwoSum).
#[inline]
fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `w + x + y + z` rounded once, to within about half an ulp (compensated summation).
#[inline]
fn sum4<T: Real>(w: T, x: T, y: T, z: T) -> T {
    let (s1, e1) = two_sum(w, x);
    let (s2, e2) = two_sum(s1, y);
    let (s3, e3) = two_sum(s2, z);
    s3 + (e1 + e2 + e3)
}

/// `det m`.
pub fn determinant<T: Real>(m: Matrix3<T>) -> T {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// `‖mᵀm − I‖_F`, how far `m` is from orthogonal.
pub fn orthogonality_error<T: Real>(m: Matrix3<T>) -> T {
    let mut acc = [T::zero(); 9];
    for i in 0..3 {
        for j in 0..3 {
            let g = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
            acc[3 * i + j] = g - if i == j { T::one() } else { T::zero() };
        }
    }
    T::norm_of(&acc)
}

/// `Ok` when `m` is finite with `det m > 0` and `‖mᵀm − I‖_F ≤ tolerance`.
fn check_matrix<T: Real>(m: Matrix3<T>, tolerance: T) -> Result<(), Error> {
    check_finite("from_matrix", m.as_flattened())?;
    let det = determinant(m);
    let err = orthogonality_error(m);
    if det > T::zero() && err <= tolerance {
        Ok(())
    } else {
        Err(Error::NotARotation { det: det.as_f64(), orthogonality_error: err.as_f64(), tolerance: tolerance.as_f64() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn half_turns_are_exact() {
        let cases = [
            ([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], [0.0, 1.0, 0.0, 0.0]),
            ([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]], [0.0, 0.0, 1.0, 0.0]),
            ([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 0.0, 0.0, 1.0]),
            ([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]], [0.0, 0.5f64.sqrt(), 0.5f64.sqrt(), 0.0]),
        ];
        for (m, q) in cases {
            let got = R::from_matrix(m).unwrap().to_array();
            for i in 0..4 {
                assert!((got[i] - q[i]).abs() <= 1.2e-16, "{m:?}: {got:?} vs {q:?}");
            }
        }
    }

    #[test]
    fn rejects_non_rotations_with_a_reason() {
        let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
        let err = R::from_matrix(mirror).unwrap_err();
        assert!(matches!(err, Error::NotARotation { det, .. } if det == -1.0));
        let scaled = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]];
        assert!(err.to_string().contains("det"));
        assert!(R::from_matrix(scaled).is_err());
        assert!(matches!(R::from_matrix([[f64::NAN; 3]; 3]), Err(Error::NonFinite { .. })));
        // …but the projection takes them
        assert!(R::from_matrix_orthogonalized(scaled).unwrap().angle() < 1e-15);
        assert!(matches!(R::from_matrix_orthogonalized([[0.0; 3]; 3]), Err(Error::NotUnique { .. })));
    }

    #[test]
    fn orthogonalized_equals_shepperd_on_rotations() {
        let r = R::from_axis_angle([1.0, 2.0, -0.5], 2.9).unwrap();
        let m = r.to_matrix();
        let a = R::from_matrix(m).unwrap();
        let b = R::from_matrix_orthogonalized(m).unwrap();
        assert!(a.angle_to(b) < 1e-15 && a.angle_to(r) < 1e-15);
    }
}
