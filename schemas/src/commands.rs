//! What a table's command columns hold: the arm's command unit and range.
//!
//! A posture is in the arm's command unit: MPa in [0, 0.4] on every PAM arm (the
//! contracts' unit and range), a muscle model's excitation in [0, 1] on a MuJoCo arm.
//! A contract's command columns are those it declares in MPa over the PAM range
//! ([`crate::Column::is_command`]); a table holds the [`Commands`] of the arm its run
//! drove, checks those columns against their range when it is stamped
//! ([`crate::Table::on_arm`]), written and read, and carries them in its metadata
//! (`babble.commands`, written only when they are not the PAM arm's, so every PAM
//! table keeps its bytes).

use serde::{Deserialize, Serialize};

/// The metadata key of a table's [`Commands`] (JSON), absent on a PAM arm's tables.
pub const COMMANDS_KEY: &str = "babble.commands";

/// The unit and range of an arm's commands.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Commands {
    pub unit: String,
    pub range: [f64; 2],
}

impl Commands {
    /// The PAM arm's: MPa in [0, 0.4], what the contracts state.
    pub fn pam() -> Self {
        Commands { unit: "MPa".into(), range: [0.0, PAM_MAX] }
    }

    pub fn is_pam(&self) -> bool {
        *self == Self::pam()
    }

    /// A contract's unit on this arm: the contracts state commands in MPa (`MPa`, `MPa²`,
    /// `m/MPa`, `MPa/m`), and on another arm each `MPa` is its command unit, so the
    /// field metadata pyarrow, polars and DuckDB show says `activation`, not `MPa`. A PAM
    /// arm's units are the contract's, so every PAM table keeps its bytes.
    pub fn unit_of<'a>(&self, contract: &'a str) -> std::borrow::Cow<'a, str> {
        if self.is_pam() || !contract.contains("MPa") {
            return contract.into();
        }
        contract.replace("MPa", &self.unit).into()
    }

    /// A finite, increasing range and a unit of some letters.
    pub fn valid(&self) -> bool {
        self.range.iter().all(|v| v.is_finite()) && self.range[0] < self.range[1] && !self.unit.trim().is_empty()
    }
}

impl Default for Commands {
    fn default() -> Self {
        Self::pam()
    }
}

/// The PAM regulators' highest pressure (MPa), the contracts' command range's top.
pub const PAM_MAX: f64 = 0.4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_command_unit_follows_the_arm_and_a_pam_arm_keeps_the_contracts() {
        let muscle = Commands { unit: "activation".into(), range: [0.0, 1.0] };
        for (contract, on_muscle) in [
            ("MPa", "activation"),
            ("MPa²", "activation²"),
            ("m/MPa", "m/activation"),
            ("MPa/m", "activation/m"),
            ("m", "m"),
            ("", ""),
        ] {
            assert_eq!(muscle.unit_of(contract), on_muscle);
            assert_eq!(Commands::pam().unit_of(contract), contract);
        }
    }
}
