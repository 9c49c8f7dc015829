//! What a study runs: the grid of variants (every combination of the `--vary` values)
//! times the seeds, each an ordinary run directory `DIR/runs/<variant>/<seed>/`, and
//! the deterministic slices of it that shards on a cluster take.

use std::path::{Path, PathBuf};

use babble_runner::Pipeline;
use babble_schemas::{BABBLE_VERSION, canonical_json, sha256_hex};
use serde::{Deserialize, Serialize};

use crate::StudyError;

/// A study as asked for on the command line.
#[derive(Debug, Clone, Default)]
pub struct Request {
    pub pipeline: PathBuf,
    /// None: the pipeline's own seed.
    pub seeds: Option<Vec<u64>>,
    /// `KEY`, its values, in the order given (the first varies slowest).
    pub vary: Vec<(String, Vec<String>)>,
    /// Named sets of overrides, each one variant (`--variant`), crossed with `vary`.
    pub variants: Vec<Vec<(String, String)>>,
    /// Fixed overrides, `KEY=VALUE`, as `babble run --set`.
    pub sets: Vec<String>,
    pub data: Option<PathBuf>,
    pub from: Option<String>,
    pub only: Option<String>,
}

/// What a study varies and fixes, as the plan stores it and the report shows it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// The pipeline file, as given (runs are started from the same working directory).
    pub pipeline: String,
    pub seeds: Vec<u64>,
    pub vary: Vec<(String, Vec<String>)>,
    /// The `--variant` sets of overrides.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variant_sets: Vec<Vec<(String, String)>>,
    pub sets: Vec<String>,
    pub data: Option<String>,
    pub from: Option<String>,
    pub only: Option<String>,
}

/// The study written down: what `--collect` and every shard agree on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    pub version: String,
    pub pipeline_hash: String,
    /// Its instances in pipeline order.
    pub instances: Vec<String>,
    #[serde(flatten)]
    pub settings: Settings,
    /// The arm a live stage of some run would move, when it is not simulated (the real
    /// arm over ROS): such runs cannot share it, so they go one at a time.
    pub hardware: Option<String>,
    pub runs: Vec<PlannedRun>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannedRun {
    pub variant: String,
    /// The varied settings of this run, in `--vary` order.
    pub settings: Vec<(String, String)>,
    pub seed: u64,
    /// Relative to the study directory.
    pub dir: String,
    /// Hash of everything that makes this run what it is; a run directory counts as
    /// this run's only if it finished with the same hash.
    pub spec: String,
}

impl PlannedRun {
    /// The `babble run` arguments of this run after the pipeline and `--out`.
    pub fn args(&self, plan: &Plan) -> Vec<String> {
        let mut args: Vec<String> = self.sets(plan).into_iter().flat_map(|s| ["--set".to_string(), s]).collect();
        if let Some(d) = &plan.settings.data {
            args.extend(["--data".into(), d.clone()]);
        }
        if let Some(f) = &plan.settings.from {
            args.extend(["--from".into(), f.clone(), "--reuse-matching".into()]);
        }
        if let Some(o) = &plan.settings.only {
            args.extend(["--only".into(), o.clone(), "--reuse-matching".into()]);
        }
        args
    }

    /// Every `--set` of the run, as `babble run` applies them.
    pub fn sets(&self, plan: &Plan) -> Vec<String> {
        let mut sets = vec![format!("seed={}", self.seed)];
        sets.extend(plan.settings.sets.iter().cloned());
        sets.extend(self.settings.iter().map(|(k, v)| format!("{k}={v}")));
        sets
    }
}

impl Plan {
    /// Check the request and lay the runs out. Every variant's pipeline is loaded with
    /// its settings, so an unknown key or a bad value fails here, before any run starts.
    pub fn new(request: &Request) -> Result<Plan, StudyError> {
        let bad = |m: String| StudyError::Request(m);
        if request.from.is_some() && request.only.is_some() {
            return Err(bad("--from and --only exclude each other".into()));
        }
        let mut keys: Vec<&str> = Vec::new();
        for (key, values) in &request.vary {
            if key == "seed" {
                return Err(bad("--vary seed=…: give the seeds with --seeds".into()));
            }
            if keys.contains(&key.as_str()) {
                return Err(bad(format!("--vary {key}: the key is varied twice; give all its values in one --vary")));
            }
            if values.is_empty() {
                return Err(bad(format!("--vary {key}=: no values; give them as {key}=V1,V2")));
            }
            if let Some(s) = request.sets.iter().find(|s| s.split_once('=').is_some_and(|(k, _)| k.trim() == key)) {
                return Err(bad(format!("--vary {key} and --set {s} name the same key; keep one")));
            }
            keys.push(key);
        }
        let base = Pipeline::load(&request.pipeline, &request.sets).map_err(StudyError::Pipeline)?;
        let seeds = request.seeds.clone().unwrap_or_else(|| vec![base.seed]);
        if seeds.is_empty() {
            return Err(bad("--seeds: no seeds".into()));
        }
        let instances: Vec<String> = base.instance_names().iter().map(|s| s.to_string()).collect();
        for flag in [("--from", &request.from), ("--only", &request.only)] {
            if let (name, Some(stage)) = flag
                && !instances.contains(stage)
            {
                return Err(bad(format!(
                    "{name} {stage}: not a stage of this pipeline; its stages: {}",
                    instances.join(", ")
                )));
            }
        }
        let pipeline_text = babble_runner::PipelineSource::resolve(&request.pipeline)
            .and_then(|s| s.text())
            .map_err(StudyError::Pipeline)?;
        let mut plan = Plan {
            version: BABBLE_VERSION.into(),
            pipeline_hash: sha256_hex(pipeline_text.as_bytes()),
            instances,
            settings: Settings {
                pipeline: request.pipeline.display().to_string(),
                seeds: seeds.clone(),
                vary: request.vary.clone(),
                variant_sets: request.variants.clone(),
                sets: request.sets.clone(),
                // Absolute, so shards started from any directory read the same data.
                data: request
                    .data
                    .as_ref()
                    .map(|d| std::path::absolute(d).unwrap_or_else(|_| d.clone()).display().to_string()),
                from: request.from.clone(),
                only: request.only.clone(),
            },
            hardware: None,
            runs: Vec::new(),
        };
        for v in &request.variants {
            for (key, _) in v {
                if key == "seed" {
                    return Err(bad("--variant seed=…: give the seeds with --seeds".into()));
                }
                if request.vary.iter().any(|(k, _)| k == key) {
                    return Err(bad(format!("--variant and --vary both set {key}; keep one")));
                }
            }
        }
        let bases: Vec<Vec<(String, String)>> =
            if request.variants.is_empty() { vec![Vec::new()] } else { request.variants.clone() };
        let combinations: Vec<Vec<(String, String)>> = bases
            .iter()
            .flat_map(|b| grid(&request.vary).into_iter().map(move |g| b.iter().cloned().chain(g).collect::<Vec<_>>()))
            .collect();
        let mut names: Vec<String> = combinations.iter().map(|c| variant_name(c)).collect();
        names.sort();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(bad(format!("two variants are the same ({}); give each once", w[0])));
        }
        for settings in combinations {
            let variant = variant_name(&settings);
            // Validate this variant's settings once (seeds do not change what a key means).
            let mut sets = request.sets.clone();
            sets.extend(settings.iter().map(|(k, v)| format!("{k}={v}")));
            let pipeline = Pipeline::load(&request.pipeline, &sets)
                .map_err(|e| StudyError::Request(format!("--vary, variant {variant}: {e}")))?;
            let rerun: Vec<&str> = match (&request.from, &request.only) {
                (Some(f), _) => pipeline.downstream(f),
                (_, Some(o)) => vec![o.as_str()],
                _ => pipeline.instance_names(),
            };
            let live = rerun.iter().any(|n| pipeline.instance(n).is_some_and(|i| i.stage.live()));
            if live && !pipeline.arm.is_simulated() {
                plan.hardware = Some(pipeline.arm.label());
            }
            for &seed in &seeds {
                let mut run = PlannedRun {
                    dir: format!("runs/{}/{seed}", dir_name(&variant)),
                    variant: variant.clone(),
                    settings: settings.clone(),
                    seed,
                    spec: String::new(),
                };
                run.spec = sha256_hex(
                    canonical_json(&serde_json::json!({
                        "pipeline_hash": plan.pipeline_hash,
                        "sets": run.sets(&plan),
                        "data": plan.settings.data,
                        "from": plan.settings.from,
                        "only": plan.settings.only,
                        "version": plan.version,
                    }))
                    .as_bytes(),
                );
                plan.runs.push(run);
            }
        }
        Ok(plan)
    }

    /// The plan without its runs: what the study's tables name as their configuration.
    pub fn config(&self) -> serde_json::Value {
        let mut config = serde_json::to_value(&self.settings).expect("plain data");
        config["pipeline_hash"] = self.pipeline_hash.clone().into();
        config
    }

    /// Every key some variant sets, in order of first appearance.
    pub fn varied_keys(&self) -> Vec<&str> {
        let mut keys: Vec<&str> = Vec::new();
        for r in &self.runs {
            for (k, _) in &r.settings {
                if !keys.contains(&k.as_str()) {
                    keys.push(k);
                }
            }
        }
        keys
    }

    /// The variants in grid order.
    pub fn variants(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in &self.runs {
            if !out.contains(&r.variant.as_str()) {
                out.push(&r.variant);
            }
        }
        out
    }

    pub fn path(dir: &Path) -> PathBuf {
        dir.join("plan.json")
    }

    /// SHA-256 of the plan's canonical JSON: which study this is.
    pub fn hash(&self) -> String {
        sha256_hex(canonical_json(&serde_json::to_value(self).expect("plain data")).as_bytes())
    }

    pub fn load(dir: &Path) -> Result<Plan, StudyError> {
        let path = Plan::path(dir);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            StudyError::Request(format!(
                "{}: {e}; --collect reads the plan a `babble study … --out {}` wrote there",
                path.display(),
                dir.display()
            ))
        })?;
        serde_json::from_str(&text)
            .map_err(|e| StudyError::Request(format!("{}: not a study plan ({e})", path.display())))
    }
}

/// Every combination of the varied values, the first key varying slowest.
fn grid(vary: &[(String, Vec<String>)]) -> Vec<Vec<(String, String)>> {
    let mut out = vec![Vec::new()];
    for (key, values) in vary {
        out = out
            .into_iter()
            .flat_map(|prefix: Vec<(String, String)>| {
                values.iter().map(move |v| {
                    let mut p = prefix.clone();
                    p.push((key.clone(), v.clone()));
                    p
                })
            })
            .collect();
    }
    out
}

/// `key=value` pairs joined by `,`; `base` when nothing is varied.
pub fn variant_name(settings: &[(String, String)]) -> String {
    if settings.is_empty() {
        return "base".into();
    }
    settings.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(",")
}

/// A variant as a directory name: characters other than letters, digits and
/// `._=,+-` are percent-encoded, so values such as `[1, 2]` or a path stay one name.
/// A name longer than [`MAX_DIR_NAME`] bytes (file systems allow 255) keeps its first
/// part and ends in a hash of the whole variant, so it stays unique.
pub fn dir_name(variant: &str) -> String {
    let full = encoded(variant);
    if full.len() <= MAX_DIR_NAME {
        return full;
    }
    let mut cut = MAX_DIR_NAME - 18;
    while !full.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}~{}", &full[..cut], &sha256_hex(variant.as_bytes())[..16])
}

/// The longest variant directory name kept whole.
pub const MAX_DIR_NAME: usize = 120;

fn encoded(variant: &str) -> String {
    let mut out = String::new();
    for (i, c) in variant.chars().enumerate() {
        // A leading dot would hide the directory (or make `..`).
        if c.is_ascii_alphanumeric() || "=,+-".contains(c) || (c == '.' && i > 0) || (c == '_' && i > 0) {
            out.push(c);
        } else {
            let mut buf = [0u8; 4];
            for b in c.encode_utf8(&mut buf).bytes() {
                out.push_str(&format!("%{b:02X}"));
            }
        }
    }
    out
}

/// `--seeds`: `A..B` (inclusive), a list `1,2,5`, or both (`1..4,9`).
pub fn parse_seeds(text: &str) -> Result<Vec<u64>, StudyError> {
    let bad = |m: String| StudyError::Request(format!("--seeds {text}: {m}"));
    let mut seeds = Vec::new();
    for part in text.split(',').map(str::trim) {
        if part.is_empty() {
            return Err(bad("an empty item; give A..B or a list such as 1,2,5".into()));
        }
        let number =
            |s: &str| s.trim().parse::<u64>().map_err(|_| bad(format!("`{s}` is not a seed (a whole number ≥ 0)")));
        if let Some((a, b)) = part.split_once("..") {
            let (a, b) = (number(a)?, number(b.trim_start_matches('='))?);
            if b < a {
                return Err(bad(format!("{part}: the range is empty (give A..B with A ≤ B)")));
            }
            if b - a >= 100_000 {
                return Err(bad(format!("{part}: more than 100 000 seeds")));
            }
            seeds.extend(a..=b);
        } else {
            seeds.push(number(part)?);
        }
    }
    let mut sorted = seeds.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("seed {} is given twice", w[0])));
    }
    Ok(seeds)
}

/// `--vary KEY=V1,V2,…`. Commas inside brackets, braces or quotes belong to a value,
/// so `cma-babbling.goals=[1,2],[3]` has two values.
pub fn parse_vary(text: &str) -> Result<(String, Vec<String>), StudyError> {
    let bad = |m: String| StudyError::Request(format!("--vary {text}: {m}"));
    let (key, values) = text.split_once('=').ok_or_else(|| bad("give KEY=V1,V2,… (e.g. gmm-fit.n_init=1,5)".into()))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(bad("no key before `=`".into()));
    }
    if values.trim().is_empty() {
        return Err(bad(format!("no values after `=`; give {key}=V1,V2")));
    }
    let items = split_outside(values, ',').map_err(|m| bad(m.replace("an empty item", "an empty value")))?;
    let mut sorted = items.clone();
    sorted.sort();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("value {} is given twice", w[0])));
    }
    Ok((key.to_string(), items))
}

/// `--variant KEY=V;KEY=V…`: one variant setting several keys (`;` inside brackets or
/// quotes belongs to a value); `base` for the pipeline as it is.
pub fn parse_variant(text: &str) -> Result<Vec<(String, String)>, StudyError> {
    let bad = |m: String| StudyError::Request(format!("--variant {text}: {m}"));
    if text.trim() == "base" {
        return Ok(Vec::new());
    }
    let mut out: Vec<(String, String)> = Vec::new();
    for item in split_outside(text, ';').map_err(bad)? {
        let (k, v) = item.split_once('=').ok_or_else(|| bad(format!("`{item}`: give KEY=VALUE")))?;
        let (k, v) = (k.trim(), v.trim());
        if k.is_empty() || v.is_empty() {
            return Err(bad(format!("`{item}`: give KEY=VALUE")));
        }
        if out.iter().any(|(key, _)| key == k) {
            return Err(bad(format!("{k} is set twice")));
        }
        out.push((k.to_string(), v.to_string()));
    }
    Ok(out)
}

/// `text` split at `sep` outside brackets, braces and quotes.
fn split_outside(text: &str, sep: char) -> Result<Vec<String>, String> {
    let (mut depth, mut quote) = (0i32, None::<char>);
    let mut items = vec![String::new()];
    for c in text.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '[' | '{') => depth += 1,
            (None, ']' | '}') => {
                depth -= 1;
                if depth < 0 {
                    return Err("a closing bracket without its opening one".into());
                }
            }
            (None, c) if c == sep && depth == 0 => {
                items.push(String::new());
                continue;
            }
            _ => {}
        }
        items.last_mut().expect("never empty").push(c);
    }
    if depth != 0 || quote.is_some() {
        return Err("unbalanced brackets or quotes".into());
    }
    let items: Vec<String> = items.into_iter().map(|s| s.trim().to_string()).collect();
    if items.iter().any(String::is_empty) {
        return Err(format!("an empty item between `{sep}`s"));
    }
    Ok(items)
}

/// `--shard K/N`: the K-th (1-based) of N slices, runs K, K+N, K+2N, … in plan order,
/// so every shard gets a share of every variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub fn parse(text: &str) -> Result<Shard, StudyError> {
        let bad = |m: &str| StudyError::Request(format!("--shard {text}: {m}"));
        let (k, n) = text.split_once('/').ok_or_else(|| bad("give K/N, e.g. 2/8 (K counts from 1)"))?;
        let k: usize = k.trim().parse().map_err(|_| bad("K is not a whole number"))?;
        let n: usize = n.trim().parse().map_err(|_| bad("N is not a whole number"))?;
        if n == 0 {
            return Err(bad("N must be at least 1"));
        }
        if k == 0 || k > n {
            return Err(bad(&format!(
                "K must be 1..{n} (in a Slurm array, N is the number of shards written in the script and \
                 $SLURM_ARRAY_TASK_ID is K: --array=1-{n}, or --array=K to rerun shard K)"
            )));
        }
        Ok(Shard { k, n })
    }

    pub fn takes(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }

    /// Record, for the first shard of a study, how it is cut and which plan it cuts;
    /// check it for every later one. A shard's runs are its index modulo N, so a shard
    /// with another N, or of another plan, would run runs that belong to other shards
    /// (a rerun with `--array=1` once made the whole study one shard, silently).
    pub fn claim(&self, plan: &Plan, dir: &Path) -> Result<(), StudyError> {
        let path = dir.join(SHARDS_FILE);
        let io = |e: std::io::Error| StudyError::Io { path: path.display().to_string(), message: e.to_string() };
        let mine = Sharding { shards: self.n, plan: plan.hash() };
        let text = serde_json::to_string_pretty(&mine).expect("plain data");
        // Create-if-absent, atomically even on a shared filesystem: write aside, then
        // hard-link into place, which fails when another shard got there first.
        // Unique across nodes too: two shards on two machines may share a pid.
        let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap_or_default();
        let tmp = dir.join(format!(".{SHARDS_FILE}.{}.{}", host.trim(), babble_schemas::temp_suffix()));
        std::fs::write(&tmp, &text).map_err(io)?;
        let linked = std::fs::hard_link(&tmp, &path);
        let _ = std::fs::remove_file(&tmp);
        match linked {
            Ok(()) => return Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
            Err(e) => return Err(io(e)),
        }
        let stored: Sharding = serde_json::from_str(&std::fs::read_to_string(&path).map_err(io)?).map_err(|e| {
            StudyError::Request(format!("{}: not a record of a study's shards ({e}); remove it", path.display()))
        })?;
        let here = format!("--shard {}/{}", self.k, self.n);
        if stored.plan != mine.plan {
            return Err(StudyError::Request(format!(
                "{here}: {} holds shards of another plan ({}: plan {}, this one {}); every shard of a study runs the \
                 same pipeline, seeds and settings. To grow or change it, remove {} first (the runs the plans share \
                 are kept), or give another --out",
                dir.display(),
                path.display(),
                stored.plan.get(..12).unwrap_or(&stored.plan),
                &mine.plan[..12],
                path.display()
            )));
        }
        if stored.shards != self.n {
            return Err(StudyError::Request(format!(
                "{here}: {} is cut into {} shards ({}), so every shard of it is K/{}: rerun shard K with --shard \
                 K/{} (the Slurm script's N stays, only --array changes), or give another --out",
                dir.display(),
                stored.shards,
                path.display(),
                stored.shards,
                stored.shards
            )));
        }
        Ok(())
    }
}

/// The file in a sharded study's directory that says how it is cut.
pub const SHARDS_FILE: &str = "shards.json";

#[derive(Debug, Serialize, Deserialize)]
struct Sharding {
    shards: usize,
    /// [`Plan::hash`] of the plan the shards cut.
    plan: String,
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn seeds_parse_ranges_and_lists() {
        assert_eq!(parse_seeds("1..4").unwrap(), vec![1, 2, 3, 4]);
        assert_eq!(parse_seeds("1..=3,9").unwrap(), vec![1, 2, 3, 9]);
        assert_eq!(parse_seeds("7").unwrap(), vec![7]);
        for bad in ["", "4..1", "1,,2", "x", "1..3,2", "-1"] {
            assert!(parse_seeds(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn variants_set_several_keys() {
        assert_eq!(
            parse_variant("cma-babbling.sigma0_rule=\"std\"; cma-babbling.goals=[1;2]").unwrap(),
            vec![
                ("cma-babbling.sigma0_rule".to_string(), "\"std\"".to_string()),
                ("cma-babbling.goals".to_string(), "[1;2]".to_string())
            ]
        );
        assert!(parse_variant("base").unwrap().is_empty());
        for bad in ["k", "k=", "=1", "k=1;k=2", "k=1;;j=2"] {
            assert!(parse_variant(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn vary_splits_values_outside_brackets() {
        let (k, v) = parse_vary("cma-babbling.goals=[1,2],[3]").unwrap();
        assert_eq!((k.as_str(), v), ("cma-babbling.goals", vec!["[1,2]".to_string(), "[3]".to_string()]));
        assert_eq!(parse_vary("gmm-fit.reg_covar=1e-6, 1e-5").unwrap().1, vec!["1e-6", "1e-5"]);
        for bad in ["gmm-fit.n_init", "gmm-fit.n_init=", "=1,2", "k=1,,2", "k=[1,2", "k=1,1", "k=],["] {
            assert!(parse_vary(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn shards_partition_the_runs() {
        assert!(Shard::parse("3/2").is_err());
        assert!(Shard::parse("0/2").is_err());
        assert!(Shard::parse("1/0").is_err());
        let shards: Vec<Shard> = (1..=3).map(|k| Shard::parse(&format!("{k}/3")).unwrap()).collect();
        for i in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.takes(i)).count(), 1);
        }
    }

    #[test]
    fn the_grid_is_every_combination_first_key_slowest() {
        let g = grid(&[("a".into(), vec!["1".into(), "2".into()]), ("b".into(), vec!["x".into(), "y".into()])]);
        let names: Vec<String> = g.iter().map(|s| variant_name(s)).collect();
        assert_eq!(names, ["a=1,b=x", "a=1,b=y", "a=2,b=x", "a=2,b=y"]);
        assert_eq!(variant_name(&[]), "base");
        assert_eq!(dir_name("k=[1, 2]"), "k=%5B1%2C%202%5D".replace("%2C", ","));
    }

    #[test]
    fn long_variants_get_short_unique_directory_names() {
        let long = |v: &str| format!("goal-babbling.feedback_gain=0.3,{}", "x.y=1,".repeat(60)) + v;
        let (a, b) = (dir_name(&long("a")), dir_name(&long("b")));
        assert!(a.len() <= MAX_DIR_NAME && b.len() <= MAX_DIR_NAME, "{a}");
        assert_ne!(a, b);
        assert!(a.starts_with("goal-babbling.feedback_gain=0.3,"));
        assert_eq!(dir_name("k=1"), "k=1");
    }

    proptest! {
        #[test]
        fn dir_names_are_single_path_components(s in "\\PC{0,40}") {
            let d = dir_name(&s);
            prop_assert!(!d.starts_with('.') && !d.is_empty() || s.is_empty());
            prop_assert!(d.len() <= MAX_DIR_NAME);
            prop_assert!(d.chars().all(|c| c.is_ascii_alphanumeric() || "._=,+-%~".contains(c)));
        }
    }
}
