//! The one table every stage that finds the arm's home writes the same way.

use crate::goal_space::{HOME, home};
use crate::{SchemaError, Table};

/// The one-row `goal-space/home`: the home command, and the pressures, hand position and
/// robot time observed there (every stage that finds the home writes it so).
pub fn home_table(q_home: Vec<f64>, q: Vec<f64>, x: [f64; 3], t: f64) -> Result<Table, SchemaError> {
    Table::new(
        &HOME,
        q_home.len(),
        vec![
            home::Q_HOME.with(q_home),
            home::Q.with(q),
            home::X.with(vec![x[0]]),
            home::Y.with(vec![x[1]]),
            home::Z.with(vec![x[2]]),
            home::T.with(vec![t]),
        ],
    )
}
