//! The registry of stage kinds, generated: every crate under `stages/` the runner
//! depends on is a kind (its `KIND`), with the code hash of its sources and the babble
//! crates it uses (`babble_codehash`). Adding a kind: the README's four steps, of which
//! its dependency line in `runner/Cargo.toml` is what registers it here.

use std::path::PathBuf;

fn main() {
    let dir = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let kinds = babble_codehash::dependencies_under(&dir, "stages").unwrap_or_else(|e| panic!("babble-runner: {e}"));
    let mut out =
        String::from("/// Every stage kind, in `runner/Cargo.toml`'s order.\npub const KINDS: &[StageKind] = &[\n");
    println!("cargo:rerun-if-changed={}", dir.join("Cargo.toml").display());
    for (name, path) in kinds {
        // The stage API is not a kind.
        if name == "babble-stage" {
            continue;
        }
        let hashed = babble_codehash::source_hash(&path).unwrap_or_else(|e| panic!("babble-runner: {e}"));
        for crate_dir in &hashed.crates {
            for file in ["Cargo.toml", "build.rs", "src"] {
                let p = crate_dir.join(file);
                if p.exists() {
                    println!("cargo:rerun-if-changed={}", p.display());
                }
            }
        }
        out.push_str(&format!("    {}::KIND.with_code({:?}),\n", name.replace('-', "_"), hashed.hash));
    }
    out.push_str("];\n");
    let file = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("kinds.rs");
    std::fs::write(&file, out).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
}
