//! The Human database's schedules ("08:00 breakfast", free text) as times and
//! the activity each one means, so an observation can be checked against them.

use crate::activity::ACTIVITIES;

#[derive(Debug, Clone, PartialEq)]
pub struct ScheduleEntry {
    /// Minutes after midnight.
    pub minute: u32,
    pub text: String,
    /// One of activity::ACTIVITIES, when the text names one.
    pub activity: Option<&'static str>,
}

/// Words that name each activity (first match wins, in this order).
const WORDS: [(&str, &[&str]); 11] = [
    ("eat", &["breakfast", "lunch", "dinner", "supper", "meal", "eat", "snack"]),
    ("drink", &["drink", "tea", "coffee", "water"]),
    ("sleep", &["nap", "sleep", "bed", "rest"]),
    ("work", &["homework", "work", "study", "office"]),
    ("read", &["read", "book", "newspaper"]),
    ("watch_tv", &["tv", "television", "film", "movie", "news"]),
    ("wash", &["wash", "shower", "bath", "teeth"]),
    ("go_out", &["walk", "go out", "shopping", "leave", "outside"]),
    ("call", &["call", "phone"]),
    ("chat", &["chat", "visit", "talk"]),
    ("store", &["tidy", "store", "put away"]),
];

pub fn activity_of(text: &str) -> Option<&'static str> {
    let t = text.to_lowercase();
    let words: Vec<&str> =
        t.split(|c: char| !c.is_alphanumeric()).filter(|w| !w.is_empty()).collect();
    for (a, keys) in WORDS {
        for k in keys {
            let hit = if k.contains(' ') { t.contains(k) } else { words.iter().any(|w| w == k) };
            if hit {
                return ACTIVITIES.iter().copied().find(|x| *x == a);
            }
        }
    }
    None
}

/// "HH:MM text"; None when the entry has no leading time.
pub fn parse(entry: &str) -> Option<ScheduleEntry> {
    let e = entry.trim();
    let (time, text) = e.split_once(char::is_whitespace).unwrap_or((e, ""));
    let (h, m) = time.split_once(':')?;
    let (h, m): (u32, u32) = (h.parse().ok()?, m.parse().ok()?);
    if h > 23 || m > 59 {
        return None;
    }
    let text = text.trim().to_string();
    Some(ScheduleEntry { minute: h * 60 + m, activity: activity_of(&text), text })
}

/// The entry in force at `minute` (started at most `window` minutes ago), if any.
pub fn current(schedules: &[String], minute: u32, window: u32) -> Option<ScheduleEntry> {
    schedules
        .iter()
        .filter_map(|s| parse(s))
        .filter(|e| {
            let since = (minute + 24 * 60 - e.minute) % (24 * 60);
            since < window
        })
        .min_by_key(|e| (minute + 24 * 60 - e.minute) % (24 * 60))
}

/// Does an observed label agree with what the schedule says? Lying agrees
/// with sleep; a posture alone never contradicts a quiet activity that it
/// cannot show (reading on a sofa looks like sitting when the book is missed).
pub fn agrees(observed: &str, scheduled: &str) -> bool {
    observed == scheduled
        || (observed == "lying" && scheduled == "sleep")
        || (observed == "sitting"
            && matches!(
                scheduled,
                "read" | "work" | "watch_tv" | "eat" | "drink" | "chat" | "call"
            ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_and_the_one_in_force() {
        assert_eq!(
            parse("08:00 breakfast"),
            Some(ScheduleEntry { minute: 480, text: "breakfast".into(), activity: Some("eat") })
        );
        assert_eq!(parse("16:00 homework").unwrap().activity, Some("work"));
        assert_eq!(parse("14:00 nap").unwrap().activity, Some("sleep"));
        assert_eq!(parse("12:30 lunch in the dining room").unwrap().activity, Some("eat"));
        assert_eq!(parse("09:15 piano").unwrap().activity, None);
        assert_eq!(parse("breakfast"), None);
        assert_eq!(parse("25:00 x"), None);
        let s = vec!["08:00 breakfast".to_string(), "14:00 nap".to_string()];
        assert_eq!(current(&s, 8 * 60 + 20, 60).unwrap().text, "breakfast");
        assert_eq!(current(&s, 9 * 60 + 5, 60), None);
        assert_eq!(current(&s, 14 * 60, 60).unwrap().text, "nap");
        assert_eq!(current(&["23:30 sleep".to_string()], 10, 60).unwrap().minute, 23 * 60 + 30);
        assert!(
            agrees("lying", "sleep")
                && agrees("eat", "eat")
                && !agrees("watch_tv", "sleep")
                && !agrees("standing", "sleep")
        );
    }
}
