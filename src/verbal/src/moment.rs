//! When a sentence was heard: the planner's clock (what instructions are timed
//! on) and, when the robot knows it, the local date and time of day (what "at
//! eight" and "what time is it" mean).

/// A local date and time of day.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalTime {
    pub year: i32,
    /// 1..=12
    pub month: u32,
    /// 1..=31
    pub day: u32,
    /// Seconds since local midnight, 0..86400.
    pub day_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moment {
    /// Seconds on the planner's clock (instructions' start_time).
    pub planner_s: f64,
    pub local: Option<LocalTime>,
}

const MONTHS: [&str; 12] = [
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
];
const WEEKDAYS: [&str; 7] =
    ["Sunday", "Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday"];

impl Moment {
    /// Only the planner's clock: times of day are not understood.
    pub fn planner(planner_s: f64) -> Moment {
        Moment { planner_s, local: None }
    }
}

impl LocalTime {
    /// "10:05".
    pub fn clock(&self) -> String {
        let minutes = (self.day_s / 60.0).floor() as u32;
        format!("{:02}:{:02}", minutes / 60 % 24, minutes % 60)
    }

    /// "Tuesday, 10 March 2026".
    pub fn date(&self) -> String {
        let month = MONTHS.get(self.month.wrapping_sub(1) as usize).copied().unwrap_or("?");
        format!("{}, {} {month} {}", WEEKDAYS[self.weekday()], self.day, self.year)
    }

    /// 0 = Sunday (Sakamoto's method, Gregorian calendar).
    pub fn weekday(&self) -> usize {
        const T: [i32; 12] = [0, 3, 2, 5, 0, 3, 5, 1, 4, 6, 2, 4];
        let m = self.month.clamp(1, 12) as usize;
        let y = if m < 3 { self.year - 1 } else { self.year };
        let d = self.day as i32;
        ((y + y / 4 - y / 100 + y / 400 + T[m - 1] + d).rem_euclid(7)) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_read_as_people_say_them() {
        let t = LocalTime { year: 2026, month: 3, day: 10, day_s: 10.0 * 3600.0 + 5.0 * 60.0 };
        assert_eq!(t.date(), "Tuesday, 10 March 2026");
        assert_eq!(t.clock(), "10:05");
        let t = LocalTime { year: 2000, month: 1, day: 1, day_s: 0.0 };
        assert_eq!(t.date(), "Saturday, 1 January 2000");
    }
}
