//! Keyframes shared by the interpolators: validated, strictly increasing times; keys put on
//! the shortest path (each key's sign chosen so that `qᵢ·qᵢ₊₁ ≥ 0`); the segment of a time
//! by binary search.

use crate::convert::rotvec::log_unit;
use crate::error::{check_finite, Error};
use crate::real::Real;
use crate::Rotation;

/// Checks that `times` has at least `needed` entries, all finite, strictly increasing.
///
/// Errors: [`Error::TooFew`], [`Error::AtIndex`] around [`Error::NonFinite`] for the first
/// non-finite time, [`Error::TimesNotIncreasing`] for the first time not after its
/// predecessor.
pub(crate) fn validate_times<T: Real>(what: &'static str, items: &'static str, times: &[T], needed: usize) -> Result<(), Error> {
    if times.len() < needed {
        return Err(Error::TooFew { what, items, needed, found: times.len() });
    }
    for (i, &t) in times.iter().enumerate() {
        check_finite(what, &[t]).map_err(|e| e.at(i))?;
    }
    for i in 1..times.len() {
        if times[i] <= times[i - 1] {
            return Err(Error::TimesNotIncreasing {
                what,
                index: i,
                previous_index: i - 1,
                value: times[i].as_f64(),
                previous: times[i - 1].as_f64(),
            });
        }
    }
    Ok(())
}

/// The keys with signs flipped where needed so that consecutive quaternions have a
/// non-negative dot product: the quaternion path then takes the short way between
/// neighbours, and `q` and `−q` given as keys make the same curve.
pub(crate) fn shortest_path<T: Real>(keys: &[Rotation<T>]) -> Vec<Rotation<T>> {
    let mut out: Vec<Rotation<T>> = Vec::with_capacity(keys.len());
    for &k in keys {
        let k = match out.last() {
            Some(prev) if prev.quaternion().dot(k.quaternion()) < T::zero() => {
                Rotation::from_quaternion_unchecked(-k.quaternion())
            }
            _ => k,
        };
        out.push(k);
    }
    out
}

/// `Log(b a*)`, the world-frame rotation vector from `a` to `b` (angle ≤ π when
/// `a·b ≥ 0`, as after [`shortest_path`]).
#[inline]
pub(crate) fn world_delta<T: Real>(a: Rotation<T>, b: Rotation<T>) -> [T; 3] {
    log_unit((b * a.inverse()).quaternion())
}

/// `Log(a* b)`, the body-frame rotation vector from `a` to `b`.
#[inline]
pub(crate) fn body_delta<T: Real>(a: Rotation<T>, b: Rotation<T>) -> [T; 3] {
    log_unit((a.inverse() * b).quaternion())
}

/// Validated key times and shortest-path keys.
#[derive(Clone, Debug)]
pub struct Keyframes<T> {
    times: Vec<T>,
    keys: Vec<Rotation<T>>,
}

impl<T: Real> Keyframes<T> {
    /// At least two keys, as many times as rotations, finite and strictly increasing times,
    /// finite rotations.
    pub(crate) fn new(what: &'static str, times: &[T], rotations: &[Rotation<T>]) -> Result<Self, Error> {
        if rotations.len() != times.len() {
            return Err(Error::LengthMismatch { what: "rotations (one per key time)", expected: times.len(), found: rotations.len() });
        }
        validate_times(what, "keyframes", times, 2)?;
        for (i, r) in rotations.iter().enumerate() {
            check_finite(what, &r.to_array()).map_err(|e| e.at(i))?;
        }
        Ok(Keyframes { times: times.to_vec(), keys: shortest_path(rotations) })
    }

    /// The key times.
    #[inline]
    pub(crate) fn times(&self) -> &[T] {
        &self.times
    }

    /// The keys, on the shortest path.
    #[inline]
    pub(crate) fn keys(&self) -> &[Rotation<T>] {
        &self.keys
    }

    /// The number of segments (keys − 1).
    #[inline]
    pub(crate) fn segments(&self) -> usize {
        self.times.len() - 1
    }

    /// `tᵢ₊₁ − tᵢ`.
    #[inline]
    pub(crate) fn step(&self, i: usize) -> T {
        self.times[i + 1] - self.times[i]
    }

    /// The segment `i` with `tᵢ ≤ t < tᵢ₊₁` (the last segment for `t = tₙ`), and `t − tᵢ`.
    pub(crate) fn locate(&self, what: &'static str, t: T) -> Result<(usize, T), Error> {
        let (start, end) = (self.times[0], self.times[self.times.len() - 1]);
        check_finite(what, &[t])?;
        if t < start || t > end {
            return Err(Error::TimeOutOfRange { what, t: t.as_f64(), start: start.as_f64(), end: end.as_f64() });
        }
        let i = self.times.partition_point(|&x| x <= t).saturating_sub(1).min(self.segments() - 1);
        Ok((i, t - self.times[i]))
    }

    /// `t − tᵢ` for a `t` in segment `i`'s closed interval `[tᵢ, tᵢ₊₁]`.
    pub(crate) fn on_segment(&self, what: &'static str, segment: usize, t: T) -> Result<T, Error> {
        if segment >= self.segments() {
            return Err(Error::InvalidArgument {
                what,
                message: format!("segment {segment} does not exist (there are {} segments)", self.segments()),
            });
        }
        check_finite(what, &[t])?;
        let (start, end) = (self.times[segment], self.times[segment + 1]);
        if t < start || t > end {
            return Err(Error::InvalidArgument {
                what,
                message: format!("time {t} is outside segment {segment}, [{start}, {end}]"),
            });
        }
        Ok(t - start)
    }
}
