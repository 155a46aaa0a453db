//! Registers of `f32` or `f64` lanes, generic over the float type and the instruction set.
//!
//! [`Lanes`] maps a float type to pulp's register types for one instruction set `S`
//! (`f64s`/`m64s` or `f32s`/`m32s`); [`V`] and [`M`] wrap a register and a lane mask with
//! the arithmetic operators, so the kernels read like their scalar formulas. Every method
//! is `#[inline(always)]`: it is compiled inside the `#[target_feature]` function that
//! pulp's dispatch enters, where it becomes one instruction (or a few).

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};
use pulp::Simd;

/// Lanes of one float type: `f32` and `f64` (sealed; a supertrait of [`crate::Real`]).
pub trait Lanes: Copy + Default + PartialOrd + Send + Sync + 'static {
    /// A register of this float type for the instruction set `S` (plain data: the record
    /// transposes reinterpret it as the intrinsics' register type).
    type Reg<S: Simd>: Copy + Send + Sync + pulp::bytemuck::Pod;
    /// A lane mask of the same width.
    type Mask<S: Simd>: Copy;
    /// The number of lanes of `S`'s register.
    fn lanes<S: Simd>() -> usize;
    /// Converts an `f64` constant (rounding to nearest for `f32`).
    fn from_f64(x: f64) -> Self;
    fn splat<S: Simd>(s: S, x: Self) -> Self::Reg<S>;
    fn add<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    fn sub<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    fn mul<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    fn div<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    /// `a b + c`, fused (one rounding).
    fn mul_add<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>, c: Self::Reg<S>) -> Self::Reg<S>;
    /// `c − a b`, fused.
    fn neg_mul_add<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>, c: Self::Reg<S>) -> Self::Reg<S>;
    fn min<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    fn max<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    /// The correctly rounded square root.
    fn sqrt<S: Simd>(s: S, a: Self::Reg<S>) -> Self::Reg<S>;
    fn abs<S: Simd>(s: S, a: Self::Reg<S>) -> Self::Reg<S>;
    /// `a` with the sign bit flipped where `sign` has it set (`a · sign(sign)` for `|sign| > 0`).
    fn xor_sign<S: Simd>(s: S, a: Self::Reg<S>, sign: Self::Reg<S>) -> Self::Reg<S>;
    fn cmp_lt<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Mask<S>;
    fn cmp_le<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Mask<S>;
    fn cmp_eq<S: Simd>(s: S, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Mask<S>;
    /// `m ? a : b`, lane by lane.
    fn select<S: Simd>(s: S, m: Self::Mask<S>, a: Self::Reg<S>, b: Self::Reg<S>) -> Self::Reg<S>;
    fn and<S: Simd>(s: S, a: Self::Mask<S>, b: Self::Mask<S>) -> Self::Mask<S>;
    fn or<S: Simd>(s: S, a: Self::Mask<S>, b: Self::Mask<S>) -> Self::Mask<S>;
    fn not<S: Simd>(s: S, a: Self::Mask<S>) -> Self::Mask<S>;
    /// The index of the first true lane, or the lane count if none is.
    fn first_true<S: Simd>(s: S, m: Self::Mask<S>) -> usize;
    /// A register from exactly [`lanes`](Self::lanes) values.
    fn load<S: Simd>(s: S, xs: &[Self]) -> Self::Reg<S>;
    /// A register to exactly [`lanes`](Self::lanes) values.
    fn store<S: Simd>(s: S, r: Self::Reg<S>, out: &mut [Self]);
    /// A register from at most [`lanes`](Self::lanes) values (the lanes beyond them 0).
    fn load_partial<S: Simd>(s: S, xs: &[Self]) -> Self::Reg<S>;
    /// The first `out.len()` (at most [`lanes`](Self::lanes)) lanes of a register.
    fn store_partial<S: Simd>(s: S, r: Self::Reg<S>, out: &mut [Self]);
}

macro_rules! lanes_impl {
    ($t:ty, $reg:ident, $mask:ident, $lanes:ident, $u:ident, $sign:expr,
     $splat:ident, $add:ident, $sub:ident, $mul:ident, $div:ident, $fma:ident, $nfma:ident, $min:ident, $max:ident,
     $sqrt:ident, $abs:ident, $lt:ident, $le:ident, $eq:ident, $select:ident, $and:ident, $or:ident,
     $not:ident, $mand:ident, $first:ident, $as_simd:ident, $as_mut_simd:ident, $to_u:ident, $from_u:ident, $uxor:ident, $usplat:ident,
     $pload:ident, $pstore:ident) => {
        impl Lanes for $t {
            type Reg<S: Simd> = S::$reg;
            type Mask<S: Simd> = S::$mask;
            #[inline(always)]
            fn lanes<S: Simd>() -> usize {
                S::$lanes
            }
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn splat<S: Simd>(s: S, x: Self) -> S::$reg {
                s.$splat(x)
            }
            #[inline(always)]
            fn add<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$add(a, b)
            }
            #[inline(always)]
            fn sub<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$sub(a, b)
            }
            #[inline(always)]
            fn mul<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$mul(a, b)
            }
            #[inline(always)]
            fn div<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$div(a, b)
            }
            #[inline(always)]
            fn mul_add<S: Simd>(s: S, a: S::$reg, b: S::$reg, c: S::$reg) -> S::$reg {
                s.$fma(a, b, c)
            }
            #[inline(always)]
            fn neg_mul_add<S: Simd>(s: S, a: S::$reg, b: S::$reg, c: S::$reg) -> S::$reg {
                s.$nfma(a, b, c)
            }
            #[inline(always)]
            fn min<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$min(a, b)
            }
            #[inline(always)]
            fn max<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$max(a, b)
            }
            #[inline(always)]
            fn sqrt<S: Simd>(s: S, a: S::$reg) -> S::$reg {
                s.$sqrt(a)
            }
            #[inline(always)]
            fn abs<S: Simd>(s: S, a: S::$reg) -> S::$reg {
                s.$abs(a)
            }
            #[inline(always)]
            fn xor_sign<S: Simd>(s: S, a: S::$reg, sign: S::$reg) -> S::$reg {
                let bits = s.$and(s.$to_u(sign), s.$usplat($sign));
                s.$from_u(s.$uxor(s.$to_u(a), bits))
            }
            #[inline(always)]
            fn cmp_lt<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$mask {
                s.$lt(a, b)
            }
            #[inline(always)]
            fn cmp_le<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$mask {
                s.$le(a, b)
            }
            #[inline(always)]
            fn cmp_eq<S: Simd>(s: S, a: S::$reg, b: S::$reg) -> S::$mask {
                s.$eq(a, b)
            }
            #[inline(always)]
            fn select<S: Simd>(s: S, m: S::$mask, a: S::$reg, b: S::$reg) -> S::$reg {
                s.$select(m, a, b)
            }
            #[inline(always)]
            fn and<S: Simd>(s: S, a: S::$mask, b: S::$mask) -> S::$mask {
                s.$mand(a, b)
            }
            #[inline(always)]
            fn or<S: Simd>(s: S, a: S::$mask, b: S::$mask) -> S::$mask {
                s.$or(a, b)
            }
            #[inline(always)]
            fn not<S: Simd>(s: S, a: S::$mask) -> S::$mask {
                s.$not(a)
            }
            #[inline(always)]
            fn first_true<S: Simd>(s: S, m: S::$mask) -> usize {
                s.$first(m)
            }
            #[inline(always)]
            fn load<S: Simd>(_: S, xs: &[Self]) -> S::$reg {
                S::$as_simd(xs).0[0]
            }
            #[inline(always)]
            fn store<S: Simd>(_: S, r: S::$reg, out: &mut [Self]) {
                S::$as_mut_simd(out).0[0] = r;
            }
            #[inline(always)]
            fn load_partial<S: Simd>(s: S, xs: &[Self]) -> S::$reg {
                s.$pload(xs)
            }
            #[inline(always)]
            fn store_partial<S: Simd>(s: S, r: S::$reg, out: &mut [Self]) {
                s.$pstore(out, r)
            }
        }
    };
}

lanes_impl!(f64, f64s, m64s, F64_LANES, u64s, 1u64 << 63,
    splat_f64s, add_f64s, sub_f64s, mul_f64s, div_f64s, mul_add_e_f64s, negate_mul_add_e_f64s, min_f64s, max_f64s,
    sqrt_f64s, abs_f64s, less_than_f64s, less_than_or_equal_f64s, equal_f64s, select_f64s, and_u64s, or_m64s,
    not_m64s, and_m64s, first_true_m64s, as_simd_f64s, as_mut_simd_f64s,
    transmute_u64s_f64s, transmute_f64s_u64s, xor_u64s, splat_u64s, partial_load_f64s, partial_store_f64s);
lanes_impl!(f32, f32s, m32s, F32_LANES, u32s, 1u32 << 31,
    splat_f32s, add_f32s, sub_f32s, mul_f32s, div_f32s, mul_add_e_f32s, negate_mul_add_e_f32s, min_f32s, max_f32s,
    sqrt_f32s, abs_f32s, less_than_f32s, less_than_or_equal_f32s, equal_f32s, select_f32s, and_u32s, or_m32s,
    not_m32s, and_m32s, first_true_m32s, as_simd_f32s, as_mut_simd_f32s,
    transmute_u32s_f32s, transmute_f32s_u32s, xor_u32s, splat_u32s, partial_load_f32s, partial_store_f32s);

/// A register of `T` lanes for the instruction set `S`, with the arithmetic operators.
pub struct V<S: Simd, T: Lanes> {
    s: S,
    r: T::Reg<S>,
}

impl<S: Simd, T: Lanes> Clone for V<S, T> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S: Simd, T: Lanes> Copy for V<S, T> {}

/// A lane mask (the result of a comparison).
pub struct M<S: Simd, T: Lanes> {
    s: S,
    m: T::Mask<S>,
}

impl<S: Simd, T: Lanes> Clone for M<S, T> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S: Simd, T: Lanes> Copy for M<S, T> {}

impl<S: Simd, T: Lanes> V<S, T> {
    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(s: S, x: T) -> Self {
        V { s, r: T::splat(s, x) }
    }

    /// Every lane the `f64` constant `x` (rounded to `T`).
    #[inline(always)]
    pub fn k(s: S, x: f64) -> Self {
        Self::splat(s, T::from_f64(x))
    }

    /// The same constant as `self`'s lanes' type, for the same instruction set.
    #[inline(always)]
    pub fn lit(self, x: f64) -> Self {
        Self::k(self.s, x)
    }

    #[inline(always)]
    pub(crate) fn wrap(s: S, r: T::Reg<S>) -> Self {
        V { s, r }
    }

    #[inline(always)]
    pub(crate) fn reg(self) -> T::Reg<S> {
        self.r
    }

    /// The instruction set.
    #[inline(always)]
    pub fn simd(self) -> S {
        self.s
    }

    /// `self · b + c`, fused.
    #[inline(always)]
    pub fn mul_add(self, b: Self, c: Self) -> Self {
        V { s: self.s, r: T::mul_add(self.s, self.r, b.r, c.r) }
    }

    #[inline(always)]
    pub fn sqrt(self) -> Self {
        V { s: self.s, r: T::sqrt(self.s, self.r) }
    }

    #[inline(always)]
    pub fn abs(self) -> Self {
        V { s: self.s, r: T::abs(self.s, self.r) }
    }

    #[inline(always)]
    pub fn min(self, b: Self) -> Self {
        V { s: self.s, r: T::min(self.s, self.r, b.r) }
    }

    #[inline(always)]
    pub fn max(self, b: Self) -> Self {
        V { s: self.s, r: T::max(self.s, self.r, b.r) }
    }

    /// `|self|` with the sign of `sign` (`copysign`).
    #[inline(always)]
    pub fn copysign(self, sign: Self) -> Self {
        self.abs().xor_sign(sign)
    }

    /// `self` with its sign flipped in the lanes where `sign` is negative (or `−0`).
    #[inline(always)]
    pub fn xor_sign(self, sign: Self) -> Self {
        V { s: self.s, r: T::xor_sign(self.s, self.r, sign.r) }
    }

    #[inline(always)]
    pub fn lt(self, b: Self) -> M<S, T> {
        M { s: self.s, m: T::cmp_lt(self.s, self.r, b.r) }
    }

    #[inline(always)]
    pub fn le(self, b: Self) -> M<S, T> {
        M { s: self.s, m: T::cmp_le(self.s, self.r, b.r) }
    }

    #[inline(always)]
    pub fn gt(self, b: Self) -> M<S, T> {
        b.lt(self)
    }

    #[inline(always)]
    pub fn eq(self, b: Self) -> M<S, T> {
        M { s: self.s, m: T::cmp_eq(self.s, self.r, b.r) }
    }

    /// Lanes that are neither infinite nor NaN: `|x| ≤ MAX` (false for NaN).
    #[inline(always)]
    pub fn is_finite(self) -> M<S, T>
    where
        T: num_traits::Float,
    {
        self.abs().le(Self::splat(self.s, T::max_value()))
    }
}

impl<S: Simd, T: Lanes> M<S, T> {
    /// `self ? a : b`, lane by lane.
    #[inline(always)]
    pub fn select(self, a: V<S, T>, b: V<S, T>) -> V<S, T> {
        V { s: self.s, r: T::select(self.s, self.m, a.r, b.r) }
    }

    /// Every lane true.
    #[inline(always)]
    pub fn all(self) -> bool {
        T::first_true(self.s, T::not(self.s, self.m)) >= T::lanes::<S>()
    }

    /// Whether lane `i` is true (a slow path: for the rare lanes a kernel hands back).
    #[inline]
    pub fn lane(self, i: usize) -> bool {
        let mut out = [T::default(); 16];
        let n = T::lanes::<S>();
        T::store(self.s, T::select(self.s, self.m, T::splat(self.s, T::from_f64(1.0)), T::splat(self.s, T::from_f64(0.0))), &mut out[..n]);
        out[i] != T::from_f64(0.0)
    }

    /// Every lane true.
    #[inline(always)]
    pub fn yes(s: S) -> Self {
        let z = T::splat(s, T::from_f64(0.0));
        M { s, m: T::cmp_eq(s, z, z) }
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident) => {
        impl<S: Simd, T: Lanes> $tr for V<S, T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, b: Self) -> Self {
                V { s: self.s, r: T::$f(self.s, self.r, b.r) }
            }
        }
    };
}
binop!(Add, add);
binop!(Sub, sub);
binop!(Mul, mul);
binop!(Div, div);

impl<S: Simd, T: Lanes> Neg for V<S, T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let m = V::k(self.s, -0.0);
        self.xor_sign(m)
    }
}

impl<S: Simd, T: Lanes> BitAnd for M<S, T> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, b: Self) -> Self {
        M { s: self.s, m: T::and(self.s, self.m, b.m) }
    }
}

impl<S: Simd, T: Lanes> BitOr for M<S, T> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, b: Self) -> Self {
        M { s: self.s, m: T::or(self.s, self.m, b.m) }
    }
}

impl<S: Simd, T: Lanes> Not for M<S, T> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        M { s: self.s, m: T::not(self.s, self.m) }
    }
}

/// `v · f`, componentwise (a loop, not a closure: closures are compiled without the target
/// features of the function that calls them, so a vector operation inside one is a call).
#[inline(always)]
pub fn scale<S: Simd, T: Lanes, const N: usize>(mut v: [V<S, T>; N], f: V<S, T>) -> [V<S, T>; N] {
    for c in v.iter_mut() {
        *c = *c * f;
    }
    v
}

/// `v / d`, componentwise.
#[inline(always)]
pub fn divide<S: Simd, T: Lanes, const N: usize>(mut v: [V<S, T>; N], d: V<S, T>) -> [V<S, T>; N] {
    for c in v.iter_mut() {
        *c = *c / d;
    }
    v
}

/// `v` with every component's sign flipped where `sign` is negative (or `−0`).
#[inline(always)]
pub fn xor_signs<S: Simd, T: Lanes, const N: usize>(mut v: [V<S, T>; N], sign: V<S, T>) -> [V<S, T>; N] {
    for c in v.iter_mut() {
        *c = c.xor_sign(sign);
    }
    v
}

/// `a − b`, componentwise.
#[inline(always)]
pub fn minus<S: Simd, T: Lanes, const N: usize>(mut a: [V<S, T>; N], b: [V<S, T>; N]) -> [V<S, T>; N] {
    for (x, y) in a.iter_mut().zip(b) {
        *x = *x - y;
    }
    a
}

/// `a + b`, componentwise.
#[inline(always)]
pub fn plus<S: Simd, T: Lanes, const N: usize>(mut a: [V<S, T>; N], b: [V<S, T>; N]) -> [V<S, T>; N] {
    for (x, y) in a.iter_mut().zip(b) {
        *x = *x + y;
    }
    a
}

/// `Σ vᵢ²`, summed left to right.
#[inline(always)]
pub fn sum_squares<S: Simd, T: Lanes, const N: usize>(v: [V<S, T>; N]) -> V<S, T> {
    let mut s = v[0] * v[0];
    for c in &v[1..] {
        s = s + *c * *c;
    }
    s
}

/// `max |vᵢ|`.
#[inline(always)]
pub fn max_abs<S: Simd, T: Lanes, const N: usize>(v: [V<S, T>; N]) -> V<S, T> {
    let mut m = v[0].abs();
    for c in &v[1..] {
        m = m.max(c.abs());
    }
    m
}

/// `Σ vᵢ`, left to right.
#[inline(always)]
pub fn sum<S: Simd, T: Lanes, const N: usize>(v: [V<S, T>; N]) -> V<S, T> {
    let mut s = v[0];
    for c in &v[1..] {
        s = s + *c;
    }
    s
}
