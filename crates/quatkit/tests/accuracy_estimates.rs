//! Accuracy of Euler angles, MRP, Gibbs vectors, the shortest arc, Wahba's problem and the
//! mean against the mpmath vectors (`cargo test --test accuracy_estimates -- --show-output`).

mod common;
use common::*;
use quatkit::{Real, Rotation};

fn in_subset(section: &str, i: usize, label_part: &str) -> bool {
    let subsets = vectors()["meta"]["subsets"][section].as_array().unwrap();
    subsets.iter().any(|s| {
        s[0].as_str().unwrap().contains(label_part) && (s[1].as_u64().unwrap() as usize..s[2].as_u64().unwrap() as usize).contains(&i)
    })
}

#[test]
fn euler_angles_both_ways() {
    let mut from = Worst::new("Euler angles -> quaternion, 24 sequences", "rad");
    let mut round = Worst::new("quaternion -> Euler -> quaternion", "rad");
    let mut near = Worst::new("  ... of which within 1e-7 of gimbal lock", "rad");
    for (i, c) in section("euler").iter().enumerate() {
        let seq = c["seq"].as_str().unwrap();
        let angles = arr::<3>(&c["angles"]);
        let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        let r = Rotation::from_euler(seq, &angles).unwrap();
        from.see(rotation_error(r.to_array(), hi, lo), || format!("case {i} {seq} {angles:?}"));
        // the round trip starts from the reference rounded to doubles and is measured against
        // that input (its own rounding is not a loss of the round trip)
        let input = rot(quat(&c["q"]));
        let e = input.to_euler(seq).unwrap();
        let back = Rotation::from_euler(seq, &e.angles).unwrap();
        let err = rotation_error(back.to_array(), input.to_array(), [0.0; 4]);
        round.see(err, || format!("case {i} {seq} {angles:?} -> {:?}", e.angles));
        let lock_distance = if seq.as_bytes()[0] == seq.as_bytes()[2] {
            angles[1].abs().min((std::f64::consts::PI - angles[1]).abs())
        } else {
            (std::f64::consts::FRAC_PI_2 - angles[1].abs()).abs()
        };
        if lock_distance <= 1e-7 {
            near.see(err, || format!("case {i} {seq} {angles:?}"));
        }
    }
    from.check(1e-15);
    round.check(1e-15);
    near.check(1e-15);
}

#[test]
fn shortest_arc_up_to_and_at_180_degrees() {
    let mut all = Worst::new("shortest arc a -> b", "rad");
    let mut anti = Worst::new("  ... near antiparallel (pi - 1e-1 .. pi - 1e-15)", "rad");
    for (i, c) in section("two_vectors").iter().enumerate() {
        let (a, b) = (arr::<3>(&c["a"]), arr::<3>(&c["b"]));
        let r = Rotation::from_two_vectors(a, b).unwrap();
        let err = rotation_error(r.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        all.see(err, || format!("case {i}"));
        if in_subset("two_vectors", i, "antiparallel") {
            anti.see(err, || format!("case {i}"));
        }
    }
    all.check(1e-15);
    anti.check(1e-15);
}

#[test]
fn modified_rodrigues_and_gibbs() {
    let mut to_mrp = Worst::new("quaternion -> MRP, |p - p_ref| (|p| <= 1)", "ulp");
    for (i, c) in section("mrp").iter().enumerate() {
        let p = rot(quat(&c["q"])).to_mrp();
        let (hi, lo) = (arr::<3>(&c["p"]), arr::<3>(&c["p_lo"]));
        let e = f64::norm_of(&diff(p, hi, lo)) / ULP;
        // at exactly π both shadows are valid: p and -p
        let e = if in_subset("mrp", i, "either_shadow") { e.min(f64::norm_of(&diff(p.map(|x| -x), hi, lo)) / ULP) } else { e };
        to_mrp.see(e, || format!("case {i}"));
    }
    let mut from_mrp = Worst::new("MRP -> quaternion", "rad");
    for (i, c) in section("mrp_to_quat").iter().enumerate() {
        let r = Rotation::from_mrp(arr::<3>(&c["p"])).unwrap();
        from_mrp.see(rotation_error(r.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), || format!("case {i}"));
    }
    let mut to_g = Worst::new("quaternion -> Gibbs vector, relative", "ulp");
    for (i, c) in section("gibbs").iter().enumerate() {
        let g = rot(quat(&c["q"])).to_gibbs().unwrap();
        to_g.see(rel_error(g, arr::<3>(&c["g"]), arr::<3>(&c["g_lo"])) / ULP, || format!("case {i}"));
    }
    let mut from_g = Worst::new("Gibbs vector -> quaternion", "rad");
    for (i, c) in section("gibbs_to_quat").iter().enumerate() {
        let r = Rotation::from_gibbs(arr::<3>(&c["g"])).unwrap();
        from_g.see(rotation_error(r.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), || format!("case {i}"));
    }
    to_mrp.check(4.0);
    from_mrp.check(5e-16);
    to_g.check(4.0);
    from_g.check(5e-16);
}

fn vec_list(v: &serde_json::Value) -> Vec<[f64; 3]> {
    v.as_array().unwrap().iter().map(arr::<3>).collect()
}

#[test]
fn wahba_and_mean() {
    // The q-method alone is accurate to ε‖K‖/(λ1 − λ2), 3e-14 on the nearly collinear sets
    // here; the Newton polish (B in double-double) brings every set to rounding level.
    let mut q_err = Worst::new("align_vectors rotation, all 300 sets", "rad");
    let mut q_spread = Worst::new("align_vectors rotation, noise-free N >= 3", "rad");
    let mut rssd_err = Worst::new("align_vectors rssd, |rssd - ref| / sqrt(sum w |b|^2)", "rel");
    for (i, c) in section("align").iter().enumerate() {
        let (a, b) = (vec_list(&c["a"]), vec_list(&c["b"]));
        let w: Option<Vec<f64>> = c["weights"].as_array().map(|w| w.iter().map(f).collect());
        let (r, rssd) = Rotation::align_vectors(&a, &b, w.as_deref()).unwrap();
        let err = rotation_error(r.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        q_err.see(err, || format!("case {i}"));
        if a.len() >= 3 && in_subset("align", i, "noise_free") {
            q_spread.see(err, || format!("case {i}"));
        }
        let scale: f64 = b.iter().enumerate().map(|(n, v)| w.as_ref().map_or(1.0, |w| w[n]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])).sum::<f64>().sqrt();
        rssd_err.see(((rssd - f(&c["rssd"])) - f(&c["rssd_lo"])).abs() / scale, || format!("case {i}"));
    }
    let mut m_err = Worst::new("chordal mean", "rad");
    for (i, c) in section("mean").iter().enumerate() {
        let rs: Vec<Rotation<f64>> = c["quats"].as_array().unwrap().iter().map(|q| rot(quat(q))).collect();
        let w: Option<Vec<f64>> = c["weights"].as_array().map(|w| w.iter().map(f).collect());
        let m = Rotation::mean(&rs, w.as_deref()).unwrap();
        m_err.see(rotation_error(m.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), || format!("case {i}"));
    }
    q_err.check(1e-15);
    q_spread.check(1e-15);
    rssd_err.check(2e-15);
    m_err.check(2e-15); // ε‖M‖/(λ1 − λ2) grows with the spread of the inputs
}
