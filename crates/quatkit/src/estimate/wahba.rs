//! Wahba's problem: the rotation `R` that minimises `Σ wᵢ |aᵢ − R bᵢ|²` (scipy's
//! `align_vectors(a, b)`: `R` maps the `b` vectors onto the `a` vectors).
//!
//! Davenport's q-method (Davenport 1968; Markley & Crassidis, *Fundamentals of Spacecraft
//! Attitude Determination and Control*, §5.5): the loss is `Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2 tr(Rᵀ B)`
//! with `B = Σ wᵢ aᵢ bᵢᵀ`, and `tr(R(q)ᵀ B) = qᵀ K q` for Davenport's symmetric 4×4 `K`, so the
//! optimum is the top eigenvector of `K` — always a proper rotation (det +1), mirrored data
//! included, and exact for 180° rotations (no Cayley/Gibbs singularity). Two Gauss–Newton
//! steps on the loss then polish it to the accuracy the data allow (the eigenvector alone
//! loses digits as `λ1 − λ2` shrinks, for nearly collinear vectors).

use crate::error::{check_finite_element, Error, Num};
use crate::linalg::{davenport_matrix, top_eigenvector};
use crate::quaternion::Quaternion;
use crate::real::{ldexp, max_exponent, vec3, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The rotation that best maps the vectors `b` onto `a`, and the root of the weighted
    /// sum of squared distances `rssd = √(Σ wᵢ |aᵢ − R bᵢ|²)`. `weights = None` weighs all
    /// pairs 1. A single pair (or a single non-zero weight) has no unique answer; quatkit
    /// then returns the shortest arc from `b` to `a` ([`Rotation::from_two_vectors`]).
    ///
    /// Any finite data are accepted: only the ratios of the weights matter (they are scaled by
    /// an exact power of two, so `[1e308, 1e308]` works), and vectors far from unit length
    /// (`1e300`, `1e-300`) are scaled by exact powers of two where a product could overflow or
    /// underflow. The rotation is unit to 2 ulp.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for `a`, `b`, `weights` of different lengths;
    /// [`Error::InvalidArgument`] for no vectors, or a negative weight or all-zero weights;
    /// [`Error::NonFinite`] for a NaN/∞ weight or vector component — these name the first bad
    /// element (`"weights[1] = -1"`, `"b[2] = [0, NaN, 1]"`); [`Error::NotUnique`] when the
    /// vectors do not determine the rotation (e.g. all parallel); [`Error::Overflow`] when the
    /// `rssd` itself is beyond the largest float.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let truth = Rotation::from_rotvec([0.2, -1.0, 2.5]).unwrap();
    /// let b = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.2, -1.0]];
    /// let a = b.map(|v| truth.apply(v));
    /// let (r, rssd) = Rotation::align_vectors(&a, &b, None).unwrap();
    /// assert!(r.angle_to(truth) < 1e-15 && rssd < 1e-15);
    /// let (huge, _) = Rotation::align_vectors(&a, &b, Some(&[1e308, 1e308, 1e308])).unwrap();
    /// assert!(huge.angle_to(truth) < 1e-15);
    /// ```
    pub fn align_vectors(a: &[[T; 3]], b: &[[T; 3]], weights: Option<&[T]>) -> Result<(Self, T), Error> {
        const WHAT: &str = "align_vectors";
        if a.len() != b.len() {
            return Err(Error::LengthMismatch { what: "align_vectors: b", expected: a.len(), found: b.len() });
        }
        if a.is_empty() {
            return Err(Error::InvalidArgument { what: WHAT, message: "no vectors given".into() });
        }
        // weights / 2^ew lie in [0, 4); ew even, so that √(2^ew) is exact
        let ew = super::check_weights(WHAT, "align_vectors: weights", weights, a.len())?;
        let ew = ew - ew.rem_euclid(2);
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            check_finite_element(WHAT, "a", i, x)?;
            check_finite_element(WHAT, "b", i, y)?;
        }
        let weight = |i: usize| weights.map_or(1.0, |w| ldexp(w[i].as_f64(), -ew));
        let used: Vec<usize> = (0..a.len()).filter(|&i| weight(i) > 0.0).collect();
        let a64: Vec<[f64; 3]> = a.iter().map(|v| v.map(<T as Real>::as_f64)).collect();
        let b64: Vec<[f64; 3]> = b.iter().map(|v| v.map(<T as Real>::as_f64)).collect();
        let exponent_of = |v: &[[f64; 3]]| used.iter().filter_map(|&i| max_exponent(&v[i])).max().unwrap_or(0);
        let (ea, eb) = (exponent_of(&a64), exponent_of(&b64));
        let far = |e: i32| e.abs() > 400;
        // The residuals a − R b mix a and b: scaled by one power of two (the larger), if at all.
        let ev = if far(ea) || far(eb) { ea.max(eb) } else { 0 };
        let r = if used.len() == 1 {
            Rotation::from_two_vectors(b[used[0]], a[used[0]])?
        } else {
            // B = Σ w a bᵀ: a and b each scaled to unit exponent where needed (R does not change)
            let (sa, sb) = (if far(ea) { -ea } else { 0 }, if far(eb) { -eb } else { 0 });
            let mut m = [[0.0f64; 3]; 3];
            for &n in &used {
                let w = weight(n);
                let (x, y) = (a64[n].map(|c| ldexp(c, sa)), b64[n].map(|c| ldexp(c, sb)));
                for i in 0..3 {
                    for j in 0..3 {
                        m[i][j] += w * x[i] * y[j];
                    }
                }
            }
            let hint = "the vectors do not determine the rotation (are they all parallel?)";
            let (v, _, _) = top_eigenvector(davenport_matrix(m), WHAT, hint)?;
            let r64 = Rotation::from_quaternion_unchecked(Quaternion::from_array(v).normalize_unchecked());
            let pairs: Vec<(f64, [f64; 3], [f64; 3])> =
                used.iter().map(|&n| (weight(n), a64[n].map(|c| ldexp(c, -ev)), b64[n].map(|c| ldexp(c, -ev)))).collect();
            let q = refine(r64, &pairs).to_array();
            let q = Quaternion::new(T::lit(q[0]), T::lit(q[1]), T::lit(q[2]), T::lit(q[3]));
            Rotation::from_product(q.normalize_unchecked()).canonical()
        };
        let r64 = Rotation::from_quaternion_unchecked(Quaternion::from_array(r.to_array().map(<T as Real>::as_f64)));
        let sum: f64 = (0..a.len())
            .map(|n| {
                let (x, y) = (a64[n].map(|c| ldexp(c, -ev)), b64[n].map(|c| ldexp(c, -ev)));
                let d = vec3::add(x, vec3::scale(r64.apply_unscaled(y), -1.0));
                weight(n) * vec3::dot(d, d)
            })
            .sum();
        let rssd = T::lit(ldexp(sum.sqrt(), ew / 2 + ev));
        if !rssd.is_finite() {
            let value = format!("rssd = √(Σ wᵢ |aᵢ − R bᵢ|²) = {} · 2^{}", Num(sum.sqrt()), ew / 2 + ev);
            return Err(Error::Overflow { what: "align_vectors", value });
        }
        Ok((r, rssd))
    }
}

/// `Σ wᵢ |aᵢ − R bᵢ|²`.
fn loss(r: Rotation<f64>, pairs: &[(f64, [f64; 3], [f64; 3])]) -> f64 {
    pairs
        .iter()
        .map(|&(w, a, b)| {
            let d = vec3::add(a, vec3::scale(r.apply_unscaled(b), -1.0));
            w * vec3::dot(d, d)
        })
        .sum()
}

/// Gauss–Newton steps on the loss itself, from the q-method's answer. The eigenvector of `K`
/// is accurate to `ε‖K‖/(λ1 − λ2)`, which for nearly collinear vectors is well above what the
/// data determine; a step `R ← Exp(δ) R` with `(Σ wᵢ(|cᵢ|² I − cᵢcᵢᵀ)) δ = Σ wᵢ cᵢ × (aᵢ − cᵢ)`,
/// `cᵢ = R bᵢ`, works from the residuals and recovers the digits. A step is kept only if it
/// lowers the loss.
fn refine(mut r: Rotation<f64>, pairs: &[(f64, [f64; 3], [f64; 3])]) -> Rotation<f64> {
    use nalgebra::{Matrix3, Vector3};
    let mut best = loss(r, pairs);
    for _ in 0..2 {
        let mut h = Matrix3::<f64>::zeros();
        let mut g = Vector3::<f64>::zeros();
        for &(w, a, b) in pairs {
            let c = r.apply_unscaled(b);
            let cv = Vector3::from(c);
            h += (Matrix3::identity() * cv.norm_squared() - cv * cv.transpose()) * w;
            g += Vector3::from(vec3::cross(c, vec3::add(a, vec3::scale(c, -1.0)))) * w;
        }
        let Some(delta) = h.lu().solve(&g) else { break };
        if !delta.iter().all(|x| x.is_finite()) {
            break;
        }
        let step = Rotation::from_rotvec_unchecked([delta[0], delta[1], delta[2]]);
        let candidate = Rotation::from_quaternion_unchecked(step.quaternion() * r.quaternion()).renormalize();
        let l = loss(candidate, pairs);
        if l < best {
            best = l;
            r = candidate;
        } else {
            break;
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn recovers_half_turns_and_stays_proper_for_mirrors() {
        let b = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
        for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 2.0, -2.0]] {
            let truth = R::from_axis_angle(axis, std::f64::consts::PI).unwrap();
            let a = b.map(|v| truth.apply(v));
            let (r, rssd) = R::align_vectors(&a, &b, None).unwrap();
            assert!(r.angle_to(truth) < 1e-15, "{axis:?}: {}", r.angle_to(truth));
            assert!(rssd < 1e-14);
        }
        let b2 = [[1.0, 0.2, 0.0], [0.0, 2.0, 0.1], [0.3, 0.0, 0.5], [0.3, -0.2, 1.0]];
        let mirrored = b2.map(|v| [v[0], v[1], -v[2]]);
        let (r, rssd) = R::align_vectors(&mirrored, &b2, None).unwrap();
        let m = r.to_matrix();
        assert!((crate::convert::matrix::determinant(m) - 1.0).abs() < 1e-15);
        assert!(rssd > 1.0);
    }

    #[test]
    fn degenerate_inputs() {
        let a = [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert!(matches!(R::align_vectors(&a, &a, None), Err(Error::NotUnique { .. })));
        let (r, _) = R::align_vectors(&[[0.0, 1.0, 0.0]], &[[1.0, 0.0, 0.0]], None).unwrap();
        assert!((r.apply([1.0, 0.0, 0.0])[1] - 1.0).abs() < 1e-15, "single pair: shortest arc");
        assert!(R::align_vectors(&a, &a[..1], None).is_err());
        assert!(R::align_vectors(&a, &a, Some(&[1.0, -1.0])).is_err());
        assert!(R::align_vectors::<>(&[], &[], None).is_err());
    }
}
