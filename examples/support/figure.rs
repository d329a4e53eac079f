//! Figures of the examples: plotters with a system TrueType font for the axis labels (Debian's
//! fonts-dejavu-core, which scripts/setup installs), as "sans-serif".

use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::error::Error;
use std::path::Path;

const FONT_FILES: [&str; 2] =
    ["/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"];

/// Registers the first font file found as "sans-serif".
pub fn register_system_font() -> Result<(), Box<dyn Error>> {
    let bytes = FONT_FILES.iter().find_map(|path| std::fs::read(path).ok()).ok_or_else(|| {
        format!("no font for the figures' labels: none of {FONT_FILES:?} (Debian: apt-get install fonts-dejavu-core)")
    })?;
    // plotters keeps registered fonts for the whole program.
    register_font("sans-serif", FontStyle::Normal, Box::leak(bytes.into_boxed_slice()))
        .map_err(|_| "the font file is not a TrueType font")?;
    Ok(())
}

/// One curve of a panel: points, colour, legend (empty: none), and whether to join the points
/// and mark them.
pub struct Curve<'a> {
    pub points: Vec<(f64, f64)>,
    pub colour: RGBColor,
    pub label: &'a str,
    pub lines: bool,
    pub markers: bool,
}

/// One panel of stacked panels sharing nothing but the figure.
pub struct Panel<'a> {
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub curves: Vec<Curve<'a>>,
}

fn extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = 0.05 * (hi - lo).max(f64::MIN_POSITIVE);
    (lo - pad, hi + pad)
}

/// Draws the panels one above the other into a PNG.
pub fn draw(path: &Path, title: &str, panels: &[Panel]) -> Result<(), Box<dyn Error>> {
    let root = BitMapBackend::new(path, (1000, 380 * panels.len() as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
        let all = || panel.curves.iter().flat_map(|c| c.points.iter());
        let (x_range, y_range) = (extent(all().map(|p| p.0)), extent(all().map(|p| p.1)));
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)?;
        chart.configure_mesh().x_desc(panel.x_label).y_desc(panel.y_label).label_style(("sans-serif", 15)).draw()?;
        for curve in panel.curves.iter().filter(|c| !c.points.is_empty()) {
            let colour = curve.colour;
            let line = if curve.lines { curve.points.clone() } else { Vec::new() };
            let series = chart.draw_series(LineSeries::new(line, colour.stroke_width(2)))?;
            if !curve.label.is_empty() {
                series
                    .label(curve.label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
            }
            if curve.markers {
                chart.draw_series(curve.points.iter().map(|&p| Circle::new(p, 5, colour.filled())))?;
            }
        }
        if panel.curves.iter().any(|c| !c.label.is_empty()) {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .draw()?;
        }
    }
    root.present()?;
    Ok(())
}
