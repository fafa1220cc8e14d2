//! The CSV outputs (design.md §4b): samples (`--samples DT`) and the Crazyflie's
//! piecewise polynomials (`--export crazyflie`). Numbers are printed to round-trip.

use std::fmt;
use std::io::{self, Write};

use planner::{route_samples, Degrees, Sample, SampleTimes};

use super::Trajectory;

/// The header of `--samples`: a digit is the derivative order.
pub const SAMPLE_HEADER: &str = "t,x,x1,x2,x3,x4,y,y1,y2,y3,y4,z,z1,z2,z3,z4,yaw,yaw1,yaw2,thrust1,thrust2,thrust3,thrust4,pitch,roll";

/// The header of `--export crazyflie`: the segment's duration, then the coefficients of x,
/// y, z, yaw in seconds from the segment's start, lowest power first (degree 7).
pub const CRAZYFLIE_HEADER: &str = "Duration,x^0,x^1,x^2,x^3,x^4,x^5,x^6,x^7,y^0,y^1,y^2,y^3,y^4,y^5,y^6,y^7,z^0,z^1,z^2,z^3,z^4,z^5,z^6,z^7,yaw^0,yaw^1,yaw^2,yaw^3,yaw^4,yaw^5,yaw^6,yaw^7";

/// The most rows `--samples` writes.
pub const MAX_SAMPLE_ROWS: f64 = 1e7;

/// Why an export cannot be written; `Display` is one line.
#[derive(Debug)]
pub enum ExportError {
    /// The request does not fit the plan (a step, a format); exit code 2.
    Refused(String),
    /// Writing failed.
    Io(io::Error),
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportError::Refused(m) => f.write_str(m),
            ExportError::Io(e) => write!(f, "cannot write the output: {e}"),
        }
    }
}

impl std::error::Error for ExportError {}

impl From<io::Error> for ExportError {
    fn from(e: io::Error) -> Self {
        ExportError::Io(e)
    }
}

/// Refuse a sampling step that is not finite and > 0, or that gives more than
/// [`MAX_SAMPLE_ROWS`] rows over `duration`.
pub fn check_step(duration: f64, dt: f64) -> Result<(), ExportError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(ExportError::Refused(format!(
            "invalid --samples = {dt}: must be finite and > 0 s"
        )));
    }
    let rows = SampleTimes::count(duration, dt);
    if rows > MAX_SAMPLE_ROWS {
        return Err(ExportError::Refused(format!(
            "invalid --samples = {dt}: {rows:.3e} rows over t_f = {duration} s, more than the limit of 1e7 (take a step of at least {:.3e} s)",
            duration / (MAX_SAMPLE_ROWS - 1.0)
        )));
    }
    Ok(())
}

fn row(out: &mut impl Write, s: &Sample) -> io::Result<()> {
    write!(out, "{}", s.t + 0.0)?;
    let values =
        s.x.iter()
            .chain(&s.y)
            .chain(&s.z)
            .chain(&s.yaw)
            .chain(&s.thrust)
            .chain([&s.pitch, &s.roll]);
    for v in values {
        // `+ 0.0` prints -0 as 0.
        write!(out, ",{}", v + 0.0)?;
    }
    out.write_all(b"\n")
}

/// `--samples DT`: [`SAMPLE_HEADER`], then rows at `t = 0, dt, 2 dt, ...` and `t_f`
/// across all legs.
pub fn write_samples(t: &Trajectory, dt: f64, out: impl Write) -> Result<(), ExportError> {
    check_step(t.duration(), dt)?;
    let samples =
        route_samples(&t.legs, dt).map_err(|e| ExportError::Refused(format!("--samples: {e}")))?;
    let mut out = io::BufWriter::new(out);
    writeln!(out, "{SAMPLE_HEADER}")?;
    for s in samples {
        row(&mut out, &s)?;
    }
    out.flush()?;
    Ok(())
}

/// `--export crazyflie`: one row per segment (3/7 plans only: the Crazyflie's polynomials are
/// of degree 7; z and yaw, of degree 3, are padded with zeros). Yaw in rad.
pub fn write_crazyflie(t: &Trajectory, out: impl Write) -> Result<(), ExportError> {
    let degrees = t.route.mission.degrees;
    if degrees != Degrees::D3_7 {
        return Err(ExportError::Refused(format!(
            "--export crazyflie: the plan has degrees = \"{}\" (x, y of degree 9), but the Crazyflie's polynomials are of degree 7 at most: plan with degrees = \"3/7\"",
            degrees.name()
        )));
    }
    let mut out = io::BufWriter::new(out);
    writeln!(out, "{CRAZYFLIE_HEADER}")?;
    for leg in &t.legs {
        let p = leg.plan.time_polys();
        write!(out, "{}", leg.plan.tf)?;
        for poly in [p.x, p.y, p.z, p.yaw] {
            for j in 0..8 {
                let c = poly.coefficients().get(j).copied().unwrap_or(0.0);
                write!(out, ",{}", c + 0.0)?;
            }
        }
        out.write_all(b"\n")?;
    }
    out.flush()?;
    Ok(())
}
