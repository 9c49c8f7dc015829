//! What a study runs: the grid of variants (every combination of the `--vary` values)
//! times the seeds, each an ordinary run directory `DIR/runs/<variant>/<seed>/`, and
//! the deterministic slices of it that shards on a cluster take.

use std::path::{Path, PathBuf};

use babble_runner::Pipeline;
use babble_schemas::{BABBLE_VERSION, canonical_json, sha256_hex};
use serde::{Deserialize, Serialize};

use crate::StudyError;

mod args;
mod naming;
mod shard;

pub use args::{parse_seeds, parse_variant, parse_vary};
use naming::grid;
pub use naming::{MAX_DIR_NAME, dir_name, variant_name};
pub use shard::{SHARDS_FILE, Shard};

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
        let text = babble_files::read_text(&path, babble_files::RECORD_LIMIT, "study plan").map_err(|e| {
            StudyError::Request(format!(
                "{e}; --collect reads the plan a `babble study … --out {}` wrote there",
                dir.display()
            ))
        })?;
        serde_json::from_str(&text)
            .map_err(|e| StudyError::Request(format!("{}: not a study plan ({e})", path.display())))
    }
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
