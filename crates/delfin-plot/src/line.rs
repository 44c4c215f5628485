//! Line charts.

use crate::axis::Axis;
use crate::frame::{self, Ctx};
use crate::layout::{decimate, legend_corner, linear_range, log_range};
use crate::render::{colour, font, px, render_png, Area, INK};
use crate::stroke::stroke;
use crate::{Chart, LineStyle, PlotError, Series};
use plotters::chart::SeriesAnno;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Draws `series` as a line chart and writes it to `path` as a 1200 × 800 PNG.
///
/// Series get distinct colours in order (10 before they repeat) and are drawn
/// according to their [`LineStyle`]. Axes cover the data with a little padding
/// (a log axis covers the positive values only). Named series are listed in a
/// framed legend, placed in the corner of the plot where it hides the least data.
pub fn line_chart(path: &Path, chart: &Chart, series: &[Series]) -> Result<(), PlotError> {
    // the points, and the ends of their error bars
    let ys = || {
        series.iter().flat_map(|s| {
            s.points.iter().enumerate().flat_map(move |(k, p)| {
                let e = s.error(k).unwrap_or(0.0);
                [p.1, p.1 - e, p.1 + e]
            })
        })
    };
    let y = if chart.log_y {
        let (lo, hi) = log_range(ys(), 0.03);
        Axis::log(lo, hi)
    } else {
        let (lo, hi) = linear_range(ys(), 0.05);
        Axis::linear(lo, hi)
    };
    let xs = series
        .iter()
        .flat_map(|s| s.points.iter().filter(|p| y.accepts(p.1)).map(|p| p.0));
    let (lo, hi) = linear_range(xs, 0.02);
    let x = Axis::linear(lo, hi);
    render_png(path, |root| draw(root, chart, series, x, y))
}

/// The maximal runs of consecutive drawable points of `s`.
fn runs(s: &Series, x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for &(px_, py) in &s.points {
        if x.accepts(px_) && y.accepts(py) {
            out.last_mut().expect("non-empty").push((px_, py));
        } else if !out.last().expect("non-empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

fn draw(root: &Area, chart: &Chart, series: &[Series], x: Axis, y: Axis) -> Result<(), PlotError> {
    let mut ctx = frame::build(
        root,
        chart,
        x.clone(),
        y.clone(),
        frame::default_x_area(),
        true,
    )?;

    let columns = ctx.plotting_area().dim_in_pixel().0 as usize;
    let column = |v: f64| (x.fraction(v) * columns as f64).floor() as i64;
    let all_runs: Vec<Vec<_>> = series
        .iter()
        .map(|s| {
            let rs = runs(s, &x, &y).into_iter();
            match s.style {
                LineStyle::Markers | LineStyle::SolidMarkers => rs.collect(),
                _ => rs.map(|r| decimate(r, columns, column)).collect(),
            }
        })
        .collect();
    for (i, (s, runs)) in series.iter().zip(&all_runs).enumerate() {
        let c = colour(i);
        let (width, dash) = match s.style {
            LineStyle::Solid | LineStyle::SolidMarkers => (2.5, None),
            LineStyle::Dashed => (2.25, Some((px(11.0).into(), px(7.0).into()))),
            LineStyle::Markers => (0.0, None),
        };
        if s.style != LineStyle::Markers {
            for run in runs {
                let pixels: Vec<_> = run.iter().map(|p| ctx.backend_coord(p)).collect();
                stroke(root, &pixels, f64::from(px(width)), c, dash)?;
            }
        }
        if !s.name.is_empty() {
            let anno = ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?;
            add_legend(anno, s, c);
        }
    }
    // Error bars under the markers: a vertical stroke with caps.
    for (i, s) in series.iter().enumerate() {
        for (k, &(px_, py)) in s.points.iter().enumerate() {
            let Some(e) = s.error(k) else { continue };
            let (lo, hi) = (py - e, py + e);
            if !(x.accepts(px_) && y.accepts(lo) && y.accepts(hi)) {
                continue;
            }
            let (a, b) = (ctx.backend_coord(&(px_, lo)), ctx.backend_coord(&(px_, hi)));
            let cap = px(5.0);
            let width = f64::from(px(1.75));
            stroke(root, &[a, b], width, colour(i), None)?;
            for end in [a, b] {
                stroke(
                    root,
                    &[(end.0 - cap, end.1), (end.0 + cap, end.1)],
                    width,
                    colour(i),
                    None,
                )?;
            }
        }
    }
    // Markers on top of every line, so reference points stay visible.
    for (i, (s, runs)) in series.iter().zip(&all_runs).enumerate() {
        if matches!(s.style, LineStyle::Markers | LineStyle::SolidMarkers) {
            for run in runs {
                draw_markers(&mut ctx, run, colour(i))?;
            }
        }
    }

    if series.iter().any(|s| !s.name.is_empty()) {
        draw_legend(&mut ctx, series, &all_runs, &x, &y)?;
    }
    Ok(())
}

/// Draws filled circles with a white rim.
fn draw_markers(ctx: &mut Ctx, run: &[(f64, f64)], c: RGBColor) -> Result<(), PlotError> {
    ctx.draw_series(run.iter().map(|&p| Circle::new(p, px(6.0), WHITE.filled())))?;
    ctx.draw_series(run.iter().map(|&p| Circle::new(p, px(4.75), c.filled())))?;
    Ok(())
}

/// Attaches the legend entry (name and a sample of the line or marker).
fn add_legend<'a, 'b: 'a>(anno: &mut SeriesAnno<'a, BitMapBackend<'b>>, s: &Series, c: RGBColor) {
    let len = px(40.0);
    anno.label(s.name.as_str());
    match s.style {
        LineStyle::Solid => anno.legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + len, y)], c.stroke_width(px(3.0) as u32))
        }),
        LineStyle::Dashed => anno.legend(move |(x, y)| {
            let style = c.stroke_width(px(2.5) as u32);
            DashedPathElement::new(vec![(x, y), (x + len, y)], px(9.0), px(5.0), style)
        }),
        LineStyle::Markers => anno.legend(move |(x, y)| {
            EmptyElement::at((x + len / 2, y))
                + Circle::new((0, 0), px(6.0), WHITE.filled())
                + Circle::new((0, 0), px(4.75), c.filled())
        }),
        LineStyle::SolidMarkers => anno.legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (len, 0)], c.stroke_width(px(3.0) as u32))
                + Circle::new((len / 2, 0), px(6.0), WHITE.filled())
                + Circle::new((len / 2, 0), px(4.75), c.filled())
        }),
    };
}

/// Draws the legend box in the corner that hides the least data.
fn draw_legend<'a, 'b: 'a>(
    ctx: &mut Ctx<'a, 'b>,
    series: &[Series],
    runs: &[Vec<Vec<(f64, f64)>>],
    x: &Axis,
    y: &Axis,
) -> Result<(), PlotError> {
    let label_font = TextStyle::from(font(18.0));
    let margin = px(12.0);
    let mark = px(52.0);
    let mut text = MultiLineText::<(i32, i32), &str>::new((0, 0), &label_font);
    for s in series.iter().filter(|s| !s.name.is_empty()) {
        text.push_line(s.name.as_str());
    }
    let (tw, th) = text
        .estimate_dimension()
        .map_err(|e| PlotError::Draw(format!("{e:?}")))?;
    let (w, h) = (tw + mark + 2 * margin, th + 2 * margin);
    let (pw, ph) = ctx.plotting_area().dim_in_pixel();
    let mut pts = Vec::new();
    for (s, rs) in series.iter().zip(runs) {
        for r in rs {
            let f = |p: &(f64, f64)| (x.fraction(p.0), y.fraction(p.1));
            pts.extend(r.iter().map(f));
            if s.style != LineStyle::Markers {
                // Sample long segments too, about every 1 % of the plot size.
                for pair in r.windows(2) {
                    let (a, b) = (f(&pair[0]), f(&pair[1]));
                    let len = (b.0 - a.0).hypot(b.1 - a.1);
                    let k = (len / 0.01).ceil().min(200.0) as u32;
                    pts.extend((1..k).map(|j| {
                        let t = f64::from(j) / f64::from(k);
                        (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                    }));
                }
            }
        }
    }
    let corner = legend_corner(
        &pts,
        f64::from(w) / f64::from(pw),
        f64::from(h) / f64::from(ph),
    );
    let (lx, ly) = corner.origin((w, h), (pw as i32, ph as i32), px(14.0));
    ctx.configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(lx, ly))
        .margin(margin as u32)
        .legend_area_size(mark as u32)
        .border_style(RGBColor(150, 150, 150).stroke_width(px(1.0) as u32))
        .background_style(WHITE.mix(0.92))
        .label_font(label_font.color(&INK).pos(Pos::new(HPos::Left, VPos::Top)))
        .draw()?;
    Ok(())
}
