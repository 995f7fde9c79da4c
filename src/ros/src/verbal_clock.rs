//! The local date and time verbal_perception answers with and times reminders by
//! ("at eight", "what time is it"), from the ROS clock and `~clock_start`.

use chrono::{Datelike, Local, NaiveDateTime, TimeZone, Timelike};
use considerate_verbal::{LocalTime, Moment};

/// ROS times below this are not wall time (a simulated clock counting from 0).
const WALL_TIME_AFTER_S: f64 = 1.0e9;

#[derive(Debug)]
pub enum Clock {
    /// ROS time is Unix time: the machine's local zone.
    Wall,
    /// ROS time + `offset_s` is Unix time (a simulated clock, started with the node).
    Offset { offset_s: f64 },
    /// ROS time 0 is this local moment (`~clock_start`).
    Start(NaiveDateTime),
}

impl Clock {
    /// `start`: the `~clock_start` parameter; `ros_now`, `unix_now`: the clocks now.
    pub fn new(start: &str, ros_now: f64, unix_now: f64) -> Result<Clock, String> {
        let start = start.trim();
        if !start.is_empty() {
            return NaiveDateTime::parse_from_str(start, "%Y-%m-%d %H:%M")
                .map(Clock::Start)
                .map_err(|e| format!("{start:?} is not \"YYYY-MM-DD HH:MM\" ({e})"));
        }
        Ok(if ros_now > WALL_TIME_AFTER_S {
            Clock::Wall
        } else {
            Clock::Offset { offset_s: unix_now - ros_now }
        })
    }

    /// The moment of a sentence heard at ROS time `ros_now` (the planner's clock).
    pub fn moment(&self, ros_now: f64) -> Moment {
        let local = match self {
            Clock::Wall => unix_local(ros_now),
            Clock::Offset { offset_s } => unix_local(ros_now + offset_s),
            Clock::Start(t0) => {
                let ms = (ros_now * 1000.0).round() as i64;
                t0.checked_add_signed(chrono::Duration::milliseconds(ms)).map(local_time)
            }
        };
        Moment { planner_s: ros_now, local }
    }
}

fn unix_local(unix_s: f64) -> Option<LocalTime> {
    let t = Local.timestamp_opt(unix_s.floor() as i64, 0).single()?;
    Some(local_time(t.naive_local()))
}

fn local_time(t: NaiveDateTime) -> LocalTime {
    LocalTime {
        year: t.year(),
        month: t.month(),
        day: t.day(),
        day_s: f64::from(t.num_seconds_from_midnight()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_start_time_counts_on_with_the_ros_clock() {
        let c = Clock::new("2026-03-10 09:30", 0.0, 0.0).unwrap();
        let t = c.moment(1800.0).local.unwrap();
        assert_eq!((t.year, t.month, t.day, t.clock()), (2026, 3, 10, "10:00".to_string()));
        assert!(Clock::new("tomorrow", 0.0, 0.0).unwrap_err().contains("YYYY-MM-DD"));
        assert!(matches!(Clock::new("", 2.0e9, 2.0e9).unwrap(), Clock::Wall));
        assert!(matches!(Clock::new("", 12.0, 2.0e9).unwrap(), Clock::Offset { .. }));
    }
}
