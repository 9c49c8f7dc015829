//! The model as the table `goal-babbling/model`: storing it and loading it back gives
//! bit-identical predictions.

use babble_schemas::goal_babbling::{MODEL, model};
use babble_schemas::{SchemaError, Table};
use thiserror::Error;

use crate::llm::{Llm, LlmParams};

#[derive(Debug, Error)]
pub enum ModelTableError {
    #[error(transparent)]
    Schema(#[from] SchemaError),
    #[error("the model table has no prototypes; rerun goal babbling")]
    Empty,
}

/// Rebuild g(x) from a model table.
pub fn load_model(table: &Table) -> Result<Llm, ModelTableError> {
    if table.rows() == 0 {
        return Err(ModelTableError::Empty);
    }
    let params = LlmParams {
        radius: table.get(model::RADIUS)?[0],
        width: table.get(model::WIDTH)?[0],
        rate: table.get(model::RATE)?[0],
    };
    let centres = table.points(model::CX, model::CY, model::CZ)?;
    let offsets = table.get(model::OFFSET)?.flat().to_vec();
    let jacobians = table.get(model::JACOBIAN)?.flat().to_vec();
    Ok(Llm::from_parts(params, table.width, centres, offsets, jacobians))
}

pub fn model_table(model: &Llm) -> Result<Table, SchemaError> {
    let k = model.len();
    let col = |i: usize| model.centres.iter().map(|c| c[i]).collect();
    Table::new(
        &MODEL,
        model.dim,
        vec![
            model::PROTOTYPE.with((0..k as u32).collect()),
            model::CX.with(col(0)),
            model::CY.with(col(1)),
            model::CZ.with(col(2)),
            model::OFFSET.with(model.offsets.clone()),
            model::JACOBIAN.with(model.jacobians.clone()),
            model::RADIUS.with(vec![model.params.radius; k]),
            model::WIDTH.with(vec![model.params.width; k]),
            model::RATE.with(vec![model.params.rate; k]),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_schemas::{Origin, read_table};

    #[test]
    fn a_stored_model_predicts_bit_identically() {
        let mut rng = babble_seeds::stream!(3, "model-test");
        let mut m = Llm::new(LlmParams { radius: 0.02, width: 0.04, rate: 1.0 }, [0.1, -0.2, -0.2], &[0.2; 24]);
        for _ in 0..2000 {
            let x = [
                0.1 + rand::RngExt::random_range(&mut rng, -0.1..0.1),
                -0.2,
                -0.2 + rand::RngExt::random_range(&mut rng, -0.1..0.1),
            ];
            let q: Vec<f64> = (0..24).map(|i| 0.2 + 0.1 * (x[0] * (i as f64 + 1.0)).sin()).collect();
            m.learn(x, &q, 0.5);
        }
        let dir = tempfile::tempdir().unwrap();
        Origin::new("goal-babbling", "goal-babbling", &()).write(dir.path(), &model_table(&m).unwrap()).unwrap();
        let loaded = load_model(&read_table(&dir.path().join("model.parquet"), &MODEL).unwrap().0).unwrap();
        assert_eq!(loaded, m);
        for i in 0..50 {
            let x = [0.05 + 0.003 * i as f64, -0.2, -0.25 + 0.002 * i as f64];
            let (a, b) = (m.predict(x), loaded.predict(x));
            assert!(a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()));
        }
    }
}
