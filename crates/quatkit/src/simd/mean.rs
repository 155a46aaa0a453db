//! The chordal mean's sums in lanes: the ten compensated sums `Σ w qᵢ[a] qᵢ[b]` of
//! [`crate::estimate::mean::MeanAccumulator`], each lane summing its own share of the
//! elements (a running sum and the TwoSum errors, as the scalar loop keeps them). A split of
//! the data among lanes is one more way of splitting the sum, which the accumulator's
//! compensated sums make immaterial (exact to about `n ε²`, rounded once at the end).

use super::layout::{Elem, MAX_LANES};
use super::math::two_sum;
use super::{Lanes, V};
use pulp::{Simd, WithSimd};

/// The partial sums of each lane (lanes `0 .. lanes` used) over the first `done` elements.
pub(crate) struct LaneSums {
    pub hi: [[f64; MAX_LANES]; 10],
    pub lo: [[f64; MAX_LANES]; 10],
    pub lanes: usize,
    pub done: usize,
}

/// The sums of `q` (float64, finite) with weights `w · factor` (or `factor`), over whole
/// groups of lanes; the caller adds the rest (fewer than `lanes` elements) and merges.
pub(crate) struct Accumulate<'a> {
    pub q: &'a [[f64; 4]],
    pub w: Option<&'a [f64]>,
    pub factor: f64,
    pub pairs: &'a [(usize, usize); 10],
}

impl WithSimd for Accumulate<'_> {
    type Output = LaneSums;

    #[inline(always)]
    fn with_simd<S: Simd>(self, s: S) -> LaneSums {
        let l = <f64 as Lanes>::lanes::<S>();
        debug_assert!(l <= MAX_LANES);
        let zero = V::splat(s, 0.0);
        let (mut hi, mut lo) = ([zero; 10], [zero; 10]);
        let factor = V::splat(s, self.factor);
        let groups = self.q.len() / l;
        for g in 0..groups {
            let range = g * l..(g + 1) * l;
            let q: [V<S, f64>; 4] = <[f64; 4] as Elem<f64>>::load(s, &self.q[range.clone()]);
            let w = match self.w {
                None => factor,
                Some(w) => <f64 as Elem<f64>>::load(s, &w[range]) * factor,
            };
            let wq = q.map(|c| w * c);
            for (k, &(a, b)) in self.pairs.iter().enumerate() {
                let (sum, err) = two_sum(hi[k], wq[a] * q[b]);
                hi[k] = sum;
                lo[k] = lo[k] + err;
            }
        }
        let mut out = LaneSums { hi: [[0.0; MAX_LANES]; 10], lo: [[0.0; MAX_LANES]; 10], lanes: l, done: groups * l };
        for k in 0..10 {
            <f64 as Elem<f64>>::store(s, hi[k], &mut out.hi[k][..l]);
            <f64 as Elem<f64>>::store(s, lo[k], &mut out.lo[k][..l]);
        }
        out
    }
}
