//! The chordal L2 mean of rotations (Markley, Cheng, Crassidis & Oshman 2007, "Averaging
//! quaternions", J. Guidance, Control, and Dynamics 30(4), 1193–1197): the unit `q`
//! maximising `Σ wᵢ (qᵢ·q)²`, i.e. the top eigenvector of `M = Σ wᵢ qᵢ qᵢᵀ`. It minimises the
//! weighted sum of squared Frobenius distances `‖R(q) − R(qᵢ)‖²`, and flipping the sign of any
//! `qᵢ` leaves `M` unchanged.
//!
//! `M` is summed in a [`MeanAccumulator`]: the partial sums of any parts of the data (chunks of
//! a file, blocks of a Dask array, the workers of a cluster) merge into one, and the eigenvector
//! is taken once, at the end. [`Rotation::mean`] is that accumulator over one slice. Each entry
//! is a compensated sum (a running sum and the exact rounding error of every addition, Knuth's
//! two-sum), so `M` — and with it the mean — does not depend on how the data was split or in
//! which order the parts were merged: the sum is exact to about `n ε²` and is rounded once.

use crate::error::{check_finite_element, Error, Num};
use crate::linalg::top_eigenvector;
use crate::quaternion::Quaternion;
use crate::real::{ldexp, Real};
use crate::Rotation;

/// The distinct entries `(a, b)`, `a ≤ b`, of the symmetric `M`, row by row.
const PAIRS: [(usize, usize); 10] = [(0, 0), (0, 1), (0, 2), (0, 3), (1, 1), (1, 2), (1, 3), (2, 2), (2, 3), (3, 3)];

/// Batches from this many quaternions are summed in SIMD lanes ([`crate::simd::mean`]).
const LANES_FROM: usize = 64;

/// The chunks of a lane-summed batch: each is summed on its own and the sums merged in order.
const CHUNK: usize = 1 << 14;

/// From this many quaternions the chunks are summed on rayon's threads.
const PARALLEL_FROM: usize = 1 << 16;

/// The scale of an accumulator that holds no positive weight yet (its sums are all zero).
const NO_WEIGHT: i32 = i32::MIN;

/// What errors of the mean name.
const WHAT: &str = "mean";

/// The hint of [`Error::NotUnique`] for the mean.
const HINT: &str = "the rotations are spread so that no single one is closest to all (e.g. 180° apart)";

/// Knuth's two-sum: `(s, e)` with `s = fl(a + b)` and `a + b = s + e` exactly.
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `x · 2^e`, exact unless the result is subnormal; `factor` is `2^e` when that is a normal
/// number (the common case, one multiplication), else `None` (then [`ldexp`]).
#[inline(always)]
fn scale_by(x: f64, e: i32, factor: Option<f64>) -> f64 {
    match factor {
        Some(f) => x * f,
        None => ldexp(x, e),
    }
}

/// `2^e` if it is a normal `f64`.
fn power_of_two(e: i32) -> Option<f64> {
    (-1022..=1023).contains(&e).then(|| ldexp(1.0, e))
}

/// Markley's accumulator `M = Σ wᵢ qᵢ qᵢᵀ` (float64, whatever the precision of the
/// rotations), in parts: [`add`](Self::add) a batch, [`merge`](Self::merge) two partial
/// sums, [`rotation`](Self::rotation) for the mean at the end. Only the ratios of the weights
/// matter, so the sums are kept divided by an exact power of two (the exponent of the largest
/// weight seen, [`scale`](Self::scale)): weights of `1e308` or `5e-324` neither overflow nor
/// vanish. The ten distinct entries are compensated sums, so the result does not depend on
/// how the rotations were split into parts, nor on the order of the merges.
///
/// ```
/// use quatkit::{estimate::mean::MeanAccumulator, Rotation};
/// let rs: Vec<Rotation<f64>> = (0..10).map(|i| Rotation::from_rotvec([0.0, 0.0, 0.1 * i as f64]).unwrap()).collect();
/// let (mut a, mut b) = (MeanAccumulator::new(), MeanAccumulator::new());
/// a.add(&rs[..3], None).unwrap();
/// b.add(&rs[3..], None).unwrap();
/// a.merge(&b);
/// assert_eq!(a.rotation::<f64>().unwrap(), Rotation::mean(&rs, None).unwrap());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanAccumulator {
    /// The running sums of `wᵢ qᵢ[a] qᵢ[b] / 2^scale` for the [`PAIRS`].
    hi: [f64; 10],
    /// The sums of their rounding errors (`hi + lo` is the sum to about `n ε²`).
    lo: [f64; 10],
    /// The exponent the weights are divided by; [`NO_WEIGHT`] before any positive weight.
    scale: i32,
    /// The number of rotations added (with any weight, zero included).
    count: u64,
}

impl Default for MeanAccumulator {
    fn default() -> Self {
        Self::new()
    }
}

impl MeanAccumulator {
    /// The length of [`to_array`](Self::to_array): 10 sums, 10 error sums, the scale, the count.
    pub const LEN: usize = 22;

    /// The empty accumulator (no rotations).
    pub const fn new() -> Self {
        MeanAccumulator { hi: [0.0; 10], lo: [0.0; 10], scale: NO_WEIGHT, count: 0 }
    }

    /// The number of rotations added so far.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The power of two `e` the sums are divided by ([`matrix`](Self::matrix) is `M / 2^e`),
    /// or `None` while no positive weight has been added.
    pub fn scale(&self) -> Option<i32> {
        (self.scale != NO_WEIGHT).then_some(self.scale)
    }

    /// Adds `rotations` with their `weights` (non-negative, one per rotation; `None` = all 1).
    /// Weights that are all zero are allowed here (a part may carry no weight); the mean then
    /// needs weight from another part. On an error the accumulator is left unchanged.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for weights of another length; [`Error::NonFinite`] for a NaN
    /// or infinite weight or rotation and [`Error::InvalidArgument`] for a negative weight,
    /// naming it by its index in this batch (`"weights[1] = -1"`).
    pub fn add<T: Real>(&mut self, rotations: &[Rotation<T>], weights: Option<&[T]>) -> Result<(), Error> {
        self.add_rows(rotations.iter().map(|r| r.to_array()), rotations.len(), weights)
    }

    /// As [`add`](Self::add), for quaternion components `[w, x, y, z]` taken as given (the
    /// rows of a batch of rotations, which are unit; a quaternion of norm `r` would count
    /// with weight `w r²`).
    ///
    /// # Errors
    /// As [`add`](Self::add).
    ///
    /// Batches of finite quaternions are summed in SIMD lanes and, from 65,536 elements, in
    /// chunks of 16,384 on rayon's threads (a split into fixed chunks: the same sums on any
    /// number of threads); float32 chunks are converted to float64 (exactly) first.
    pub fn add_quaternions<T: Real>(&mut self, q: &[[T; 4]], weights: Option<&[T]>) -> Result<(), Error> {
        if q.len() >= LANES_FROM && crate::batch::all_finite(q.as_flattened()) {
            return self.add_finite(q, weights);
        }
        self.add_rows(q.iter().copied(), q.len(), weights)
    }

    /// [`add_quaternions`](Self::add_quaternions) for finite quaternions: lanes and chunks (or
    /// the row loop, for weights whose scale is not a normal power of two).
    fn add_finite<T: Real>(&mut self, q: &[[T; 4]], weights: Option<&[T]>) -> Result<(), Error> {
        let e = super::weight_exponent(WHAT, "mean: weights", weights, q.len())?;
        let mut acc = *self;
        if let Some(e) = e {
            acc.raise_scale(e);
        }
        let factor = if acc.scale == NO_WEIGHT { None } else { power_of_two(-acc.scale) };
        let Some(factor) = factor else {
            return self.add_rows(q.iter().copied(), q.len(), weights);
        };
        let part = |(k, chunk): (usize, &[[T; 4]])| {
            let w = weights.map(|w| &w[k * CHUNK..k * CHUNK + chunk.len()]);
            let fresh = MeanAccumulator { hi: [0.0; 10], lo: [0.0; 10], scale: acc.scale, count: 0 };
            match (T::as_f64_records(chunk), w.map(T::as_f64_values)) {
                (Some(q64), None) => fresh.with_sums(q64, None, factor),
                (Some(q64), Some(Some(w64))) => fresh.with_sums(q64, Some(w64), factor),
                _ => {
                    let q64: Vec<[f64; 4]> = chunk.iter().map(|r| r.map(T::as_f64)).collect();
                    let w64: Option<Vec<f64>> = w.map(|w| w.iter().map(|x| x.as_f64()).collect());
                    fresh.with_sums(&q64, w64.as_deref(), factor)
                }
            }
        };
        let parts: Vec<MeanAccumulator> = if q.len() >= PARALLEL_FROM {
            use rayon::prelude::*;
            q.par_chunks(CHUNK).enumerate().map(part).collect()
        } else {
            q.chunks(CHUNK).enumerate().map(part).collect()
        };
        for p in &parts {
            acc.merge(p);
        }
        *self = acc;
        Ok(())
    }

    /// `self` (scale set, no sums yet) with the sums of `q`, weights `w · factor`: whole
    /// groups of lanes by [`crate::simd::mean`], each lane's sums merged in, the rest element
    /// by element.
    fn with_sums(mut self, q: &[[f64; 4]], w: Option<&[f64]>, factor: f64) -> Self {
        let done = match crate::simd::Isa::current() {
            Some(isa) => {
                let lanes = isa.dispatch(crate::simd::mean::Accumulate { q, w, factor, pairs: &PAIRS });
                for j in 0..lanes.lanes {
                    let lane = MeanAccumulator {
                        hi: core::array::from_fn(|k| lanes.hi[k][j]),
                        lo: core::array::from_fn(|k| lanes.lo[k][j]),
                        scale: self.scale,
                        count: 0,
                    };
                    self.merge(&lane);
                }
                lanes.done
            }
            None => 0,
        };
        for (i, &row) in q.iter().enumerate().skip(done) {
            self.add_term(row, w.map_or(factor, |w| w[i] * factor));
        }
        self.count = q.len() as u64;
        self
    }

    /// Adds `w q qᵀ` (the weight already divided by `2^scale`) to the ten sums.
    #[inline(always)]
    fn add_term(&mut self, q: [f64; 4], w: f64) {
        let wq = q.map(|c| w * c);
        for (k, &(a, b)) in PAIRS.iter().enumerate() {
            let (sum, err) = two_sum(self.hi[k], wq[a] * q[b]);
            self.hi[k] = sum;
            self.lo[k] += err;
        }
    }

    fn add_rows<T: Real>(&mut self, rows: impl Iterator<Item = [T; 4]>, n: usize, weights: Option<&[T]>) -> Result<(), Error> {
        let e = super::weight_exponent(WHAT, "mean: weights", weights, n)?;
        let mut acc = *self;
        if let Some(e) = e {
            acc.raise_scale(e);
        }
        let s = acc.scale;
        let factor = if s == NO_WEIGHT { None } else { power_of_two(-s) };
        for (i, q) in rows.enumerate() {
            check_finite_element(WHAT, "rotations", i, &q)?;
            if s == NO_WEIGHT {
                continue; // every weight so far is zero: only check the rotations
            }
            let w = match weights {
                None => scale_by(1.0, -s, factor),
                Some(w) => scale_by(w[i].as_f64(), -s, factor),
            };
            acc.add_term(q.map(<T as Real>::as_f64), w);
        }
        acc.count = acc.count.saturating_add(n as u64);
        *self = acc;
        Ok(())
    }

    /// Makes `e` the scale if it is larger than the present one (rescaling the sums exactly,
    /// by a power of two; entries that fall below the smallest subnormal are negligible).
    fn raise_scale(&mut self, e: i32) {
        if self.scale == NO_WEIGHT {
            self.scale = e;
        } else if e > self.scale {
            let d = self.scale - e;
            let factor = power_of_two(d);
            for x in self.hi.iter_mut().chain(self.lo.iter_mut()) {
                *x = scale_by(*x, d, factor);
            }
            self.scale = e;
        }
    }

    /// Adds the partial sum `other` into `self`: the result is the accumulator of both parts.
    pub fn merge(&mut self, other: &Self) {
        let count = self.count.saturating_add(other.count);
        if other.scale != NO_WEIGHT {
            let mut o = *other;
            self.raise_scale(o.scale);
            o.raise_scale(self.scale);
            for k in 0..PAIRS.len() {
                let (sum, err) = two_sum(self.hi[k], o.hi[k]);
                self.hi[k] = sum;
                self.lo[k] += o.lo[k] + err;
            }
        }
        self.count = count;
    }

    /// `M / 2^scale` as a symmetric 4×4 matrix (rows and columns in `w, x, y, z` order), each
    /// entry the sum rounded once.
    pub fn matrix(&self) -> [[f64; 4]; 4] {
        let mut m = [[0.0; 4]; 4];
        for (k, &(a, b)) in PAIRS.iter().enumerate() {
            m[a][b] = self.hi[k] + self.lo[k];
            m[b][a] = m[a][b];
        }
        m
    }

    /// The chordal L2 mean of every rotation added: the top eigenvector of
    /// [`matrix`](Self::matrix), in canonical form (`w ≥ 0`), unit to 2 ulp.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no rotations or all-zero weights; [`Error::NotUnique`]
    /// when no single rotation is the mean (e.g. two rotations 180° apart).
    pub fn rotation<T: Real>(&self) -> Result<Rotation<T>, Error> {
        if self.count == 0 {
            return Err(Error::InvalidArgument { what: WHAT, message: "the mean of no rotations is undefined".into() });
        }
        if self.scale == NO_WEIGHT {
            return Err(Error::InvalidArgument {
                what: WHAT,
                message: format!("all {} weights are zero: weights must be non-negative and not all zero", self.count),
            });
        }
        let (v, _, _) = top_eigenvector(self.matrix(), WHAT, HINT)?;
        let q = Quaternion::new(T::lit(v[0]), T::lit(v[1]), T::lit(v[2]), T::lit(v[3]));
        Ok(Rotation::from_product(q.normalize_unchecked()).canonical())
    }

    /// The accumulator as [`LEN`](Self::LEN) numbers — the 10 sums, their 10 error sums, the
    /// scale and the count — to send it to another process or store it.
    pub fn to_array(&self) -> [f64; 22] {
        let mut a = [0.0; 22];
        a[..10].copy_from_slice(&self.hi);
        a[10..20].copy_from_slice(&self.lo);
        a[20] = f64::from(self.scale);
        a[21] = self.count as f64;
        a
    }

    /// The accumulator from the numbers of [`to_array`](Self::to_array).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless there are [`LEN`](Self::LEN) numbers;
    /// [`Error::InvalidArgument`] when they cannot come from `to_array` (a sum not finite, a
    /// scale or count that is not an integer in range, sums without a scale).
    pub fn from_array(a: &[f64]) -> Result<Self, Error> {
        const ACC: &str = "mean accumulator";
        let bad = |message: String| Error::InvalidArgument { what: ACC, message };
        if a.len() != Self::LEN {
            return Err(Error::LengthMismatch { what: ACC, expected: Self::LEN, found: a.len() });
        }
        if let Some(i) = a[..20].iter().position(|x| !x.is_finite()) {
            return Err(bad(format!("entry {i} = {} is not finite", Num(a[i]))));
        }
        let (scale, count) = (a[20], a[21]);
        if !(scale.fract() == 0.0 && scale >= f64::from(i32::MIN) && scale <= f64::from(i32::MAX)) {
            return Err(bad(format!("the scale {} is not a 32-bit integer", Num(scale))));
        }
        if !(count.fract() == 0.0 && (0.0..=9007199254740992.0).contains(&count)) {
            return Err(bad(format!("the count {} is not a non-negative integer up to 2^53", Num(count))));
        }
        let mut acc = MeanAccumulator { hi: [0.0; 10], lo: [0.0; 10], scale: scale as i32, count: count as u64 };
        acc.hi.copy_from_slice(&a[..10]);
        acc.lo.copy_from_slice(&a[10..20]);
        if acc.scale == NO_WEIGHT && a[..20].iter().any(|&x| x != 0.0) {
            return Err(bad("non-zero sums without a scale".into()));
        }
        Ok(acc)
    }
}

impl<T: Real> Rotation<T> {
    /// The weighted chordal L2 mean of `rotations` (canonical form, `w ≥ 0`), unit to 2 ulp:
    /// one [`MeanAccumulator`] over the slice, then its eigenvector. Only the ratios of the
    /// weights matter: weights as large as `[1e308, 1e308]` (whose sum overflows) or as small
    /// as `[5e-324, 5e-324]` give the unweighted mean.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no rotations, a negative weight or all-zero weights;
    /// [`Error::NonFinite`] for a NaN or infinite weight (these name the first bad weight,
    /// `"weights[1] = -1"`) or rotation; [`Error::LengthMismatch`] for weights of another
    /// length; [`Error::NotUnique`] when no single rotation is the mean (e.g. two rotations
    /// 180° apart).
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let a = Rotation::from_rotvec([0.0f64, 0.0, 0.1]).unwrap();
    /// let b = Rotation::from_rotvec([0.0, 0.0, 0.3]).unwrap();
    /// let m = Rotation::mean(&[a, b], None).unwrap();
    /// assert!((m.to_rotvec()[2] - 0.2).abs() < 1e-15);
    /// ```
    pub fn mean(rotations: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
        if rotations.is_empty() {
            return Err(Error::InvalidArgument { what: WHAT, message: "the mean of no rotations is undefined".into() });
        }
        let mut acc = MeanAccumulator::new();
        acc.add(rotations, weights)?;
        acc.rotation()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn sign_invariant_and_weighted() {
        let rs: Vec<R> = [0.1, 0.2, 0.35].iter().map(|&t| R::from_rotvec([t, -t, 0.5 * t]).unwrap()).collect();
        let flipped: Vec<R> = rs.iter().enumerate().map(|(i, r)| if i % 2 == 0 { R::from_quaternion_unchecked(-r.quaternion()) } else { *r }).collect();
        let a = R::mean(&rs, None).unwrap();
        let b = R::mean(&flipped, None).unwrap();
        assert_eq!(a.angle_to(b), 0.0);
        let only_last = R::mean(&rs, Some(&[0.0, 0.0, 2.0])).unwrap();
        assert!(only_last.angle_to(rs[2]) < 1e-15);
        let opposite = [R::identity(), R::from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::PI).unwrap()];
        assert!(matches!(R::mean(&opposite, None), Err(Error::NotUnique { .. })));
        assert!(R::mean(&[], None).is_err());
    }

    /// Deterministic spread rotations (a fixed LCG, no RNG dependency).
    fn spread(n: usize) -> Vec<R> {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        (0..n).map(|_| R::from_rotvec([next(), next(), 0.3 + next()]).unwrap()).collect()
    }

    #[test]
    fn parts_merge_to_the_same_matrix_in_any_split_and_order() {
        let rs = spread(1000);
        let w: Vec<f64> = (0..rs.len()).map(|i| 1.0 + (i % 7) as f64 * 0.37).collect();
        for weights in [None, Some(&w[..])] {
            let mut whole = MeanAccumulator::new();
            whole.add(&rs, weights).unwrap();
            for parts in [1usize, 2, 3, 7, 64, 999] {
                let size = rs.len().div_ceil(parts);
                let accs: Vec<MeanAccumulator> = (0..rs.len()).step_by(size).map(|a| {
                    let b = (a + size).min(rs.len());
                    let mut acc = MeanAccumulator::new();
                    acc.add(&rs[a..b], weights.map(|w| &w[a..b])).unwrap();
                    acc
                }).collect();
                let mut forward = MeanAccumulator::new();
                accs.iter().for_each(|a| forward.merge(a));
                let mut backward = MeanAccumulator::new();
                accs.iter().rev().for_each(|a| backward.merge(a));
                assert_eq!(forward.matrix(), whole.matrix(), "{parts} parts");
                assert_eq!(backward.matrix(), whole.matrix(), "{parts} parts, reversed");
                assert_eq!(forward.rotation::<f64>().unwrap(), R::mean(&rs, weights).unwrap());
                assert_eq!(forward.count(), 1000);
            }
        }
    }

    #[test]
    fn parts_of_very_different_weight_scales() {
        let rs = spread(6);
        let w = [1e300, 3e300, 0.0, 0.0, 1e-300, 7.0];
        let expected = R::mean(&rs, Some(&w)).unwrap();
        for split in 1..6 {
            let (mut a, mut b) = (MeanAccumulator::new(), MeanAccumulator::new());
            a.add(&rs[..split], Some(&w[..split])).unwrap();
            b.add(&rs[split..], Some(&w[split..])).unwrap();
            let mut ab = a;
            ab.merge(&b);
            b.merge(&a);
            assert_eq!(ab.rotation::<f64>().unwrap(), expected, "split at {split}");
            assert_eq!(b.rotation::<f64>().unwrap(), expected, "split at {split}, reversed");
        }
        // a part whose weights are all zero adds nothing but its count
        let mut zero = MeanAccumulator::new();
        zero.add(&rs[..2], Some(&[0.0, 0.0])).unwrap();
        assert_eq!(zero.scale(), None);
        assert!(matches!(zero.rotation::<f64>(), Err(Error::InvalidArgument { .. })));
        let mut rest = MeanAccumulator::new();
        rest.add(&rs[2..], Some(&w[2..])).unwrap();
        zero.merge(&rest);
        assert_eq!(zero.count(), 6);
        assert!(zero.rotation::<f64>().unwrap().angle_to(R::mean(&rs[2..], Some(&w[2..])).unwrap()) == 0.0);
    }

    #[test]
    fn errors_leave_the_accumulator_unchanged_and_arrays_round_trip() {
        let rs = spread(5);
        let mut acc = MeanAccumulator::new();
        acc.add(&rs[..2], None).unwrap();
        let before = acc;
        assert!(acc.add(&rs, Some(&[1.0, 2.0, -1.0, 1.0, 1.0])).is_err());
        assert!(acc.add_quaternions(&[[1.0, 0.0, 0.0, 0.0], [f64::NAN, 0.0, 0.0, 1.0]], None).is_err());
        assert!(acc.add(&rs, Some(&[1.0])).is_err());
        assert_eq!(acc, before);
        let back = MeanAccumulator::from_array(&acc.to_array()).unwrap();
        assert_eq!(back, acc);
        assert_eq!(MeanAccumulator::from_array(&MeanAccumulator::new().to_array()).unwrap(), MeanAccumulator::new());
        let mut a = acc.to_array();
        a[3] = f64::INFINITY;
        assert!(MeanAccumulator::from_array(&a).is_err());
        let mut a = acc.to_array();
        a[20] = 0.5;
        assert!(MeanAccumulator::from_array(&a).is_err());
        let mut a = acc.to_array();
        a[21] = -1.0;
        assert!(MeanAccumulator::from_array(&a).is_err());
        let mut a = MeanAccumulator::new().to_array();
        a[0] = 1.0;
        assert!(MeanAccumulator::from_array(&a).is_err());
        assert!(MeanAccumulator::from_array(&a[..21]).is_err());
        assert!(matches!(MeanAccumulator::new().rotation::<f32>(), Err(Error::InvalidArgument { .. })));
    }
}
