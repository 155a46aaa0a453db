//! Euler angles: all 12 sequences (6 Tait–Bryan, 6 proper), intrinsic and extrinsic.
//!
//! A sequence is a string of axes, as scipy users know them: lower case is extrinsic
//! (`"xyz"`: rotate about the fixed x, then the fixed y, then the fixed z, so
//! `q = q_z(γ) q_y(β) q_x(α)`), upper case intrinsic (`"XYZ"`: about x, then the moved y,
//! then the moved z, `q = q_X(α) q_Y(β) q_Z(γ)`). Intrinsic `"ABC"` equals extrinsic `"cba"`
//! with the angles reversed.
//!
//! Quaternion → angles follows the direct method of Bernardes & Viollet (2022, "Quaternion
//! to Euler angles conversion: a direct, general and computationally efficient method",
//! PLoS ONE 17(11)): for a proper extrinsic sequence `(i, j, i)` with `k` the remaining axis
//! and `ε = ±1` the sign of the permutation `(i, j, k)`,
//! ```text
//! w = cos(β/2) cos((α+γ)/2)      q_i = cos(β/2) sin((α+γ)/2)
//! q_j = sin(β/2) cos((γ−α)/2)    ε q_k = sin(β/2) sin((γ−α)/2)
//! ```
//! so `β = 2 atan2(hypot(q_j, q_k), hypot(w, q_i))` and the half-sum and half-difference of
//! `α, γ` are two `atan2`s. A Tait–Bryan sequence `(i, j, k)` is the proper `(i, j, i)` after a
//! quarter turn about `j`. No `asin`, no matrix, and no threshold: every angle comes from an
//! `atan2` of exact-to-rounding arguments, so the round trip keeps full accuracy arbitrarily
//! close to gimbal lock.
//!
//! **Gimbal lock** (middle angle `0` or `π` for proper sequences, `±π/2` for Tait–Bryan) is
//! declared only where it is exact: where the two arguments of one `atan2` are both zero.
//! There only the sum (or difference) of the outer angles is defined; quatkit then sets the
//! **third angle to 0** and puts the whole rotation about the locked axis in the first,
//! and reports the lock ([`Euler::gimbal_lock`]).

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use core::fmt;
use core::ops::{Add, Mul, Neg, Sub};
use core::str::FromStr;

/// A parsed rotation sequence of 1 to 3 axes, intrinsic or extrinsic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EulerSequence {
    axes: [u8; 3],
    len: u8,
    intrinsic: bool,
}

impl EulerSequence {
    /// Parses `"xyz"`, `"ZYX"`, `"zxz"`, … — 1 to 3 axes of `x, y, z`, all lower case
    /// (extrinsic) or all upper case (intrinsic), no axis repeated back to back.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming what is wrong with the string.
    ///
    /// ```
    /// use quatkit::convert::euler::EulerSequence;
    /// assert!(EulerSequence::parse("ZYX").unwrap().is_intrinsic());
    /// assert!(EulerSequence::parse("xxy").is_err());
    /// assert!(EulerSequence::parse("xYz").is_err());
    /// ```
    pub fn parse(seq: &str) -> Result<Self, Error> {
        let bad = |message: String| Error::InvalidArgument { what: "Euler sequence", message };
        let chars: Vec<char> = seq.chars().collect();
        if chars.is_empty() || chars.len() > 3 {
            return Err(bad(format!("{seq:?} must have 1 to 3 axes, e.g. \"xyz\" or \"ZYX\"")));
        }
        let intrinsic = chars[0].is_ascii_uppercase();
        let mut axes = [0u8; 3];
        for (n, c) in chars.iter().enumerate() {
            axes[n] = match c.to_ascii_lowercase() {
                'x' => 0,
                'y' => 1,
                'z' => 2,
                _ => return Err(bad(format!("{seq:?}: {c:?} is not an axis (use x, y, z)"))),
            };
            if c.is_ascii_uppercase() != intrinsic {
                return Err(bad(format!(
                    "{seq:?} mixes cases: use all lower case (extrinsic) or all upper case (intrinsic)"
                )));
            }
            if n > 0 && axes[n] == axes[n - 1] {
                return Err(bad(format!("{seq:?} repeats an axis back to back")));
            }
        }
        Ok(EulerSequence { axes, len: chars.len() as u8, intrinsic })
    }

    /// `true` for an upper-case (intrinsic, body-axes) sequence.
    pub fn is_intrinsic(&self) -> bool {
        self.intrinsic
    }

    /// The number of axes, 1 to 3.
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// Always `false`: a sequence has at least one axis.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The axes as indices `0 = x, 1 = y, 2 = z`, in the order written.
    pub fn axes(&self) -> &[u8] {
        &self.axes[..self.len()]
    }
}

impl FromStr for EulerSequence {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        EulerSequence::parse(s)
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for &a in self.axes() {
            let c = [b'x', b'y', b'z'][a as usize] as char;
            write!(f, "{}", if self.intrinsic { c.to_ascii_uppercase() } else { c })?;
        }
        Ok(())
    }
}

/// Euler angles of a rotation, as returned by [`Rotation::to_euler`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Euler<T> {
    /// The three angles in the order of the sequence, radians: the outer two in `(−π, π]`,
    /// the middle one in `[0, π]` (proper) or `[−π/2, π/2]` (Tait–Bryan).
    pub angles: [T; 3],
    /// `true` at an exact gimbal lock, where the third angle was set to 0 by convention.
    pub gimbal_lock: bool,
}

/// The quaternion `[c, s e_axis]` of a rotation about coordinate axis `axis` whose half-angle
/// has cosine `c` and sine `s`. Generic over the number type (`X` = `T`, or SIMD lanes of
/// `T`), so that the scalar method and the lane kernel ([`crate::simd::euler`]) are one
/// formula.
///
/// One arm per axis, not `q[axis + 1] = s`: a store at a run-time index followed by the
/// whole quaternion's load stalls store forwarding (~15 cycles per element, perf).
#[inline(always)]
pub(crate) fn axis_quaternion<X: Copy>(axis: u8, c: X, s: X, zero: X) -> [X; 4] {
    match axis {
        0 => [c, s, zero, zero],
        1 => [c, zero, s, zero],
        _ => [c, zero, zero, s],
    }
}

/// `q (c + s e_k)` (`on_right`) or `(c + s e_k) q`: the Hamilton product with the rotation
/// about coordinate axis `k` whose half-angle has cosine `c` and sine `s`. With `q = [w, v]`
/// and `(i, j, k)` cyclic, `v × e_k = v_j e_i − v_i e_j` (and `e_k × v` its negative), so
/// `q (c + s e_k) = [c w − s v_k, c v + s w e_k + s v × e_k]`: 8 multiplications instead of
/// the 16 of a full product, whose other terms are exact zeros. Generic as
/// [`axis_quaternion`].
///
/// One arm per axis (the sequence is the same for a whole batch, so the branch is predicted):
/// components picked at run-time indices went through the stack and stalled store
/// forwarding (perf: half of a batch's time outside `sincos`).
#[inline(always)]
pub(crate) fn times_axis<X>(q: [X; 4], k: u8, c: X, s: X, on_right: bool) -> [X; 4]
where
    X: Copy + Add<Output = X> + Sub<Output = X> + Mul<Output = X> + Neg<Output = X>,
{
    // the coefficient of v × e_k (on the right) or of e_k × v = −v × e_k (on the left)
    let t = if on_right { s } else { -s };
    let [w, x, y, z] = q;
    match k {
        0 => [c * w - s * x, c * x + s * w, c * y + t * z, c * z - t * y],
        1 => [c * w - s * y, c * x - t * z, c * y + s * w, c * z + t * x],
        _ => [c * w - s * z, c * x + t * y, c * y - t * x, c * z + s * w],
    }
}

/// A 3-axis sequence as the direct method solves it: the extrinsic sequence `(i, j, k)`
/// (intrinsic `"ABC"` is extrinsic `"cba"`), `k` the remaining axis for a proper sequence,
/// and the sign `ε` of the permutation `(i, j, k)`. The same for a whole batch.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SolvedAxes {
    /// The first, middle and last axis (components `i + 1`, … of `[w, x, y, z]`).
    pub i: usize,
    pub j: usize,
    pub k: usize,
    /// `(i, j, i)` rather than `(i, j, k)`.
    pub proper: bool,
    /// `ε = ±1`.
    pub eps: f64,
    /// The angles come back reversed (intrinsic input).
    pub intrinsic: bool,
}

impl SolvedAxes {
    /// The axes of a 3-axis `seq`.
    #[inline(always)]
    pub(crate) fn of(seq: EulerSequence) -> SolvedAxes {
        debug_assert_eq!(seq.len(), 3);
        let [mut i, j, mut k] = seq.axes.map(usize::from);
        if seq.intrinsic {
            core::mem::swap(&mut i, &mut k);
        }
        let proper = i == k;
        if proper {
            k = 3 - i - j;
        }
        let eps = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
        SolvedAxes { i, j, k, proper, eps, intrinsic: seq.intrinsic }
    }

    /// The four arguments `(a, b, c, d)` of the direct method's `atan2`s for the quaternion
    /// `q = [w, x, y, z]`: `β = 2 atan2(hypot(c, d), hypot(a, b))`, half-sum `atan2(b, a)`,
    /// half-difference `atan2(d, c)`. For a proper sequence `(w, q_i, q_j, ε q_k)`; for a
    /// Tait–Bryan one the same after the quarter turn about `j`,
    /// `(w − q_j, q_i + ε q_k, w + q_j, ε q_k − q_i)`. Generic as [`axis_quaternion`] (the scalar
    /// method and the lane kernel), with `eps` the lanes' or the scalar `ε`.
    #[inline(always)]
    pub(crate) fn direct_arguments<X>(&self, q: [X; 4], eps: X) -> [X; 4]
    where
        X: Copy + Add<Output = X> + Sub<Output = X> + Mul<Output = X>,
    {
        let (w, qi, qj, qk) = (q[0], q[self.i + 1], q[self.j + 1], q[self.k + 1]);
        if self.proper {
            [w, qi, qj, eps * qk]
        } else {
            [w - qj, qi + eps * qk, w + qj, eps * qk - qi]
        }
    }
}

/// The low part of `π/2` in `T`: `(β − π/2_T) − lo` subtracts π/2 with no rounding of it
/// landing in `β`.
#[inline(always)]
pub(crate) fn half_pi_lo<T: Real>() -> T {
    T::lit(6.123233995736766e-17 - (T::FRAC_PI_2().as_f64() - core::f64::consts::FRAC_PI_2))
}

/// `2π` in `T` as `hi + lo`, for [`wrap`].
#[inline(always)]
pub(crate) fn tau_parts<T: Real>() -> (T, T) {
    let hi = T::lit(core::f64::consts::TAU);
    (hi, T::lit(core::f64::consts::TAU - hi.as_f64() + 2.4492935982947064e-16))
}

/// `x` wrapped into `(−π, π]`, for `x ∈ (−3π, 3π]`, subtracting 2π in two parts so that no
/// rounding of 2π is added.
#[inline]
fn wrap<T: Real>(x: T) -> T {
    let (tau_hi, tau_lo) = tau_parts::<T>();
    if x > T::PI() {
        (x - tau_hi) - tau_lo
    } else if x <= -T::PI() {
        (x + tau_hi) + tau_lo
    } else {
        x
    }
}

impl<T: Real> Rotation<T> {
    /// The rotation of Euler angles `angles` (radians) about the axes of `seq`, 1 to 3 of them
    /// (see the [module docs](self) for the meaning of intrinsic and extrinsic); unit to
    /// 2 ulp (the product of the axis rotations is renormalised).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a bad sequence or a number of angles that does not match
    /// it; [`Error::NonFinite`] for NaN/∞ angles.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_euler("ZYX", &[0.3f64, -0.2, 1.1]).unwrap();
    /// let back = r.to_euler("ZYX").unwrap();
    /// assert!((back.angles[0] - 0.3).abs() < 1e-15 && (back.angles[2] - 1.1).abs() < 1e-15);
    /// let same = Rotation::from_euler("xyz", &[1.1, -0.2, 0.3]).unwrap();
    /// assert!(r.angle_to(same) < 1e-15);
    /// ```
    pub fn from_euler(seq: &str, angles: &[T]) -> Result<Self, Error> {
        Self::from_euler_seq(EulerSequence::parse(seq)?, angles)
    }

    /// [`from_euler`](Self::from_euler) with a parsed sequence.
    ///
    /// # Errors
    /// As [`from_euler`](Self::from_euler).
    pub fn from_euler_seq(seq: EulerSequence, angles: &[T]) -> Result<Self, Error> {
        if angles.len() != seq.len() {
            return Err(Error::InvalidArgument {
                what: "from_euler",
                message: format!("sequence {seq} takes {} angles, got {}", seq.len(), angles.len()),
            });
        }
        check_finite("from_euler", angles)?;
        Ok(Rotation::from_checked_euler(seq, angles))
    }

    /// [`from_euler_seq`](Self::from_euler_seq) for angles already checked: `seq.len()` of
    /// them, all finite (the batch form checks a whole batch once, and then needs no `Result`
    /// per element).
    #[inline(always)]
    pub(crate) fn from_checked_euler(seq: EulerSequence, angles: &[T]) -> Self {
        let Some((&first, rest)) = seq.axes().split_first() else {
            return Rotation::identity();
        };
        let (s, c) = (angles[0] * T::lit(0.5)).sin_cos();
        let mut q = axis_quaternion(first, c, s, T::zero());
        for (&axis, &a) in rest.iter().zip(&angles[1..]) {
            let (s, c) = (a * T::lit(0.5)).sin_cos();
            // intrinsic: each new rotation about a moved axis multiplies on the right
            q = times_axis(q, axis, c, s, seq.intrinsic);
        }
        Rotation::from_product(Quaternion::from_array(q))
    }

    /// The Euler angles of the rotation for a 3-axis sequence, by the direct method of
    /// Bernardes & Viollet (2022); at an exact gimbal lock the third angle is 0 and
    /// [`Euler::gimbal_lock`] is set.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a bad sequence or one without 3 axes.
    pub fn to_euler(self, seq: &str) -> Result<Euler<T>, Error> {
        self.to_euler_seq(EulerSequence::parse(seq)?)
    }

    /// [`to_euler`](Self::to_euler) with a parsed sequence.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if `seq` does not have 3 axes.
    pub fn to_euler_seq(self, seq: EulerSequence) -> Result<Euler<T>, Error> {
        if seq.len() != 3 {
            return Err(Error::InvalidArgument {
                what: "to_euler",
                message: format!("sequence {seq} must have 3 axes to be solved for"),
            });
        }
        Ok(self.to_checked_euler(seq))
    }

    /// [`to_euler_seq`](Self::to_euler_seq) for a sequence already known to have 3 axes (the
    /// batch form checks it once). Always inlined: called out of line, the quaternion went
    /// to it through the stack in 8-byte stores reloaded 16 bytes wide, and the store-forwarding
    /// stall was a third of the batch's time outside `atan2`/`hypot` (perf).
    #[inline(always)]
    pub(crate) fn to_checked_euler(self, seq: EulerSequence) -> Euler<T> {
        let axes = SolvedAxes::of(seq);
        let (proper, eps) = (axes.proper, T::lit(axes.eps));
        let [a, b, c, d] = axes.direct_arguments(self.quaternion().to_array(), eps);
        let (ab, cd) = (a.hypot(b), c.hypot(d));
        let mut beta = T::lit(2.0) * cd.atan2(ab);
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(c);
        let lock = ab == T::zero() || cd == T::zero();
        // (first, third) of the extrinsic sequence
        let (mut first, mut third) = if !lock {
            (half_sum - half_diff, half_sum + half_diff)
        } else {
            // Only first + third (β = 0) or third − first (β = π) is defined: the sequence's
            // *written* third angle is set to 0. For intrinsic input that is `first` here.
            let defined = if cd == T::zero() { T::lit(2.0) * half_sum } else { T::lit(2.0) * half_diff };
            let sum_defined = cd == T::zero();
            match (seq.intrinsic, sum_defined) {
                (false, true) => (defined, T::zero()),
                (false, false) => (-defined, T::zero()),
                (true, _) => (T::zero(), defined),
            }
        };
        if !proper {
            // π/2 subtracted in two parts, so its rounding (6e-17) does not land in β
            beta = (beta - T::FRAC_PI_2()) - half_pi_lo::<T>();
            third = third * eps;
        }
        first = wrap(first);
        third = wrap(third);
        let angles = if seq.intrinsic { [third, beta, first] } else { [first, beta, third] };
        Euler { angles, gimbal_lock: lock }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEQS: [&str; 12] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

    fn all_sequences() -> Vec<String> {
        SEQS.iter().flat_map(|s| [s.to_string(), s.to_uppercase()]).collect()
    }

    #[test]
    fn angles_come_back() {
        for seq in all_sequences() {
            let proper = seq.as_bytes()[0] == seq.as_bytes()[2];
            let mid = if proper { 1.2 } else { -0.4 };
            let angles = [0.7, mid, -2.1];
            let r = Rotation::<f64>::from_euler(&seq, &angles).unwrap();
            let e = r.to_euler(&seq).unwrap();
            assert!(!e.gimbal_lock);
            for n in 0..3 {
                assert!((e.angles[n] - angles[n]).abs() < 2e-15, "{seq}: {:?} vs {angles:?}", e.angles);
            }
        }
    }

    #[test]
    fn exact_lock_sets_the_third_angle_to_zero() {
        for seq in all_sequences() {
            let proper = seq.as_bytes()[0] == seq.as_bytes()[2];
            // exactly representable locks: β = 0 (proper) — and for Tait–Bryan a quaternion built exactly
            let r = if proper {
                Rotation::<f64>::from_euler(&seq, &[0.5, 0.0, 0.25]).unwrap()
            } else {
                let axes = EulerSequence::parse(&seq).unwrap();
                let j = axes.axes()[1] as usize;
                // a quarter turn about the middle axis, exactly: [1, e_j]/√2 has w = q_j
                let mut q = [0.5f64.sqrt(), 0.0, 0.0, 0.0];
                q[j + 1] = 0.5f64.sqrt();
                Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
            };
            let e = r.to_euler(&seq).unwrap();
            assert!(e.gimbal_lock, "{seq}");
            assert_eq!(e.angles[2], 0.0, "{seq}: {:?}", e.angles);
            let back = Rotation::from_euler(&seq, &e.angles).unwrap();
            assert!(back.angle_to(r) < 1e-15, "{seq}: {:?}", e.angles);
        }
    }

    #[test]
    fn bad_sequences() {
        for bad in ["", "xyzx", "xxz", "xYz", "abc", "x y"] {
            assert!(EulerSequence::parse(bad).is_err(), "{bad}");
        }
        assert!(Rotation::<f64>::from_euler("xy", &[1.0]).is_err());
        assert!(Rotation::<f64>::from_euler("xy", &[1.0, f64::NAN]).is_err());
        assert!(Rotation::<f64>::identity().to_euler("xy").is_err());
        assert_eq!(EulerSequence::parse("ZXZ").unwrap().to_string(), "ZXZ");
    }
}
