//! The run's log as CSV: one row per step.

use std::io::Write;

use super::Record;

/// The CSV header: time, state, reference, inputs, thrusts, losses and planning bounds.
pub const CSV_HEADER: &str = "t,x,y,z,theta,phi,psi,vx,vy,vz,theta_rate,phi_rate,psi_rate,\
ref_x,ref_y,ref_z,ref_yaw,ref_vx,ref_vy,ref_vz,\
u1,u2,u3,u4,\
desired1,desired2,desired3,desired4,command1,command2,command3,command4,\
thrust1,thrust2,thrust3,thrust4,saturated1,saturated2,saturated3,saturated4,\
loss1,loss2,loss3,loss4,lower1,lower2,lower3,lower4,upper1,upper2,upper3,upper4";

/// Writes `records` as CSV ([`CSV_HEADER`]; thrusts normalised by `T_max`, `u` the
/// delivered accelerations of (2), `lower`/`upper` the planning bounds `rho`,
/// `1 - delta_i - rho` of the active reference, empty when unknown).
pub fn write_csv(out: &mut dyn Write, records: &[Record]) -> std::io::Result<()> {
    writeln!(out, "{CSV_HEADER}")?;
    for r in records {
        write_csv_row(out, r)?;
    }
    Ok(())
}

/// One row of [`write_csv`] (for a log written while the run goes on).
pub fn write_csv_row(out: &mut dyn Write, r: &Record) -> std::io::Result<()> {
    {
        let s = &r.state;
        let f = &r.reference;
        let mut row: Vec<String> = Vec::with_capacity(52);
        row.push(format!("{:.4}", r.t));
        for v in s
            .pos
            .iter()
            .chain(s.att.iter())
            .chain(s.vel.iter())
            .chain(s.rate.iter())
            .chain([f.x[0], f.y[0], f.z[0], f.yaw[0], f.x[1], f.y[1], f.z[1]].iter())
            .chain(r.rotors.u.iter())
            .chain(r.thrust_desired.iter())
            .chain(r.rotors.command.iter())
            .chain(r.rotors.thrust.iter())
        {
            row.push(format!("{v:.9e}"));
        }
        for b in r.rotors.saturated {
            row.push((b as u8).to_string());
        }
        for l in r.loss {
            row.push(format!("{l}"));
        }
        match r.plan_bounds {
            Some(b) => {
                for (lo, _) in b {
                    row.push(format!("{lo}"));
                }
                for (_, hi) in b {
                    row.push(format!("{hi}"));
                }
            }
            None => row.extend((0..8).map(|_| String::new())),
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}
