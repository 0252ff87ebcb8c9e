//! Plots (SVG/PNG, embedded font) and the self-contained HTML report.
//!
//! * [`plot`]: the one plotting layer every study uses ([`Chart`], [`Heatmap`], [`Bars`],
//!   [`TriMap`] → [`render_svg`], [`render_png`], [`write_figure`]).
//!
//! * [`report`]: [`build_report`] writes one self-contained `report.html` for a results
//!   folder and its sub-folders.
//!
//! Guide: `docs/report.md`.

pub mod plot;

pub use plot::{
    read_svg_meta, render_png, render_svg, write_figure, Bars, Chart, Figure, Heatmap, PlotError, Series, SeriesKind, StripRow, SvgMeta,
    TriMap, PALETTE, PNG_SCALE,
};
pub mod report;

pub use report::{build_report, render_report, ReportError, ReportOptions, ResultsTable};
