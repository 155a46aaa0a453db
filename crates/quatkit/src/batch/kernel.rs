//! The loops behind every batch function: elementwise maps over slices with 1-or-n
//! broadcasting, run on one core for small inputs and on rayon's pool for large ones.
//!
//! An input of length 1 is broadcast against the output; any other length must equal the
//! output's. Fallible maps report the *first* failing element, whichever thread finds it.

use crate::error::Error;
use rayon::prelude::*;

/// From this many elements on, work is split across rayon's threads (its start-up costs
/// ~12–15 µs here, about 30k quaternion products).
pub const PARALLEL_THRESHOLD: usize = 32 * 1024;

/// Elements per parallel task.
const CHUNK: usize = 8 * 1024;

/// The index step of an input against an output of length `n`: 0 to broadcast, 1 to walk.
fn stride(what: &'static str, len: usize, n: usize) -> Result<usize, Error> {
    match len {
        l if l == n => Ok(1),
        1 => Ok(0),
        found => Err(Error::LengthMismatch { what, expected: n, found }),
    }
}

/// Runs `body(i, out_i)` for every output element, in parallel above the threshold.
fn for_each_index<O: Send>(out: &mut [O], body: impl Fn(usize, &mut O) + Sync) {
    if out.len() < PARALLEL_THRESHOLD {
        out.iter_mut().enumerate().for_each(|(i, o)| body(i, o));
    } else {
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, chunk)| {
            let base = c * CHUNK;
            chunk.iter_mut().enumerate().for_each(|(j, o)| body(base + j, o));
        });
    }
}

/// `out[i] = f(a[i])`.
pub fn map1<A, O>(a: (&'static str, &[A]), out: &mut [O], f: impl Fn(A) -> O + Sync) -> Result<(), Error>
where
    A: Copy + Sync,
    O: Send,
{
    let sa = stride(a.0, a.1.len(), out.len())?;
    let a = a.1;
    if sa == 1 && out.len() < PARALLEL_THRESHOLD {
        out.iter_mut().zip(a).for_each(|(o, &x)| *o = f(x));
    } else {
        for_each_index(out, |i, o| *o = f(a[i * sa]));
    }
    Ok(())
}

/// `out[i] = f(a[i], b[i])`, broadcasting length-1 inputs.
pub fn map2<A, B, O>(
    a: (&'static str, &[A]),
    b: (&'static str, &[B]),
    out: &mut [O],
    f: impl Fn(A, B) -> O + Sync,
) -> Result<(), Error>
where
    A: Copy + Sync,
    B: Copy + Sync,
    O: Send,
{
    let (sa, sb) = (stride(a.0, a.1.len(), out.len())?, stride(b.0, b.1.len(), out.len())?);
    let (a, b) = (a.1, b.1);
    if sa == 1 && sb == 1 && out.len() < PARALLEL_THRESHOLD {
        out.iter_mut().zip(a.iter().zip(b)).for_each(|(o, (&x, &y))| *o = f(x, y));
    } else {
        for_each_index(out, |i, o| *o = f(a[i * sa], b[i * sb]));
    }
    Ok(())
}

/// `out[i] = f(a[i], b[i], c[i])`, broadcasting length-1 inputs.
pub fn map3<A, B, C, O>(
    a: (&'static str, &[A]),
    b: (&'static str, &[B]),
    c: (&'static str, &[C]),
    out: &mut [O],
    f: impl Fn(A, B, C) -> O + Sync,
) -> Result<(), Error>
where
    A: Copy + Sync,
    B: Copy + Sync,
    C: Copy + Sync,
    O: Send,
{
    let n = out.len();
    let (sa, sb, sc) = (stride(a.0, a.1.len(), n)?, stride(b.0, b.1.len(), n)?, stride(c.0, c.1.len(), n)?);
    let (a, b, c) = (a.1, b.1, c.1);
    for_each_index(out, |i, o| *o = f(a[i * sa], b[i * sb], c[i * sc]));
    Ok(())
}

/// Runs `body(i, out_i)?` for every output element; on failure, the error of the lowest
/// failing index, wrapped by [`Error::at`]. The output is then partly written.
fn try_for_each_index<O: Send>(out: &mut [O], body: impl Fn(usize, &mut O) -> Result<(), Error> + Sync) -> Result<(), Error> {
    let run = |base: usize, chunk: &mut [O]| -> Result<(), Error> {
        for (j, o) in chunk.iter_mut().enumerate() {
            body(base + j, o).map_err(|e| e.at(base + j))?;
        }
        Ok(())
    };
    if out.len() < PARALLEL_THRESHOLD {
        run(0, out)
    } else {
        let first = out
            .par_chunks_mut(CHUNK)
            .enumerate()
            .filter_map(|(c, chunk)| run(c * CHUNK, chunk).err())
            .min_by_key(|e| e.index());
        first.map_or(Ok(()), Err)
    }
}

/// `out[i] = f(i)?`, for outputs computed from their index (groups or runs of a flat input),
/// reporting the first failing element (see [`Error::AtIndex`]).
pub fn try_map_index<O: Send>(out: &mut [O], f: impl Fn(usize) -> Result<O, Error> + Sync) -> Result<(), Error> {
    try_for_each_index(out, |i, o| {
        *o = f(i)?;
        Ok(())
    })
}

/// `out[i] = f(a[i])?`, reporting the first failing element (see [`Error::AtIndex`]).
pub fn try_map1<A, O>(
    a: (&'static str, &[A]),
    out: &mut [O],
    f: impl Fn(A) -> Result<O, Error> + Sync,
) -> Result<(), Error>
where
    A: Copy + Sync,
    O: Send,
{
    let sa = stride(a.0, a.1.len(), out.len())?;
    let a = a.1;
    try_for_each_index(out, |i, o| {
        *o = f(a[i * sa])?;
        Ok(())
    })
}

/// `out[i] = f(a[i], b[i])?`, broadcasting length-1 inputs and reporting the first failure.
pub fn try_map2<A, B, O>(
    a: (&'static str, &[A]),
    b: (&'static str, &[B]),
    out: &mut [O],
    f: impl Fn(A, B) -> Result<O, Error> + Sync,
) -> Result<(), Error>
where
    A: Copy + Sync,
    B: Copy + Sync,
    O: Send,
{
    let (sa, sb) = (stride(a.0, a.1.len(), out.len())?, stride(b.0, b.1.len(), out.len())?);
    let (a, b) = (a.1, b.1);
    try_for_each_index(out, |i, o| {
        *o = f(a[i * sa], b[i * sb])?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broadcasting_and_length_errors() {
        let mut out = [0.0; 3];
        map2(("a", &[1.0, 2.0, 3.0]), ("b", &[10.0]), &mut out, |x, y| x + y).unwrap();
        assert_eq!(out, [11.0, 12.0, 13.0]);
        let err = map2(("a", &[1.0, 2.0]), ("b", &[10.0]), &mut out, |x, y| x + y).unwrap_err();
        assert_eq!(err, Error::LengthMismatch { what: "a", expected: 3, found: 2 });
    }

    #[test]
    fn first_failure_is_reported_in_parallel_too() {
        let n = PARALLEL_THRESHOLD * 3;
        let input: Vec<usize> = (0..n).collect();
        let mut out = vec![0usize; n];
        let bad = [n - 5, 40_000, 70_001];
        let err = try_map1(("x", &input), &mut out, |x| {
            if bad.contains(&x) { Err(Error::ZeroVector { what: "t" }) } else { Ok(x) }
        })
        .unwrap_err();
        assert_eq!(err.index(), Some(40_000));
        assert!(err.to_string().starts_with("element 40000: "), "{err}");
    }

    #[test]
    fn parallel_and_serial_agree() {
        let n = PARALLEL_THRESHOLD * 2 + 17;
        let input: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let mut out = vec![0.0; n];
        map1(("x", &input), &mut out, |x| 2.0 * x).unwrap();
        assert!(out.iter().enumerate().all(|(i, &y)| y == 2.0 * i as f64));
    }
}
