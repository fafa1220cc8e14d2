//! What the SVG figures share: fonts, colours, axis ranges, error messages.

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
