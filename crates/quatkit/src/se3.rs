//! The Lie group SE(3) of rigid motions and its algebra se(3) ≅ ℝ⁶: hat/vee, the exponential
//! and logarithm maps, the adjoints, the four Jacobians of `Exp`, and the ⊕/⊖ operators with
//! their Jacobians.
//!
//! ## Tangent order: `ξ = [ω, v]`
//! A tangent vector is `ξ = [ω, v]`, **rotation part first** (scipy's exponential-coordinate
//! order), with `ξ^ = [[ω^, v], [0, 0]]` ([`hat`]) and `T = Exp(ξ) = expm(ξ^)`. Every 6×6 matrix
//! here is in that order: rows and columns 0–2 act on `ω`, 3–5 on `v`. Sophus and manif order
//! their tangents `[v, ω]` (translation first, `τ = [ρ, θ]`); their matrices are ours with the
//! two 3×3 block rows and block columns swapped, `M_sophus = P M_quatkit P` with
//! `P = [[0, I], [I, 0]]` (and a tangent vector is `[ξ[3..6], ξ[0..3]]`).
//!
//! ## Formulas
//! With `θ = ‖ω‖`, `W = ω^`, `V = v^`, `R = Exp(ω)` ([`Rotation::from_rotvec`]) and
//! `J = J_l^{SO(3)}(ω)` ([`so3::left_jacobian`]):
//!
//! | | formula |
//! |---|---|
//! | [`exp`] | `Exp([ω, v]) = (R, J v)` |
//! | [`log`] | `Log(R, t) = [ω, J⁻¹ t]`, `ω = Log(R)` with `θ ≤ π` |
//! | [`adjoint`] | `Ad(T) = [[R, 0], [t^ R, R]]`, `Ad(T) ξ = vee(T ξ^ T⁻¹)` |
//! | [`ad`] | `ad(ξ) = [[W, 0], [V, W]]`, `ad(ξ) η = vee([ξ^, η^])` |
//! | [`left_jacobian`] | `J_l(ξ) = [[J, 0], [Q, J]]`, `Exp(ξ + δ) ≈ Exp(J_l δ) Exp(ξ)` |
//! | [`right_jacobian`] | `J_r(ξ) = J_l(−ξ)`, `Exp(ξ + δ) ≈ Exp(ξ) Exp(J_r δ)` |
//! | [`left_jacobian_inv`] | `J_l⁻¹ = [[J⁻¹, 0], [−J⁻¹ Q J⁻¹, J⁻¹]]` |
//! | [`right_jacobian_inv`] | `J_r⁻¹(ξ) = J_l⁻¹(−ξ)` |
//!
//! where `Q(ω, v) = ½ V + c₁ (WV + VW + WVW) + c₂ (W²V + VW² − 3 WVW) + c₃ (WVW² + W²VW)`,
//! `c₁ = (θ − sin θ)/θ³`, `c₂ = (θ² + 2 cos θ − 2)/(2θ⁴)`, `c₃ = (2θ − 3 sin θ + θ cos θ)/(2θ⁵)`
//! (Barfoot, *State Estimation for Robotics*, Cambridge University Press, 2017, chapter 7, the
//! SE(3) Jacobian and its block `Q`, with the block order changed to `[ω, v]`; Solà, Deray and
//! Atchuthan, *A micro Lie theory for state estimation in robotics*, arXiv:1812.01537, 2018,
//! the appendix on SE(3)). It is the
//! series `J_l(ξ) = Σₙ ad(ξ)ⁿ/(n + 1)!` summed in closed form, which is what the test vectors
//! are computed from (at 60 digits).
//!
//! ## Numerics
//! * `c₁` is the SO(3) coefficient `b` (Taylor series below `θ = 2`). `c₂` and `c₃` cancel
//!   catastrophically as `θ → 0` (and `c₃` still loses a factor ~9 at `θ = 2`): below `θ = 4`
//!   they are Taylor series in `θ²` (16 terms, the next below `10⁻²⁰` relative there), above it
//!   the closed forms. So `θ = 1e-300` and `θ = π − 1e-12` are both exact to rounding.
//! * Nothing is singular at `θ = π`: `J` is invertible up to `θ < 2π` (its inverse's
//!   coefficient `c(π) = 1/π²`). At `θ = 2πk` the inverses are singular: their entries are then
//!   huge, infinite or NaN, and the [batch forms](crate::batch::rigid) report
//!   [`Error::Overflow`].
//! * Above `θ = 65536` the Jacobians are formed from the unit axis (as in [`so3`]), so that no
//!   `θ³` overflows: every finite `ξ` gives finite `J_l`, `J_r`. Translations beyond `2^983`
//!   (`f64`; `2^87` for `f32`) are scaled by an exact power of two before the linear maps
//!   (`J v`, `J⁻¹ t`, `Q`), so no intermediate overflows and a result is `±∞` only where its
//!   true value is beyond the largest float.
//!
//! ## ⊕ and ⊖
//! [`plus`] and [`minus`] are manif's right and left ⊕/⊖ (Solà et al. 2018, the plus and minus
//! operators):
//! right: `T ⊕ ξ = T Exp(ξ)`, `T₁ ⊖ T₀ = Log(T₀⁻¹ T₁)`; left: `ξ ⊕ T = Exp(ξ) T`,
//! `T₁ ⊖ T₀ = Log(T₁ T₀⁻¹)`. Their Jacobians ([`plus_with_jacobians`],
//! [`minus_with_jacobians`]) are, as in manif, with respect to *right* (local) perturbations of
//! every group argument, `T ← T Exp(δ)`, and of the output.
//!
//! ```
//! use quatkit::{se3, RigidTransform};
//! let xi = [0.3f64, -0.2, 0.9, 1.0, 2.0, -0.5];
//! let t = se3::exp(xi)?;
//! let back = se3::log(t);
//! assert!((0..6).all(|i| (back[i] - xi[i]).abs() < 1e-15));
//! // Exp(ξ + δ) ≈ Exp(ξ) Exp(J_r δ)
//! let jr = se3::right_jacobian(xi);
//! let d = [1e-7, 0.0, 0.0, 0.0, 2e-7, 0.0];
//! let lhs = se3::exp(core::array::from_fn(|i| xi[i] + d[i]))?;
//! let rhs = t * se3::exp(se3::mat6_vec(jr, d))?;
//! assert!(lhs.approx_eq(rhs, 1e-13, 1e-13));
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::convert::matrix::Matrix3;
use crate::error::{check_finite, Error};
use crate::real::{ldexp, scaled_to_unit_exponent, vec3, Real};
use crate::rigid::RigidTransform;
use crate::so3::{self, mat_mul, mat_scale};
use crate::quaternion::Quaternion;
use crate::Rotation;
use core::str::FromStr;

/// A 4×4 matrix, row-major (homogeneous coordinates, acting on column vectors).
pub type Matrix4<T> = [[T; 4]; 4];

/// A 6×6 matrix, row-major, in the tangent order `[ω, v]`.
pub type Matrix6<T> = [[T; 6]; 6];

/// The value of ⊕ or ⊖ and its Jacobians with respect to its first and second argument
/// ([`plus_with_jacobians`], [`minus_with_jacobians`]).
pub type WithJacobians<V, T> = (V, Matrix6<T>, Matrix6<T>);

/// Taylor coefficients of `c₂(θ) = (θ² + 2 cos θ − 2)/(2θ⁴) = Σ (−1)ᵏ θ²ᵏ/(2k+4)!`.
const C2_SERIES: [f64; 16] = [
    0.041666666666666664,
    -0.001388888888888889,
    2.48015873015873e-05,
    -2.755731922398589e-07,
    2.08767569878681e-09,
    -1.1470745597729725e-11,
    4.779477332387385e-14,
    -1.5619206968586225e-16,
    4.110317623312165e-19,
    -8.896791392450574e-22,
    1.6117375710961184e-24,
    -2.4795962632247976e-27,
    3.279889237069838e-30,
    -3.7699876288159054e-33,
    3.8003907548547434e-36,
    -3.387157535521162e-39,
];

/// Taylor coefficients of `c₃(θ) = (2θ − 3 sin θ + θ cos θ)/(2θ⁵) = Σ (−1)ᵏ (k+1) θ²ᵏ/(2k+5)!`.
const C3_SERIES: [f64; 16] = [
    0.008333333333333333,
    -0.0003968253968253968,
    8.267195767195768e-06,
    -1.0020843354176688e-07,
    8.029521918410807e-10,
    -4.58829823909189e-12,
    1.9680200780418645e-14,
    -6.576508197299464e-17,
    1.7615646957052136e-19,
    -3.868170170630684e-22,
    7.091645312822921e-25,
    -1.1020427836554655e-27,
    1.4702951752382032e-30,
    -1.7025750581749252e-33,
    1.7274503431157927e-36,
    -1.5484148733811025e-39,
];

/// Below this angle `c₂` and `c₃` are Taylor series.
const SERIES_LIMIT: f64 = 4.0;

/// Above this angle the Jacobians are formed from the unit axis (no `θ³` is formed).
pub(crate) const LARGE: f64 = 65536.0;

#[inline]
fn horner<T: Real>(coefficients: &[f64], x: T) -> T {
    coefficients.iter().rev().fold(T::zero(), |acc, &c| acc * x + T::lit(c))
}

/// `c₂(θ) = (θ² + 2 cos θ − 2)/(2θ⁴)`.
#[inline]
fn coeff_c2<T: Real>(theta: T) -> T {
    if theta < T::lit(SERIES_LIMIT) {
        horner(&C2_SERIES, theta * theta)
    } else {
        let t2 = theta * theta;
        (t2 + T::lit(2.0) * theta.cos() - T::lit(2.0)) / (T::lit(2.0) * t2 * t2)
    }
}

/// `c₃(θ) = (2θ − 3 sin θ + θ cos θ)/(2θ⁵)`.
#[inline]
fn coeff_c3<T: Real>(theta: T) -> T {
    if theta < T::lit(SERIES_LIMIT) {
        horner(&C3_SERIES, theta * theta)
    } else {
        let t2 = theta * theta;
        (T::lit(2.0) * theta - T::lit(3.0) * theta.sin() + theta * theta.cos()) / (T::lit(2.0) * t2 * t2 * theta)
    }
}

/// The bound below which [`linear_scaled`] applies its map directly: `2^(max exponent − 40)`,
/// exactly (a product by a power of two), folded to a constant.
#[inline(always)]
pub(crate) fn linear_limit<T: Real>() -> T {
    T::max_value() * T::lit(9.094947017729282e-13)
}

/// `f(v)` for a linear map `f`, with `v` first scaled by an exact power of two when it is so
/// large (beyond `2^(max exponent − 40)`) that an intermediate of `f` could overflow: then
/// `f(v 2^-e) 2^e`, `±∞` only where the true value is beyond the largest float.
#[inline]
pub(crate) fn linear_scaled<T: Real, const N: usize>(v: [T; 3], f: impl Fn([T; 3]) -> [T; N]) -> [T; N] {
    let big = linear_limit::<T>();
    if v[0].abs() < big && v[1].abs() < big && v[2].abs() < big {
        return f(v);
    }
    match scaled_to_unit_exponent(v) {
        Some((s, e)) => f(s).map(|x| ldexp(x, e)),
        None => f(v),
    }
}

/// The 4×4 matrix `ξ^ = [[ω^, v], [0, 0]]` of `ξ = [ω, v]`.
///
/// ```
/// use quatkit::se3;
/// let m = se3::hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
/// assert_eq!(m[0], [0.0, -3.0, 2.0, 4.0]);
/// assert_eq!(m[3], [0.0; 4]);
/// ```
#[inline]
pub fn hat<T: Real>(xi: [T; 6]) -> Matrix4<T> {
    let w = so3::hat([xi[0], xi[1], xi[2]]);
    let z = T::zero();
    [
        [w[0][0], w[0][1], w[0][2], xi[3]],
        [w[1][0], w[1][1], w[1][2], xi[4]],
        [w[2][0], w[2][1], w[2][2], xi[5]],
        [z, z, z, z],
    ]
}

/// The inverse of [`hat`]: `[vee₃(m₀..₃,₀..₃), m₀₃, m₁₃, m₂₃]`, with the rotation part taken
/// from the skew-symmetric part of the upper-left block ([`so3::vee`]); the last row is
/// ignored. `vee(hat(ξ)) = ξ` exactly.
///
/// ```
/// use quatkit::se3;
/// let xi = [0.5, -1.0, 2.0, 3.0, 0.25, -4.0];
/// assert_eq!(se3::vee(se3::hat(xi)), xi);
/// ```
#[inline]
pub fn vee<T: Real>(m: Matrix4<T>) -> [T; 6] {
    let w = so3::vee([[m[0][0], m[0][1], m[0][2]], [m[1][0], m[1][1], m[1][2]], [m[2][0], m[2][1], m[2][2]]]);
    [w[0], w[1], w[2], m[0][3], m[1][3], m[2][3]]
}

/// The exponential map `Exp(ξ) = expm(ξ^) = (Exp(ω), J_l(ω) v)` (see the [module docs](self)):
/// the rigid transform of the exponential coordinates `ξ = [ω, v]`. Any finite `ξ` works;
/// the rotation is unit to 2 ulp.
///
/// # Errors
/// [`Error::NonFinite`] if `ξ` has NaN or ∞.
///
/// ```
/// use quatkit::se3;
/// // a pure translation, and a quarter turn about z with v along x: a screw
/// assert_eq!(se3::exp([0.0, 0.0, 0.0, 1.0, 2.0, 3.0])?.translation(), [1.0, 2.0, 3.0]);
/// let t = se3::exp([0.0, 0.0, std::f64::consts::FRAC_PI_2, 1.0, 0.0, 0.0])?;
/// let p = t.translation(); // J v = (sin θ/θ, (1 − cos θ)/θ, 0) for θ = π/2
/// assert!((p[0] - 2.0 / std::f64::consts::PI).abs() < 1e-15 && (p[1] - 2.0 / std::f64::consts::PI).abs() < 1e-15);
/// # Ok::<(), quatkit::Error>(())
/// ```
#[inline]
pub fn exp<T: Real>(xi: [T; 6]) -> Result<RigidTransform<T>, Error> {
    check_finite("exp", &xi)?;
    Ok(exp_unchecked(xi))
}

/// [`exp`] without the finiteness check (NaN or ∞ in `ξ` gives NaN components).
#[inline]
pub fn exp_unchecked<T: Real>(xi: [T; 6]) -> RigidTransform<T> {
    let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
    let theta = vec3::norm(w);
    if theta > T::lit(LARGE) || theta.is_nan() {
        // huge (or non-finite) angles: the overflow-safe forms of each map
        let r = Rotation::from_rotvec_unchecked(w);
        return RigidTransform::from_parts_unchecked(r, linear_scaled(v, |v| so3::left_jacobian_times(w, v)));
    }
    // one sine and one cosine for both maps: q = [cos(θ/2), sinc(θ/2)/2 ω] (as
    // Rotation::from_rotvec) and J_l's a = (1 − cos θ)/θ² = ½ sinc²(θ/2) (as so3)
    let half = theta * T::lit(0.5);
    let s = half.sinc();
    let r = Rotation::from_product(Quaternion::from_parts(half.cos(), vec3::scale(w, s * T::lit(0.5))));
    let (a, b) = (s * s * T::lit(0.5), so3::coeff_b(theta));
    let t = linear_scaled(v, |v| {
        let wv = vec3::cross(w, v);
        let wwv = vec3::cross(w, wv);
        [0, 1, 2].map(|i| v[i] + a * wv[i] + b * wwv[i])
    });
    RigidTransform::from_parts_unchecked(r, t)
}

/// The logarithm map `Log(T) = [ω, J_l(ω)⁻¹ t]` with `ω = Log(R)`, `‖ω‖ ≤ π` (see the
/// [module docs](self)): the exponential coordinates of `T`, the shortest screw. At exactly
/// `θ = π` the direction of `ω` follows [`Rotation::canonical`] (`ω` and `−ω` give the same
/// rotation but different `v`). Infallible: a `RigidTransform` is finite by construction
/// (translations beyond about `1e308/1.6` give `±∞` in `v`).
///
/// ```
/// use quatkit::{se3, RigidTransform, Rotation};
/// let t = RigidTransform::from_components([1.0, 0.0, 0.0], Rotation::from_rotvec([0.0, 0.0, 1e-300])?)?;
/// let xi = se3::log(t);
/// assert_eq!(xi[2], 1e-300);
/// assert_eq!(xi[3], 1.0);
/// # Ok::<(), quatkit::Error>(())
/// ```
#[inline]
pub fn log<T: Real>(t: RigidTransform<T>) -> [T; 6] {
    // ω = Log(R) on the canonical quaternion, as Rotation::to_rotvec: θ/2 = atan2(‖u‖, s)
    let q = t.rotation().canonical().quaternion();
    let u = q.vector();
    let n = vec3::norm(u);
    let p = t.translation();
    if n == T::zero() {
        return [T::zero(), T::zero(), T::zero(), p[0], p[1], p[2]];
    }
    let half = n.atan2(q.w);
    let theta = half + half;
    let w = vec3::scale(u, theta / n);
    // J_l(ω)⁻¹ t = t − ½ ω×t + c ω×(ω×t), c = (1 − (θ/2) cot(θ/2))/θ² ([`so3::left_jacobian_inv`]):
    // its series below θ = 2, above it the closed form with cot(θ/2) = s/‖u‖ from the
    // quaternion itself (no sine or cosine; nothing cancels there, θ ≤ π)
    let c = if theta < T::lit(2.0) { so3::coeff_c(theta) } else { (T::one() - half * q.w / n) / (theta * theta) };
    let v = linear_scaled(p, |p| {
        let wp = vec3::cross(w, p);
        let wwp = vec3::cross(w, wp);
        [0, 1, 2].map(|i| p[i] - T::lit(0.5) * wp[i] + c * wwp[i])
    });
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

/// The adjoint `Ad(T) = [[R, 0], [t^ R, R]]` (order `[ω, v]`): `Ad(T) ξ = vee(T ξ^ T⁻¹)`, so
/// `T Exp(ξ) = Exp(Ad(T) ξ) T`.
///
/// ```
/// use quatkit::{se3, RigidTransform, Rotation};
/// let t = RigidTransform::from_components([1.0, -2.0, 0.5], Rotation::from_rotvec([0.2, 0.4, -0.1])?)?;
/// let xi = [0.1, 0.2, 0.3, -0.4, 0.5, 0.6];
/// let lhs = t * se3::exp(xi)?;
/// let rhs = se3::exp(se3::mat6_vec(se3::adjoint(t), xi))? * t;
/// assert!(lhs.approx_eq(rhs, 1e-15, 1e-15));
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn adjoint<T: Real>(t: RigidTransform<T>) -> Matrix6<T> {
    let r = t.rotation().to_matrix();
    let tr = unflatten3(linear_scaled(t.translation(), |p| flatten3(mat_mul(so3::hat(p), r))));
    blocks(r, zero3(), tr, r)
}

/// The small adjoint `ad(ξ) = [[ω^, 0], [v^, ω^]]` (order `[ω, v]`): `ad(ξ) η = vee([ξ^, η^])`,
/// the Lie bracket, `= [ω × ω', ω × v' + v × ω']`.
///
/// ```
/// use quatkit::se3;
/// let (a, b) = ([0.0, 0.0, 1.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
/// assert_eq!(se3::mat6_vec(se3::ad(a), b), [0.0, 1.0, 0.0, -1.0, 0.0, 0.0]);
/// ```
pub fn ad<T: Real>(xi: [T; 6]) -> Matrix6<T> {
    let w = so3::hat([xi[0], xi[1], xi[2]]);
    blocks(w, zero3(), so3::hat([xi[3], xi[4], xi[5]]), w)
}

/// The block `Q(ω, v)` of the left Jacobian (see the [module docs](self)).
fn q_block<T: Real>(w: [T; 3], v: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(w);
    // (coefficients, the matrix Φ they multiply): Φ = ω^ with c₁, c₁, c₂, c₃, or, for a large
    // θ, the unit-axis K = (ω/θ)^ with c₁θ, c₁θ², c₂θ², c₃θ³
    let (k, s1, s1b, s2, s3) = if theta > T::lit(LARGE) {
        match vec3::unit(w) {
            Some(k) => {
                let th = vec3::norm(vec3::scale(w, T::lit(0.5))) * T::lit(2.0);
                let (s1, s1b, s2, s3) = if th.is_finite() {
                    let (s, c) = th.sin_cos();
                    let sh = (th * T::lit(0.5)).sin();
                    let t2 = th * th;
                    ((th - s) / t2, T::one() - s / th, T::lit(0.5) - T::lit(2.0) * sh * sh / t2, (T::lit(2.0) + c) / (T::lit(2.0) * th) - T::lit(1.5) * s / t2)
                } else {
                    (T::zero(), T::one(), T::lit(0.5), T::zero())
                };
                (k, s1, s1b, s2, s3)
            }
            None => (w, T::nan(), T::nan(), T::nan(), T::nan()),
        }
    } else {
        let c1 = so3::coeff_b(theta);
        (w, c1, c1, coeff_c2(theta), coeff_c3(theta))
    };
    unflatten3(linear_scaled(v, |v| {
        let big_w = so3::hat(k);
        let big_v = so3::hat(v);
        let wv = mat_mul(big_w, big_v);
        let vw = mat_mul(big_v, big_w);
        let wvw = mat_mul(wv, big_w);
        let wwv = mat_mul(big_w, wv);
        let vww = mat_mul(vw, big_w);
        let wvww = mat_mul(wvw, big_w);
        let wwvw = mat_mul(big_w, wvw);
        let half = T::lit(0.5);
        let three = T::lit(3.0);
        let m: Matrix3<T> = core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                half * big_v[i][j]
                    + s1 * (wv[i][j] + vw[i][j])
                    + s1b * wvw[i][j]
                    + s2 * (wwv[i][j] + vww[i][j] - three * wvw[i][j])
                    + s3 * (wvww[i][j] + wwvw[i][j])
            })
        });
        flatten3(m)
    }))
}

#[inline]
fn flatten3<T: Real>(m: Matrix3<T>) -> [T; 9] {
    core::array::from_fn(|k| m[k / 3][k % 3])
}

#[inline]
fn unflatten3<T: Real>(f: [T; 9]) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| f[3 * i + j]))
}

#[inline]
fn zero3<T: Real>() -> Matrix3<T> {
    [[T::zero(); 3]; 3]
}

/// The 6×6 matrix `[[a, b], [c, d]]` of four 3×3 blocks.
#[inline]
fn blocks<T: Real>(a: Matrix3<T>, b: Matrix3<T>, c: Matrix3<T>, d: Matrix3<T>) -> Matrix6<T> {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| match (i < 3, j < 3) {
            (true, true) => a[i][j],
            (true, false) => b[i][j - 3],
            (false, true) => c[i - 3][j],
            (false, false) => d[i - 3][j - 3],
        })
    })
}


#[inline]
fn neg6<T: Real>(xi: [T; 6]) -> [T; 6] {
    xi.map(|x| -x)
}

/// The left Jacobian of SE(3), `J_l(ξ) = [[J, 0], [Q, J]]` (see the [module docs](self)):
/// `Exp(ξ + δ) ≈ Exp(J_l(ξ) δ) Exp(ξ)`, `J_l = Σₙ ad(ξ)ⁿ/(n + 1)!`.
///
/// Infallible, finite for every finite `ξ`; NaN or ∞ in `ξ` gives NaN entries.
///
/// ```
/// use quatkit::se3;
/// let j = se3::left_jacobian([0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
/// // at ω = 0: [[I, 0], [½ v^, I]]
/// assert_eq!(j[4][0], 1.5);
/// assert_eq!(j[3][3], 1.0);
/// ```
pub fn left_jacobian<T: Real>(xi: [T; 6]) -> Matrix6<T> {
    let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
    let j = so3::left_jacobian(w);
    blocks(j, zero3(), q_block(w, v), j)
}

/// The right Jacobian of SE(3), `J_r(ξ) = J_l(−ξ)`: `Exp(ξ + δ) ≈ Exp(ξ) Exp(J_r(ξ) δ)`.
///
/// ```
/// use quatkit::se3;
/// let xi = [0.4, -1.1, 0.2, 1.0, 0.0, -2.0];
/// assert_eq!(se3::right_jacobian(xi), se3::left_jacobian(xi.map(|x| -x)));
/// ```
pub fn right_jacobian<T: Real>(xi: [T; 6]) -> Matrix6<T> {
    left_jacobian(neg6(xi))
}

/// The inverse of the left Jacobian, `J_l⁻¹(ξ) = [[J⁻¹, 0], [−J⁻¹ Q J⁻¹, J⁻¹]]`:
/// `Log(Exp(ε) Exp(ξ)) ≈ ξ + J_l⁻¹(ξ) ε`. Finite and accurate for `‖ω‖ < 2π` (at `π` nothing
/// is singular); at `‖ω‖ = 2πk` `J_l` is singular and the entries are huge, infinite or NaN
/// (see [`so3::left_jacobian_inv`]).
///
/// ```
/// use quatkit::se3;
/// let xi = [0.3f64, 0.1, -2.0, 0.5, 1.0, -1.5];
/// let m = se3::mat6_mul(se3::left_jacobian(xi), se3::left_jacobian_inv(xi));
/// assert!((0..6).all(|i| (0..6).all(|j| (m[i][j] - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15)));
/// ```
pub fn left_jacobian_inv<T: Real>(xi: [T; 6]) -> Matrix6<T> {
    let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
    let ji = so3::left_jacobian_inv(w);
    // linear in v: scaled first when v is huge, so that the products cannot overflow
    let lower = unflatten3(linear_scaled(v, |v| flatten3(mat_scale(mat_mul(mat_mul(ji, q_block(w, v)), ji), -T::one()))));
    blocks(ji, zero3(), lower, ji)
}

/// The inverse of the right Jacobian, `J_r⁻¹(ξ) = J_l⁻¹(−ξ)`:
/// `Log(Exp(ξ) Exp(ε)) ≈ ξ + J_r⁻¹(ξ) ε`. Same range as [`left_jacobian_inv`].
///
/// ```
/// use quatkit::se3;
/// let xi = [0.3f64, 0.1, -2.0, 0.5, 1.0, -1.5];
/// let m = se3::mat6_mul(se3::right_jacobian(xi), se3::right_jacobian_inv(xi));
/// assert!((m[4][1]).abs() < 1e-15 && (m[5][5] - 1.0).abs() < 1e-15);
/// ```
pub fn right_jacobian_inv<T: Real>(xi: [T; 6]) -> Matrix6<T> {
    left_jacobian_inv(neg6(xi))
}

/// Which side ⊕ and ⊖ act on: [`Side::Right`] (local, body frame: `T Exp(ξ)`, manif's
/// `rplus`/`rminus`, the default) or [`Side::Left`] (global, world frame: `Exp(ξ) T`).
///
/// ```
/// use quatkit::se3::Side;
/// assert_eq!("left".parse::<Side>()?, Side::Left);
/// assert!("up".parse::<Side>().is_err());
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Side {
    /// `T ⊕ ξ = T Exp(ξ)`, `T₁ ⊖ T₀ = Log(T₀⁻¹ T₁)`.
    #[default]
    Right,
    /// `ξ ⊕ T = Exp(ξ) T`, `T₁ ⊖ T₀ = Log(T₁ T₀⁻¹)`.
    Left,
}

impl FromStr for Side {
    type Err = Error;
    /// `"right"` or `"left"` (as the Python `side=` argument).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for any other string.
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "right" => Ok(Side::Right),
            "left" => Ok(Side::Left),
            other => Err(Error::InvalidArgument { what: "side", message: format!("expected \"right\" or \"left\", got {other:?}") }),
        }
    }
}

/// `T ⊕ ξ`: `T Exp(ξ)` ([`Side::Right`]) or `Exp(ξ) T` ([`Side::Left`]).
///
/// # Errors
/// [`Error::NonFinite`] if `ξ` has NaN or ∞.
///
/// ```
/// use quatkit::{se3::{self, Side}, RigidTransform};
/// let t = RigidTransform::from_translation([1.0, 0.0, 0.0])?;
/// let xi = [0.0, 0.0, std::f64::consts::PI, 0.0, 0.0, 0.0]; // a half turn about z
/// assert!((se3::plus(t, xi, Side::Right)?.translation()[0] - 1.0).abs() < 1e-15);  // turns in place
/// assert!((se3::plus(t, xi, Side::Left)?.translation()[0] + 1.0).abs() < 1e-15);   // about the origin
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn plus<T: Real>(t: RigidTransform<T>, xi: [T; 6], side: Side) -> Result<RigidTransform<T>, Error> {
    let e = exp(xi)?;
    Ok(match side {
        Side::Right => t * e,
        Side::Left => e * t,
    })
}

/// `T₁ ⊖ T₀`: `Log(T₀⁻¹ T₁)` ([`Side::Right`]) or `Log(T₁ T₀⁻¹)` ([`Side::Left`]), so that
/// `T₀ ⊕ (T₁ ⊖ T₀) = T₁` on either side.
///
/// ```
/// use quatkit::{se3::{self, Side}, RigidTransform, Rotation};
/// let t0 = RigidTransform::from_components([1.0f64, 2.0, 3.0], Rotation::from_rotvec([0.1, 0.2, 0.3])?)?;
/// let t1 = RigidTransform::from_components([0.0, -1.0, 2.0], Rotation::from_rotvec([-0.5, 0.2, 1.0])?)?;
/// for side in [Side::Right, Side::Left] {
///     let back = se3::plus(t0, se3::minus(t1, t0, side), side)?;
///     assert!(back.approx_eq(t1, 1e-14, 1e-14));
/// }
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn minus<T: Real>(t1: RigidTransform<T>, t0: RigidTransform<T>, side: Side) -> [T; 6] {
    let f = |a: RigidTransform<T>, b: RigidTransform<T>| match side {
        Side::Right => log(b.inverse() * a),
        Side::Left => log(a * b.inverse()),
    };
    // translations near the largest float: scaled first (v scales with them), so that the
    // relative transform cannot overflow where its logarithm does not
    match crate::rigid::transform::with_scaled_translations(t1, t0, f) {
        Some((xi, e)) => [xi[0], xi[1], xi[2], ldexp(xi[3], e), ldexp(xi[4], e), ldexp(xi[5], e)],
        None => f(t1, t0),
    }
}

/// [`plus`] and its Jacobians `(T ⊕ ξ, ∂/∂T, ∂/∂ξ)`, with respect to right perturbations
/// `T ← T Exp(δ)` of `T` and of the result (manif's convention; Solà et al. 2018, the
/// Jacobians of the plus operators):
///
/// * right: `∂/∂T = Ad(Exp(ξ))⁻¹ = Ad(Exp(−ξ))`, `∂/∂ξ = J_r(ξ)`;
/// * left: `∂/∂T = I`, `∂/∂ξ = Ad(T)⁻¹ J_r(ξ)`.
///
/// # Errors
/// As [`plus`].
///
/// ```
/// use quatkit::{se3::{self, Side}, RigidTransform, Rotation};
/// let t = RigidTransform::from_components([1.0, 2.0, 3.0], Rotation::from_rotvec([0.1, 0.2, 0.3])?)?;
/// let xi = [0.3f64, -0.2, 0.5, 1.0, 0.0, 0.5];
/// let (y, _, j_xi) = se3::plus_with_jacobians(t, xi, Side::Left)?;
/// let d = [0.0, 1e-7, 0.0, 0.0, 0.0, 1e-7];
/// let y2 = se3::plus(t, core::array::from_fn(|i| xi[i] + d[i]), Side::Left)?;
/// let local = se3::minus(y2, y, Side::Right); // ≈ ∂/∂ξ d
/// let lin = se3::mat6_vec(j_xi, d);
/// assert!((0..6).all(|i| (local[i] - lin[i]).abs() < 1e-13));
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn plus_with_jacobians<T: Real>(t: RigidTransform<T>, xi: [T; 6], side: Side) -> Result<WithJacobians<RigidTransform<T>, T>, Error> {
    let e = exp(xi)?;
    let jr = right_jacobian(xi);
    Ok(match side {
        Side::Right => (t * e, adjoint(e.inverse()), jr),
        Side::Left => (e * t, mat6_identity(), mat6_mul(adjoint(t.inverse()), jr)),
    })
}

/// [`minus`] and its Jacobians `(T₁ ⊖ T₀, ∂/∂T₁, ∂/∂T₀)`, with respect to right perturbations
/// of `T₁` and `T₀` (manif's convention), for `τ = T₁ ⊖ T₀`:
///
/// * right: `∂/∂T₁ = J_r⁻¹(τ)`, `∂/∂T₀ = −J_l⁻¹(τ)`;
/// * left: `∂/∂T₁ = J_r⁻¹(τ) Ad(T₀)`, `∂/∂T₀ = −J_r⁻¹(τ) Ad(T₀)`.
///
/// ```
/// use quatkit::{se3::{self, Side}, RigidTransform, Rotation};
/// let t0 = RigidTransform::from_components([1.0f64, 2.0, 3.0], Rotation::from_rotvec([0.1, 0.2, 0.3])?)?;
/// let t1 = RigidTransform::from_components([0.0, -1.0, 2.0], Rotation::from_rotvec([-0.5, 0.2, 1.0])?)?;
/// let (tau, j1, _) = se3::minus_with_jacobians(t1, t0, Side::Right);
/// let d = [1e-7, 0.0, 0.0, 0.0, -1e-7, 0.0];
/// let tau2 = se3::minus(se3::plus(t1, d, Side::Right)?, t0, Side::Right);
/// let lin = se3::mat6_vec(j1, d);
/// assert!((0..6).all(|i| (tau2[i] - tau[i] - lin[i]).abs() < 1e-13));
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn minus_with_jacobians<T: Real>(t1: RigidTransform<T>, t0: RigidTransform<T>, side: Side) -> WithJacobians<[T; 6], T> {
    let tau = minus(t1, t0, side);
    match side {
        Side::Right => (tau, right_jacobian_inv(tau), mat6_scale(left_jacobian_inv(tau), -T::one())),
        Side::Left => {
            let j = mat6_mul(right_jacobian_inv(tau), adjoint(t0));
            (tau, j, mat6_scale(j, -T::one()))
        }
    }
}

// ---------------------------------------------------------------------------------------
// 6×6 helpers.

/// The 6×6 identity.
#[inline]
pub fn mat6_identity<T: Real>() -> Matrix6<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| if i == j { T::one() } else { T::zero() }))
}

/// The matrix product `a b` of two 6×6 matrices.
///
/// ```
/// use quatkit::se3;
/// let a = se3::ad([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// assert_eq!(se3::mat6_mul(se3::mat6_identity(), a), a);
/// ```
#[inline]
pub fn mat6_mul<T: Real>(a: Matrix6<T>, b: Matrix6<T>) -> Matrix6<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..6).fold(T::zero(), |s, k| s + a[i][k] * b[k][j])))
}

/// The matrix–vector product `m x`.
///
/// ```
/// use quatkit::se3;
/// assert_eq!(se3::mat6_vec(se3::mat6_identity(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
/// ```
#[inline]
pub fn mat6_vec<T: Real>(m: Matrix6<T>, x: [T; 6]) -> [T; 6] {
    core::array::from_fn(|i| (0..6).fold(T::zero(), |s, k| s + m[i][k] * x[k]))
}

#[inline]
fn mat6_scale<T: Real>(m: Matrix6<T>, s: T) -> Matrix6<T> {
    m.map(|row| row.map(|x| x * s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        for t in [SERIES_LIMIT * (1.0 - 1e-12), SERIES_LIMIT, SERIES_LIMIT * (1.0 + 1e-12)] {
            let t2 = t * t;
            let c2 = (t2 + 2.0 * t.cos() - 2.0) / (2.0 * t2 * t2);
            let c3 = (2.0 * t - 3.0 * t.sin() + t * t.cos()) / (2.0 * t2 * t2 * t);
            assert!((coeff_c2(t) / c2 - 1.0).abs() < 4e-16, "c2 at {t}");
            assert!((coeff_c3(t) / c3 - 1.0).abs() < 2e-15, "c3 at {t}");
        }
        assert_eq!(coeff_c2(1e-300f64), 1.0 / 24.0);
        assert_eq!(coeff_c3(0.0f64), 1.0 / 120.0);
    }

    #[test]
    fn large_angle_q_matches_the_ordinary_form() {
        // at θ = 1e5 both forms are valid: the unit-axis one is used; compare with c₁..c₃
        let w = [6e4f64, 0.0, -8e4];
        let v = [0.3, -1.0, 0.5];
        let q = q_block(w, v);
        let theta = vec3::norm(w);
        let (c1, c2, c3) = (so3::coeff_b(theta), coeff_c2(theta), coeff_c3(theta));
        let (bw, bv) = (so3::hat(w), so3::hat(v));
        let wv = mat_mul(bw, bv);
        let vw = mat_mul(bv, bw);
        let wvw = mat_mul(wv, bw);
        let direct: Matrix3<f64> = core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                0.5 * bv[i][j]
                    + c1 * (wv[i][j] + vw[i][j] + wvw[i][j])
                    + c2 * (mat_mul(bw, wv)[i][j] + mat_mul(vw, bw)[i][j] - 3.0 * wvw[i][j])
                    + c3 * (mat_mul(wvw, bw)[i][j] + mat_mul(bw, wvw)[i][j])
            })
        });
        for i in 0..3 {
            for j in 0..3 {
                assert!((q[i][j] - direct[i][j]).abs() < 1e-9, "{i} {j}: {} vs {}", q[i][j], direct[i][j]);
            }
        }
        let huge: Matrix6<f64> = left_jacobian([1e300, -1e300, 1e300, 1e300, 1e300, -1e300]);
        assert!(huge.iter().flatten().all(|x: &f64| x.is_finite()), "{huge:?}");
    }
}
