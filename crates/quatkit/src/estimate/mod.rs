//! Rotations estimated from data, one file each:
//!
//! | file | estimate |
//! |---|---|
//! | [`two_vectors`] | the shortest arc taking one direction to another |
//! | [`wahba`] | the rotation that best maps one set of vectors onto another (Wahba's problem) |
//! | [`mean`] | the chordal L2 mean of rotations (Markley et al. 2007) |

pub mod mean;
pub mod two_vectors;
pub mod wahba;
