//! What the SVG figures share: fonts, colours, axis ranges, error messages.

use plotters::coord::ranged3d::Cartesian3d;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The figures' font family.
pub(crate) const FONT: &str = "sans-serif";
pub(crate) const SIM: RGBColor = RGBColor(31, 119, 180);
pub(crate) const REF: RGBColor = RGBColor(255, 127, 14);
pub(crate) const CMD: RGBColor = RGBColor(150, 150, 150);
pub(crate) const BOUND: RGBColor = BLACK;
pub(crate) const MARGIN: RGBColor = RGBColor(214, 39, 40);
pub(crate) const EVENT: [RGBColor; 3] = [
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// A drawing error as a one-line message.
pub(crate) fn e<E: std::fmt::Debug>(what: &str) -> impl Fn(E) -> String + '_ {
    move |err| format!("cannot draw {what}: {err:?}")
}

/// An axis range around the finite `vals`, at least `min_span` wide, with 5 % headroom.
pub(crate) fn range(vals: impl Iterator<Item = f64>, min_span: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = (hi - lo).max(min_span);
    let mid = 0.5 * (hi + lo);
    (mid - 0.55 * span, mid + 0.55 * span)
}

/// A 3D panel of positions in m: plotters' vertical axis is its second, so points are drawn
/// as `(x, z, y)`; the axes are labelled with their names.
pub(crate) fn path_3d_chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    caption: &str,
    [xr, yr, zr]: [(f64, f64); 3],
) -> Result<
    ChartContext<'a, SVGBackend<'b>, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>,
    String,
> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FONT, 16))
        .margin(10)
        .build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1)
        .map_err(e("3D path"))?;
    chart.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .x_formatter(&|v| format!("x {v:.1}"))
        .y_formatter(&|v| format!("z {v:.1}"))
        .z_formatter(&|v| format!("y {v:.1}"))
        .draw()
        .map_err(e("3D path"))?;
    Ok(chart)
}
