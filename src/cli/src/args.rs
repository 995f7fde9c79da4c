//! A small flag parser: `--name value` pairs and boolean `--flag`s, with
//! clear errors for unknown flags and missing or malformed values.
use crate::error::{CliError, Result};

use std::collections::HashMap;
use std::str::FromStr;

pub struct Args {
    values: HashMap<String, String>,
    flags: Vec<String>,
}

impl Args {
    /// `valued`: flags that take a value; `boolean`: flags that do not.
    pub fn parse(argv: &[String], valued: &[&str], boolean: &[&str]) -> Result<Args> {
        let mut values = HashMap::new();
        let mut flags = Vec::new();
        let mut it = argv.iter();
        while let Some(a) = it.next() {
            let (name, inline) = match a.split_once('=') {
                Some((n, v)) if n.starts_with("--") => (n, Some(v.to_string())),
                _ => (a.as_str(), None),
            };
            if valued.contains(&name) {
                let v = match inline {
                    Some(v) => v,
                    None => it
                        .next()
                        .ok_or_else(|| CliError::usage(format!("{name} needs a value")))?
                        .clone(),
                };
                values.insert(name.to_string(), v);
            } else if boolean.contains(&name) && inline.is_none() {
                flags.push(name.to_string());
            } else {
                return Err(CliError::usage(format!("unknown argument {a:?}")));
            }
        }
        Ok(Args { values, flags })
    }

    pub fn flag(&self, name: &str) -> bool {
        self.flags.iter().any(|f| f == name)
    }

    pub fn string(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(String::as_str)
    }

    pub fn get<T: FromStr>(&self, name: &str, default: T) -> Result<T> {
        match self.values.get(name) {
            None => Ok(default),
            Some(v) => v
                .parse()
                .map_err(|_| CliError::usage(format!("{name}: {v:?} is not a valid value"))),
        }
    }
}
