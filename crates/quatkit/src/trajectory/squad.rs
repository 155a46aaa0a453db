//! [`Squad`]: Shoemake's spherical quadrangle interpolation, C¹ through keyframes.

use super::keyframes::{body_delta, Keyframes};
use super::{sealed, Interpolator, Motion, Order};
use crate::convert::rotvec::log_unit;
use crate::error::Error;
use crate::real::{vec3, Real};
use crate::so3::{left_jacobian_rate_term, left_jacobian_times, right_jacobian_inv_times};
use crate::Rotation;

/// Squad (Shoemake, *Animating rotation with quaternion curves*, SIGGRAPH 1985, and
/// *Quaternion calculus and fast animation*, SIGGRAPH course notes 1987): on segment `i`,
/// with `x = (t − tᵢ)/hᵢ ∈ [0, 1]`,
///
/// `q(t) = Slerp(Slerp(qᵢ, qᵢ₊₁, x), Slerp(aᵢ, bᵢ₊₁, x), 2x(1 − x))`.
///
/// **Control points.** Shoemake's `sᵢ = qᵢ exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4)` makes the
/// curve C¹ in `x`, hence in `t` only for evenly spaced keys. quatkit takes one tangent per
/// key, the body-frame rate `Vᵢ` of the parabola through the three neighbouring keys
/// (`φᵢ = Log(qᵢ* qᵢ₊₁)`):
///
/// `Vᵢ = (hᵢ₋₁ φᵢ/hᵢ + hᵢ φᵢ₋₁/hᵢ₋₁)/(hᵢ₋₁ + hᵢ)`, and `V₀ = φ₀/h₀`, `Vₙ = φₙ₋₁/hₙ₋₁` at the ends,
///
/// and the control points `aᵢ = qᵢ Exp((hᵢVᵢ − φᵢ)/2)` (leaving key `i`) and
/// `bᵢ₊₁ = qᵢ₊₁ Exp((φᵢ − hᵢVᵢ₊₁)/2)` (arriving at key `i + 1`), so that the body rate is `Vᵢ`
/// on both sides of every knot: the angular velocity is continuous (C¹), equal to
/// `R(qᵢ) Vᵢ` at key `i`. For evenly spaced keys `aᵢ = bᵢ = sᵢ`, Shoemake's squad exactly;
/// at the ends `a₀ = q₀`, `bₙ = qₙ`, Shoemake's choice. With **two keys** Squad is Slerp.
///
/// Squad's construction needs its control points within π of their keys. With large
/// rotations between very unevenly spaced keys the parabola's tangent would put them further
/// (a fast short segment next to a long one); the tangent is then moved, along the line
/// between the two neighbouring rates `φᵢ₋₁/hᵢ₋₁` and `φᵢ/hᵢ`, towards the slower one just
/// enough (it is continuous in the keys, and still one tangent per key, so C¹ holds).
///
/// The Slerp between the keys is on the shortest path (the keys are aligned); the two
/// others — between the control points, and between the two moving points — follow `Log` of
/// the quaternion ratio as it is (no sign flip), Shoemake's `slerp` without inversion: a flip
/// would break the curve (or its tangent at the keys) where the two points pass 90° apart on
/// the quaternion sphere.
///
/// **Derivatives** are analytic. With `A = qᵢ Exp(xφᵢ)`, `B = aᵢ Exp(xψᵢ)`
/// (`ψᵢ = Log(aᵢ* bᵢ₊₁)`), `X = A* B`, `W = Log X`, `u = 2x(1 − x)` and `v = uW`:
/// `Ẇ = J_r⁻¹(W)(ψ − R(X)ᵀφ)`, `v̇ = u̇W + uẆ`, and `ω = R(A)(φ + J_l(v) v̇)/hᵢ`; the
/// acceleration differentiates that once more, `ω̇ = R(A)(φ × J_l v̇ + J_l v̈ + J̇_l v̇)/hᵢ²`
/// (see [`crate::so3::left_jacobian_derivative`]). The angular acceleration jumps at knots.
///
/// ```
/// use quatkit::trajectory::{Interpolator, Squad};
/// use quatkit::Rotation;
/// let keys = [[0.0f64, 0.0, 0.0], [0.4, 0.0, 0.0], [0.4, 0.5, 0.0], [0.0, 0.5, 0.3]]
///     .map(|v| Rotation::from_rotvec(v).unwrap());
/// let squad = Squad::new(&[0.0, 1.0, 1.5, 3.0], &keys)?;
/// let (w_left, w_right) = (squad.angular_velocity(1.5 - 1e-9)?, squad.angular_velocity(1.5)?);
/// assert!((0..3).all(|k| (w_left[k] - w_right[k]).abs() < 1e-7)); // C¹
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Squad<T> {
    frames: Keyframes<T>,
    segments: Vec<SquadSegment<T>>,
}

#[derive(Clone, Copy, Debug)]
struct SquadSegment<T> {
    /// `φᵢ = Log(qᵢ* qᵢ₊₁)`, body frame.
    phi: [T; 3],
    /// `aᵢ`, the control point leaving key `i`.
    a: Rotation<T>,
    /// `ψᵢ = Log(aᵢ* bᵢ₊₁)` of the quaternions as they are (so `aᵢ Exp(ψᵢ) = +bᵢ₊₁`).
    psi: [T; 3],
}

impl<T: Real> Squad<T> {
    /// Squad through `rotations[i]` at `times[i]`.
    ///
    /// # Errors
    /// As [`Slerp::new`](super::Slerp::new): [`Error::LengthMismatch`], [`Error::TooFew`]
    /// (fewer than two keys), [`Error::AtIndex`] around [`Error::NonFinite`],
    /// [`Error::TimesNotIncreasing`]; [`Error::Overflow`] for steps so uneven (`1e-40` next to
    /// `1` in `f32`) that the tangents are beyond the floating-point range.
    ///
    /// ```
    /// use quatkit::{trajectory::Squad, Error, Rotation};
    /// let err = Squad::new(&[0.0], &[Rotation::<f64>::identity()]).unwrap_err();
    /// assert!(matches!(err, Error::TooFew { needed: 2, found: 1, .. }));
    /// ```
    pub fn new(times: &[T], rotations: &[Rotation<T>]) -> Result<Self, Error> {
        let frames = Keyframes::new("Squad", times, rotations)?;
        let keys = frames.keys();
        let n = frames.segments();
        let h: Vec<T> = (0..n).map(|i| frames.step(i)).collect();
        let phi: Vec<[T; 3]> = (0..n).map(|i| body_delta(keys[i], keys[i + 1])).collect();
        // Body-frame tangents Vᵢ (rotation vector per unit time) at the keys.
        let tangent = |i: usize| -> [T; 3] {
            if i == 0 {
                phi[0].map(|x| x / h[0])
            } else if i == n {
                phi[n - 1].map(|x| x / h[n - 1])
            } else {
                // V = (1 − μ) c_l + μ c_r between the neighbouring segment rates, μ = h_l/(h_l + h_r)
                // (the parabola), moved towards the slower side if needed so that the control
                // points stay within π of the key: |out| = h_r (1 − μ) d/2 ≤ π, |in| = h_l μ d/2 ≤ π.
                let (hl, hr) = (h[i - 1], h[i]);
                let (cl, cr) = (phi[i - 1].map(|x| x / hl), phi[i].map(|x| x / hr));
                let d = vec3::norm(core::array::from_fn(|k| cr[k] - cl[k]));
                let mut mu = hl / (hl + hr);
                if d > T::zero() {
                    let two_pi = T::lit(2.0) * T::PI();
                    mu = mu.max(T::one() - two_pi / (hr * d)).min(two_pi / (hl * d));
                }
                core::array::from_fn(|k| (T::one() - mu) * cl[k] + mu * cr[k])
            }
        };
        let half = T::lit(0.5);
        let segments: Vec<SquadSegment<T>> = (0..n)
            .map(|i| {
                let (v0, v1) = (tangent(i), tangent(i + 1));
                let out: [T; 3] = core::array::from_fn(|k| (h[i] * v0[k] - phi[i][k]) * half);
                let inn: [T; 3] = core::array::from_fn(|k| (phi[i][k] - h[i] * v1[k]) * half);
                let a = keys[i] * Rotation::from_rotvec_unchecked(out);
                let b = keys[i + 1] * Rotation::from_rotvec_unchecked(inn);
                // ψ as is (no canonical sign): B(1) must be +bᵢ₊₁ for the tangent at key i + 1.
                SquadSegment { phi: phi[i], a, psi: log_unit((a.inverse() * b).quaternion()) }
            })
            .collect();
        // Steps whose ratio is beyond the floating-point range (1e-40 next to 1 in f32) make the
        // tangents Δ/h overflow: a clear error here rather than non-finite control points.
        let finite = |v: &[T]| v.iter().all(|x| x.is_finite());
        if let Some(i) = segments.iter().position(|s| !(finite(&s.a.to_array()) && finite(&s.psi))) {
            return Err(Error::Overflow {
                what: "Squad",
                value: format!(
                    "the control points of segment {i}: the key steps are too uneven (their rates are beyond the floating-point range)"
                ),
            });
        }
        Ok(Squad { frames, segments })
    }
}

impl<T: Real> sealed::Segments<T> for Squad<T> {
    fn keyframes(&self) -> &Keyframes<T> {
        &self.frames
    }

    fn name(&self) -> &'static str {
        "Squad"
    }

    fn eval(&self, i: usize, s: T, order: Order) -> Motion<T> {
        let seg = &self.segments[i];
        let h = self.frames.step(i);
        let x = s / h;
        let two = T::lit(2.0);
        let a = self.frames.keys()[i] * Rotation::from_rotvec_unchecked(vec3::scale(seg.phi, x));
        let b = seg.a * Rotation::from_rotvec_unchecked(vec3::scale(seg.psi, x));
        let ratio = a.inverse() * b;
        let w = log_unit(ratio.quaternion());
        let u = two * x * (T::one() - x);
        let v = vec3::scale(w, u);
        let mut m = Motion {
            rotation: a * Rotation::from_rotvec_unchecked(v),
            angular_velocity: [T::zero(); 3],
            angular_acceleration: [T::zero(); 3],
        };
        if order == Order::Rotation {
            return m;
        }
        let du = two - T::lit(4.0) * x;
        let rt_phi = ratio.apply_inverse(seg.phi); // R(X)ᵀ φ
        let rate_x: [T; 3] = core::array::from_fn(|k| seg.psi[k] - rt_phi[k]); // body rate of X
        let dw = right_jacobian_inv_times(w, rate_x);
        let dv: [T; 3] = core::array::from_fn(|k| du * w[k] + u * dw[k]);
        let jdv = left_jacobian_times(v, dv);
        let g = vec3::add(seg.phi, jdv);
        m.angular_velocity = a.apply(g).map(|c| c / h);
        if order == Order::AngularVelocity {
            return m;
        }
        // d/dx of the body rate of X, and of Ẇ = J_r⁻¹(W) Ω_X through Ω_X = J_r(W) Ẇ:
        // Ω̇_X = J_r(W) Ẅ + (d/dx J_r(W)) Ẇ, with (d/dx J_r(W)) Ẇ = −(d/dx J_l)(−W, −Ẇ)(−Ẇ).
        let drate_x = vec3::cross(rate_x, rt_phi);
        let jr_dot = left_jacobian_rate_term([-w[0], -w[1], -w[2]], [-dw[0], -dw[1], -dw[2]]);
        let ddw = right_jacobian_inv_times(w, core::array::from_fn(|k| drate_x[k] + jr_dot[k]));
        let ddv: [T; 3] = core::array::from_fn(|k| -T::lit(4.0) * w[k] + two * du * dw[k] + u * ddw[k]);
        let jddv = left_jacobian_times(v, ddv);
        let jl_dot = left_jacobian_rate_term(v, dv);
        let cross = vec3::cross(seg.phi, jdv);
        let dg: [T; 3] = core::array::from_fn(|k| cross[k] + jddv[k] + jl_dot[k]);
        m.angular_acceleration = a.apply(dg).map(|c| c / (h * h));
        m
    }
}

impl<T: Real> Interpolator<T> for Squad<T> {}

