//! JUnit XML for Rust rostest nodes: rostest passes `--gtest_output=xml:PATH` and reads the
//! results from PATH (no file means the test node failed to report: exit 1 from rostest).

/// One test case result.
pub struct Case {
    pub name: String,
    pub failure: Option<String>,
    pub seconds: f64,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The path from `--gtest_output=xml:PATH` among the process arguments, if any.
pub fn output_path(args: &[String]) -> Option<String> {
    args.iter().find_map(|a| a.strip_prefix("--gtest_output=xml:").map(str::to_string))
}

/// Render a JUnit document for `suite`.
pub fn render(suite: &str, cases: &[Case]) -> String {
    let failures = cases.iter().filter(|c| c.failure.is_some()).count();
    let total: f64 = cases.iter().map(|c| c.seconds).sum();
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" time=\"{:.3}\">\n",
        esc(suite), cases.len(), failures, total
    );
    for c in cases {
        s += &format!(
            "  <testcase classname=\"{}\" name=\"{}\" time=\"{:.3}\"",
            esc(suite),
            esc(&c.name),
            c.seconds
        );
        match &c.failure {
            None => s += "/>\n",
            Some(m) => {
                s += &format!(
                    ">\n    <failure message=\"{}\">{}</failure>\n  </testcase>\n",
                    esc(m),
                    esc(m)
                )
            }
        }
    }
    s += "</testsuite>\n";
    s
}

/// Write the JUnit file where rostest asked for it (or nowhere when run by hand) and
/// return the process exit status: 0 if every case passed.
pub fn finish(suite: &str, cases: &[Case]) -> i32 {
    let args: Vec<String> = std::env::args().collect();
    for c in cases {
        match &c.failure {
            None => println!("[PASS] {}", c.name),
            Some(m) => println!("[FAIL] {}: {}", c.name, m),
        }
    }
    if let Some(path) = output_path(&args) {
        if let Some(dir) = std::path::Path::new(&path).parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        if let Err(e) = std::fs::write(&path, render(suite, cases)) {
            eprintln!("{suite}: cannot write JUnit results to {path}: {e}");
            return 1;
        }
    }
    if cases.iter().all(|c| c.failure.is_none()) {
        0
    } else {
        1
    }
}

/// Run a named check, timing it and catching panics as failures.
pub fn run<E: std::fmt::Display>(name: &str, f: impl FnOnce() -> Result<(), E>) -> Case {
    let t = std::time::Instant::now();
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    let failure = match r {
        Ok(Ok(())) => None,
        Ok(Err(e)) => Some(e.to_string()),
        Err(p) => Some(
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic".into()),
        ),
    };
    Case { name: name.to_string(), failure, seconds: t.elapsed().as_secs_f64() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_failures_and_finds_path() {
        let cases = vec![
            Case { name: "a".into(), failure: None, seconds: 0.5 },
            Case { name: "b<".into(), failure: Some("x & y".into()), seconds: 0.25 },
        ];
        let x = render("s", &cases);
        assert!(x.contains("tests=\"2\" failures=\"1\""));
        assert!(x.contains("name=\"b&lt;\""));
        assert!(x.contains("x &amp; y"));
        let args = vec!["n".to_string(), "--gtest_output=xml:/tmp/r.xml".to_string()];
        assert_eq!(output_path(&args).as_deref(), Some("/tmp/r.xml"));
    }
}
