//! The table contracts, one file per kind (see the crate docs).
//!
//! These files are data: every table's columns (name, Arrow type, unit, meaning,
//! range), its kind and what it means, and the typed column handles. The code hash of a
//! stage leaves this folder out (`[package.metadata.babble] unhashed` in
//! `schemas/Cargo.toml`); the runner's cache key holds instead the fingerprint of each
//! contract the stage reads and writes ([`crate::TableSchema::fingerprint`], which
//! covers the columns and the text of the kind's file, typed handles included:
//! `schemas/build.rs`). So adding a contract file reruns no stage, and changing one
//! reruns only the stages that read or write the contracts it declares. For that to
//! hold, nothing here may compute (no `fn`, no `impl`), and each kind's contracts are
//! declared in one file: `schemas/src/tests.rs` checks.
//!
//! Adding a contract file: the file and its `pub mod` line. The list of every contract
//! (`crate::all_tables`) is generated from the files' `pub const NAME: TableSchema`
//! declarations by `schemas/build.rs`; a file without its `pub mod` line fails to build
//! there, naming the module.

pub mod active_goal_babbling;
pub mod calibrate;
pub mod cma_babbling;
pub mod compare;
pub mod figures;
pub mod gmm;
pub mod goal_babbling;
pub mod goal_space;
pub mod ingest;
pub mod outlier_cut;
pub mod repeatability;
pub mod stiffness;
pub mod study;
pub mod truth;
