//! Wahba's problem: the rotation `R` that minimises `Σ wᵢ |aᵢ − R bᵢ|²` (scipy's
//! `align_vectors(a, b)`: `R` maps the `b` vectors onto the `a` vectors).
//!
//! Davenport's q-method (Davenport 1968; Markley & Crassidis, *Fundamentals of Spacecraft
//! Attitude Determination and Control*, §5.5): the loss is `Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2 tr(Rᵀ B)`
//! with `B = Σ wᵢ aᵢ bᵢᵀ`, and `tr(R(q)ᵀ B) = qᵀ K q` for Davenport's symmetric 4×4 `K`, so the
//! optimum is the top eigenvector of `K` — always a proper rotation (det +1), mirrored data
//! included, and exact for 180° rotations (no Cayley/Gibbs singularity).
//!
//! The eigenvector is accurate to `ε‖K‖/(λ1 − λ2)`: digits are lost for nearly collinear
//! vectors, and above all at extreme weight ratios, where `‖K‖` follows the heavy pairs and
//! the gap the light ones (weights `[10¹⁰, 1]`: ~10⁻⁶ rad). Forming `B` in `f64` already
//! rounds the light pairs' share away there, so no `f64` method on `B` (SVD included) can do
//! better. quatkit therefore accumulates `B` in double-double (`estimate::double_double`,
//! ~106 bits) and polishes the eigenvector by Newton's method on `f(R) = tr(Rᵀ B)` over
//! `R ← Exp(δ) R`: with `S = B Rᵀ`, the gradient is `g = vee(Sᵀ − S)` (`Σ wᵢ cᵢ × aᵢ`,
//! `cᵢ = R bᵢ`) and the Hessian `M = sym(S) − tr(S) I`, both exact for the `f64` matrix of `R`
//! and solved in double-double. The polish converges quadratically and stops when the Newton
//! decrement `g·δ` stops falling; the result is as accurate as `f64` can hold (~1e-16 rad)
//! at weight ratios up to ~10¹³, where the `f64` eigen-solver can still separate `λ1` from
//! `λ2` to start it.

use super::double_double::{solve3, Dd};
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
            // B = Σ w a bᵀ: a and b each scaled to unit exponent where needed (R does not
            // change), summed in double-double
            let (sa, sb) = (if far(ea) { -ea } else { 0 }, if far(eb) { -eb } else { 0 });
            let mut bdd = [[Dd::default(); 3]; 3];
            for &n in &used {
                let w = weight(n);
                let (x, y) = (a64[n].map(|c| ldexp(c, sa)), b64[n].map(|c| ldexp(c, sb)));
                for i in 0..3 {
                    let wx = Dd::product(w, x[i]);
                    for j in 0..3 {
                        bdd[i][j] = bdd[i][j] + wx * y[j];
                    }
                }
            }
            let m = bdd.map(|row| row.map(Dd::to_f64));
            let hint = "the vectors do not determine the rotation (are they all parallel?)";
            let (v, _, _) = top_eigenvector(davenport_matrix(m), WHAT, hint)?;
            let r64 = Rotation::from_quaternion_unchecked(Quaternion::from_array(v).normalize_unchecked());
            let q = newton_polish(r64, &bdd).to_array();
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

/// The most Newton steps taken (quadratic convergence needs three or four).
const NEWTON_STEPS: usize = 6;

/// The gradient `g` and Hessian `M` of `δ ↦ tr((Exp(δ) R)ᵀ B)` at `δ = 0` (see the module
/// docs): `S = B Rᵀ`, `g = vee(Sᵀ − S)`, `M = sym(S) − tr(S) I`, in double-double for the
/// `f64` matrix of `r`.
fn local_model(r: Rotation<f64>, b: &[[Dd; 3]; 3]) -> ([Dd; 3], [[Dd; 3]; 3]) {
    let rm = r.to_matrix();
    // S_ij = Σ_k B_ik R_jk (= Σ w a_i c_j)
    let s: [[Dd; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| (0..3).fold(Dd::default(), |acc, k| acc + b[i][k] * rm[j][k])));
    let g = [s[2][1] - s[1][2], s[0][2] - s[2][0], s[1][0] - s[0][1]];
    let tr = s[0][0] + s[1][1] + s[2][2];
    let m = std::array::from_fn(|i| std::array::from_fn(|j| (s[i][j] + s[j][i]) * 0.5 - if i == j { tr } else { Dd::default() }));
    (g, m)
}

/// Newton's method for the maximum of `tr(Rᵀ B)` from the q-method's `r`: `δ = −M⁻¹ g`,
/// `R ← Exp(δ) R`. Each step must be an ascent direction of the model (the Newton decrement
/// `g·δ = −gᵀM⁻¹g`, computed without cancellation, is not negative) shorter than 1 rad and
/// than the step before: quadratic convergence shrinks the steps (1e-4, 1e-13, 1e-16 rad at
/// a 10¹² weight ratio) until they reach the rounding floor of `R`. A step that is not
/// shorter ends the polish; if it is still well above that floor the model did not hold, and
/// the step before it is undone too. (The step length, not the decrement, decides: the
/// decrement weighs a direction by its curvature, so the light pairs' direction — the one the
/// polish is for — is invisible in it beside the heavy pairs' rounding.)
fn newton_polish(mut r: Rotation<f64>, b: &[[Dd; 3]; 3]) -> Rotation<f64> {
    let floor = 64.0 * f64::EPSILON;
    let (mut before, mut last) = (r, f64::INFINITY);
    for _ in 0..NEWTON_STEPS {
        let (g, m) = local_model(r, b);
        let Some(delta) = solve3(m, g.map(|x| -x)) else { break };
        let decrement = (0..3).fold(Dd::default(), |s, i| s + g[i] * delta[i]).to_f64();
        let step = delta.map(Dd::to_f64);
        let size = vec3::norm(step);
        if !(decrement >= 0.0 && size < 1.0) || size >= last {
            if size > floor && last.is_finite() {
                r = before;
            }
            break;
        }
        (before, last) = (r, size);
        let turn = Rotation::from_rotvec_unchecked(step);
        r = Rotation::from_quaternion_unchecked(turn.quaternion() * r.quaternion()).renormalize();
        if size <= f64::EPSILON {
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
    fn extreme_weight_ratios_keep_the_light_pairs_digits() {
        // Noise-free sets with one pair weighted 10^k: the truth is the optimum for every
        // weight (up to the rounding of a = R b). The f64 q-method alone is off by
        // ~ε 10^k (1e-4 rad at 10^12); the double-double Newton polish recovers it.
        let b = [[0.3, -1.2, 0.5], [1.0, 0.4, -0.7], [-0.2, 0.9, 1.1], [0.8, 0.8, 0.1]];
        for (case, axis) in [[0.2, -1.0, 2.5], [1.0, 1.0, -0.3], [0.0, 3.0, 0.1]].into_iter().enumerate() {
            let truth = R::from_rotvec(axis).unwrap();
            let a = b.map(|v| truth.apply(v));
            for k in [6, 8, 10, 12] {
                let mut w = [1.0, 0.5, 2.0, 1.5];
                w[case] = 10f64.powi(k);
                let (r, _) = R::align_vectors(&a, &b, Some(&w)).unwrap();
                assert!(r.angle_to(truth) < 2e-15, "case {case}, 1e{k}: {:e}", r.angle_to(truth));
            }
        }
        // scipy's antiparallel case: primary b = −e₁ onto a slightly turned e₁ at weight
        // 1e10; the exact constraint differs from the weighted optimum by ~1e-14 rad here
        let dr = R::from_rotvec([1.3e-4, -0.7e-4, 2.1e-4]).unwrap();
        let a = [dr.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]];
        let b = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let (weighted, _) = R::align_vectors(&a, &b, Some(&[1e10, 1.0])).unwrap();
        let (exact, _) = R::align_vectors_constrained(&a, &b, None, 0).unwrap();
        assert!(weighted.angle_to(exact) < 1e-13, "{:e}", weighted.angle_to(exact));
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
