//! Grouped bar charts (components of variation, main effects, per-variant totals).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{finite_bounds, fmt_sig3 as value_label, Axis};
use super::frame::{self, draw_err, font, plot_dims, text_width, y_label_area};
use super::legend::{self, Entry, Sample};
use super::style::{series_color, Scale, AXIS, FONT_TICK};
use super::{Bars, PlotError};

/// Share of a category's width taken by its bars (the rest separates categories).
const GROUP_W: f64 = 0.8;
/// Above this many bars the value labels would collide; leave them out.
const MAX_VALUE_LABELS: usize = 32;

/// Shorten a category name to `max` backend pixels.
fn fit(label: &str, max: i32, sc: Scale) -> Result<String, PlotError> {
    if text_width(label, FONT_TICK, sc)? <= max {
        return Ok(label.to_string());
    }
    let chars: Vec<char> = label.chars().collect();
    for n in (1..chars.len()).rev() {
        let s: String = chars[..n].iter().collect::<String>() + "…";
        if text_width(&s, FONT_TICK, sc)? <= max {
            return Ok(s);
        }
    }
    Ok(String::new())
}

pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, b: &Bars, sc: Scale) -> Result<(), PlotError> {
    let nc = b.categories.len();
    for (name, v) in &b.groups {
        if v.len() != nc {
            return Err(PlotError::InvalidData {
                title: b.title.clone(),
                what: format!("group `{name}` has {} values but there are {nc} categories", v.len()),
            });
        }
    }
    let ng = b.groups.len();
    let values = || b.groups.iter().flat_map(|(_, v)| v.iter().copied());
    let bounds = finite_bounds(values());
    let (lo, hi) = bounds.map_or((0.0, 1.0), |(a, z)| (a.min(0.0), z.max(0.0)));
    let span = if hi > lo { hi - lo } else { 1.0 };
    // bars start at zero: pad only away from it (room for the value labels)
    let y0 = if lo < 0.0 { lo - 0.1 * span } else { 0.0 };
    let y1 = if hi > 0.0 || lo >= 0.0 { hi.max(0.0) + 0.1 * span } else { 0.0 };

    let entries: Vec<Entry> = if ng > 1 || b.groups.iter().any(|(n, _)| !n.trim().is_empty()) {
        b.groups.iter().enumerate().map(|(g, (n, _))| Entry { label: n.clone(), color: series_color(g), sample: Sample::Box }).collect()
    } else {
        Vec::new()
    };
    let area = frame::title_area(root, &b.title, sc)?;
    let legend_w = legend::panel_width(&entries, sc)?;
    let w = area.dim_in_pixel().0 as i32;
    let (plot_area, side) = if legend_w > 0.0 {
        let (a, s) = area.split_horizontally(w - sc.px(legend_w));
        (a, Some(s))
    } else {
        (area, None)
    };
    let ya0 = Axis::new(y0, y1, false, 6, false);
    let (pw, ph) = plot_dims(&plot_area, y_label_area(&ya0, sc)?, sc);
    let ya = Axis::new(y0, y1, false, ((ph / sc.0) / 55.0).clamp(2.0, 10.0) as usize, false);
    let xa = Axis::new(-0.5, nc.max(1) as f64 - 0.5, false, 1, false);
    let chart = frame::build(&plot_area, &xa, &ya, "", &b.y_label, false, sc)?;

    let bw = GROUP_W / ng.max(1) as f64;
    let label_values = nc * ng <= MAX_VALUE_LABELS;
    for (g, (_, vals)) in b.groups.iter().enumerate() {
        let color = series_color(g);
        for (c, v) in vals.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            let xl = c as f64 - 0.5 * GROUP_W + g as f64 * bw;
            let (xa0, xa1) = (xl + 0.06 * bw, xl + 0.94 * bw);
            let vc = v.clamp(ya.lo, ya.hi);
            chart.plotting_area().draw(&Rectangle::new([(xa0, vc), (xa1, 0.0)], color.filled())).map_err(draw_err)?;
            if label_values {
                let (px, py) = chart.backend_coord(&(0.5 * (xa0 + xa1), vc));
                let (vpos, dy) = if *v >= 0.0 { (VPos::Bottom, -sc.px(3.0)) } else { (VPos::Top, sc.px(3.0)) };
                let style = font(FONT_TICK - 2.0, sc).pos(Pos::new(HPos::Center, vpos));
                root.draw(&Text::new(value_label(*v), (px, py + dy), style)).map_err(draw_err)?;
            }
        }
    }
    if ya.lo < 0.0 {
        chart
            .plotting_area()
            .draw(&PathElement::new(vec![(xa.lo, 0.0), (xa.hi, 0.0)], AXIS.stroke_width(sc.stroke(1.0))))
            .map_err(draw_err)?;
    }
    // category names under the axis, shortened to their slot
    let slot = (pw / nc.max(1) as f64) as i32 - sc.px(4.0);
    for (c, name) in b.categories.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(c as f64, ya.lo));
        let style = font(FONT_TICK, sc).pos(Pos::new(HPos::Center, VPos::Top));
        root.draw(&Text::new(fit(name, slot, sc)?, (px, py + sc.px(8.0)), style)).map_err(draw_err)?;
    }
    if bounds.is_none() {
        frame::note(&chart, &xa, &ya, "no finite data", sc)?;
    }
    frame::border(&chart, &xa, &ya, sc)?;
    if let Some(side) = side {
        let rows = chart.plotting_area().get_pixel_range().1;
        legend::draw(root, &entries, (side.get_pixel_range().0.start, rows.start), rows.end - rows.start, sc, false)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_labels_have_three_significant_digits() {
        assert_eq!(value_label(12.345), "12.3");
        assert_eq!(value_label(0.012345), "0.0123");
        assert_eq!(value_label(1234.5), "1230");
        assert_eq!(value_label(-2.0), "-2.00");
        assert_eq!(value_label(1.5e-7), "1.50e-7");
    }
}
