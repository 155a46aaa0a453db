//! Array-of-structures records (`[T; 4]` quaternions, `[T; 3]` vectors, `[T; 6]`, `[T; 7]`
//! transforms, 3×3 matrices, plain `T`) to structure-of-arrays registers and back:
//! [`Elem::load`] turns `lanes` records into one register per field, [`Elem::store`] the
//! reverse, lane `j` holding record `j` for every shape. On AVX-512 and AVX2 the records
//! move as whole registers transposed in registers ([`super::transpose`]); elsewhere (NEON,
//! and shapes without a transpose) each field is gathered through a small stack array
//! indexed by constants. (pulp's own
//! in-register 4-way transpose is not used: for some widths it leaves records in its own lane
//! order, which every other shape would then have to follow.)

use super::lanes::{Lanes, V};
use super::transpose;
use crate::convert::matrix::Matrix3;
use pulp::Simd;

/// The largest lane count (AVX-512 `f32`): the size of the stack arrays used for gathers,
/// scatters and padding.
pub const MAX_LANES: usize = 16;

/// A record that a kernel reads or writes `lanes` at a time.
pub trait Elem<T: Lanes>: Copy + Send + Sync {
    /// The record as registers, one per field.
    type R<S: Simd>: Copy;
    /// The same record in every lane.
    fn splat<S: Simd>(s: S, x: Self) -> Self::R<S>;
    /// Exactly `lanes` records.
    fn load<S: Simd>(s: S, xs: &[Self]) -> Self::R<S>;
    /// Exactly `lanes` records written.
    fn store<S: Simd>(s: S, r: Self::R<S>, out: &mut [Self]);
}

/// Field `c` of `lanes` records of `N` fields as one register (lane `j` from record `j`).
/// (Loops, not closures, in everything the kernels call: a closure is compiled without the
/// target features of its caller, so a vector operation inside one becomes a call.)
#[inline(always)]
fn gather<S: Simd, T: Lanes, const N: usize>(s: S, xs: &[[T; N]], c: usize) -> V<S, T> {
    let n = T::lanes::<S>();
    let mut buf = [T::default(); MAX_LANES];
    for (b, x) in buf[..n].iter_mut().zip(xs) {
        *b = x[c];
    }
    V::wrap(s, T::load(s, &buf[..n]))
}

/// Every register of a record: transposed in registers, or gathered.
#[inline(always)]
fn gather_all<S: Simd, T: Lanes, const N: usize>(s: S, xs: &[[T; N]]) -> [V<S, T>; N] {
    if let Some(r) = transpose::load::<S, T, N>(s, xs.as_flattened()) {
        return r;
    }
    let mut r = [V::k(s, 0.0); N];
    for (c, v) in r.iter_mut().enumerate() {
        *v = gather(s, xs, c);
    }
    r
}

/// Every register of a record written to `out`'s records: transposed in registers, or
/// scattered.
#[inline(always)]
fn scatter_all<S: Simd, T: Lanes, const N: usize>(s: S, r: [V<S, T>; N], out: &mut [[T; N]]) {
    if transpose::store::<S, T, N>(s, r, out.as_flattened_mut()) {
        return;
    }
    let n = T::lanes::<S>();
    let mut buf = [[T::default(); MAX_LANES]; N];
    for (b, v) in buf.iter_mut().zip(r) {
        T::store(s, v.reg(), &mut b[..n]);
    }
    for (l, o) in out.iter_mut().enumerate() {
        for (c, b) in buf.iter().enumerate() {
            o[c] = b[l];
        }
    }
}

/// The same record in every lane.
#[inline(always)]
fn splat_all<S: Simd, T: Lanes, const N: usize>(s: S, x: [T; N]) -> [V<S, T>; N] {
    let mut r = [V::k(s, 0.0); N];
    for (v, c) in r.iter_mut().zip(x) {
        *v = V::splat(s, c);
    }
    r
}

impl<T: Lanes> Elem<T> for T {
    type R<S: Simd> = V<S, T>;
    #[inline(always)]
    fn splat<S: Simd>(s: S, x: T) -> V<S, T> {
        V::splat(s, x)
    }
    #[inline(always)]
    fn load<S: Simd>(s: S, xs: &[T]) -> V<S, T> {
        V::wrap(s, T::load(s, xs))
    }
    #[inline(always)]
    fn store<S: Simd>(s: S, r: V<S, T>, out: &mut [T]) {
        T::store(s, r.reg(), out)
    }
}

/// Records of `N` fields: quaternions and vectors.
macro_rules! record {
    ($n:literal) => {
        impl<T: Lanes> Elem<T> for [T; $n] {
            type R<S: Simd> = [V<S, T>; $n];
            #[inline(always)]
            fn splat<S: Simd>(s: S, x: [T; $n]) -> [V<S, T>; $n] {
                splat_all(s, x)
            }
            #[inline(always)]
            fn load<S: Simd>(s: S, xs: &[[T; $n]]) -> [V<S, T>; $n] {
                gather_all(s, xs)
            }
            #[inline(always)]
            fn store<S: Simd>(s: S, r: [V<S, T>; $n], out: &mut [[T; $n]]) {
                scatter_all(s, r, out)
            }
        }
    };
}
record!(3);
record!(4);
record!(6);
record!(7);

/// A 3×3 matrix as its 9 entries, row by row.
#[inline(always)]
fn rows<S: Simd, T: Lanes>(f: [V<S, T>; 9]) -> [[V<S, T>; 3]; 3] {
    [[f[0], f[1], f[2]], [f[3], f[4], f[5]], [f[6], f[7], f[8]]]
}

/// The 9 entries of a 3×3 matrix, row by row.
#[inline(always)]
fn entries<S: Simd, T: Lanes>(m: [[V<S, T>; 3]; 3]) -> [V<S, T>; 9] {
    [m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]]
}

impl<T: Lanes> Elem<T> for Matrix3<T> {
    type R<S: Simd> = [[V<S, T>; 3]; 3];
    #[inline(always)]
    fn splat<S: Simd>(s: S, x: Matrix3<T>) -> [[V<S, T>; 3]; 3] {
        let mut e = [T::default(); 9];
        e.copy_from_slice(x.as_flattened());
        rows(splat_all(s, e))
    }
    #[inline(always)]
    fn load<S: Simd>(s: S, xs: &[Matrix3<T>]) -> [[V<S, T>; 3]; 3] {
        if let Some(r) = transpose::load::<S, T, 9>(s, xs.as_flattened().as_flattened()) {
            return rows(r);
        }
        let n = T::lanes::<S>();
        let mut r = [V::k(s, 0.0); 9];
        for (k, v) in r.iter_mut().enumerate() {
            let mut buf = [T::default(); MAX_LANES];
            for (b, m) in buf[..n].iter_mut().zip(xs) {
                *b = m[k / 3][k % 3];
            }
            *v = V::wrap(s, T::load(s, &buf[..n]));
        }
        rows(r)
    }
    #[inline(always)]
    fn store<S: Simd>(s: S, r: [[V<S, T>; 3]; 3], out: &mut [Matrix3<T>]) {
        if transpose::store::<S, T, 9>(s, entries(r), out.as_flattened_mut().as_flattened_mut()) {
            return;
        }
        let n = T::lanes::<S>();
        let mut buf = [[T::default(); MAX_LANES]; 9];
        for (b, v) in buf.iter_mut().zip(entries(r)) {
            T::store(s, v.reg(), &mut b[..n]);
        }
        for (l, o) in out.iter_mut().enumerate() {
            for (k, b) in buf.iter().enumerate() {
                o[k / 3][k % 3] = b[l];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::{Isa, Level};
    use pulp::WithSimd;

    /// Record `j`'s field `c`: distinct values, exact in `f32`.
    fn value<T: Lanes>(j: usize, c: usize) -> T {
        T::from_f64((j * 16 + c) as f64 + 0.25)
    }

    /// `lanes` records of `N` fields loaded and stored back as [`Elem`]'s records are,
    /// at one instruction set: field `c`'s lane `j` is record `j`'s field `c`, and the records
    /// come back as they were.
    struct RoundTrip<T, const N: usize>(core::marker::PhantomData<T>);

    impl<T: Lanes + core::fmt::Debug, const N: usize> WithSimd for RoundTrip<T, N> {
        type Output = ();
        #[inline(always)]
        fn with_simd<S: Simd>(self, s: S) {
            let l = T::lanes::<S>();
            let recs: Vec<[T; N]> = (0..l).map(|j| core::array::from_fn(|c| value(j, c))).collect();
            let fields = gather_all::<S, T, N>(s, &recs);
            for (c, f) in fields.iter().enumerate() {
                let mut lanes = [T::default(); MAX_LANES];
                T::store(s, f.reg(), &mut lanes[..l]);
                for (j, x) in lanes[..l].iter().enumerate() {
                    assert_eq!(*x, value::<T>(j, c), "{N} fields, {l} lanes: field {c}, lane {j}");
                }
            }
            let mut back = vec![[T::default(); N]; l];
            scatter_all::<S, T, N>(s, fields, &mut back);
            assert_eq!(back, recs, "{N} fields, {l} lanes: stored back");
        }
    }

    /// As [`RoundTrip`], for 3×3 matrices (entry `(r, c)` as field `3r + c`).
    struct MatrixRoundTrip<T>(core::marker::PhantomData<T>);

    impl<T: Lanes + core::fmt::Debug> WithSimd for MatrixRoundTrip<T> {
        type Output = ();
        #[inline(always)]
        fn with_simd<S: Simd>(self, s: S) {
            let l = T::lanes::<S>();
            let recs: Vec<Matrix3<T>> = (0..l).map(|j| core::array::from_fn(|r| core::array::from_fn(|c| value(j, 3 * r + c)))).collect();
            let m = <Matrix3<T> as Elem<T>>::load(s, &recs);
            for (k, f) in entries(m).iter().enumerate() {
                let mut lanes = [T::default(); MAX_LANES];
                T::store(s, f.reg(), &mut lanes[..l]);
                for (j, x) in lanes[..l].iter().enumerate() {
                    assert_eq!(*x, value::<T>(j, k), "matrices, {l} lanes: entry {k}, lane {j}");
                }
            }
            let mut back = vec![Matrix3::<T>::default(); l];
            <Matrix3<T> as Elem<T>>::store(s, m, &mut back);
            assert_eq!(back, recs, "matrices, {l} lanes: stored back");
        }
    }

    fn round_trips<T: Lanes + core::fmt::Debug>(isa: Isa) {
        isa.dispatch(RoundTrip::<T, 1>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 2>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 3>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 4>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 6>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 7>(core::marker::PhantomData));
        isa.dispatch(RoundTrip::<T, 9>(core::marker::PhantomData));
        isa.dispatch(MatrixRoundTrip::<T>(core::marker::PhantomData));
    }

    /// Every record shape, `f32` and `f64`, at every instruction set this CPU has (the
    /// transposes on AVX-512 and AVX2, the gathers elsewhere): lane `j` holds record `j`.
    #[test]
    fn records_load_and_store_lane_by_lane() {
        let isas: Vec<Isa> = [Level::Avx2, Level::Avx512, Level::Neon].into_iter().filter_map(Isa::of).collect();
        assert!(!isas.is_empty() || Level::detected() == Level::Scalar, "a SIMD level is detected but cannot be entered");
        for isa in isas {
            round_trips::<f64>(isa);
            round_trips::<f32>(isa);
        }
    }
}
