//! The `nalgebra` feature: nalgebra stores quaternion coordinates `[i, j, k, w]` and
//! matrices by column, quatkit `[w, x, y, z]` and by row; the conversions must give the same
//! rotation of every vector, the same matrix and the same composition order, in f64 and f32.
#![cfg(feature = "nalgebra")]

mod interop_common;

use interop_common::{point_error, rotations, transforms, vec_error, vectors};
use nalgebra as na;
use quatkit::{Error, Quaternion, Real, RigidTransform, Rotation};

fn run<T: Real + na::RealField>() {
    let rs = rotations::<T>();
    let mut worst = 0.0f64;
    for (i, &r) in rs.iter().enumerate() {
        let a = r.to_array();
        let uq = na::UnitQuaternion::from(r);
        assert_eq!([uq.w, uq.i, uq.j, uq.k], a);
        assert_eq!(uq.coords.as_slice(), &[a[1], a[2], a[3], a[0]]); // nalgebra's storage: scalar last
        assert_eq!(Quaternion::from(uq.into_inner()), r.quaternion());
        assert_eq!(na::Quaternion::from(r.quaternion()), uq.into_inner());
        assert_eq!(Rotation::try_from(uq).unwrap(), r);

        let (m, rot3) = (na::Matrix3::from(r), na::Rotation3::from(r));
        let ours = r.to_matrix();
        for row in 0..3 {
            for col in 0..3 {
                assert_eq!(m[(row, col)], ours[row][col]);
                assert_eq!(rot3[(row, col)], ours[row][col]);
            }
        }
        assert!(Rotation::try_from(m).unwrap().angle_to(r) <= T::lit(8.0) * T::epsilon());
        assert!(Rotation::try_from(rot3).unwrap().angle_to(r) <= T::lit(8.0) * T::epsilon());
        // nalgebra's own matrix of the converted quaternion is the same matrix
        let theirs = uq.to_rotation_matrix();
        worst = worst.max((theirs.matrix() - m).abs().max().as_f64());

        for p in vectors::<T>() {
            let v = na::Vector3::from(p);
            let want = r.apply(p);
            for got in [uq * v, rot3 * v, m * v] {
                worst = worst.max(vec_error([got.x, got.y, got.z], want));
            }
        }
        // composition: "s first, then r" is r * s in both
        let s = rs[(i + 1) % rs.len()];
        let d = na::UnitQuaternion::from(r * s).into_inner() - (uq * na::UnitQuaternion::from(s)).into_inner();
        worst = worst.max(d.coords.abs().max().as_f64());
    }
    println!("[accuracy] nalgebra {}: largest difference {:.2} eps", core::any::type_name::<T>(), worst / T::epsilon().as_f64());
    assert!(worst <= 16.0 * T::epsilon().as_f64(), "{worst:e}");
}

#[test]
fn f64_conversions_agree_with_nalgebra() {
    run::<f64>();
}

#[test]
fn f32_conversions_agree_with_nalgebra() {
    run::<f32>();
}

#[test]
fn nalgebra_constructors_give_the_same_rotations() {
    let (axis, angle) = ([0.3, -0.5, 0.8], 2.1);
    let ours = Rotation::from_axis_angle(axis, angle).unwrap();
    let theirs = na::UnitQuaternion::from_axis_angle(&na::Unit::new_normalize(na::Vector3::from(axis)), angle);
    assert!(ours.angle_to(Rotation::try_from(theirs).unwrap()) <= 4.0 * f64::EPSILON);
    let euler = na::Rotation3::from_euler_angles(0.1, -0.4, 1.3); // roll, pitch, yaw: extrinsic xyz
    let ours = Rotation::from_euler("xyz", &[0.1, -0.4, 1.3]).unwrap();
    assert!(ours.angle_to(Rotation::try_from(euler).unwrap()) <= 8.0 * f64::EPSILON);
}

#[test]
fn into_a_rotation_is_checked() {
    let q = |w: f64, x: f64| na::Unit::new_unchecked(na::Quaternion::new(w, x, 0.0, 0.0));
    assert_eq!(Rotation::try_from(q(3.0, 4.0)).unwrap().to_array(), [0.6, 0.8, 0.0, 0.0]);
    assert!(matches!(Rotation::try_from(q(0.0, 0.0)), Err(Error::ZeroQuaternion { .. })));
    assert!(matches!(Rotation::try_from(q(f64::NAN, 1.0)), Err(Error::NonFinite { .. })));
    let mirror = na::Matrix3::from_diagonal(&na::Vector3::new(-1.0, 1.0, 1.0));
    assert!(matches!(Rotation::try_from(mirror), Err(Error::NotARotation { .. })));
    let scaled = na::Rotation3::from_matrix_unchecked(na::Matrix3::identity() * 2.0);
    assert!(matches!(Rotation::try_from(scaled), Err(Error::NotARotation { .. })));
}

/// Rigid transforms ⇄ `Isometry3` (the same numbers, both ways) and `Matrix4` (the same
/// homogeneous matrix): every point moved alike and composition in the same order.
fn run_transforms<T: Real + na::RealField>() {
    let ts = transforms::<T>();
    let mut worst = 0.0f64;
    for (i, &t) in ts.iter().enumerate() {
        let iso = na::Isometry3::from(t);
        let q = t.rotation().to_array();
        assert_eq!([iso.rotation.w, iso.rotation.i, iso.rotation.j, iso.rotation.k], q);
        assert_eq!(iso.translation.vector.as_slice(), &t.translation());
        assert_eq!(RigidTransform::try_from(iso).unwrap(), t); // bit for bit
        let m = na::Matrix4::from(t);
        let ours = t.as_matrix();
        for (row, line) in ours.iter().enumerate() {
            for (col, &x) in line.iter().enumerate() {
                assert_eq!(m[(row, col)], x);
            }
        }
        let back = RigidTransform::try_from(m).unwrap();
        assert_eq!(back.translation(), t.translation());
        assert!(back.rotation().angle_to(t.rotation()) <= T::lit(8.0) * T::epsilon());
        // nalgebra's own homogeneous matrix of the isometry is the same matrix
        worst = worst.max((iso.to_homogeneous() - m).abs().max().as_f64() / 1.0f64.max(t.translation().iter().fold(0.0, |a, x| a.max(x.as_f64().abs()))));
        for p in vectors::<T>() {
            let want = t.apply(p);
            let got = iso * na::Point3::from(p);
            worst = worst.max(point_error([got.x, got.y, got.z], want, p, t.translation()));
            let h = m * na::Vector4::new(p[0], p[1], p[2], T::one());
            worst = worst.max(point_error([h.x, h.y, h.z], want, p, t.translation()));
        }
        // composition: "s first, then t" is t * s in both
        let s = ts[(i + 3) % ts.len()];
        let (ours, theirs) = (na::Isometry3::from(t * s), iso * na::Isometry3::from(s));
        let scale = 1.0f64.max(t.translation().iter().chain(&s.translation()).fold(0.0, |a, x| a.max(x.as_f64().abs())));
        worst = worst.max((ours.translation.vector - theirs.translation.vector).abs().max().as_f64() / scale);
        worst = worst.max(ours.rotation.angle_to(&theirs.rotation).as_f64());
    }
    println!("[accuracy] nalgebra {}: transforms, largest difference {:.2} eps", core::any::type_name::<T>(), worst / T::epsilon().as_f64());
    assert!(worst <= 16.0 * T::epsilon().as_f64(), "{worst:e}");
}

#[test]
fn f64_transforms_agree_with_nalgebra() {
    run_transforms::<f64>();
}

#[test]
fn f32_transforms_agree_with_nalgebra() {
    run_transforms::<f32>();
}

#[test]
fn into_a_transform_is_checked() {
    let q = |w: f64, x: f64| na::Unit::new_unchecked(na::Quaternion::new(w, x, 0.0, 0.0));
    let iso = |w: f64, x: f64, t: f64| na::Isometry3::from_parts(na::Translation3::new(t, 0.0, 0.0), q(w, x));
    assert_eq!(RigidTransform::try_from(iso(3.0, 4.0, 1.0)).unwrap().to_array(), [0.6, 0.8, 0.0, 0.0, 1.0, 0.0, 0.0]);
    assert!(matches!(RigidTransform::try_from(iso(0.0, 0.0, 1.0)), Err(Error::ZeroQuaternion { .. })));
    assert!(matches!(RigidTransform::try_from(iso(1.0, 0.0, f64::NAN)), Err(Error::NonFinite { .. })));
    // homogeneous matrices that are not rigid motions: scaled, mirrored, projective
    assert!(matches!(RigidTransform::try_from(na::Matrix4::new_scaling(1.01)), Err(Error::NotARotation { .. })));
    let mirror = na::Matrix4::from_diagonal(&na::Vector4::new(1.0, -1.0, 1.0, 1.0));
    assert!(matches!(RigidTransform::try_from(mirror), Err(Error::NotARotation { .. })));
    let mut projective = na::Matrix4::<f64>::identity();
    projective[(3, 1)] = 0.5;
    assert!(matches!(RigidTransform::try_from(projective), Err(Error::InvalidArgument { .. })));
}
