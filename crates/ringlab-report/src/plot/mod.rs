//! The plotting layer every study uses: line/point charts, heat maps with contours, grouped
//! bars and triangle-mesh maps, rendered to SVG (always) and PNG (on request) with an
//! embedded font, deterministic to the byte. See `docs/report.md` for the guide.

mod axis;
mod bars;
mod chart;
mod colorbar;
mod contour;
mod dash;
mod decimate;
mod font;
mod frame;
mod heatmap;
mod legend;
mod meta;
mod render;
mod style;
mod trimap;

pub use meta::{read_svg_meta, SvgMeta};
pub use render::{render_png, render_svg, write_figure, PNG_SCALE};
pub use style::PALETTE;


/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    /// A polyline; NaN/inf values break the line.
    Line,
    /// Markers only (measured data).
    Points,
    /// A polyline with a marker at every point.
    LinePoints,
    /// A staircase: y[i] holds from x[i] to x[i+1] (schedules of rpm, load, time).
    Step,
}

/// One curve of a [`Chart`]. The label goes into the legend; an empty label keeps the
/// series out of the legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub kind: SeriesKind,
    /// Optional ± error (one standard deviation) per point, drawn as vertical bars; NaN
    /// draws none at that point.
    pub err: Option<Vec<f64>>,
}

impl Series {
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, kind: SeriesKind) -> Self {
        Series { label: label.into(), x, y, kind, err: None }
    }
    pub fn line(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self::new(label, x, y, SeriesKind::Line)
    }
    pub fn points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self::new(label, x, y, SeriesKind::Points)
    }
    pub fn line_points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self::new(label, x, y, SeriesKind::LinePoints)
    }
    /// The same series with ± error bars (one value per point).
    pub fn with_err(mut self, err: Vec<f64>) -> Self {
        self.err = Some(err);
        self
    }
    pub fn step(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self::new(label, x, y, SeriesKind::Step)
    }
    /// A closed curve in polar form, as x = r cos θ, y = r sin θ (θ in degrees, from the
    /// x axis, counter-clockwise): bore and ring shapes, light gaps. Use with
    /// [`Chart::equal_aspect`]. The first point is repeated at the end to close the curve.
    pub fn polar(label: impl Into<String>, theta_deg: &[f64], r: &[f64]) -> Self {
        let n = theta_deg.len().min(r.len());
        let mut x: Vec<f64> = (0..n).map(|k| r[k] * theta_deg[k].to_radians().cos()).collect();
        let mut y: Vec<f64> = (0..n).map(|k| r[k] * theta_deg[k].to_radians().sin()).collect();
        if n > 1 {
            x.push(x[0]);
            y.push(y[0]);
        }
        let mut s = Self::line(label, x, y);
        if theta_deg.len() != r.len() {
            // keep the mismatch visible: rendering reports it as LengthMismatch
            s.y.push(f64::NAN);
        }
        s
    }
}

/// An x–y chart with any number of series. Axis labels should carry the unit
/// (`"crank angle (deg)"`, `"h_min (µm)"`). Ranges are in data units; `None` = automatic
/// (x tight to the data, y with 5 % headroom). On a log axis values ≤ 0 are skipped.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    pub title: String,
    pub caption: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub log_x: bool,
    pub log_y: bool,
    /// One unit in x is as long on screen as one unit in y (profiles, polar plots in x–y).
    pub equal_aspect: bool,
    /// Rows of text under the x axis, one value per x position (the operating point of
    /// each step of a schedule: rpm, throttle). Empty = none.
    pub strip: Vec<StripRow>,
    /// x ticks on whole numbers only (schedule steps).
    pub whole_x: bool,
}

/// One row of a [`Chart`]'s strip: a label (with unit) and a text at each x position.
/// A text that would overlap its left neighbour is left out, so dense axes stay legible.
#[derive(Debug, Clone, PartialEq)]
pub struct StripRow {
    pub label: String,
    pub x: Vec<f64>,
    pub text: Vec<String>,
}

impl StripRow {
    pub fn new(label: impl Into<String>, x: Vec<f64>, text: Vec<String>) -> Self {
        StripRow { label: label.into(), x, text }
    }
}

impl Chart {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Chart {
            title: title.into(),
            caption: String::new(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            log_x: false,
            log_y: false,
            equal_aspect: false,
            strip: Vec::new(),
            whole_x: false,
        }
    }
    /// Ticks of the x axis on whole numbers only (schedule steps, counts).
    pub fn whole_x(mut self) -> Self {
        self.whole_x = true;
        self
    }
    /// Add a row of text under the x axis (see [`StripRow`]).
    pub fn strip_row(mut self, r: StripRow) -> Self {
        self.strip.push(r);
        self
    }
    pub fn series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    pub fn caption(mut self, c: impl Into<String>) -> Self {
        self.caption = c.into();
        self
    }
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }
    pub fn log_x(mut self) -> Self {
        self.log_x = true;
        self
    }
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }
}

/// A colour map of z over a rectilinear grid, with optional contour lines and an overlay
/// of design points (DoE response surfaces).
#[derive(Debug, Clone, PartialEq)]
pub struct Heatmap {
    pub title: String,
    pub caption: String,
    pub x_label: String,
    pub y_label: String,
    pub z_label: String,
    /// Strictly increasing cell centres.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Row-major: `z[j * nx + i]` is the value at `(x[i], y[j])`. NaN cells are grey.
    pub z: Vec<f64>,
    /// Number of contour lines (evenly spaced inside the z range), 0 = none.
    pub contours: usize,
    /// Points drawn over the map (design points, measurements).
    pub points: Vec<(f64, f64)>,
}

impl Heatmap {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        z_label: impl Into<String>,
        x: Vec<f64>,
        y: Vec<f64>,
        z: Vec<f64>,
    ) -> Self {
        Heatmap {
            title: title.into(),
            caption: String::new(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            z_label: z_label.into(),
            x,
            y,
            z,
            contours: 0,
            points: Vec::new(),
        }
    }
    pub fn caption(mut self, c: impl Into<String>) -> Self {
        self.caption = c.into();
        self
    }
    pub fn contours(mut self, n: usize) -> Self {
        self.contours = n;
        self
    }
    pub fn points(mut self, p: Vec<(f64, f64)>) -> Self {
        self.points = p;
        self
    }
}

/// Grouped bars: one group of bars per category, one colour per group
/// (`groups[g].1[c]` is the bar of group g in category c).
#[derive(Debug, Clone, PartialEq)]
pub struct Bars {
    pub title: String,
    pub caption: String,
    pub y_label: String,
    pub categories: Vec<String>,
    pub groups: Vec<(String, Vec<f64>)>,
}

impl Bars {
    pub fn new(title: impl Into<String>, y_label: impl Into<String>, categories: Vec<String>) -> Self {
        Bars { title: title.into(), caption: String::new(), y_label: y_label.into(), categories, groups: Vec::new() }
    }
    pub fn group(mut self, name: impl Into<String>, values: Vec<f64>) -> Self {
        self.groups.push((name.into(), values));
        self
    }
    pub fn caption(mut self, c: impl Into<String>) -> Self {
        self.caption = c.into();
        self
    }
}

/// A scalar field on a triangle mesh (stress maps of a ring cross-section), drawn with
/// equal aspect and linear interpolation inside each triangle.
#[derive(Debug, Clone, PartialEq)]
pub struct TriMap {
    pub title: String,
    pub caption: String,
    pub x_label: String,
    pub y_label: String,
    pub value_label: String,
    pub nodes: Vec<[f64; 2]>,
    pub triangles: Vec<[usize; 3]>,
    /// One value per node.
    pub values: Vec<f64>,
}

impl TriMap {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        value_label: impl Into<String>,
        nodes: Vec<[f64; 2]>,
        triangles: Vec<[usize; 3]>,
        values: Vec<f64>,
    ) -> Self {
        TriMap {
            title: title.into(),
            caption: String::new(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            value_label: value_label.into(),
            nodes,
            triangles,
            values,
        }
    }
    pub fn caption(mut self, c: impl Into<String>) -> Self {
        self.caption = c.into();
        self
    }
}

/// Any figure.
#[derive(Debug, Clone, PartialEq)]
pub enum Figure {
    Chart(Chart),
    Heatmap(Heatmap),
    Bars(Bars),
    TriMap(TriMap),
}

impl Figure {
    pub fn title(&self) -> &str {
        match self {
            Figure::Chart(c) => &c.title,
            Figure::Heatmap(h) => &h.title,
            Figure::Bars(b) => &b.title,
            Figure::TriMap(t) => &t.title,
        }
    }
    pub fn caption(&self) -> &str {
        match self {
            Figure::Chart(c) => &c.caption,
            Figure::Heatmap(h) => &h.caption,
            Figure::Bars(b) => &b.caption,
            Figure::TriMap(t) => &t.caption,
        }
    }
    /// Canvas size in SVG pixels.
    pub fn size(&self) -> (u32, u32) {
        match self {
            Figure::Chart(c) => (800, 500 + (chart::STRIP_ROW * c.strip.len() as f64).round() as u32),
            Figure::Heatmap(_) => (800, 560),
            Figure::Bars(_) => (800, 480),
            Figure::TriMap(_) => (800, 560),
        }
    }
}

impl From<Chart> for Figure {
    fn from(c: Chart) -> Self {
        Figure::Chart(c)
    }
}
impl From<Heatmap> for Figure {
    fn from(h: Heatmap) -> Self {
        Figure::Heatmap(h)
    }
}
impl From<Bars> for Figure {
    fn from(b: Bars) -> Self {
        Figure::Bars(b)
    }
}
impl From<TriMap> for Figure {
    fn from(t: TriMap) -> Self {
        Figure::TriMap(t)
    }
}

/// What can go wrong when drawing or writing a figure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("plot `{title}`: series `{series}` has {x} x values but {y} y values")]
    LengthMismatch { title: String, series: String, x: usize, y: usize },
    #[error("plot `{title}`: {axis} range = ({lo}, {hi}): {why}")]
    InvalidRange { title: String, axis: &'static str, lo: f64, hi: f64, why: &'static str },
    #[error("plot `{title}`: {what}")]
    InvalidData { title: String, what: String },
    #[error("figure file stem `{0}` is not allowed: use a plain file name without extension or path separators")]
    BadStem(String),
    #[error("font: {0}")]
    Font(String),
    #[error("drawing failed: {0}")]
    Draw(String),
    #[error("PNG encoding failed: {0}")]
    Png(String),
    #[error(transparent)]
    Output(#[from] ringlab_common::OutputError),
}
