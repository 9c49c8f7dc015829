//! The pipelines shipped in `pipelines/`, built into the binary: an installed babble
//! (the pip wheel, docs/python.md) has no clone to read them from, so `babble run paper`
//! finds the text here. A path still names a file, and a file wins over a shipped name.

use std::path::{Path, PathBuf};

use crate::RunError;

/// One shipped pipeline: its name (the file's stem) and its text as in the repository.
#[derive(Debug)]
pub struct Shipped {
    pub name: &'static str,
    pub text: &'static str,
}

macro_rules! shipped {
    ($($name:literal),* $(,)?) => {
        &[$(Shipped { name: $name, text: include_str!(concat!("../../pipelines/", $name, ".toml")) }),*]
    };
}

/// Every file in `pipelines/` (a test keeps the two the same), in the order `babble
/// pipelines` lists them: the paper first, then what goes beyond it, then the arm's.
pub const SHIPPED: &[Shipped] = shipped!(
    "paper",
    "paper-sections-3-4",
    "active",
    "active-random-goals",
    "motor-babbling",
    "calibrate",
    "twin",
    "from-recording",
    "live-smoke",
    "myoarm",
    "calibrate-myoarm",
);

impl Shipped {
    /// The pipeline by its name.
    pub fn find(name: &str) -> Option<&'static Shipped> {
        SHIPPED.iter().find(|s| s.name == name)
    }

    /// The leading comment's first sentence: what the pipeline is for.
    pub fn summary(&self) -> String {
        let mut joined = String::new();
        for line in self.text.lines().map_while(|l| l.strip_prefix('#')).map(str::trim) {
            if line.is_empty() {
                break;
            }
            if !joined.is_empty() {
                joined.push(' ');
            }
            joined.push_str(line);
            // A colon at a line's end introduces a list or a command: the sentence is over.
            if line.ends_with(':') {
                break;
            }
        }
        let end = joined.find(". ").map_or(joined.len(), |i| i + 1);
        joined[..end].trim_end_matches([':', ' ']).to_string()
    }
}

/// A pipeline as named on the command line: a file, or a shipped pipeline.
#[derive(Debug, Clone)]
pub enum PipelineSource {
    File(PathBuf),
    Shipped(&'static Shipped),
}

impl PipelineSource {
    /// `arg` names a file when one exists there; otherwise a bare name (no `/`, no
    /// `.toml`) names a shipped pipeline. Anything else is a file that is not there.
    pub fn resolve(arg: &Path) -> Result<PipelineSource, RunError> {
        if arg.exists() {
            return Ok(PipelineSource::File(arg.to_path_buf()));
        }
        let name = arg.to_str().unwrap_or_default();
        if let Some(s) = Shipped::find(name) {
            return Ok(PipelineSource::Shipped(s));
        }
        let names: Vec<&str> = SHIPPED.iter().map(|s| s.name).collect();
        Err(RunError::Pipeline(format!(
            "{}: no such pipeline file, and no shipped pipeline of that name; give a path, or one of {} \
             (`babble pipelines` lists them)",
            arg.display(),
            names.join(", ")
        )))
    }

    /// The text, read now for a file.
    pub fn text(&self) -> Result<String, RunError> {
        match self {
            PipelineSource::File(path) => babble_files::read_text(path, babble_files::TEXT_LIMIT, "pipeline file")
                .map_err(|e| RunError::Pipeline(e.to_string())),
            PipelineSource::Shipped(s) => Ok(s.text.to_string()),
        }
    }

    /// How errors name it: the path, or the name marked as shipped.
    pub fn origin(&self) -> String {
        match self {
            PipelineSource::File(path) => path.display().to_string(),
            PipelineSource::Shipped(s) => format!("{} (shipped pipeline)", s.name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_file_in_pipelines_is_shipped_once_and_parses() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../pipelines");
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .filter_map(|e| e.file_name().to_str()?.strip_suffix(".toml").map(str::to_string))
            .collect();
        files.sort();
        let mut names: Vec<String> = SHIPPED.iter().map(|s| s.name.to_string()).collect();
        names.sort();
        assert_eq!(names, files, "SHIPPED and pipelines/ differ");
        for s in SHIPPED {
            assert_eq!(s.text, std::fs::read_to_string(dir.join(format!("{}.toml", s.name))).unwrap());
            assert!(!s.summary().is_empty() && !s.summary().contains('#'), "{}: {:?}", s.name, s.summary());
            // A recording's path is given on the command line.
            let sets: Vec<String> =
                if s.text.contains("[stages.ingest]") { vec!["ingest.recording=\"a.mcap\"".into()] } else { vec![] };
            crate::Pipeline::parse(s.text, s.name, &sets).unwrap_or_else(|e| panic!("{}: {e}", s.name));
        }
    }

    #[test]
    fn a_file_wins_over_a_shipped_name_and_an_unknown_name_lists_the_shipped() {
        let dir = tempfile::tempdir().unwrap();
        let own = dir.path().join("paper");
        std::fs::write(&own, "seed = 1\n").unwrap();
        assert!(matches!(PipelineSource::resolve(&own).unwrap(), PipelineSource::File(_)));
        let shipped = PipelineSource::resolve(Path::new("paper")).unwrap();
        assert_eq!(shipped.origin(), "paper (shipped pipeline)");
        assert!(shipped.text().unwrap().contains("[stages.goal-babbling]"));
        let err = PipelineSource::resolve(Path::new("papr")).unwrap_err().to_string();
        assert!(err.contains("papr: no such pipeline file") && err.contains("paper, paper-sections-3-4"), "{err}");
        let err = PipelineSource::resolve(Path::new("pipelines/nowhere.toml")).unwrap_err().to_string();
        assert!(err.starts_with("pipelines/nowhere.toml: no such pipeline file"), "{err}");
    }

    #[test]
    fn the_summary_is_the_first_sentence_of_the_leading_comment() {
        let s = Shipped { name: "x", text: "# Control for X: a thing. More here.\n# Run: babble run x\nseed = 1\n" };
        assert_eq!(s.summary(), "Control for X: a thing.");
        let s = Shipped { name: "x", text: "# A short run over ROS 1, for\n# rehearsing:\n#   babble run\nseed = 1\n" };
        assert_eq!(s.summary(), "A short run over ROS 1, for rehearsing");
    }
}
