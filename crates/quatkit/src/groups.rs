//! The finite rotation groups of 3-space (the proper point groups): cyclic `Cₙ`, dihedral
//! `Dₙ`, and the rotation groups of the regular polyhedra `T`, `O`, `I`.
//!
//! Every finite subgroup of SO(3) is one of these (F. Klein, *Vorlesungen über das Ikosaeder
//! und die Auflösung der Gleichungen vom fünften Grade*, Teubner, Leipzig, 1884; H. S. M.
//! Coxeter, *Regular Polytopes*, 3rd ed., Dover, New York, 1973). Their unit quaternions are the
//! binary polyhedral groups (J. H. Conway & D. A. Smith, *On Quaternions and Octonions*,
//! A K Peters, Natick, 2003, ch. 3), halved by `q ≡ −q`:
//!
//! | group | elements | quaternions (one of each `±q`) |
//! |---|---|---|
//! | `Cₙ` | `n` | `[cos(πk/n), sin(πk/n) ê]`, `k = 0 … n−1`, about the axis `ê` |
//! | `Dₙ` | `2n` | `Cₙ` and the half turns `[0, cos(πk/n) ê′ + sin(πk/n) ê″]` about `n` axes ⊥ `ê` |
//! | `T` | 12 | `1`, `i`, `j`, `k` and the eight `½(1 ± i ± j ± k)` (the Hurwitz units) |
//! | `O` | 24 | `T` and the twelve `(±u ± u′)/√2` for two distinct units `u, u′ ∈ {1, i, j, k}` |
//! | `I` | 60 | `T` and the even permutations of `½(0, ±1, ±1/φ, ±φ)` (`φ` the golden ratio) |
//!
//! The icosahedral group so placed is the symmetry group of the icosahedron whose twelve
//! vertices are the cyclic permutations of `(0, ±1, ±φ)`; `T` and `O` are those of the cube
//! `(±1, ±1, ±1)`. Constants are exact to rounding (`½`, `1/√2`, `φ/2`, `1/(2φ)`, sines and
//! cosines of `πk/n` evaluated in `f64`), and each quaternion is given in canonical form
//! (first non-zero component positive).

use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;

/// A finite rotation group, by its Schoenflies symbol.
///
/// ```
/// use quatkit::groups::Group;
/// let g = Group::parse("D3")?;
/// assert_eq!(g, Group::Dihedral(3));
/// assert_eq!(g.order(), 6);
/// let elements = g.elements::<f64>(2)?; // about z
/// assert_eq!(elements.len(), 6);
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// `Cₙ`: the `n` turns by `2πk/n` about one axis.
    Cyclic(usize),
    /// `Dₙ`: `Cₙ` and `n` half turns about axes perpendicular to it.
    Dihedral(usize),
    /// `T`: the 12 rotations of a regular tetrahedron.
    Tetrahedral,
    /// `O`: the 24 rotations of a cube (or octahedron).
    Octahedral,
    /// `I`: the 60 rotations of a regular icosahedron (or dodecahedron).
    Icosahedral,
}

const WHAT: &str = "rotation group";

impl Group {
    /// The group named `"Cn"`, `"Dn"` (`n` a positive decimal integer), `"T"`, `"O"` or `"I"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for any other name, or `n = 0`.
    ///
    /// ```
    /// use quatkit::groups::Group;
    /// assert_eq!(Group::parse("I")?, Group::Icosahedral);
    /// assert!(Group::parse("C0").is_err() && Group::parse("Q").is_err());
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn parse(name: &str) -> Result<Self, Error> {
        let bad = || Error::InvalidArgument {
            what: WHAT,
            message: format!("unknown group {name:?}: the name must be one of 'I', 'O', 'T', 'Dn', 'Cn' (n a positive integer)"),
        };
        match name {
            "T" => return Ok(Group::Tetrahedral),
            "O" => return Ok(Group::Octahedral),
            "I" => return Ok(Group::Icosahedral),
            _ => {}
        }
        let (kind, digits) = name.split_at_checked(1).ok_or_else(bad)?;
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad());
        }
        let n: usize = digits.parse().map_err(|_| Error::InvalidArgument {
            what: WHAT,
            message: format!("group {name:?}: the order {digits} is too large"),
        })?;
        if n == 0 {
            return Err(Error::InvalidArgument { what: WHAT, message: format!("group {name:?}: the group order must be positive") });
        }
        match kind {
            "C" => Ok(Group::Cyclic(n)),
            "D" => n.checked_mul(2).map(|_| Group::Dihedral(n)).ok_or_else(bad),
            _ => Err(bad()),
        }
    }

    /// The number of rotations in the group: `n`, `2n`, 12, 24, 60.
    pub fn order(self) -> usize {
        match self {
            Group::Cyclic(n) => n,
            Group::Dihedral(n) => 2 * n,
            Group::Tetrahedral => 12,
            Group::Octahedral => 24,
            Group::Icosahedral => 60,
        }
    }

    /// The `k`-th element (`k < order()`), as a canonical unit quaternion `[w, x, y, z]`;
    /// `axis` (0, 1, 2 for x, y, z) is the main axis of `Cₙ` and `Dₙ` (the others ignore it).
    /// The order of the elements: the identity first, then as in the table of the module.
    ///
    /// # Panics
    /// If `k ≥ order()` or `axis > 2` (see [`elements`](Self::elements) for the checked form).
    pub fn element(self, k: usize, axis: usize) -> [f64; 4] {
        assert!(axis < 3 && k < self.order(), "group element {k} of {self:?} about axis {axis}");
        match self {
            Group::Cyclic(n) => turn(k, n, axis),
            Group::Dihedral(n) if k < n => turn(k, n, axis),
            Group::Dihedral(n) => {
                // a half turn about cos(πj/n) e′ + sin(πj/n) e″, e′, e″ the next axes in cyclic order
                let (s, c) = angle(k - n, n);
                let mut q = [0.0; 4];
                q[1 + (axis + 1) % 3] = c;
                q[1 + (axis + 2) % 3] = s;
                canonical(q)
            }
            Group::Tetrahedral => hurwitz(k),
            Group::Octahedral if k < 12 => hurwitz(k),
            Group::Octahedral => octahedral(k - 12),
            Group::Icosahedral if k < 12 => hurwitz(k),
            Group::Icosahedral => icosahedral(k - 12),
        }
    }

    /// All the group's rotations (see [`element`](Self::element) for their order).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an `axis` other than 0, 1, 2.
    ///
    /// ```
    /// use quatkit::groups::Group;
    /// let o = Group::Octahedral.elements::<f64>(2)?;
    /// // closed under composition: every product is again an element (to rounding)
    /// for a in &o {
    ///     for b in &o {
    ///         assert!(o.iter().any(|c| c.angle_to(*a * *b) < 1e-14));
    ///     }
    /// }
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn elements<T: Real>(self, axis: usize) -> Result<Vec<Rotation<T>>, Error> {
        if axis > 2 {
            return Err(Error::InvalidArgument { what: WHAT, message: format!("axis {axis}: the axis must be 0, 1 or 2 (x, y, z)") });
        }
        let n = self.order();
        let mut v = Vec::new();
        v.try_reserve_exact(n).map_err(|_| Error::OutOfMemory { bytes: n.saturating_mul(core::mem::size_of::<Rotation<T>>()) })?;
        v.extend((0..n).map(|k| {
            let q = self.element(k, axis).map(T::lit);
            Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
        }));
        Ok(v)
    }
}

/// `(sin(πk/n), cos(πk/n))` for `k < n`, reflected about π/2 first so that `k/n` = 0 and ½
/// are exact and `πk/n` and `π(n − k)/n` give the same magnitudes.
fn angle(k: usize, n: usize) -> (f64, f64) {
    // πk/n with k < n lies in [0, π): use the symmetry about π/2 for the upper half
    if 2 * k == n {
        return (1.0, 0.0);
    }
    if 2 * k > n {
        let (s, c) = angle(n - k, n);
        return (s, -c);
    }
    let x = core::f64::consts::PI * (k as f64) / (n as f64);
    (x.sin(), x.cos())
}

/// `[cos(πk/n), sin(πk/n) ê_axis]`: the turn by `2πk/n` about `axis`.
fn turn(k: usize, n: usize, axis: usize) -> [f64; 4] {
    let (s, c) = angle(k, n);
    let mut q = [c, 0.0, 0.0, 0.0];
    q[1 + axis] = s;
    canonical(q)
}

/// The quaternion with its first non-zero component positive.
fn canonical(q: [f64; 4]) -> [f64; 4] {
    match q.iter().find(|c| **c != 0.0) {
        Some(c) if *c < 0.0 => q.map(|x| -x),
        _ => q,
    }
}

/// The 12 Hurwitz units up to sign: `1, i, j, k`, then `½(1 ± i ± j ± k)` (signs of x, y, z
/// from the bits of the index, `+` first).
fn hurwitz(k: usize) -> [f64; 4] {
    if k < 4 {
        let mut q = [0.0; 4];
        q[k] = 1.0;
        return q;
    }
    let bits = k - 4;
    let sign = |b: usize| if bits >> b & 1 == 0 { 0.5 } else { -0.5 };
    [0.5, sign(2), sign(1), sign(0)]
}

/// The 12 quaternions `(u ± u′)/√2` for two distinct units of `1, i, j, k` (first non-zero
/// positive): pairs of positions in lexicographic order, `+` before `−`.
fn octahedral(k: usize) -> [f64; 4] {
    const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    let (a, b) = PAIRS[k / 2];
    let c = core::f64::consts::FRAC_1_SQRT_2;
    let mut q = [0.0; 4];
    q[a] = c;
    q[b] = if k.is_multiple_of(2) { c } else { -c };
    q
}

/// The even permutations of `(w, x, y, z) = (0, ½, 1/(2φ), φ/2)`, twelve of them, each with the
/// four sign choices of its last two non-zero entries (the first positive: canonical): 48 quaternions (the 96 of the
/// binary icosahedral group outside the Hurwitz units, up to sign).
fn icosahedral(k: usize) -> [f64; 4] {
    // φ/2 and 1/(2φ) = (φ − 1)/2, from φ = (1 + √5)/2 (both correctly rounded to within an ulp)
    let sqrt5 = 5.0f64.sqrt();
    let base = [0.0, 0.5, (sqrt5 - 1.0) * 0.25, (1.0 + sqrt5) * 0.25];
    // the even permutations of 4 items: position p holds base[EVEN[perm][p]]
    const EVEN: [[usize; 4]; 12] = [
        [0, 1, 2, 3],
        [0, 2, 3, 1],
        [0, 3, 1, 2],
        [1, 0, 3, 2],
        [1, 2, 0, 3],
        [1, 3, 2, 0],
        [2, 0, 1, 3],
        [2, 1, 3, 0],
        [2, 3, 0, 1],
        [3, 0, 2, 1],
        [3, 1, 0, 2],
        [3, 2, 1, 0],
    ];
    let (perm, signs) = (EVEN[k / 4], k % 4);
    let mut q = perm.map(|i| base[i]);
    // the first non-zero entry stays positive; the other two take the sign bits
    let mut bit = 0;
    let mut first = true;
    for c in q.iter_mut() {
        if *c != 0.0 {
            if first {
                first = false;
            } else {
                if signs >> bit & 1 == 1 {
                    *c = -*c;
                }
                bit += 1;
            }
        }
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> Vec<Group> {
        let mut g = vec![Group::Tetrahedral, Group::Octahedral, Group::Icosahedral];
        for n in 1..=12 {
            g.push(Group::Cyclic(n));
            g.push(Group::Dihedral(n));
        }
        g
    }

    #[test]
    fn even_permutations_are_even() {
        // a permutation is even iff its number of inversions is
        let perms = [[0, 1, 2, 3], [0, 2, 3, 1], [0, 3, 1, 2], [1, 0, 3, 2], [1, 2, 0, 3], [1, 3, 2, 0], [2, 0, 1, 3], [2, 1, 3, 0], [2, 3, 0, 1], [3, 0, 2, 1], [3, 1, 0, 2], [3, 2, 1, 0]];
        for p in perms {
            let inv = (0..4).flat_map(|i| (i + 1..4).map(move |j| (i, j))).filter(|&(i, j)| p[i] > p[j]).count();
            assert_eq!(inv % 2, 0, "{p:?}");
        }
    }

    #[test]
    fn groups_are_closed_unit_and_distinct() {
        for g in all() {
            for axis in 0..3 {
                let e = g.elements::<f64>(axis).unwrap();
                assert_eq!(e.len(), g.order(), "{g:?}");
                for (i, a) in e.iter().enumerate() {
                    assert!(a.norm_error().abs() <= 2.0 * f64::EPSILON, "{g:?} {i}");
                    for (j, b) in e.iter().enumerate() {
                        if i != j {
                            assert!(a.angle_to(*b) > 1e-3, "{g:?}: elements {i} and {j} coincide");
                        }
                        let ab = *a * *b;
                        let best = e.iter().map(|c| c.angle_to(ab)).fold(f64::INFINITY, f64::min);
                        assert!(best < 1e-14, "{g:?}: {i}·{j} is not an element ({best})");
                    }
                }
            }
        }
    }

    #[test]
    fn the_polyhedra_are_invariant() {
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let mut ico = Vec::new();
        for s1 in [-1.0, 1.0] {
            for s2 in [-phi, phi] {
                let v = [0.0, s1, s2];
                for r in 0..3 {
                    ico.push([v[(3 - r) % 3], v[(4 - r) % 3], v[(5 - r) % 3]]);
                }
            }
        }
        let cube: Vec<[f64; 3]> = (0..8).map(|b| [0, 1, 2].map(|i| if b >> i & 1 == 0 { 1.0 } else { -1.0 })).collect();
        for (g, pts) in [(Group::Icosahedral, &ico), (Group::Octahedral, &cube), (Group::Tetrahedral, &cube)] {
            for r in g.elements::<f64>(2).unwrap() {
                for p in pts.iter() {
                    let q = r.apply(*p);
                    let d = pts.iter().map(|x| (0..3).map(|i| (x[i] - q[i]).powi(2)).sum::<f64>()).fold(f64::INFINITY, f64::min);
                    assert!(d < 1e-28, "{g:?}: {p:?} -> {q:?}");
                }
            }
        }
        // the tetrahedron (1,1,1), (1,−1,−1), (−1,1,−1), (−1,−1,1) too
        let tet = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
        for r in Group::Tetrahedral.elements::<f64>(0).unwrap() {
            for p in tet {
                let q = r.apply(p);
                assert!(tet.iter().any(|x| (0..3).all(|i| (x[i] - q[i]).abs() < 1e-14)));
            }
        }
    }

    #[test]
    fn names() {
        assert_eq!(Group::parse("C12").unwrap(), Group::Cyclic(12));
        for bad in ["", "Q", " ", "CA", "C ", "DA", "D ", "I2", "C-1", "D0", "C0", "c3"] {
            assert!(Group::parse(bad).is_err(), "{bad:?}");
        }
        assert!(Group::Cyclic(3).elements::<f64>(3).is_err());
    }
}
