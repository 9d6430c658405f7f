//! Input and output: the snapshot schema (one table) and HDF5 snapshots in
//! the GADGET/SWIFT layout.

pub mod atomic;
pub mod checkpoint;
pub mod schema;
pub mod snapshot;
