//! Stage `figures`: every paper figure from the run's tables, into the stage directory.

use babble_schemas::figures::{FIGURES, figures};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{Table, TableSchema, sha256_hex};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

use crate::{RunTables, inputs, render_all};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FiguresConfig {}

pub struct FiguresStage {
    pub config: FiguresConfig,
}

pub const KIND: StageKind = StageKind::of::<FiguresStage>();

impl Kind for FiguresStage {
    const NAME: &'static str = "figures";
    const LIVE: bool = false;
    type Summary = babble_schemas::summaries::Figures;
    type Config = FiguresConfig;

    fn new(config: FiguresConfig) -> Result<Self, ConfigError> {
        Ok(FiguresStage { config })
    }

    fn config(&self) -> &FiguresConfig {
        &self.config
    }
}

impl Stage for FiguresStage {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        Vec::new()
    }

    /// Every paper table the pipeline produces: a figure whose tables are absent is
    /// skipped (and listed in the summary), so a pipeline without CMA-ES still draws
    /// the goal-babbling figures.
    fn optional_inputs(&self) -> Vec<&'static TableSchema> {
        inputs()
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&FIGURES]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let mut tables = RunTables::default();
        for s in inputs() {
            if let Some(t) = ctx.optional_input(s) {
                // The writer's configuration (f*, the local radius) travels in the
                // file's provenance: the figures read it as `babble figures` does.
                let provenance = ctx.input_file(s).and_then(|(path, _)| babble_schemas::read_provenance(&path).ok());
                tables.insert(s, t.clone(), provenance);
            }
        }
        let dir = ctx.stage_dir();
        let (figures, skipped) =
            render_all(&tables, &dir).map_err(|e| StageError::Render { message: e.to_string() })?;
        let hash = |p: &std::path::Path| {
            std::fs::read(p)
                .map(|b| sha256_hex(&b))
                .map_err(|e| StageError::File { file: p.display().to_string(), message: e.to_string() })
        };
        let file = |p: &std::path::Path| p.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        let mut cols: [Vec<String>; 7] = Default::default();
        for f in &figures {
            cols[0].push(f.name.into());
            cols[1].push(f.paper.into());
            cols[2].push(f.title.into());
            cols[3].push(file(&f.png));
            cols[4].push(file(&f.svg));
            cols[5].push(hash(&f.png)?);
            cols[6].push(hash(&f.svg)?);
        }
        let [a, b, c, d, e, f, g] = cols;
        let table = Table::new(
            &FIGURES,
            0,
            vec![
                figures::FIGURE.with(a),
                figures::PAPER.with(b),
                figures::TITLE.with(c),
                figures::PNG.with(d),
                figures::SVG.with(e),
                figures::PNG_SHA256.with(f),
                figures::SVG_SHA256.with(g),
            ],
        )?;
        let summary = summaries::Figures {
            figures: figures.len(),
            skipped: skipped
                .iter()
                .map(|(n, why)| summaries::SkippedFigure { figure: n.to_string(), why: why.clone() })
                .collect(),
        }
        .to_json();
        Ok(Outputs { tables: vec![table], summary })
    }
}
