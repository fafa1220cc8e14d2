//! The firmware's missions planned on the host, printed in the firmware's format (without
//! instruction counts), for `firmware/run.sh` to compare digit by digit; each line ends with
//! the planner feature the mission needs (`needs -` for none).

#[path = "../../src/missions.rs"]
mod missions;

fn main() {
    for i in 0..missions::COUNT {
        let m = missions::mission(i);
        let needs = missions::needs(&m).unwrap_or("-");
        match planner::plan(&m) {
            Ok(p) => println!("mission {} tf {:?} needs {}", i, p.tf, needs),
            Err(e) => println!("mission {} error {} needs {}", i, e, needs),
        }
    }
}
