//! N-dimensional shapes for batches stored flat in C order: checked element counts, NumPy's
//! broadcasting rules, and the strided gather that materialises a broadcast or a transposed
//! batch. The kernels of [`crate::batch`] broadcast only length 1 against length n; these
//! functions bring N-D inputs to that form.
//!
//! Broadcasting (NumPy's rule): shapes are aligned on their last axis; two axes are
//! compatible when they are equal or one of them is 1; the result takes the larger.
//!
//! ```
//! use quatkit::batch::shape;
//! let out = shape::broadcast_shapes("compose", &[&[3, 1], &[4]])?;
//! assert_eq!(out, [3, 4]);
//! let column = [10, 20, 30]; // shape (3, 1)
//! let full = shape::broadcast_to(&column, &[3, 1], &out)?;
//! assert_eq!(&full[..5], &[10, 10, 10, 10, 20]);
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::error::Error;
use std::borrow::Cow;

/// `shape` as NumPy prints it: `()`, `(3,)`, `(2, 3)`.
pub fn format_shape(shape: &[usize]) -> String {
    match shape {
        [] => "()".into(),
        [n] => format!("({n},)"),
        _ => format!("({})", shape.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")),
    }
}

/// The number of elements of `shape` (1 for `()`).
///
/// # Errors
/// [`Error::Shape`] if the product does not fit in `usize` (a shape no memory can hold).
pub fn element_count(what: &'static str, shape: &[usize]) -> Result<usize, Error> {
    shape.iter().try_fold(1usize, |n, &d| n.checked_mul(d)).ok_or_else(|| Error::Shape {
        what,
        message: format!("shape {} has more elements than can be counted", format_shape(shape)),
    })
}

/// NumPy's broadcast of `shapes`.
///
/// # Errors
/// [`Error::Shape`] naming the shapes when they do not broadcast together.
pub fn broadcast_shapes(what: &'static str, shapes: &[&[usize]]) -> Result<Vec<usize>, Error> {
    let nd = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; nd];
    for s in shapes {
        let pad = nd - s.len();
        for (o, &n) in out[pad..].iter_mut().zip(s.iter()) {
            if *o == 1 {
                *o = n;
            } else if n != 1 && n != *o {
                let list: Vec<String> = shapes.iter().map(|s| format_shape(s)).collect();
                return Err(Error::Shape { what, message: format!("shapes {} do not broadcast together", list.join(" and ")) });
            }
        }
    }
    Ok(out)
}

/// `data` (C order, of `shape`) broadcast to `out_shape`: borrowed when a kernel can take
/// it as it is (the same shape, or a single element, which kernels broadcast), else
/// materialised.
///
/// # Errors
/// [`Error::Shape`] if `shape` does not broadcast to `out_shape` or `data` does not have
/// its element count; [`Error::OutOfMemory`] if the copy cannot be allocated.
pub fn broadcast_to<'a, E: Copy>(data: &'a [E], shape: &[usize], out_shape: &[usize]) -> Result<Cow<'a, [E]>, Error> {
    const WHAT: &str = "broadcast";
    if element_count(WHAT, shape)? != data.len() {
        return Err(Error::Shape { what: WHAT, message: format!("{} elements do not fill shape {}", data.len(), format_shape(shape)) });
    }
    if data.len() == 1 || shape == out_shape {
        return Ok(Cow::Borrowed(data));
    }
    if shape.len() > out_shape.len() || broadcast_shapes(WHAT, &[shape, out_shape])? != out_shape {
        return Err(Error::Shape {
            what: WHAT,
            message: format!("shape {} does not broadcast to {}", format_shape(shape), format_shape(out_shape)),
        });
    }
    let pad = out_shape.len() - shape.len();
    let mut stride = vec![0usize; out_shape.len()];
    let mut step = 1;
    for d in (0..shape.len()).rev() {
        stride[pad + d] = if shape[d] == 1 { 0 } else { step };
        step *= shape[d];
    }
    gather_strided(data, out_shape, &stride).map(Cow::Owned)
}

/// The elements `data[Σ idx[d]·stride[d]]` for every multi-index `idx` of `out_shape`, in C
/// order: broadcasting (stride 0) and transposition (permuted strides) in one loop.
///
/// # Errors
/// [`Error::Shape`] if `stride` does not have one entry per axis or reaches past the end of
/// `data`; [`Error::OutOfMemory`] if the result cannot be allocated.
pub fn gather_strided<E: Copy>(data: &[E], out_shape: &[usize], stride: &[usize]) -> Result<Vec<E>, Error> {
    const WHAT: &str = "gather";
    let total = element_count(WHAT, out_shape)?;
    let mut res = Vec::new();
    res.try_reserve_exact(total).map_err(|_| Error::OutOfMemory { bytes: total.saturating_mul(size_of::<E>()) })?;
    if total == 0 {
        return Ok(res);
    }
    let last = out_shape.iter().zip(stride).try_fold(0usize, |acc, (&n, &s)| (n - 1).checked_mul(s).and_then(|x| acc.checked_add(x)));
    if stride.len() != out_shape.len() || last.is_none_or(|l| l >= data.len()) {
        return Err(Error::Shape { what: WHAT, message: format!("strides {stride:?} do not fit {} elements", data.len()) });
    }
    let nd = out_shape.len();
    let mut idx = vec![0usize; nd];
    let mut off = 0usize;
    for _ in 0..total {
        res.push(data[off]);
        let mut d = nd;
        while d > 0 {
            d -= 1;
            idx[d] += 1;
            off += stride[d];
            if idx[d] < out_shape[d] {
                break;
            }
            off -= stride[d] * idx[d];
            idx[d] = 0;
        }
    }
    Ok(res)
}

/// The multi-index of flat position `i` in `shape` (C order), as NumPy's `unravel_index`.
pub fn unravel_index(i: usize, shape: &[usize]) -> Vec<usize> {
    let mut idx = vec![0; shape.len()];
    let mut r = i;
    for d in (0..shape.len()).rev() {
        let n = shape[d].max(1);
        idx[d] = r % n;
        r /= n;
    }
    idx
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_checked() {
        assert_eq!(element_count("t", &[]).unwrap(), 1);
        assert_eq!(element_count("t", &[0, usize::MAX]).unwrap(), 0);
        assert_eq!(element_count("t", &[3, 4]).unwrap(), 12);
        let e = element_count("t", &[1 << 32, 1 << 32]).unwrap_err();
        assert!(e.to_string().contains("(4294967296, 4294967296)"), "{e}");
    }

    #[test]
    fn broadcasting_follows_numpy() {
        assert_eq!(broadcast_shapes("t", &[&[3, 1], &[4, 3]]).unwrap_err().to_string(), "t: shapes (3, 1) and (4, 3) do not broadcast together");
        assert_eq!(broadcast_shapes("t", &[&[3, 1], &[1, 4, 1]]).unwrap_err().to_string(), "t: shapes (3, 1) and (1, 4, 1) do not broadcast together");
        assert_eq!(broadcast_shapes("t", &[&[3, 1], &[1, 1, 5]]).unwrap(), [1, 3, 5]);
        assert_eq!(broadcast_shapes("t", &[&[3, 1], &[4]]).unwrap(), [3, 4]);
        assert_eq!(broadcast_shapes("t", &[&[0], &[1]]).unwrap(), [0]);
        assert_eq!(broadcast_shapes("t", &[&[], &[2, 2]]).unwrap(), [2, 2]);
        assert_eq!(broadcast_shapes("t", &[]).unwrap(), Vec::<usize>::new());
    }

    #[test]
    fn broadcast_to_materialises_rows_and_columns() {
        let row = [1, 2, 3];
        assert_eq!(&*broadcast_to(&row, &[3], &[2, 3]).unwrap(), &[1, 2, 3, 1, 2, 3]);
        let col = [1, 2];
        assert_eq!(&*broadcast_to(&col, &[2, 1], &[2, 3]).unwrap(), &[1, 1, 1, 2, 2, 2]);
        assert!(matches!(broadcast_to(&row, &[3], &[3]).unwrap(), Cow::Borrowed(_)));
        assert!(matches!(broadcast_to(&[7], &[1, 1], &[5, 5]).unwrap(), Cow::Borrowed(_)));
        assert!(broadcast_to(&row, &[3], &[4]).is_err());
        assert!(broadcast_to(&row, &[2], &[2]).is_err()); // 3 elements do not fill (2,)
        let e = broadcast_to(&[1u8, 2], &[2, 1], &[2, usize::MAX / 2]).unwrap_err();
        assert!(matches!(e, Error::OutOfMemory { .. }), "{e}");
    }

    #[test]
    fn gather_transposes_and_checks_its_strides() {
        let m = [1, 2, 3, 4, 5, 6]; // (2, 3)
        assert_eq!(gather_strided(&m, &[3, 2], &[1, 3]).unwrap(), [1, 4, 2, 5, 3, 6]);
        assert!(gather_strided(&m, &[3, 2], &[2, 3]).is_err()); // reaches m[7]
        assert!(gather_strided(&m, &[3, 2], &[1]).is_err());
        assert!(gather_strided(&m, &[0, 2], &[9, 9]).unwrap().is_empty());
    }

    #[test]
    fn unravel_matches_c_order() {
        assert_eq!(unravel_index(5, &[2, 3]), [1, 2]);
        assert_eq!(unravel_index(0, &[]), Vec::<usize>::new());
        assert_eq!(unravel_index(7, &[2, 2, 2]), [1, 1, 1]);
    }
}
