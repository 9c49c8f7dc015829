#!/usr/bin/env bash
# Adding a stage kind takes the steps the README lists (between its kind-steps
# markers), no more: this takes exactly those steps for a throwaway offline kind
# `probe-kind` (it keeps the goals above a height), rebuilds, and runs it in a pipeline
# after goal-space: the kind runs, reports its own summary, and leaves goal-space
# cached; a paper run made before the edit stays cached in every stage, live ones too
# (a new contract file reruns nothing: stages' keys hold the fingerprints of the
# contracts they use, not the contract files). Then it checks that the kind without its
# `Summary` does not compile. Run by tests/run; it edits this checkout and restores it
# (also on failure or Ctrl-C), then rebuilds, unless BABBLE_NO_REBUILD=1 (tests/run's
# last step: the next cargo build restores the binary). BABBLE_UNEDITED_BIN names a
# babble built from this checkout as it is, which makes the runs before the edit.
#   tests/new_kind.sh
set -euo pipefail
cd "$(dirname "$0")/.."
babble="${CARGO_TARGET_DIR:-target}/release/babble"
work="$(mktemp -d)"
crate=stages/probe-kind
contracts=schemas/src/contracts
for f in Cargo.toml Cargo.lock runner/Cargo.toml "$contracts/mod.rs"; do
  mkdir -p "$work/saved/$(dirname "$f")"
  cp "$f" "$work/saved/$f"
done
restore() {
  for f in Cargo.toml Cargo.lock runner/Cargo.toml "$contracts/mod.rs"; do cp "$work/saved/$f" "$f"; done
  rm -rf "$crate" "$contracts/probe_kind.rs" "$work"
}
trap restore EXIT
fail() { printf 'new kind: %s\n' "$*" >&2; exit 1; }

# The README's steps, as a person reads them: four, each naming what it edits.
steps="$(sed -n '/<!-- kind-steps -->/,/<!-- \/kind-steps -->/p' README.md | grep -E '^[0-9]+\. ' || true)"
[ "$(printf '%s\n' "$steps" | grep -c .)" = 4 ] || fail "the README lists other than 4 steps: $steps"
for named in 'stages/NAME/' 'schemas/src/contracts/NAME.rs' '`Cargo.toml`' 'runner/Cargo.toml'; do
  printf '%s\n' "$steps" | grep -qF "$named" || fail "no README step names $named"
done

cat > "$work/pipeline.toml" <<'TOML'
seed = 7
[stages.goal-space]
n_postures = 300
[stages.probe-kind]
z_min = -100.0
TOML
sed '/^\[stages.probe-kind\]/,$d' "$work/pipeline.toml" > "$work/before.toml"
if [ -n "${BABBLE_UNEDITED_BIN:-}" ]; then
  unedited="$BABBLE_UNEDITED_BIN"
else
  cargo build --release --quiet --bin babble
  unedited="$work/babble-unedited"
  cp "$babble" "$unedited"
fi
"$unedited" run "$work/before.toml" --out "$work/run" --quiet
small=(--set goal-space.n_postures=400 --set goal-babbling.samples=2000 --set goal-babbling.eval_every=1000
  --set cma-babbling.n_goals=3 --set cma-babbling.trials=2 --set cma-babbling.max_generations=15
  --set gmm-fit.components_max=3 --set gmm-fit.draws=40)
paper_statuses() {
  "${1:-$babble}" run pipelines/paper.toml --out "$work/paper" "${small[@]}" --json |
    python3 -c 'import json,sys; print(" ".join(s["stage"] + "=" + s["status"] for s in json.load(sys.stdin)["stages"]))'
}
paper_statuses "$unedited" >/dev/null

# Step 1: the crate, its stage, its kind and its summary.
mkdir -p "$crate/src"
cat > "$crate/Cargo.toml" <<'TOML'
[package]
name = "babble-probe-kind"
description = "A throwaway stage kind tests/new_kind.sh adds"
version.workspace = true
edition.workspace = true
license.workspace = true

[dependencies]
babble-schemas.workspace = true
babble-stage.workspace = true
serde.workspace = true
TOML
cat > "$crate/src/lib.rs" <<'RS'
//! A throwaway kind: the goals above `z_min`.
use babble_schemas::goal_space::{GOALS, goals};
use babble_schemas::probe_kind::{HIGH, high};
use babble_schemas::summaries::Summary;
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    z_min: f64,
}

#[derive(Serialize, Deserialize)]
pub struct Kept {
    pub kept: usize,
}

impl Summary for Kept {
    const KIND: &'static str = "probe-kind";
}

pub struct ProbeKind(Config);

impl Kind for ProbeKind {
    const NAME: &'static str = "probe-kind";
    const LIVE: bool = false;
    type Config = Config;
    type Summary = Kept;
    fn new(c: Config) -> Result<Self, ConfigError> {
        if !c.z_min.is_finite() {
            return Err(ConfigError::key("z_min", "give a height in metres"));
        }
        Ok(ProbeKind(c))
    }
    fn config(&self) -> &Config {
        &self.0
    }
}

pub const KIND: StageKind = StageKind::of::<ProbeKind>();

impl Stage for ProbeKind {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&GOALS]
    }
    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&HIGH]
    }
    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let t = ctx.input(&GOALS)?;
        let z = t.get(goals::Z)?;
        let keep: Vec<f64> = z.iter().copied().filter(|&z| z >= self.0.z_min).collect();
        let kept = keep.len();
        let table = Table::new(&HIGH, 0, vec![high::Z.with(keep)])?;
        Ok(Outputs { tables: vec![table], summary: Kept { kept }.to_json() })
    }
}
RS
# Step 2: its contract file and module line.
cat > "$contracts/probe_kind.rs" <<'RS'
//! A contract only tests/new_kind.sh declares.
use crate::column::{Column, ColumnType::*, TableSchema};

pub const HIGH: TableSchema = TableSchema {
    name: "high",
    kind: "probe-kind",
    meaning: "Added by tests/new_kind.sh: the goals above a height.",
    columns: &[Column::new("z", F64, "m", "a goal's height")],
};

crate::columns!(HIGH => high { Z: F64 = "z" });
RS
sed -i 's/^pub mod study;$/pub mod probe_kind;\npub mod study;/' "$contracts/mod.rs"
grep -q '^pub mod probe_kind;$' "$contracts/mod.rs" || fail "no module line added"
# Step 3: the workspace dependency line.
sed -i 's|^babble-motor-babbling = { path = "stages/motor-babbling" }$|&\nbabble-probe-kind = { path = "stages/probe-kind" }|' Cargo.toml
grep -q '^babble-probe-kind = ' Cargo.toml || fail "no workspace line added"
# Step 4: the runner's dependency line.
sed -i 's|^babble-motor-babbling.workspace = true$|&\nbabble-probe-kind.workspace = true|' runner/Cargo.toml
grep -q '^babble-probe-kind.workspace = true$' runner/Cargo.toml || fail "no runner line added"

cargo build --release --quiet --bin babble
"$babble" run "$work/pipeline.toml" --out "$work/run" --json > "$work/report.json"
python3 - "$work/report.json" "$work/run" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
status = {s["stage"]: s["status"] for s in report["stages"]}
assert status == {"goal-space": "cached", "probe-kind": "ran"}, status
summary = json.load(open(sys.argv[2] + "/probe-kind/stage.json"))["summary"]
assert set(summary) == {"kept"} and summary["kept"] > 0, summary
print("new kind: probe-kind ran beside a cached goal-space, summary", summary)
PY
"$babble" pipelines >/dev/null
cached="repeatability=cached goal-space=cached goal-babbling=cached outlier-cut=cached cma-babbling=cached gmm-fit=cached gmm-evaluate=cached stiffness=cached figures=cached"
got="$(paper_statuses)"
[ "$got" = "$cached" ] || fail "with a contract and a kind added, the paper run reran: $got"
echo "new kind: with its contract added, every stage of a paper run stays cached"

# Without its summary the kind does not compile.
sed -i '/^    type Summary = Kept;$/d' "$crate/src/lib.rs"
if cargo build --release --quiet --bin babble 2> "$work/build.log"; then
  fail "a kind without its Summary compiled"
fi
grep -q 'Summary' "$work/build.log" || fail "the build failed for another reason: $(tail -5 "$work/build.log")"
echo "new kind: without its Summary it does not compile"
restore
trap - EXIT
if [ "${BABBLE_NO_REBUILD:-0}" = 1 ]; then
  echo "new kind: checkout restored (not rebuilt: BABBLE_NO_REBUILD=1)"
else
  cargo build --release --quiet --bin babble
  echo "new kind: checkout restored"
fi
