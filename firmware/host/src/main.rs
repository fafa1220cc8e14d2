//! The firmware's missions planned on the host, printed in the firmware's format (without
//! instruction counts), for `firmware/run.sh` to compare digit by digit.

#[path = "../../src/missions.rs"]
mod missions;

fn main() {
    for i in 0..missions::COUNT {
        match planner::plan(&missions::mission(i)) {
            Ok(p) => println!("mission {} tf {:?}", i, p.tf),
            Err(e) => println!("mission {} error {}", i, e),
        }
    }
}
