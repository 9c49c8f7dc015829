//! The fidelity ledger: every element of the paper's experiment (§III–V, Algorithm 1,
//! the evaluation), the paper's value or rule, the run's (read from its stage records),
//! whether they agree, and for each departure why and what it measurably changes
//! (`docs/fidelity.md`, a 20-seed ablation).

use babble_rundir::{InputRef, Setting, StageRecord, settings};
use babble_schemas::summaries::{CmaBabbling, Summary};
use serde::Serialize;
use serde_json::Value;

/// How a length on the arm is set when the pipeline gives none (babble_stage::Kind::arm_lengths).
const LENGTH_RULE: &str = "unset: the paper's value × the arm's scale, filled in when the pipeline loads: (its \
                           measured workspace / the paper arm's)^(1/3) with [arm.measured] (`babble arm scale`), else \
                           its stated reach / the PAM arm's reach (exactly the paper's on the PAM arm)";

/// The run label of the paper's own robot: a ROS arm declared as the paper's.
pub const PAPER_ROBOT: &str = "ros:paper";

#[derive(Debug, Clone, Serialize)]
pub struct Entry {
    pub section: &'static str,
    pub element: &'static str,
    pub paper: &'static str,
    /// The run's value; `—` when the run has no stage that sets it.
    pub run: String,
    /// None: the run cannot tell (its pipeline lacks the stage).
    pub agrees: Option<bool>,
    /// Why the run departs, and the measured effect; or what "agrees" rests on.
    pub note: &'static str,
    /// The setting the run's value is read from, when it is one.
    #[serde(skip)]
    pub setting: Option<Setting>,
}

/// The records the ledger reads, by kind (None when the run has no such stage).
#[derive(Default, Clone, Copy)]
pub struct Records<'a> {
    pub repeatability: Option<&'a StageRecord>,
    pub goal_space: Option<&'a StageRecord>,
    pub goal_babbling: Option<&'a StageRecord>,
    pub outlier_cut: Option<&'a StageRecord>,
    pub cma: Option<&'a StageRecord>,
    pub gmm_fit: Option<&'a StageRecord>,
    pub gmm_evaluate: Option<&'a StageRecord>,
    /// The arm's command unit and range (the run's tables'); None: the PAM arm's.
    pub commands: Option<&'a babble_schemas::Commands>,
}

/// Every setting the ledger shows (what the runner's tests check against each kind's
/// configuration, so a misspelt key fails there instead of reading "none").
pub fn settings() -> Vec<Setting> {
    entries(&Records::default()).into_iter().filter_map(|e| e.setting).collect()
}

/// How a run's value reads in the ledger, with its unit and, where the value is a
/// word or nothing, what it means: each row reads on its own.
#[derive(Clone, Copy)]
enum Show {
    /// A count of things: `20 postures`.
    Count(&'static str),
    /// A quantity with its unit: `0.02 m`.
    Unit(&'static str),
    /// A pure number (a gain, a scale).
    Number,
    /// Nothing set reads as the first text; a value as a quantity in the unit.
    NoneMeans(&'static str, &'static str),
    /// Named choices: each value and what it means.
    Choice(&'static [(&'static str, &'static str)]),
    /// The upper end of a sweep from 1, and how one is chosen from it.
    UpTo(&'static str),
}

fn show(v: &Value, how: Show) -> String {
    let number = |v: &Value| match v {
        Value::Number(n) => n.as_f64().map(|f| format!("{f}")).unwrap_or_else(|| n.to_string()),
        other => shown(other),
    };
    match (how, v) {
        (Show::NoneMeans(none, _), Value::Null) => none.to_string(),
        (Show::NoneMeans(_, unit), v) | (Show::Unit(unit), v) => format!("{} {unit}", number(v)),
        (Show::Count(things), v) => format!("{} {things}", number(v)),
        (Show::Number, v) => number(v),
        (Show::Choice(names), Value::String(s)) => match names.iter().find(|(n, _)| n == s) {
            Some((n, meaning)) => format!("`{n}`: {meaning}"),
            None => format!("`{s}`"),
        },
        (Show::Choice(_), v) => shown(v),
        (Show::UpTo(how), v) => format!("1..{}, {how}", number(v)),
    }
}

fn shown(v: &Value) -> String {
    match v {
        Value::Null => "none".into(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

pub fn entries(r: &Records) -> Vec<Entry> {
    let mut out = Vec::new();
    let pam = babble_schemas::Commands::pam();
    let commands = r.commands.unwrap_or(&pam);
    // The run's values are in the arm's command unit; the texts name the PAM arm's MPa.
    let in_unit = |run: String| if commands.is_pam() { run } else { run.replace("MPa", &commands.unit) };
    // (record, config key, paper value as JSON, …): an element the run sets by a key.
    let key = |section,
               element,
               paper: &'static str,
               record: Option<&StageRecord>,
               setting: Setting,
               expected: Value,
               note: &'static str,
               how: Show| {
        let (run, agrees) = match record {
            None => ("—".to_string(), None),
            Some(record) => {
                let v = record.setting(setting).cloned().unwrap_or(Value::Null);
                let same = match (&v, &expected) {
                    (Value::Number(a), Value::Number(b)) => {
                        (a.as_f64().unwrap_or(f64::NAN) - b.as_f64().unwrap_or(0.0)).abs() < 1e-12
                    }
                    (a, b) => a == b,
                };
                (in_unit(show(&v, how)), Some(same))
            }
        };
        Entry { section, element, paper, run, agrees, note, setting: Some(setting) }
    };
    use serde_json::json;
    let arm = [r.repeatability, r.goal_space, r.goal_babbling, r.outlier_cut, r.cma, r.gmm_evaluate]
        .into_iter()
        .flatten()
        .map(|v| v.arm.clone())
        .find(|a| !a.is_empty());
    out.push(Entry {
        section: "§IV",
        element: "the arm",
        paper: "the upper-limb robot of Hitzmann et al. (2018): 10 DoF, 24 PAMs",
        // The paper's robot is the one a ROS arm declares as `preset = "paper"` (its
        // 24 PAMs and Table I); any other arm, however it is reached, is not.
        agrees: arm.as_ref().map(|a| a == PAPER_ROBOT),
        run: arm.unwrap_or_else(|| "—".into()),
        note: "the paper's robot is a ROS arm declared `preset = \"paper\"` (`ros:paper`); \
               `sim:paper` is calibrated to D alone and is easier than the robot (docs/fidelity.md); \
               `sim:paper-robot` is matched to the paper's §IV statistics with §V held out \
               (arm/presets/paper-robot.toml); `sim:file:…` is a twin fitted by `babble calibrate`",
        setting: None,
    });
    out.push(key(
        "§IV",
        "repeatability protocol: postures P",
        "20 postures",
        r.repeatability,
        Setting { kind: "repeatability", key: "postures" },
        json!(20),
        "",
        Show::Count("postures"),
    ));
    out.push(key(
        "§IV",
        "repeatability protocol: repeats R",
        "20 repeats of each",
        r.repeatability,
        Setting { kind: "repeatability", key: "repeats" },
        json!(20),
        "",
        Show::Count("repeats of each"),
    ));
    out.push(key(
        "§IV-A",
        "random postures for X_E",
        "2000 postures, uniform in [0, 0.4] MPa",
        r.goal_space,
        Setting { kind: "goal-space", key: "n_postures" },
        json!(2000),
        "",
        Show::Count("postures"),
    ));
    out.push(key(
        "§IV-A",
        "goal grid spacing",
        "0.03 m (3 cm)",
        r.goal_space,
        Setting { kind: "goal-space", key: "grid_spacing" },
        json!(0.03),
        LENGTH_RULE,
        Show::Unit("m"),
    ));
    out.push(key(
        "§IV-B",
        "goal-babbling samples T",
        "20 000 samples",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "samples" },
        json!(20000),
        "",
        Show::Count("samples"),
    ));
    out.push(key(
        "§IV-B",
        "target step δ_x",
        "0.02 m (2 cm/s at 5 Hz)",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "step_x" },
        json!(0.02),
        LENGTH_RULE,
        Show::Unit("m"),
    ));
    out.push(key(
        "§IV-B",
        "evaluation every",
        "4000 samples",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "eval_every" },
        json!(4000),
        "",
        Show::Count("samples"),
    ));
    out.push(key(
        "§II, §IV-B",
        "prototype sphere radius r",
        "0.02 m",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "radius" },
        json!(0.02),
        LENGTH_RULE,
        Show::Unit("m"),
    ));
    let fb_note = "for both evaluations (X_C and X_S): eq. (8) as written, α and T of §V (the paper gives no others for the evaluation), no bound on \
                   the target shift. The former defaults (α 0.3, 3 steps, 2 cm bound), tuned before a bug in \
                   the error was fixed, give 1.37 cm on X_S and 2.49 cm on X_C (medians over 20 seeds) where eq. \
                   (8) gives 0.98 and 1.95 cm (docs/fidelity.md)";
    out.push(key(
        "§II eq. (8)",
        "evaluation feedback gain α on X_C",
        "0.05",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "feedback_gain" },
        json!(0.05),
        fb_note,
        Show::Number,
    ));
    out.push(key(
        "§II eq. (8)",
        "evaluation feedback steps on X_C",
        "30 steps",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "feedback_steps" },
        json!(30),
        "",
        Show::Count("steps"),
    ));
    out.push(key(
        "§II eq. (8)",
        "evaluation target-shift bound on X_C",
        "none: the target may shift any distance",
        r.goal_babbling,
        Setting { kind: "goal-babbling", key: "feedback_max_shift" },
        Value::Null,
        "",
        Show::NoneMeans("none: the target may shift any distance", "m"),
    ));
    out.push(key(
        "§II eq. (8)",
        "evaluation feedback gain α on X_S",
        "0.05",
        r.outlier_cut,
        Setting { kind: "outlier-cut", key: "feedback_gain" },
        json!(0.05),
        "",
        Show::Number,
    ));
    out.push(key(
        "§II eq. (8)",
        "evaluation feedback steps on X_S",
        "30 steps",
        r.outlier_cut,
        Setting { kind: "outlier-cut", key: "feedback_steps" },
        json!(30),
        "",
        Show::Count("steps"),
    ));
    out.push(key(
        "§II eq. (8)",
        "evaluation target-shift bound on X_S",
        "none: the target may shift any distance",
        r.outlier_cut,
        Setting { kind: "outlier-cut", key: "feedback_max_shift" },
        Value::Null,
        "",
        Show::NoneMeans("none: the target may shift any distance", "m"),
    ));
    out.push(key(
        "§IV-B",
        "outlier cut radius (X_S = S ∩ X_C)",
        "the prototype radius r",
        r.outlier_cut,
        Setting { kind: "outlier-cut", key: "radius" },
        Value::Null,
        "none = the model's r",
        Show::NoneMeans("the prototype radius r (no other radius set)", "m"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "feedback gain α",
        "0.05",
        r.cma,
        Setting { kind: "cma-babbling", key: "alpha" },
        json!(0.05),
        "",
        Show::Number,
    ));
    out.push(key(
        "§V, Alg. 1",
        "feedback iterations T",
        "30 iterations",
        r.cma,
        Setting { kind: "cma-babbling", key: "feedback_steps" },
        json!(30),
        "",
        Show::Count("iterations"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "trials N per goal",
        "5 trials",
        r.cma,
        Setting { kind: "cma-babbling", key: "trials" },
        json!(5),
        "",
        Show::Count("trials"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "local radius r",
        "0.02 m",
        r.cma,
        Setting { kind: "cma-babbling", key: "radius" },
        json!(0.02),
        LENGTH_RULE,
        Show::Unit("m"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "objective scale c",
        "10",
        r.cma,
        Setting { kind: "cma-babbling", key: "c" },
        json!(10.0),
        "",
        Show::Number,
    ));
    out.push(key(
        "§V, Alg. 1",
        "target f*",
        "0.03 (3 mm at c = 10)",
        r.cma,
        Setting { kind: "cma-babbling", key: "f_target" },
        json!(0.03),
        LENGTH_RULE,
        Show::Number,
    ));
    out.push(key(
        "§V, Alg. 1",
        "population λ",
        "pycma's default: 4 + ⌊3 ln 24⌋ = 13",
        r.cma,
        Setting { kind: "cma-babbling", key: "popsize" },
        json!(13),
        "unset: 4 + ⌊3 ln n⌋ for the run's arm of n muscles, filled in when the pipeline loads",
        Show::NoneMeans("pycma's default", "candidates"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "σ0",
        "σ = mean(var(Q_x̂ ∪ Q_fb)) (a variance)",
        r.cma,
        Setting { kind: "cma-babbling", key: "sigma0_rule" },
        json!("variance"),
        "the default `std` takes the square root, a step in MPa: with the literal rule σ0 ≈ 0.003 MPa, and over 20 \
         seeds CMA-ES widens the variance on 2 % of goals and Fig. 7 holds on a median of 0 goals of 10 (at most 1 \
         in a run), against 7 with `std` (docs/fidelity.md)",
        Show::Choice(&[
            ("variance", "the variance itself, as written (MPa²)"),
            ("std", "its square root, a step in MPa"),
        ]),
    ));
    out.push(key(
        "§V, Alg. 1",
        "σ0 without local postures",
        "no rule (Alg. 1 assumes Q_x̂ ∪ Q_fb holds postures)",
        r.cma,
        Setting { kind: "cma-babbling", key: "default_sigma" },
        Value::Null,
        "babble's fallback where Q_x̂ ∪ Q_fb has fewer than 2 postures, so their variance is undefined: σ0 is this \
         value (in the arm's command unit), and the trial table's `init` column says `default_sigma`",
        Show::NoneMeans("none", "MPa"),
    ));
    out.push(key(
        "§V, Alg. 1",
        "stopping",
        "a trial ends at f* only",
        r.cma,
        Setting { kind: "cma-babbling", key: "stopping" },
        json!("paper"),
        "`paper`: f*, plus the robot-time cap below and the engine's guards against numerical breakdown. \
         `pycma` with a 100-generation cap (the former default) ends more trials early: 75 % reach f* against \
         85 %, and the median number of Fig. 7 goals is 6 against 7 (docs/fidelity.md)",
        Show::Choice(&[("paper", "at f* only"), ("pycma", "pycma's stopping rules")]),
    ));
    out.push(key(
        "§V, Alg. 1",
        "generation cap",
        "none",
        r.cma,
        Setting { kind: "cma-babbling", key: "max_generations" },
        Value::Null,
        "",
        Show::NoneMeans("none", "generations"),
    ));
    out.push(Entry {
        section: "—",
        element: "safety cap on a trial's robot time",
        paper: "none (trials took 5 min on average)",
        run: match r.cma {
            None => "—".into(),
            Some(record) => {
                let cma = CmaBabbling::from_json(&record.summary);
                let count =
                    |f: fn(&CmaBabbling) -> usize| cma.as_ref().map_or("none".to_string(), |c| f(c).to_string());
                format!(
                    "{} s; it ended {} of the {} trials",
                    shown(record.setting(settings::CMA_MAX_TRIAL_ROBOT_S).unwrap_or(&Value::Null)),
                    count(|c| c.trials_ended_by_robot_time_cap),
                    count(|c| c.trials)
                )
            }
        },
        agrees: r.cma.map(|_| false),
        note: "a goal at the edge of the task space may never give f*; on the robot a person would stop the trial. \
               Named so the report says when it ended a trial (stop = max_trial_robot_s in cma-babbling/trials)",
        setting: Some(settings::CMA_MAX_TRIAL_ROBOT_S),
    });
    out.push(key(
        "§V-C",
        "queried goals",
        "10 goals",
        r.cma,
        Setting { kind: "cma-babbling", key: "n_goals" },
        json!(10),
        "",
        Show::Count("goals"),
    ));
    out.push(key(
        "§V-C",
        "goal choice",
        "spread evenly over X_S: 2 near home, 4 at the edges, 4 in between",
        r.cma,
        Setting { kind: "cma-babbling", key: "goal_selection" },
        json!("paper"),
        "`farthest` (farthest-point from the centroid, the former default) takes mostly extremes: Fig. 7 then \
         holds on more goals (median 8 against 7), so the paper's choice is the harder test. Its 2 goals near home \
         tie: there the baseline is better than away (more local samples) and CMA-ES worse (not explained by \
         them; docs/fidelity.md)",
        Show::Choice(&[
            ("paper", "2 near home, 4 at the edges, 4 in between"),
            ("farthest", "farthest points from the centroid"),
        ]),
    ));
    let method = r.gmm_fit.map(|g| g.setting(settings::GMM_METHOD).and_then(Value::as_str).unwrap_or("em"));
    out.push(Entry {
        section: "§V-B",
        element: "how the mixture is fitted",
        paper: "a prior p(θ), a posterior p(θ|Q) \"by Bayes rule\", whose weights, means and covariances are \
                \"updated using EM to maximize the likelihood\"",
        run: match method {
            None => "—".into(),
            Some("variational") => "a variational Bayesian mixture (`method = \"variational\"`): conjugate priors \
                                    on the weights, means and covariances, components_max components, the prior \
                                    pruning what the data do not need; no BIC"
                .into(),
            Some(_) => "maximum-likelihood EM (no prior on the weights, means or covariances), k-means++ starts, \
                        reg_covar on each covariance's diagonal"
                .into(),
        },
        agrees: method.map(|_| true),
        note: "two readings, both of the paper's words: EM maximising the likelihood, as its last sentence says (the \
               default; the prior/posterior words then describe the mixture's form), or the posterior itself, \
               `method = \"variational\"` (scikit-learn's BayesianGaussianMixture, its peer). The variant's \
               measured effect on the same goals is in docs/fidelity.md (\"The mixture's reading\")",
        setting: Some(settings::GMM_METHOD),
    });
    out.push(key(
        "§V-B",
        "mixture components P",
        "1..10, the lowest BIC",
        r.gmm_fit,
        Setting { kind: "gmm-fit", key: "components_max" },
        json!(10),
        "",
        Show::UpTo("the lowest BIC"),
    ));
    out.push(key(
        "§V-B",
        "postures drawn per mixture",
        "200 postures",
        r.gmm_fit,
        Setting { kind: "gmm-fit", key: "draws" },
        json!(200),
        "",
        Show::Count("postures"),
    ));
    // One robot: the arm continues from stage to stage, and trials run one after another.
    // Every live stage after the first continues its predecessor's arm (an `arm:`
    // input); a real arm carries its own state.
    let live: Vec<&StageRecord> =
        [r.repeatability, r.goal_space, r.goal_babbling, r.outlier_cut, r.cma, r.gmm_evaluate]
            .into_iter()
            .flatten()
            .collect();
    let continued = live.iter().any(|v| v.input_refs().any(|(input, _)| matches!(input, InputRef::ArmState { .. })));
    let real = live.iter().any(|v| v.arm.starts_with("ros"));
    let (run, agrees) = if real {
        ("the arm over ROS, which carries its own state".to_string(), Some(true))
    } else if continued {
        ("each live stage continued the previous one's arm".into(), Some(true))
    } else if live.len() >= 2 {
        ("a fresh simulated arm per stage".into(), Some(false))
    } else {
        ("—".into(), None)
    };
    out.push(Entry {
        section: "§IV–V",
        element: "one arm through the experiment",
        paper: "one robot for hours: robot time, creep and friction state carry over",
        run,
        agrees,
        note: "`[arm] fresh_per_stage = true` with `parallel_arms` restores the former fresh arm per stage and per \
               goal: median 6.5 Fig. 7 goals against 7 (docs/fidelity.md)",
        setting: None,
    });
    for (record, setting, element) in [
        (r.cma, settings::CMA_PARALLEL_ARMS, "CMA-ES goals on that arm"),
        (r.gmm_evaluate, settings::EVALUATE_PARALLEL_ARMS, "GMM draws forwarded on that arm"),
    ] {
        let (run, agrees) = match record.and_then(|r| r.setting(setting)).and_then(Value::as_bool) {
            None => ("—".to_string(), None),
            Some(false) => ("one after another on the continuing arm".into(), Some(true)),
            Some(true) => ("in parallel, each on a fresh simulated arm".into(), Some(false)),
        };
        out.push(Entry {
            section: "§V",
            element,
            paper: "one after another on the robot",
            run,
            agrees,
            note: "`parallel_arms = true` runs them in parallel on independent simulated arms (faster, not the robot)",
            setting: Some(setting),
        });
    }
    out.push(Entry {
        section: "—",
        element: "safety layer",
        paper: "not described",
        run: if commands.is_pam() {
            "pressures clamped to [0, 0.4] MPa, a bounded step per command (via-points), the command rate".into()
        } else {
            format!(
                "commands clamped to [{}, {}] {}, a bounded step per command (via-points), the command rate",
                commands.range[0], commands.range[1], commands.unit
            )
        },
        agrees: None,
        note: "every command of every stage passes it; a larger posture change is split into via-points, each \
               logged and counted as robot time",
        setting: None,
    });
    out
}

pub fn markdown(entries: &[Entry]) -> String {
    let mut s = String::from(
        "\n## Fidelity ledger\n\nEvery element of the paper's experiment, the paper's value or rule beside this \
         run's (from its stage records), and where they differ, why; the measured effect of each departure over 20 \
         seeds is in `docs/fidelity.md`.\n\n| § | element | paper | this run | agrees | note |\n|---|---|---|---|---|---|\n",
    );
    let cell = |t: &str| t.replace('|', "\\|");
    for e in entries {
        let agrees = match e.agrees {
            Some(true) => "yes",
            Some(false) => "**no**",
            None => "—",
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {agrees} | {} |\n",
            e.section,
            cell(e.element),
            cell(e.paper),
            cell(&e.run),
            cell(e.note)
        ));
    }
    s
}
