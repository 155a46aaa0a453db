//! The shortest arc: the smallest rotation taking the direction of `a` to that of `b`.
//!
//! With `c = a × b` and `d = a·b`, the answer is `q ∝ [|a||b| + d, c]`. Near 180° both parts
//! are small and `|a||b| + d` cancels, so quatkit evaluates
//! * `c` with Kahan's fused difference of products (each component `x y − z t` to ~1 ulp,
//!   however much it cancels), because `a × b` of nearly (anti)parallel vectors is where the
//!   plain formula loses all its digits;
//! * the scalar part as `|a||b| + d` when `d ≥ 0` and as `|c|²/(|a||b| − d)` when `d < 0`
//!   (the same number, by `(|a||b|)² = d² + |c|²`, without the cancellation).
//!
//! Inputs are first scaled by exact powers of two, so no product overflows or underflows.
//! Exactly antiparallel vectors have no unique shortest arc: quatkit turns by π about
//! `â × e`, with `e` the coordinate axis least aligned with `a` (documented convention).

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

/// `x y − z t` to about one ulp (Kahan's algorithm with fused multiply-adds).
#[inline]
fn diff_of_products<T: Real>(x: T, y: T, z: T, t: T) -> T {
    let zt = z * t;
    let err = (-z).mul_add(t, zt); // zt − z t exactly
    x.mul_add(y, -zt) + err
}

/// `a × b` with every component accurate to about one ulp.
#[inline]
fn accurate_cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [
        diff_of_products(a[1], b[2], a[2], b[1]),
        diff_of_products(a[2], b[0], a[0], b[2]),
        diff_of_products(a[0], b[1], a[1], b[0]),
    ]
}

/// `v` scaled by an exact power of two so that its largest component lies in `[1, 2)`.
fn scale_to_unit_exponent<T: Real>(v: [T; 3]) -> [T; 3] {
    let m = v.iter().fold(T::zero(), |m, x| m.max(x.abs()));
    let e = m.log2().floor();
    // 2^-e in two halves: each half is representable even when e is near the exponent range.
    let h1 = T::lit(2.0).powi(-(e.as_f64() as i32) / 2);
    let h2 = T::lit(2.0).powi(-(e.as_f64() as i32) + (e.as_f64() as i32) / 2);
    vec3::scale(vec3::scale(v, h1), h2)
}

impl<T: Real> Rotation<T> {
    /// The smallest rotation taking the direction of `a` to the direction of `b`
    /// (`R â = b̂`, rotation axis along `a × b`, angle `∠(a, b)`), accurate to rounding up to
    /// and at 180°.
    ///
    /// # Errors
    /// [`Error::ZeroVector`] if `a` or `b` is zero, [`Error::NonFinite`] for NaN/∞.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_two_vectors([1.0f64, 0.0, 0.0], [0.0, 2.0, 0.0]).unwrap();
    /// let p = r.apply([1.0, 0.0, 0.0]);
    /// assert!(p[0].abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
    /// ```
    pub fn from_two_vectors(a: [T; 3], b: [T; 3]) -> Result<Self, Error> {
        check_finite("from_two_vectors", &[a[0], a[1], a[2], b[0], b[1], b[2]])?;
        if a.iter().all(|x| *x == T::zero()) || b.iter().all(|x| *x == T::zero()) {
            return Err(Error::ZeroVector { what: "from_two_vectors" });
        }
        let (a, b) = (scale_to_unit_exponent(a), scale_to_unit_exponent(b));
        let c = accurate_cross(a, b);
        let d = vec3::dot(a, b);
        let ab = vec3::norm(a) * vec3::norm(b);
        let nc = vec3::norm(c); // |c|² itself can underflow (|c| = 1e-300)
        if nc == T::zero() && d < T::zero() {
            // exactly antiparallel: a half turn about an axis perpendicular to a
            let mut e = [T::zero(); 3];
            let least = (0..3).fold(0, |best, i| if a[i].abs() < a[best].abs() { i } else { best });
            e[least] = T::one();
            let axis = vec3::cross(a, e);
            let n = vec3::norm(axis);
            return Ok(Rotation::from_quaternion_unchecked(Quaternion::from_parts(T::zero(), vec3::scale(axis, T::one() / n))));
        }
        let w = if d >= T::zero() { ab + d } else { nc * (nc / (ab - d)) };
        let q = Quaternion::from_parts(w, c);
        Ok(Rotation::from_quaternion_unchecked(q.normalize_unchecked()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn maps_a_onto_b_at_every_angle() {
        let a = [0.3, -1.2, 2.0];
        for k in 1..16 {
            for base in [0.0, std::f64::consts::PI] {
                let angle = if base == 0.0 { 10f64.powi(-k) } else { base - 10f64.powi(-k) };
                let b = R::from_axis_angle([1.0, 1.0, 0.3], angle).unwrap().apply(a);
                let r = R::from_two_vectors(a, [b[0] * 3.0, b[1] * 3.0, b[2] * 3.0]).unwrap();
                let ra = r.apply(a);
                let err: f64 = (0..3).map(|i| (ra[i] - b[i]).powi(2)).sum::<f64>().sqrt();
                assert!(err < 2e-15 * 2.4, "angle {angle}: {err}");
            }
        }
    }

    #[test]
    fn antiparallel_parallel_and_zero() {
        let r = R::from_two_vectors([1.0, 2.0, 3.0], [-2.0, -4.0, -6.0]).unwrap();
        assert_eq!(r.quaternion().w, 0.0);
        let p = r.apply([1.0, 2.0, 3.0]);
        assert!((p[0] + 1.0).abs() < 1e-15 && (p[2] + 3.0).abs() < 1e-15);
        assert_eq!(R::from_two_vectors([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]).unwrap(), R::identity());
        assert!(matches!(R::from_two_vectors([0.0; 3], [1.0, 0.0, 0.0]), Err(Error::ZeroVector { .. })));
        assert!(R::from_two_vectors([1e300, 1e300, 0.0], [0.0, 1e-300, 1e-300]).unwrap().angle() > 1.0);
    }
}
