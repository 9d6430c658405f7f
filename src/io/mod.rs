//! Input and output: the snapshot schema (one table), HDF5 snapshots in
//! the GADGET/SWIFT layout, the relaxations shipped with the repository,
//! and their export as Phantom dumps.

pub mod atomic;
pub mod checkpoint;
pub mod checksum;
pub mod phantom;
pub mod schema;
pub mod shipped;
pub mod snapshot;
