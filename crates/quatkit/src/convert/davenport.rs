//! Davenport angles: three rotations about arbitrary axes `n₁, n₂, n₃` with `n₂ ⊥ n₁` and
//! `n₂ ⊥ n₃` (Shuster & Markley 2003, "Generalization of the Euler angles"); Euler angles are
//! the case of coordinate axes. Extrinsic: `q = q_{n₃}(γ) q_{n₂}(β) q_{n₁}(α)` (fixed axes);
//! intrinsic: `q = q_{n₁}(α) q_{n₂}(β) q_{n₃}(γ)` (moving axes).
//!
//! Reduction to the Euler code: with `λ = atan2((n₁ × n₃)·n₂, n₁·n₃)` the angle from `n₁` to
//! `n₃` about `n₂`, `q_{n₃}(γ) = q_{n₂}(λ) q_{n₁}(γ) q_{n₂}(−λ)`, so
//! `q_{n₂}(−λ) q = q_{n₁}(γ) q_{n₂}(β − λ) q_{n₁}(α)` (extrinsic; intrinsic:
//! `q q_{n₂}(λ) = q_{n₁}(α) q_{n₂}(β + λ) q_{n₁}(γ)`), a proper sequence about `n₁, n₂, n₁`,
//! which the frame `C = [n₁, n₂, n₁ × n₂]` turns into the coordinate sequence `"xyx"`
//! (`"XYX"`), solved by [`Rotation::to_euler_seq`] (Bernardes & Viollet 2022) with the same
//! accuracy near gimbal lock.
//!
//! Ranges (the same as scipy's `as_davenport`): with `μ = λ` (extrinsic) or `μ = −λ`
//! (intrinsic), taken in `(−π, π)` or as `−π`, the middle angle is in `[μ, μ + π]` if
//! `μ ≤ 0` and in `[μ − π, μ]` if `μ > 0` — the interval of length π ending at `μ` that holds
//! 0: `[0, π]` for proper Euler axes, `[−π/2, π/2]` for Tait–Bryan ones. The outer two are in
//! `(−π, π]`. At an exact lock the third angle is 0, as for Euler angles.

use crate::convert::euler::{Euler, EulerSequence};
use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

/// A validated sequence of 1 to 3 unit axes for Davenport angles, intrinsic or extrinsic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAxes<T> {
    axes: [[T; 3]; 3],
    len: usize,
    intrinsic: bool,
    /// λ: the angle from n₁ to n₃ about n₂ (3 axes only).
    lambda: T,
    /// The frame C: C e_x = n₁, C e_y = n₂ (3 axes only).
    frame: Quaternion<T>,
}

fn axis_rotation<T: Real>(n: [T; 3], angle: T) -> Quaternion<T> {
    let (s, c) = (angle * T::lit(0.5)).sin_cos();
    Quaternion::from_parts(c, vec3::scale(n, s))
}

impl<T: Real> DavenportAxes<T> {
    /// Checks and normalises the axes (any non-zero lengths): 1 to 3 of them, each one
    /// orthogonal to the next to within `max(1e-7, 64 ε)` of the unit vectors' dot product.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no or more than 3 axes, or consecutive axes that are not
    /// orthogonal; [`Error::ZeroVector`]; [`Error::NonFinite`].
    pub fn new(axes: &[[T; 3]], intrinsic: bool) -> Result<Self, Error> {
        const WHAT: &str = "Davenport axes";
        if axes.is_empty() || axes.len() > 3 {
            return Err(Error::InvalidArgument { what: WHAT, message: format!("need 1 to 3 axes, got {}", axes.len()) });
        }
        let mut n = [[T::zero(); 3]; 3];
        for (i, a) in axes.iter().enumerate() {
            check_finite(WHAT, a)?;
            // any finite length, huge or subnormal
            n[i] = vec3::unit(*a).ok_or(Error::ZeroVector { what: WHAT })?;
        }
        let tol = T::lit(1e-7).max(T::lit(64.0) * T::epsilon());
        for i in 1..axes.len() {
            let d = vec3::dot(n[i - 1], n[i]);
            if d.abs() > tol {
                return Err(Error::InvalidArgument {
                    what: WHAT,
                    message: format!(
                        "axis {} is not orthogonal to axis {} (cosine {d:?}); consecutive axes must be orthogonal",
                        i + 1,
                        i
                    ),
                });
            }
        }
        let (mut lambda, mut frame) = (T::zero(), Quaternion::identity());
        if axes.len() == 3 {
            let (n1, n2, n3) = (n[0], n[1], n[2]);
            lambda = vec3::dot(vec3::cross(n1, n3), n2).atan2(vec3::dot(n1, n3));
            // the frame from n₁ and n₂ made exactly orthogonal (they are to `tol` already)
            let e2 = vec3::add(n2, vec3::scale(n1, -vec3::dot(n1, n2)));
            let e2 = vec3::scale(e2, T::one() / vec3::norm(e2));
            let e3 = vec3::cross(n1, e2);
            let m = [[n1[0], e2[0], e3[0]], [n1[1], e2[1], e3[1]], [n1[2], e2[2], e3[2]]];
            frame = Rotation::from_matrix(m)?.quaternion();
        }
        Ok(DavenportAxes { axes: n, len: axes.len(), intrinsic, lambda, frame })
    }

    /// The number of axes, 1 to 3.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always `false`: there is at least one axis.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// `true` for intrinsic (moving-axes) angles.
    pub fn is_intrinsic(&self) -> bool {
        self.intrinsic
    }

    /// The unit axes.
    pub fn axes(&self) -> &[[T; 3]] {
        &self.axes[..self.len]
    }

    /// λ, the angle from the first axis to the third about the second (0 with fewer axes).
    pub fn lambda(&self) -> T {
        self.lambda
    }
}

impl<T: Real> Rotation<T> {
    /// The rotation of Davenport angles `angles` (radians) about `axes`, one angle per axis
    /// (unit to 2 ulp: the product of the axis rotations is renormalised).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if the number of angles is not the number of axes;
    /// [`Error::NonFinite`].
    pub fn from_davenport(axes: &DavenportAxes<T>, angles: &[T]) -> Result<Self, Error> {
        if angles.len() != axes.len() {
            return Err(Error::InvalidArgument {
                what: "from_davenport",
                message: format!("{} axes take {} angles, got {}", axes.len(), axes.len(), angles.len()),
            });
        }
        check_finite("from_davenport", angles)?;
        let mut q = Quaternion::identity();
        for (n, &a) in axes.axes().iter().zip(angles) {
            let step = axis_rotation(*n, a);
            q = if axes.intrinsic { q * step } else { step * q };
        }
        Ok(Rotation::from_product(q))
    }

    /// The Davenport angles of the rotation about three `axes` (see the [module docs](self)
    /// for the method and the ranges); at an exact gimbal lock the third angle is 0 and
    /// [`Euler::gimbal_lock`] is set.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] unless there are 3 axes.
    pub fn to_davenport(self, axes: &DavenportAxes<T>) -> Result<Euler<T>, Error> {
        if axes.len() != 3 {
            return Err(Error::InvalidArgument {
                what: "to_davenport",
                message: format!("needs 3 axes to solve for, got {}", axes.len()),
            });
        }
        let (n2, lambda) = (axes.axes[1], axes.lambda);
        let q = self.quaternion();
        // μ: the offset of the middle angle, β = β' + μ
        let (q1, mut mu, seq) = if axes.intrinsic {
            (q * axis_rotation(n2, lambda), -lambda, "XYX")
        } else {
            (axis_rotation(n2, -lambda) * q, lambda, "xyx")
        };
        if mu == T::PI() {
            mu = -T::PI(); // the same turn about n₂: the range [−π, 0]
        }
        let c = axes.frame;
        let local = Rotation::from_quaternion_unchecked(c.conj() * q1 * c);
        let seq = EulerSequence::parse(seq).expect("a valid sequence");
        let e = local.to_euler_seq(seq)?;
        let [a, b, g] = e.angles;
        let angles = if mu <= T::zero() {
            [a, b + mu, g]
        } else if e.gimbal_lock {
            // β' = 0 needs nothing; β' = π: the same turn about n₂ is β' − 2π
            if b == T::zero() { [a, mu, g] } else { [a, (b - T::PI()) + (mu - T::PI()), g] }
        } else {
            // the other angle set of a proper sequence: (α + π, −β', γ + π)
            let flip = |x: T| if x > T::zero() { x - T::PI() } else { x + T::PI() };
            [flip(a), mu - b, flip(g)]
        };
        Ok(Euler { angles, gimbal_lock: e.gimbal_lock })
    }
}

/// Batch forms (conventions and errors as in [`crate::batch`]).
pub mod batch {
    use super::DavenportAxes;
    use crate::batch::kernel::{map1, try_map_index};
    use crate::batch::Output;
    use crate::error::Error;
    use crate::quaternion::Quaternion;
    use crate::real::Real;
    use crate::Rotation;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// `out[i]` = the rotation of the Davenport angles `angles[i·n .. (i+1)·n]` about the
    /// `n = axes.len()` axes ([`Rotation::from_davenport`]).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::NonFinite`].
    pub fn from_davenport<T: Real>(axes: &DavenportAxes<T>, angles: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
        let n = axes.len();
        if angles.len() != n * out.len() {
            return Err(Error::LengthMismatch { what: "Davenport angles", expected: n * out.len(), found: angles.len() });
        }
        try_map_index(out, |i| {
            Ok(Rotation::from_davenport(axes, &angles[i * n..(i + 1) * n])?.to_array())
        })
    }

    /// `out[i]` = the Davenport angles of `q[i]` about three `axes` ([`Rotation::to_davenport`]).
    /// Returns how many elements were at an exact gimbal lock.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] unless there are 3 axes; [`Error::LengthMismatch`].
    pub fn to_davenport<T: Real>(axes: &DavenportAxes<T>, q: &[[T; 4]], out: impl Output<[T; 3]>) -> Result<usize, Error> {
        Rotation::<T>::identity().to_davenport(axes)?;
        let locks = AtomicUsize::new(0);
        map1(("q", q), out, |q| {
            let r = Rotation::from_quaternion_unchecked(Quaternion::from_array(q));
            let e = r.to_davenport(axes).expect("3 axes, checked above");
            if e.gimbal_lock {
                locks.fetch_add(1, Ordering::Relaxed);
            }
            e.angles
        })?;
        Ok(locks.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn coordinate_axes_are_euler_angles() {
        let e = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let a = [0.7f64, -0.4, 2.1];
        for s in ["xyz", "zyx", "xzy", "yxz", "zxz", "xyx", "yzy"] {
            for intrinsic in [false, true] {
                let seq: String = if intrinsic { s.to_uppercase() } else { s.to_string() };
                let idx: Vec<usize> = s.bytes().map(|c| (c - b'x') as usize).collect();
                let axes = DavenportAxes::new(&[e[idx[0]], e[idx[1]], e[idx[2]]], intrinsic).unwrap();
                let mid = if idx[0] == idx[2] { 1.2 } else { -0.4 };
                let ang = [a[0], mid, a[2]];
                let r = Rotation::from_davenport(&axes, &ang).unwrap();
                let re = Rotation::from_euler(&seq, &ang).unwrap();
                assert!(r.angle_to(re) < 1e-15, "{seq}");
                let d = r.to_davenport(&axes).unwrap();
                let eu = re.to_euler(&seq).unwrap();
                for k in 0..3 {
                    assert!((d.angles[k] - eu.angles[k]).abs() < 4e-15, "{seq}: {:?} vs {:?}", d.angles, eu.angles);
                }
            }
        }
    }

    /// The middle angle's interval `[lo, lo + π]` (see the module docs).
    fn middle_range(axes: &DavenportAxes<f64>) -> f64 {
        let mut mu = if axes.is_intrinsic() { -axes.lambda() } else { axes.lambda() };
        if mu == PI {
            mu = -PI;
        }
        if mu <= 0.0 { mu } else { mu - PI }
    }

    #[test]
    fn general_axes_round_trip_near_lock() {
        let s = 0.5f64.sqrt();
        // n₂ = z; n₁ = x; n₃ in the xy plane at ±60°, 45°, 0°, 180° from n₁
        for n3 in [[0.5, 0.75f64.sqrt(), 0.0], [0.5, -0.75f64.sqrt(), 0.0], [s, s, 0.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]] {
            for intrinsic in [false, true] {
                let axes = DavenportAxes::new(&[[1.0, 0.0, 0.0], [0.0, 0.0, 2.0], n3], intrinsic).unwrap();
                let lo = middle_range(&axes);
                for k in 0..17 {
                    let d = if k == 0 { 0.3 } else { 10f64.powi(-k) };
                    for mid in [lo + d, (lo + PI) - d, lo + 1.3] {
                        let r = Rotation::from_davenport(&axes, &[0.9, mid, -2.0]).unwrap();
                        let e = r.to_davenport(&axes).unwrap();
                        let back = Rotation::from_davenport(&axes, &e.angles).unwrap();
                        // at the lock itself (k ≥ 15) the split of the outer angles follows the
                        // rounding of r, and the round trip is good to ~1e-15 (1.05e-15 seen)
                        let bound = if k < 15 { 1e-15 } else { 1.5e-15 };
                        assert!(back.angle_to(r) < bound, "{n3:?} {intrinsic} {mid}: {}", back.angle_to(r));
                        assert!(e.angles[1] >= lo - 1e-15 && e.angles[1] <= lo + PI + 1e-15, "{n3:?} {intrinsic}: {:?}", e.angles);
                        assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
                        if k < 15 {
                            assert!((e.angles[1] - mid).abs() < 8e-15, "{n3:?} {intrinsic} {mid}: {:?}", e.angles);
                        }
                    }
                }
                // at the lock: the third angle is 0
                for mid in [lo, lo + PI] {
                    let r = Rotation::from_davenport(&axes, &[0.9, mid, 0.5]).unwrap();
                    let e = r.to_davenport(&axes).unwrap();
                    let back = Rotation::from_davenport(&axes, &e.angles).unwrap();
                    // (the lock convention moves angle between the outer two: ~1e-15)
                    assert!(back.angle_to(r) < 1.5e-15, "{n3:?} {intrinsic} lock {mid}: {:?}: {}", e.angles, back.angle_to(r));
                }
            }
        }
    }

    #[test]
    fn bad_axes() {
        assert!(DavenportAxes::<f64>::new(&[], false).is_err());
        assert!(DavenportAxes::new(&[[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]], false).is_err());
        assert!(DavenportAxes::new(&[[0.0, 0.0, 0.0]], false).is_err());
        let two = DavenportAxes::new(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], false).unwrap();
        assert!(Rotation::<f64>::identity().to_davenport(&two).is_err());
        assert!(Rotation::from_davenport(&two, &[1.0]).is_err());
    }
}
