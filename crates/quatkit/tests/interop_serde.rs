//! The `serde` feature: round trips through JSON (serde_json with `float_roundtrip`), the
//! wire format, and the checks made on the way in (a deserialised rotation is unit; an
//! interpolator is rebuilt by its constructor).
#![cfg(feature = "serde")]

mod interop_common;

use interop_common::{rotations, transforms};
use quatkit::convert::davenport::DavenportAxes;
use quatkit::convert::euler::{Euler, EulerSequence};
use quatkit::trajectory::{Boundary, Frame, Interpolator, Motion, Order, RotationSpline, Slerp, Squad};
use quatkit::rigid::TransformSlerp;
use quatkit::{DualQuaternion, Error, Quaternion, Real, RigidTransform, Rotation};
use serde::de::value::{Error as ValueError, SeqDeserializer};
use serde::Deserialize;
use serde_json::json;

fn round_trip<V: serde::Serialize + serde::de::DeserializeOwned>(v: &V) -> V {
    serde_json::from_str(&serde_json::to_string(v).expect("serialises")).expect("deserialises")
}

/// A rotation read from four numbers through serde's own sequence deserialiser (any
/// format's path for a sequence, NaN included, which JSON cannot write).
fn rotation_from_seq<T: Real + for<'de> Deserialize<'de> + for<'de> serde::de::IntoDeserializer<'de, ValueError>>(q: [T; 4]) -> Result<Rotation<T>, ValueError> {
    Rotation::deserialize(SeqDeserializer::<_, ValueError>::new(q.into_iter()))
}

trait Bits {
    fn to_bits_u64(self) -> u64;
}
impl Bits for f64 {
    fn to_bits_u64(self) -> u64 {
        self.to_bits()
    }
}
impl Bits for f32 {
    fn to_bits_u64(self) -> u64 {
        self.to_bits() as u64
    }
}
trait RealBits: Real + Bits {}
impl<T: Real + Bits> RealBits for T {}

#[test]
fn round_trips_are_exact_in_f64_and_f32() {
    fn run<T: RealBits + serde::Serialize + serde::de::DeserializeOwned>() {
        for r in rotations::<T>() {
            let back = round_trip(&r);
            assert_eq!(back.to_array().map(Bits::to_bits_u64), r.to_array().map(Bits::to_bits_u64), "{r:?}");
            let q = r.quaternion() * T::lit(3.5);
            assert_eq!(round_trip(&q).to_array().map(Bits::to_bits_u64), q.to_array().map(Bits::to_bits_u64));
        }
    }
    run::<f64>();
    run::<f32>();
}

#[test]
fn the_wire_format_names_the_components_scalar_first() {
    let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    assert_eq!(serde_json::to_value(q).unwrap(), json!({"w": 1.0, "x": 2.0, "y": 3.0, "z": 4.0}));
    let r = Rotation::from_quaternion(Quaternion::new(0.0, 0.0, 0.0, 1.0)).unwrap();
    assert_eq!(serde_json::to_value(r).unwrap(), json!({"w": 0.0, "x": 0.0, "y": 0.0, "z": 1.0}));
    // a sequence is read as [w, x, y, z]; unknown or missing fields are errors
    assert_eq!(serde_json::from_str::<Quaternion<f64>>("[1, 2, 3, 4]").unwrap(), q);
    let extra = serde_json::from_str::<Quaternion<f64>>(r#"{"w": 1, "x": 0, "y": 0, "z": 0, "s": 1}"#).unwrap_err();
    assert!(extra.to_string().contains("unknown field `s`"), "{extra}");
    let missing = serde_json::from_str::<Rotation<f64>>(r#"{"w": 1, "x": 0, "y": 0}"#).unwrap_err();
    assert!(missing.to_string().contains("missing field `z`"), "{missing}");
}

#[test]
fn a_deserialised_rotation_is_always_unit() {
    // off unit norm: normalised, to 2 ulp, as every Rotation
    let mut worst = 0.0f64;
    for r in rotations::<f64>() {
        for scale in [1.0 + 1e-9, 0.5, 3.0, 1e300, 1e-300] {
            let q = r.quaternion().to_array().map(|c| c * scale);
            let back = rotation_from_seq(q).unwrap();
            worst = worst.max(back.norm_error().abs());
            assert!(back.angle_to(r) <= 4.0 * f64::EPSILON, "{r:?} scaled by {scale}: {back:?}");
        }
    }
    println!("[accuracy] serde: | |q| - 1 | of deserialised scaled rotations: {:.2} ulp", worst / f64::EPSILON);
    assert!(worst <= 2.0 * f64::EPSILON);
    assert_eq!(rotation_from_seq([1e308f64; 4]).unwrap().to_array(), [0.5; 4]);
    // unit data is kept bit for bit
    let r = Rotation::<f64>::from_rotvec([0.1, 0.2, 0.3]).unwrap();
    assert_eq!(rotation_from_seq(r.to_array()).unwrap(), r);
    // zero and non-finite are refused, with quatkit's message
    let zero = rotation_from_seq([0.0f64; 4]).unwrap_err().to_string();
    assert!(zero.contains("the quaternion is zero"), "{zero}");
    for bad in [f64::NAN, f64::INFINITY] {
        let e = rotation_from_seq([1.0, bad, 0.0, 0.0]).unwrap_err().to_string();
        assert!(e.contains("non-finite"), "{e}");
    }
    let e = rotation_from_seq([0.0f32, 0.0, f32::NAN, 0.0]).unwrap_err().to_string();
    assert!(e.contains("non-finite"), "{e}");
    // as a field of another value too
    let m = serde_json::from_value::<Motion<f64>>(json!({
        "rotation": [0, 0, 0, 0], "angular_velocity": [0, 0, 0], "angular_acceleration": [0, 0, 0]
    }));
    assert!(m.unwrap_err().to_string().contains("the quaternion is zero"));
}

#[test]
fn euler_angles_sequences_and_davenport_axes() {
    let e = Euler { angles: [0.25, -1.5, 3.0], gimbal_lock: false };
    assert_eq!(serde_json::to_value(e).unwrap(), json!({"angles": [0.25, -1.5, 3.0], "gimbal_lock": false}));
    assert_eq!(round_trip(&e), e);
    let r = Rotation::<f64>::from_rotvec([0.4, 0.1, -0.9]).unwrap();
    let euler = r.to_euler("ZYX").unwrap();
    assert_eq!(round_trip(&euler), euler);

    for s in ["ZYX", "xyz", "zxz", "Y", "XY"] {
        let seq = EulerSequence::parse(s).unwrap();
        assert_eq!(serde_json::to_value(seq).unwrap(), json!(s));
        assert_eq!(round_trip(&seq), seq);
    }
    let bad = serde_json::from_value::<EulerSequence>(json!("xYz")).unwrap_err();
    assert!(bad.to_string().contains("mixes cases"), "{bad}");

    let axes = DavenportAxes::new(&[[1.0, 1.0, 0.0], [0.0, 0.0, 2.0], [1.0, -1.0, 0.0]], true).unwrap();
    let back: DavenportAxes<f64> = round_trip(&axes);
    assert_eq!(back.is_intrinsic(), axes.is_intrinsic());
    for (a, b) in back.axes().iter().zip(axes.axes()) {
        assert!((0..3).all(|k| (a[k] - b[k]).abs() <= f64::EPSILON), "{a:?} {b:?}");
    }
    assert!((back.lambda() - axes.lambda()).abs() <= 4.0 * f64::EPSILON);
    let angles = r.to_davenport(&axes).unwrap().angles;
    let again = r.to_davenport(&back).unwrap().angles;
    assert!((0..3).all(|k| (angles[k] - again[k]).abs() <= 1e-15), "{angles:?} {again:?}");
    let skew = serde_json::from_value::<DavenportAxes<f64>>(json!({"axes": [[1, 0, 0], [1, 1, 0]], "intrinsic": false}));
    assert!(skew.unwrap_err().to_string().contains("not orthogonal"));
}

#[test]
fn trajectory_enums_and_motion() {
    assert_eq!(serde_json::to_value(Frame::Body).unwrap(), json!("body"));
    assert_eq!(serde_json::from_value::<Frame>(json!("world")).unwrap(), Frame::World);
    assert!(serde_json::from_value::<Frame>(json!("space")).is_err());
    for o in [Order::Rotation, Order::AngularVelocity, Order::AngularAcceleration] {
        assert_eq!(round_trip(&o), o);
    }
    assert_eq!(serde_json::to_value(Order::AngularVelocity).unwrap(), json!("AngularVelocity"));
    for b in [Boundary::Natural, Boundary::AngularVelocity([1.0, 2.0, 3.0]), Boundary::AngularAcceleration([0.0, -1.0, 0.5])] {
        assert_eq!(round_trip(&b), b);
    }
    assert_eq!(serde_json::to_value(Boundary::AngularVelocity([1.0, 0.0, 0.0])).unwrap(), json!({"AngularVelocity": [1.0, 0.0, 0.0]}));
    let m = Motion { rotation: Rotation::from_rotvec([0.0, 0.3, 0.0]).unwrap(), angular_velocity: [1.0, 2.0, 3.0], angular_acceleration: [0.0; 3] };
    assert_eq!(round_trip(&m), m);
}

fn keyframes() -> (Vec<f64>, Vec<Rotation<f64>>) {
    let times = vec![0.0, 0.5, 1.75, 2.0, 4.0, 4.5];
    let keys = [[0.0, 0.0, 0.0], [0.9, 0.1, 0.0], [0.6, 1.9, -0.3], [0.0, 1.5, 0.2], [-2.5, 0.4, 1.0], [-2.9, 0.0, 1.2]]
        .map(|v| Rotation::from_rotvec(v).unwrap());
    // one key given as −q: the serialised keys are the shortest-path ones
    let mut keys = keys.to_vec();
    keys[3] = Rotation::from_quaternion_unchecked(-keys[3].quaternion());
    (times, keys)
}

fn sample_times(times: &[f64]) -> Vec<f64> {
    let (a, b) = (times[0], times[times.len() - 1]);
    let mut t: Vec<f64> = (0..=200).map(|i| a + (b - a) * i as f64 / 200.0).collect();
    t.extend_from_slice(times);
    t
}

/// The rotations and rates of two interpolators at the same times: the largest angle
/// between rotations and the largest rate difference (relative to the largest rate).
fn difference(a: &dyn Interpolator<f64>, b: &dyn Interpolator<f64>) -> (f64, f64) {
    let (mut angle, mut rate, mut scale) = (0.0f64, 0.0f64, 1.0f64);
    for t in sample_times(a.times()) {
        let (ma, mb) = (a.motion(t, Order::AngularAcceleration).unwrap(), b.motion(t, Order::AngularAcceleration).unwrap());
        angle = angle.max(ma.rotation.angle_to(mb.rotation));
        for (x, y) in ma.angular_velocity.iter().chain(&ma.angular_acceleration).zip(mb.angular_velocity.iter().chain(&mb.angular_acceleration)) {
            rate = rate.max((x - y).abs());
            scale = scale.max(x.abs());
        }
    }
    (angle, rate / scale)
}

#[test]
fn slerp_and_squad_are_rebuilt_bit_for_bit() {
    let (times, keys) = keyframes();
    let slerp = Slerp::new(&times, &keys).unwrap();
    let v = serde_json::to_value(&slerp).unwrap();
    assert_eq!(v["times"], json!(times));
    assert_eq!(v["rotations"].as_array().unwrap().len(), keys.len());
    assert_eq!(v["rotations"][3], serde_json::to_value(slerp.keys()[3]).unwrap()); // the aligned key
    assert_ne!(slerp.keys()[3], keys[3]);
    let back: Slerp<f64> = serde_json::from_value(v).unwrap();
    assert_eq!(difference(&slerp, &back), (0.0, 0.0));
    assert_eq!(back.keys(), slerp.keys());

    let squad = Squad::new(&times, &keys).unwrap();
    let back: Squad<f64> = round_trip(&squad);
    assert_eq!(difference(&squad, &back), (0.0, 0.0));

    // f32 too
    let t32: Vec<f32> = times.iter().map(|&t| t as f32).collect();
    let k32: Vec<Rotation<f32>> = keys.iter().map(|r| Rotation::from_quaternion(Quaternion::from_array(r.to_array().map(|c| c as f32))).unwrap()).collect();
    let s32 = Squad::new(&t32, &k32).unwrap();
    let b32: Squad<f32> = round_trip(&s32);
    for t in [0.0f32, 0.3, 1.75, 4.4, 4.5] {
        assert_eq!(s32.motion(t, Order::AngularAcceleration).unwrap(), b32.motion(t, Order::AngularAcceleration).unwrap());
    }
}

#[test]
fn interpolators_are_checked_on_the_way_in() {
    let keys = json!([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]);
    let unsorted = serde_json::from_value::<Slerp<f64>>(json!({"times": [0.0, 2.0, 1.0], "rotations": keys})).unwrap_err();
    assert!(unsorted.to_string().contains("strictly increasing"), "{unsorted}");
    let short = serde_json::from_value::<Squad<f64>>(json!({"times": [0.0, 1.0], "rotations": [[1, 0, 0, 0]]})).unwrap_err();
    assert!(short.to_string().contains("length mismatch"), "{short}");
    let zero_key = serde_json::from_value::<Slerp<f64>>(json!({"times": [0.0, 1.0], "rotations": [[1, 0, 0, 0], [0, 0, 0, 0]]}));
    assert!(zero_key.unwrap_err().to_string().contains("the quaternion is zero"));
    let spline = r#"{"times": [0, 1], "rotations": [[1, 0, 0, 0], [0, 1, 0, 0]], "start": "Natural", "end": {"AngularVelocity": [1e400, 0, 0]}}"#;
    assert!(serde_json::from_str::<RotationSpline<f64>>(spline).is_err()); // 1e400 is beyond f64
    let unknown = r#"{"times": [0, 1], "rotations": [[1, 0, 0, 0], [0, 1, 0, 0]], "start": "Natural", "end": "Free"}"#;
    let e = serde_json::from_str::<RotationSpline<f64>>(unknown).unwrap_err();
    assert!(e.to_string().contains("unknown variant `Free`"), "{e}");
}

#[test]
fn rotation_splines_are_rebuilt_to_rounding() {
    let (times, keys) = keyframes();
    let ends = [
        (Boundary::Natural, Boundary::Natural),
        (Boundary::AngularVelocity([0.0, 0.0, 2.0]), Boundary::Natural),
        (Boundary::AngularAcceleration([1.0, 0.0, 0.0]), Boundary::AngularVelocity([0.0; 3])),
    ];
    let (mut worst_angle, mut worst_rate) = (0.0f64, 0.0f64);
    for (start, end) in ends {
        let spline = RotationSpline::new(&times, &keys, start, end).unwrap();
        let v = serde_json::to_value(&spline).unwrap();
        let rates = spline.knot_angular_velocities();
        assert_eq!(v["start"], json!({"AngularVelocity": rates[0]}));
        assert_eq!(v["end"], json!({"AngularVelocity": rates[rates.len() - 1]}));
        let back: RotationSpline<f64> = serde_json::from_value(v).unwrap();
        assert_eq!(back.keys(), spline.keys());
        let (angle, rate) = difference(&spline, &back);
        worst_angle = worst_angle.max(angle);
        worst_rate = worst_rate.max(rate);
    }
    println!("[accuracy] serde: RotationSpline rebuilt: {worst_angle:.2e} rad, rates {worst_rate:.2e} relative");
    assert!(worst_angle <= 1e-15, "{worst_angle:e}");
    assert!(worst_rate <= 1e-13, "{worst_rate:e}");
}

#[test]
fn secant_ends_and_extrapolation_survive_a_round_trip() {
    let (times, keys) = keyframes();
    let spline = RotationSpline::new(&times, &keys, Boundary::Secant, Boundary::Secant).unwrap();
    let v = serde_json::to_value(&spline).unwrap();
    assert!(v.get("extrapolate").is_none(), "off: the old form");
    let on = spline.clone().with_extrapolation(true);
    let v = serde_json::to_value(&on).unwrap();
    assert_eq!(v["extrapolate"], json!(true));
    let back: RotationSpline<f64> = serde_json::from_value(v).unwrap();
    assert!(back.extrapolates());
    let beyond = times[times.len() - 1] + 0.5;
    assert!(back.rotation(beyond).unwrap().angle_to(on.rotation(beyond).unwrap()) < 1e-14);
    let secant: Boundary<f64> = serde_json::from_value(json!("Secant")).unwrap();
    assert_eq!(secant, Boundary::Secant);
}

#[test]
fn a_spline_with_unwritable_end_rates_is_a_serialiser_error() {
    // keys 5e-324 apart turn a quarter turn: rates beyond the largest float
    let keys = [Rotation::identity(), Rotation::from_rotvec([0.0, 0.0, 1.5]).unwrap()];
    let spline = RotationSpline::natural(&[0.0, 5e-324], &keys).unwrap();
    let e = serde_json::to_string(&spline).unwrap_err();
    assert!(e.to_string().contains("beyond the floating-point range"), "{e}");
}

#[test]
fn errors_serialise_with_their_fields() {
    let e = Slerp::<f64>::new(&[0.0], &[Rotation::identity()]).unwrap_err();
    assert_eq!(serde_json::to_value(&e).unwrap(), json!({"TooFew": {"what": "Slerp", "items": "keyframes", "needed": 2, "found": 1}}));
    let nested = Error::ZeroQuaternion { what: "rotation from quaternion" }.at(7);
    assert_eq!(
        serde_json::to_value(&nested).unwrap(),
        json!({"AtIndex": {"index": 7, "source": {"ZeroQuaternion": {"what": "rotation from quaternion"}}}})
    );
    let not_rot = Rotation::<f64>::from_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]).unwrap_err();
    let v = serde_json::to_value(&not_rot).unwrap();
    assert_eq!(v["NotARotation"]["det"], json!(-1.0));
}

#[test]
fn rigid_transforms_and_dual_quaternions_round_trip_exactly() {
    fn run<T: RealBits + serde::Serialize + serde::de::DeserializeOwned>() {
        for t in transforms::<T>() {
            assert_eq!(round_trip(&t).to_array().map(Bits::to_bits_u64), t.to_array().map(Bits::to_bits_u64), "{t:?}");
            let d = t.as_dual_quat() * T::lit(3.5); // any eight numbers
            assert_eq!(round_trip(&d).to_array().map(Bits::to_bits_u64), d.to_array().map(Bits::to_bits_u64));
        }
    }
    run::<f64>();
    run::<f32>();
}

#[test]
fn the_rigid_wire_formats() {
    let r = Rotation::from_quaternion(Quaternion::new(0.0, 0.0, 0.0, 1.0)).unwrap();
    let t = RigidTransform::from_components([1.0, 2.0, 3.0], r).unwrap();
    let wire = json!({"rotation": {"w": 0.0, "x": 0.0, "y": 0.0, "z": 1.0}, "translation": [1.0, 2.0, 3.0]});
    assert_eq!(serde_json::to_value(t).unwrap(), wire);
    let d = DualQuaternion::new(Quaternion::new(1.0, 2.0, 3.0, 4.0), Quaternion::new(5.0, 6.0, 7.0, 8.0));
    let dwire = json!({"real": {"w": 1.0, "x": 2.0, "y": 3.0, "z": 4.0}, "dual": {"w": 5.0, "x": 6.0, "y": 7.0, "z": 8.0}});
    assert_eq!(serde_json::to_value(d).unwrap(), dwire);
    assert_eq!(serde_json::from_value::<DualQuaternion<f64>>(dwire).unwrap(), d);
    // a quaternion as a sequence is read as [w, x, y, z], in either type
    let seq = serde_json::from_value::<RigidTransform<f64>>(json!({"rotation": [0, 0, 0, 1], "translation": [1, 2, 3]})).unwrap();
    assert_eq!(seq, t);
    let extra = serde_json::from_value::<RigidTransform<f64>>(json!({"rotation": [1, 0, 0, 0], "translation": [0, 0, 0], "scale": 1}));
    assert!(extra.unwrap_err().to_string().contains("unknown field `scale`"));
}

#[test]
fn a_deserialised_transform_is_checked() {
    // the rotation is normalised (unit to 2 ulp) or refused, as a Rotation's
    let t: RigidTransform<f64> = serde_json::from_value(json!({"rotation": [0, 0, 3, 4], "translation": [1, 0, 0]})).unwrap();
    assert_eq!(t.to_array(), [0.0, 0.0, 0.6, 0.8, 1.0, 0.0, 0.0]);
    let zero = serde_json::from_value::<RigidTransform<f64>>(json!({"rotation": [0, 0, 0, 0], "translation": [1, 0, 0]}));
    assert!(zero.unwrap_err().to_string().contains("the quaternion is zero"));
    // a non-finite translation (which JSON cannot write, so through serde's own deserialisers)
    use serde::de::value::MapDeserializer;
    let entries = vec![("rotation", vec![1.0, 0.0, 0.0, 0.0]), ("translation", vec![0.0, f64::NAN, 0.0])];
    let e = RigidTransform::<f64>::deserialize(MapDeserializer::<_, ValueError>::new(entries.into_iter())).unwrap_err();
    assert!(e.to_string().contains("non-finite"), "{e}");
}

#[test]
fn transform_slerp_is_rebuilt_bit_for_bit() {
    let keys: Vec<RigidTransform<f64>> = transforms::<f64>().into_iter().step_by(37).take(5).collect();
    let times = [0.0, 0.5, 1.25, 2.0, 4.0];
    for decoupled in [false, true] {
        let interp = TransformSlerp::new(&times, &keys, decoupled).unwrap();
        let json = serde_json::to_value(&interp).unwrap();
        assert_eq!(json["decoupled"], json!(decoupled));
        assert_eq!(json["times"], json!(times));
        let back: TransformSlerp<f64> = serde_json::from_value(json).unwrap();
        assert_eq!(back.keys(), interp.keys());
        for t in [0.0, 0.3, 0.5, 1.0, 1.7, 3.99, 4.0] {
            assert_eq!(back.transform(t).unwrap(), interp.transform(t).unwrap(), "{t} {decoupled}");
        }
    }
    // the constructor's checks on the way in
    let t = serde_json::to_value(keys[0]).unwrap();
    let unsorted = json!({"times": [0.0, 0.0], "transforms": [t, t], "decoupled": false});
    let e = serde_json::from_value::<TransformSlerp<f64>>(unsorted).unwrap_err();
    assert!(e.to_string().contains("increasing"), "{e}");
    let short = json!({"times": [0.0], "transforms": [t], "decoupled": true});
    assert!(serde_json::from_value::<TransformSlerp<f64>>(short).is_err());
}
