//! The contract list, and the hash of each contract file (`src/contracts/*.rs`).
//!
//! `ALL` is every `pub const NAME: TableSchema` the files declare, so it is never kept
//! by hand. The hash is folded into the fingerprint
//! of every contract the file declares (by its `kind: "…"`): the files are left out of stages' code
//! hashes, but their typed column handles (`columns!`) decide which column a stage reads,
//! so a change to a file reruns the stages that use its kind's contracts, and a new file
//! reruns none. A file that `use`s another contract file (`outlier_cut` reuses
//! `goal_babbling`'s handles) includes that file's text.

use std::collections::BTreeMap;
use std::path::PathBuf;

use sha2::{Digest, Sha256};

fn main() {
    let dir = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"))
        .join("src/contracts");
    println!("cargo:rerun-if-changed={}", dir.display());
    let mut texts = BTreeMap::new();
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        println!("cargo:rerun-if-changed={}", path.display());
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
        if stem == "mod" || path.extension().is_none_or(|x| x != "rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        texts.insert(stem, text);
    }
    let mut out =
        String::from("/// `(kind, SHA-256)`: the file declaring the kind's contracts, with the files it uses.\n");
    out.push_str("pub(crate) const CONTRACT_FILES: &[(&str, &str)] = &[\n");
    for (stem, text) in &texts {
        let mut h = Sha256::new();
        h.update(text.as_bytes());
        for (other, other_text) in &texts {
            if other != stem && text.contains(&format!("crate::{other}")) {
                h.update(other_text.as_bytes());
            }
        }
        let hash: String = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
        let mut kinds: Vec<&str> = text.split("kind: \"").skip(1).filter_map(|rest| rest.split('"').next()).collect();
        kinds.sort_unstable();
        kinds.dedup();
        for kind in kinds {
            out.push_str(&format!("    ({kind:?}, {hash:?}), // {stem}.rs\n"));
        }
    }
    out.push_str("];\n\n");
    // Every `pub const NAME: TableSchema` of every file: the contract list is the
    // files, so a new contract, or a new kind's file, is listed without an edit here.
    out.push_str("/// Every contract: each contract file's in declaration order, files by name.\n");
    out.push_str("pub(crate) const ALL: &[&TableSchema] = &[\n");
    for (stem, text) in &texts {
        for line in text.lines() {
            if let Some(rest) = line.strip_prefix("pub const ")
                && let Some((name, ty)) = rest.split_once(':')
                && ty.trim_start().starts_with("TableSchema =")
            {
                out.push_str(&format!("    &crate::contracts::{stem}::{name},\n"));
            }
        }
    }
    out.push_str("];\n");
    let file = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("contract_files.rs");
    std::fs::write(&file, out).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
}
