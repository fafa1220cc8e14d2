//! SVG figures of a run, like the paper's: the flat outputs beside their references
//! (Figs. 5, 8, 10), the four normalised thrusts with their bounds and margin lines
//! (Figs. 2, 4, 6, 7, 9, 11), and the path in 3D with its projections (Figs. 1, 3).

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::{Record, SimRun};

/// A vertical marker in the time plots (fault onset, replanning).
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    /// When, s.
    pub t: f64,
    /// Legend text.
    pub label: String,
}

use crate::plot::{e, path_3d_chart, range, BOUND, CMD, EVENT, FONT, MARGIN, REF, SIM};

/// Writes `flat_outputs.svg`, `thrusts.svg` and `path.svg` of `run` into `dir` (created if
/// missing) and returns their paths.
pub fn write_figures(
    dir: &Path,
    title: &str,
    run: &SimRun,
    events: &[Event],
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir)
        .map_err(|err| format!("cannot create {}: {err}", dir.display()))?;
    let r = &run.records;
    if r.len() < 2 {
        return Err("cannot draw figures: the run has fewer than two records".into());
    }
    let paths = [
        dir.join("flat_outputs.svg"),
        dir.join("thrusts.svg"),
        dir.join("path.svg"),
    ];
    flat_outputs(&paths[0], title, r, events)?;
    thrusts(&paths[1], title, r, events)?;
    path3d(&paths[2], title, r)?;
    Ok(paths.to_vec())
}

fn flat_outputs(path: &Path, title: &str, r: &[Record], events: &[Event]) -> Result<(), String> {
    let root = SVGBackend::new(path, (1100, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let root = root
        .titled(
            &format!("{title}: flat outputs (solid) and references (dashed)"),
            (FONT, 20),
        )
        .map_err(e("title"))?;
    let panels = root.split_evenly((2, 2));
    let t_end = r.last().map(|x| x.t).unwrap_or(1.0);
    type Pick = fn(&Record) -> (f64, f64);
    let channels: [(&str, &str, Pick); 4] = [
        ("F2 = x", "m", |x| (x.state.pos[0], x.reference.x[0])),
        ("F3 = y", "m", |x| (x.state.pos[1], x.reference.y[0])),
        ("F1 = z", "m", |x| (x.state.pos[2], x.reference.z[0])),
        ("F4 = yaw", "rad", |x| (x.state.att[2], x.reference.yaw[0])),
    ];
    for (area, (name, unit, pick)) in panels.iter().zip(channels) {
        let (lo, hi) = range(
            r.iter().flat_map(|x| {
                let (a, b) = pick(x);
                [a, b]
            }),
            0.2,
        );
        let mut chart = ChartBuilder::on(area)
            .caption(name, (FONT, 16))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..t_end, lo..hi)
            .map_err(e(name))?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc(unit)
            .draw()
            .map_err(e(name))?;
        chart
            .draw_series(LineSeries::new(
                r.iter().map(|x| (x.t, pick(x).0)),
                SIM.stroke_width(2),
            ))
            .map_err(e(name))?
            .label("simulated")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SIM.stroke_width(2)));
        chart
            .draw_series(DashedLineSeries::new(
                r.iter().map(|x| (x.t, pick(x).1)),
                8,
                5,
                REF.stroke_width(2),
            ))
            .map_err(e(name))?
            .label("reference")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], REF.stroke_width(2)));
        draw_events(&mut chart, events, lo, hi, name)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .draw()
            .map_err(e(name))?;
    }
    root.present().map_err(e("flat outputs"))
}

fn draw_events<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    events: &[Event],
    lo: f64,
    hi: f64,
    name: &str,
) -> Result<(), String> {
    for (i, ev) in events.iter().enumerate() {
        let c = EVENT[i % EVENT.len()];
        chart
            .draw_series(DashedLineSeries::new(
                vec![(ev.t, lo), (ev.t, hi)],
                4,
                4,
                c.stroke_width(1),
            ))
            .map_err(|err| format!("cannot draw {name}: {err:?}"))?
            .label(ev.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(1)));
    }
    Ok(())
}

fn thrusts(path: &Path, title: &str, r: &[Record], events: &[Event]) -> Result<(), String> {
    let root = SVGBackend::new(path, (1100, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let root = root
        .titled(
            &format!("{title}: normalised thrusts T_i / T_max, bounds [0, 1 - delta_i] and margins (dashed)"),
            (FONT, 18),
        )
        .map_err(e("title"))?;
    let panels = root.split_evenly((2, 2));
    let t_end = r.last().map(|x| x.t).unwrap_or(1.0);
    let applied = &r[..r.len() - 1];
    let (lo, hi) = (-0.1, 1.25);
    let clip = |v: f64| v.clamp(lo, hi);
    for (i, area) in panels.iter().enumerate() {
        let name = format!("rotor {}", i + 1);
        let mut chart = ChartBuilder::on(area)
            .caption(&name, (FONT, 16))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..t_end, lo..hi)
            .map_err(e(&name))?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc("T_i / T_max")
            .draw()
            .map_err(e(&name))?;
        // Physical bounds: 0 and 1 - delta_i(t) (42).
        chart
            .draw_series(LineSeries::new(
                applied.iter().map(|x| (x.t, 1.0 - x.loss[i])),
                BOUND.stroke_width(1),
            ))
            .map_err(e(&name))?
            .label("bounds 0, 1 - delta_i")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BOUND.stroke_width(1)));
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, 0.0), (t_end, 0.0)],
                BOUND.stroke_width(1),
            ))
            .map_err(e(&name))?;
        // Planning margins rho, 1 - delta_i - rho (29)/(47), where known.
        let lower: Vec<(f64, f64)> = applied
            .iter()
            .filter_map(|x| x.plan_bounds.map(|b| (x.t, b[i].0)))
            .collect();
        let upper: Vec<(f64, f64)> = applied
            .iter()
            .filter_map(|x| x.plan_bounds.map(|b| (x.t, b[i].1)))
            .collect();
        if !upper.is_empty() {
            chart
                .draw_series(DashedLineSeries::new(upper, 6, 4, MARGIN.stroke_width(1)))
                .map_err(e(&name))?
                .label("margins rho, 1 - delta_i - rho")
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], MARGIN.stroke_width(1))
                });
            chart
                .draw_series(DashedLineSeries::new(lower, 6, 4, MARGIN.stroke_width(1)))
                .map_err(e(&name))?;
        }
        if applied
            .iter()
            .any(|x| (x.rotors.command[i] - x.rotors.thrust[i]).abs() > 1e-9)
        {
            chart
                .draw_series(LineSeries::new(
                    applied.iter().map(|x| (x.t, clip(x.rotors.command[i]))),
                    CMD.stroke_width(1),
                ))
                .map_err(e(&name))?
                .label("command (before saturation)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], CMD.stroke_width(1)));
        }
        chart
            .draw_series(LineSeries::new(
                applied.iter().map(|x| (x.t, clip(x.rotors.thrust[i]))),
                SIM.stroke_width(2),
            ))
            .map_err(e(&name))?
            .label("delivered thrust")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SIM.stroke_width(2)));
        draw_events(&mut chart, events, lo, hi, &name)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .label_font((FONT, 11))
            .draw()
            .map_err(e(&name))?;
    }
    root.present().map_err(e("thrusts"))
}

fn path3d(path: &Path, title: &str, r: &[Record]) -> Result<(), String> {
    let root = SVGBackend::new(path, (1100, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let root = root
        .titled(
            &format!("{title}: path (solid) and reference (dashed)"),
            (FONT, 20),
        )
        .map_err(e("title"))?;
    let panels = root.split_evenly((2, 2));
    let sim = |x: &Record| x.state.pos;
    let refp = |x: &Record| [x.reference.x[0], x.reference.y[0], x.reference.z[0]];
    let axis = |k: usize| range(r.iter().flat_map(|x| [sim(x)[k], refp(x)[k]]), 1.0);
    let (xr, yr, zr) = (axis(0), axis(1), axis(2));

    // 3D view: plotters' vertical axis is its second, so draw (x, z, y).
    {
        let mut chart = path_3d_chart(&panels[0], "3D (x, y, z)", [xr, yr, zr])?;
        chart
            .draw_series(LineSeries::new(
                r.iter().map(|x| {
                    let p = refp(x);
                    (p[0], p[2], p[1])
                }),
                REF.stroke_width(2),
            ))
            .map_err(e("3D path"))?;
        chart
            .draw_series(LineSeries::new(
                r.iter().map(|x| {
                    let p = sim(x);
                    (p[0], p[2], p[1])
                }),
                SIM.stroke_width(2),
            ))
            .map_err(e("3D path"))?;
    }
    let projections: [(&str, usize, usize); 3] = [
        ("x-y plane", 0, 1),
        ("x-z plane", 0, 2),
        ("y-z plane", 1, 2),
    ];
    let ranges = [xr, yr, zr];
    let names = ["x (m)", "y (m)", "z (m)"];
    for (area, (name, a, b)) in panels[1..].iter().zip(projections) {
        let mut chart = ChartBuilder::on(area)
            .caption(name, (FONT, 16))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(ranges[a].0..ranges[a].1, ranges[b].0..ranges[b].1)
            .map_err(e(name))?;
        chart
            .configure_mesh()
            .x_desc(names[a])
            .y_desc(names[b])
            .draw()
            .map_err(e(name))?;
        chart
            .draw_series(DashedLineSeries::new(
                r.iter().map(|x| (refp(x)[a], refp(x)[b])),
                8,
                5,
                REF.stroke_width(2),
            ))
            .map_err(e(name))?
            .label("reference")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], REF.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                r.iter().map(|x| (sim(x)[a], sim(x)[b])),
                SIM.stroke_width(2),
            ))
            .map_err(e(name))?
            .label("simulated")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SIM.stroke_width(2)));
        let first = r[0].state.pos;
        let last = r[r.len() - 1].state.pos;
        chart
            .draw_series([
                Circle::new((first[a], first[b]), 4, BLACK.filled()),
                Circle::new((last[a], last[b]), 4, MARGIN.filled()),
            ])
            .map_err(e(name))?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .draw()
            .map_err(e(name))?;
    }
    root.present().map_err(e("path"))
}
