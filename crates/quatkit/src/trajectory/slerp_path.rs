//! [`Slerp`]: piecewise spherical linear interpolation through keyframes.

use super::keyframes::{world_delta, Keyframes};
use super::{sealed, Interpolator, Motion, Order};
use crate::error::Error;
use crate::real::Real;
use crate::Rotation;

/// Slerp through keyframes: on segment `i` (`tᵢ ≤ t ≤ tᵢ₊₁`, `hᵢ = tᵢ₊₁ − tᵢ`),
///
/// `q(t) = Slerp(qᵢ, qᵢ₊₁, (t − tᵢ)/hᵢ) = Exp((t − tᵢ) Δᵢ/hᵢ) qᵢ`, `Δᵢ = Log(qᵢ₊₁ qᵢ*)`,
///
/// the lecture's `(q₁ q₀*)ʰ q₀` on the shortest path, evaluated by
/// [`Rotation::slerp`] (midpoint form, exact at every separation). The angular velocity
/// is constant on each segment, `ω = Δᵢ/hᵢ` (world frame), and the angular acceleration is
/// zero; both jump at the knots (C⁰ only). At a knot the rates are those of the segment that
/// starts there (the last segment's at `tₙ`).
///
/// ```
/// use quatkit::trajectory::{Interpolator, Slerp};
/// use quatkit::Rotation;
/// let keys = [Rotation::identity(), Rotation::from_rotvec([0.0f64, 0.0, 1.0])?, Rotation::from_rotvec([0.0, 1.0, 0.0])?];
/// let path = Slerp::new(&[0.0, 1.0, 3.0], &keys)?;
/// assert!((path.rotation(0.25)?.angle() - 0.25).abs() < 1e-15);
/// assert_eq!(path.angular_velocity(0.5)?, [0.0, 0.0, 1.0]);
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Slerp<T> {
    frames: Keyframes<T>,
    /// `Δᵢ/hᵢ`, world frame.
    rates: Vec<[T; 3]>,
}

impl<T: Real> Slerp<T> {
    /// The piecewise Slerp through `rotations[i]` at `times[i]`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the counts differ; [`Error::TooFew`] for fewer than two
    /// keys; [`Error::AtIndex`] around [`Error::NonFinite`] for a non-finite time or
    /// rotation; [`Error::TimesNotIncreasing`] for unsorted or repeated times.
    ///
    /// ```
    /// use quatkit::{trajectory::Slerp, Error, Rotation};
    /// let r = [Rotation::<f64>::identity(); 3];
    /// let err = Slerp::new(&[0.0, 1.0, 1.0], &r).unwrap_err();
    /// assert!(matches!(err, Error::TimesNotIncreasing { index: 2, .. }), "{err}");
    /// ```
    pub fn new(times: &[T], rotations: &[Rotation<T>]) -> Result<Self, Error> {
        let frames = Keyframes::new("Slerp", times, rotations)?;
        let keys = frames.keys();
        let rates = (0..frames.segments())
            .map(|i| world_delta(keys[i], keys[i + 1]).map(|x| x / frames.step(i)))
            .collect();
        Ok(Slerp { frames, rates })
    }
}

impl<T: Real> sealed::Segments<T> for Slerp<T> {
    fn keyframes(&self) -> &Keyframes<T> {
        &self.frames
    }

    fn name(&self) -> &'static str {
        "Slerp"
    }

    fn eval(&self, i: usize, s: T, order: Order) -> Motion<T> {
        let keys = self.frames.keys();
        let h = s / self.frames.step(i);
        Motion {
            rotation: keys[i].slerp(keys[i + 1], h),
            angular_velocity: if order >= Order::AngularVelocity { self.rates[i] } else { [T::zero(); 3] },
            angular_acceleration: [T::zero(); 3],
        }
    }
}

impl<T: Real> Interpolator<T> for Slerp<T> {}
