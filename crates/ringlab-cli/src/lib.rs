//! The `ringlab` command-line program as a library: argument definitions, the commands, and
//! every writer and plot of the study folders. The binary (`main.rs`) only calls
//! [`app::main`]; tests and other front ends reuse the commands and writers from here.
//!
//! Layout:
//! - [`app`]: the subcommand list, parsing and how errors reach the user;
//! - [`flags`]: how every quantity, list and choice on the command line is read;
//! - [`commands`]: one module per subcommand (its arguments and how it runs);
//! - [`writers`]: the files of each study folder (CSV, JSON, VTK);
//! - [`plots`]: the figures of each study (through `ringlab-report`);
//! - [`uncertain`]: `ringlab uncertain`, Latin-hypercube bands of the running-in schedule;
//! - [`doe`]: the `ringlab doe` command set and the files of a study folder;
//! - [`summary_table`]: what a study prints without `--json` (tables per variant, row);
//! - [`files`], [`input`]: reading what the user names (size-limited), presets and configs;
//! - [`stdout`]: printing that fails with an error instead of a panic;
//! - [`out_folder`]: the numbered default output folder of a study;
//! - [`runs`]: reading a finished `ringlab run` folder back (plots, `ringlab compare`).

pub mod app;
pub mod calibrate;
pub mod commands;
pub mod doe;
pub mod error;
pub mod files;
pub mod flags;
pub mod input;
pub mod out_folder;
pub mod plots;
pub mod resume;
pub mod runs;
pub mod runout;
pub mod stdout;
pub mod summary_table;
pub mod uncertain;
pub mod write;
pub mod writers;

pub use error::CliError;
