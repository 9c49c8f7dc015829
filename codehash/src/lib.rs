//! # babble-codehash: the code a stage's output depends on, as one hash
//!
//! The runner's build script registers every stage crate it depends on
//! ([`dependencies_under`]) and hashes each with [`source_hash`]: the crate's sources and
//! those of every babble crate it depends on, transitively (the simulated arm, the
//! model, the schemas…). The runner's cache key holds the hash, so editing a stage, or
//! anything it uses, reruns that stage and, when its tables change, everything
//! downstream — and nothing else.
//!
//! What is hashed: `Cargo.toml`, `build.rs` and every file under `src/` of each crate,
//! by path relative to the workspace root (so two clones agree). Docs (`README.md`) and
//! tests are not: they cannot change a table. Nor are the folders a crate lists as
//! `unhashed` under `[package.metadata.babble]`: the schemas crate's contract files,
//! which are data the runner fingerprints per contract instead, so adding a contract
//! reruns no stage that does not use it.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

/// The hash of a crate and the babble crates it uses.
#[derive(Debug, Clone, PartialEq)]
pub struct Hashed {
    pub hash: String,
    /// Every crate directory hashed, the crate's own first.
    pub crates: Vec<PathBuf>,
}

/// Why a crate's sources could not be hashed.
#[derive(Debug, thiserror::Error)]
pub enum CodehashError {
    #[error("{}: {source}", .path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{}: `{name}` is not in [workspace.dependencies] of {}", .manifest.display(), .root.display())]
    NotInWorkspace { manifest: PathBuf, name: String, root: PathBuf },
    #[error("{}: no workspace Cargo.toml above it", .dir.display())]
    NoWorkspace { dir: PathBuf },
}

/// Hash the crate in `dir` and its babble dependencies (path dependencies of the
/// workspace, found through `[workspace.dependencies]` or given as `path = …`).
pub fn source_hash(dir: &Path) -> Result<Hashed, CodehashError> {
    let root = workspace_root(dir)?;
    let paths = workspace_paths(&root)?;
    let mut crates = vec![dir.to_path_buf()];
    let mut seen = BTreeSet::from([canonical(dir)]);
    let mut next = 0;
    while next < crates.len() {
        let manifest = crates[next].join("Cargo.toml");
        let text = read(&manifest)?;
        for (name, path) in babble_dependencies(&text) {
            let dep = match path {
                Some(p) => crates[next].join(p),
                None => paths.get(&name).cloned().ok_or_else(|| CodehashError::NotInWorkspace {
                    manifest: manifest.clone(),
                    name: name.clone(),
                    root: root.clone(),
                })?,
            };
            if seen.insert(canonical(&dep)) {
                crates.push(dep);
            }
        }
        next += 1;
    }
    let mut files = BTreeMap::new();
    for c in &crates {
        let skipped: Vec<PathBuf> = unhashed(&read(&c.join("Cargo.toml"))?).iter().map(|u| c.join(u)).collect();
        for name in ["Cargo.toml", "build.rs"] {
            let p = c.join(name);
            if p.is_file() {
                files.insert(relative(&root, &p), p);
            }
        }
        let mut stack = vec![c.join("src")];
        while let Some(d) = stack.pop() {
            let Ok(entries) = std::fs::read_dir(&d) else { continue };
            for e in entries.flatten() {
                let p = e.path();
                if skipped.contains(&p) {
                    continue;
                }
                if p.is_dir() {
                    stack.push(p);
                } else {
                    files.insert(relative(&root, &p), p);
                }
            }
        }
    }
    let mut h = Sha256::new();
    for (rel, path) in &files {
        let bytes = std::fs::read(path).map_err(|source| CodehashError::Io { path: path.clone(), source })?;
        h.update((rel.len() as u64).to_le_bytes());
        h.update(rel.as_bytes());
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    let hash = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
    Ok(Hashed { hash, crates })
}

/// The babble crates the crate in `dir` depends on whose directory lies under
/// `<workspace>/<folder>`, in the order its `[dependencies]` lists them: for the
/// runner, its stage kinds (`folder = "stages"`), registered by being depended on.
pub fn dependencies_under(dir: &Path, folder: &str) -> Result<Vec<(String, PathBuf)>, CodehashError> {
    let root = workspace_root(dir)?;
    let paths = workspace_paths(&root)?;
    let under = canonical(&root.join(folder));
    let manifest = dir.join("Cargo.toml");
    let mut out = Vec::new();
    for (name, path) in babble_dependencies(&read(&manifest)?) {
        let dep = match path {
            Some(p) => dir.join(p),
            None => paths.get(&name).cloned().ok_or_else(|| CodehashError::NotInWorkspace {
                manifest: manifest.clone(),
                name: name.clone(),
                root: root.clone(),
            })?,
        };
        if canonical(&dep).starts_with(&under) {
            out.push((name, dep));
        }
    }
    Ok(out)
}

fn read(path: &Path) -> Result<String, CodehashError> {
    std::fs::read_to_string(path).map_err(|source| CodehashError::Io { path: path.to_path_buf(), source })
}

fn canonical(p: &Path) -> PathBuf {
    p.canonicalize().unwrap_or_else(|_| p.to_path_buf())
}

fn relative(root: &Path, p: &Path) -> String {
    let (root, p) = (canonical(root), canonical(p));
    p.strip_prefix(&root).unwrap_or(&p).to_string_lossy().replace('\\', "/")
}

/// The nearest directory at or above `dir` whose Cargo.toml has a `[workspace]`.
fn workspace_root(dir: &Path) -> Result<PathBuf, CodehashError> {
    let mut at = Some(dir);
    while let Some(d) = at {
        let manifest = d.join("Cargo.toml");
        if manifest.is_file() && read(&manifest)?.lines().any(|l| l.trim() == "[workspace]") {
            return Ok(d.to_path_buf());
        }
        at = d.parent();
    }
    Err(CodehashError::NoWorkspace { dir: dir.to_path_buf() })
}

/// `[workspace.dependencies]` entries `babble-x = { path = "dir" }`, as absolute paths.
fn workspace_paths(root: &Path) -> Result<BTreeMap<String, PathBuf>, CodehashError> {
    let text = read(&root.join("Cargo.toml"))?;
    Ok(entries(&text, "workspace.dependencies")
        .filter_map(|(name, value)| Some((name, root.join(inline_path(value)?))))
        .collect())
}

/// The babble crates in `[dependencies]` (not dev- or build-dependencies, which cannot
/// change what the crate computes), with their own `path` when they give one.
fn babble_dependencies(manifest: &str) -> Vec<(String, Option<String>)> {
    entries(manifest, "dependencies")
        .filter(|(name, _)| name.starts_with("babble-"))
        .map(|(name, value)| (name, inline_path(value)))
        .collect()
}

/// The folders `[package.metadata.babble] unhashed = ["…", …]` lists, relative to the crate.
fn unhashed(manifest: &str) -> Vec<String> {
    entries(manifest, "package.metadata.babble")
        .filter(|(key, _)| key == "unhashed")
        .flat_map(|(_, value)| value.split('"').skip(1).step_by(2).map(str::to_string).collect::<Vec<_>>())
        .collect()
}

/// `(key, rest of the line)` of the lines in table `[section]`; `key.workspace = true`
/// gives key `key`.
fn entries<'a>(manifest: &'a str, section: &'a str) -> impl Iterator<Item = (String, &'a str)> + 'a {
    let mut current = String::new();
    manifest.lines().filter_map(move |line| {
        let line = line.split('#').next().unwrap_or("").trim();
        if let Some(header) = line.strip_prefix('[') {
            current = header.trim_end_matches(']').trim().to_string();
            return None;
        }
        if current != section {
            return None;
        }
        let (key, value) = line.split_once('=')?;
        let key = key.trim();
        let name = key.split('.').next().unwrap_or(key).trim().trim_matches('"');
        Some((name.to_string(), value))
    })
}

/// The `path = "…"` of an inline table.
fn inline_path(value: &str) -> Option<String> {
    let at = value.find("path")?;
    let rest = value[at + 4..].trim_start().strip_prefix('=')?.trim_start().strip_prefix('"')?;
    Some(rest[..rest.find('"')?].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(path: &Path, text: &str) {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }

    /// A workspace of three crates: `a` uses `b`; `c` stands alone.
    fn workspace() -> tempfile::TempDir {
        let t = tempfile::tempdir().unwrap();
        let r = t.path();
        write(
            &r.join("Cargo.toml"),
            "[workspace]\nmembers = [\"a\", \"b\", \"c\"]\n\n[workspace.dependencies]\n\
             babble-b = { path = \"b\" }\nbabble-c = { path = \"c\" }\n",
        );
        write(
            &r.join("a/Cargo.toml"),
            "[package]\nname = \"babble-a\"\n\n[dependencies]\nbabble-b.workspace = true\n\n\
             [dev-dependencies]\nbabble-c.workspace = true\n",
        );
        write(&r.join("a/src/lib.rs"), "pub const A: u32 = 1;\n");
        write(&r.join("a/README.md"), "docs\n");
        write(&r.join("b/Cargo.toml"), "[package]\nname = \"babble-b\"\n");
        write(&r.join("b/src/deep/mod.rs"), "pub const B: u32 = 2;\n");
        write(&r.join("c/Cargo.toml"), "[package]\nname = \"babble-c\"\n");
        write(&r.join("c/src/lib.rs"), "pub const C: u32 = 3;\n");
        t
    }

    #[test]
    fn a_crate_changes_with_its_own_and_its_dependencies_sources_only() {
        let t = workspace();
        let r = t.path();
        let hash = |c: &str| source_hash(&r.join(c)).unwrap().hash;
        let (a, b, c) = (hash("a"), hash("b"), hash("c"));
        assert_eq!(source_hash(&r.join("a")).unwrap().crates.len(), 2, "a and b; c is only a dev-dependency");

        write(&r.join("b/src/deep/mod.rs"), "pub const B: u32 = 3;\n");
        assert_ne!(hash("a"), a, "a uses b");
        assert_ne!(hash("b"), b);
        assert_eq!(hash("c"), c);

        let (a, b) = (hash("a"), hash("b"));
        write(&r.join("a/README.md"), "other docs\n");
        assert_eq!(hash("a"), a, "docs cannot change a table");
        write(&r.join("a/src/lib.rs"), "pub const A: u32 = 2;\n");
        assert_ne!(hash("a"), a);
        assert_eq!(hash("b"), b);
    }

    #[test]
    fn an_unhashed_folder_changes_no_hash() {
        let t = workspace();
        let r = t.path();
        write(
            &r.join("b/Cargo.toml"),
            "[package]\nname = \"babble-b\"\n\n[package.metadata.babble]\nunhashed = [\"src/data\"]\n",
        );
        write(&r.join("b/src/data/one.rs"), "pub const ONE: u32 = 1;\n");
        let a = source_hash(&r.join("a")).unwrap().hash;
        write(&r.join("b/src/data/two.rs"), "pub const TWO: u32 = 2;\n");
        write(&r.join("b/src/data/one.rs"), "pub const ONE: u32 = 11;\n");
        assert_eq!(source_hash(&r.join("a")).unwrap().hash, a, "files under src/data are not hashed");
        write(&r.join("b/src/deep/mod.rs"), "pub const B: u32 = 5;\n");
        assert_ne!(source_hash(&r.join("a")).unwrap().hash, a, "the rest of b is");
    }

    #[test]
    fn the_hash_does_not_depend_on_where_the_workspace_is() {
        let (x, y) = (workspace(), workspace());
        assert_eq!(source_hash(&x.path().join("a")).unwrap().hash, source_hash(&y.path().join("a")).unwrap().hash);
    }

    #[test]
    fn the_dependencies_under_a_folder_are_listed_in_order() {
        let t = workspace();
        let r = t.path();
        write(
            &r.join("a/Cargo.toml"),
            "[package]\nname = \"babble-a\"\n\n[dependencies]\nbabble-c.workspace = true\nbabble-b.workspace = true\n",
        );
        let names = |folder| -> Vec<String> {
            dependencies_under(&r.join("a"), folder).unwrap().into_iter().map(|(n, _)| n).collect()
        };
        assert_eq!(names("b"), vec!["babble-b"]);
        assert_eq!(names("c"), vec!["babble-c"]);
        assert!(names("z").is_empty());
    }

    #[test]
    fn an_unknown_workspace_dependency_is_named() {
        let t = workspace();
        write(
            &t.path().join("c/Cargo.toml"),
            "[package]\nname = \"babble-c\"\n[dependencies]\nbabble-z.workspace = true\n",
        );
        let e = source_hash(&t.path().join("c")).unwrap_err().to_string();
        assert!(e.contains("babble-z"), "{e}");
    }
}
