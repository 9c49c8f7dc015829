//! Every stage kind the runner knows: each stage crate it depends on (its `KIND`),
//! listed by `build.rs` with its code hash; each carries the summary check its
//! `Kind::Summary` gives. Adding a kind: the README's four steps ("Adding a stage
//! kind"), which `tests/new_kind.sh` takes.

use babble_stage::StageKind;

include!(concat!(env!("OUT_DIR"), "/kinds.rs"));

pub fn find(name: &str) -> Option<&'static StageKind> {
    KINDS.iter().find(|k| k.name == name)
}

pub fn names() -> Vec<&'static str> {
    KINDS.iter().map(|k| k.name).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every crate under `stages/` but the API is a registered kind, under the name
    /// its crate says, with a code hash of its own.
    #[test]
    fn every_stage_crate_is_one_kind_with_its_own_code_hash() {
        let stages = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../stages");
        let mut crates: Vec<String> = std::fs::read_dir(&stages)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n != "api")
            .collect();
        crates.sort();
        let mut registered: Vec<String> = names().into_iter().map(String::from).collect();
        registered.sort();
        assert_eq!(
            registered, crates,
            "a crate under stages/ is not in runner/Cargo.toml, or a kind is named unlike its crate"
        );
        let mut codes: Vec<&str> = KINDS.iter().map(|k| k.code).collect();
        assert!(codes.iter().all(|c| c.len() == 64), "{codes:?}");
        codes.sort_unstable();
        codes.dedup();
        assert_eq!(codes.len(), KINDS.len(), "two kinds share a code hash");
    }
}
