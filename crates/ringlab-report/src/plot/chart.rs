//! x–y charts: lines, markers, staircases; legends; lin/log axes; equal aspect.

use std::collections::HashSet;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::dash::{self, Dash};
use super::axis::{auto_range, equalize, finite_bounds, to_plot, user_range, Axis};
use super::decimate;
use super::frame::{self, draw_err, is_angle_label, plot_dims, y_label_area};
use super::legend::{self, Entry, Marker, Sample};
use super::style::{series_color, Scale, PALETTE};
use super::{Chart, PlotError, Series, SeriesKind};

/// Points of a series in plot space; `None` where a value cannot be shown (gap).
fn plot_points(s: &Series, log_x: bool, log_y: bool) -> Vec<Option<(f64, f64)>> {
    let map = |x: f64, y: f64| Some((to_plot(x, log_x)?, to_plot(y, log_y)?));
    let n = s.x.len();
    if s.kind == SeriesKind::Step {
        let mut out = Vec::with_capacity(2 * n);
        for i in 0..n {
            out.push(map(s.x[i], s.y[i]));
            if i + 1 < n {
                out.push(map(s.x[i + 1], s.y[i]));
            }
        }
        out
    } else {
        s.x.iter().zip(&s.y).map(|(x, y)| map(*x, *y)).collect()
    }
}

type Pt = (f64, f64);
/// (x_lo, x_hi, y_lo, y_hi)
type Bounds = (f64, f64, f64, f64);

/// Liang–Barsky: the part of segment p→q inside the box, and whether each end was cut.
fn clip(p: Pt, q: Pt, b: Bounds) -> Option<(Pt, Pt, bool, bool)> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (pk, qk) in [(-dx, p.0 - b.0), (dx, b.1 - p.0), (-dy, p.1 - b.2), (dy, b.3 - p.1)] {
        if pk == 0.0 {
            if qk < 0.0 {
                return None;
            }
        } else {
            let r = qk / pk;
            if pk < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (p.0 + t * dx, p.1 + t * dy);
    Some((at(t0), at(t1), t0 > 0.0, t1 < 1.0))
}

/// Split a polyline into the runs that lie inside the box (gaps at None and at the border).
fn clipped_runs(pts: &[Option<(f64, f64)>], b: (f64, f64, f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for w in pts.windows(2) {
        match (w[0], w[1]) {
            (Some(p), Some(q)) => match clip(p, q, b) {
                Some((a, e, cut_start, cut_end)) => {
                    if cur.is_empty() || cut_start {
                        if cur.len() > 1 {
                            runs.push(std::mem::take(&mut cur));
                        }
                        cur.clear();
                        cur.push(a);
                    }
                    cur.push(e);
                    if cut_end {
                        runs.push(std::mem::take(&mut cur));
                    }
                }
                None => {
                    if cur.len() > 1 {
                        runs.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                }
            },
            _ => {
                if cur.len() > 1 {
                    runs.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() > 1 {
        runs.push(cur);
    }
    runs
}

/// Points with no finite neighbour on either side.
fn isolated(pts: &[Option<(f64, f64)>]) -> Vec<(f64, f64)> {
    let n = pts.len();
    (0..n)
        .filter_map(|k| {
            let p = pts[k]?;
            let before = k > 0 && pts[k - 1].is_some();
            let after = k + 1 < n && pts[k + 1].is_some();
            (!before && !after).then_some(p)
        })
        .collect()
}

fn has_line(k: SeriesKind) -> bool {
    matches!(k, SeriesKind::Line | SeriesKind::LinePoints | SeriesKind::Step)
}

/// Suffixes that mark measured data belonging to a simulated series of the same name.
const MEASURED_SUFFIXES: [&str; 3] = [" (measured)", " measured", " (test)"];

/// Colour of every series: by position, except that "X (measured)" (or "X measured",
/// "X (test)") takes the colour of an earlier series labelled "X", so a simulation and its
/// measurement read as a pair.
fn colours(c: &Chart) -> Vec<RGBColor> {
    let mut out: Vec<RGBColor> = Vec::with_capacity(c.series.len());
    for (i, s) in c.series.iter().enumerate() {
        let lower = s.label.to_lowercase();
        let partner = MEASURED_SUFFIXES
            .iter()
            .find_map(|suf| lower.strip_suffix(suf))
            .and_then(|base| c.series[..i].iter().position(|t| t.label.to_lowercase() == base.trim_end()));
        out.push(partner.map_or(series_color(i), |j| out[j]));
    }
    out
}

/// Line style of the `k`-th line of a chart: the four styles cycle faster than the eight
/// colours, and after a full round of colours the style shifts by one, so no two of the
/// first 32 lines share both colour and style.
fn nth_dash(k: usize) -> Dash {
    Dash::nth(k + k / PALETTE.len())
}

/// Legend entries, marker shapes and line styles, in series order.
fn styles(c: &Chart, colors: &[RGBColor]) -> (Vec<Entry>, Vec<Option<Marker>>, Vec<Dash>) {
    let mut entries = Vec::new();
    let mut shapes = Vec::new();
    let mut dashes = Vec::new();
    let (mut markers, mut lines) = (0, 0);
    for (i, s) in c.series.iter().enumerate() {
        let dash = if has_line(s.kind) {
            lines += 1;
            nth_dash(lines - 1)
        } else {
            Dash::Solid
        };
        dashes.push(dash);
        let shape = match s.kind {
            SeriesKind::Points | SeriesKind::LinePoints => {
                markers += 1;
                Some(Marker::nth(markers - 1))
            }
            _ => None,
        };
        shapes.push(shape);
        if s.label.trim().is_empty() {
            continue;
        }
        let sample = match (s.kind, shape) {
            (SeriesKind::Points, Some(shape)) => Sample::Marker { shape, filled: false },
            (SeriesKind::LinePoints, Some(shape)) => Sample::LineMarker { shape, dash },
            _ => Sample::Line { dash },
        };
        entries.push(Entry { label: s.label.clone(), color: colors[i], sample });
    }
    (entries, shapes, dashes)
}

/// Vertical ± error bars with short caps, clipped to the plot box.
fn error_bars<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, frame::Coord>,
    s: &Series,
    c: &Chart,
    (xa, ya): (&Axis, &Axis),
    color: RGBColor,
    sc: Scale,
) -> Result<(), PlotError> {
    let Some(err) = &s.err else { return Ok(()) };
    let style = color.stroke_width(sc.stroke(1.2));
    let cap = sc.px(4.0);
    for ((x, y), e) in s.x.iter().zip(&s.y).zip(err) {
        if !e.is_finite() || *e <= 0.0 {
            continue;
        }
        let (Some(px), Some(lo), Some(hi)) = (to_plot(*x, c.log_x), to_plot(y - e, c.log_y), to_plot(y + e, c.log_y)) else { continue };
        if !xa.contains(px) {
            continue;
        }
        let (lo, hi) = (lo.max(ya.lo), hi.min(ya.hi));
        if lo >= hi {
            continue;
        }
        let a = chart.backend_coord(&(px, lo));
        let b = chart.backend_coord(&(px, hi));
        root.draw(&PathElement::new(vec![a, b], style)).map_err(draw_err)?;
        for end in [a, b] {
            root.draw(&PathElement::new(vec![(end.0 - cap, end.1), (end.0 + cap, end.1)], style)).map_err(draw_err)?;
        }
    }
    Ok(())
}

/// Height of one strip row in design pixels.
pub const STRIP_ROW: f64 = 22.0;
const FONT_STRIP: f64 = 13.0;

/// The strip rows under the x axis, in the band `band` (backend pixel rows) of `root`.
fn draw_strip<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, frame::Coord>,
    c: &Chart,
    xa: &Axis,
    band_top: i32,
    sc: Scale,
) -> Result<(), PlotError> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    for (k, row) in c.strip.iter().enumerate() {
        let yc = band_top + sc.px(STRIP_ROW * (k as f64 + 0.5));
        // row labels at the figure's left edge, clear of the first value under the axis
        let label = frame::font(FONT_STRIP, sc).pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(row.label.clone(), (sc.px(8.0), yc), label)).map_err(draw_err)?;
        let style = frame::font(FONT_STRIP, sc).pos(Pos::new(HPos::Center, VPos::Center));
        let mut right_edge = sc.px(8.0) + frame::text_width(&row.label, FONT_STRIP, sc)?;
        for (x, t) in row.x.iter().zip(&row.text) {
            let Some(px) = to_plot(*x, c.log_x) else { continue };
            if !xa.contains(px) || t.is_empty() {
                continue;
            }
            let at = chart.backend_coord(&(px, xa.lo)).0;
            let w = frame::text_width(t, FONT_STRIP, sc)?;
            if at - w / 2 <= right_edge + sc.px(3.0) {
                continue;
            }
            right_edge = at + w / 2;
            root.draw(&Text::new(t.clone(), (at, yc), style.clone())).map_err(draw_err)?;
        }
    }
    Ok(())
}

pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Chart, sc: Scale, raster: bool) -> Result<(), PlotError> {
    for s in &c.series {
        if s.x.len() != s.y.len() {
            return Err(PlotError::LengthMismatch { title: c.title.clone(), series: s.label.clone(), x: s.x.len(), y: s.y.len() });
        }
        if let Some(e) = &s.err {
            if e.len() != s.y.len() {
                return Err(PlotError::InvalidData { title: c.title.clone(), what: format!("series `{}` has {} y values but {} error values", s.label, s.y.len(), e.len()) });
            }
        }
    }
    let pts: Vec<_> = c.series.iter().map(|s| plot_points(s, c.log_x, c.log_y)).collect();
    let all = || pts.iter().flatten().flatten();
    let only_points = !c.series.is_empty() && c.series.iter().all(|s| s.kind == SeriesKind::Points);
    let x0 = match c.x_range {
        Some(r) => user_range(&c.title, "x", r, c.log_x)?,
        None => auto_range(finite_bounds(all().map(|p| p.0)), if only_points { 0.04 } else { 0.0 }, c.log_x),
    };
    let y0 = match c.y_range {
        Some(r) => user_range(&c.title, "y", r, c.log_y)?,
        None => {
            // error bars are part of the data: the automatic range shows them whole
            let bars = c.series.iter().filter_map(|s| s.err.as_ref().map(|e| (s, e))).flat_map(|(s, e)| {
                s.y.iter().zip(e).filter(|(_, e)| e.is_finite() && **e > 0.0).flat_map(|(y, e)| [y - e, y + e]).filter_map(|v| to_plot(v, c.log_y))
            });
            auto_range(finite_bounds(all().map(|p| p.1).chain(bars)), 0.05, c.log_y)
        }
    };

    let colors = colours(c);
    let (entries, shapes, dashes) = styles(c, &colors);
    let area = frame::title_area(root, &c.title, sc)?;
    // the strip takes a band at the bottom, under the x axis title
    let strip_h = sc.px(STRIP_ROW * c.strip.len() as f64);
    let (area, strip_top) = if strip_h > 0 {
        let h = area.dim_in_pixel().1 as i32;
        let top = area.get_base_pixel().1 + h - strip_h;
        (area.split_vertically(h - strip_h).0, Some(top))
    } else {
        (area, None)
    };
    let legend_w = legend::panel_width(&entries, sc)?;
    let (plot_area, side) = if legend_w > 0.0 {
        let w = area.dim_in_pixel().0 as i32;
        let (a, b) = area.split_horizontally(w - sc.px(legend_w));
        (a, Some(b))
    } else {
        (area, None)
    };

    // room left of the plot for the strip's row labels, clear of the values of the first x
    let widths = c.strip.iter().map(|r| frame::text_width(&r.label, FONT_STRIP, sc)).collect::<Result<Vec<i32>, PlotError>>()?;
    let plot_area = match widths.into_iter().max() {
        Some(w) => {
            let extra = (w + sc.px(26.0) - sc.px(56.0)).max(0);
            if extra > 0 {
                plot_area.split_horizontally(extra).1
            } else {
                plot_area
            }
        }
        None => plot_area,
    };
    let angle_x = !c.log_x && is_angle_label(&c.x_label);
    let angle_y = !c.log_y && is_angle_label(&c.y_label);
    // about one tick per 90 px in x (70 px on angle axes, so 0…720° gets its 90° ticks), 55 px in y
    let x_px = if angle_x { 70.0 } else { 90.0 };
    let targets = |w: f64, h: f64| (((w / sc.0) / x_px).clamp(2.0, 10.0) as usize, ((h / sc.0) / 55.0).clamp(2.0, 10.0) as usize);
    let axes = |xr: (f64, f64), yr: (f64, f64)| -> Result<(Axis, Axis), PlotError> {
        // ticks depend on the plot size, which depends on the y tick labels: settle in two passes
        let mut ya = Axis::new(yr.0, yr.1, c.log_y, 6, angle_y);
        let (w, h) = plot_dims(&plot_area, y_label_area(&ya, sc)?, sc);
        let (nx, ny) = targets(w, h);
        ya = Axis::new(yr.0, yr.1, c.log_y, ny, angle_y);
        let mut xa = Axis::new(xr.0, xr.1, c.log_x, nx, angle_x);
        if c.x_range.is_none() && !c.equal_aspect {
            xa = xa.snapped(0.02, nx, angle_x);
        }
        if c.whole_x {
            xa = xa.whole();
        }
        Ok((xa, ya))
    };
    let (mut xa, mut ya) = axes(x0, y0)?;
    if c.equal_aspect {
        for _ in 0..2 {
            let (w, h) = plot_dims(&plot_area, y_label_area(&ya, sc)?, sc);
            let (xr, yr) = equalize(x0, y0, w, h);
            (xa, ya) = axes(xr, yr)?;
        }
        (xa, ya) = Axis::same_step(&xa, &ya);
    }

    let chart = frame::build(&plot_area, &xa, &ya, &c.x_label, &c.y_label, true, sc)?;
    let bx = (xa.lo, xa.hi, ya.lo, ya.hi);
    for (i, s) in c.series.iter().enumerate() {
        let color = colors[i];
        if has_line(s.kind) {
            let width = chart.plotting_area().dim_in_pixel().0 as i32;
            for run in clipped_runs(&pts[i], bx) {
                let run = decimate::thin(run, width, |p| chart.backend_coord(&p));
                let px: Vec<(i32, i32)> = run.iter().map(|p| chart.backend_coord(p)).collect();
                dash::draw_line(root, &px, color, sc.stroke(2.0), dashes[i], sc, raster)?;
            }
        }
        error_bars(root, &chart, s, c, (&xa, &ya), color, sc)?;
        if has_line(s.kind) && shapes[i].is_none() {
            // a finite point between two gaps has no line to be part of: show it as a dot
            for p in isolated(&pts[i]) {
                if xa.contains(p.0) && ya.contains(p.1) {
                    root.draw(&Circle::new(chart.backend_coord(&p), sc.px(2.0), color.filled())).map_err(draw_err)?;
                }
            }
        }
        if let Some(shape) = shapes[i] {
            let filled = s.kind == SeriesKind::LinePoints;
            let r = sc.px(if filled { 3.0 } else { 4.0 });
            // a marker on a pixel that already has one draws nothing new
            let mut seen = HashSet::new();
            for p in s.x.iter().zip(&s.y).filter_map(|(x, y)| Some((to_plot(*x, c.log_x)?, to_plot(*y, c.log_y)?))) {
                let at = chart.backend_coord(&p);
                if xa.contains(p.0) && ya.contains(p.1) && seen.insert(at) {
                    legend::marker(root, shape, at, r, color, filled, sc)?;
                }
            }
        }
    }
    if all().next().is_none() {
        frame::note(&chart, &xa, &ya, "no finite data", sc)?;
    }
    frame::border(&chart, &xa, &ya, sc)?;
    if let Some(top) = strip_top {
        draw_strip(root, &chart, c, &xa, top, sc)?;
    }
    if let Some(side) = side {
        let rows = chart.plotting_area().get_pixel_range().1;
        let x0 = side.get_pixel_range().0.start;
        legend::draw(root, &entries, (x0, rows.start), rows.end - rows.start, sc, raster)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_at_the_border_and_at_gaps() {
        let b = (0.0, 10.0, 0.0, 10.0);
        let pts = vec![Some((1.0, 1.0)), Some((5.0, 5.0)), Some((5.0, 20.0)), Some((6.0, 5.0)), None, Some((7.0, 1.0)), Some((8.0, 2.0))];
        let runs = clipped_runs(&pts, b);
        assert_eq!(runs.len(), 3);
        assert_eq!(runs[0], vec![(1.0, 1.0), (5.0, 5.0), (5.0, 10.0)]);
        assert_eq!(runs[1].last(), Some(&(6.0, 5.0)));
        assert!((runs[1][0].1 - 10.0).abs() < 1e-12);
        assert_eq!(runs[2], vec![(7.0, 1.0), (8.0, 2.0)]);
        // entirely outside: nothing
        assert!(clipped_runs(&[Some((20.0, 0.0)), Some((30.0, 1.0))], b).is_empty());
    }

    #[test]
    fn measured_series_take_the_colour_of_their_simulation() {
        let e = || (vec![0.0], vec![0.0]);
        let c = Chart::new("t", "x", "y")
            .series(Series::line("coated", e().0, e().1))
            .series(Series::line("uncoated", e().0, e().1))
            .series(Series::points("uncoated (measured)", e().0, e().1))
            .series(Series::points("Coated measured", e().0, e().1))
            .series(Series::points("other (measured)", e().0, e().1));
        let k = colours(&c);
        assert_eq!(k[2], k[1]);
        assert_eq!(k[3], k[0]);
        assert_eq!(k[4], series_color(4), "no partner: its own colour");
        assert_ne!(k[0], k[1]);
    }

    #[test]
    fn isolated_points_are_found() {
        let p = vec![Some((0.0, 1.0)), None, Some((2.0, 2.0)), Some((3.0, 3.0)), None, Some((5.0, 5.0))];
        assert_eq!(isolated(&p), vec![(0.0, 1.0), (5.0, 5.0)]);
    }

    #[test]
    fn step_series_holds_the_value_until_the_next_x() {
        let s = Series::step("", vec![0.0, 1.0, 3.0], vec![5.0, 6.0, 7.0]);
        let p: Vec<_> = plot_points(&s, false, false).into_iter().flatten().collect();
        assert_eq!(p, vec![(0.0, 5.0), (1.0, 5.0), (1.0, 6.0), (3.0, 6.0), (3.0, 7.0)]);
    }

    #[test]
    fn log_axes_drop_non_positive_values() {
        let s = Series::line("", vec![1.0, 10.0, 100.0], vec![1.0, -1.0, 0.0]);
        let p = plot_points(&s, true, true);
        assert_eq!(p[0], Some((0.0, 0.0)));
        assert_eq!(p[1], None);
        assert_eq!(p[2], None);
    }
}
