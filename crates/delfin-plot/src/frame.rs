//! The common frame of every chart: title, axes, grid, tick labels.

use crate::axis::Axis;
use crate::render::{font, px, Area, INK};
use crate::{Chart, PlotError, WIDTH};
use plotters::coord::ranged1d::Ranged;
use plotters::prelude::*;

/// A chart context on our axes.
pub(super) type Ctx<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<Axis, Axis>>;

/// Outer margins (top, right, bottom, left) in output pixels.
const MARGIN: (f64, f64, f64, f64) = (16.0, 36.0, 12.0, 16.0);
/// Tick label font size.
pub(super) const TICK_PT: f64 = 18.0;
/// Axis title font size.
const DESC_PT: f64 = 21.0;

/// Width of the y label area: the widest tick label plus room for the axis title.
fn y_area(root: &Area, y: &Axis) -> Result<i32, PlotError> {
    let style = TextStyle::from(font(TICK_PT));
    let mut w = 0;
    for v in y.key_points(8usize) {
        w = w.max(root.estimate_text_size(&y.label(v), &style)?.0 as i32);
    }
    Ok(w + px(46.0))
}

/// Width of the plotting area in supersampled pixels, before building it.
pub(super) fn plot_width(root: &Area, y: &Axis) -> Result<i32, PlotError> {
    Ok(px(f64::from(WIDTH) - MARGIN.1 - MARGIN.3) - y_area(root, y)?)
}

/// Builds the chart frame and draws title, grid, axes and tick labels.
///
/// `x_area` is the height of the area below the plot (tick labels and axis
/// title), `x_grid` whether vertical grid lines are drawn.
pub(super) fn build<'a, 'b>(
    root: &'a Area<'b>,
    chart: &Chart,
    x: Axis,
    y: Axis,
    x_area: i32,
    x_grid: bool,
) -> Result<Ctx<'a, 'b>, PlotError> {
    let y_w = y_area(root, &y)?;
    let mut builder = ChartBuilder::on(root);
    builder
        .margin_top(px(MARGIN.0))
        .margin_right(px(MARGIN.1))
        .margin_bottom(px(MARGIN.2))
        .margin_left(px(MARGIN.3))
        .x_label_area_size(x_area)
        .y_label_area_size(y_w);
    if !chart.title.is_empty() {
        builder.caption(&chart.title, font(28.0).color(&INK));
    }
    let mut ctx = builder.build_cartesian_2d(x, y)?;
    let mut mesh = ctx.configure_mesh();
    mesh.bold_line_style(RGBColor(205, 205, 205).stroke_width(px(1.0) as u32))
        .light_line_style(RGBColor(238, 238, 238).stroke_width(px(1.0) as u32))
        .axis_style(INK.stroke_width(px(1.25) as u32))
        .set_all_tick_mark_size(px(6.0))
        .label_style(font(TICK_PT).color(&INK))
        .axis_desc_style(font(DESC_PT).color(&INK))
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str());
    if !x_grid {
        mesh.disable_x_mesh();
    }
    mesh.draw()?;
    Ok(ctx)
}

/// Default height of the x label area: one line of tick labels and the title.
pub(super) fn default_x_area() -> i32 {
    px(68.0)
}
