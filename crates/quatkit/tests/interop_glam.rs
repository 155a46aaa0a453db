//! The `glam` feature: glam stores quaternions `x, y, z, w` and matrices by column, quatkit
//! `[w, x, y, z]` and by row; the conversions must give the same rotation of every vector,
//! the same matrix and the same composition order, in f64 and f32.
#![cfg(feature = "glam")]

mod interop_common;

use glam::{Affine3A, DAffine3, DMat3, DQuat, DVec3, Mat3, Quat, Vec3, Vec3A};
use interop_common::{point_error, rotations, transforms, vec_error, vectors};
use quatkit::{Error, Quaternion, RigidTransform, Rotation};

/// One scalar type's checks: `$t`, glam's quaternion, matrix and vector types.
macro_rules! glam_checks {
    ($name:ident, $t:ty, $quat:ident, $mat:ident, $vec:ident, $tol:expr) => {
        #[test]
        fn $name() {
            let rs = rotations::<$t>();
            let mut worst = 0.0f64;
            for (i, &r) in rs.iter().enumerate() {
                let q = $quat::from(r);
                let a = r.to_array();
                assert_eq!([q.w, q.x, q.y, q.z], a);
                assert_eq!(q.to_array(), [a[1], a[2], a[3], a[0]]); // glam's storage: scalar last
                assert_eq!(Quaternion::from(q), r.quaternion());
                assert_eq!($quat::from(r.quaternion()), q);
                assert_eq!(Rotation::try_from(q).unwrap(), r); // unit: bit for bit

                let m = $mat::from(r);
                let ours = r.to_matrix();
                for row in 0..3 {
                    assert_eq!(m.row(row).to_array(), ours[row]);
                }
                assert!(Rotation::try_from(m).unwrap().angle_to(r) <= 8.0 * <$t>::EPSILON);
                // glam's own matrix of the converted quaternion is the same matrix
                let theirs = $mat::from_quat(q);
                worst = worst.max((0..3).map(|c| (theirs.col(c) - m.col(c)).abs().max_element() as f64).fold(0.0, f64::max));

                for p in vectors::<$t>() {
                    let want = r.apply(p);
                    worst = worst.max(vec_error((q * $vec::from(p)).to_array(), want));
                    worst = worst.max(vec_error((m * $vec::from(p)).to_array(), want));
                }
                // composition: "s first, then r" is r * s in both
                let s = rs[(i + 1) % rs.len()];
                let (ours, theirs) = ($quat::from(r * s), q * $quat::from(s));
                worst = worst.max([ours.x - theirs.x, ours.y - theirs.y, ours.z - theirs.z, ours.w - theirs.w].iter().fold(0.0f64, |m, d| m.max(d.abs() as f64)));
            }
            println!("[accuracy] glam {}: largest difference {:.2} eps", stringify!($t), worst / <$t>::EPSILON as f64);
            assert!(worst <= $tol * <$t>::EPSILON as f64, "{worst:e}");
        }
    };
}

glam_checks!(f64_conversions_agree_with_glam, f64, DQuat, DMat3, DVec3, 16.0);
glam_checks!(f32_conversions_agree_with_glam, f32, Quat, Mat3, Vec3, 16.0);

#[test]
fn glam_constructors_give_the_same_rotations() {
    let a = 0.7;
    for (axis, theirs) in [
        ([1.0, 0.0, 0.0], DQuat::from_rotation_x(a)),
        ([0.0, 1.0, 0.0], DQuat::from_rotation_y(a)),
        ([0.0, 0.0, 1.0], DQuat::from_rotation_z(a)),
    ] {
        let ours = Rotation::from_axis_angle(axis, a).unwrap();
        assert!(ours.angle_to(Rotation::try_from(theirs).unwrap()) <= 2.0 * f64::EPSILON);
    }
}

#[test]
fn into_a_rotation_is_checked() {
    // a glam quaternion may be anything: normalised, or refused
    assert_eq!(Rotation::try_from(DQuat::from_xyzw(0.0, 0.0, 4.0, 3.0)).unwrap().to_array(), [0.6, 0.0, 0.0, 0.8]);
    assert!(matches!(Rotation::try_from(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Err(Error::ZeroQuaternion { .. })));
    assert!(matches!(Rotation::try_from(Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0)), Err(Error::NonFinite { .. })));
    assert!(matches!(Rotation::try_from(DMat3::from_diagonal(DVec3::new(1.0, -1.0, 1.0))), Err(Error::NotARotation { .. })));
    assert!(matches!(Rotation::try_from(Mat3::from_diagonal(Vec3::splat(2.0))), Err(Error::NotARotation { .. })));
}

/// Rigid transforms ⇄ `DAffine3`/`Affine3A`: the same matrix and translation, every point
/// moved alike, composition in the same order, and the way back exact.
macro_rules! glam_affine_checks {
    ($name:ident, $t:ty, $affine:ident, $vec:ident, $tol:expr) => {
        #[test]
        fn $name() {
            let ts = transforms::<$t>();
            let mut worst = 0.0f64;
            for (i, &t) in ts.iter().enumerate() {
                let a = $affine::from(t);
                let m = t.as_matrix();
                for row in 0..3 {
                    assert_eq!(a.matrix3.row(row).to_array(), [m[row][0], m[row][1], m[row][2]]);
                }
                assert_eq!(a.translation.to_array(), t.translation());
                // back: the rotation from the matrix (within rounding), the translation exactly
                let back = RigidTransform::try_from(a).unwrap();
                assert_eq!(back.translation(), t.translation());
                assert!(back.rotation().angle_to(t.rotation()) <= 8.0 * <$t>::EPSILON, "{i}");
                for p in vectors::<$t>() {
                    worst = worst.max(point_error(a.transform_point3(p.into()).to_array(), t.apply(p), p, t.translation()));
                    worst = worst.max(vec_error(a.transform_vector3(p.into()).to_array(), t.rotation().apply(p)));
                }
                // composition: "s first, then t" is t * s in both
                let s = ts[(i + 3) % ts.len()];
                let (ours, theirs) = ($affine::from(t * s), a * $affine::from(s));
                let p = $vec::new(0.3, -2.0, 1.25);
                let scale = 1.0f64.max(t.translation().iter().chain(&s.translation()).fold(0.0f64, |m, x| m.max(x.abs() as f64)));
                worst = worst.max(((ours.transform_point3(p.into()) - theirs.transform_point3(p.into())).abs().max_element() as f64) / scale);
            }
            println!("[accuracy] glam {}: transforms, largest difference {:.2} eps", stringify!($affine), worst / <$t>::EPSILON as f64);
            assert!(worst <= $tol * <$t>::EPSILON as f64, "{worst:e}");
        }
    };
}

glam_affine_checks!(f64_transforms_agree_with_daffine3, f64, DAffine3, DVec3, 16.0);
glam_affine_checks!(f32_transforms_agree_with_affine3a, f32, Affine3A, Vec3, 16.0);

#[test]
fn glam_affine_constructors_give_the_same_transforms() {
    let q = DQuat::from_rotation_y(0.7);
    let theirs = DAffine3::from_rotation_translation(q, DVec3::new(1.0, 2.0, 3.0));
    let ours = RigidTransform::from_components([1.0, 2.0, 3.0], Rotation::from_axis_angle([0.0, 1.0, 0.0], 0.7).unwrap()).unwrap();
    assert!(RigidTransform::try_from(theirs).unwrap().approx_eq(ours, 2.0 * f64::EPSILON, 0.0));
    assert_eq!(RigidTransform::try_from(DAffine3::IDENTITY).unwrap(), RigidTransform::identity());
}

#[test]
fn a_non_rigid_affine_is_refused() {
    // scaled, sheared, mirrored: not rigid motions, so not RigidTransforms
    let scaled = DAffine3::from_scale(DVec3::new(1.0, 1.0, 1.01));
    let sheared = DAffine3::from_mat3(DMat3::from_cols(DVec3::X, DVec3::new(0.1, 1.0, 0.0), DVec3::Z));
    let mirrored = DAffine3::from_scale(DVec3::new(1.0, -1.0, 1.0));
    for a in [scaled, sheared, mirrored] {
        assert!(matches!(RigidTransform::try_from(a), Err(Error::NotARotation { .. })), "{a:?}");
    }
    assert!(matches!(RigidTransform::try_from(Affine3A::from_scale(Vec3::splat(2.0))), Err(Error::NotARotation { .. })));
    let mut nan = DAffine3::IDENTITY;
    nan.translation.y = f64::NAN;
    assert!(matches!(RigidTransform::try_from(nan), Err(Error::NonFinite { .. })));
    let mut inf = Affine3A::IDENTITY;
    inf.translation = Vec3A::new(0.0, 0.0, f32::INFINITY);
    assert!(matches!(RigidTransform::try_from(inf), Err(Error::NonFinite { .. })));
}
