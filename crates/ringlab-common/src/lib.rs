//! Pieces every ringlab crate shares: quantities with units at the input boundary, the keys
//! of model variants chosen by name, and writing results (atomic files, output folders, CSV
//! tables, the output-folder contract of the command line), and reading the files a user names with a size limit.

pub mod atomic;
pub mod folder;
pub mod input;
pub mod output;
pub mod units;
pub mod variant;

pub use output::{write_atomic, write_json, Cell, Existing, OutputDir, OutputError, Table};
pub use units::{dim, parse_in_unit, parse_quantity, parse_quantity_bare, Dim, Qty, UnitError};
pub use variant::{resolve_keys, AlreadyRegistered, KeyError, KeySpec, KeyValues, KeyValue, Named, Registry, UnknownName};
