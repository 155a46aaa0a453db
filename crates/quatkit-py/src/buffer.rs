//! Result buffers: where a kernel's output lives, owned by Rust.
//!
//! A result below 4 MiB is a `Vec` (its spare capacity written in place, see [`Spare`]). From
//! 4 MiB (NumPy's threshold for advising huge pages) it is an anonymous memory map whose data
//! starts on a 2 MiB boundary, advised to use transparent huge pages as NumPy does for its
//! arrays (one fault per 2 MiB instead of per 4 KiB). Both allocate fallibly: `MemoryError`.
//!
//! A fresh map costs the operating system a zeroing pass over every page on first touch
//! (`as_matrix` of 10⁶ rotations: 72 MB, more than half its time). So the maps of the last
//! large results dropped (up to [`SPARE_MAPS`] of them, [`SPARE_MAX_BYTES`] in all) are kept
//! and serve the next results of similar sizes — what malloc does with the heap blocks it
//! reuses, but on huge pages, and with no zeroing by us either: a map's pages are initialised
//! memory, which the kernel overwrites in place (every kernel writes every element of its
//! output). Measured on 10⁶ compositions (32 MB, below glibc's 32 MiB mmap threshold, so
//! before this a reused heap block zeroed 16 KiB at a time and on 4 KiB pages): 4.7–5.4 ms →
//! 3.3–3.4 ms, the two builds alternated, best of 2 s of `a * b` each (`bench/bench_ops.py`
//! times the same call among the others).

use crate::errors::out_of_memory;
use memmap2::MmapMut;
use pyo3::prelude::*;
use quatkit::batch::{in_runs, Append, Output, Slots, Uninit};
use std::mem::MaybeUninit;
use quatkit::Error;
use std::marker::PhantomData;

/// From this size on, results get a huge-page memory map (NumPy advises huge pages from the
/// same size, `1 << 22`).
const MAP_THRESHOLD_BYTES: usize = 4 << 20;

/// Transparent huge pages are 2 MiB: the data starts at that alignment inside the map.
const HUGE_PAGE: usize = 2 << 20;

/// The most maps kept for reuse after their results are dropped: enough for a loop that
/// keeps a few large results alive while it makes the next ones (`c = a * b` drops the old
/// `c` only after the new one is made).
pub const SPARE_MAPS: usize = 4;

/// The most memory the kept maps hold together (the oldest go first).
pub const SPARE_MAX_BYTES: usize = 256 << 20;

/// The maps of the last large results dropped, oldest first, waiting for the next ones.
static SPARE: std::sync::Mutex<Vec<MmapMut>> = std::sync::Mutex::new(Vec::new());

/// An anonymous memory map of at least `len` bytes: the smallest kept one that fits (and is
/// not more than twice too large), else a new one.
fn map_of(len: usize) -> std::io::Result<MmapMut> {
    if let Ok(mut spare) = SPARE.try_lock() {
        let fits = spare.iter().enumerate().filter(|(_, m)| m.len() >= len && m.len() / 2 <= len).min_by_key(|(_, m)| m.len());
        if let Some((i, _)) = fits {
            return Ok(spare.remove(i));
        }
    }
    MmapMut::map_anon(len)
}

/// Keeps `map` for the next large result, dropping (unmapping) the oldest kept maps beyond
/// [`SPARE_MAPS`] or [`SPARE_MAX_BYTES`]; a map larger than that is unmapped at once.
fn keep(map: MmapMut) {
    if map.len() > SPARE_MAX_BYTES {
        return;
    }
    let Ok(mut spare) = SPARE.try_lock() else { return };
    spare.push(map);
    let mut evicted = Vec::new();
    while spare.len() > SPARE_MAPS || spare.iter().map(|m| m.len()).sum::<usize>() > SPARE_MAX_BYTES {
        evicted.push(spare.remove(0));
    }
    drop(spare);
    drop(evicted); // unmapped outside the lock
}

/// The memory map of a large result: kept for the next ones when dropped ([`keep`]).
pub struct ResultMap(Option<MmapMut>);

impl std::ops::Deref for ResultMap {
    type Target = MmapMut;
    fn deref(&self) -> &MmapMut {
        // `Some` from creation until `drop` takes it
        self.0.as_ref().expect("a ResultMap holds its map until dropped")
    }
}

impl std::ops::DerefMut for ResultMap {
    fn deref_mut(&mut self) -> &mut MmapMut {
        self.0.as_mut().expect("a ResultMap holds its map until dropped")
    }
}

impl Drop for ResultMap {
    fn drop(&mut self) {
        if let Some(map) = self.0.take() {
            keep(map);
        }
    }
}

/// The elements of a result: a `Vec`, or a memory map holding `len` of them.
pub enum Buffer<E> {
    /// A small result.
    Heap(Vec<E>),
    /// A large result: `len` elements at the start of `map`.
    Mapped { map: ResultMap, offset: usize, len: usize, element: PhantomData<E> },
}

impl<E: bytemuck::Pod> Buffer<E> {
    /// The elements.
    pub fn as_slice(&self) -> &[E] {
        match self {
            Buffer::Heap(v) => v,
            // the map holds `len` elements from `offset` (see `fill`); the slice is cut to them
            // exactly, as an element size need not divide the rest of the map
            Buffer::Mapped { map, offset, len, .. } => bytemuck::cast_slice(&map[*offset..*offset + *len * size_of::<E>()]),
        }
    }

    /// The elements, to change in place (results are post-processed before anyone sees them).
    pub fn as_mut_slice(&mut self) -> &mut [E] {
        match self {
            Buffer::Heap(v) => v,
            Buffer::Mapped { map, offset, len, .. } => bytemuck::cast_slice_mut(&mut map[*offset..*offset + *len * size_of::<E>()]),
        }
    }

    /// The number of elements.
    pub fn len(&self) -> usize {
        self.as_slice().len()
    }

    /// `true` for no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `n` elements written by `kernel`, in a buffer of the right kind for their size.
    ///
    /// # Errors
    /// `MemoryError` if the memory cannot be had; the kernel's own errors as `Err(Ok(e))`.
    pub fn fill(ctx: &str, n: usize, kernel: impl FnOnce(Dest<'_, E>) -> Result<(), Error>) -> Result<Self, BufferError> {
        let bytes = n.checked_mul(size_of::<E>()).ok_or_else(|| BufferError::Memory(out_of_memory::<E>(ctx, n)))?;
        if bytes < MAP_THRESHOLD_BYTES {
            let mut v = Vec::new();
            v.try_reserve_exact(n).map_err(|_| BufferError::Memory(out_of_memory::<E>(ctx, n)))?;
            let mut filled = false;
            let slots = v.spare_capacity_mut().get_mut(..n).ok_or_else(|| BufferError::Memory(out_of_memory::<E>(ctx, n)))?;
            kernel(Dest::Spare(Spare { slots, filled: &mut filled })).map_err(BufferError::Kernel)?;
            if !filled {
                return Err(BufferError::Memory(crate::errors::internal("a kernel returned without writing its result")));
            }
            // SAFETY: `len` was 0 and the capacity holds the `n` slots (`get_mut(..n)` succeeded);
            // they are initialised: `filled` is set only by a `Spare` write method once it has
            // written every one of them.
            unsafe { v.set_len(n) };
            return Ok(Buffer::Heap(v));
        }
        // one huge page more than needed, so that the data can start on a huge-page boundary
        let mut map = ResultMap(Some(map_of(bytes + HUGE_PAGE).map_err(|_| BufferError::Memory(out_of_memory::<E>(ctx, n)))?));
        let offset = map.as_ptr().align_offset(HUGE_PAGE).min(HUGE_PAGE);
        #[cfg(target_os = "linux")]
        {
            // advisory only: without transparent huge pages the map works with small pages
            let _ = map.advise_range(memmap2::Advice::HugePage, offset, bytes);
        }
        let slots: &mut [E] = bytemuck::try_cast_slice_mut(&mut map[offset..offset + bytes]).map_err(|e| BufferError::Memory(crate::errors::internal(e)))?;
        kernel(Dest::Slice(slots)).map_err(BufferError::Kernel)?;
        Ok(Buffer::Mapped { map, offset, len: n, element: PhantomData })
    }
}

impl<E> From<Vec<E>> for Buffer<E> {
    fn from(v: Vec<E>) -> Self {
        Buffer::Heap(v)
    }
}

/// The owner of a large result handed to NumPy: the base object of its array, keeping the
/// memory map alive (no buffer protocol, so NumPy cannot resize it).
#[pyclass(module = "quatkit._core", frozen, name = "_MappedResult")]
pub struct MappedResult {
    _map: ResultMap,
}

impl<E: bytemuck::Pod> Buffer<E> {
    /// The buffer as a NumPy array of `dims` (no copy): a `Vec` is handed over, a memory map
    /// is lent to an array whose base owns it.
    pub fn into_numpy<'py, T: numpy::Element + bytemuck::Pod>(self, py: Python<'py>, dims: Vec<usize>) -> PyResult<Bound<'py, numpy::PyArrayDyn<T>>> {
        match self {
            Buffer::Heap(v) => {
                let flat: Vec<T> = bytemuck::allocation::try_cast_vec(v).map_err(|(e, _)| crate::errors::internal(e))?;
                crate::output::numpy_from_flat(py, flat, dims)
            }
            Buffer::Mapped { map, offset, len, .. } => {
                let owner = Bound::new(py, MappedResult { _map: map })?;
                let flat: &[T] = bytemuck::try_cast_slice(&owner.get()._map[offset..offset + len * size_of::<E>()]).map_err(crate::errors::internal)?;
                crate::storage::lend_to_numpy(flat, &dims, owner.clone().into_any(), true)
            }
        }
    }
}

/// Why [`Buffer::fill`] failed.
pub enum BufferError {
    /// The memory could not be allocated (a Python `MemoryError`).
    Memory(PyErr),
    /// The kernel failed.
    Kernel(Error),
}

/// Where a kernel writes: appended to a new `Vec`, or in place over zeroed pages.
pub enum Dest<'a, E> {
    /// New elements of a `Vec`.
    Append(Append<'a, E>),
    /// Initialised elements to overwrite (pages of a memory map, a stack slot).
    Slice(&'a mut [E]),
    /// The spare capacity of a new `Vec`, written in place.
    Spare(Spare<'a, E>),
}

/// The spare capacity of a new `Vec` as an output: elements written one by one, and runs of
/// [`Slots`], go through the core's [`Uninit`] (written directly); block kernels get the
/// slots a piece at a time ([`PIECE_BYTES`]), zeroed just before the kernel overwrites them (so in L1), and write them as a plain `&mut [E]`,
/// as they write any buffer. (The core's `Uninit` fills a stack block and copies it; measured on
/// 10⁶ compositions into warm memory, one thread: 13.1 ns per element against 8.4 for a
/// buffer written in place.) `filled` is set once every slot has been written.
pub struct Spare<'a, E> {
    slots: &'a mut [MaybeUninit<E>],
    filled: &'a mut bool,
}

/// The bytes of a [`Spare`] zeroed at a time, just before a block kernel writes them: well
/// inside a level-1 data cache (32–48 KiB).
const PIECE_BYTES: usize = 16 * 1024;

/// `slots` zeroed, as initialised elements.
fn zeroed<E: bytemuck::Zeroable>(slots: &mut [MaybeUninit<E>]) -> &mut [E] {
    slots.iter_mut().for_each(|s| {
        s.write(E::zeroed());
    });
    // SAFETY: every element of `slots` was initialised just above, and `MaybeUninit<E>` has
    // the size and alignment of `E`, so the slice may be viewed as `[E]`.
    unsafe { &mut *(std::ptr::from_mut::<[MaybeUninit<E>]>(slots) as *mut [E]) }
}

impl<'a, E: Send> Spare<'a, E> {
    fn uninit(self) -> Uninit<'a, E> {
        let Spare { slots, filled } = self;
        Uninit::new(slots, filled)
    }
}

impl<E: Send + bytemuck::Zeroable> Output<E> for Dest<'_, E> {
    fn len(&self) -> usize {
        match self {
            Dest::Append(a) => a.len(),
            Dest::Slice(s) => s.len(),
            Dest::Spare(u) => u.slots.len(),
        }
    }

    fn write_each_with<S>(self, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> E + Sync + Send) -> Result<(), Error> {
        match self {
            Dest::Append(a) => a.write_each_with(init, f),
            Dest::Slice(s) => s.write_each_with(init, f),
            Dest::Spare(u) => u.uninit().write_each_with(init, f),
        }
    }

    fn write_each_with_from<S>(self, parallel_from: usize, init: impl Fn() -> S + Sync + Send, f: impl Fn(&mut S, usize) -> E + Sync + Send) -> Result<(), Error> {
        match self {
            Dest::Append(a) => a.write_each_with_from(parallel_from, init, f),
            Dest::Slice(s) => s.write_each_with_from(parallel_from, init, f),
            Dest::Spare(u) => u.uninit().write_each_with_from(parallel_from, init, f),
        }
    }

    fn write_blocks_with_from<S>(
        self,
        parallel_from: usize,
        init: impl Fn() -> S + Sync + Send,
        fill: impl Fn(&mut S, usize, &mut [E]) + Sync + Send,
    ) -> Result<(), Error>
    where
        E: Copy + Default,
    {
        match self {
            Dest::Append(a) => a.write_blocks_with_from(parallel_from, init, fill),
            Dest::Slice(s) => s.write_blocks_with_from(parallel_from, init, fill),
            Dest::Spare(Spare { slots, filled }) => {
                // each run of work piece by piece: a piece zeroed stays in L1 for the kernel
                // that overwrites it (a whole run zeroed first was a quarter of a 10⁶-element
                // Quaternion product: an extra pass through L2 or memory)
                let piece = PIECE_BYTES.div_ceil(size_of::<E>().max(1));
                let run = |base: usize, part: &mut [MaybeUninit<E>]| {
                    let mut state = init();
                    for (k, slots) in part.chunks_mut(piece).enumerate() {
                        fill(&mut state, base + k * piece, zeroed(slots));
                    }
                };
                in_runs(slots, parallel_from, run);
                *filled = true;
                Ok(())
            }
        }
    }

    fn write_slots_from(self, parallel_from: usize, fill: impl Fn(usize, &mut Slots<'_, E>) + Sync + Send) -> Result<(), Error>
    where
        E: Copy + Default,
    {
        match self {
            Dest::Append(a) => a.write_slots_from(parallel_from, fill),
            Dest::Slice(s) => s.write_slots_from(parallel_from, fill),
            // written in place, with no zeroing first
            Dest::Spare(u) => u.uninit().write_slots_from(parallel_from, fill),
        }
    }
}
