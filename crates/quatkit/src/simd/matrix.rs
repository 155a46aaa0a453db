//! The lane kernel of matrix → quaternion: [`Rotation::from_matrix`]'s check and Shepperd's
//! method on registers.
//!
//! The scalar method picks the largest of `tr m, m₀₀, m₁₁, m₂₂` (the first on ties) and
//! normalises the row of `4 q qᵀ` it heads. In lanes the choice is a mask per case, made by
//! the same strict comparisons in the same order; the six off-diagonal sums and differences
//! are computed once, the diagonal entry `1 ± m₀₀ ± m₁₁ ± m₂₂` once with the case's signs
//! (negation is exact) and the same compensated summation, and each component is selected
//! from them — so every lane computes exactly the scalar method's operations, and the `f64`
//! results are the scalar ones bit for bit. (`f32` norms, which the scalar path sums in `f64`,
//! are summed in `f32`: a unit or two in the last place.) The canonical sign (`w > 0`, or the
//! first non-zero component positive when `w = 0`) is a mask too.
//!
//! The check is the scalar one, `det m > 0` and `‖mᵀm − I‖_F ≤ tol`, in the same order of
//! operations; a lane that fails it, or is not finite, or is too close to the tolerance for
//! an `f32` sum to decide, goes to the scalar method, which makes the result or the error.

use super::lanes::{divide, sum_squares, xor_signs};
use super::math::two_sum;
use super::rotation::direct_norm_ok;
use super::run::Kernel1;
use super::{M, V};
use crate::convert::matrix::Matrix3;
use crate::error::Error;
use crate::real::Real;
use crate::Rotation;
use pulp::Simd;

type Q<S, T> = [V<S, T>; 4];
type Mat<S, T> = [[V<S, T>; 3]; 3];

/// `w + x + y + z` with compensation, as the scalar `sum4`.
#[inline(always)]
fn sum4<S: Simd, T: Real>(w: V<S, T>, x: V<S, T>, y: V<S, T>, z: V<S, T>) -> V<S, T> {
    let (s1, e1) = two_sum(w, x);
    let (s2, e2) = two_sum(s1, y);
    let (s3, e3) = two_sum(s2, z);
    s3 + (e1 + e2 + e3)
}

/// [`Rotation::from_matrix_unchecked`] in lanes: the canonical unit quaternion, valid where
/// the row of `4 q qᵀ` is finite with a norm [`direct_norm_ok`] sums directly (every lane of
/// a finite matrix near a rotation).
#[inline(always)]
pub(crate) fn shepperd<S: Simd, T: Real>(m: Mat<S, T>) -> (Q<S, T>, M<S, T>) {
    let (a, b, c) = (m[0][0], m[1][1], m[2][2]);
    let tr = a + b + c;
    // best = argmax of [tr, a, b, c], the first on ties (strict comparisons, in order)
    let pick1 = a.gt(tr);
    let top = pick1.select(a, tr);
    let pick2 = b.gt(top);
    let top = pick2.select(b, top);
    let pick3 = c.gt(top);
    let is3 = pick3;
    let is2 = pick2 & !pick3;
    let is1 = pick1 & !pick2 & !pick3;
    let is0 = !(pick1 | pick2 | pick3);
    // the diagonal entry: 1 + a + b + c (case 0), 1 + a − b − c (1), 1 − a + b − c (2),
    // 1 − a − b + c (3)
    let sa = (is0 | is1).select(a, -a);
    let sb = (is0 | is2).select(b, -b);
    let sc = (is0 | is3).select(c, -c);
    let d = sum4(a.lit(1.0), sa, sb, sc);
    let (d1, d2, d3) = (m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]);
    let (s1, s2, s3) = (m[0][1] + m[1][0], m[0][2] + m[2][0], m[1][2] + m[2][1]);
    // the rows: [d, d1, d2, d3], [d1, d, s1, s2], [d2, s1, d, s3], [d3, s2, s3, d]
    let v = [
        is0.select(d, is1.select(d1, is2.select(d2, d3))),
        is0.select(d1, is1.select(d, is2.select(s1, s2))),
        is0.select(d2, is1.select(s1, is2.select(d, s3))),
        is0.select(d3, is1.select(s2, is2.select(s3, d))),
    ];
    let n2 = sum_squares(v);
    let q = divide(v, n2.sqrt());
    // canonical sign: flip where w < 0, or w = 0 and the first non-zero of x, y, z is < 0
    let [w, x, y, z] = q;
    let zero = w.lit(0.0);
    let flip = w.lt(zero) | (w.eq(zero) & (x.lt(zero) | (x.eq(zero) & (y.lt(zero) | (y.eq(zero) & z.lt(zero))))));
    let q = xor_signs(q, flip.select(w.lit(-0.0), zero));
    (q, direct_norm_ok(n2))
}

/// Lanes that pass [`Rotation::from_matrix`]'s check: `det m > 0` and `‖mᵀm − I‖_F ≤ tol`,
/// computed in the scalar `determinant` and `orthogonality_error`'s order of operations (so
/// false for NaN or ∞ entries). The scalar norm sums `f32` squares in `f64`; for `f32` the
/// lanes within `64 ε` of the tolerance are left to the scalar check.
#[inline(always)]
pub(crate) fn is_rotation<S: Simd, T: Real>(m: Mat<S, T>, tolerance: T) -> M<S, T> {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let zero = det.lit(0.0);
    let mut acc = [zero; 9];
    for i in 0..3 {
        for j in 0..3 {
            let g = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
            acc[3 * i + j] = if i == j { g - det.lit(1.0) } else { g };
        }
    }
    let err = sum_squares(acc).sqrt();
    let tol = if T::epsilon() < T::lit(1e-10) { tolerance } else { tolerance * (T::one() - T::lit(64.0) * T::epsilon()) };
    zero.lt(det) & err.le(V::splat(det.simd(), tol))
}

/// `batch::from_matrix` ([`Rotation::from_matrix`]): the check and Shepperd's method in
/// lanes; lanes that fail the check (or that the vector formula cannot take) get the scalar
/// method's result or error.
///
/// Rayon threshold: the default (`batch::PARALLEL_THRESHOLD`). The lanes cost ~8 ns an
/// element (`f64`, AVX-512); in a 1- vs 2-thread run from 8·10³ to 10⁶ elements (into a
/// buffer, the machine shared, load ~3 on 2 cores) two threads were 4–10 % slower at every
/// size, so nothing supports going parallel earlier than the other cheap kernels.
pub(crate) struct FromMatrix;
impl<T: Real> Kernel1<T> for FromMatrix {
    type A = Matrix3<T>;
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, m: Mat<S, T>) -> (Q<S, T>, M<S, T>) {
        let (q, ok) = shepperd(m);
        (q, ok & is_rotation(m, T::ORTHOGONALITY_TOLERANCE))
    }
    #[inline(always)]
    fn scalar(&self, m: Matrix3<T>) -> Result<[T; 4], Error> {
        Ok(Rotation::from_matrix(m)?.to_array())
    }
}
