//! Rendering a [`Figure`] to SVG text or PNG bytes, and writing both into an output folder.

use std::path::PathBuf;

use plotters::coord::Shift;
use plotters::prelude::*;
use ringlab_common::OutputDir;

use super::font::ensure_font;
use super::frame::draw_err;
use super::meta::insert_meta;
use super::style::Scale;
use super::{bars, chart, heatmap, trimap, Figure, PlotError};

/// PNGs are drawn at this multiple of the SVG size, so they stay sharp in a README.
pub const PNG_SCALE: f64 = 2.0;

fn draw_any<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure, sc: Scale, raster: bool) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(draw_err)?;
    match fig {
        Figure::Chart(c) => chart::draw(root, c, sc, raster),
        Figure::Heatmap(h) => heatmap::draw(root, h, sc),
        Figure::Bars(b) => bars::draw(root, b, sc),
        Figure::TriMap(t) => trimap::draw(root, t, sc, raster),
    }
}

/// The figure as a standalone SVG document (title and caption in `<title>`/`<desc>`).
/// Same figure, same bytes.
pub fn render_svg(fig: &Figure) -> Result<String, PlotError> {
    ensure_font()?;
    let size = fig.size();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_any(&root, fig, Scale(1.0), false)?;
        root.present().map_err(draw_err)?;
    }
    // Without anti-aliasing on their edges, neighbouring cells tile without the hair-line
    // seams a browser shows between them when it scales the figure. The mesh triangles are
    // the only polygons of a triangle map; in a heat map the rectangles are the cells, the
    // colour-bar strips and frames, all axis-aligned.
    match fig {
        Figure::TriMap(_) => svg = svg.replace("<polygon ", "<polygon shape-rendering=\"crispEdges\" "),
        Figure::Heatmap(_) => svg = svg.replace("<rect ", "<rect shape-rendering=\"crispEdges\" "),
        Figure::Chart(_) => svg = super::dash::svg_dasharray(&svg),
        _ => {}
    }
    Ok(insert_meta(&svg, fig.title(), fig.caption()))
}

/// The figure as PNG bytes, [`PNG_SCALE`] times the SVG size; title and caption are stored
/// as iTXt chunks. Deterministic (no time stamp chunk).
pub fn render_png(fig: &Figure) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let (w, h) = fig.size();
    let (w, h) = ((f64::from(w) * PNG_SCALE) as u32, (f64::from(h) * PNG_SCALE) as u32);
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw_any(&root, fig, Scale(PNG_SCALE), true)?;
        root.present().map_err(draw_err)?;
    }
    let mut bytes = Vec::new();
    {
        let png_err = |e: png::EncodingError| PlotError::Png(e.to_string());
        let mut enc = png::Encoder::new(&mut bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Default);
        if !fig.title().is_empty() {
            enc.add_itxt_chunk("Title".into(), fig.title().into()).map_err(png_err)?;
        }
        if !fig.caption().is_empty() {
            enc.add_itxt_chunk("Description".into(), fig.caption().into()).map_err(png_err)?;
        }
        let mut writer = enc.write_header().map_err(png_err)?;
        writer.write_image_data(&rgb).map_err(png_err)?;
        writer.finish().map_err(png_err)?;
    }
    Ok(bytes)
}

fn check_stem(stem: &str) -> Result<(), PlotError> {
    let ok = !stem.is_empty()
        && !stem.starts_with('.')
        && stem.chars().all(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | '.'))
        && !stem.ends_with(".svg")
        && !stem.ends_with(".png");
    if ok {
        Ok(())
    } else {
        Err(PlotError::BadStem(stem.to_string()))
    }
}

/// Write `<stem>.svg` (always) and `<stem>.png` (when `png`) into `out`, atomically.
/// The caption is stored inside the SVG, where the HTML report reads it. Returns the
/// written paths (SVG first).
pub fn write_figure(out: &OutputDir, stem: &str, fig: &Figure, png: bool) -> Result<Vec<PathBuf>, PlotError> {
    check_stem(stem)?;
    let svg = render_svg(fig)?;
    let mut paths = vec![out.write_bytes(&format!("{stem}.svg"), svg.as_bytes())?];
    if png {
        let bytes = render_png(fig)?;
        paths.push(out.write_bytes(&format!("{stem}.png"), &bytes)?);
    }
    Ok(paths)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stems_are_plain_file_names() {
        for good in ["film", "h_min-ring1", "torque.variant_a"] {
            assert!(check_stem(good).is_ok(), "{good}");
        }
        for bad in ["", "../x", "a/b", ".hidden", "x.svg", "a b"] {
            assert!(check_stem(bad).is_err(), "{bad}");
        }
    }
}
