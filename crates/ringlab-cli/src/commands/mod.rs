//! One module per subcommand: its arguments and how it calls the study.

pub mod chamfer;
pub mod compare;
pub mod conform;
pub mod cycle;
pub mod doe;
pub mod dyno;
pub mod film;
pub mod grr;
pub mod metrology;
pub mod preset;
pub mod report;
pub mod rotation;
pub mod rough;
pub mod rough_rows;
pub mod run;
pub mod scratch;

use serde_json::{Map, Value};

/// A study's typed summary as the JSON object `summary.json` holds.
pub fn summary_map<T: serde::Serialize>(summary: &T) -> Map<String, Value> {
    match ringlab_core::study::to_json(summary) {
        Value::Object(m) => m,
        other => Map::from_iter([("result".to_string(), other)]),
    }
}
