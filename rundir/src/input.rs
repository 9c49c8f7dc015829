//! What a stage read, as its record and its tables' provenance name it.

use std::fmt;
use std::path::PathBuf;

/// One input of a stage: a table of another instance, a file outside the run (a
/// recording), or the arm state a live stage continued from. Stored as the keys of
/// `inputs` in a record and in `babble.inputs`: `instance/table`, `file:PATH`,
/// `arm:INSTANCE`.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum InputRef {
    Table {
        instance: String,
        table: String,
    },
    File(PathBuf),
    /// The end state of instance `producer`'s arm (`RUN/<producer>/arm_state.json`).
    ArmState {
        producer: String,
    },
}

impl InputRef {
    /// The key as stored.
    pub fn key(&self) -> String {
        self.to_string()
    }

    /// A stored key; None when it is none of the three shapes.
    pub fn parse(key: &str) -> Option<InputRef> {
        if let Some(path) = key.strip_prefix("file:") {
            return Some(InputRef::File(PathBuf::from(path)));
        }
        if let Some(producer) = key.strip_prefix("arm:") {
            return Some(InputRef::ArmState { producer: producer.to_string() });
        }
        let (instance, table) = key.split_once('/')?;
        (!instance.is_empty() && !table.is_empty())
            .then(|| InputRef::Table { instance: instance.to_string(), table: table.to_string() })
    }

    /// The instance this input comes from (none for a file).
    pub fn producer(&self) -> Option<&str> {
        match self {
            InputRef::Table { instance, .. } => Some(instance),
            InputRef::ArmState { producer } => Some(producer),
            InputRef::File(_) => None,
        }
    }
}

impl fmt::Display for InputRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputRef::Table { instance, table } => write!(f, "{instance}/{table}"),
            InputRef::File(path) => write!(f, "file:{}", path.display()),
            InputRef::ArmState { producer } => write!(f, "arm:{producer}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_three_shapes_parse_and_print_back() {
        for key in ["goal-babbling/model", "file:/data/run 1.mcap", "arm:outlier-cut", "gmm-fit-b/fits"] {
            assert_eq!(InputRef::parse(key).unwrap().key(), key);
        }
        assert_eq!(InputRef::parse("arm:goal-space").unwrap().producer(), Some("goal-space"));
        assert_eq!(InputRef::parse("file:x.bag").unwrap().producer(), None);
        for bad in ["model", "/model", "goal-babbling/", ""] {
            assert_eq!(InputRef::parse(bad), None, "{bad}");
        }
    }

    proptest! {
        #[test]
        fn any_table_key_round_trips(instance in "[a-z][a-z0-9-]{0,20}", table in "[a-z_]{1,20}") {
            let r = InputRef::Table { instance, table };
            prop_assert_eq!(InputRef::parse(&r.key()), Some(r));
        }
    }
}
