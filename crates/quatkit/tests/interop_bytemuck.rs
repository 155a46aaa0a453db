//! The `bytemuck` feature: the layouts it relies on, slice casts both ways for quaternions
//! and one way for rotations (that the other way does not compile is a `compile_fail`
//! doctest in `src/interop/bytemuck.rs`).
#![cfg(feature = "bytemuck")]

mod interop_common;

use core::mem::{align_of, size_of};
use interop_common::{rotations, transforms};
use quatkit::{DualQuaternion, Quaternion, RigidTransform, Rotation};

#[test]
fn layouts_are_four_scalars() {
    assert_eq!((size_of::<Quaternion<f64>>(), align_of::<Quaternion<f64>>()), (32, 8));
    assert_eq!((size_of::<Quaternion<f32>>(), align_of::<Quaternion<f32>>()), (16, 4));
    assert_eq!((size_of::<Rotation<f64>>(), align_of::<Rotation<f64>>()), (32, 8));
    assert_eq!((size_of::<Rotation<f32>>(), align_of::<Rotation<f32>>()), (16, 4));
    assert_eq!(size_of::<[Rotation<f64>; 3]>(), 3 * 32);
    assert_eq!((size_of::<RigidTransform<f64>>(), align_of::<RigidTransform<f64>>()), (56, 8));
    assert_eq!((size_of::<RigidTransform<f32>>(), align_of::<RigidTransform<f32>>()), (28, 4));
    assert_eq!((size_of::<DualQuaternion<f64>>(), align_of::<DualQuaternion<f64>>()), (64, 8));
    assert_eq!((size_of::<DualQuaternion<f32>>(), align_of::<DualQuaternion<f32>>()), (32, 4));
}

#[test]
fn transforms_cast_one_way() {
    let ts = transforms::<f64>();
    let records: &[[f64; 7]] = bytemuck::cast_slice(&ts);
    let flat: &[f64] = bytemuck::cast_slice(&ts);
    assert_eq!((records.len(), flat.len()), (ts.len(), 7 * ts.len()));
    for (i, t) in ts.iter().enumerate() {
        assert_eq!(records[i], t.to_array()); // [w, x, y, z, t_x, t_y, t_z]
        assert_eq!(flat[7 * i + 4..7 * i + 7], t.translation());
    }
    let back: Vec<RigidTransform<f64>> = records.iter().map(|&a| RigidTransform::from_array(a).unwrap()).collect();
    assert_eq!(back, ts);
    let t32 = transforms::<f32>();
    assert_eq!(bytemuck::cast_slice::<RigidTransform<f32>, [f32; 7]>(&t32)[2], t32[2].to_array());
}

#[test]
fn dual_quaternions_cast_both_ways() {
    let ts = transforms::<f64>();
    let dqs: Vec<DualQuaternion<f64>> = ts.iter().map(|t| t.as_dual_quat()).collect();
    let records: &[[f64; 8]] = bytemuck::cast_slice(&dqs);
    for (r, d) in records.iter().zip(&dqs) {
        assert_eq!(*r, d.to_array()); // [q_r, q_d], each scalar first
    }
    let mut flat: Vec<f64> = records.concat();
    let back: &mut [DualQuaternion<f64>] = bytemuck::cast_slice_mut(&mut flat);
    assert_eq!(back, &dqs[..]);
    back[0] = back[1] * back[2];
    assert_eq!(flat[..8], (dqs[1] * dqs[2]).to_array());
    let zero: DualQuaternion<f32> = bytemuck::Zeroable::zeroed();
    assert_eq!(zero, DualQuaternion::zero());
    assert!(bytemuck::try_cast_slice::<f64, DualQuaternion<f64>>(&[0.0; 12]).is_err());
}

#[test]
fn quaternions_cast_both_ways_scalar_first() {
    let mut flat: Vec<f64> = (0..12).map(f64::from).collect();
    let qs: &[Quaternion<f64>] = bytemuck::cast_slice(&flat);
    assert_eq!(qs.len(), 3);
    assert_eq!(qs[1], Quaternion::new(4.0, 5.0, 6.0, 7.0));
    let qs: &mut [Quaternion<f64>] = bytemuck::cast_slice_mut(&mut flat);
    qs[2] = qs[0] * qs[1];
    let product = Quaternion::new(0.0, 1.0, 2.0, 3.0) * Quaternion::new(4.0, 5.0, 6.0, 7.0);
    assert_eq!(&flat[8..], &product.to_array());
    let arrays: &[[f64; 4]] = bytemuck::cast_slice(&flat);
    let back: &[Quaternion<f64>] = bytemuck::cast_slice(arrays);
    assert_eq!(back[2], product);
    let zero: Quaternion<f32> = bytemuck::Zeroable::zeroed();
    assert_eq!(zero, Quaternion::zero());
    let one = Quaternion::new(1.0f32, 2.0, 3.0, 4.0);
    let bytes = bytemuck::bytes_of(&one);
    assert_eq!(bytemuck::pod_read_unaligned::<Quaternion<f32>>(bytes), Quaternion::new(1.0, 2.0, 3.0, 4.0));
    // a length that is not a whole number of quaternions is an error, not a truncation
    assert!(bytemuck::try_cast_slice::<f64, Quaternion<f64>>(&[0.0; 6]).is_err());
}

#[test]
fn rotations_cast_one_way() {
    let rs = rotations::<f64>();
    let arrays: &[[f64; 4]] = bytemuck::cast_slice(&rs);
    let quats: &[Quaternion<f64>] = bytemuck::cast_slice(&rs);
    let flat: &[f64] = bytemuck::cast_slice(&rs);
    assert_eq!((arrays.len(), quats.len(), flat.len()), (rs.len(), rs.len(), 4 * rs.len()));
    for (i, r) in rs.iter().enumerate() {
        assert_eq!(arrays[i], r.to_array());
        assert_eq!(quats[i], r.quaternion());
        assert_eq!(flat[4 * i..4 * i + 4], r.to_array());
    }
    // and the way back is a constructor
    let back: Vec<Rotation<f64>> = arrays.iter().map(|&a| Rotation::from_quaternion(Quaternion::from_array(a)).unwrap()).collect();
    assert_eq!(back, rs);
    let r32 = rotations::<f32>();
    assert_eq!(bytemuck::cast_slice::<Rotation<f32>, f32>(&r32)[4..8], r32[1].to_array());
}
