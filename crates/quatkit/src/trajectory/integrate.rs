//! Integration of angular velocity: `q̇ = ½ [0, ω] q` (world frame) or `q̇ = ½ q [0, ω]`
//! (body frame), from samples or from a function of time.

use super::keyframes::validate_times;
use super::Frame;
use crate::error::{check_finite, nums, Error, Num};
use crate::real::{vec3, Real};
use crate::Rotation;

/// `q ← Exp(φ) q` (world) or `q ← q Exp(φ)` (body); the product is renormalised (unit to
/// 2 ulp, as every composition), so no drift accumulates over many steps.
#[inline]
fn advance<T: Real>(q: Rotation<T>, phi: [T; 3], frame: Frame) -> Rotation<T> {
    let step = Rotation::from_rotvec_unchecked(phi);
    match frame {
        Frame::World => step * q,
        Frame::Body => q * step,
    }
}

/// `Ok` when the rotation vector of step `k` is finite, else [`Error::Overflow`]: `ω Δt`
/// beyond the largest float has no meaningful angle.
fn check_step<T: Real>(what: &'static str, k: usize, phi: &[T; 3]) -> Result<(), Error> {
    if phi.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::Overflow { what, value: format!("the rotation vector ω Δt of the step from times[{k}] to times[{}]", k + 1) })
    }
}

fn check_common<T: Real>(what: &'static str, times: &[T], initial: Rotation<T>, out_len: usize) -> Result<(), Error> {
    validate_times(what, "times", times, 1)?;
    if out_len != times.len() {
        return Err(Error::LengthMismatch { what: "output rotations (one per time)", expected: times.len(), found: out_len });
    }
    check_finite("initial rotation", &initial.to_array())?;
    // A step t_{k+1} − t_k beyond the largest float: ω Δt has no meaningful angle (it is far
    // beyond 2π/ε), so it is an error rather than a rotation made of rounding noise.
    if let Some(k) = (1..times.len()).find(|&k| !(times[k] - times[k - 1]).is_finite()) {
        return Err(Error::Overflow {
            what,
            value: format!(
                "the time step times[{k}] − times[{}] = {} − ({})",
                k - 1,
                Num(times[k]),
                Num(times[k - 1])
            ),
        });
    }
    Ok(())
}

/// Integrates sampled angular velocity, held constant over each step: on
/// `[t_k, t_{k+1})` the rate is `omega[k]`, and the exact solution of the kinematics is
///
/// `q_{k+1} = Exp(ω_k Δt_k) q_k` (world frame, `q̇ = ½ ω q`), or
/// `q_{k+1} = q_k Exp(ω_k Δt_k)` (body frame, `q̇ = ½ q ω`),
///
/// with `q_0 = initial` (use [`Rotation::identity`] for none) and `Δt_k = t_{k+1} − t_k`.
/// `out[k]` is `q(t_k)` as `[w, x, y, z]`; the last sample of `omega` is not used (it would
/// act after `t_n`). Each step is one exponential and one product, renormalised (every
/// rotation written is unit to 2 ulp): the error is rounding only, a few `10⁻¹⁶` rad per
/// step at most (measured: well below `n·10⁻¹⁶` after `n` steps, see `tests/trajectory.rs`).
/// Steps of `5e-324` are fine (a rotation by `ω·5e-324`: the identity to rounding), and so
/// are huge finite rotation vectors `ω Δt`.
///
/// # Errors
/// [`Error::TooFew`] for no times; [`Error::AtIndex`] around [`Error::NonFinite`] for a
/// non-finite time or sample; [`Error::TimesNotIncreasing`]; [`Error::LengthMismatch`]
/// unless `omega` and `out` have `times.len()` entries; [`Error::NonFinite`] for a
/// non-finite `initial`; [`Error::Overflow`] for a time step `t_{k+1} − t_k`, or a rotation
/// vector `ω_k Δt_k`, beyond the largest float (`[−1.7e308, 1.7e308]`).
///
/// ```
/// use quatkit::trajectory::{integrate_angular_velocity, Frame};
/// use quatkit::{Quaternion, Rotation};
/// let times = [0.0, 0.5, 1.0, 1.5];
/// let omega = [[0.0, 0.0, 1.0]; 4]; // 1 rad/s about z
/// let mut q = [[0.0; 4]; 4];
/// integrate_angular_velocity(&omega, &times, Rotation::identity(), Frame::World, &mut q)?;
/// let end = Rotation::from_quaternion_unchecked(Quaternion::from_array(q[3]));
/// assert!(end.angle_to(Rotation::from_rotvec([0.0, 0.0, 1.5])?) < 1e-15);
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn integrate_angular_velocity<T: Real>(
    omega: &[[T; 3]],
    times: &[T],
    initial: Rotation<T>,
    frame: Frame,
    out: &mut [[T; 4]],
) -> Result<(), Error> {
    const WHAT: &str = "integrate_angular_velocity";
    check_common(WHAT, times, initial, out.len())?;
    if omega.len() != times.len() {
        return Err(Error::LengthMismatch { what: "omega (one sample per time)", expected: times.len(), found: omega.len() });
    }
    for (i, w) in omega.iter().enumerate() {
        check_finite(WHAT, w).map_err(|e| e.at(i))?;
    }
    let mut q = initial;
    out[0] = q.to_array();
    for k in 0..times.len() - 1 {
        let dt = times[k + 1] - times[k];
        let phi = vec3::scale(omega[k], dt);
        check_step(WHAT, k, &phi)?;
        q = advance(q, phi, frame);
        out[k + 1] = q.to_array();
    }
    Ok(())
}

/// [`try_integrate_angular_velocity_fn`] for an infallible `omega(t)`.
///
/// # Errors
/// As [`try_integrate_angular_velocity_fn`].
///
/// ```
/// use quatkit::trajectory::{integrate_angular_velocity_fn, Frame};
/// use quatkit::{Quaternion, Rotation};
/// // ω(t) = (0, 0, 2t): the angle about z is t².
/// let times = [0.0, 0.5, 1.0];
/// let mut q = [[0.0; 4]; 3];
/// integrate_angular_velocity_fn(|t: f64| [0.0, 0.0, 2.0 * t], &times, Rotation::identity(), Frame::World, None, &mut q)?;
/// let end = Rotation::from_quaternion_unchecked(Quaternion::from_array(q[2]));
/// assert!(end.angle_to(Rotation::from_rotvec([0.0, 0.0, 1.0])?) < 1e-15);
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn integrate_angular_velocity_fn<T: Real>(
    mut omega: impl FnMut(T) -> [T; 3],
    times: &[T],
    initial: Rotation<T>,
    frame: Frame,
    max_step: Option<T>,
    out: &mut [[T; 4]],
) -> Result<(), Error> {
    try_integrate_angular_velocity_fn(|t| Ok::<_, Error>(omega(t)), times, initial, frame, max_step, out)
}

/// Integrates `q̇ = ½ ω(t) q` ([`Frame::World`]) or `q̇ = ½ q ω(t)` ([`Frame::Body`]) for a
/// function `omega(t) → [ωx, ωy, ωz]` (rad/s), from `q(t₀) = initial`, writing `q(t_k)` to
/// `out[k]` as `[w, x, y, z]`.
///
/// **Method**: the 4th-order Magnus integrator with two Gauss points (Iserles & Nørsett,
/// *On the solution of linear differential equations in Lie groups*, 1999; Blanes, Casas,
/// Oteo & Ros, *The Magnus expansion and some of its applications*, Phys. Rep. 2009): on a
/// step `[t, t + h]`, with `ω₁, ω₂ = ω(t + (½ ∓ √3/6) h)`,
///
/// `Ω = h/2 (ω₁ + ω₂) + (√3/12) h² (ω₂ × ω₁)`, `q ← Exp(Ω) q` (world), and
/// `Ω = h/2 (ω₁ + ω₂) + (√3/12) h² (ω₁ × ω₂)`, `q ← q Exp(Ω)` (body),
///
/// (the commutator term is `[A₂, A₁]` for `A = ω^`, resp. `A = −ω^` acting on `qᵀ`). It
/// stays on the unit sphere by construction (renormalised for rounding only), costs two
/// evaluations of `omega` per step, and its global error is `O(h⁴)` (measured order ≈ 4 in
/// `tests/trajectory.rs`). Each interval `[t_k, t_{k+1}]` is one step, or
/// `⌈Δt_k / max_step⌉` equal steps when `max_step` is given.
///
/// `omega` may fail (a Python callable raising): its error is returned as it is. The
/// error type `E` only needs `From<quatkit::Error>`.
///
/// # Errors
/// From `omega`; and, converted to `E`: [`Error::TooFew`] for no times, [`Error::AtIndex`]
/// around [`Error::NonFinite`] for a non-finite time, [`Error::TimesNotIncreasing`],
/// [`Error::LengthMismatch`] unless `out` has `times.len()` entries, [`Error::NonFinite`]
/// for a non-finite `initial` or a non-finite value of `omega` (naming `t`),
/// [`Error::InvalidArgument`] for a `max_step` that is not positive and finite or that asks
/// for more than 2³² steps in one interval, [`Error::Overflow`] for a time step or a step's
/// rotation vector beyond the largest float (as [`integrate_angular_velocity`]). Every rotation written is unit to 2 ulp.
///
/// ```
/// use quatkit::trajectory::{try_integrate_angular_velocity_fn, Frame};
/// use quatkit::{Error, Rotation};
/// let mut q = [[0.0; 4]; 2];
/// let failing = |t: f64| if t > 0.5 { Err(Error::InvalidArgument { what: "omega", message: "no data".into() }) } else { Ok([0.0; 3]) };
/// let err = try_integrate_angular_velocity_fn(failing, &[0.0, 1.0], Rotation::identity(), Frame::Body, None, &mut q);
/// assert!(err.is_err());
/// ```
pub fn try_integrate_angular_velocity_fn<T: Real, E: From<Error>>(
    mut omega: impl FnMut(T) -> Result<[T; 3], E>,
    times: &[T],
    initial: Rotation<T>,
    frame: Frame,
    max_step: Option<T>,
    out: &mut [[T; 4]],
) -> Result<(), E> {
    const WHAT: &str = "integrate_angular_velocity_fn";
    check_common(WHAT, times, initial, out.len())?;
    if let Some(m) = max_step {
        if !(m > T::zero() && m.is_finite()) {
            return Err(Error::InvalidArgument { what: "max_step", message: format!("must be positive and finite, got {}", Num(m)) }.into());
        }
    }
    let sqrt3 = T::lit(3.0).sqrt();
    let (c1, c2) = (T::lit(0.5) - sqrt3 / T::lit(6.0), T::lit(0.5) + sqrt3 / T::lit(6.0));
    let k12 = sqrt3 / T::lit(12.0);
    let mut eval = |t: T| -> Result<[T; 3], E> {
        let w = omega(t)?;
        if w.iter().all(|x| x.is_finite()) {
            Ok(w)
        } else {
            Err(Error::NonFinite { what: "angular velocity function", value: format!("omega({}) = {}", Num(t), nums(&w)) }.into())
        }
    };
    let mut q = initial;
    out[0] = q.to_array();
    for k in 0..times.len() - 1 {
        let (t0, t1) = (times[k], times[k + 1]);
        let span = t1 - t0;
        let steps = match max_step {
            None => 1usize,
            Some(m) => {
                let s = (span / m).ceil();
                if s > T::lit(4294967296.0) {
                    return Err(Error::InvalidArgument {
                        what: "max_step",
                        message: format!(
                            "{} asks for {} steps over [{}, {}] (at most 2^32 per interval)",
                            Num(m),
                            Num(s),
                            Num(t0),
                            Num(t1)
                        ),
                    }
                    .into());
                }
                s.to_usize().unwrap_or(1).max(1)
            }
        };
        let h = span / T::from(steps).unwrap_or(T::one());
        for j in 0..steps {
            // Step start as t0 + j h (no accumulated sum); the last step ends exactly at t1.
            let start = t0 + T::from(j).unwrap_or(T::zero()) * h;
            let h = if j + 1 == steps { t1 - start } else { h };
            let (w1, w2) = (eval(start + c1 * h)?, eval(start + c2 * h)?);
            let comm = match frame {
                Frame::World => vec3::cross(w2, w1),
                Frame::Body => vec3::cross(w1, w2),
            };
            let half = h * T::lit(0.5);
            // (k12 h)(h c): no ∞·0 when h² overflows and the commutator is zero
            let kh = k12 * h;
            let phi: [T; 3] = core::array::from_fn(|i| half * (w1[i] + w2[i]) + kh * (h * comm[i]));
            check_step(WHAT, k, &phi)?;
            q = advance(q, phi, frame);
        }
        out[k + 1] = q.to_array();
    }
    Ok(())
}
