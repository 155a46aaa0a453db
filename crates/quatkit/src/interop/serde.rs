//! `serde` feature: `Serialize` and `Deserialize` for quatkit's value types.
//!
//! | type | serialised as | deserialised through |
//! |---|---|---|
//! | [`Quaternion<T>`] | a struct `{w, x, y, z}` (named fields: no scalar-order mix-up; a sequence `[w, x, y, z]` is read too) | as it is |
//! | [`Rotation<T>`] | its unit quaternion, as above | [`Rotation::from_quaternion`]: normalised; zero or NaN/∞ is an error |
//! | [`Euler<T>`] | `{angles, gimbal_lock}` | as it is |
//! | [`EulerSequence`] | its string, `"ZYX"` | [`EulerSequence::parse`] |
//! | [`DavenportAxes<T>`] | `{axes, intrinsic}` (the unit axes) | [`DavenportAxes::new`] (checked) |
//! | [`Frame`] | `"world"` or `"body"` (as its `FromStr`) | as it is |
//! | [`Order`] | `"Rotation"`, `"AngularVelocity"` or `"AngularAcceleration"` | as it is |
//! | [`Boundary<T>`] | `"Natural"`, `{"AngularVelocity": [..]}`, `{"AngularAcceleration": [..]}` | as it is |
//! | [`Motion<T>`] | `{rotation, angular_velocity, angular_acceleration}` | the rotation checked as above |
//! | [`Slerp<T>`], [`Squad<T>`] | the keyframes, `{times, rotations}` | [`Slerp::new`], [`Squad::new`] (every check): the same interpolator, bit for bit |
//! | [`RotationSpline<T>`] | `{times, rotations, start, end}` (and `extrapolate: true` if on), both ends as [`Boundary::AngularVelocity`] of the knot rates `ω₀`, `ωₙ` | [`RotationSpline::new`]: the knot equations are solved again, so the curve is the same to rounding (not bit for bit) and a natural spline comes back as the clamped spline with its own end rates (the same curve) |
//! | [`RigidTransform<T>`] | `{rotation, translation}`: the rotation as above, `translation` `[t_x, t_y, t_z]` | the rotation as above, then [`RigidTransform::from_components`]: NaN/∞ is an error |
//! | [`DualQuaternion<T>`] | `{real, dual}`, each a quaternion as above | as it is (plain algebra, any eight numbers) |
//! | [`TransformSlerp<T>`] | the keyframes, `{times, transforms, decoupled}` | [`TransformSlerp::new`] (every check): the same interpolator, bit for bit |
//! | [`Error`] | `Serialize` only, externally tagged: `{"TooFew": {"what": …, "needed": 2, …}}` | not offered: its `what` fields are `&'static str` names of quatkit's functions, which deserialising could only produce by leaking memory; `to_string()` is the message |
//!
//! Interpolators store what their constructors derive from the keys (rates, control points,
//! spline coefficients); only the keys are written, so a file can never hold an interpolator
//! whose derived data disagree with its keys. The keys written are the shortest-path ones
//! ([`Interpolator::keys`]), which build the same interpolator again.
//!
//! ```
//! use quatkit::{Quaternion, Rotation};
//! let r = Rotation::from_rotvec([0.1, -0.2, 0.3])?;
//! let json = serde_json::to_string(&r).unwrap();
//! assert!(json.starts_with(r#"{"w":"#));
//! let back: Rotation<f64> = serde_json::from_str(&json).unwrap();
//! assert_eq!(back, r); // (serde_json with its float_roundtrip feature)
//!
//! // A stored quaternion off unit norm is normalised; a zero one is refused.
//! let twice: Rotation<f64> = serde_json::from_str(r#"{"w": 2, "x": 0, "y": 0, "z": 0}"#).unwrap();
//! assert_eq!(twice, Rotation::identity());
//! let zero = serde_json::from_str::<Rotation<f64>>("[0, 0, 0, 0]").unwrap_err();
//! assert!(zero.to_string().contains("the quaternion is zero"), "{zero}");
//! // Quaternions are plain algebra: any four numbers.
//! let q: Quaternion<f64> = serde_json::from_str("[0, 0, 0, 0]").unwrap();
//! assert_eq!(q, Quaternion::zero());
//!
//! // A rigid transform: its rotation (checked as above) and its translation.
//! let t = quatkit::RigidTransform::from_components([1.0, 2.0, 3.0], r)?;
//! let json = serde_json::to_string(&t).unwrap();
//! assert!(json.starts_with(r#"{"rotation":{"w":"#) && json.ends_with(r#""translation":[1.0,2.0,3.0]}"#), "{json}");
//! assert_eq!(serde_json::from_str::<quatkit::RigidTransform<f64>>(&json).unwrap(), t);
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::convert::davenport::DavenportAxes;
use crate::convert::euler::{Euler, EulerSequence};
use crate::error::Error;
use crate::real::Real;
use crate::trajectory::{Boundary, Frame, Interpolator, Motion, Order, RotationSpline, Slerp, Squad};
use crate::rigid::TransformSlerp;
use crate::{DualQuaternion, Quaternion, RigidTransform, Rotation};
use ::serde::de::Error as _;
use ::serde::ser::Error as _;
use ::serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::borrow::Cow;

/// `Serialize`/`Deserialize` for `$ty` by the remote definition `$def` (the field-by-field
/// mirror below), with the bounds given.
macro_rules! by_remote_definition {
    ($ty:ty => $def:ident, [$($g:tt)*], ser: [$($sb:tt)*], de: [$($db:tt)*]) => {
        impl<$($g)*> Serialize for $ty where $($sb)* {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                $def::serialize(self, s)
            }
        }
        impl<'de, $($g)*> Deserialize<'de> for $ty where $($db)* {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                $def::deserialize(d)
            }
        }
    };
}

#[derive(Serialize, Deserialize)]
#[serde(remote = "Quaternion", rename = "Quaternion", deny_unknown_fields)]
struct QuaternionDef<T> {
    w: T,
    x: T,
    y: T,
    z: T,
}
by_remote_definition!(Quaternion<T> => QuaternionDef, [T], ser: [T: Serialize], de: [T: Deserialize<'de>]);

impl<T: Real + Serialize> Serialize for Rotation<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.quaternion().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Rotation<T> {
    /// Reads a quaternion and makes it a rotation by [`Rotation::from_quaternion`]: off unit
    /// norm it is normalised, zero or non-finite it is an error (with quatkit's message).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Rotation::from_quaternion(Quaternion::deserialize(d)?).map_err(D::Error::custom)
    }
}

/// A rigid transform on the wire: its rotation (read through `Rotation`'s `Deserialize`:
/// normalised, zero or NaN/∞ refused) and its translation.
#[derive(Serialize, Deserialize)]
#[serde(rename = "RigidTransform", deny_unknown_fields)]
#[serde(bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>"))]
struct RigidTransformWire<T> {
    rotation: Rotation<T>,
    translation: [T; 3],
}

impl<T: Real + Serialize> Serialize for RigidTransform<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RigidTransformWire { rotation: self.rotation(), translation: self.translation() }.serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RigidTransform<T> {
    /// The rotation as [`Rotation`]'s `Deserialize` reads it, then
    /// [`RigidTransform::from_components`] (a non-finite translation is an error).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let w = RigidTransformWire::<T>::deserialize(d)?;
        RigidTransform::from_components(w.translation, w.rotation).map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
#[serde(remote = "DualQuaternion", rename = "DualQuaternion", deny_unknown_fields)]
#[serde(bound(serialize = "T: Serialize", deserialize = "T: Deserialize<'de>"))]
struct DualQuaternionDef<T> {
    real: Quaternion<T>,
    dual: Quaternion<T>,
}
by_remote_definition!(DualQuaternion<T> => DualQuaternionDef, [T], ser: [T: Serialize], de: [T: Deserialize<'de>]);

#[derive(Serialize, Deserialize)]
#[serde(remote = "Euler", rename = "Euler", deny_unknown_fields)]
struct EulerDef<T> {
    angles: [T; 3],
    gimbal_lock: bool,
}
by_remote_definition!(Euler<T> => EulerDef, [T], ser: [T: Serialize], de: [T: Deserialize<'de>]);

impl Serialize for EulerSequence {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for EulerSequence {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        EulerSequence::parse(&String::deserialize(d)?).map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
#[serde(rename = "DavenportAxes", deny_unknown_fields)]
#[serde(bound(serialize = "T: Serialize", deserialize = "T: Deserialize<'de>"))]
struct DavenportWire<'a, T: Clone> {
    axes: Cow<'a, [[T; 3]]>,
    intrinsic: bool,
}

impl<T: Real + Serialize> Serialize for DavenportAxes<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        DavenportWire { axes: Cow::Borrowed(self.axes()), intrinsic: self.is_intrinsic() }.serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for DavenportAxes<T> {
    /// Checked and normalised again by [`DavenportAxes::new`].
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let w = DavenportWire::<T>::deserialize(d)?;
        DavenportAxes::new(&w.axes, w.intrinsic).map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
#[serde(remote = "Frame", rename = "Frame", rename_all = "lowercase")]
enum FrameDef {
    World,
    Body,
}
by_remote_definition!(Frame => FrameDef, [], ser: [], de: []);

#[derive(Serialize, Deserialize)]
#[serde(remote = "Order", rename = "Order")]
enum OrderDef {
    Rotation,
    AngularVelocity,
    AngularAcceleration,
}
by_remote_definition!(Order => OrderDef, [], ser: [], de: []);

#[derive(Serialize, Deserialize)]
#[serde(remote = "Boundary", rename = "Boundary")]
enum BoundaryDef<T> {
    Natural,
    AngularVelocity([T; 3]),
    AngularAcceleration([T; 3]),
    Secant,
}
by_remote_definition!(Boundary<T> => BoundaryDef, [T], ser: [T: Serialize], de: [T: Deserialize<'de>]);

#[derive(Serialize, Deserialize)]
#[serde(remote = "Motion", rename = "Motion", deny_unknown_fields)]
#[serde(bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>"))]
struct MotionDef<T> {
    rotation: Rotation<T>,
    angular_velocity: [T; 3],
    angular_acceleration: [T; 3],
}
by_remote_definition!(Motion<T> => MotionDef, [T], ser: [T: Real + Serialize], de: [T: Real + Deserialize<'de>]);

/// What Slerp and Squad are built from.
#[derive(Serialize, Deserialize)]
#[serde(rename = "Keyframes", deny_unknown_fields)]
#[serde(bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>"))]
struct KeyframesWire<'a, T: Clone> {
    times: Cow<'a, [T]>,
    rotations: Cow<'a, [Rotation<T>]>,
}

impl<'a, T: Real> KeyframesWire<'a, T> {
    fn of(interp: &'a impl Interpolator<T>) -> Self {
        KeyframesWire { times: Cow::Borrowed(interp.times()), rotations: Cow::Borrowed(interp.keys()) }
    }
}

/// `Serialize` as the keyframes and `Deserialize` through the constructor `$new`.
macro_rules! by_keyframes {
    ($($ty:ident => $new:path),*) => {$(
        impl<T: Real + Serialize> Serialize for $ty<T> {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                KeyframesWire::of(self).serialize(s)
            }
        }
        impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for $ty<T> {
            /// Rebuilt from the keyframes by the constructor, with all its checks.
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let w = KeyframesWire::<T>::deserialize(d)?;
                $new(&w.times, &w.rotations).map_err(D::Error::custom)
            }
        }
    )*};
}
by_keyframes!(Slerp => Slerp::new, Squad => Squad::new);

/// What a TransformSlerp is built from.
#[derive(Serialize, Deserialize)]
#[serde(rename = "TransformSlerp", deny_unknown_fields)]
#[serde(bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>"))]
struct TransformKeyframesWire<'a, T: Clone> {
    times: Cow<'a, [T]>,
    transforms: Cow<'a, [RigidTransform<T>]>,
    decoupled: bool,
}

impl<T: Real + Serialize> Serialize for TransformSlerp<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        TransformKeyframesWire { times: Cow::Borrowed(self.times()), transforms: Cow::Borrowed(self.keys()), decoupled: self.decoupled() }.serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for TransformSlerp<T> {
    /// Rebuilt from the keyframes by [`TransformSlerp::new`], with all its checks.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let w = TransformKeyframesWire::<T>::deserialize(d)?;
        TransformSlerp::new(&w.times, &w.transforms, w.decoupled).map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
#[serde(rename = "RotationSpline", deny_unknown_fields)]
#[serde(bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>"))]
struct SplineWire<'a, T: Clone> {
    times: Cow<'a, [T]>,
    rotations: Cow<'a, [Rotation<T>]>,
    start: Boundary<T>,
    end: Boundary<T>,
    /// Written only when on (`with_extrapolation(true)`), so other splines keep the old form.
    #[serde(default, skip_serializing_if = "core::ops::Not::not")]
    extrapolate: bool,
}

impl<T: Real + Serialize> Serialize for RotationSpline<T> {
    /// # Errors
    /// A serialiser error when an end rate is not finite (keys `5e-324` apart, whose rates
    /// are beyond the largest float): such a spline cannot be written as end conditions.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let rates = self.knot_angular_velocities();
        let (first, last) = (rates[0], rates[rates.len() - 1]);
        if !first.iter().chain(&last).all(|w| w.is_finite()) {
            return Err(S::Error::custom(
                "RotationSpline: an end angular velocity is beyond the floating-point range, so it cannot be written",
            ));
        }
        let wire = SplineWire {
            times: Cow::Borrowed(self.times()),
            rotations: Cow::Borrowed(self.keys()),
            start: Boundary::AngularVelocity(first),
            end: Boundary::AngularVelocity(last),
            extrapolate: self.extrapolates(),
        };
        wire.serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RotationSpline<T> {
    /// Rebuilt by [`RotationSpline::new`] with the end conditions read (any [`Boundary`]).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let w = SplineWire::<T>::deserialize(d)?;
        RotationSpline::new(&w.times, &w.rotations, w.start, w.end).map(|r| r.with_extrapolation(w.extrapolate)).map_err(D::Error::custom)
    }
}

#[derive(Serialize)]
#[serde(remote = "Error", rename = "Error")]
enum ErrorDef {
    ZeroQuaternion {
        what: &'static str,
    },
    NonFinite {
        what: &'static str,
        value: String,
    },
    ZeroAxis {
        what: &'static str,
    },
    ZeroVector {
        what: &'static str,
    },
    NotARotation {
        det: f64,
        orthogonality_error: f64,
        tolerance: f64,
    },
    NotUnique {
        what: &'static str,
        hint: &'static str,
        top: f64,
        second: f64,
    },
    LengthMismatch {
        what: &'static str,
        expected: usize,
        found: usize,
    },
    InvalidArgument {
        what: &'static str,
        message: String,
    },
    TimesNotIncreasing {
        what: &'static str,
        index: usize,
        previous_index: usize,
        value: f64,
        previous: f64,
    },
    TooFew {
        what: &'static str,
        items: &'static str,
        needed: usize,
        found: usize,
    },
    TimeOutOfRange {
        what: &'static str,
        t: f64,
        start: f64,
        end: f64,
    },
    NotConverged {
        what: &'static str,
        iterations: usize,
        hint: String,
    },
    Overflow {
        what: &'static str,
        value: String,
    },
    OutOfMemory {
        bytes: usize,
    },
    Shape {
        what: &'static str,
        message: String,
    },
    AtIndex {
        index: usize,
        source: Box<Error>,
    },
}

impl Serialize for Error {
    /// Externally tagged, variant by variant (a new variant of [`Error`] must be added to the
    /// mirror here: the match is exhaustive, so forgetting it does not compile).
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        ErrorDef::serialize(self, s)
    }
}
