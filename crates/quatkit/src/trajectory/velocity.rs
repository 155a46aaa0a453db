//! Angular velocity of sampled rotations, by finite differences of the logarithm map.

use super::keyframes::{internal_times, rescale_rate, validate_times};
use super::Frame;
use crate::error::{check_finite, Error, Num};
use crate::real::Real;
use crate::Rotation;

/// `Log(b a*)` on the shortest path: the world-frame rotation vector taking `a` to `b`.
#[inline]
fn delta<T: Real>(a: Rotation<T>, b: Rotation<T>) -> [T; 3] {
    (b * a.inverse()).to_rotvec()
}

/// The derivative at 0 of the parabola through `(0, 0)`, `(d1, f1)`, `(d2, f2)`:
/// `f1 d2/(d1 (d2 − d1)) − f2 d1/(d2 (d2 − d1))`.
#[inline]
fn parabola_slope<T: Real>(d1: T, f1: [T; 3], d2: T, f2: [T; 3]) -> [T; 3] {
    let (w1, w2) = (d2 / (d1 * (d2 - d1)), d1 / (d2 * (d2 - d1)));
    core::array::from_fn(|k| f1[k] * w1 - f2[k] * w2)
}

/// The angular velocity of sampled rotations `rotations[k]` at `times[k]`, written to
/// `out[k]` (rad/s, in `frame`: world, `q̇ = ½ ω q`, or body, `q̇ = ½ q ω`).
///
/// **Method.** Near sample `k`, `q(t) = Exp(θ(t)) q_k` with `θ(t_k) = 0` and, since
/// `J_l(0) = I`, `ω(t_k) = θ̇(t_k)`. The samples give `θ` at the neighbouring times through
/// the logarithm map, `θ(t_j) = Log(q_j q_k*)` (shortest path), and `θ̇(t_k)` is the slope
/// of the parabola through those values:
/// * interior samples (central): `ω_k = (Δ_{k−1} h_k/h_{k−1} + Δ_k h_{k−1}/h_k)/(h_{k−1} + h_k)`
///   with `Δ_j = Log(q_{j+1} q_j*)`, `h_j = t_{j+1} − t_j`;
/// * the first and last samples: the one-sided three-point formula through
///   `q_k, q_{k±1}, q_{k±2}`.
///
/// All of these are **second order**: the error is `O(h²)` (with smooth `q(t)`), at the
/// ends too, for uneven steps as well. With exactly **two samples** both get
/// `Δ₀/h₀`, exact for a constant angular velocity. The samples must be dense enough that
/// neighbours (and, at the ends, samples two apart) are less than π apart; the sign of each
/// quaternion does not matter. Body-frame values are `R(q_k)ᵀ ω_k`.
///
/// # Errors
/// [`Error::LengthMismatch`] unless `rotations` and `out` have `times.len()` entries;
/// [`Error::TooFew`] for fewer than two samples; [`Error::AtIndex`] around
/// [`Error::NonFinite`] for a non-finite time or rotation, or around [`Error::Overflow`] for
/// a rate beyond the largest float (samples `5e-324` apart; times as far apart as `±1e308`
/// are fine); [`Error::TimesNotIncreasing`].
///
/// ```
/// use quatkit::trajectory::{angular_velocity, Frame};
/// use quatkit::Rotation;
/// // A steady spin of 2 rad/s about z, sampled unevenly.
/// let times = [0.0f64, 0.1, 0.25, 0.3];
/// let rotations = times.map(|t| Rotation::from_rotvec([0.0, 0.0, 2.0 * t]).unwrap());
/// let mut w = [[0.0; 3]; 4];
/// angular_velocity(&times, &rotations, Frame::World, &mut w)?;
/// assert!(w.iter().all(|w| (w[2] - 2.0).abs() < 1e-13 && w[0].abs() < 1e-15));
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn angular_velocity<T: Real>(times: &[T], rotations: &[Rotation<T>], frame: Frame, out: &mut [[T; 3]]) -> Result<(), Error> {
    const WHAT: &str = "angular_velocity";
    let n = times.len();
    if rotations.len() != n {
        return Err(Error::LengthMismatch { what: "rotations (one per time)", expected: n, found: rotations.len() });
    }
    if out.len() != n {
        return Err(Error::LengthMismatch { what: "output (one per time)", expected: n, found: out.len() });
    }
    validate_times(WHAT, "samples", times, 2)?;
    for (i, r) in rotations.iter().enumerate() {
        check_finite(WHAT, &r.to_array()).map_err(|e| e.at(i))?;
    }
    // extreme steps (1e308, 5e-324) are differenced in internal time, then scaled back
    let (internal, scale) = internal_times(WHAT, times)?;
    let original = times;
    let times = &internal[..];
    let q = rotations;
    if n == 2 {
        let h = times[1] - times[0];
        let w = delta(q[0], q[1]).map(|x| x / h);
        out[0] = w;
        out[1] = w;
    } else {
        let h = |j: usize| times[j + 1] - times[j];
        // First sample: θ(t₁) = Log(q₁ q₀*), θ(t₂) = Log(q₂ q₀*).
        out[0] = parabola_slope(h(0), delta(q[0], q[1]), h(0) + h(1), delta(q[0], q[2]));
        let mut back = delta(q[0], q[1]); // Δ_{k−1}
        for k in 1..n - 1 {
            let fwd = delta(q[k], q[k + 1]);
            let (hl, hr) = (h(k - 1), h(k));
            let (wl, wr) = (hr / (hl * (hl + hr)), hl / (hr * (hl + hr)));
            out[k] = core::array::from_fn(|c| back[c] * wl + fwd[c] * wr);
            back = fwd;
        }
        // Last sample: θ(t) = Log(q(t) qₙ*) at t_{n−1} and t_{n−2}, at offsets −h, −(h + h').
        let (d1, d2) = (-h(n - 2), -(h(n - 2) + h(n - 3)));
        out[n - 1] = parabola_slope(d1, delta(q[n - 1], q[n - 2]), d2, delta(q[n - 1], q[n - 3]));
    }
    if frame == Frame::Body {
        for (w, r) in out.iter_mut().zip(q) {
            *w = r.apply_inverse(*w);
        }
    }
    for (k, w) in out.iter_mut().enumerate() {
        *w = rescale_rate(*w, scale, 1);
        if !w.iter().all(|x| x.is_finite()) {
            return Err(Error::Overflow { what: WHAT, value: format!("the angular velocity at times[{k}] = {}", Num(original[k])) }.at(k));
        }
    }
    Ok(())
}
