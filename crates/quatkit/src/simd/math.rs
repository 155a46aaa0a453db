//! Vectorised elementary functions for the lane kernels: `sin`/`cos` together, `atan2`,
//! `sinc`. Branch-free (masks and selects), for `f64` and `f32` lanes.
//!
//! Error bounds (measured by this module's tests against `std`'s scalar functions on
//! 2·10⁵ arguments per range and type, `f32` lanes against the `f64` functions, so these are
//! the true errors to within std's own ≤ 1 ulp):
//!
//! | function | domain | bound |
//! |---|---|---|
//! | [`sin_cos`] | `|x| < 2²⁰` (`f64`), `|x| < 2¹²` (`f32`); other lanes are flagged invalid | 1.5 ulp |
//! | [`atan2`] | all finite `(y, x)`; `atan2(0, 0) = 0` | 2 ulp (`f64`), 2.5 ulp (`f32`) |
//!
//! `sin_cos` reduces `x = kπ/2 + r`, `|r| ≤ π/4`, with a three-part π/2 (Cody and Waite,
//! *Software Manual for the Elementary Functions*, Prentice-Hall, 1980, ch. 8) in fused
//! multiply-adds: the first product is exact and the reduction loses at most half an ulp of
//! `r`; then Taylor polynomials of `sin` and `cos` on `|r| ≤ π/4` (degree 17 and 18 for
//! `f64`, 11 and 10 for `f32`: truncation below 10⁻¹⁸ relative), `cos` as
//! `(1 − r²/2) + (err + r⁴Q)` with the rounding `err` of `1 − r²/2` carried.
//!
//! `atan2` takes `t = min(|y|,|x|)/max(|y|,|x|) ∈ [0, 1]`, reduces it about the nearest of
//! `0`, `tan(π/8)`, `1` by `atan t = atan c + atan((t − c)/(1 + tc))` to `|u| ≤ tan(π/16)`,
//! where `atan u = u + u³R(u²)` with `R` the degree-7 Chebyshev interpolant of
//! `(atan √z − √z)/z^{3/2}` (degree 3 for `f32`; coefficients and the two-part constants
//! from `tools/simd_polynomials.py`, mpmath at 60 digits), then maps back to the octant and
//! the quadrant of `(x, y)` with one rounding: the two constants' high parts are added
//! exactly (TwoSum), everything small to the error term.

use super::{M, V};
use crate::real::Real;
use pulp::Simd;

/// `true` for `f64` lanes (the constants and degrees differ by type).
#[inline(always)]
fn is_f64<T: Real>() -> bool {
    T::epsilon() < T::lit(1e-10)
}

/// `a + b` and its rounding error (Knuth's TwoSum, lane by lane; as the scalar `two_sum`).
#[inline(always)]
pub(crate) fn two_sum<S: Simd, T: Real>(a: V<S, T>, b: V<S, T>) -> (V<S, T>, V<S, T>) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Horner's scheme `c[0] + z (c[1] + z (…))`, fused.
#[inline(always)]
pub(crate) fn horner<S: Simd, T: Real>(z: V<S, T>, c: &[f64]) -> V<S, T> {
    let mut r = z.lit(c[c.len() - 1]);
    for &k in c[..c.len() - 1].iter().rev() {
        r = r.mul_add(z, z.lit(k));
    }
    r
}

/// `1/n!`-based Taylor coefficients of `(sin r − r)/r³` in `z = r²`, f64 (z⁰ … z⁷).
const SIN_F64: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];
/// `(cos r − 1 + r²/2)/r⁴` in `z = r²`, f64 (z⁰ … z⁷).
const COS_F64: [f64; 8] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
    -1.0 / 6_402_373_705_728_000.0,
];

/// `π/2` in three parts for each type (`tools/simd_polynomials.py`).
const PIO2_F64: [f64; 3] = [core::f64::consts::FRAC_PI_2, 6.123233995736766e-17, -1.4973849048591698e-33];
const PIO2_F32: [f64; 3] = [1.5707963705062866, -4.371138828673793e-08, -1.7151245100058819e-15];

/// `(sin x, cos x, valid)`: `valid` is false for lanes beyond the reduction's range (and
/// for non-finite `x`); their values are not to be used.
#[inline(always)]
pub fn sin_cos<S: Simd, T: Real>(x: V<S, T>) -> (V<S, T>, V<S, T>, M<S, T>) {
    let f64_lanes = is_f64::<T>();
    let (pio2, limit, magic) = if f64_lanes { (PIO2_F64, 1048576.0, 6755399441055744.0) } else { (PIO2_F32, 4096.0, 12582912.0) };
    let valid = x.abs().lt(x.lit(limit));
    // k = round(x 2/π) by the 1.5·2^p trick (round to nearest), exact as a float
    let m = x.lit(magic);
    let k = x.mul_add(x.lit(core::f64::consts::FRAC_2_PI), m) - m;
    let nk = -k;
    let r = nk.mul_add(x.lit(pio2[0]), x);
    let r = nk.mul_add(x.lit(pio2[1]), r);
    let r = nk.mul_add(x.lit(pio2[2]), r);
    let z = r * r;
    let (sp, cp) = if f64_lanes { (horner(z, &SIN_F64), horner(z, &COS_F64)) } else { (horner(z, &SIN_F64[..5]), horner(z, &COS_F64[..4])) };
    let s = (r * z).mul_add(sp, r);
    let hz = z * z.lit(0.5);
    let w = z.lit(1.0) - hz;
    let err = (z.lit(1.0) - w) - hz;
    let c = w + (z * z).mul_add(cp, err);
    // quadrant j = k − 4 round(k/4) ∈ {−2, −1, 0, 1, 2}
    let q = k * k.lit(0.25);
    let j = k - k.lit(4.0) * ((q + m) - m);
    let aj = j.abs();
    let odd = aj.eq(aj.lit(1.0));
    let two = aj.eq(aj.lit(2.0));
    let (sin, cos) = (odd.select(c, s), odd.select(s, c));
    let minus = x.lit(-0.0);
    let zero = x.lit(0.0);
    let flip_sin = j.eq(j.lit(-1.0)) | two;
    let flip_cos = j.eq(j.lit(1.0)) | two;
    (sin.xor_sign(flip_sin.select(minus, zero)), cos.xor_sign(flip_cos.select(minus, zero)), valid)
}

/// `R(z)`, f64 degree 7 and f32 degree 3 (`tools/simd_polynomials.py`).
const ATAN_F64: [f64; 8] = [
    -0.3333333333333333,
    0.1999999999999729,
    -0.1428571428427355,
    0.11111110818998077,
    -0.0909087995193466,
    0.07690724472468718,
    -0.06618732486766733,
    0.05115745967981171,
];
const ATAN_F32: [f64; 4] = [-0.3333333317040312, 0.19999868088871048, -0.14268950534920055, 0.10423550206875012];
/// `tan(π/8)` rounded, and `atan` of that rounded value in two parts (its high part is the
/// `f64` nearest π/8).
const TAN_PI_8: f64 = 0.41421356237309503;
const ATAN_C1: [f64; 2] = [core::f64::consts::FRAC_PI_8, 3.060132146563891e-18];
/// `atan` of `tan(π/8)` rounded to `f32` (the centre the `f32` lanes reduce about), two parts.
const ATAN_C1_F32: [f64; 2] = [0.39269908647784485, -5.245958798110844e-18];
const PI_4: [f64; 2] = [core::f64::consts::FRAC_PI_4, 3.061616997868383e-17];
const PI_2: [f64; 2] = [core::f64::consts::FRAC_PI_2, 6.123233995736766e-17];
const PI: [f64; 2] = [core::f64::consts::PI, 1.2246467991473532e-16];
/// The boundaries between the reduction centres: `tan(π/16)`, `tan(3π/16)`.
const TAN_PI_16: f64 = 0.198912367379658;
const TAN_3PI_16: f64 = 0.6681786379192989;

/// A two-part constant `hi + lo` (given in `f64`) as two splats of `T`: `hi` rounded to `T`
/// and the rest, so that `hi + lo` is the constant to about `T`'s precision squared.
#[inline(always)]
fn parts<S: Simd, T: Real>(c: [f64; 2], like: V<S, T>) -> (V<S, T>, V<S, T>) {
    let hi = T::lit(c[0]);
    (V::splat(like.simd(), hi), V::splat(like.simd(), T::lit((c[0] - hi.as_f64()) + c[1])))
}

/// `atan2(y, x)` in `[−π, π]`, lane by lane, for finite `y, x` (`atan2(±0, 0) = ±0`).
///
/// The result is `K + σ p`, `p` the reduced arctangent, `σ = ±1` and `K` one of `0`, `π/2`,
/// `π` (the quadrant's and the steep half's turn) plus or minus the octant's base angle. The
/// high parts of the two constants are added exactly (TwoSum), the low parts and `σ p` to the
/// error term, and the result is rounded once: within about 0.7 ulp (the polynomial's and the
/// reduction's errors are in `p`, at most a fifth of the result's size).
#[inline(always)]
pub fn atan2<S: Simd, T: Real>(y: V<S, T>, x: V<S, T>) -> V<S, T> {
    let (ax, ay) = (x.abs(), y.abs());
    let (a, b) = (ax.min(ay), ax.max(ay));
    let zero = x.lit(0.0);
    let t = b.eq(zero).select(zero, a / b);
    let mid = t.gt(t.lit(TAN_PI_16));
    let high = t.gt(t.lit(TAN_3PI_16));
    let c = high.select(t.lit(1.0), mid.select(t.lit(TAN_PI_8), zero));
    let u = (t - c) / c.mul_add(t, t.lit(1.0));
    let z = u * u;
    let r = if is_f64::<T>() { horner(z, &ATAN_F64) } else { horner(z, &ATAN_F32) };
    let p = (u * z).mul_add(r, u);
    // the octant's base angle atan c and the turn: π/2 where |y| > |x|, else π where x < 0
    let ((pi4_hi, pi4_lo), (c1_hi, c1_lo)) = (parts(PI_4, x), parts(if is_f64::<T>() { ATAN_C1 } else { ATAN_C1_F32 }, x));
    let (base_hi, base_lo) = (high.select(pi4_hi, mid.select(c1_hi, zero)), high.select(pi4_lo, mid.select(c1_lo, zero)));
    let steep = ay.gt(ax);
    let left = x.lt(zero);
    let ((pi2_hi, pi2_lo), (pi_hi, pi_lo)) = (parts(PI_2, x), parts(PI, x));
    let (turn_hi, turn_lo) = (steep.select(pi2_hi, left.select(pi_hi, zero)), steep.select(pi2_lo, left.select(pi_lo, zero)));
    // σ = −1 where exactly one of steep (π/2 − ·) and left (π − ·) reflects the angle
    let sign = ((steep & !left) | (left & !steep)).select(x.lit(-0.0), zero);
    let (k_hi, e) = two_sum(turn_hi, base_hi.xor_sign(sign));
    let h = k_hi + ((e + (turn_lo + base_lo.xor_sign(sign))) + p.xor_sign(sign));
    h.copysign(y)
}

/// `sin(x)/x` with `sinc(0) = 1`, as [`Real::sinc`]: the Taylor polynomial
/// `1 − x²/6 + x⁴/120` where `x⁶ < 5040 ε`, else `sin x / x` with `sin x` given.
#[inline(always)]
pub fn sinc_with<S: Simd, T: Real>(x: V<S, T>, sin: V<S, T>) -> V<S, T> {
    let x2 = x * x;
    let small = (x2 * x2 * x2).lt(V::splat(x.simd(), T::lit(5040.0) * T::epsilon()));
    let series = x.lit(1.0) - x2 / x.lit(6.0) + x2 * x2 / x.lit(120.0);
    small.select(series, sin / x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::{Isa, Level};
    use pulp::WithSimd;

    /// `f` applied to `xs` (and `ys`) lanes at a time on `isa`.
    struct Map<'a, T, F> {
        xs: &'a [T],
        ys: &'a [T],
        out: &'a mut [[T; 2]],
        f: F,
    }

    trait LaneFn<T: Real> {
        fn call<S: Simd>(&self, x: V<S, T>, y: V<S, T>) -> [V<S, T>; 2];
    }

    impl<T: Real, F: LaneFn<T>> WithSimd for Map<'_, T, F> {
        type Output = ();
        #[inline(always)]
        fn with_simd<S: Simd>(self, s: S) {
            let l = T::lanes::<S>();
            for ((x, y), o) in self.xs.chunks_exact(l).zip(self.ys.chunks_exact(l)).zip(self.out.chunks_exact_mut(l)) {
                let r = self.f.call(V::wrap(s, T::load(s, x)), V::wrap(s, T::load(s, y)));
                let mut a = [T::zero(); 16];
                let mut b = [T::zero(); 16];
                T::store(s, r[0].reg(), &mut a[..l]);
                T::store(s, r[1].reg(), &mut b[..l]);
                for k in 0..l {
                    o[k] = [a[k], b[k]];
                }
            }
        }
    }

    struct SinCos;
    impl<T: Real> LaneFn<T> for SinCos {
        fn call<S: Simd>(&self, x: V<S, T>, _: V<S, T>) -> [V<S, T>; 2] {
            let (s, c, _) = sin_cos(x);
            [s, c]
        }
    }

    struct Atan2;
    impl<T: Real> LaneFn<T> for Atan2 {
        fn call<S: Simd>(&self, y: V<S, T>, x: V<S, T>) -> [V<S, T>; 2] {
            [atan2(y, x), atan2(x, y)]
        }
    }

    fn isas() -> Vec<Isa> {
        [Level::Avx2, Level::Avx512, Level::Neon].into_iter().filter_map(Isa::of).collect()
    }

    /// Error of `got` against the reference `want` (an f64), in ulps of `T` at `want`.
    fn ulp_err<T: Real>(got: T, want: f64) -> f64 {
        let ulp = if want == 0.0 { T::min_positive_value().as_f64() } else { (T::epsilon().as_f64() * 2f64.powi(want.abs().log2().floor() as i32)).max(T::min_positive_value().as_f64() * T::epsilon().as_f64()) };
        (got.as_f64() - want).abs() / ulp
    }

    fn samples(n: usize, lo: f64, hi: f64, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                lo + (hi - lo) * ((s >> 11) as f64 / (1u64 << 53) as f64)
            })
            .collect()
    }

    fn check_sin_cos<T: Real>(bound: f64, ranges: &[(f64, f64)]) {
        for isa in isas() {
            for (k, &(lo, hi)) in ranges.iter().enumerate() {
                let xs: Vec<T> = samples(200_000, lo, hi, k as u64 + 1).into_iter().map(T::lit).collect();
                let mut out = vec![[T::zero(); 2]; xs.len()];
                isa.dispatch(Map { xs: &xs, ys: &xs, out: &mut out, f: SinCos });
                let mut worst = 0.0f64;
                for (x, o) in xs.iter().zip(&out) {
                    let xf = x.as_f64();
                    worst = worst.max(ulp_err(o[0], xf.sin())).max(ulp_err(o[1], xf.cos()));
                }
                println!("[accuracy] simd sin_cos {} on [{lo:e}, {hi:e}]: worst {worst:.3} ulp", core::any::type_name::<T>());
                assert!(worst <= bound, "sin_cos {}: {worst} ulp on [{lo}, {hi}]", core::any::type_name::<T>());
            }
        }
    }

    #[test]
    fn sin_cos_within_1_5_ulp() {
        check_sin_cos::<f64>(1.5, &[(-0.8, 0.8), (-1e-6, 1e-6), (-10.0, 10.0), (-1e5, 1e5), (1e6, 1.04e6)]);
        check_sin_cos::<f32>(1.5, &[(-0.8, 0.8), (-1e-3, 1e-3), (-10.0, 10.0), (-4000.0, 4000.0)]);
    }

    fn check_atan2<T: Real>(bound: f64) {
        for isa in isas() {
            for (k, &(lo, hi)) in [(-1.0, 1.0), (-1e-8, 1e-8), (-1e3, 1e3), (-1e300, 1e300)].iter().enumerate() {
                let n = 200_000;
                let ys: Vec<T> = samples(n, lo, hi, 2 * k as u64 + 7).into_iter().map(T::lit).collect();
                let xs: Vec<T> = samples(n, -1.0, 1.0, 2 * k as u64 + 8).into_iter().map(T::lit).collect();
                let mut out = vec![[T::zero(); 2]; n];
                isa.dispatch(Map { xs: &ys, ys: &xs, out: &mut out, f: Atan2 });
                let mut worst = 0.0f64;
                for ((y, x), o) in ys.iter().zip(&xs).zip(&out) {
                    let (yf, xf) = (y.as_f64(), x.as_f64());
                    worst = worst.max(ulp_err(o[0], yf.atan2(xf))).max(ulp_err(o[1], xf.atan2(yf)));
                }
                println!("[accuracy] simd atan2 {} y in [{lo:e}, {hi:e}]: worst {worst:.3} ulp", core::any::type_name::<T>());
                assert!(worst <= bound, "atan2 {}: {worst} ulp", core::any::type_name::<T>());
            }
            // the axes and zeros
            let ys: Vec<T> = [0.0, 0.0, 1.0, -1.0, 0.0, 1.0, -0.0, 3.0].map(T::lit).into_iter().cycle().take(16).collect();
            let xs: Vec<T> = [0.0, 1.0, 0.0, 0.0, -1.0, 1.0, 1.0, 3.0].map(T::lit).into_iter().cycle().take(16).collect();
            let mut out = vec![[T::zero(); 2]; 16];
            isa.dispatch(Map { xs: &ys, ys: &xs, out: &mut out, f: Atan2 });
            for ((y, x), o) in ys.iter().zip(&xs).zip(&out) {
                assert!(ulp_err(o[0], y.as_f64().atan2(x.as_f64())) <= bound, "atan2({y:?}, {x:?}) = {:?}", o[0]);
            }
        }
    }

    #[test]
    fn atan2_within_2_ulp_f64_2_5_ulp_f32() {
        check_atan2::<f64>(2.0);
        check_atan2::<f32>(2.5);
    }
}
