//! Neighbour search.
//!
//! [`KdTree`] is a balanced k-d tree over particle positions whose nodes carry
//! their bounding box and the largest smoothing length inside them. Two
//! queries are offered:
//! - **gather**: every particle within a fixed radius of a point (the density
//!   sum of a particle with its own h);
//! - **symmetric**: every particle j with `|r_ij| < support * max(h_i, h_j)`
//!   (the force sum, where either particle's kernel may reach the other).
//!
//! Why a tree and not link cells: the paper's disk spans 0.5 to 300 AU and its
//! smoothing lengths span three decades; a cell grid sized by h_max puts
//! thousands of inner-disk particles in a cell, one sized by h_min has
//! billions of empty cells. The tree adapts to the local h by construction,
//! and the per-node h_max keeps the symmetric query exact.
//!
//! [`brute`] gives the O(N^2) reference the tests compare against.

pub mod brute;
mod kdtree;
mod leaf;
pub mod lists;

pub use kdtree::{KdTree, TreeStructure};
pub use leaf::LeafCandidates;
pub use lists::NeighbourLists;
