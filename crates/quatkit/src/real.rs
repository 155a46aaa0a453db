//! The scalar types quatkit computes in: `f32` and `f64`.
//!
//! [`Real`] is a sealed trait over [`num_traits::Float`] that adds the few
//! numerical helpers the rest of the crate needs and that `Float` lacks: an
//! overflow- and underflow-safe Euclidean norm, a small-argument-safe `sinc`,
//! standard-normal and uniform sampling, and per-type tolerances.

use core::fmt::{Debug, Display, LowerExp};
use num_traits::{Float, FloatConst};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

mod private {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar quatkit works in (implemented for `f32` and `f64` only).
pub trait Real:
    Float + FloatConst + Debug + Display + LowerExp + Default + Send + Sync + 'static + private::Sealed + crate::simd::Lanes
{
    /// Default tolerance on `‖RᵀR − I‖_F` when a matrix is checked for being a rotation
    /// (`1e-6` for `f64`, `1e-4` for `f32`).
    const ORTHOGONALITY_TOLERANCE: Self;

    /// Converts an `f64` literal to `Self` (rounding to nearest for `f32`).
    fn lit(x: f64) -> Self;

    /// Converts `self` to `f64` (exact).
    fn as_f64(self) -> f64;

    /// Euclidean norm `sqrt(Σ xᵢ²)` that neither overflows nor underflows when the
    /// result is representable: `|(1e200, 1e200)| = 1.414…e200`, `|(1e-200)| = 1e-200`.
    ///
    /// `f64` sums squares directly when that is safe and otherwise rescales by an exact
    /// power of two; `f32` sums in `f64`, where no `f32` input can overflow or underflow.
    /// Error: at most about one ulp.
    fn norm_of(xs: &[Self]) -> Self;

    /// Draws one sample of the standard normal distribution N(0, 1).
    fn sample_standard_normal<R: Rng + ?Sized>(rng: &mut R) -> Self;

    /// Three independent uniform variates on `[0, 1)`, multiples of the type's `ε/2`
    /// (2⁻⁵³ for `f64`, 2⁻²⁴ for `f32`), for [`batch::random`](crate::batch::random):
    /// `f64` takes the top 53 bits of each of three 64-bit draws, `f32` the top 24 bits of
    /// three of the four 32-bit halves of two draws.
    fn uniforms3<R: Rng + ?Sized>(rng: &mut R) -> [Self; 3];

    /// `xs` as `f64` records when `Self` is `f64` (the same slice), `None` for `f32`: for
    /// kernels that work in `f64` whatever the input precision and have an `f64`-only fast
    /// path (the mean's sums).
    fn as_f64_records<const N: usize>(xs: &[[Self; N]]) -> Option<&[[f64; N]]>;

    /// `xs` as `f64` values when `Self` is `f64`, `None` for `f32` (see
    /// [`as_f64_records`](Self::as_f64_records)).
    fn as_f64_values(xs: &[Self]) -> Option<&[f64]>;

    /// `sin(x)/x`, with `sinc(0) = 1`, accurate to a few ulp for every `x`: below
    /// `(5040 ε)^(1/6)` it uses the Taylor polynomial `1 − x²/6 + x⁴/120` (the next
    /// term is below ε there), elsewhere the direct quotient.
    fn sinc(self) -> Self {
        let x2 = self * self;
        if x2 * x2 * x2 < Self::lit(5040.0) * Self::epsilon() {
            Self::one() - x2 / Self::lit(6.0) + x2 * x2 / Self::lit(120.0)
        } else {
            self.sin() / self
        }
    }
}

impl Real for f64 {
    const ORTHOGONALITY_TOLERANCE: f64 = 1e-6;

    #[inline]
    fn lit(x: f64) -> f64 {
        x
    }

    #[inline]
    fn as_f64(self) -> f64 {
        self
    }

    #[inline]
    fn norm_of(xs: &[f64]) -> f64 {
        // 2^-900 < s < 2^900: every term that matters is a normal number and no
        // square overflows, so the direct sum is accurate.
        const LOW: f64 = f64::from_bits((1023 - 900) << 52); // 2^-900
        const HIGH: f64 = f64::from_bits((1023 + 900) << 52); // 2^900
        let s: f64 = xs.iter().map(|x| x * x).sum();
        if s > LOW && s < HIGH {
            return s.sqrt();
        }
        let m = xs.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if xs.iter().any(|x| x.is_nan()) {
            return f64::NAN;
        }
        if m == 0.0 || m.is_infinite() {
            return m;
        }
        // Rescale by an exact power of two so the largest entry lands near 1.
        const TWO_POW_600: f64 = f64::from_bits((1023 + 600) << 52);
        const TWO_POW_M600: f64 = f64::from_bits((1023 - 600) << 52);
        let (up, down) = if m > 1.0 { (TWO_POW_M600, TWO_POW_600) } else { (TWO_POW_600, TWO_POW_M600) };
        let s: f64 = xs.iter().map(|x| (x * up) * (x * up)).sum();
        s.sqrt() * down
    }

    #[inline]
    fn sample_standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
        StandardNormal.sample(rng)
    }

    #[inline(always)]
    fn uniforms3<R: Rng + ?Sized>(rng: &mut R) -> [f64; 3] {
        const SCALE: f64 = 1.0 / (1u64 << 53) as f64;
        core::array::from_fn(|_| (rng.next_u64() >> 11) as f64 * SCALE)
    }

    #[inline]
    fn as_f64_records<const N: usize>(xs: &[[f64; N]]) -> Option<&[[f64; N]]> {
        Some(xs)
    }

    #[inline]
    fn as_f64_values(xs: &[f64]) -> Option<&[f64]> {
        Some(xs)
    }
}

impl Real for f32 {
    const ORTHOGONALITY_TOLERANCE: f32 = 1e-4;

    #[inline]
    fn lit(x: f64) -> f32 {
        x as f32
    }

    #[inline]
    fn as_f64(self) -> f64 {
        self as f64
    }

    #[inline]
    fn norm_of(xs: &[f32]) -> f32 {
        let s: f64 = xs.iter().map(|&x| (x as f64) * (x as f64)).sum();
        s.sqrt() as f32
    }

    #[inline]
    fn sample_standard_normal<R: Rng + ?Sized>(rng: &mut R) -> f32 {
        StandardNormal.sample(rng)
    }

    #[inline(always)]
    fn uniforms3<R: Rng + ?Sized>(rng: &mut R) -> [f32; 3] {
        const SCALE: f32 = 1.0 / (1u32 << 24) as f32;
        let (a, b) = (rng.next_u64(), rng.next_u64());
        [(a >> 40) as f32 * SCALE, ((a >> 8) & 0xFF_FFFF) as f32 * SCALE, (b >> 40) as f32 * SCALE]
    }

    #[inline]
    fn as_f64_records<const N: usize>(_: &[[f32; N]]) -> Option<&[[f64; N]]> {
        None
    }

    #[inline]
    fn as_f64_values(_: &[f32]) -> Option<&[f64]> {
        None
    }
}

/// `⌊log₂ |x|⌋` for a finite, non-zero `x` (subnormals included), from its bits.
#[inline]
pub(crate) fn exponent<T: Real>(x: T) -> i32 {
    let (mantissa, e, _) = x.integer_decode();
    i32::from(e) + (63 - mantissa.leading_zeros() as i32)
}

/// The exponent ([`exponent`]) of the largest `|x|` of `xs`: `None` when they are all zero or
/// one is not finite.
pub(crate) fn max_exponent<T: Real>(xs: &[T]) -> Option<i32> {
    let mut m = T::zero();
    for &x in xs {
        if !x.is_finite() {
            return None;
        }
        m = m.max(x.abs());
    }
    (m > T::zero()).then(|| exponent(m))
}

/// `x · 2^e`, exact unless the result overflows or is subnormal, for any `e` (the power of two
/// is applied in steps that are each representable, so `e = ±2100` works).
pub(crate) fn ldexp<T: Real>(mut x: T, mut e: i32) -> T {
    // half the largest exponent: 2^step and 2^-step are normal numbers
    let step = exponent(T::max_value()) / 2;
    let two = T::lit(2.0);
    while e > step {
        x = x * two.powi(step);
        e -= step;
    }
    while e < -step {
        x = x * two.powi(-step);
        e += step;
    }
    x * two.powi(e)
}

/// `xs` times the exact power of two that brings the largest `|x|` into `[1, 2)`, and the
/// exponent `e` taken out (`xs = result · 2^e`); `None` when all are zero or one is not finite.
pub(crate) fn scaled_to_unit_exponent<T: Real, const N: usize>(xs: [T; N]) -> Option<([T; N], i32)> {
    let e = max_exponent(&xs)?;
    Some((xs.map(|x| ldexp(x, -e)), e))
}

/// 3-vector helpers used throughout (plain arrays, as the public API uses `[T; 3]`).
pub(crate) mod vec3 {
    use super::Real;

    #[inline]
    pub fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> T {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    #[inline]
    pub fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    }

    #[inline]
    pub fn scale<T: Real>(a: [T; 3], s: T) -> [T; 3] {
        [a[0] * s, a[1] * s, a[2] * s]
    }

    #[inline]
    pub fn add<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
    }

    #[inline]
    pub fn norm<T: Real>(a: [T; 3]) -> T {
        T::norm_of(&a)
    }

    /// `a/‖a‖` for any finite, non-zero `a`, however large or small (the norm may overflow
    /// or its quotient lose digits: then `a` is first scaled by an exact power of two);
    /// `None` for a zero or non-finite `a`.
    #[inline]
    pub fn unit<T: Real>(a: [T; 3]) -> Option<[T; 3]> {
        let n = norm(a);
        if n.is_finite() && n >= T::min_positive_value() / T::epsilon() {
            return Some(scale_div(a, n));
        }
        let (a, _) = super::scaled_to_unit_exponent(a)?;
        Some(scale_div(a, norm(a)))
    }

    #[inline]
    fn scale_div<T: Real>(a: [T; 3], n: T) -> [T; 3] {
        [a[0] / n, a[1] / n, a[2] / n]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_survives_extreme_magnitudes() {
        assert_eq!(f64::norm_of(&[1e-200, 0.0, 0.0, 0.0]), 1e-200);
        let big = f64::norm_of(&[1e200, 1e200, 0.0, 0.0]);
        assert!((big / 1e200 - 2f64.sqrt()).abs() < 4e-16, "{big}");
        assert_eq!(f64::norm_of(&[3.0, 4.0]), 5.0);
        assert_eq!(f64::norm_of(&[5e-324, 0.0]), 5e-324);
        assert_eq!(f64::norm_of(&[f64::INFINITY, 1.0]), f64::INFINITY);
        assert!(f64::norm_of(&[f64::NAN, 1.0]).is_nan());
        assert_eq!(f64::norm_of(&[0.0, -0.0]), 0.0);
        assert_eq!(f32::norm_of(&[3e30, 4e30]), 5e30);
        assert_eq!(f32::norm_of(&[3e-30, 4e-30]), 5e-30);
    }

    #[test]
    fn exponents_and_exact_scaling() {
        assert_eq!(exponent(1.0f64), 0);
        assert_eq!(exponent(1.5f64), 0);
        assert_eq!(exponent(0.75f64), -1);
        assert_eq!(exponent(f64::MAX), 1023);
        assert_eq!(exponent(5e-324f64), -1074);
        assert_eq!(exponent(1e-323f64), -1073);
        assert_eq!(exponent(f32::MAX), 127);
        assert_eq!(exponent(f32::from_bits(1)), -149);
        assert_eq!(exponent(-3.0f32), 1);
        assert_eq!(ldexp(1.0f64, -1074), 5e-324);
        assert_eq!(ldexp(5e-324f64, 2097), 2f64.powi(1023));
        assert_eq!(ldexp(2f64.powi(1023), -2097), 5e-324);
        assert_eq!(ldexp(f32::from_bits(1), 149), 1.0);
        assert_eq!(max_exponent(&[0.0f64, -3.0, 1.0]), Some(1));
        assert_eq!(max_exponent(&[0.0f64; 3]), None);
        assert_eq!(max_exponent(&[1.0, f64::NAN]), None);
        let (s, e) = scaled_to_unit_exponent([1e308f64; 4]).unwrap();
        assert_eq!(e, 1023);
        assert!(s.iter().all(|&x| (1.0..2.0).contains(&x)));
        for (v, want) in [([1.7e308f64; 3], [1.0 / 3f64.sqrt(); 3]), ([5e-324, 5e-324, 0.0], [0.5f64.sqrt(), 0.5f64.sqrt(), 0.0])] {
            let u = vec3::unit(v).unwrap();
            assert!((0..3).all(|i| (u[i] - want[i]).abs() <= f64::EPSILON), "{v:?}: {u:?}");
        }
        assert_eq!(vec3::unit([0.0f64; 3]), None);
    }

    #[test]
    fn sinc_is_continuous_across_the_switch() {
        let t = (5040.0 * f64::EPSILON).powf(1.0 / 6.0);
        for x in [t * (1.0 - 1e-12), t, t * (1.0 + 1e-12)] {
            let direct = x.sin() / x;
            assert!((x.sinc() - direct).abs() < 2e-16, "{x}");
        }
        assert_eq!(0.0f64.sinc(), 1.0);
        assert_eq!(1e-300f64.sinc(), 1.0);
    }
}
