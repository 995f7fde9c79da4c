//! Times in a sentence, for timed instructions (a reminder "at eight", "in 20
//! minutes", "tomorrow morning at 9", "at 5:45 pm", "at noon"): how many seconds
//! from now it is due. A time of day needs the local clock; a bare hour without
//! am/pm is the next one to come ("at eight" at 10:00 is 20:00), after
//! "tomorrow" a morning hour from 6 on.

const DAY: f64 = 86_400.0;

/// When a timed instruction is due.
#[derive(Debug, Clone, PartialEq)]
pub struct When {
    /// Seconds from now (>= 0).
    pub delay_s: f64,
    /// How the robot says it: "at 20:00", "in 20 minutes".
    pub spoken: String,
}

fn tokens(text: &str) -> Vec<String> {
    let lower = text.to_lowercase().replace("p.m.", "pm").replace("a.m.", "am");
    lower
        .split(|c: char| !(c.is_alphanumeric() || c == ':' || c == '\''))
        .map(|t| t.trim_matches(|c| c == ':' || c == '\'').trim_end_matches("'s").to_string())
        .filter(|t| !t.is_empty())
        .collect()
}

fn small_number(word: &str) -> Option<u32> {
    const WORDS: [&str; 21] = [
        "zero",
        "one",
        "two",
        "three",
        "four",
        "five",
        "six",
        "seven",
        "eight",
        "nine",
        "ten",
        "eleven",
        "twelve",
        "thirteen",
        "fourteen",
        "fifteen",
        "sixteen",
        "seventeen",
        "eighteen",
        "nineteen",
        "twenty",
    ];
    if let Ok(n) = word.parse::<u32>() {
        return Some(n);
    }
    if let Some(n) = WORDS.iter().position(|w| *w == word) {
        return Some(n as u32);
    }
    match word {
        "thirty" => Some(30),
        "forty" => Some(40),
        "fifty" => Some(50),
        "sixty" => Some(60),
        "ninety" => Some(90),
        _ => None,
    }
}

/// A number of one or two words at `t[i]` ("twenty five"): value and words used.
fn number(t: &[String], i: usize) -> Option<(u32, usize)> {
    let first = small_number(t.get(i)?)?;
    if first >= 20 && first % 10 == 0 {
        if let Some(unit) =
            t.get(i + 1).and_then(|w| small_number(w)).filter(|u| (1..10).contains(u))
        {
            return Some((first + unit, 2));
        }
    }
    Some((first, 1))
}

/// "in 20 minutes", "in an hour", "in half an hour": seconds.
fn relative(t: &[String]) -> Option<(f64, String)> {
    let unit = |w: &str| match w {
        "minute" | "minutes" | "min" | "mins" => Some(60.0),
        "hour" | "hours" | "hr" | "hrs" => Some(3600.0),
        _ => None,
    };
    for i in 0..t.len() {
        if t[i] != "in" {
            continue;
        }
        let rest: Vec<&str> = t[i + 1..].iter().map(String::as_str).take(5).collect();
        let (amount, unit_at) = match rest.as_slice() {
            ["half", "an", "hour", ..] | ["half", "a", "hour", ..] => (0.5, 2),
            ["a", "quarter", "of", "an", "hour", ..] | ["quarter", "of", "an", "hour", ..] => {
                (0.25, rest.iter().position(|w| *w == "hour").unwrap_or(0))
            }
            ["a", "few", _, ..] => (5.0, 2),
            ["a", "couple", "of", _, ..] => (2.0, 3),
            ["an", _, ..] | ["a", _, ..] => (1.0, 1),
            _ => match number(t, i + 1) {
                Some((n, used)) => (n as f64, used),
                None => continue,
            },
        };
        if let Some(u) = rest.get(unit_at).and_then(|w| unit(w)) {
            // "an hour and a half".
            let half =
                t[i + 1..].get(unit_at + 1..unit_at + 4).is_some_and(|w| w == ["and", "a", "half"]);
            let s = (amount + if half { 0.5 } else { 0.0 }) * u;
            let minutes = (s / 60.0).round() as u64;
            let spoken = if minutes % 60 == 0 && minutes >= 60 {
                let h = minutes / 60;
                format!("in {h} hour{}", if h == 1 { "" } else { "s" })
            } else {
                format!("in {minutes} minute{}", if minutes == 1 { "" } else { "s" })
            };
            return Some((s, spoken));
        }
    }
    None
}

/// A clock time in the tokens: (hour 0..=23 or 1..=12, minute, Some(pm) when said).
fn clock_time(t: &[String]) -> Option<(u32, u32, Option<bool>)> {
    let has = |w: &str| t.iter().any(|x| x == w);
    if has("noon") || has("midday") {
        return Some((12, 0, Some(true)));
    }
    if has("midnight") {
        return Some((0, 0, Some(false)));
    }
    let meridiem = |w: Option<&String>| match w.map(String::as_str) {
        Some("pm") => Some(true),
        Some("am") => Some(false),
        _ => None,
    };
    for i in 0..t.len() {
        let w = t[i].as_str();
        // "5:45", "17:30".
        if let Some((h, m)) = w.split_once(':') {
            if let (Ok(h), Ok(m)) = (h.parse::<u32>(), m.parse::<u32>()) {
                if h < 24 && m < 60 {
                    return Some((h, m, meridiem(t.get(i + 1))));
                }
            }
        }
        // "8pm", "7am".
        for (suffix, pm) in [("pm", true), ("am", false)] {
            if let Some(h) = w.strip_suffix(suffix).and_then(|h| h.parse::<u32>().ok()) {
                if (1..=12).contains(&h) {
                    return Some((h, 0, Some(pm)));
                }
            }
        }
        // "half past ten", "quarter past two", "quarter to nine".
        if (w == "half" || w == "quarter")
            && matches!(t.get(i + 1).map(String::as_str), Some("past" | "to"))
        {
            if let Some((h, _)) = number(t, i + 2).filter(|(h, _)| (1..=12).contains(h)) {
                let past = t[i + 1] == "past";
                let m = if w == "half" { 30 } else { 15 };
                let (h, m) = if past { (h, m) } else { (if h == 1 { 12 } else { h - 1 }, 60 - m) };
                return Some((h, m, meridiem(t.get(i + 3))));
            }
        }
        // "at eight", "at 3 pm", "at seven thirty", "8 o'clock".
        let after_at = i > 0 && (t[i - 1] == "at" || t[i - 1] == "for" || t[i - 1] == "by");
        if let Some((h, used)) = number(t, i).filter(|(h, _)| *h < 24) {
            let next = t.get(i + used);
            // "for 20 minutes" is how long, not when.
            if next.is_some_and(|n| {
                n.starts_with("minute") || n.starts_with("hour") || n.starts_with("day")
            }) {
                continue;
            }
            let oclock = next.is_some_and(|n| n == "o'clock" || n == "oclock");
            let pm = meridiem(next);
            if !(after_at || oclock || pm.is_some()) || h > 23 {
                continue;
            }
            let mut m = 0;
            let mut k = i + used;
            if pm.is_none() && !oclock {
                if let Some((mm, u)) = number(t, k).filter(|(mm, _)| *mm < 60 && *mm >= 10) {
                    m = mm;
                    k += u;
                }
            }
            return Some((h, m, pm.or_else(|| meridiem(t.get(k)))));
        }
    }
    None
}

/// Find a time in `text`; `day_s`: seconds since local midnight now (None: the
/// robot has no clock, so only "in ..." times are understood).
pub fn find(text: &str, day_s: Option<f64>) -> Option<When> {
    let t = tokens(text);
    if let Some((delay_s, spoken)) = relative(&t) {
        return Some(When { delay_s, spoken });
    }
    let (h, m, mut pm) = clock_time(&t)?;
    let now = day_s?;
    let has = |w: &str| t.iter().any(|x| x == w);
    let phrase = |a: &str, b: &str| t.windows(2).any(|p| p[0] == a && p[1] == b);
    if pm.is_none() && h <= 12 {
        if has("tonight") || has("evening") || has("afternoon") {
            pm = Some(true);
        } else if has("morning") {
            pm = Some(false);
        }
    }
    let tomorrow = has("tomorrow");
    let hour_of = |h: u32, pm: bool| (h % 12 + if pm { 12 } else { 0 }) as f64;
    let target = match pm {
        _ if h > 12 => h as f64 * 3600.0 + m as f64 * 60.0,
        Some(p) => hour_of(h, p) * 3600.0 + m as f64 * 60.0,
        None if tomorrow => hour_of(h, h < 6) * 3600.0 + m as f64 * 60.0,
        None => {
            // The next of h:mm and (h+12):mm to come.
            let am = hour_of(h, false) * 3600.0 + m as f64 * 60.0;
            let candidates = [am, am + DAY / 2.0, am + DAY];
            *candidates.iter().find(|&&c| c > now).unwrap_or(&(am + DAY))
        }
    };
    let mut delay = target - now;
    if tomorrow || phrase("next", "day") {
        delay += DAY;
    }
    while delay < 0.0 {
        delay += DAY;
    }
    let clock = target % DAY;
    let spoken = format!(
        "{}at {:02}:{:02}",
        if tomorrow { "tomorrow " } else { "" },
        (clock / 3600.0) as u32,
        ((clock % 3600.0) / 60.0) as u32
    );
    Some(When { delay_s: delay, spoken })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEN: f64 = 10.0 * 3600.0;

    fn minutes(text: &str) -> Option<f64> {
        find(text, Some(TEN)).map(|w| w.delay_s / 60.0)
    }

    #[test]
    fn times_of_day_and_delays() {
        for (text, m) in [
            ("remind me at eight", 600.0),
            ("at 3 pm please", 300.0),
            ("tonight at nine", 660.0),
            ("tomorrow at 7", 1260.0),
            ("in 20 minutes", 20.0),
            ("in an hour", 60.0),
            ("in half an hour", 30.0),
            ("in two hours", 120.0),
            ("at noon", 120.0),
            ("at half past ten", 30.0),
            ("at 5:45 pm", 465.0),
            ("tomorrow morning at 9", 1380.0),
            ("at 11", 60.0),
            ("at 6 p.m.", 480.0),
            ("at seven thirty", 570.0),
            ("at 8 o'clock", 600.0),
            ("at quarter to nine", 645.0),
            ("in twenty five minutes", 25.0),
            ("set an alarm for seven tomorrow", 1260.0),
            ("in an hour's time", 60.0),
            ("in an hour and a half", 90.0),
        ] {
            assert_eq!(minutes(text), Some(m), "{text}");
        }
        assert_eq!(minutes("take my pills"), None);
        assert_eq!(minutes("I'm at home"), None);
        assert_eq!(minutes("play for 20 minutes"), None);
        assert_eq!(find("at eight", None), None, "a time of day needs the clock");
        assert_eq!(find("in 5 minutes", None).unwrap().spoken, "in 5 minutes");
        assert_eq!(find("at eight", Some(TEN)).unwrap().spoken, "at 20:00");
    }
}
