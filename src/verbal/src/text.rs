//! Words for keyword matching: lower case, punctuation as clause breaks,
//! and a small suffix stemmer so "headaches", "coughing" or "needed" meet
//! the dictionary's "headache", "cough", "need". The dictionary's phrases
//! go through the same steps, so the stems only have to be consistent, not
//! real English roots.

/// One word of a sentence, stemmed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Word {
    pub stem: String,
    /// A clause ended just before this word (after `,` `.` `;` `:` `!` `?`
    /// or a bracket): negation and phrases do not reach across it.
    pub break_before: bool,
}

/// Split a text into stemmed words.
pub fn words(text: &str) -> Vec<Word> {
    let mut out = Vec::new();
    let mut current = String::new();
    let mut pending_break = false;
    let flush = |current: &mut String, pending_break: &mut bool, out: &mut Vec<Word>| {
        // Apostrophes only count inside a word ("don't", "bob's").
        let w = current.trim_matches('\'');
        if !w.is_empty() {
            out.push(Word {
                stem: stem(w),
                break_before: std::mem::take(pending_break) && !out.is_empty(),
            });
        }
        current.clear();
    };
    for c in text.chars() {
        if c.is_alphanumeric() {
            current.extend(c.to_lowercase());
        } else if c == '\'' || c == '\u{2019}' {
            current.push('\'');
        } else {
            flush(&mut current, &mut pending_break, &mut out);
            if matches!(c, ',' | '.' | ';' | ':' | '!' | '?' | '(' | ')' | '\n') {
                pending_break = true;
            }
        }
    }
    flush(&mut current, &mut pending_break, &mut out);
    out
}

/// Stem one lower-case word (see the module docs).
pub fn stem(word: &str) -> String {
    let w = word.strip_suffix("'s").unwrap_or(word).trim_end_matches('\'');
    let mut s = w.to_string();
    // "here" is not "her".
    if s.chars().count() <= 3 || s == "here" {
        return s;
    }
    // Plurals and third person.
    if s.ends_with("ies") && s.len() > 4 {
        s.truncate(s.len() - 3);
        s.push('y');
    } else if s.ends_with("sses") {
        s.truncate(s.len() - 2);
    } else if s.ends_with('s') && !(s.ends_with("ss") || s.ends_with("us") || s.ends_with("is")) {
        s.truncate(s.len() - 1);
    }
    // Progressive and past forms.
    if s.ends_with("ing") && s.len() >= 6 {
        s.truncate(s.len() - 3);
        undouble(&mut s);
    } else if s.ends_with("ed") && s.len() >= 5 {
        s.truncate(s.len() - 2);
        undouble(&mut s);
    }
    // A final silent e ("ache" / "aching").
    if s.ends_with('e') && s.len() > 3 {
        s.truncate(s.len() - 1);
    }
    s
}

/// "stopp" -> "stop", but keep "fall", "kiss", "buzz".
fn undouble(s: &mut String) {
    let b = s.as_bytes();
    let n = b.len();
    if n >= 3
        && b[n - 1] == b[n - 2]
        && b[n - 1].is_ascii_alphabetic()
        && !b"aeiouslz".contains(&b[n - 1])
    {
        s.truncate(n - 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stems(t: &str) -> Vec<String> {
        words(t).into_iter().map(|w| w.stem).collect()
    }

    #[test]
    fn inflections_meet() {
        for (a, b) in [
            ("headache", "headaches"),
            ("ache", "aching"),
            ("cough", "coughing"),
            ("need", "needed"),
            ("fall", "falling"),
            ("stop", "stopped"),
            ("pill", "pills"),
            ("glass", "glasses"),
            ("medicine", "medicines"),
            ("bob", "Bob's"),
            ("play", "playing"),
        ] {
            assert_eq!(stem(a), stem(&b.to_lowercase()), "{a} / {b}");
        }
        assert_eq!(stem("this"), "this");
        assert_eq!(stem("bring"), "bring");
    }

    #[test]
    fn punctuation_breaks_clauses() {
        let w = words("No, I  FELL\u{2019}s down!  Sore-throat");
        assert_eq!(
            stems("No, I  FELL down!  Sore-throat"),
            ["no", "i", "fell", "down", "sor", "throat"]
        );
        assert!(w[1].break_before && !w[2].break_before && w[4].break_before && !w[0].break_before);
        assert_eq!(stems("don't 'hello'"), ["don't", "hello"]);
        assert!(words("?!").is_empty());
    }
}
