//! [`Slots`]: a run of output elements that a kernel writes from an iterator of results,
//! whether the elements are initialised (a caller's buffer) or not (the spare capacity of a
//! new `Vec`, [`Uninit`](super::Uninit)). Written this way, a new result needs no zero fill
//! first and no stack block copied out, and the loop over plain input slices vectorises.

use std::mem::MaybeUninit;

/// Where the slots are.
#[derive(Debug)]
enum Place<'a, O> {
    Init(&'a mut [O]),
    Uninit(&'a mut [MaybeUninit<O>]),
}

/// A run of output elements, written in order by [`write_from`](Self::write_from). Every
/// slot is written before the run is handed back: slots a kernel did not reach are set to
/// `O::default()` by the output ([`finish`](Self::finish)), so a run over uninitialised
/// memory is always fully initialised afterwards.
#[derive(Debug)]
pub struct Slots<'a, O> {
    place: Place<'a, O>,
    written: usize,
}

impl<'a, O: Copy + Default> Slots<'a, O> {
    /// Initialised elements, to be overwritten.
    pub fn init(elements: &'a mut [O]) -> Self {
        Slots { place: Place::Init(elements), written: 0 }
    }

    /// Uninitialised slots, to be written.
    pub fn uninit(slots: &'a mut [MaybeUninit<O>]) -> Self {
        Slots { place: Place::Uninit(slots), written: 0 }
    }

    /// The number of slots.
    pub fn len(&self) -> usize {
        match &self.place {
            Place::Init(s) => s.len(),
            Place::Uninit(s) => s.len(),
        }
    }

    /// `true` for a run of no slots.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Writes `values` into the next slots, in order, until either runs out, and returns
    /// whether `test` holds for every value written (combined with `&`, no branch, so that
    /// the loop vectorises).
    #[inline]
    pub fn write_from(&mut self, values: impl IntoIterator<Item = O>, test: impl Fn(&O) -> bool) -> bool {
        let from = self.written;
        let (ok, count) = match &mut self.place {
            Place::Init(s) => s[from..].iter_mut().zip(values).fold((true, 0), |(ok, k), (o, v)| {
                *o = v;
                (ok & test(&v), k + 1)
            }),
            Place::Uninit(s) => s[from..].iter_mut().zip(values).fold((true, 0), |(ok, k), (o, v)| {
                o.write(v);
                (ok & test(&v), k + 1)
            }),
        };
        self.written += count;
        ok
    }

    /// Sets the slots not written yet to `O::default()`: every slot is initialised after this.
    pub fn finish(mut self) {
        let n = self.len();
        if self.written < n {
            self.write_from(std::iter::repeat_n(O::default(), n - self.written), |_| true);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_are_written_in_order_and_finished_with_defaults() {
        let mut buf = [9.0f64; 5];
        let mut s = Slots::init(&mut buf);
        assert!(s.write_from([1.0, 2.0], |v| *v > 0.0));
        assert!(!s.write_from([-3.0], |v| *v > 0.0));
        s.finish();
        assert_eq!(buf, [1.0, 2.0, -3.0, 0.0, 0.0]);

        let mut v: Vec<f64> = Vec::with_capacity(4);
        let mut s = Slots::uninit(&mut v.spare_capacity_mut()[..4]);
        assert_eq!(s.len(), 4);
        // more values than slots: the extra ones are not taken
        assert!(s.write_from([1.0, 2.0, 3.0, 4.0, 5.0], |_| true));
        s.finish();
    }
}
