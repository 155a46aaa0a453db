//! In-register transposes between `lanes` records of `N` fields in memory (array of
//! structures) and `N` registers, one per field (lane `j` holding record `j`), for pulp's
//! x86-64 instruction sets: AVX-512 (`V4`) and AVX2 (`V3`). Other instruction sets (and the
//! shapes below that have no transpose) return `None`, and [`super::layout`] gathers field
//! by field.
//!
//! A transpose is a sequence of steps between [`Layout`]s; each output register of a step
//! is assembled from the input registers holding its lanes by word permutes with constant
//! index vectors, computed at compile time per record shape ([`Plan`]). Registers are
//! permuted as 32-bit words (an `f64` lane is two words), so one plan serves `f32` and `f64`:
//!
//! * AVX-512: output `o`'s sources `s₀ < s₁ < … < s_{k−1}` are merged by `k − 1` two-register
//!   permutes (`vpermt2ps`): `acc = perm(R_{s₀}, R_{s₁})`, then `acc = perm(acc, R_{sᵢ})`
//!   keeping the lanes already placed.
//! * AVX2: each source is permuted into place (`vpermps`) and blended into the output
//!   (`vblendvps`) by a constant mask (LLVM turns these into unpacks, blends and lane
//!   permutes).
//!
//! The steps per shape (permutes per `lanes` records, AVX-512, loading; storing the same):
//!
//! * 4 fields (quaternions): memory order → [`Layout::Pairs`] → fields, two permutes a
//!   register: 8 (one step would take 12).
//! * 1, 2, 3 fields, and `f32` records of 6, 7, 9 fields: memory order → fields in one step
//!   (3 fields: 6).
//! * `f64` records of 6, 7, 9 fields (8 lanes): each record's first 8 fields loaded as one
//!   register (a masked partial load at the end of the buffer), the 8 × 8 block transposed
//!   in 3 steps of [`Layout::Swapped`] (24); a 9th field by a 7-permute chain. (One step
//!   would take 6 permutes a field for 7 fields, 7 for 9, and measured slower than the
//!   element-wise gather: `batch::from_matrix` 8.2 → 10.2 ns an element, L1-resident.)
//!
//! The transposes only move data: results are bit for bit those of the element-wise gather
//! (`layout`'s tests check every shape at every level lane by lane). Everything is safe code:
//! pulp's `V3`/`V4` tokens (found by a type test on `S`, resolved at compile time) carry safe
//! wrappers of the intrinsics, and registers are converted to the intrinsics' types by
//! `bytemuck` casts of equal sizes.

// The plans serve the x86-64 instruction sets only: elsewhere `load` and `store` decline.
#![cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]

use super::lanes::{Lanes, V};
use pulp::Simd;

/// The most fields a plan serves (3×3 matrices).
pub const MAX_FIELDS: usize = 9;

/// 32-bit words per register: AVX-512.
const WORDS_512: usize = 16;
/// 32-bit words per register: AVX2.
const WORDS_256: usize = 8;

/// One input register of an output register: which, where each of its word lanes goes.
#[derive(Clone, Copy)]
struct Source {
    /// The input register.
    reg: usize,
    /// For each output word lane this source supplies, the source word lane (0 elsewhere).
    idx: [i32; WORDS_512],
    /// The output word lanes this source supplies: all bits set there, 0 elsewhere (a
    /// blend mask).
    mask: [i32; WORDS_512],
}

const NO_SOURCE: Source = Source { reg: 0, idx: [0; WORDS_512], mask: [0; WORDS_512] };

/// How `N` output registers of `words` 32-bit words are assembled from `N` input registers.
#[derive(Clone, Copy)]
struct Plan {
    /// Output `o`'s sources, in increasing register order: `sources[o][..count[o]]`.
    sources: [[Source; MAX_FIELDS]; MAX_FIELDS],
    count: [usize; MAX_FIELDS],
    /// AVX-512 two-register permute indices, one per merge step (`count[o] − 1` of them;
    /// one single-register index when `count[o] = 1`): word `w` of the result is word
    /// `idx % 16` of the first operand (`idx < 16`) or of the second.
    merge: [[[i32; WORDS_512]; MAX_FIELDS]; MAX_FIELDS],
}

/// An arrangement of `lanes` records of `n` fields in `n` registers.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Layout {
    /// As in memory: register `k`'s lane `i` is flat value `k · lanes + i`.
    Records,
    /// One register per field: register `c`'s lane `j` is record `j`'s field `c`.
    Fields,
    /// Four fields, halfway (the middle of a two-step 4 × 4 transpose): register `2a + e`
    /// holds fields `e` (low half) and `e + 2` (high half) of records `a·h .. a·h + h`,
    /// `h = lanes/2`.
    Pairs,
    /// A square block (`n = lanes`, a power of 2) after `t` steps of the recursive transpose
    /// from rows (register `r` holding record `r`'s fields `0 .. lanes`, `t = 0`) to
    /// [`Layout::Fields`] (`t = log₂ lanes`): record `r`'s field `f` sits in register
    /// `(r & !m) | (f & m)`, lane `(f & !m) | (r & m)`, `m = 2ᵗ − 1`. Each step exchanges one
    /// bit between register and lane: every output register has two sources.
    Swapped(u32),
}

impl Layout {
    /// The record and field in register `o`, lane `j`.
    const fn holds(self, n: usize, lanes: usize, o: usize, j: usize) -> (usize, usize) {
        let h = lanes / 2;
        match self {
            Layout::Records => ((o * lanes + j) / n, (o * lanes + j) % n),
            Layout::Fields => (j, o),
            Layout::Pairs => ((o / 2) * h + j % h, o % 2 + 2 * (j / h)),
            Layout::Swapped(t) => {
                let m = (1 << t) - 1;
                ((o & !m) | (j & m), (j & !m) | (o & m))
            }
        }
    }

    /// The register and lane of record `r`'s field `f`.
    const fn position(self, n: usize, lanes: usize, r: usize, f: usize) -> (usize, usize) {
        let h = lanes / 2;
        match self {
            Layout::Records => ((r * n + f) / lanes, (r * n + f) % lanes),
            Layout::Fields => (f, r),
            Layout::Pairs => (2 * (r / h) + f % 2, (f / 2) * h + r % h),
            Layout::Swapped(t) => {
                let m = (1 << t) - 1;
                ((r & !m) | (f & m), (f & !m) | (r & m))
            }
        }
    }
}

impl Plan {
    /// The plan from layout `from` to layout `to` of `n` fields, `lanes` lanes of `w` words
    /// per register.
    const fn new(n: usize, lanes: usize, w: usize, from: Layout, to: Layout) -> Plan {
        let mut p = Plan { sources: [[NO_SOURCE; MAX_FIELDS]; MAX_FIELDS], count: [0; MAX_FIELDS], merge: [[[0; WORDS_512]; MAX_FIELDS]; MAX_FIELDS] };
        let mut o = 0;
        while o < n {
            // the sources of output `o`, in increasing register order
            let mut reg = 0;
            while reg < n {
                let mut src = NO_SOURCE;
                let mut used = false;
                let mut j = 0;
                while j < lanes {
                    let (rec, field) = to.holds(n, lanes, o, j);
                    let (r, lane) = from.position(n, lanes, rec, field);
                    if r == reg {
                        used = true;
                        let mut t = 0;
                        while t < w {
                            src.idx[j * w + t] = (lane * w + t) as i32;
                            src.mask[j * w + t] = -1;
                            t += 1;
                        }
                    }
                    j += 1;
                }
                if used {
                    src.reg = reg;
                    p.sources[o][p.count[o]] = src;
                    p.count[o] += 1;
                }
                reg += 1;
            }
            p.merge[o] = Self::merges(&p.sources[o], p.count[o], lanes * w);
            o += 1;
        }
        p
    }

    /// The AVX-512 merge indices of one output (see [`Plan::merge`]).
    const fn merges(s: &[Source; MAX_FIELDS], k: usize, words: usize) -> [[i32; WORDS_512]; MAX_FIELDS] {
        let mut m = [[0; WORDS_512]; MAX_FIELDS];
        let mut w = 0;
        while w < words {
            m[0][w] = if k < 2 || s[0].mask[w] != 0 { s[0].idx[w] } else { WORDS_512 as i32 + s[1].idx[w] };
            let mut i = 2;
            while i < k {
                m[i - 1][w] = if s[i].mask[w] != 0 { WORDS_512 as i32 + s[i].idx[w] } else { w as i32 };
                i += 1;
            }
            w += 1;
        }
        m
    }
}

/// The plans of records of `N` fields of `T`.
struct Plans<T, const N: usize>(core::marker::PhantomData<T>);

impl<T: Lanes, const N: usize> Plans<T, N> {
    /// 32-bit words per `T`.
    const W: usize = core::mem::size_of::<T>() / 4;
    const L512: usize = WORDS_512 / Self::W;
    const L256: usize = WORDS_256 / Self::W;
    /// Four fields on AVX-512 go through [`Layout::Pairs`]: two steps of one two-register
    /// permute per register (8 permutes, where one step takes 12).
    const TWO_STEPS: bool = N == 4;
    /// Whether AVX-512 transposes these records in one or two steps: not `f64` records of
    /// more than 4 fields, whose one-step chains measured slower than the gather (they go
    /// through rows instead: [`Plans::ROWS`]).
    const ON_512: bool = Self::W == 1 || N <= 4;
    /// `f64` records of 6, 7 or 9 fields on AVX-512 (8 lanes): each record's first 8 fields
    /// loaded as a row, the 8 × 8 block transposed in 3 steps of 8 permutes ([`ROWS_LOAD`]);
    /// a 9th field gathered apart ([`NINTH_LOAD`]).
    const ROWS: bool = Self::W == 2 && (N == 6 || N == 7 || N == 9);
    const LOAD_512: [Plan; 2] = Self::steps(Self::L512, Layout::Records, Layout::Fields);
    const STORE_512: [Plan; 2] = Self::steps(Self::L512, Layout::Fields, Layout::Records);
    const LOAD_256: [Plan; 2] = Self::steps(Self::L256, Layout::Records, Layout::Fields);
    const STORE_256: [Plan; 2] = Self::steps(Self::L256, Layout::Fields, Layout::Records);

    /// `from` → `to` in one step, or in two through [`Layout::Pairs`] (the second plan unused
    /// for one step).
    const fn steps(lanes: usize, from: Layout, to: Layout) -> [Plan; 2] {
        if Self::TWO_STEPS {
            [Plan::new(N, lanes, Self::W, from, Layout::Pairs), Plan::new(N, lanes, Self::W, Layout::Pairs, to)]
        } else {
            [Plan::new(N, lanes, Self::W, from, to), Plan::new(0, lanes, Self::W, from, to)]
        }
    }
}

/// An 8 × 8 block of `f64` from rows to columns (AVX-512), in 3 steps. (Plans are `const`,
/// never `static`: the compiler folds a constant's entries into the instructions, while a
/// static's were read and indexed at run time, `batch::rigid::compose` 6 → 40 ns an element.)
#[allow(clippy::large_const_arrays)]
const ROWS_LOAD: [Plan; 3] = [
    Plan::new(8, 8, 2, Layout::Swapped(0), Layout::Swapped(1)),
    Plan::new(8, 8, 2, Layout::Swapped(1), Layout::Swapped(2)),
    Plan::new(8, 8, 2, Layout::Swapped(2), Layout::Swapped(3)),
];
/// The 9th field of 8 `f64` records of 9 fields (output 8 of this plan: 7 permutes).
const NINTH_LOAD: Plan = Plan::new(9, 8, 2, Layout::Records, Layout::Fields);
/// The inverse of [`ROWS_LOAD`].
#[allow(clippy::large_const_arrays)]
const ROWS_STORE: [Plan; 3] = [
    Plan::new(8, 8, 2, Layout::Swapped(3), Layout::Swapped(2)),
    Plan::new(8, 8, 2, Layout::Swapped(2), Layout::Swapped(1)),
    Plan::new(8, 8, 2, Layout::Swapped(1), Layout::Swapped(0)),
];

/// `N` registers from the `lanes · N` values `flat` (`lanes` records of `N` fields), one per
/// field; `None` if `S` has no transpose here.
#[inline(always)]
pub fn load<S: Simd, T: Lanes, const N: usize>(s: S, flat: &[T]) -> Option<[V<S, T>; N]> {
    let l = T::lanes::<S>();
    if N > MAX_FIELDS || flat.len() != l * N {
        return None;
    }
    #[cfg(target_arch = "x86_64")]
    if let (Some(&v4), true) = ((&s as &dyn core::any::Any).downcast_ref::<pulp::x86::V4>(), Plans::<T, N>::ROWS) {
        return Some(load_rows(s, v4, flat));
    }
    let mut regs = [T::splat(s, T::default()); N];
    for (k, r) in regs.iter_mut().enumerate() {
        *r = T::load(s, &flat[k * l..(k + 1) * l]);
    }
    let out = permute::<S, T, N>(s, regs, &Plans::<T, N>::LOAD_512, &Plans::<T, N>::LOAD_256)?;
    let mut r = [V::k(s, 0.0); N];
    for (v, o) in r.iter_mut().zip(out) {
        *v = V::wrap(s, o);
    }
    Some(r)
}

/// Writes `N` field registers to the `lanes · N` values `flat` as `lanes` records; `false`
/// (nothing written) if `S` has no transpose here.
#[inline(always)]
pub fn store<S: Simd, T: Lanes, const N: usize>(s: S, fields: [V<S, T>; N], flat: &mut [T]) -> bool {
    let l = T::lanes::<S>();
    if N > MAX_FIELDS || flat.len() != l * N {
        return false;
    }
    #[cfg(target_arch = "x86_64")]
    if let (Some(&v4), true) = ((&s as &dyn core::any::Any).downcast_ref::<pulp::x86::V4>(), Plans::<T, N>::ROWS) {
        store_rows(s, v4, fields, flat);
        return true;
    }
    let mut regs = [T::splat(s, T::default()); N];
    for (r, v) in regs.iter_mut().zip(fields) {
        *r = v.reg();
    }
    let Some(out) = permute::<S, T, N>(s, regs, &Plans::<T, N>::STORE_512, &Plans::<T, N>::STORE_256) else {
        return false;
    };
    for (k, o) in out.into_iter().enumerate() {
        T::store(s, o, &mut flat[k * l..(k + 1) * l]);
    }
    true
}

/// [`load`] through rows: 8 records of 6, 7 or 9 fields (`f64`, AVX-512).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn load_rows<S: Simd, T: Lanes, const N: usize>(s: S, v4: pulp::x86::V4, flat: &[T]) -> [V<S, T>; N] {
    const L: usize = 8;
    let mut rows = [T::splat(s, T::default()); L];
    for (k, r) in rows.iter_mut().enumerate() {
        let (a, b) = (k * N, (k * N + L).min(flat.len()));
        *r = if b - a == L { T::load(s, &flat[a..b]) } else { T::load_partial(s, &flat[a..b]) };
    }
    for p in &ROWS_LOAD {
        rows = x86::permute_512(v4, rows, p);
    }
    let mut r = [V::k(s, 0.0); N];
    for (v, o) in r.iter_mut().zip(rows) {
        *v = V::wrap(s, o);
    }
    if N > L {
        let mut regs = [rows[0]; N];
        for (k, x) in regs.iter_mut().enumerate() {
            *x = T::load(s, &flat[k * L..(k + 1) * L]);
        }
        r[N - 1] = V::wrap(s, x86::one_512(v4, regs, &NINTH_LOAD, N - 1));
    }
    r
}

/// [`store`] through rows: 8 records of 6, 7 or 9 fields (`f64`, AVX-512), each row written
/// by a (masked) store of its first `min(N, 8)` lanes; a 9th field lane by lane.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn store_rows<S: Simd, T: Lanes, const N: usize>(s: S, v4: pulp::x86::V4, fields: [V<S, T>; N], flat: &mut [T]) {
    const L: usize = 8;
    let mut rows = [fields[0].reg(); L];
    for (r, v) in rows.iter_mut().zip(fields) {
        *r = v.reg();
    }
    for p in &ROWS_STORE {
        rows = x86::permute_512(v4, rows, p);
    }
    for (k, r) in rows.into_iter().enumerate() {
        if N >= L {
            T::store(s, r, &mut flat[k * N..k * N + L]);
        } else {
            T::store_partial(s, r, &mut flat[k * N..(k + 1) * N]);
        }
    }
    if N > L {
        let mut last = [T::default(); L];
        T::store(s, fields[N - 1].reg(), &mut last);
        for (k, x) in last.into_iter().enumerate() {
            flat[k * N + N - 1] = x;
        }
    }
}

/// `regs` rearranged by `p512` (AVX-512) or `p256` (AVX2); `None` for other instruction sets.
#[inline(always)]
#[allow(unused_variables)]
fn permute<S: Simd, T: Lanes, const N: usize>(s: S, regs: [T::Reg<S>; N], p512: &'static [Plan; 2], p256: &'static [Plan; 2]) -> Option<[T::Reg<S>; N]> {
    #[cfg(target_arch = "x86_64")]
    {
        let any: &dyn core::any::Any = &s;
        if let (Some(&v4), true) = (any.downcast_ref::<pulp::x86::V4>(), Plans::<T, N>::ON_512) {
            let once = x86::permute_512(v4, regs, &p512[0]);
            return Some(if Plans::<T, N>::TWO_STEPS { x86::permute_512(v4, once, &p512[1]) } else { once });
        }
        if let Some(&v3) = any.downcast_ref::<pulp::x86::V3>() {
            let once = x86::permute_256(v3, regs, &p256[0]);
            return Some(if Plans::<T, N>::TWO_STEPS { x86::permute_256(v3, once, &p256[1]) } else { once });
        }
    }
    None
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    //! (Loops and functions, not closures: a closure is compiled without the target features
    //! of its caller, so an intrinsic inside one becomes a call.)

    use super::{Plan, WORDS_256};
    use bytemuck::{cast, Pod};
    use core::arch::x86_64::{__m256, __m256i, __m512, __m512i};
    use pulp::x86::{V3, V4};

    /// The first 8 words of a plan's row, as an AVX2 register.
    #[inline(always)]
    fn low<R: Pod>(row: &[i32; 16]) -> R {
        let mut h = [0i32; WORDS_256];
        h.copy_from_slice(&row[..WORDS_256]);
        cast::<[i32; WORDS_256], R>(h)
    }

    /// `regs` rearranged by `p` with AVX-512 two-register word permutes (registers of 64 bytes).
    #[inline(always)]
    pub(super) fn permute_512<R: Pod, const N: usize>(s: V4, regs: [R; N], p: &Plan) -> [R; N] {
        let m = to_512(s, regs);
        let mut out = regs;
        for (o, slot) in out.iter_mut().enumerate() {
            *slot = cast::<__m512, R>(assemble_512(s, &m, p, o));
        }
        out
    }

    /// Output `o` alone of [`permute_512`].
    #[inline(always)]
    pub(super) fn one_512<R: Pod, const N: usize>(s: V4, regs: [R; N], p: &Plan, o: usize) -> R {
        cast::<__m512, R>(assemble_512(s, &to_512(s, regs), p, o))
    }

    #[inline(always)]
    fn to_512<R: Pod, const N: usize>(s: V4, regs: [R; N]) -> [__m512; N] {
        let mut m = [s.avx512f._mm512_setzero_ps(); N];
        for (x, r) in m.iter_mut().zip(regs) {
            *x = cast::<R, __m512>(r);
        }
        m
    }

    /// Output register `o` of plan `p` from the registers `m`.
    #[inline(always)]
    fn assemble_512<const N: usize>(s: V4, m: &[__m512; N], p: &Plan, o: usize) -> __m512 {
        let f = s.avx512f;
        let (src, k, idx) = (&p.sources[o], p.count[o], &p.merge[o]);
        let mut acc = if k < 2 {
            f._mm512_permutexvar_ps(cast::<[i32; 16], __m512i>(idx[0]), m[src[0].reg])
        } else {
            f._mm512_permutex2var_ps(m[src[0].reg], cast::<[i32; 16], __m512i>(idx[0]), m[src[1].reg])
        };
        for i in 2..k {
            acc = f._mm512_permutex2var_ps(acc, cast::<[i32; 16], __m512i>(idx[i - 1]), m[src[i].reg]);
        }
        acc
    }

    /// `regs` rearranged by `p` with AVX2 word permutes and blends (registers of 32 bytes).
    #[inline(always)]
    pub(super) fn permute_256<R: Pod, const N: usize>(s: V3, regs: [R; N], p: &Plan) -> [R; N] {
        let mut m = [s.avx._mm256_setzero_ps(); N];
        for (x, r) in m.iter_mut().zip(regs) {
            *x = cast::<R, __m256>(r);
        }
        let mut out = regs;
        for (o, slot) in out.iter_mut().enumerate() {
            let (src, k) = (&p.sources[o], p.count[o]);
            let mut acc = s.avx2._mm256_permutevar8x32_ps(m[src[0].reg], low::<__m256i>(&src[0].idx));
            for x in &src[1..k] {
                let placed = s.avx2._mm256_permutevar8x32_ps(m[x.reg], low::<__m256i>(&x.idx));
                acc = s.avx._mm256_blendv_ps(acc, placed, low::<__m256>(&x.mask));
            }
            *slot = cast::<__m256, R>(acc);
        }
        out
    }
}
