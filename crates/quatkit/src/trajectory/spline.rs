//! [`RotationSpline`]: a C² rotation spline through keyframes — continuous angular velocity
//! and angular acceleration.
//!
//! The construction is documented on [`RotationSpline`].

use super::keyframes::{world_delta, Keyframes};
use super::{sealed, Interpolator, Motion, Order};
use crate::convert::matrix::Matrix3;
use crate::error::{check_finite, Error};
use crate::real::{vec3, Real};
use crate::so3::{
    left_jacobian, left_jacobian_inv, left_jacobian_rate_term, left_jacobian_rate_term_jacobian, left_jacobian_times,
    mat_add, mat_identity, mat_inverse, mat_mul, mat_scale, mat_sub, mat_vec,
};
use crate::Rotation;

/// The condition at one end of a [`RotationSpline`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Boundary<T> {
    /// Zero angular acceleration at the end (a "natural" spline); the same as
    /// `AngularAcceleration([0, 0, 0])`.
    #[default]
    Natural,
    /// A given angular velocity at the end (world frame, rad/s): a "clamped" spline.
    AngularVelocity([T; 3]),
    /// A given angular acceleration at the end (world frame, rad/s²).
    AngularAcceleration([T; 3]),
}

/// Maximum Newton iterations.
const MAX_ITERATIONS: usize = 50;

/// A C² curve through keyframes: cubic in the rotation vector on each segment, with the
/// angular velocity and the angular acceleration continuous at every knot (see the
/// construction below), and a chosen [`Boundary`] condition at each end.
///
/// * With **two keys** and natural ends it is Slerp (constant angular velocity); with given
///   end velocities it is the cubic Hermite curve in the rotation vector that has them.
/// * Keys are reproduced exactly (at `t = tₙ` too, where the cubic reaches `Δₙ₋₁` to
///   rounding).
/// * Derivatives are analytic (no finite differences): `ω = J_l(θ) θ̇`,
///   `ω̇ = J_l(θ) θ̈ + (d/dt J_l) θ̇`.
///
/// # Construction
/// Derived here from the kinematics; the idea — cubics in the rotation vector, rates at the knots
/// from a tridiagonal system — is the one of `scipy.spatial.transform.RotationSpline`.
///
/// On segment `i` (`hᵢ = tᵢ₊₁ − tᵢ`, `s = t − tᵢ`) the curve is `q(t) = Exp(θᵢ(s)) qᵢ` with a
/// cubic `θᵢ(s) = c₁s + c₂s² + c₃s³` in the rotation vector, `θᵢ(0) = 0` and
/// `θᵢ(hᵢ) = Δᵢ = Log(qᵢ₊₁ qᵢ*)` (shortest path, `‖Δᵢ‖ ≤ π`). With the left Jacobian `J_l`
/// ([`crate::so3`]), the world-frame angular velocity and acceleration are
///
/// `ω = J_l(θ) θ̇`,  `ω̇ = J_l(θ) θ̈ + (d/dt J_l(θ)) θ̇`.
///
/// At `s = 0`, `J_l = I` and the second term vanishes, so `ω = θ̇ᵢ(0)`, `ω̇ = θ̈ᵢ(0)`. The
/// unknowns are the angular velocities `ωₖ` at the knots: `θ̇ᵢ(0) = ωᵢ` and
/// `θ̇ᵢ(hᵢ) = J_l⁻¹(Δᵢ) ωᵢ₊₁` (continuity of ω), which with the two end values fix each
/// cubic (Hermite). Continuity of ω̇ at each interior knot `k` — using `J_l(Δ) Δ = Δ` — reads
///
/// `(2/hₖ₋₁) J_l(Δₖ₋₁) ωₖ₋₁ + (4/hₖ₋₁ + 4/hₖ) ωₖ + (2/hₖ) J_l⁻¹(Δₖ) ωₖ₊₁ + N(Δₖ₋₁, J_l⁻¹(Δₖ₋₁) ωₖ)
///  = 6Δₖ₋₁/hₖ₋₁² + 6Δₖ/hₖ²`,
///
/// with `N(θ, v) = (d/dt J_l) v` for `θ̇ = v` — quadratic in `ωₖ` alone. The end conditions
/// add one row each ([`Boundary`]). The system is block tridiagonal with a nonlinearity on
/// the diagonal only, so Newton's method keeps the structure: each iteration is one block
/// tridiagonal (Thomas) solve with 3×3 blocks, `O(n)`. It is block diagonally dominant
/// (`‖J_l‖ = 1`, `‖J_l⁻¹‖ ≤ π/2` for angles ≤ π), so no pivoting is needed. The first
/// iteration, from `ω = 0`, is the linear solve with `N` dropped. Iterations stop when the
/// update is at most `64 ε` relative to `max ‖ωₖ‖`; typical keyframes take 3–6.
///
/// ```
/// use quatkit::trajectory::{Boundary, Interpolator, Order, RotationSpline};
/// use quatkit::Rotation;
/// let keys = [[0.0f64, 0.0, 0.0], [0.8, 0.0, 0.0], [0.8, 1.0, 0.0], [0.0, 1.0, 0.5]]
///     .map(|v| Rotation::from_rotvec(v).unwrap());
/// let spin = [0.0, 0.0, 1.0];
/// let spline = RotationSpline::new(&[0.0, 1.0, 2.0, 4.0], &keys, Boundary::AngularVelocity(spin), Boundary::Natural)?;
/// assert!(spline.angular_velocity(0.0)?.iter().zip(spin).all(|(a, b)| (a - b).abs() < 1e-14));
/// // ω̇ is continuous at the knot t = 2:
/// let left = spline.motion_on_segment(1, 2.0, Order::AngularAcceleration)?.angular_acceleration;
/// let right = spline.motion_on_segment(2, 2.0, Order::AngularAcceleration)?.angular_acceleration;
/// assert!((0..3).all(|k| (left[k] - right[k]).abs() < 1e-12));
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RotationSpline<T> {
    frames: Keyframes<T>,
    /// Per segment, `θᵢ` about both ends: `[c₁, c₂, c₃]` with `θ = s(c₁ + s(c₂ + s c₃))` and
    /// `[d₁, d₂, d₃]` with `θ = Δ + r(d₁ + r(d₂ + r d₃))`, `r = s − h` (used for `s > h/2`, so
    /// that the curve reaches `Δ` with rounding relative to `‖Δ‖`), and `Δ`.
    coefficients: Vec<[[T; 3]; 7]>,
    /// `ωₖ` at the knots.
    rates: Vec<[T; 3]>,
    iterations: usize,
}

impl<T: Real> RotationSpline<T> {
    /// The natural spline (zero angular acceleration at both ends) through `rotations[i]`
    /// at `times[i]`.
    ///
    /// # Errors
    /// As [`new`](Self::new).
    ///
    /// ```
    /// use quatkit::trajectory::{Interpolator, RotationSpline};
    /// use quatkit::Rotation;
    /// let keys = [Rotation::identity(), Rotation::from_rotvec([0.0f64, 0.0, 1.0])?, Rotation::from_rotvec([0.0, 1.0, 1.0])?];
    /// let s = RotationSpline::natural(&[0.0, 1.0, 2.0], &keys)?;
    /// assert!(s.angular_acceleration(0.0)?.iter().all(|a| a.abs() < 1e-14));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn natural(times: &[T], rotations: &[Rotation<T>]) -> Result<Self, Error> {
        Self::new(times, rotations, Boundary::Natural, Boundary::Natural)
    }

    /// The spline through `rotations[i]` at `times[i]` with the conditions `start` (at `t₀`)
    /// and `end` (at `tₙ`).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`], [`Error::TooFew`] (fewer than two keys),
    /// [`Error::AtIndex`] around [`Error::NonFinite`] (times, rotations),
    /// [`Error::TimesNotIncreasing`], as [`Slerp::new`](super::Slerp::new);
    /// [`Error::NonFinite`] for a boundary value; [`Error::NotConverged`] if Newton's
    /// method does not converge in 50 iterations (not seen for keys up to π apart at any
    /// spacing tested, but possible for extreme end rates).
    ///
    /// ```
    /// use quatkit::trajectory::{Boundary, RotationSpline};
    /// use quatkit::{Error, Rotation};
    /// let keys = [Rotation::<f64>::identity(); 2];
    /// let bad = Boundary::AngularVelocity([f64::NAN, 0.0, 0.0]);
    /// assert!(matches!(RotationSpline::new(&[0.0, 1.0], &keys, bad, Boundary::Natural), Err(Error::NonFinite { .. })));
    /// ```
    pub fn new(times: &[T], rotations: &[Rotation<T>], start: Boundary<T>, end: Boundary<T>) -> Result<Self, Error> {
        const WHAT: &str = "RotationSpline";
        let frames = Keyframes::new(WHAT, times, rotations)?;
        for b in [start, end] {
            if let Boundary::AngularVelocity(v) | Boundary::AngularAcceleration(v) = b {
                check_finite("RotationSpline boundary condition", &v)?;
            }
        }
        let keys = frames.keys();
        let n = frames.segments();
        let h: Vec<T> = (0..n).map(|i| frames.step(i)).collect();
        let delta: Vec<[T; 3]> = (0..n).map(|i| world_delta(keys[i], keys[i + 1])).collect();
        let jl: Vec<Matrix3<T>> = delta.iter().map(|&d| left_jacobian(d)).collect();
        let jli: Vec<Matrix3<T>> = delta.iter().map(|&d| left_jacobian_inv(d)).collect();

        // The linear part: rows k = 0..=n, blocks lower[k] (ωₖ₋₁), diag[k] (ωₖ), upper[k] (ωₖ₊₁).
        let zero = [[T::zero(); 3]; 3];
        let (two, four, six) = (T::lit(2.0), T::lit(4.0), T::lit(6.0));
        let mut lower = vec![zero; n + 1];
        let mut diag = vec![zero; n + 1];
        let mut upper = vec![zero; n + 1];
        let mut rhs = vec![[T::zero(); 3]; n + 1];
        // Row k has the nonlinear term N(Δₖ₋₁, J_l⁻¹(Δₖ₋₁) ωₖ) when it is an acceleration row.
        let mut nonlinear = vec![false; n + 1];
        let curvature = |i: usize| delta[i].map(|x| six * x / (h[i] * h[i]));
        match start {
            Boundary::AngularVelocity(w) => {
                diag[0] = mat_identity();
                rhs[0] = w;
            }
            Boundary::Natural | Boundary::AngularAcceleration(_) => {
                let alpha = if let Boundary::AngularAcceleration(a) = start { a } else { [T::zero(); 3] };
                diag[0] = mat_scale(mat_identity(), four / h[0]);
                upper[0] = mat_scale(jli[0], two / h[0]);
                let c = curvature(0);
                rhs[0] = core::array::from_fn(|k| c[k] - alpha[k]);
            }
        }
        for k in 1..n {
            lower[k] = mat_scale(jl[k - 1], two / h[k - 1]);
            diag[k] = mat_scale(mat_identity(), four / h[k - 1] + four / h[k]);
            upper[k] = mat_scale(jli[k], two / h[k]);
            rhs[k] = vec3::add(curvature(k - 1), curvature(k));
            nonlinear[k] = true;
        }
        match end {
            Boundary::AngularVelocity(w) => {
                diag[n] = mat_identity();
                rhs[n] = w;
            }
            Boundary::Natural | Boundary::AngularAcceleration(_) => {
                let alpha = if let Boundary::AngularAcceleration(a) = end { a } else { [T::zero(); 3] };
                lower[n] = mat_scale(jl[n - 1], two / h[n - 1]);
                diag[n] = mat_scale(mat_identity(), four / h[n - 1]);
                let c = curvature(n - 1);
                rhs[n] = core::array::from_fn(|k| c[k] + alpha[k]);
                nonlinear[n] = true;
            }
        }

        // Newton's method on F(ω) = M ω + N(ω) − r = 0.
        let mut w = vec![[T::zero(); 3]; n + 1];
        let tol = T::lit(64.0) * T::epsilon();
        let mut iterations = 0;
        let mut last = T::infinity();
        let mut converged = false;
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            let mut jac = diag.clone();
            let mut minus_f = vec![[T::zero(); 3]; n + 1];
            for k in 0..=n {
                let mut f = vec3::add(mat_vec(diag[k], w[k]), [-rhs[k][0], -rhs[k][1], -rhs[k][2]]);
                if k > 0 {
                    f = vec3::add(f, mat_vec(lower[k], w[k - 1]));
                }
                if k < n {
                    f = vec3::add(f, mat_vec(upper[k], w[k + 1]));
                }
                if nonlinear[k] {
                    let u = mat_vec(jli[k - 1], w[k]);
                    f = vec3::add(f, left_jacobian_rate_term(delta[k - 1], u));
                    jac[k] = mat_add(jac[k], mat_mul(left_jacobian_rate_term_jacobian(delta[k - 1], u), jli[k - 1]));
                }
                minus_f[k] = [-f[0], -f[1], -f[2]];
            }
            let step = solve_block_tridiagonal(&lower, &jac, &upper, &minus_f).ok_or(Error::NotConverged {
                what: WHAT,
                iterations,
                residual: f64::INFINITY,
                hint: "a Newton system was singular; the keys may be too far apart for their times",
            })?;
            let mut size = T::zero();
            let mut scale = T::zero();
            for k in 0..=n {
                w[k] = vec3::add(w[k], step[k]);
                size = size.max(vec3::norm(step[k]));
                scale = scale.max(vec3::norm(w[k]));
            }
            if !(size.is_finite() && scale.is_finite()) {
                break;
            }
            last = if scale > T::zero() { size / scale } else { size };
            if size <= tol * scale {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(Error::NotConverged {
                what: WHAT,
                iterations,
                residual: last.as_f64(),
                hint: "the keys may be too far apart for their times (rotations near π between \
                       neighbours with very uneven steps, or extreme end conditions); add keys or use Squad",
            });
        }

        let coefficients = (0..n)
            .map(|i| {
                let hi = h[i];
                let u1 = mat_vec(jli[i], w[i + 1]);
                let slope = delta[i].map(|x| x / hi);
                let c2 = core::array::from_fn(|k| (T::lit(3.0) * slope[k] - two * w[i][k] - u1[k]) / hi);
                let c3 = core::array::from_fn(|k| (w[i][k] + u1[k] - two * slope[k]) / (hi * hi));
                let d2 = core::array::from_fn(|k| (w[i][k] + two * u1[k] - T::lit(3.0) * slope[k]) / hi);
                [w[i], c2, c3, u1, d2, c3, delta[i]]
            })
            .collect();
        Ok(RotationSpline { frames, coefficients, rates: w, iterations })
    }

    /// The Newton iterations the construction took (the last one's update was below
    /// `64 ε` relative).
    ///
    /// ```
    /// use quatkit::{trajectory::RotationSpline, Rotation};
    /// let keys = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]].map(|v| Rotation::from_rotvec(v).unwrap());
    /// let s = RotationSpline::natural(&[0.0, 1.0, 2.0], &keys)?;
    /// assert!(s.iterations() <= 10);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The angular velocities `ωₖ` at the knots (world frame, rad/s), the unknowns of the
    /// construction.
    ///
    /// ```
    /// use quatkit::{trajectory::RotationSpline, Rotation};
    /// let keys = [Rotation::identity(), Rotation::from_rotvec([0.0f64, 0.0, 2.0])?];
    /// let s = RotationSpline::natural(&[0.0, 1.0], &keys)?;
    /// assert!((s.knot_angular_velocities()[1][2] - 2.0).abs() < 1e-15);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn knot_angular_velocities(&self) -> &[[T; 3]] {
        &self.rates
    }
}

/// Solves the block tridiagonal system `lower[k] x[k−1] + diag[k] x[k] + upper[k] x[k+1] = f[k]`
/// by block Gaussian elimination without pivoting (Thomas); `None` if a pivot block is singular.
fn solve_block_tridiagonal<T: Real>(
    lower: &[Matrix3<T>],
    diag: &[Matrix3<T>],
    upper: &[Matrix3<T>],
    f: &[[T; 3]],
) -> Option<Vec<[T; 3]>> {
    let m = diag.len();
    let mut inv = Vec::with_capacity(m);
    let mut g = Vec::with_capacity(m);
    inv.push(mat_inverse(diag[0])?);
    g.push(f[0]);
    for k in 1..m {
        let c = mat_mul(lower[k], inv[k - 1]);
        inv.push(mat_inverse(mat_sub(diag[k], mat_mul(c, upper[k - 1])))?);
        let cg = mat_vec(c, g[k - 1]);
        g.push(core::array::from_fn(|i| f[k][i] - cg[i]));
    }
    let mut x = vec![[T::zero(); 3]; m];
    x[m - 1] = mat_vec(inv[m - 1], g[m - 1]);
    for k in (0..m - 1).rev() {
        let ux = mat_vec(upper[k], x[k + 1]);
        x[k] = mat_vec(inv[k], core::array::from_fn(|i| g[k][i] - ux[i]));
    }
    Some(x)
}

impl<T: Real> sealed::Segments<T> for RotationSpline<T> {
    fn keyframes(&self) -> &Keyframes<T> {
        &self.frames
    }

    fn name(&self) -> &'static str {
        "RotationSpline"
    }

    fn eval(&self, i: usize, s: T, order: Order) -> Motion<T> {
        let [c1, c2, c3, d1, d2, d3, delta] = self.coefficients[i];
        let h = self.frames.step(i);
        // θ, θ̇, θ̈ as polynomials about the nearer end of the segment.
        let (r, [c1, c2, c3], base) = if s + s > h { (s - h, [d1, d2, d3], delta) } else { (s, [c1, c2, c3], [T::zero(); 3]) };
        let s = r;
        let theta: [T; 3] = core::array::from_fn(|k| base[k] + s * (c1[k] + s * (c2[k] + s * c3[k])));
        let mut m = Motion {
            rotation: Rotation::from_rotvec_unchecked(theta) * self.frames.keys()[i],
            angular_velocity: [T::zero(); 3],
            angular_acceleration: [T::zero(); 3],
        };
        if order == Order::Rotation {
            return m;
        }
        let (two, three) = (T::lit(2.0), T::lit(3.0));
        let d1: [T; 3] = core::array::from_fn(|k| c1[k] + s * (two * c2[k] + three * s * c3[k]));
        m.angular_velocity = left_jacobian_times(theta, d1);
        if order == Order::AngularVelocity {
            return m;
        }
        let d2: [T; 3] = core::array::from_fn(|k| two * c2[k] + T::lit(6.0) * s * c3[k]);
        m.angular_acceleration = vec3::add(left_jacobian_times(theta, d2), left_jacobian_rate_term(theta, d1));
        m
    }
}

impl<T: Real> Interpolator<T> for RotationSpline<T> {}
