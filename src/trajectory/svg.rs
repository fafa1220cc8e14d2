//! `--svg DIR`: the planned trajectory as figures. `thrusts.svg` (the four thrusts (23)
//! against their bounds `[rho, 1 - delta_i - rho]` (29)/(47), each leg's binding point
//! marked), `path.svg` (3D view and the three projections, start, waypoints and goal
//! marked), and `angles.svg` (nominal pitch and roll (30) against their bounds (32)) when
//! the mission bounds them.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::Trajectory;
use crate::plot::{e, path_3d_chart, range, BOUND, FONT, MARGIN};
use planner::{route_samples, Constraint, Sample};

/// Rotor colours, rotor 1 first.
const ROTOR: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];
/// Points per figure (the SVG backend rounds to pixels: more only adds jitter).
const POINTS: f64 = 600.0;

/// The corner of the box `x` x `y` farthest from every point: where a legend hides nothing.
fn free_corner(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> SeriesLabelPosition {
    let corners = [
        (x.1, y.1, SeriesLabelPosition::UpperRight),
        (x.0, y.1, SeriesLabelPosition::UpperLeft),
        (x.1, y.0, SeriesLabelPosition::LowerRight),
        (x.0, y.0, SeriesLabelPosition::LowerLeft),
    ];
    let (sx, sy) = ((x.1 - x.0).max(1e-300), (y.1 - y.0).max(1e-300));
    let clearance = |cx: f64, cy: f64| {
        points
            .iter()
            .map(|&(px, py)| ((px - cx) / sx).abs().max(((py - cy) / sy).abs()))
            .fold(f64::INFINITY, f64::min)
    };
    let mut best = (f64::NEG_INFINITY, SeriesLabelPosition::UpperRight);
    for (cx, cy, pos) in corners {
        let c = clearance(cx, cy);
        if c > best.0 {
            best = (c, pos);
        }
    }
    best.1
}

/// Write the figures of `t` into `dir` (created if missing), titled with `name`; returns
/// the paths written.
pub fn write_figures(dir: &Path, name: &str, t: &Trajectory) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir)
        .map_err(|err| format!("cannot create {}: {err}", dir.display()))?;
    let dt = (t.duration() / POINTS).max(f64::MIN_POSITIVE);
    let samples: Vec<Sample> = route_samples(&t.legs, dt)
        .map_err(|err| format!("cannot sample the trajectory: {err}"))?
        .collect();
    let mut paths = vec![dir.join("thrusts.svg"), dir.join("path.svg")];
    thrusts(&paths[0], name, t, &samples)?;
    path3d(&paths[1], name, t, &samples)?;
    let l = &t.route.mission.limits;
    if l.pitch_max.is_some() || l.roll_max.is_some() {
        paths.push(dir.join("angles.svg"));
        angles(&paths[2], name, t, &samples)?;
    }
    Ok(paths)
}

fn legend_line(c: RGBColor, w: u32) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(w))
}

fn thrusts(path: &Path, name: &str, t: &Trajectory, s: &[Sample]) -> Result<(), String> {
    let m = &t.route.mission;
    let end = t.duration();
    let root = SVGBackend::new(path, (1100, 650)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let title = format!("{name}: normalised thrusts (23), bounds [rho, 1 - delta_i - rho] (47)");
    let (lo, hi) = range(
        s.iter().flat_map(|x| x.thrust).chain((0..4).flat_map(|i| {
            let (a, b) = m.limits.thrust_bounds(i);
            [a, b]
        })),
        0.1,
    );
    // Headroom above the bounds for the legend.
    let hi = hi + 0.3 * (hi - lo);
    let mut chart = ChartBuilder::on(&root)
        .caption(&title, (FONT, 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..end, lo..hi)
        .map_err(e("thrusts"))?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("thrust T_i / T_max (normalised)")
        .draw()
        .map_err(e("thrusts"))?;
    let lower = m.limits.margin;
    chart
        .draw_series(DashedLineSeries::new(
            [(0.0, lower), (end, lower)],
            8,
            5,
            BOUND.stroke_width(1),
        ))
        .map_err(e("thrusts"))?
        .label(format!("lower bound rho = {lower}"))
        .legend(legend_line(BOUND, 1));
    let uppers: Vec<(usize, f64)> = (0..4)
        .filter(|&i| !m.limits.skip_upper[i])
        .map(|i| (i, m.limits.thrust_bounds(i).1))
        .collect();
    let shared = uppers.windows(2).all(|w| w[0].1 == w[1].1);
    for (i, &c) in ROTOR.iter().enumerate() {
        chart
            .draw_series(LineSeries::new(
                s.iter().map(|x| (x.t, x.thrust[i])),
                c.stroke_width(2),
            ))
            .map_err(e("thrusts"))?
            .label(format!("rotor {}", i + 1))
            .legend(legend_line(c, 2));
    }
    for (k, &(i, upper)) in uppers.iter().enumerate() {
        let (c, label) = if shared {
            (BOUND, format!("upper bound 1 - delta_i - rho = {upper}"))
        } else {
            (ROTOR[i], format!("rotor {} upper bound {upper}", i + 1))
        };
        let series = chart
            .draw_series(DashedLineSeries::new(
                [(0.0, upper), (end, upper)],
                8,
                5,
                c.stroke_width(1),
            ))
            .map_err(e("thrusts"))?;
        if !shared || k == 0 {
            series.label(label).legend(legend_line(c, 1));
        }
    }
    // Leg junctions.
    let grey = RGBColor(150, 150, 150);
    for (k, leg) in t.legs.iter().skip(1).enumerate() {
        let series = chart
            .draw_series(DashedLineSeries::new(
                [(leg.t0, lo), (leg.t0, hi)],
                2,
                4,
                grey.stroke_width(1),
            ))
            .map_err(e("thrusts"))?;
        if k == 0 {
            series
                .label("leg junction (waypoint)")
                .legend(legend_line(grey, 1));
        }
    }
    let binding: Vec<(f64, f64)> = t
        .legs
        .iter()
        .filter(|l| matches!(l.plan.binding.constraint, Constraint::Thrust { .. }))
        .map(|l| (l.t0 + l.plan.binding.time, l.plan.binding.value))
        .collect();
    chart
        .draw_series(
            binding
                .iter()
                .map(|&p| Circle::new(p, 6, MARGIN.stroke_width(2))),
        )
        .map_err(e("thrusts"))?
        .label("binding constraint")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, MARGIN.stroke_width(2)));
    let curves: Vec<(f64, f64)> = s.iter().flat_map(|x| x.thrust.map(|v| (x.t, v))).collect();
    chart
        .configure_series_labels()
        .position(free_corner(&curves, (0.0, end), (lo, hi)))
        .border_style(BLACK)
        .background_style(WHITE.mix(0.85))
        .label_font((FONT, 12))
        .draw()
        .map_err(e("thrusts"))?;
    root.present().map_err(e("thrusts"))
}

/// Start, waypoints and goal positions.
fn stops(t: &Trajectory) -> Vec<[f64; 3]> {
    let m = &t.route.mission;
    let pos = |s: &planner::FlatState| [s.x[0], s.y[0], s.z[0]];
    let mut p = vec![pos(&m.start)];
    p.extend(t.route.waypoints.iter().map(|w| pos(&w.state)));
    p.push(pos(&m.goal));
    p
}

fn path3d(path: &Path, name: &str, t: &Trajectory, s: &[Sample]) -> Result<(), String> {
    let root = SVGBackend::new(path, (1100, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let root = root
        .titled(&format!("{name}: planned path"), (FONT, 20))
        .map_err(e("title"))?;
    let panels = root.split_evenly((2, 2));
    let pos = |x: &Sample| [x.x[0], x.y[0], x.z[0]];
    let marks = stops(t);
    let axis = |k: usize| {
        range(
            s.iter()
                .map(|x| pos(x)[k])
                .chain(marks.iter().map(|p| p[k])),
            1.0,
        )
    };
    let (xr, yr, zr) = (axis(0), axis(1), axis(2));
    {
        // plotters' vertical axis is its second: draw (x, z, y).
        let mut chart = path_3d_chart(&panels[0], "3D view (x, y, z in m)", [xr, yr, zr])?;
        chart
            .draw_series(LineSeries::new(
                s.iter().map(|x| (x.x[0], x.z[0], x.y[0])),
                ROTOR[0].stroke_width(2),
            ))
            .map_err(e("3D path"))?;
        chart
            .draw_series(
                marks
                    .iter()
                    .map(|p| Circle::new((p[0], p[2], p[1]), 4, MARGIN.filled())),
            )
            .map_err(e("3D path"))?;
    }
    let projections: [(&str, usize, usize); 3] = [
        ("x-y plane (top view)", 0, 1),
        ("x-z plane", 0, 2),
        ("y-z plane", 1, 2),
    ];
    let ranges = [xr, yr, zr];
    let names = ["x (m)", "y (m)", "z (m)"];
    for (area, (title, a, b)) in panels[1..].iter().zip(projections) {
        let mut chart = ChartBuilder::on(area)
            .caption(title, (FONT, 16))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(ranges[a].0..ranges[a].1, ranges[b].0..ranges[b].1)
            .map_err(e(title))?;
        chart
            .configure_mesh()
            .x_desc(names[a])
            .y_desc(names[b])
            .draw()
            .map_err(e(title))?;
        chart
            .draw_series(LineSeries::new(
                s.iter().map(|x| (pos(x)[a], pos(x)[b])),
                ROTOR[0].stroke_width(2),
            ))
            .map_err(e(title))?
            .label("planned path")
            .legend(legend_line(ROTOR[0], 2));
        chart
            .draw_series(
                marks
                    .iter()
                    .map(|p| Circle::new((p[a], p[b]), 4, MARGIN.filled())),
            )
            .map_err(e(title))?
            .label("start, waypoints, goal")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, MARGIN.filled()));
        let points: Vec<(f64, f64)> = s
            .iter()
            .map(|x| (pos(x)[a], pos(x)[b]))
            .chain(marks.iter().map(|p| (p[a], p[b])))
            .collect();
        chart
            .configure_series_labels()
            .position(free_corner(&points, ranges[a], ranges[b]))
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .label_font((FONT, 11))
            .draw()
            .map_err(e(title))?;
    }
    root.present().map_err(e("path"))
}

fn angles(path: &Path, name: &str, t: &Trajectory, s: &[Sample]) -> Result<(), String> {
    let l = &t.route.mission.limits;
    let end = t.duration();
    let root = SVGBackend::new(path, (1100, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(e("background"))?;
    let bounds = [l.pitch_max, l.roll_max];
    let (lo, hi) = range(
        s.iter()
            .flat_map(|x| [x.pitch, x.roll])
            .chain(bounds.iter().flatten().flat_map(|&b| [b, -b])),
        0.05,
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("{name}: nominal pitch and roll (30), bounds (32)"),
            (FONT, 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..end, lo..hi)
        .map_err(e("angles"))?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("angle (rad)")
        .draw()
        .map_err(e("angles"))?;
    type Pick = fn(&Sample) -> f64;
    let series: [(&str, Pick, Option<f64>, RGBColor); 2] = [
        ("pitch theta*", |x| x.pitch, l.pitch_max, ROTOR[0]),
        ("roll phi*", |x| x.roll, l.roll_max, ROTOR[1]),
    ];
    for (label, pick, bound, c) in series {
        chart
            .draw_series(LineSeries::new(
                s.iter().map(|x| (x.t, pick(x))),
                c.stroke_width(2),
            ))
            .map_err(e("angles"))?
            .label(label)
            .legend(legend_line(c, 2));
        if let Some(b) = bound {
            for (k, v) in [b, -b].into_iter().enumerate() {
                let series = chart
                    .draw_series(DashedLineSeries::new(
                        [(0.0, v), (end, v)],
                        8,
                        5,
                        c.stroke_width(1),
                    ))
                    .map_err(e("angles"))?;
                if k == 0 {
                    series
                        .label(format!("{label} bound +-{b}"))
                        .legend(legend_line(c, 1));
                }
            }
        }
    }
    let curves: Vec<(f64, f64)> = s
        .iter()
        .flat_map(|x| [(x.t, x.pitch), (x.t, x.roll)])
        .collect();
    chart
        .configure_series_labels()
        .position(free_corner(&curves, (0.0, end), (lo, hi)))
        .border_style(BLACK)
        .background_style(WHITE.mix(0.85))
        .label_font((FONT, 12))
        .draw()
        .map_err(e("angles"))?;
    root.present().map_err(e("angles"))
}
