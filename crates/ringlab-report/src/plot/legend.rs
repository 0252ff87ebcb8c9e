//! Markers and the legend. Both are drawn on the root area in backend pixels, so they work
//! the same inside the plot (markers at data points) and in the legend panel beside it.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::dash::{self, Dash};
use super::frame::{draw_err, font, text_width};
use super::style::{Scale, FONT_LEGEND};
use super::PlotError;

/// Marker shapes, cycled over the point series so that overlays stay apart in grey print.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
}

impl Marker {
    pub fn nth(i: usize) -> Marker {
        [Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond][i % 4]
    }
}

/// Draw one marker centred at backend pixel `(x, y)` with radius `r` (pixels).
pub fn marker<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    shape: Marker,
    (x, y): (i32, i32),
    r: i32,
    color: RGBColor,
    filled: bool,
    sc: Scale,
) -> Result<(), PlotError> {
    let style = if filled { color.filled() } else { color.stroke_width(sc.stroke(1.5)) };
    let poly = |pts: Vec<(i32, i32)>| -> Result<(), PlotError> {
        if filled {
            root.draw(&Polygon::new(pts, style)).map_err(draw_err)
        } else {
            let mut closed = pts.clone();
            closed.push(pts[0]);
            root.draw(&PathElement::new(closed, style)).map_err(draw_err)
        }
    };
    match shape {
        Marker::Circle => root.draw(&Circle::new((x, y), r, style)).map_err(draw_err),
        Marker::Square => {
            let h = (f64::from(r) * 0.85).round() as i32;
            root.draw(&Rectangle::new([(x - h, y - h), (x + h, y + h)], style)).map_err(draw_err)
        }
        Marker::Triangle => {
            let h = (f64::from(r) * 1.15).round() as i32;
            poly(vec![(x, y - h), (x + h, y + h * 3 / 4), (x - h, y + h * 3 / 4)])
        }
        Marker::Diamond => {
            let h = (f64::from(r) * 1.2).round() as i32;
            poly(vec![(x, y - h), (x + h, y), (x, y + h), (x - h, y)])
        }
    }
}

/// How a legend entry's sample looks.
#[derive(Debug, Clone, Copy)]
pub enum Sample {
    Line { dash: Dash },
    Marker { shape: Marker, filled: bool },
    LineMarker { shape: Marker, dash: Dash },
    Box,
}

#[derive(Debug, Clone)]
pub struct Entry {
    pub label: String,
    pub color: RGBColor,
    pub sample: Sample,
}

// wide enough to show a whole dash-dot period
const SAMPLE_W: f64 = 34.0;
const GAP: f64 = 8.0;
const ROW: f64 = 22.0;
const MIN_ROW: f64 = 15.0;
/// Longest legend label in design pixels; longer labels are shortened with "…".
const MAX_TEXT: f64 = 210.0;

/// Shorten `label` so it fits in MAX_TEXT.
fn fit(label: &str, sc: Scale) -> Result<String, PlotError> {
    let max = sc.px(MAX_TEXT);
    if text_width(label, FONT_LEGEND, sc)? <= max {
        return Ok(label.to_string());
    }
    let chars: Vec<char> = label.chars().collect();
    let mut n = chars.len();
    while n > 1 {
        n -= 1;
        let s: String = chars[..n].iter().collect::<String>() + "…";
        if text_width(&s, FONT_LEGEND, sc)? <= max {
            return Ok(s);
        }
    }
    Ok("…".into())
}

/// Width of the legend panel in design pixels (0 when there is nothing to show).
pub fn panel_width(entries: &[Entry], sc: Scale) -> Result<f64, PlotError> {
    if entries.is_empty() {
        return Ok(0.0);
    }
    let mut widest = 0;
    for e in entries {
        widest = widest.max(text_width(&fit(&e.label, sc)?, FONT_LEGEND, sc)?);
    }
    Ok(f64::from(widest) / sc.0 + SAMPLE_W + 3.0 * GAP + 6.0)
}

/// Draw the legend rows from backend pixel `(x0, y0)` downwards within `height` pixels.
/// Many entries get tighter rows; those that still do not fit are summed up as "+ N more".
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    (x0, y0): (i32, i32),
    height: i32,
    sc: Scale,
    raster: bool,
) -> Result<(), PlotError> {
    let avail = f64::from(height) / sc.0;
    let row_d = (avail / entries.len().max(1) as f64).clamp(MIN_ROW, ROW);
    let row = sc.px(row_d);
    let size = if row_d < 18.0 { FONT_LEGEND - 2.0 } else { FONT_LEGEND };
    let fits = ((avail / row_d).floor() as usize).max(1);
    let (shown, hidden) = if entries.len() > fits { (fits - 1, entries.len() - (fits - 1)) } else { (entries.len(), 0) };
    if hidden > 0 {
        let yc = y0 + row / 2 + row * shown as i32;
        let style = font(size, sc).pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(format!("+ {hidden} more"), (x0 + sc.px(GAP), yc), style)).map_err(draw_err)?;
    }
    for (k, e) in entries.iter().take(shown).enumerate() {
        let yc = y0 + row / 2 + row * k as i32;
        let xs = x0 + sc.px(GAP);
        let xe = xs + sc.px(SAMPLE_W);
        let lw = sc.stroke(2.0);
        let line = |d: Dash| -> Result<(), PlotError> { dash::draw_line(root, &[(xs, yc), (xe, yc)], e.color, lw, d, sc, raster) };
        let mid = ((xs + xe) / 2, yc);
        match e.sample {
            Sample::Line { dash } => line(dash)?,
            Sample::Marker { shape, filled } => marker(root, shape, mid, sc.px(4.0), e.color, filled, sc)?,
            Sample::LineMarker { shape, dash } => {
                line(dash)?;
                marker(root, shape, mid, sc.px(4.0), e.color, true, sc)?;
            }
            Sample::Box => {
                let h = sc.px(6.0);
                root.draw(&Rectangle::new([(xs + sc.px(6.0), yc - h), (xe - sc.px(6.0), yc + h)], e.color.filled()))
                    .map_err(draw_err)?;
            }
        }
        let style = font(size, sc).pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(fit(&e.label, sc)?, (xe + sc.px(GAP), yc), style)).map_err(draw_err)?;
    }
    Ok(())
}
