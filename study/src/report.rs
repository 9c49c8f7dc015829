//! `study.md` and `study.json`: per variant, each claim's hold-rate with its 95 %
//! Wilson interval and each headline number's median and interquartile range, the
//! runs that are missing, and the figures.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use crate::claims::{CLAIMS, HEADLINES};
use crate::collect::RunFacts;
use crate::plan::{Plan, Settings};
use crate::stats::{quantile, wilson};

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyReport {
    #[serde(flatten)]
    pub settings: Settings,
    pub runs_planned: usize,
    pub runs_present: usize,
    /// `variant/seed: why`, for every planned run not in the tables.
    pub missing: Vec<String>,
    pub variants: Vec<VariantReport>,
    /// With at most [`CHOSEN_P_SEEDS`] seeds: per seed, goal and data set, the P the BIC
    /// chose in each variant (in variant order), to see how it moves with the settings.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub chosen_p: Vec<ChosenP>,
    /// Per stage instance whose runs were made by different code (a study continued
    /// with another build, its earlier runs kept): each code hash and its runs
    /// (`variant/seed`). Empty when every run's stage ran the same code.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub mixed_code: BTreeMap<String, BTreeMap<String, Vec<String>>>,
    /// Figure file stems under `figures/` (each as .png and .svg).
    pub figures: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantReport {
    pub variant: String,
    pub runs: usize,
    /// The arms its runs' live stages ran on (`sim:paper`, `sim:paper-robot`, a
    /// preset file with its hash, `ros:…`): which plant every number is of.
    pub arms: Vec<String>,
    pub claims: Vec<ClaimRate>,
    pub headlines: Vec<Spread>,
    /// Runs whose learner's results are not a learned model by a rule of
    /// `babble_figures::verdict` (far above D, did not learn, feedback worse), and per
    /// rule (those and CMA-ES short of f*) how many runs meet it.
    pub flagged_runs: usize,
    pub flags: std::collections::BTreeMap<String, usize>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChosenP {
    pub seed: u64,
    pub goal: u32,
    pub dataset: String,
    pub p: Vec<Option<u32>>,
}

/// Up to this many seeds the report lists the chosen P of every goal.
pub const CHOSEN_P_SEEDS: usize = 3;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimRate {
    pub id: String,
    /// Runs where the claim holds, of the runs that can say.
    pub holds: usize,
    pub of: usize,
    pub rate: Option<f64>,
    pub low: f64,
    pub high: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spread {
    pub id: String,
    /// In the headline's shown unit.
    pub runs: usize,
    pub median: Option<f64>,
    pub q1: Option<f64>,
    pub q3: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// The headline `id`'s values (shown unit) per run of `variant`.
pub fn values(runs: &[RunFacts], variant: &str, id: &str) -> Vec<f64> {
    let h = HEADLINES.iter().find(|h| h.id == id).expect("a headline");
    runs.iter().filter(|r| r.run.variant == variant).filter_map(|r| (h.value)(r)).map(|v| v * h.scale).collect()
}

pub fn build(plan: &Plan, runs: &[RunFacts], missing: Vec<String>, figures: Vec<String>) -> StudyReport {
    let variants = plan
        .variants()
        .into_iter()
        .map(|variant| {
            let of_variant: Vec<&RunFacts> = runs.iter().filter(|r| r.run.variant == variant).collect();
            let claims = CLAIMS
                .iter()
                .map(|c| {
                    let said: Vec<bool> = of_variant.iter().filter_map(|r| (c.holds)(r)).collect();
                    let holds = said.iter().filter(|h| **h).count();
                    let (low, high) = wilson(holds, said.len());
                    ClaimRate {
                        id: c.id.into(),
                        holds,
                        of: said.len(),
                        rate: (!said.is_empty()).then(|| holds as f64 / said.len() as f64),
                        low,
                        high,
                    }
                })
                .collect();
            let headlines = HEADLINES
                .iter()
                .map(|h| {
                    let v = values(runs, variant, h.id);
                    Spread {
                        id: h.id.into(),
                        runs: v.len(),
                        median: quantile(&v, 0.5),
                        q1: quantile(&v, 0.25),
                        q3: quantile(&v, 0.75),
                        min: quantile(&v, 0.0),
                        max: quantile(&v, 1.0),
                    }
                })
                .collect();
            let mut arms: Vec<String> = of_variant
                .iter()
                .flat_map(|r| &r.records)
                .map(|rec| rec.arm.clone())
                .filter(|a| !a.is_empty())
                .collect();
            arms.sort();
            arms.dedup();
            let mut flags = std::collections::BTreeMap::new();
            let mut flagged_runs = 0;
            for r in &of_variant {
                let raised = babble_figures::verdict::flags(
                    r.summary().as_ref(),
                    r.summary().as_ref(),
                    r.summary().as_ref(),
                    r.summary().as_ref(),
                    &[],
                );
                flagged_runs += usize::from(raised.iter().any(|f| f.about_the_learner()));
                for f in raised {
                    *flags.entry(f.kind.to_string()).or_insert(0) += 1;
                }
            }
            VariantReport {
                variant: variant.to_string(),
                runs: of_variant.len(),
                arms,
                claims,
                headlines,
                flagged_runs,
                flags,
            }
        })
        .collect();
    let mut chosen_p = Vec::new();
    if plan.settings.seeds.len() <= CHOSEN_P_SEEDS {
        for &seed in &plan.settings.seeds {
            let of_seed: Vec<Option<&RunFacts>> = plan
                .variants()
                .iter()
                .map(|v| runs.iter().find(|r| r.run.seed == seed && r.run.variant == *v))
                .collect();
            let mut keys: Vec<(u32, String)> = of_seed
                .iter()
                .flatten()
                .flat_map(|r| r.chosen_fits().into_iter().map(|f| (f.goal, f.dataset.clone())))
                .collect();
            keys.sort();
            keys.dedup();
            for (goal, dataset) in keys {
                let p = of_seed
                    .iter()
                    .map(|r| {
                        r.and_then(|r| {
                            r.chosen_fits()
                                .into_iter()
                                .find(|f| f.goal == goal && f.dataset == dataset)
                                .map(|f| f.components)
                        })
                    })
                    .collect();
                chosen_p.push(ChosenP { seed, goal, dataset, p });
            }
        }
    }
    let mut mixed_code: BTreeMap<String, BTreeMap<String, Vec<String>>> = BTreeMap::new();
    for r in runs {
        for rec in &r.records {
            let versions = mixed_code.entry(rec.stage.clone()).or_default();
            versions.entry(rec.code.clone()).or_default().push(format!("{}/{}", r.run.variant, r.run.seed));
        }
    }
    mixed_code.retain(|_, versions| versions.len() > 1);
    StudyReport {
        chosen_p,
        mixed_code,
        settings: plan.settings.clone(),
        runs_planned: plan.runs.len(),
        runs_present: runs.len(),
        missing,
        variants,
        figures,
    }
}

pub fn num(v: Option<f64>) -> String {
    match v {
        None => "—".into(),
        Some(v) if v.abs() >= 100.0 || v == v.round() => format!("{v:.0}"),
        Some(v) if v.abs() >= 1.0 => format!("{v:.2}"),
        Some(v) => format!("{v:.3}"),
    }
}

pub fn markdown(r: &StudyReport) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Study: `{}`\n", r.settings.pipeline);
    let seeds = match (r.settings.seeds.first(), r.settings.seeds.last()) {
        (Some(a), Some(b)) if r.settings.seeds.len() > 2 && r.settings.seeds.windows(2).all(|w| w[1] == w[0] + 1) => {
            format!("{a}..{b}")
        }
        _ => r.settings.seeds.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", "),
    };
    let _ = writeln!(md, "- seeds: {seeds} ({} per variant)", r.settings.seeds.len());
    for (k, v) in &r.settings.vary {
        let _ = writeln!(md, "- varied: `{k}` = {}", v.join(", "));
    }
    for s in &r.settings.sets {
        let _ = writeln!(md, "- fixed: `{s}`");
    }
    if let Some(d) = &r.settings.data {
        let how = match (&r.settings.from, &r.settings.only) {
            (Some(f), _) => format!(", rerun from `{f}` on"),
            (_, Some(o)) => format!(", only `{o}` rerun on"),
            _ => String::new(),
        };
        let _ = writeln!(md, "- data: `{d}`{how} its stored tables");
    }
    if r.variants.len() > 1 {
        let _ = writeln!(md, "- variants, numbered as in the tables and figures:");
        for (i, v) in r.variants.iter().enumerate() {
            let _ = writeln!(md, "  - V{}: `{}`", i + 1, v.variant);
        }
    }
    let mut arms: Vec<&String> = r.variants.iter().flat_map(|v| &v.arms).collect();
    arms.sort();
    arms.dedup();
    if arms.len() == 1 {
        let _ = writeln!(md, "- arm: `{}`", arms[0]);
    } else {
        for (i, v) in r.variants.iter().enumerate().filter(|(_, v)| !v.arms.is_empty()) {
            let shown: Vec<String> = v.arms.iter().map(|a| format!("`{a}`")).collect();
            let _ = writeln!(md, "- arm of V{}: {}", i + 1, shown.join(", "));
        }
    }
    let _ = writeln!(md, "- runs: {} of {} present", r.runs_present, r.runs_planned);
    for (i, v) in r.variants.iter().enumerate().filter(|(_, v)| !v.flags.is_empty()) {
        let rules: Vec<String> = v.flags.iter().map(|(k, n)| format!("{k} in {n}")).collect();
        let _ = writeln!(
            md,
            "- flags of V{} (babble_figures::verdict; docs/fidelity.md): {} of {} runs **not a learned model**; \
             per rule, runs: {}",
            i + 1,
            v.flagged_runs,
            v.runs,
            rules.join(", ")
        );
    }
    for (stage, versions) in &r.mixed_code {
        let shown: Vec<String> =
            versions.iter().map(|(code, runs)| format!("`{code}` in {} ({})", runs.len(), runs.join(", "))).collect();
        let _ = writeln!(md, "- **runs made by different code**, stage `{stage}`: {}", shown.join("; "));
    }
    if !r.missing.is_empty() {
        let _ = writeln!(md, "\n**Missing runs** (rerun the study, or collect again when they finish):\n");
        for m in &r.missing {
            let _ = writeln!(md, "- {m}");
        }
    }

    let _ = writeln!(
        md,
        "\n## The paper's claims\n\nPer variant: the runs where the claim holds, of the runs that can tell, and the \
         95 % Wilson interval of the hold-rate.\n"
    );
    let _ = writeln!(md, "| claim | paper | tested on each run | {} |", header(r));
    let _ = writeln!(md, "|---|---|---|{}", "---|".repeat(r.variants.len()));
    for c in CLAIMS {
        let cells: Vec<String> = r
            .variants
            .iter()
            .map(|v| {
                let rate = v.claims.iter().find(|x| x.id == c.id).expect("every claim");
                if rate.of == 0 {
                    "—".into()
                } else {
                    format!("{}/{} ({:.0}–{:.0} %)", rate.holds, rate.of, rate.low * 100.0, rate.high * 100.0)
                }
            })
            .collect();
        let _ = writeln!(
            md,
            "| `{}` | {}: “{}” | {} | {} |",
            c.id,
            c.section,
            cell(c.wording),
            cell(c.test),
            cells.join(" | ")
        );
    }

    let _ =
        writeln!(md, "\n## Headline numbers\n\nPer variant: median [interquartile range] (min–max) over its runs.\n");
    let _ = writeln!(md, "| number | paper | {} |", header(r));
    let _ = writeln!(md, "|---|---|{}", "---|".repeat(r.variants.len()));
    for h in HEADLINES {
        let cells: Vec<String> = r
            .variants
            .iter()
            .map(|v| {
                let s = v.headlines.iter().find(|x| x.id == h.id).expect("every headline");
                if s.runs == 0 {
                    "—".into()
                } else {
                    format!("{} [{}, {}] ({}–{})", num(s.median), num(s.q1), num(s.q3), num(s.min), num(s.max))
                }
            })
            .collect();
        let unit = if h.unit.is_empty() { String::new() } else { format!(" ({})", h.unit) };
        let _ = writeln!(md, "| {}{unit} | {} | {} |", cell(h.label), num(h.paper), cells.join(" | "));
    }
    if !r.chosen_p.is_empty() {
        let _ = writeln!(
            md,
            "\n## The BIC-chosen P per goal\n\nPer seed, goal and data set: the number of mixture \
             components the BIC chose in each variant (all P tried are in `study_fits.parquet`).\n"
        );
        let _ = writeln!(md, "| seed | goal | data set | {} | changes |", header(r));
        let _ = writeln!(md, "|---|---|---|{}---|", "---|".repeat(r.variants.len()));
        for c in &r.chosen_p {
            let cells: Vec<String> = c.p.iter().map(|p| p.map_or("—".into(), |p| p.to_string())).collect();
            let mut distinct: Vec<u32> = c.p.iter().flatten().copied().collect();
            distinct.sort_unstable();
            distinct.dedup();
            let changes = if distinct.len() > 1 { "yes" } else { "" };
            let _ = writeln!(md, "| {} | {} | {} | {} | {changes} |", c.seed, c.goal, c.dataset, cells.join(" | "));
        }
    }
    if !r.figures.is_empty() {
        let _ = writeln!(md, "\n## Figures\n");
        for f in &r.figures {
            let label = HEADLINES.iter().find(|h| format!("study_{}", h.id) == *f).map_or(f.as_str(), |h| h.label);
            let _ = writeln!(md, "![{label}](figures/{f}.png)\n");
        }
    }
    let _ = writeln!(
        md,
        "\nTables: `study.parquet` (one row per run, every summary scalar as `<stage>.<key>`) and \
         `study_goals.parquet` (one row per run, goal and data set), `study_fits.parquet` (one row per run, goal, \
         data set and P tried)."
    );
    md
}

fn header(r: &StudyReport) -> String {
    r.variants
        .iter()
        .enumerate()
        .map(|(i, v)| {
            // Long variant names are numbered (as in the figures) and listed above.
            if v.variant.chars().count() > 40 {
                format!("V{} (n={})", i + 1, v.runs)
            } else {
                format!("{} (n={})", cell(&v.variant), v.runs)
            }
        })
        .collect::<Vec<_>>()
        .join(" | ")
}

/// Text for a Markdown table cell: a `|` (as in |X_S|) would end the cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}
