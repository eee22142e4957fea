//! The survival map of a robustness scan: one row per kind (and push phase), one cell per grid
//! value from easy to hard, green where the walker survived, red where it fell, the kind's
//! limit outlined.

use std::path::Path;

use plotters::prelude::*;

use super::RobustnessReport;
use crate::error::Error;

const SURVIVED: RGBColor = RGBColor(76, 175, 80);
const FELL: RGBColor = RGBColor(229, 57, 53);

/// Writes the map of `report` to `path` (PNG).
pub fn survival_map(path: &Path, report: &RobustnessReport) -> Result<(), Error> {
    let to_error = |message: String| Error::Plot {
        path: path.to_owned(),
        message,
    };
    let rows: usize = report.kinds.iter().map(|k| k.phases.len()).sum();
    let columns = report.kinds.iter().map(|k| k.grid.len()).max().unwrap_or(1).max(1);
    let (label_px, cell_w, cell_h, top) = (230i32, 46i32, 24i32, 50i32);
    let width = (label_px + cell_w * columns as i32 + 20) as u32;
    let height = (top + cell_h * rows.max(1) as i32 + 40) as u32;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let title = format!(
        "survival map ({} of {} runs survived; nominal: {})",
        report.cases.iter().skip(1).filter(|c| c.survived).count(),
        report.cases.len().saturating_sub(1),
        report.nominal.stop
    );
    root.draw(&Text::new(title, (10, 12), ("sans-serif", 18).into_font()))
        .map_err(|e| to_error(e.to_string()))?;
    let small = ("sans-serif", 12).into_font();
    let mut row = 0i32;
    for kind in &report.kinds {
        let level = kind.level();
        for (phase, survived) in kind.phases.iter().zip(&kind.survived) {
            let y = top + row * cell_h;
            let label = match phase {
                Some(p) => format!("{} ({}) at {:.0} %", kind.kind, kind.unit, 100.0 * p),
                None => format!("{} ({})", kind.kind, kind.unit),
            };
            root.draw(&Text::new(label, (8, y + 6), small.clone())).map_err(|e| to_error(e.to_string()))?;
            for (i, (&ok, &magnitude)) in survived.iter().zip(&kind.grid).enumerate() {
                let x = label_px + i as i32 * cell_w;
                let color = if ok { SURVIVED } else { FELL };
                root.draw(&Rectangle::new([(x + 1, y + 1), (x + cell_w - 1, y + cell_h - 1)], color.filled()))
                    .map_err(|e| to_error(e.to_string()))?;
                if i + 1 == level {
                    root.draw(&Rectangle::new([(x, y), (x + cell_w, y + cell_h)], BLACK.stroke_width(2)))
                        .map_err(|e| to_error(e.to_string()))?;
                }
                root.draw(&Text::new(format!("{magnitude}"), (x + 6, y + 6), small.clone()))
                    .map_err(|e| to_error(e.to_string()))?;
            }
            row += 1;
        }
    }
    let legend_y = top + rows as i32 * cell_h + 12;
    root.draw(&Text::new(
        "green: survived, red: not (a fall, or no progress past the disturbance); outlined: the kind's limit (the hardest value survived with every easier one)",
        (8, legend_y),
        small,
    ))
    .map_err(|e| to_error(e.to_string()))?;
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}
