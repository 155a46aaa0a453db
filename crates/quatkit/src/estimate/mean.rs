//! The chordal L2 mean of rotations (Markley, Cheng, Crassidis & Oshman 2007, "Averaging
//! quaternions", J. Guidance 30(4)): the unit `q` maximising `Σ wᵢ (qᵢ·q)²`, i.e. the top
//! eigenvector of `M = Σ wᵢ qᵢ qᵢᵀ`. It minimises the weighted sum of squared Frobenius
//! distances `‖R(q) − R(qᵢ)‖²`, and flipping the sign of any `qᵢ` leaves `M` unchanged.

use crate::error::{check_finite_element, Error};
use crate::linalg::top_eigenvector;
use crate::quaternion::Quaternion;
use crate::real::{ldexp, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The weighted chordal L2 mean of `rotations` (canonical form, `w ≥ 0`), unit to 2 ulp.
    /// Only the ratios of the weights matter: they are scaled by an exact power of two so
    /// that the largest is in `[1, 2)`, and weights as large as `[1e308, 1e308]` (whose sum
    /// overflows) or as small as `[5e-324, 5e-324]` give the unweighted mean.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no rotations, a negative weight or all-zero weights;
    /// [`Error::NonFinite`] for a NaN or infinite weight (these name the first bad weight,
    /// `"weights[1] = -1"`) or rotation; [`Error::LengthMismatch`] for weights of another
    /// length; [`Error::NotUnique`] when no single rotation is the mean (e.g. two rotations
    /// 180° apart).
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let a = Rotation::from_rotvec([0.0f64, 0.0, 0.1]).unwrap();
    /// let b = Rotation::from_rotvec([0.0, 0.0, 0.3]).unwrap();
    /// let m = Rotation::mean(&[a, b], None).unwrap();
    /// assert!((m.to_rotvec()[2] - 0.2).abs() < 1e-15);
    /// ```
    pub fn mean(rotations: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
        const WHAT: &str = "mean";
        if rotations.is_empty() {
            return Err(Error::InvalidArgument { what: WHAT, message: "the mean of no rotations is undefined".into() });
        }
        let e = super::check_weights(WHAT, "mean: weights", weights, rotations.len())?;
        let mut m = [[0.0f64; 4]; 4];
        for (n, r) in rotations.iter().enumerate() {
            check_finite_element(WHAT, "rotations", n, &r.to_array())?;
            let q = r.to_array().map(<T as Real>::as_f64);
            let w = weights.map_or(1.0, |w| ldexp(w[n].as_f64(), -e));
            for i in 0..4 {
                for j in 0..4 {
                    m[i][j] += w * q[i] * q[j];
                }
            }
        }
        let hint = "the rotations are spread so that no single one is closest to all (e.g. 180° apart)";
        let (v, _, _) = top_eigenvector(m, WHAT, hint)?;
        let q = Quaternion::new(T::lit(v[0]), T::lit(v[1]), T::lit(v[2]), T::lit(v[3]));
        Ok(Rotation::from_product(q.normalize_unchecked()).canonical())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn sign_invariant_and_weighted() {
        let rs: Vec<R> = [0.1, 0.2, 0.35].iter().map(|&t| R::from_rotvec([t, -t, 0.5 * t]).unwrap()).collect();
        let flipped: Vec<R> = rs.iter().enumerate().map(|(i, r)| if i % 2 == 0 { R::from_quaternion_unchecked(-r.quaternion()) } else { *r }).collect();
        let a = R::mean(&rs, None).unwrap();
        let b = R::mean(&flipped, None).unwrap();
        assert_eq!(a.angle_to(b), 0.0);
        let only_last = R::mean(&rs, Some(&[0.0, 0.0, 2.0])).unwrap();
        assert!(only_last.angle_to(rs[2]) < 1e-15);
        let opposite = [R::identity(), R::from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::PI).unwrap()];
        assert!(matches!(R::mean(&opposite, None), Err(Error::NotUnique { .. })));
        assert!(R::mean(&[], None).is_err());
    }
}
