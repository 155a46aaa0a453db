//! Double-double numbers: an unevaluated sum `hi + lo` of two `f64` with `|lo| ≤ ulp(hi)/2`,
//! about 106 significant bits. Wahba's Newton polish ([`super::wahba`]) accumulates the
//! attitude profile matrix `B = Σ wᵢ aᵢ bᵢᵀ` and its 3×3 Newton system in them, so that pairs
//! weighted 10¹⁰ times more than the others do not round the others' information away.
//!
//! The error-free transformations: Knuth's TwoSum (`a + b = s + e` exactly; Knuth, *The Art of
//! Computer Programming*, vol. 2, 3rd ed., 1997, §4.2.2, Theorem B) and the product
//! `a b = p + e` with one fused multiply-add (`e = fma(a, b, −p)`, exact for products that
//! neither overflow nor underflow). The sums, products and quotient built on them are Dekker's
//! (T. J. Dekker, "A floating-point technique for extending the available precision",
//! *Numerische Mathematik* 18, 1971, pp. 224–242), with relative errors of a few `2⁻¹⁰⁶`.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// `hi + lo`, normalised: `hi = fl(hi + lo)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// `(s, e)` with `s = fl(a + b)` and `a + b = s + e` exactly (Knuth's TwoSum: any order).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// As [`two_sum`] when `|a| ≥ |b|` (or `a = 0`): three operations (Dekker's Fast2Sum).
#[inline]
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

impl Dd {
    /// The exact value of `x`.
    #[inline]
    pub(crate) fn from_f64(x: f64) -> Self {
        Dd { hi: x, lo: 0.0 }
    }

    /// `a b` exactly (to the range of `f64`): the product and its rounding error.
    #[inline]
    pub(crate) fn product(a: f64, b: f64) -> Self {
        let p = a * b;
        Dd { hi: p, lo: a.mul_add(b, -p) }
    }

    /// `hi + lo` rounded to the nearest `f64`.
    #[inline]
    pub(crate) fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    #[inline]
    fn renormalized(hi: f64, lo: f64) -> Self {
        let (hi, lo) = fast_two_sum(hi, lo);
        Dd { hi, lo }
    }

    /// `|self|`.
    #[inline]
    pub(crate) fn abs(self) -> Self {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    /// Dekker's accurate sum (both parts' rounding errors carried).
    #[inline]
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let (s, e) = fast_two_sum(s, e + t);
        Dd::renormalized(s, e + f)
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd { hi: -self.hi, lo: -self.lo }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, o: Dd) -> Dd {
        self + -o
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: f64) -> Dd {
        let p = Dd::product(self.hi, b);
        Dd::renormalized(p.hi, p.lo + self.lo * b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, o: Dd) -> Dd {
        let p = Dd::product(self.hi, o.hi);
        Dd::renormalized(p.hi, p.lo + (self.hi * o.lo + self.lo * o.hi))
    }
}

impl Div for Dd {
    type Output = Dd;
    /// Long division: three quotient digits, each from the exact remainder's leading part.
    #[inline]
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self - o * q1;
        let q2 = r.hi / o.hi;
        let r = r - o * q2;
        let q3 = r.hi / o.hi;
        let (hi, lo) = fast_two_sum(q1, q2);
        Dd { hi, lo } + Dd::from_f64(q3)
    }
}

/// The solution of the 3×3 system `m x = rhs` by Gaussian elimination with partial pivoting,
/// in double-double; `None` for a zero pivot or a non-finite result.
pub(crate) fn solve3(mut m: [[Dd; 3]; 3], mut rhs: [Dd; 3]) -> Option<[Dd; 3]> {
    for k in 0..3 {
        let p = (k..3).max_by(|&i, &j| m[i][k].abs().hi.total_cmp(&m[j][k].abs().hi))?;
        if m[p][k].hi == 0.0 {
            return None;
        }
        m.swap(k, p);
        rhs.swap(k, p);
        let (pivot, r) = (m[k], rhs[k]);
        for i in k + 1..3 {
            let f = m[i][k] / pivot[k];
            for (e, p) in m[i].iter_mut().zip(pivot).skip(k) {
                *e = *e - f * p;
            }
            rhs[i] = rhs[i] - f * r;
        }
    }
    let mut x = [Dd::default(); 3];
    for i in (0..3).rev() {
        let mut s = rhs[i];
        for j in i + 1..3 {
            s = s - m[i][j] * x[j];
        }
        x[i] = s / m[i][i];
    }
    x.iter().all(|v| v.hi.is_finite() && v.lo.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_and_products_keep_the_low_part() {
        // (1 + 2⁻⁶⁰) − 1 = 2⁻⁶⁰, lost in f64, kept here
        let tiny = 2f64.powi(-60);
        let x = Dd::from_f64(1.0) + Dd::from_f64(tiny);
        assert_eq!((x - Dd::from_f64(1.0)).to_f64(), tiny);
        // (1 + 2⁻³⁰)² = 1 + 2⁻²⁹ + 2⁻⁶⁰ exactly
        let p = Dd::product(1.0 + 2f64.powi(-30), 1.0 + 2f64.powi(-30));
        assert_eq!((p - Dd::from_f64(1.0 + 2f64.powi(-29))).to_f64(), tiny);
        // 1/3 · 3 = 1 to ~2⁻¹⁰⁴
        let third = Dd::from_f64(1.0) / Dd::from_f64(3.0);
        assert!(((third * 3.0) - Dd::from_f64(1.0)).to_f64().abs() < 2f64.powi(-104));
    }

    #[test]
    fn solves_a_graded_system_to_double_double_accuracy() {
        // diag(1e12, 1, 1e-3) in a rotated basis: f64 elimination would lose ~12 digits of
        // the small components; the residual here stays at the double-double level
        let c = [[0.36, 0.48, -0.8], [-0.8, 0.6, 0.0], [0.48, 0.64, 0.6]]; // orthogonal
        let d = [1e12, 1.0, 1e-3];
        let mut m = [[Dd::default(); 3]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = (0..3).fold(Dd::default(), |s, k| s + Dd::product(c[k][i], c[k][j]) * d[k]);
            }
        }
        let x_true = [0.25, -1.5, 3.0];
        let rhs = [0, 1, 2].map(|i| (0..3).fold(Dd::default(), |s, j| s + m[i][j] * x_true[j]));
        let x = solve3(m, rhs).unwrap();
        for i in 0..3 {
            assert!((x[i].to_f64() - x_true[i]).abs() < 1e-13, "{i}: {:?}", x[i]);
        }
        assert!(solve3([[Dd::default(); 3]; 3], rhs).is_none());
    }
}
