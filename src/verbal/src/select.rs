//! Which functions and conditions a sentence names, from the phrases found
//! in it: requested functions in order; an exclusive one ("remind") takes its
//! clause and the rest of the sentence as its content ("tell me where Carol is
//! and remind me to call her" is two requests; "remind me to take my pills" is
//! one); a general one ("bring something", "go") only without a specific one.

use crate::dictionary::{Dictionary, GeneralScope, Owner};
use crate::matcher::{Hit, Matched};

pub(crate) struct Selection {
    /// Function indices, each with the phrase that asked for it.
    pub functions: Vec<(usize, Option<Hit>)>,
    /// Condition indices stated and not negated, each with its phrase.
    pub conditions: Vec<(usize, Hit)>,
}

pub(crate) fn select(dict: &Dictionary, matched: &Matched) -> Selection {
    let mut functions: Vec<(usize, Option<Hit>)> = Vec::new();
    let mut conditions: Vec<(usize, Hit)> = Vec::new();
    for h in matched.hits.iter().filter(|h| !h.negated) {
        match h.owner {
            Owner::Function(f) if !functions.iter().any(|(g, _)| *g == f) => {
                functions.push((f, Some(*h)))
            }
            Owner::Condition(c) => conditions.push((c, *h)),
            _ => {}
        }
    }
    let clause = |h: &Hit| matched.clause_of[h.start];
    if matched.hits.iter().any(|h| h.owner == Owner::Recovered && !h.negated) {
        conditions.clear();
    }
    if let Some(&(f, Some(x))) = functions.iter().find(|(f, _)| dict.function(*f).exclusive) {
        // Its clause and what follows are its content, except a later clause that
        // starts with a request of its own ("remind me at 3 and bring me a coffee").
        let from = clause(&x);
        // Later clauses that open with a verb of their own ("bring", "go", "can you").
        let opening: Vec<usize> = matched
            .hits
            .iter()
            .filter(|h| clause(h) > from && matched.starts_clause(h))
            .filter(|h| match h.owner {
                Owner::Function(g) => dict.function(g).general,
                Owner::Request => true,
                _ => false,
            })
            .map(&clause)
            .collect();
        let own_request = |h: &Hit| opening.contains(&clause(h));
        functions
            .retain(|(g, h)| *g == f || h.is_some_and(|h| clause(&h) < from || own_request(&h)));
        conditions.retain(|(_, h)| clause(h) < from);
    }
    // A general function gives way to a specific one (not to a question
    // answered on the spot) in the sentence, or in its clause.
    let specific: Vec<usize> = functions
        .iter()
        .filter(|(f, _)| !dict.function(*f).general && dict.function(*f).answer.is_none())
        .filter_map(|(_, h)| h.map(|h| matched.clause_of[h.start]))
        .collect();
    functions.retain(|(f, h)| {
        let entry = dict.function(*f);
        let clause = h.map(|h| matched.clause_of[h.start]);
        !entry.general
            || match entry.general_scope {
                GeneralScope::Sentence => specific.is_empty(),
                GeneralScope::Clause => !clause.is_some_and(|c| specific.contains(&c)),
            }
    });
    Selection { functions, conditions }
}
