//! Elementwise quaternion algebra over slices: the kernels behind the Python `Quaternion`'s
//! operators (`+ − × ÷`, `abs`, `conj`, `inverse`, `exp`, `log`, `**`) and Lerp over
//! batches of rotations.
//!
//! Same rules as the rest of [`crate::batch`]: quaternions are `[w, x, y, z]`, every input
//! has length 1 (broadcast) or the output's length (else [`Error::LengthMismatch`]), large
//! batches run on rayon's threads, and fallible kernels report the first failing element as
//! [`Error::AtIndex`]. Each kernel is the slice form of one [`Quaternion`] method, so the
//! formulas (and their numerical care) are documented once, there.
//!
//! ```
//! use quatkit::batch::algebra;
//! let i = [[0.0, 1.0, 0.0, 0.0]];
//! let j = [[0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0]];
//! let mut out = [[0.0; 4]; 2];
//! algebra::mul(&i, &j, &mut out).unwrap();
//! assert_eq!(out, [[0.0, 0.0, 0.0, 1.0], [-1.0, 0.0, 0.0, 0.0]]); // ij = k, ii = -1
//! ```

use super::checked::{map1_finite, map2_finite, AllFinite};
use super::kernel::{map1, try_map1, try_map2, try_map3};
use super::output::Output;
use crate::error::{nums, Error, Num};
use crate::quaternion::Quaternion;
use crate::real::{ldexp, max_exponent, Real};
use crate::Rotation;

#[inline]
fn q<T: Real>(a: [T; 4]) -> Quaternion<T> {
    Quaternion::from_array(a)
}

/// [`Error::Overflow`] of `what` for the inputs named and printed.
fn overflow<T: Real>(what: &'static str, inputs: &[(&str, &[T])]) -> Error {
    let parts: Vec<String> = inputs
        .iter()
        .map(|(name, x)| if x.len() == 1 { format!("{name} = {}", Num(x[0])) } else { format!("{name} = {}", nums(x)) })
        .collect();
    Error::Overflow { what, value: parts.join(", ") }
}

/// `Ok(r)`, unless `r` has a non-finite component although every input is finite:
/// [`Error::Overflow`] naming the inputs (a true result beyond the largest float is an error,
/// never a silent `inf` or NaN). Non-finite inputs pass through as IEEE arithmetic has them.
#[inline]
fn no_overflow<T: Real, R: AllFinite>(what: &'static str, r: R, inputs: &[(&str, &[T])]) -> Result<R, Error> {
    if r.all_finite() || !inputs.iter().all(|(_, x)| x.iter().all(|c| c.is_finite())) {
        return Ok(r);
    }
    Err(overflow(what, inputs))
}

/// `out[i] = a[i] + b[i]`, componentwise: `[s + s', v + v']`.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] for the first finite pair whose sum is beyond
/// the largest float; [`Error::LengthMismatch`].
pub fn add<T: Real>(a: &[[T; 4]], b: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("b", b), out, |a, b| (q(a) + q(b)).to_array(), |a, b| overflow("add", &[("a", &a), ("b", &b)]))
}

/// `out[i] = a[i] − b[i]`, componentwise.
///
/// # Errors
/// As [`add`].
pub fn sub<T: Real>(a: &[[T; 4]], b: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("b", b), out, |a, b| (q(a) - q(b)).to_array(), |a, b| overflow("sub", &[("a", &a), ("b", &b)]))
}

/// `out[i] = a[i] b[i]`, the Hamilton product `[s s' − v·v', v × v' + s v' + s' v]` (not
/// renormalised: for the composition of rotations, see [`crate::batch::compose`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] for the first finite pair whose product is
/// beyond the largest float; [`Error::LengthMismatch`].
pub fn mul<T: Real>(a: &[[T; 4]], b: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("b", b), out, |a, b| (q(a) * q(b)).to_array(), |a, b| overflow("mul", &[("a", &a), ("b", &b)]))
}

/// `out[i] = a[i] b[i]⁻¹`, right division, with `b⁻¹ = b*/‖b‖²` ([`Quaternion::inverse`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] for the first zero divisor (or
/// [`Error::NonFinite`] for a non-finite one, or [`Error::Overflow`] for a quotient beyond
/// the largest float); [`Error::LengthMismatch`].
pub fn div<T: Real>(a: &[[T; 4]], b: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("a", a), ("b", b), out, |a, b| {
        let inv = divisor(q(b))?;
        if inv.is_finite() {
            no_overflow("division", (q(a) * inv).to_array(), &[("a", &a), ("b", &b)])
        } else {
            // 1/b overflows although a/b may not: a/b = (a 2^-e)/(b 2^-e)
            let e = max_exponent(&b).unwrap_or(0);
            let (sa, sb) = (q(a).to_array().map(|c| ldexp(c, -e)), q(b).to_array().map(|c| ldexp(c, -e)));
            no_overflow("division", (q(sa) * divisor(q(sb))?).to_array(), &[("a", &a), ("b", &b)])
        }
    })
}

fn divisor<T: Real>(b: Quaternion<T>) -> Result<Quaternion<T>, Error> {
    b.inverse().map_err(|e| match e {
        Error::ZeroQuaternion { .. } => Error::ZeroQuaternion { what: "division" },
        e => e,
    })
}

/// `out[i] = a[i] + s[i]`: a real number added to the scalar part, `[s' + s, v']`.
///
/// # Errors
/// As [`add`].
pub fn add_real<T: Real>(a: &[[T; 4]], s: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("s", s), out, |a, s| [a[0] + s, a[1], a[2], a[3]], |a, s| overflow("add", &[("a", &a), ("s", &[s])]))
}

/// `out[i] = a[i] − s[i]`: `[s' − s, v']`.
///
/// # Errors
/// As [`add`].
pub fn sub_real<T: Real>(a: &[[T; 4]], s: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("s", s), out, |a, s| [a[0] - s, a[1], a[2], a[3]], |a, s| overflow("sub", &[("a", &a), ("s", &[s])]))
}

/// `out[i] = s[i] − a[i]`: `[s − s', −v']`.
///
/// # Errors
/// As [`add`].
pub fn real_sub<T: Real>(s: &[T], a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("s", s), ("a", a), out, |s, a| [s - a[0], -a[1], -a[2], -a[3]], |s, a| overflow("sub", &[("s", &[s]), ("a", &a)]))
}

/// `out[i] = a[i] s[i]`: every component scaled by the real `s` (exactly one rounding each).
///
/// # Errors
/// As [`mul`].
pub fn scale<T: Real>(a: &[[T; 4]], s: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map2_finite(("a", a), ("s", s), out, |a, s| (q(a) * s).to_array(), |a, s| overflow("mul", &[("a", &a), ("s", &[s])]))
}

/// `out[i] = a[i] / s[i]` for a real `s`: every component divided (one rounding each).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::InvalidArgument`] where `s[i] = 0`,
/// [`Error::NonFinite`] where `s[i]` is NaN or infinite, or [`Error::Overflow`] where the
/// quotient is beyond the largest float; [`Error::LengthMismatch`].
pub fn div_real<T: Real>(a: &[[T; 4]], s: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("a", a), ("s", s), out, |a, s| {
        if !s.is_finite() {
            return Err(Error::NonFinite { what: "division", value: format!("{}", Num(s)) });
        }
        if s == T::zero() {
            return Err(Error::InvalidArgument { what: "division", message: "division by zero".into() });
        }
        no_overflow("division", (q(a) / s).to_array(), &[("a", &a), ("s", &[s])])
    })
}

/// `out[i] = s[i] a[i]⁻¹` for a real `s` (reals commute with quaternions, so left and right
/// division agree).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] where `a[i] = 0`, or
/// [`Error::Overflow`] where the quotient is beyond the largest float; [`Error::LengthMismatch`].
pub fn real_div<T: Real>(s: &[T], a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("s", s), ("a", a), out, |s, a| no_overflow("division", (divisor(q(a))? * s).to_array(), &[("s", &[s]), ("a", &a)]))
}

/// `out[i] = −a[i]`.
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn neg<T: Real>(a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map1(("a", a), out, |a| (-q(a)).to_array())
}

/// `out[i] = a[i]* = [s, −v]`, the conjugate.
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn conj<T: Real>(a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map1(("a", a), out, |a| q(a).conj().to_array())
}

/// `out[i] = ‖a[i]‖ = sqrt(s² + x² + y² + z²)`, overflow- and underflow-safe ([`Quaternion::norm`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] where the norm itself is beyond the largest
/// float (`[1.7e308; 4]`); [`Error::LengthMismatch`].
pub fn norm<T: Real>(a: &[[T; 4]], out: impl Output<T>) -> Result<(), Error> {
    map1_finite(("a", a), out, |a| q(a).norm(), |a| overflow("norm", &[("a", &a)]))
}

/// `out[i] = a[i]·b[i] = s s' + v·v'`, the Euclidean inner product of the components.
///
/// # Errors
/// As [`mul`].
pub fn dot<T: Real>(a: &[[T; 4]], b: &[[T; 4]], out: impl Output<T>) -> Result<(), Error> {
    map2_finite(("a", a), ("b", b), out, |a, b| q(a).dot(q(b)), |a, b| overflow("dot", &[("a", &a), ("b", &b)]))
}

/// `out[i] = a[i]⁻¹ = a*/‖a‖²` ([`Quaternion::inverse`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] / [`Error::NonFinite`], or
/// [`Error::Overflow`] where the inverse is beyond the largest float (`[5e-324, 0, 0, 0]`);
/// [`Error::LengthMismatch`].
pub fn inverse<T: Real>(a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("a", a), out, |a| no_overflow("inverse", q(a).inverse()?.to_array(), &[("a", &a)]))
}

/// `out[i] = exp(a[i]) = e^s [cos‖v‖, sinc‖v‖ v]` ([`Quaternion::exp`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] for the first finite `a[i]` whose exponential
/// is beyond the largest float (`exp([1.7e308; 4])`, `exp(710)`); [`Error::LengthMismatch`].
pub fn exp<T: Real>(a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("a", a), out, |a| no_overflow("exp", q(a).exp().to_array(), &[("a", &a)]))
}

/// `out[i] = ln a[i] = [ln‖a‖, atan2(‖v‖, s) v/‖v‖]`, the principal logarithm ([`Quaternion::ln`]);
/// finite for every finite non-zero `a[i]`, `[1.7e308; 4]` included (`ln‖a‖ = 710.4`).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] for the first zero `a[i]` (`ln 0 = −∞`);
/// [`Error::LengthMismatch`].
pub fn ln<T: Real>(a: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("a", a), out, |a| {
        if q(a) == Quaternion::zero() {
            return Err(Error::ZeroQuaternion { what: "ln (the logarithm of 0 is -inf)" });
        }
        Ok(q(a).ln().to_array())
    })
}

/// `out[i] = a[i]^t[i] = exp(t ln a)`, the real power ([`Quaternion::powf`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] where `a[i] = 0` and `t[i] < 0` (as the
/// inverse of zero), or [`Error::Overflow`] where the power is beyond the largest float;
/// [`Error::LengthMismatch`].
pub fn powf<T: Real>(a: &[[T; 4]], t: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("a", a), ("t", t), out, |a, t| {
        if q(a) == Quaternion::zero() && t < T::zero() {
            return Err(Error::ZeroQuaternion { what: "powf (zero to a negative power)" });
        }
        no_overflow("powf", q(a).powf(t).to_array(), &[("a", &a), ("t", &[t])])
    })
}

/// `out[i] = Lerp(q0[i], q1[i], h[i]) = f/‖f‖` with `f = q0 (1 − h) + q1 h`, the lecture's Lerp
/// of unit quaternions taken literally (no shortest-path flip, [`Rotation::lerp`]); unit to 2 ulp.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] for the first element where `f = 0`
/// (`q1 = −q0` at `h = 1/2`), or [`Error::NonFinite`] for a non-finite `h`; [`Error::LengthMismatch`].
pub fn lerp<T: Real>(q0: &[[T; 4]], q1: &[[T; 4]], h: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map3(("q0", q0), ("q1", q1), ("h", h), out, |a, b, h| {
        let (a, b) = (Rotation::from_quaternion_unchecked(q(a)), Rotation::from_quaternion_unchecked(q(b)));
        Ok(a.lerp(b, h)?.to_array())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    type Q = Quaternion<f64>;

    fn arr(v: &[Q]) -> Vec<[f64; 4]> {
        v.iter().map(|q| q.to_array()).collect()
    }

    #[test]
    fn operators_match_the_scalar_methods() {
        let a = [Q::new(0.5, -1.0, 2.0, 0.25), Q::new(-1.5, 0.75, 3.0, -2.0)];
        let b = [Q::new(2.0, 0.0, -1.0, 4.0), Q::new(0.1, 0.2, 0.3, 0.4)];
        let (aa, bb) = (arr(&a), arr(&b));
        let mut out = vec![[0.0; 4]; 2];
        add(&aa, &bb, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0] + b[0], a[1] + b[1]]));
        sub(&aa, &bb, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0] - b[0], a[1] - b[1]]));
        mul(&aa, &bb, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0] * b[0], a[1] * b[1]]));
        div(&aa, &bb, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0] * b[0].inverse().unwrap(), a[1] * b[1].inverse().unwrap()]));
        conj(&aa, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0].conj(), a[1].conj()]));
        neg(&aa, &mut out).unwrap();
        assert_eq!(out, arr(&[-a[0], -a[1]]));
        exp(&aa, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0].exp(), a[1].exp()]));
        ln(&aa, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0].ln(), a[1].ln()]));
        powf(&aa, &[0.5, 3.0], &mut out).unwrap();
        assert_eq!(out, arr(&[a[0].powf(0.5), a[1].powf(3.0)]));
        inverse(&aa, &mut out).unwrap();
        assert_eq!(out, arr(&[a[0].inverse().unwrap(), a[1].inverse().unwrap()]));
        let mut n = vec![0.0; 2];
        norm(&aa, &mut n).unwrap();
        assert_eq!(n, vec![a[0].norm(), a[1].norm()]);
        dot(&aa, &bb, &mut n).unwrap();
        assert_eq!(n, vec![a[0].dot(b[0]), a[1].dot(b[1])]);
    }

    #[test]
    fn reals_act_on_the_scalar_part_or_scale() {
        let a = [[1.0, 2.0, 3.0, 4.0]];
        let mut out = [[0.0; 4]];
        add_real(&a, &[10.0], &mut out).unwrap();
        assert_eq!(out, [[11.0, 2.0, 3.0, 4.0]]);
        sub_real(&a, &[10.0], &mut out).unwrap();
        assert_eq!(out, [[-9.0, 2.0, 3.0, 4.0]]);
        real_sub(&[10.0], &a, &mut out).unwrap();
        assert_eq!(out, [[9.0, -2.0, -3.0, -4.0]]);
        scale(&a, &[0.5], &mut out).unwrap();
        assert_eq!(out, [[0.5, 1.0, 1.5, 2.0]]);
        div_real(&a, &[3.0], &mut out).unwrap();
        assert_eq!(out, [[1.0 / 3.0, 2.0 / 3.0, 1.0, 4.0 / 3.0]]);
        real_div(&[2.0], &[[0.0, 0.0, 2.0, 0.0]], &mut out).unwrap();
        assert_eq!(out, [[0.0, 0.0, -1.0, 0.0]]); // 2 / (2j) = -j
    }

    #[test]
    fn zero_divisors_are_reported_with_their_index() {
        let a = [[1.0, 0.0, 0.0, 0.0]];
        let b = [[1.0, 0.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        let mut out = [[0.0; 4]; 3];
        let e = div(&a, &b, &mut out).unwrap_err();
        assert_eq!(e.index(), Some(1));
        assert!(e.to_string().contains("division") && e.to_string().contains("zero"), "{e}");
        let e = div_real(&a, &[1.0, 2.0, 0.0], &mut out).unwrap_err();
        assert_eq!(e.to_string(), "element 2: division: division by zero");
        assert_eq!(inverse(&b, &mut out).unwrap_err().index(), Some(1));
        assert_eq!(real_div(&[1.0], &b, &mut out).unwrap_err().index(), Some(1));
        let e = add(&b[..2], &b, &mut out).unwrap_err();
        assert!(matches!(e, Error::LengthMismatch { .. }));
    }

    #[test]
    fn lerp_is_the_lecture_formula_and_reports_the_zero_blend() {
        let a = Rotation::from_rotvec([0.3, -0.2, 0.1]).unwrap();
        let b = Rotation::from_rotvec([-1.0, 0.5, 2.0]).unwrap();
        let mut out = [[0.0; 4]; 3];
        lerp(&[a.to_array()], &[b.to_array()], &[0.0, 0.25, 1.0], &mut out).unwrap();
        assert_eq!(out[1], a.lerp(b, 0.25).unwrap().to_array());
        let f = a.quaternion() * 0.75 + b.quaternion() * 0.25;
        for (got, want) in out[1].iter().zip((f / f.norm()).to_array()) {
            let d: f64 = got - want;
            assert!(d.abs() < 1e-16);
        }
        let minus_a = (-a.quaternion()).to_array();
        let e = lerp(&[a.to_array()], &[minus_a], &[0.0, 0.25, 0.5], &mut out).unwrap_err();
        assert_eq!(e.index(), Some(2));
        assert!(e.to_string().contains("q1 = -q0"), "{e}");
    }

    #[test]
    fn float32_kernels() {
        let a = [[1.0f32, 2.0, 3.0, 4.0]];
        let mut n = [0.0f32];
        norm(&a, &mut n).unwrap();
        assert!((n[0] - 30f32.sqrt()).abs() <= f32::EPSILON * 6.0);
        let mut out = [[0.0f32; 4]];
        mul(&a, &a, &mut out).unwrap();
        assert_eq!(out, [[1.0 - 4.0 - 9.0 - 16.0, 4.0, 6.0, 8.0]]);
    }
}
