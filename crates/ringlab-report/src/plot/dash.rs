//! Line styles (solid, dashed, dotted, dash-dot), so that the series of an overlay stay
//! apart without colour (grey-scale print, colour-blind readers). See `docs/report.md`.
//!
//! plotters' SVG backend has no dash attribute, so a dashed polyline is drawn solid with a
//! sentinel opacity that [`svg_dasharray`] turns into `stroke-dasharray` afterwards: the
//! browser then draws true dashes along the whole line. Bitmaps have no such pass, so for
//! PNGs the polyline is cut into its dashes here ([`split`]).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::RGBAColor;

use super::frame::draw_err;
use super::style::Scale;
use super::PlotError;

/// How a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

const ORDER: [Dash; 4] = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];

impl Dash {
    /// The style of the `i`-th line of a chart (cycles through the four).
    pub fn nth(i: usize) -> Dash {
        ORDER[i % ORDER.len()]
    }

    /// On/off lengths in design pixels (empty = solid).
    pub fn pattern(self) -> &'static [f64] {
        match self {
            Dash::Solid => &[],
            Dash::Dashed => &[9.0, 5.0],
            Dash::Dotted => &[2.0, 4.0],
            Dash::DashDot => &[9.0, 4.0, 2.0, 4.0],
        }
    }

    /// The opacity that marks this style in the SVG text (never used by any other element).
    fn sentinel(self) -> Option<f64> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some(0.999_871),
            Dash::Dotted => Some(0.999_872),
            Dash::DashDot => Some(0.999_873),
        }
    }

    /// The stroke colour to draw with: opaque, or (SVG only) marked with the sentinel.
    pub fn color(self, c: RGBColor, raster: bool) -> RGBAColor {
        match (raster, self.sentinel()) {
            (false, Some(a)) => RGBAColor(c.0, c.1, c.2, a),
            _ => RGBAColor(c.0, c.1, c.2, 1.0),
        }
    }
}

/// Draw a polyline given in backend pixels on `root` with width `w` and style `d`.
pub fn draw_line<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    line: &[(i32, i32)],
    color: RGBColor,
    w: u32,
    d: Dash,
    sc: Scale,
    raster: bool,
) -> Result<(), PlotError> {
    let style = d.color(color, raster).stroke_width(w);
    if raster {
        let pattern: Vec<f64> = d.pattern().iter().map(|v| v * sc.0).collect();
        for piece in split(line, &pattern) {
            root.draw(&PathElement::new(piece, style)).map_err(draw_err)?;
        }
        Ok(())
    } else {
        root.draw(&PathElement::new(line.to_vec(), style)).map_err(draw_err)
    }
}

/// Replace the sentinel opacities by `stroke-dasharray` (lengths in SVG pixels).
pub fn svg_dasharray(svg: &str) -> String {
    let mut out = svg.to_string();
    for d in ORDER {
        if let Some(a) = d.sentinel() {
            let lengths: Vec<String> = d.pattern().iter().map(|v| format!("{v}")).collect();
            out = out.replace(&format!("opacity=\"{a}\""), &format!("opacity=\"1\" stroke-dasharray=\"{}\"", lengths.join(" ")));
        }
    }
    out
}

/// Cut a polyline in pixel coordinates into its dashes (`pattern` already in pixels); a
/// solid pattern returns the line itself. The pattern runs on across vertices, as in SVG.
pub fn split(line: &[(i32, i32)], pattern: &[f64]) -> Vec<Vec<(i32, i32)>> {
    if pattern.is_empty() || pattern.iter().sum::<f64>() <= 0.0 || line.len() < 2 {
        return vec![line.to_vec()];
    }
    let mut out = Vec::new();
    let (mut k, mut left, mut on) = (0usize, pattern[0], true);
    let mut cur: Vec<(f64, f64)> = vec![(f64::from(line[0].0), f64::from(line[0].1))];
    for w in line.windows(2) {
        let (p, q) = ((f64::from(w[0].0), f64::from(w[0].1)), (f64::from(w[1].0), f64::from(w[1].1)));
        let len = (q.0 - p.0).hypot(q.1 - p.1);
        let mut t = 0.0;
        while len - t > left {
            t += left;
            let at = (p.0 + (q.0 - p.0) * t / len, p.1 + (q.1 - p.1) * t / len);
            if on {
                cur.push(at);
                out.push(std::mem::take(&mut cur));
            } else {
                cur = vec![at];
            }
            on = !on;
            k = (k + 1) % pattern.len();
            left = pattern[k];
        }
        left -= len - t;
        if on {
            cur.push(q);
        }
    }
    if on && cur.len() > 1 {
        out.push(cur);
    }
    out.into_iter()
        .map(|d| d.into_iter().map(|(x, y)| (x.round() as i32, y.round() as i32)).collect::<Vec<_>>())
        .filter(|d: &Vec<(i32, i32)>| d.len() > 1)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_follow_the_pattern() {
        let d = split(&[(0, 0), (30, 0)], &[10.0, 5.0]);
        assert_eq!(d, vec![vec![(0, 0), (10, 0)], vec![(15, 0), (25, 0)]]);
        // solid: the line itself
        assert_eq!(split(&[(0, 0), (3, 4)], &[]), vec![vec![(0, 0), (3, 4)]]);
        // across a corner the dash goes on
        let c = split(&[(0, 0), (6, 0), (6, 6)], &[10.0, 5.0]);
        assert_eq!(c[0], vec![(0, 0), (6, 0), (6, 4)]);
    }

    #[test]
    fn sentinels_become_dasharrays() {
        let c = Dash::DashDot.color(RGBColor(1, 2, 3), false);
        let svg = format!("<polyline opacity=\"{}\" stroke=\"#010203\"/>", c.3);
        assert_eq!(svg_dasharray(&svg), "<polyline opacity=\"1\" stroke-dasharray=\"9 4 2 4\" stroke=\"#010203\"/>");
        assert_eq!(Dash::Dashed.color(RGBColor(1, 2, 3), true).3, 1.0);
        let styles: std::collections::HashSet<_> = (0..4).map(Dash::nth).collect();
        assert_eq!(styles.len(), 4);
    }
}
