//! # babble-model: the learned inverse model g(x)
//!
//! One owner for the model that goal babbling learns and outlier cutting and CMA-ES
//! babbling use: the local linear map ([`llm`]), its table (`goal-babbling/model`,
//! [`table`]), and reaching with it on the arm, open loop or with the target-shifting
//! feedback controller of eq. 8 ([`feedback`]), and the summaries of its errors ([`errors`]).

pub mod errors;
pub mod evaluation;
pub mod feedback;
pub mod llm;
pub mod table;

pub use evaluation::Evaluation;
pub use feedback::{Feedback, Reach, feedback, feedback_from, reach};
pub use llm::{Llm, LlmParams, dist2};
pub use table::{ModelTableError, load_model, model_table};
