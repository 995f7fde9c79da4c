//! Questions the robot answers at once, where it is (no instruction): the time,
//! the date, someone's schedule from the Human database, where a registered
//! person was last seen. What it cannot know (the weather) it says plainly.

use crate::dictionary::AnswerKind;
use crate::human::Human;
use crate::moment::Moment;
use crate::places::Places;

/// The spoken answer to `kind`, asked by `speaker` about `about`.
pub(crate) fn answer(
    kind: AnswerKind,
    moment: &Moment,
    speaker: &Human,
    about: &Human,
    places: &Places,
) -> String {
    let yours = about.name == speaker.name;
    match kind {
        AnswerKind::Time => match &moment.local {
            Some(t) => format!("It is {}.", t.clock()),
            None => "I do not know the time: my clock is not set.".into(),
        },
        AnswerKind::Date => match &moment.local {
            Some(t) => format!("Today is {}.", t.date()),
            None => "I do not know the date: my clock is not set.".into(),
        },
        AnswerKind::Schedule => {
            let whose = if yours { "your".to_string() } else { format!("{}'s", about.name) };
            if about.schedules.is_empty() {
                format!("I have no schedule for {}.", if yours { "you" } else { &about.name })
            } else {
                let mut s = format!("{}{} schedule: ", whose[..1].to_uppercase(), &whose[1..]);
                s.push_str(&about.schedules.join("; "));
                s.push('.');
                s
            }
        }
        AnswerKind::Weather => "I cannot tell you the weather: I have no weather service.".into(),
        AnswerKind::Location => match (about.location, about.room) {
            (Some(n), _) => format!("{} was last seen in {}.", about.name, places.spoken_name(n)),
            (None, Some(r)) => format!(
                "I have not seen {} yet; {}'s room is {}.",
                about.name,
                about.name,
                places.spoken_name(r)
            ),
            (None, None) => format!("I do not know where {} is.", about.name),
        },
    }
}
