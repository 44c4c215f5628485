//! Bar charts.

use crate::axis::Axis;
use crate::format::value_label;
use crate::frame::{self, Ctx, TICK_PT};
use crate::layout::log_range;
use crate::render::{colour, font, px, render_png, Area, INK};
use crate::{Chart, PlotError};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Draws one bar per `(label, value)` and writes the chart to `path` as a
/// 1200 × 800 PNG.
///
/// Bars are coloured in order like line-chart series, the value is printed
/// above each bar (below it for negative values) and the labels are centred
/// under the bars, shrunk or wrapped onto two lines when they are long. On a
/// log axis, bars with non-positive values are left out but their value is
/// still printed.
pub fn bar_chart(path: &Path, chart: &Chart, bars: &[(String, f64)]) -> Result<(), PlotError> {
    let values = || bars.iter().map(|b| b.1).filter(|v| v.is_finite());
    let y = if chart.log_y {
        let (lo, hi) = log_range(values(), 0.03);
        // Head room for the value labels: about a tenth of the height.
        Axis::log(lo, hi * (hi / lo).powf(0.1))
    } else {
        let lo = values().fold(0.0f64, f64::min);
        let hi = values().fold(0.0f64, f64::max);
        let (lo, hi) = if lo == hi { (0.0, 1.0) } else { (lo, hi) };
        let room = 0.12 * (hi - lo);
        Axis::linear(
            if lo < 0.0 { lo - room } else { 0.0 },
            if hi > 0.0 { hi + room } else { 0.0 },
        )
    };
    render_png(path, |root| draw(root, chart, bars, y))
}

fn draw(root: &Area, chart: &Chart, bars: &[(String, f64)], y: Axis) -> Result<(), PlotError> {
    let n = bars.len().max(1);
    let slot = f64::from(frame::plot_width(root, &y)?) / n as f64;
    let labels = fit_labels(root, bars, (0.92 * slot) as i32)?;
    let line_h = px(labels.size * 1.25);
    let x_area = px(14.0) + line_h * labels.lines as i32 + px(40.0);
    let mut ctx = frame::build(root, chart, Axis::categories(n), y.clone(), x_area, false)?;

    let base = if y.accepts(0.0) { 0.0 } else { y.lo() };
    let half = 0.36;
    for (i, (_, v)) in bars.iter().enumerate() {
        let xc = i as f64;
        let drawable = y.accepts(*v);
        if drawable {
            let rect = [(xc - half, base), (xc + half, *v)];
            ctx.draw_series(std::iter::once(Rectangle::new(rect, colour(i).filled())))?;
        }
        let (at, up) = if drawable {
            (*v, *v >= base)
        } else {
            (base, true)
        };
        let (dy, vpos) = if up {
            (-px(6.0), VPos::Bottom)
        } else {
            (px(6.0), VPos::Top)
        };
        let style = font(TICK_PT).color(&INK).pos(Pos::new(HPos::Center, vpos));
        ctx.draw_series(std::iter::once(
            EmptyElement::at((xc, at)) + Text::new(value_label(*v), (0, dy), style),
        ))?;
    }
    if y.accepts(0.0) && y.lo() < 0.0 {
        let zero = [(-0.5, 0.0), ((n as f64) - 0.5, 0.0)];
        ctx.draw_series(std::iter::once(PathElement::new(
            zero,
            INK.stroke_width(px(1.0) as u32),
        )))?;
    }
    draw_labels(root, &ctx, &labels, y.lo(), line_h)
}

/// Category labels laid out to fit their slots.
struct Labels {
    /// Font size in output pixels.
    size: f64,
    /// Number of lines used by the tallest label (1 or 2).
    lines: usize,
    /// The lines of each label.
    text: Vec<Vec<String>>,
}

/// Finds a font size (18 down to 11 px) and line count (1 or 2) at which every
/// label fits in `width` pixels, else truncates the labels with an ellipsis.
fn fit_labels(root: &Area, bars: &[(String, f64)], width: i32) -> Result<Labels, PlotError> {
    let fits = |s: &str, size: f64| -> Result<bool, PlotError> {
        let style = TextStyle::from(font(size));
        Ok(root.estimate_text_size(s, &style)?.0 as i32 <= width)
    };
    let sizes = [TICK_PT, 17.0, 16.0, 15.0, 14.0, 13.0, 12.0, 11.0];
    // Prefer a readable size: one line, then two lines, down to 16 px; then smaller.
    let (large, small) = sizes.split_at(3);
    for group in [large, small] {
        for lines in 1..=2 {
            for &size in group {
                let mut text = Vec::new();
                let mut ok = true;
                for (label, _) in bars {
                    let split = if lines == 1 || fits(label, size)? {
                        vec![label.clone()]
                    } else {
                        wrap2(label)
                    };
                    for part in &split {
                        ok &= fits(part, size)?;
                    }
                    text.push(split);
                }
                if ok {
                    let lines = text.iter().map(Vec::len).max().unwrap_or(1);
                    return Ok(Labels { size, lines, text });
                }
            }
        }
    }
    let size = *sizes.last().expect("non-empty");
    let mut text = Vec::new();
    for (label, _) in bars {
        let mut s: Vec<char> = label.chars().collect();
        while s.len() > 1 && !fits(&format!("{}…", s.iter().collect::<String>()), size)? {
            s.pop();
        }
        text.push(vec![format!("{}…", s.into_iter().collect::<String>())]);
    }
    Ok(Labels {
        size,
        lines: 1,
        text,
    })
}

/// Splits a label into two lines at the break (space, `_`, `-`, `/`) closest
/// to its middle; labels without a break stay on one line.
fn wrap2(label: &str) -> Vec<String> {
    let chars: Vec<char> = label.chars().collect();
    let mid = chars.len() as f64 / 2.0;
    let best = chars
        .iter()
        .enumerate()
        .filter(|(_, c)| matches!(c, ' ' | '_' | '-' | '/'))
        .min_by(|a, b| {
            let da = (a.0 as f64 - mid).abs();
            let db = (b.0 as f64 - mid).abs();
            da.total_cmp(&db)
        })
        .map(|(i, c)| (i, *c));
    match best {
        Some((i, c)) => {
            let cut = if c == ' ' { i } else { i + 1 };
            let first: String = chars[..cut].iter().collect();
            let second: String = chars[i + 1..].iter().collect();
            vec![first.trim_end().to_owned(), second.trim_start().to_owned()]
        }
        None => vec![label.to_owned()],
    }
}

/// Draws the category labels centred under the bars.
fn draw_labels(
    root: &Area,
    ctx: &Ctx,
    labels: &Labels,
    y_lo: f64,
    line_h: i32,
) -> Result<(), PlotError> {
    let style = font(labels.size)
        .color(&INK)
        .pos(Pos::new(HPos::Center, VPos::Top));
    for (i, lines) in labels.text.iter().enumerate() {
        let (x, y) = ctx.backend_coord(&(i as f64, y_lo));
        for (k, line) in lines.iter().enumerate() {
            let pos = (x, y + px(10.0) + k as i32 * line_h);
            root.draw(&Text::new(line.as_str(), pos, style.clone()))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::wrap2;

    #[test]
    fn wraps_near_the_middle() {
        assert_eq!(wrap2("neighbour search"), vec!["neighbour", "search"]);
        assert_eq!(wrap2("delta_plus_sph"), vec!["delta_", "plus_sph"]);
        assert_eq!(wrap2("abc"), vec!["abc"]);
    }
}
