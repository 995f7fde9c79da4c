//! The short sentence the robot says back ("Alex feels bad and may need to
//! chat."), from the dictionary's templates.

/// Fill `{source}`, `{target}` and `{target_state}` in one pass (so a name
/// that itself contains braces is never substituted again). The templates
/// were checked when the dictionary was loaded.
pub fn fill(template: &str, source: &str, target: &str, target_state: &str) -> String {
    fill_all(
        template,
        &[("{target_state}", target_state), ("{source}", source), ("{target}", target)],
    )
}

/// Fill each `(placeholder, value)` in one pass; an unknown `{` stays as it is.
pub fn fill_all(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len() + 32);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open..];
        let (value, len) = values
            .iter()
            .find(|(p, _)| after.starts_with(p))
            .map(|(p, v)| (*v, p.len()))
            .unwrap_or(("{", 1));
        out.push_str(value);
        rest = &after[len..];
    }
    out.push_str(rest);
    out
}

/// "Alex has a headache and" / "Alex feels bad and" / "Alex".
pub fn target_state(target: &str, states: &[&str]) -> String {
    let states: Vec<&str> = states.iter().copied().filter(|s| !s.trim().is_empty()).collect();
    match states.as_slice() {
        [] => target.to_string(),
        [one] => format!("{target} {one} and"),
        [first @ .., last] => format!("{target} {}, {last} and", first.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_read_naturally() {
        assert_eq!(
            fill(
                "{target_state} may need to chat.",
                "Alex",
                "Alex",
                &target_state("Alex", &["feels bad"])
            ),
            "Alex feels bad and may need to chat."
        );
        assert_eq!(target_state("Bob", &[]), "Bob");
        assert_eq!(
            fill("{source} asks about {target}.", "{target}", "Bob", ""),
            "{target} asks about Bob."
        );
        assert_eq!(
            target_state("Bob", &["has a fever", "", "has a cough"]),
            "Bob has a fever, has a cough and"
        );
    }
}
