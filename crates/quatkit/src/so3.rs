//! The Lie algebra so(3) ≅ ℝ³: the hat/vee maps and the Jacobians of the exponential map.
//!
//! For a rotation vector `φ = θ k̂` (`θ = ‖φ‖`) and `Φ = φ^` ([`hat`]), the exponential map
//! `Exp(φ)` ([`Rotation::from_rotvec`](crate::Rotation::from_rotvec)) has the four Jacobians
//!
//! | | formula | meaning |
//! |---|---|---|
//! | [`left_jacobian`] | `J_l = I + a Φ + b Φ²` | `Exp(φ + δ) ≈ Exp(J_l δ) Exp(φ)` |
//! | [`right_jacobian`] | `J_r = I − a Φ + b Φ²` | `Exp(φ + δ) ≈ Exp(φ) Exp(J_r δ)` |
//! | [`left_jacobian_inv`] | `J_l⁻¹ = I − ½ Φ + c Φ²` | `Log(Exp(ε) Exp(φ)) ≈ φ + J_l⁻¹ ε` |
//! | [`right_jacobian_inv`] | `J_r⁻¹ = I + ½ Φ + c Φ²` | `Log(Exp(φ) Exp(ε)) ≈ φ + J_r⁻¹ ε` |
//!
//! with `a = (1 − cos θ)/θ²`, `b = (θ − sin θ)/θ³` and
//! `c = 1/θ² − (1 + cos θ)/(2θ sin θ) = (1 − (θ/2) cot(θ/2))/θ²`
//! (Barfoot, *State Estimation for Robotics*, 2017, ch. 7; Solà, Deray and Atchuthan,
//! *A micro Lie theory for state estimation in robotics*, 2018, the appendix on SO(3)). They satisfy
//! `J_r(φ) = J_l(−φ) = J_l(φ)ᵀ` and `J_l(φ) = R(φ) J_r(φ)`.
//!
//! In kinematics: if `q(t) = Exp(φ(t)) q₀`, the angular velocity in the world frame
//! (`q̇ = ½ [0, ω] q`) is `ω = J_l(φ) φ̇`, and in the body frame (`q̇ = ½ q [0, ω_b]`) it is
//! `ω_b = J_r(φ) φ̇` when `q(t) = q₀ Exp(φ(t))`. [`left_jacobian_derivative`] gives
//! `d/dt J_l(φ(t))`, for the angular acceleration `ω̇ = J_l φ̈ + (d/dt J_l) φ̇`.
//!
//! ## Numerics
//! * `a = ½ sinc²(θ/2)` never cancels and is evaluated so at every `θ`.
//! * `b`, `c` and the derivative coefficients cancel catastrophically as `θ → 0`
//!   (`θ − sin θ`, `1 − (θ/2)cot(θ/2)`): below `θ = 2` they are Taylor series in `θ²`
//!   (truncated where the next term is below `10⁻¹⁷` relative), above it the closed forms,
//!   which lose at most a factor ~3 there. `Φ²` is formed as `φφᵀ − θ² I` with the diagonal
//!   written `−(φ_j² + φ_k²)`, so nothing cancels and `θ = 1e-300` gives `I + ½Φ` exactly.
//! * Near `θ = π` nothing cancels: `c(π) = 1/π²`. All four are finite and accurate for
//!   `θ ≤ π`, the range of [`Rotation::to_rotvec`](crate::Rotation::to_rotvec).
//! * `J_l` and `J_r` are singular at `θ = 2π k` (`k ≥ 1`): their inverses' coefficient
//!   `c ≈ 1/(θ (2π − θ))` grows without bound as `θ → 2π`, so `J_l⁻¹`, `J_r⁻¹` have
//!   entries of order `1/(2π − θ)` there (infinite or NaN where `sin(θ/2)` rounds to 0).
//!   Keep `θ ≤ π` (or at least well below `2π`) when inverting.
//! * Above `θ = 65536` the matrices are formed from the unit axis `k = φ/θ` (`Φ = θK`), as
//!   `I + (aθ) K + (bθ²) K²` and `I ∓ ½ Φ + (cθ²) K²`: `θ²` and `θ³` of `θ = 1e200` would
//!   overflow (and `0 · ∞` make NaN). So every finite `φ` gives finite entries, except an
//!   inverse's whose true value is beyond the largest float (`sin(θ/2)` within ~1e-300 of
//!   0): those are `±∞`, never NaN, and the batch forms report them as
//!   [`crate::Error::Overflow`].
//!
//! The functions here are infallible (a NaN or ∞ input gives NaN or ∞ entries); the batch
//! forms in [`batch`] check their input and output and report the first bad element.
//!
//! ```
//! use quatkit::{so3, Rotation};
//! let phi = [0.3f64, -0.5, 0.8];
//! let (jl, jl_inv) = (so3::left_jacobian(phi), so3::left_jacobian_inv(phi));
//! let id = so3::mat_mul(jl, jl_inv);
//! for i in 0..3 {
//!     for j in 0..3 {
//!         assert!((id[i][j] - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
//!     }
//! }
//! # let _ = Rotation::<f64>::identity();
//! ```

use crate::convert::matrix::Matrix3;
use crate::real::{vec3, Real};

/// Taylor coefficients of `b(θ) = (θ − sin θ)/θ³ = Σ (−1)ᵏ θ²ᵏ/(2k+3)!` (k = 0..11).
pub(crate) const B_SERIES: [f64; 12] = [
    0.16666666666666666,
    -0.008333333333333333,
    0.0001984126984126984,
    -2.7557319223985893e-06,
    2.505210838544172e-08,
    -1.6059043836821613e-10,
    7.647163731819816e-13,
    -2.8114572543455206e-15,
    8.22063524662433e-18,
    -1.9572941063391263e-20,
    3.868170170630684e-23,
    -6.446950284384474e-26,
];

/// Taylor coefficients of `c(θ) = 1/θ² − cot(θ/2)/(2θ) = Σ |B₂ₙ| θ²ⁿ⁻²/(2n)!` (n = 1..19,
/// `B₂ₙ` the Bernoulli numbers; radius of convergence 2π).
pub(crate) const C_SERIES: [f64; 19] = [
    0.08333333333333333,
    0.001388888888888889,
    3.306878306878307e-05,
    8.267195767195768e-07,
    2.08767569878681e-08,
    5.284190138687493e-10,
    1.3382536530684679e-11,
    3.3896802963225827e-13,
    8.586062056277845e-15,
    2.174868698558062e-16,
    5.5090028283602295e-18,
    1.3954464685812522e-19,
    3.534707039629467e-21,
    8.953517427037546e-23,
    2.267952452337683e-24,
    5.744790668872202e-26,
    1.455172475614865e-27,
    3.6859949406653103e-29,
    9.336734257095045e-31,
];

/// Taylor coefficients of `a'(θ)/θ = (sinc θ − 2a)/θ² = Σ_{k≥1} (−1)ᵏ 2k θ²ᵏ⁻²/(2k+2)!`.
const DA_SERIES: [f64; 13] = [
    -0.08333333333333333,
    0.005555555555555556,
    -0.00014880952380952382,
    2.204585537918871e-06,
    -2.08767569878681e-08,
    1.376489471727567e-10,
    -6.691268265342339e-13,
    2.499073114973796e-15,
    -7.398571721961897e-18,
    1.7793582784901146e-20,
    -3.54582265641146e-23,
    5.951031031739514e-26,
    -8.527712016381578e-29,
];

/// Taylor coefficients of `b'(θ)/θ = (a − 3b)/θ² = Σ_{k≥1} (−1)ᵏ 2k θ²ᵏ⁻²/(2k+3)!`.
const DB_SERIES: [f64; 13] = [
    -0.016666666666666666,
    0.0007936507936507937,
    -1.6534391534391536e-05,
    2.0041686708353376e-07,
    -1.6059043836821615e-09,
    9.17659647818378e-12,
    -3.936040156083729e-14,
    1.3153016394598927e-16,
    -3.523129391410427e-19,
    7.736340341261368e-22,
    -1.4183290625645841e-24,
    2.204085567310931e-27,
    -2.9405903504764064e-30,
];

/// Below this angle the coefficients use their Taylor series.
pub(crate) const SERIES_LIMIT: f64 = 2.0;

#[inline]
fn horner<T: Real>(coefficients: &[f64], x: T) -> T {
    coefficients.iter().rev().fold(T::zero(), |acc, &c| acc * x + T::lit(c))
}

/// `a(θ) = (1 − cos θ)/θ² = ½ sinc²(θ/2)`.
#[inline]
pub(crate) fn coeff_a<T: Real>(theta: T) -> T {
    let s = (theta * T::lit(0.5)).sinc();
    s * s * T::lit(0.5)
}

/// `b(θ) = (θ − sin θ)/θ³`.
#[inline]
pub(crate) fn coeff_b<T: Real>(theta: T) -> T {
    if theta < T::lit(SERIES_LIMIT) {
        horner(&B_SERIES, theta * theta)
    } else {
        (theta - theta.sin()) / (theta * theta * theta)
    }
}

/// `c(θ) = 1/θ² − (1 + cos θ)/(2θ sin θ)`, the `Φ²` coefficient of `J_l⁻¹`.
#[inline]
pub(crate) fn coeff_c<T: Real>(theta: T) -> T {
    if theta < T::lit(SERIES_LIMIT) {
        horner(&C_SERIES, theta * theta)
    } else {
        let x = theta * T::lit(0.5);
        (T::one() - x * x.cos() / x.sin()) / (theta * theta)
    }
}

/// `(a'(θ)/θ, b'(θ)/θ)`.
#[inline]
fn coeff_derivatives<T: Real>(theta: T) -> (T, T) {
    if theta < T::lit(SERIES_LIMIT) {
        let x = theta * theta;
        (horner(&DA_SERIES, x), horner(&DB_SERIES, x))
    } else {
        let t2 = theta * theta;
        let (a, b) = (coeff_a(theta), coeff_b(theta));
        ((theta.sin() / theta - a - a) / t2, (a - T::lit(3.0) * b) / t2)
    }
}

/// The skew-symmetric matrix `v^` of a vector: `v^ p = v × p`.
///
/// ```
/// use quatkit::so3;
/// assert_eq!(so3::hat([1.0, 2.0, 3.0]), [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]);
/// ```
#[inline]
pub fn hat<T: Real>(v: [T; 3]) -> Matrix3<T> {
    let z = T::zero();
    [[z, -v[2], v[1]], [v[2], z, -v[0]], [-v[1], v[0], z]]
}

/// The inverse of [`hat`] on the skew-symmetric part of `m`:
/// `((m₃₂ − m₂₃)/2, (m₁₃ − m₃₁)/2, (m₂₁ − m₁₂)/2)`. `vee(hat(v)) = v` exactly.
///
/// ```
/// use quatkit::so3;
/// assert_eq!(so3::vee(so3::hat([1.0, -2.0, 3.5])), [1.0, -2.0, 3.5]);
/// ```
#[inline]
pub fn vee<T: Real>(m: Matrix3<T>) -> [T; 3] {
    let h = T::lit(0.5);
    [(m[2][1] - m[1][2]) * h, (m[0][2] - m[2][0]) * h, (m[1][0] - m[0][1]) * h]
}

/// `I + s Φ + t Φ²` with `Φ = φ^`, with `Φ² = φφᵀ − θ²I` formed without cancellation.
#[inline]
fn jacobian_form<T: Real>(phi: [T; 3], s: T, t: T) -> Matrix3<T> {
    let [x, y, z] = phi;
    let one = T::one();
    [
        [one - t * (y * y + z * z), t * (x * y) - s * z, t * (x * z) + s * y],
        [t * (x * y) + s * z, one - t * (x * x + z * z), t * (y * z) - s * x],
        [t * (x * z) - s * y, t * (y * z) + s * x, one - t * (x * x + y * y)],
    ]
}

/// Above this angle the Jacobians are formed from the unit axis `k = φ/θ`, `Φ = θ K`, as
/// `I + (aθ) K + (bθ²) K²` (and `c θ²` for the inverses), whose coefficients neither overflow
/// nor underflow: `θ²`, `θ³` of a large `θ` (`1e200`) would.
const LARGE: f64 = 65536.0;

/// Which of the four Jacobians.
#[derive(Clone, Copy)]
enum Kind {
    Left,
    Right,
    LeftInv,
    RightInv,
}

/// The Jacobian `kind` for `θ > LARGE`, in the unit-axis form, finite for every finite `φ`
/// (`θ` itself may overflow) except where an inverse's true entries are beyond the largest
/// float (`sin(θ/2)` within ~1e-300 of 0), which are then `±∞`, never NaN. `None` for a
/// non-finite `φ`.
fn large_jacobian<T: Real>(phi: [T; 3], kind: Kind) -> Option<Matrix3<T>> {
    let k = vec3::unit(phi)?;
    let half = vec3::norm(vec3::scale(phi, T::lit(0.5))); // θ/2, finite
    let theta = half * T::lit(2.0); // may be ∞
    let (sh, ch) = half.sin_cos();
    let (s, t) = match kind {
        Kind::Left | Kind::Right => {
            // aθ = (1 − cos θ)/θ = 2 sin²(θ/2)/θ, bθ² = 1 − sin θ/θ
            let (a, b) = if theta.is_finite() { (T::lit(2.0) * sh * sh / theta, T::one() - theta.sin() / theta) } else { (T::zero(), T::one()) };
            (if matches!(kind, Kind::Left) { a } else { -a }, b)
        }
        // the skew part is ∓½ Φ itself (finite), cθ² = 1 − (θ/2) cot(θ/2)
        Kind::LeftInv | Kind::RightInv => (T::zero(), T::one() - half * ch / sh),
    };
    let skew = match kind {
        Kind::Left | Kind::Right => hat(vec3::scale(k, s)),
        Kind::LeftInv => hat(vec3::scale(phi, T::lit(-0.5))),
        Kind::RightInv => hat(vec3::scale(phi, T::lit(0.5))),
    };
    // t·x with 0 for an exact 0 (t may be ∞ for an inverse)
    let tx = |x: T| if x == T::zero() { x } else { t * x };
    let [x, y, z] = k;
    let one = T::one();
    let sym = [
        [one - tx(y * y + z * z), tx(x * y), tx(x * z)],
        [tx(x * y), one - tx(x * x + z * z), tx(y * z)],
        [tx(x * z), tx(y * z), one - tx(x * x + y * y)],
    ];
    Some(mat_add(sym, skew))
}

/// The left Jacobian of SO(3), `J_l(φ) = I + (1 − cos θ)/θ² Φ + (θ − sin θ)/θ³ Φ²`
/// (see the [module docs](self) for sources and accuracy): `Exp(φ + δ) ≈ Exp(J_l δ) Exp(φ)`,
/// and the world-frame angular velocity of `Exp(φ(t)) q₀` is `J_l(φ) φ̇`.
///
/// Infallible, and finite for every finite `φ` (for `θ > 65536` it is formed from the unit
/// axis, so `[1e200, 0, 0]` works); NaN or ∞ in `φ` gives NaN entries.
///
/// ```
/// use quatkit::so3;
/// let j = so3::left_jacobian([0.0, 0.0, std::f64::consts::PI]);
/// // About the axis: 1; in the plane: (sin θ/θ, (1 − cos θ)/θ) = (0, 2/π).
/// assert!((j[2][2] - 1.0).abs() < 1e-15 && j[0][0].abs() < 1e-15);
/// assert!((j[1][0] - 2.0 / std::f64::consts::PI).abs() < 1e-15);
/// ```
#[inline]
pub fn left_jacobian<T: Real>(phi: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::Left) {
            return j;
        }
    }
    jacobian_form(phi, coeff_a(theta), coeff_b(theta))
}

/// The right Jacobian of SO(3), `J_r(φ) = J_l(−φ) = J_l(φ)ᵀ
/// = I − (1 − cos θ)/θ² Φ + (θ − sin θ)/θ³ Φ²`: `Exp(φ + δ) ≈ Exp(φ) Exp(J_r δ)`.
///
/// Infallible, and finite for every finite `φ` (as [`left_jacobian`]); NaN or ∞ in `φ`
/// gives NaN entries.
///
/// ```
/// use quatkit::so3;
/// let phi = [0.4, -1.1, 0.2];
/// assert_eq!(so3::right_jacobian(phi), so3::left_jacobian([-0.4, 1.1, -0.2]));
/// ```
#[inline]
pub fn right_jacobian<T: Real>(phi: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::Right) {
            return j;
        }
    }
    jacobian_form(phi, -coeff_a(theta), coeff_b(theta))
}

/// The inverse of the left Jacobian,
/// `J_l⁻¹(φ) = I − ½ Φ + (1/θ² − (1 + cos θ)/(2θ sin θ)) Φ²`: the derivative of the
/// logarithm, `Log(Exp(ε) Exp(φ)) ≈ φ + J_l⁻¹(φ) ε`.
///
/// Finite and accurate for `θ ≤ π` (at `π` the `Φ²` coefficient is `1/π²`); between `π`
/// and `2π` it grows like `1/(2π − θ)`, and at `θ = 2π`, where `J_l` is singular, entries
/// are huge, infinite or NaN (see the [module docs](self)). For `θ > 65536` it is formed
/// from the unit axis, `I − ½ Φ + (cθ²) K²`, finite for every finite `φ` (`[1e200, 0, 0]`)
/// except where `sin(θ/2)` is so near 0 that an entry's true value is beyond the largest
/// float (`±∞` then, never NaN; the [`batch`] form reports [`crate::Error::Overflow`]).
///
/// ```
/// use quatkit::so3;
/// let phi = [1e-300, 0.0, 0.0];
/// let j = so3::left_jacobian_inv(phi);
/// assert_eq!(j[2][1], -5e-301); // −½ Φ, exactly; the Φ² term underflows
/// assert_eq!(j[0][0], 1.0);
/// ```
#[inline]
pub fn left_jacobian_inv<T: Real>(phi: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::LeftInv) {
            return j;
        }
    }
    jacobian_form(phi, T::lit(-0.5), coeff_c(theta))
}

/// The inverse of the right Jacobian, `J_r⁻¹(φ) = J_l⁻¹(−φ) = I + ½ Φ + c(θ) Φ²`:
/// `Log(Exp(φ) Exp(ε)) ≈ φ + J_r⁻¹(φ) ε`. Same range of validity as
/// [`left_jacobian_inv`].
///
/// ```
/// use quatkit::so3;
/// let phi = [0.3f64, 0.1, -2.0];
/// let m = so3::mat_mul(so3::right_jacobian(phi), so3::right_jacobian_inv(phi));
/// assert!((m[0][0] - 1.0).abs() < 1e-15 && m[0][1].abs() < 1e-15);
/// ```
#[inline]
pub fn right_jacobian_inv<T: Real>(phi: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::RightInv) {
            return j;
        }
    }
    jacobian_form(phi, T::lit(0.5), coeff_c(theta))
}

/// The time derivative of the left Jacobian along a curve `φ(t)` with velocity `φ̇`:
///
/// `d/dt J_l(φ) = (φ·φ̇)(a'/θ Φ + b'/θ Φ²) + a φ̇^ + b (φ̇^ Φ + Φ φ̇^)`,
///
/// with `a, b` as in [`left_jacobian`] and `a'/θ = (sin θ/θ − 2a)/θ²`,
/// `b'/θ = (a − 3b)/θ²` (Taylor series below `θ = 2`, where these cancel). With it the
/// angular acceleration of `Exp(φ(t)) q₀` is `ω̇ = J_l(φ) φ̈ + (d/dt J_l(φ)) φ̇`, exactly.
///
/// ```
/// use quatkit::so3;
/// let (phi, dphi) = ([0.5, -0.2, 1.0], [0.3, 0.7, -0.1]);
/// let h = 1e-5;
/// let step = |s: f64| so3::left_jacobian([phi[0] + s * dphi[0], phi[1] + s * dphi[1], phi[2] + s * dphi[2]]);
/// let (p, m) = (step(h), step(-h));
/// let d = so3::left_jacobian_derivative(phi, dphi);
/// for i in 0..3 {
///     for j in 0..3 {
///         assert!((d[i][j] - (p[i][j] - m[i][j]) / (2.0 * h)).abs() < 1e-10);
///     }
/// }
/// ```
pub fn left_jacobian_derivative<T: Real>(phi: [T; 3], phi_dot: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian_derivative(phi, phi_dot) {
            return j;
        }
    }
    let (a, b) = (coeff_a(theta), coeff_b(theta));
    let (da, db) = coeff_derivatives(theta);
    let d = vec3::dot(phi, phi_dot);
    let big = hat(phi);
    let small = hat(phi_dot);
    let big2 = mat_mul(big, big);
    let anti = mat_add(mat_mul(small, big), mat_mul(big, small));
    let mut out = [[T::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = d * (da * big[i][j] + db * big2[i][j]) + a * small[i][j] + b * anti[i][j];
        }
    }
    out
}

/// [`left_jacobian_derivative`] for `θ > LARGE`, with `Φ = θ K`:
/// `(k·φ̇)(θa' K + θ²b' K²) + a φ̇^ + bθ (φ̇^K + Kφ̇^)`, whose coefficients
/// `θa' = sin θ/θ − 2a`, `θ²b' = (1 − cos θ)/θ − 3bθ`, `bθ = 1/θ − sin θ/θ²` are all small
/// (0 when `θ` itself overflows). `None` for a non-finite `φ`.
fn large_jacobian_derivative<T: Real>(phi: [T; 3], phi_dot: [T; 3]) -> Option<Matrix3<T>> {
    let k = vec3::unit(phi)?;
    let theta = vec3::norm(vec3::scale(phi, T::lit(0.5))) * T::lit(2.0);
    let (a, da, db, bt) = if theta.is_finite() {
        let (sh, st) = ((theta * T::lit(0.5)).sin(), theta.sin());
        let one_minus_cos = T::lit(2.0) * sh * sh;
        let a = one_minus_cos / theta / theta;
        let bt = (T::one() - st / theta) / theta;
        (a, st / theta - a - a, one_minus_cos / theta - T::lit(3.0) * bt, bt)
    } else {
        (T::zero(), T::zero(), T::zero(), T::zero())
    };
    let d = vec3::dot(k, phi_dot);
    let big = hat(k);
    let small = hat(phi_dot);
    let big2 = mat_mul(big, big);
    let anti = mat_add(mat_mul(small, big), mat_mul(big, small));
    Some(core::array::from_fn(|i| core::array::from_fn(|j| d * (da * big[i][j] + db * big2[i][j]) + a * small[i][j] + bt * anti[i][j])))
}

// ---------------------------------------------------------------------------------------
// Vector forms used by the trajectory module (no matrix is built).

/// `J_l(φ) v = v + a φ×v + b φ×(φ×v)`.
#[inline]
pub(crate) fn left_jacobian_times<T: Real>(phi: [T; 3], v: [T; 3]) -> [T; 3] {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::Left) {
            return mat_vec(j, v);
        }
    }
    let pv = vec3::cross(phi, v);
    let ppv = vec3::cross(phi, pv);
    let (a, b) = (coeff_a(theta), coeff_b(theta));
    core::array::from_fn(|i| v[i] + a * pv[i] + b * ppv[i])
}

/// `J_r⁻¹(φ) v = v + ½ φ×v + c φ×(φ×v)`.
#[inline]
pub(crate) fn right_jacobian_inv_times<T: Real>(phi: [T; 3], v: [T; 3]) -> [T; 3] {
    let theta = vec3::norm(phi);
    if theta > T::lit(LARGE) {
        if let Some(j) = large_jacobian(phi, Kind::RightInv) {
            return mat_vec(j, v);
        }
    }
    let pv = vec3::cross(phi, v);
    let ppv = vec3::cross(phi, pv);
    let c = coeff_c(theta);
    core::array::from_fn(|i| v[i] + T::lit(0.5) * pv[i] + c * ppv[i])
}

/// `(d/dt J_l(φ)) φ̇` for `φ̇ = v`:
/// `(φ·v)(a'/θ φ×v + b'/θ φ×(φ×v)) + b v×(φ×v)` ([`left_jacobian_derivative`] applied to `v`).
#[inline]
pub(crate) fn left_jacobian_rate_term<T: Real>(phi: [T; 3], v: [T; 3]) -> [T; 3] {
    let theta = vec3::norm(phi);
    let b = coeff_b(theta);
    let (da, db) = coeff_derivatives(theta);
    let d = vec3::dot(phi, v);
    let pv = vec3::cross(phi, v);
    let ppv = vec3::cross(phi, pv);
    let vpv = vec3::cross(v, pv);
    core::array::from_fn(|i| d * (da * pv[i] + db * ppv[i]) + b * vpv[i])
}

/// The Jacobian `∂/∂v` of [`left_jacobian_rate_term`]`(φ, v)`:
/// `a'/θ [(φ×v)φᵀ + (φ·v)Φ] + b'/θ [(φ×(φ×v))φᵀ + (φ·v)Φ²] + b [v^Φ − (φ×v)^]`.
pub(crate) fn left_jacobian_rate_term_jacobian<T: Real>(phi: [T; 3], v: [T; 3]) -> Matrix3<T> {
    let theta = vec3::norm(phi);
    let b = coeff_b(theta);
    let (da, db) = coeff_derivatives(theta);
    let d = vec3::dot(phi, v);
    let pv = vec3::cross(phi, v);
    let ppv = vec3::cross(phi, pv);
    let big = hat(phi);
    let big2 = mat_mul(big, big);
    let last = mat_sub(mat_mul(hat(v), big), hat(pv));
    let mut out = [[T::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = da * (pv[i] * phi[j] + d * big[i][j]) + db * (ppv[i] * phi[j] + d * big2[i][j]) + b * last[i][j];
        }
    }
    out
}

// ---------------------------------------------------------------------------------------
// 3×3 helpers.

/// The matrix product `a b` of two 3×3 matrices (row-major).
///
/// ```
/// use quatkit::so3;
/// let h = so3::hat([0.0, 0.0, 1.0]);
/// assert_eq!(so3::mat_mul(h, h), [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 0.0]]);
/// ```
#[inline]
pub fn mat_mul<T: Real>(a: Matrix3<T>, b: Matrix3<T>) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]))
}

/// The matrix–vector product `m v`.
///
/// ```
/// use quatkit::so3;
/// assert_eq!(so3::mat_vec(so3::hat([0.0, 0.0, 1.0]), [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
/// ```
#[inline]
pub fn mat_vec<T: Real>(m: Matrix3<T>, v: [T; 3]) -> [T; 3] {
    core::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

#[inline]
pub(crate) fn mat_add<T: Real>(a: Matrix3<T>, b: Matrix3<T>) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][j] + b[i][j]))
}

#[inline]
pub(crate) fn mat_sub<T: Real>(a: Matrix3<T>, b: Matrix3<T>) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][j] - b[i][j]))
}

#[inline]
pub(crate) fn mat_scale<T: Real>(a: Matrix3<T>, s: T) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][j] * s))
}

#[inline]
pub(crate) fn mat_identity<T: Real>() -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| if i == j { T::one() } else { T::zero() }))
}

/// The inverse of a 3×3 matrix by cofactors, or `None` when it is singular or not finite.
pub(crate) fn mat_inverse<T: Real>(m: Matrix3<T>) -> Option<Matrix3<T>> {
    let cof = |r0: usize, r1: usize, c0: usize, c1: usize| m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
    // adj[i][j] = cofactor of m[j][i].
    let adj = [
        [cof(1, 2, 1, 2), -cof(0, 2, 1, 2), cof(0, 1, 1, 2)],
        [-cof(1, 2, 0, 2), cof(0, 2, 0, 2), -cof(0, 1, 0, 2)],
        [cof(1, 2, 0, 1), -cof(0, 2, 0, 1), cof(0, 1, 0, 1)],
    ];
    let det = m[0][0] * adj[0][0] + m[0][1] * adj[1][0] + m[0][2] * adj[2][0];
    if det == T::zero() || !det.is_finite() {
        return None;
    }
    let inv = mat_scale(adj, T::one() / det);
    inv.iter().flatten().all(|x| x.is_finite()).then_some(inv)
}

/// The four Jacobians over slices of rotation vectors, `out[i] = J(phi[i])`, in parallel
/// for large inputs (as [`crate::batch`]). A `phi` of length 1 is broadcast.
///
/// ```
/// use quatkit::so3;
/// let phi = [[0.1, 0.2, 0.3], [0.0, 0.0, 3.0]];
/// let mut out = [[[0.0; 3]; 3]; 2];
/// so3::batch::left_jacobian(&phi, &mut out)?;
/// assert_eq!(out[1], so3::left_jacobian(phi[1]));
/// # Ok::<(), quatkit::Error>(())
/// ```
pub mod batch {
    use super::*;
    use crate::batch::kernel::try_map1;
    use crate::batch::Output;
    use crate::error::{check_finite, Error};

    /// `Ok(j)` when every entry is finite, else [`Error::Overflow`] naming `φ`.
    fn finite<T: Real>(what: &'static str, phi: [T; 3], j: Matrix3<T>) -> Result<Matrix3<T>, Error> {
        if j.iter().flatten().all(|x| x.is_finite()) {
            Ok(j)
        } else {
            Err(Error::Overflow { what, value: format!("φ = {}", crate::error::nums(&phi)) })
        }
    }

    /// `out[i] = J_l(phi[i])` ([`super::left_jacobian`]).
    ///
    /// # Errors
    /// [`Error::AtIndex`] around [`Error::NonFinite`] for the first non-finite vector, or
    /// [`Error::Overflow`] for one whose Jacobian has an entry beyond the largest float (the
    /// inverses near `θ = 2πk`); [`Error::LengthMismatch`] if `phi` has neither length 1 nor
    /// `out.len()`.
    ///
    /// ```
    /// let mut out = [[[0.0f32; 3]; 3]; 1];
    /// quatkit::so3::batch::left_jacobian(&[[0.0, 0.0, 0.0]], &mut out)?;
    /// assert_eq!(out[0][1][1], 1.0);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn left_jacobian<T: Real>(phi: &[[T; 3]], out: impl Output<Matrix3<T>>) -> Result<(), Error> {
        try_map1(("rotation vectors", phi), out, |p| {
            check_finite("left_jacobian", &p)?;
            finite("left_jacobian", p, super::left_jacobian(p))
        })
    }

    /// `out[i] = J_r(phi[i])` ([`super::right_jacobian`]).
    ///
    /// # Errors
    /// As [`left_jacobian`].
    ///
    /// ```
    /// let mut out = [[[0.0; 3]; 3]; 1];
    /// let err = quatkit::so3::batch::right_jacobian(&[[f64::NAN, 0.0, 0.0]], &mut out).unwrap_err();
    /// assert_eq!(err.index(), Some(0));
    /// ```
    pub fn right_jacobian<T: Real>(phi: &[[T; 3]], out: impl Output<Matrix3<T>>) -> Result<(), Error> {
        try_map1(("rotation vectors", phi), out, |p| {
            check_finite("right_jacobian", &p)?;
            finite("right_jacobian", p, super::right_jacobian(p))
        })
    }

    /// `out[i] = J_l⁻¹(phi[i])` ([`super::left_jacobian_inv`]; finite for `‖φ‖ < 2π`).
    ///
    /// # Errors
    /// As [`left_jacobian`].
    ///
    /// ```
    /// let mut out = [[[0.0; 3]; 3]; 2];
    /// quatkit::so3::batch::left_jacobian_inv(&[[0.0, 0.0, 1.0]], &mut out)?; // broadcast
    /// assert_eq!(out[0], out[1]);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn left_jacobian_inv<T: Real>(phi: &[[T; 3]], out: impl Output<Matrix3<T>>) -> Result<(), Error> {
        try_map1(("rotation vectors", phi), out, |p| {
            check_finite("left_jacobian_inv", &p)?;
            finite("left_jacobian_inv", p, super::left_jacobian_inv(p))
        })
    }

    /// `out[i] = J_r⁻¹(phi[i])` ([`super::right_jacobian_inv`]; finite for `‖φ‖ < 2π`).
    ///
    /// # Errors
    /// As [`left_jacobian`].
    ///
    /// ```
    /// let mut out = [[[0.0; 3]; 3]; 3];
    /// let err = quatkit::so3::batch::right_jacobian_inv(&[[0.0; 3]; 2], &mut out).unwrap_err();
    /// assert!(matches!(err, quatkit::Error::LengthMismatch { expected: 3, found: 2, .. }));
    /// ```
    pub fn right_jacobian_inv<T: Real>(phi: &[[T; 3]], out: impl Output<Matrix3<T>>) -> Result<(), Error> {
        try_map1(("rotation vectors", phi), out, |p| {
            check_finite("right_jacobian_inv", &p)?;
            finite("right_jacobian_inv", p, super::right_jacobian_inv(p))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Matrix3<f64>, b: Matrix3<f64>, tol: f64) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() <= tol))
    }

    /// `[θ, a, b, c, a'/θ, b'/θ]` at the exact f64 `θ`, from mpmath (60-term Taylor series
    /// below θ = 1, closed forms above, 80 digits); generator in `tests/so3.rs`.
    #[rustfmt::skip]
    const COEFFS: [[f64; 6]; 17] = [
        [1e-300, 0.5, 0.16666666666666666, 0.08333333333333333, -0.08333333333333333, -0.016666666666666666],
        [1e-08, 0.5, 0.16666666666666666, 0.08333333333333333, -0.08333333333333333, -0.016666666666666666],
        [0.001, 0.4999999583333347, 0.16666665833333352, 0.08333333472222225, -0.08333332777777792, -0.01666666587301589],
        [0.1, 0.4995834721974234, 0.1665833531718477, 0.08334722552992746, -0.08327779265652578, -0.016658731811968912],
        [0.5, 0.48966975243850913, 0.16459569116637598, 0.0836826353540599, -0.08195371067444908, -0.016469284242475433],
        [1.0, 0.4596976941318603, 0.1585290151921035, 0.08475613914377404, -0.07792440345582406, -0.0158893514444502],
        [1.5, 0.4130056881476876, 0.14889037433953942, 0.08663572826131866, -0.07156209713748396, -0.014962415498191417],
        [1.999999, 0.3540368358491242, 0.1363378491351635, 0.08947683921947683, -0.06335619407808879, -0.01374419163327977],
        [2.0, 0.3540367091367856, 0.1363378216467898, 0.08947684601641732, -0.06335617621518258, -0.013744188950895941],
        [2.000001, 0.3540365824244193, 0.1363377941584077, 0.08947685281336268, -0.06335615835227142, -0.013744186268511229],
        [2.5, 0.2881829784875094, 0.12169778277734679, 0.09354531654909429, -0.05391633589334979, -0.012305659175124953],
        [3.0, 0.2211102774000495, 0.10588444414593084, 0.09929197039400237, -0.04390895023483073, -0.010727006115304782],
        [3.141591653589793, 0.20264249629082423, 0.10132121589387222, 0.10132116856794056, -0.041063949051421744, -0.010265985522447911],
        [core::f64::consts::PI, 0.20264236728467555, 0.10132118364233778, 0.10132118364233778, -0.041063929018737344, -0.010265982254684336],
        [4.0, 0.10335272630397574, 0.07432503898918638, 0.11970719429503572, -0.024744129777183346, -0.007476399416473962],
        [5.0, 0.02865351258147095, 0.04767139419730511, 0.17386481283041513, -0.009963675203822783, -0.004574426800417775],
        [6.0, 0.0011063809263787217, 0.029071368047217248, 0.6123821570639889, -0.0013550558764605118, -0.0023918812004242508],
    ];

    #[test]
    fn coefficients_against_mpmath() {
        // Relative errors in ulp (measured: 1.4, 0.7, 0.8, 0.8, 3.0); b'/θ above θ = 2 loses
        // a little to the cancellation in (a − 3b).
        let bounds = [2.0, 2.0, 2.0, 2.0, 4.0];
        let mut worst = [0.0f64; 5];
        for row in COEFFS {
            let t = row[0];
            let (da, db) = coeff_derivatives(t);
            let got = [coeff_a(t), coeff_b(t), coeff_c(t), da, db];
            for k in 0..5 {
                let e = ((got[k] - row[k + 1]) / row[k + 1]).abs() / f64::EPSILON;
                worst[k] = worst[k].max(e);
                assert!(e <= bounds[k], "coefficient {k} at θ = {t}: {e} ulp");
            }
        }
        println!("[accuracy] so3 coefficients a, b, c, a'/θ, b'/θ: worst {worst:?} ulp");
    }

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        for t in [SERIES_LIMIT * (1.0 - 1e-12), SERIES_LIMIT, SERIES_LIMIT * (1.0 + 1e-12)] {
            let b = (t - t.sin()) / (t * t * t);
            assert!((coeff_b(t) / b - 1.0).abs() < 4e-16, "b at {t}");
            let x = t / 2.0;
            let c = (1.0 - x * x.cos() / x.sin()) / (t * t);
            assert!((coeff_c(t) / c - 1.0).abs() < 8e-16, "c at {t}: {} vs {c}", coeff_c(t));
            let a = coeff_a(t);
            let (da, db) = coeff_derivatives(t);
            assert!((da / ((t.sin() / t - 2.0 * a) / (t * t)) - 1.0).abs() < 1e-15, "a' at {t}");
            assert!((db / ((a - 3.0 * b) / (t * t)) - 1.0).abs() < 2e-15, "b' at {t}");
        }
    }

    #[test]
    fn vector_forms_match_the_matrices() {
        let phi = [0.7f64, -1.9, 0.4];
        let v = [0.2, 0.5, -1.3];
        let a = left_jacobian_times(phi, v);
        let b = mat_vec(left_jacobian(phi), v);
        let c = right_jacobian_inv_times(phi, v);
        let d = mat_vec(right_jacobian_inv(phi), v);
        let e = left_jacobian_rate_term(phi, v);
        let f = mat_vec(left_jacobian_derivative(phi, v), v);
        for i in 0..3 {
            assert!((a[i] - b[i]).abs() < 1e-15 && (c[i] - d[i]).abs() < 1e-15 && (e[i] - f[i]).abs() < 1e-15);
        }
    }

    #[test]
    fn rate_term_jacobian_by_finite_differences() {
        for phi in [[0.7f64, -1.9, 0.4], [1e-3, 2e-3, 0.0], [0.0, 0.0, 3.0]] {
            let v = [0.2, 0.5, -1.3];
            let jac = left_jacobian_rate_term_jacobian(phi, v);
            let h = 1e-6_f64;
            for j in 0..3 {
                let mut p = v;
                let mut m = v;
                p[j] += h;
                m[j] -= h;
                let (fp, fm) = (left_jacobian_rate_term(phi, p), left_jacobian_rate_term(phi, m));
                for i in 0..3 {
                    assert!((jac[i][j] - (fp[i] - fm[i]) / (2.0 * h)).abs() < 1e-9, "{phi:?} {i} {j}");
                }
            }
        }
    }

    #[test]
    fn unit_axis_forms_match_the_ordinary_ones() {
        // at θ = 1e5 both forms are valid: they agree to rounding (relative to the entries)
        for phi in [[6e4f64, 0.0, -8e4], [1e5, 2e4, 3e3], [0.0, 0.0, 70000.0]] {
            let theta = vec3::norm(phi);
            let pairs = [
                (large_jacobian(phi, Kind::Left).unwrap(), jacobian_form(phi, coeff_a(theta), coeff_b(theta))),
                (large_jacobian(phi, Kind::Right).unwrap(), jacobian_form(phi, -coeff_a(theta), coeff_b(theta))),
                (large_jacobian(phi, Kind::LeftInv).unwrap(), jacobian_form(phi, -0.5, coeff_c(theta))),
                (large_jacobian(phi, Kind::RightInv).unwrap(), jacobian_form(phi, 0.5, coeff_c(theta))),
            ];
            for (a, b) in pairs {
                let size = b.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
                assert!(close(a, b, 64.0 * f64::EPSILON * size), "{phi:?}: {a:?} vs {b:?}");
            }
            let v = [0.3, -1.0, 0.5];
            let a = large_jacobian_derivative(phi, v).unwrap();
            let (ca, cb) = (coeff_a(theta), coeff_b(theta));
            let (da, db) = coeff_derivatives(theta);
            let d = vec3::dot(phi, v);
            let (big, small) = (hat(phi), hat(v));
            let big2 = mat_mul(big, big);
            let anti = mat_add(mat_mul(small, big), mat_mul(big, small));
            let b: Matrix3<f64> = core::array::from_fn(|i| core::array::from_fn(|j| d * (da * big[i][j] + db * big2[i][j]) + ca * small[i][j] + cb * anti[i][j]));
            assert!(close(a, b, 1e-12), "{phi:?}: {a:?} vs {b:?}");
        }
    }

    #[test]
    fn inverse_by_cofactors() {
        let m = left_jacobian([0.3, 2.0, -1.0]);
        let inv = mat_inverse(m).unwrap();
        assert!(close(mat_mul(m, inv), mat_identity(), 1e-15));
        assert!(close(inv, left_jacobian_inv([0.3, 2.0, -1.0]), 1e-15));
        assert!(mat_inverse([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]]).is_none());
    }
}
