//! Bad input is rejected with a reason, quickly, and never panics.

use crate::common;

use considerate_verbal::{
    Dictionary, HumanDb, SequentialIds, VerbalAnalyzer, VerbalError, MAX_TEXT_BYTES,
};
use std::time::{Duration, Instant};

const ALEX: &str = "10.0.0.11";

#[test]
fn empty_and_blank_text() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    for text in ["", "   ", "\n\t", "...", "?!", "\u{200b}"] {
        let e = a.analyze(&db, ALEX, text, 0.0, &mut ids).unwrap_err();
        assert_eq!(e, VerbalError::EmptyText, "{text:?}");
        assert!(!e.spoken().is_empty());
    }
    assert_eq!(ids.peek(), 1, "nothing allocated");
}

#[test]
fn ten_megabytes_are_refused_quickly() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    let huge = "chat with me ".repeat(10 * 1024 * 1024 / 13);
    let t = Instant::now();
    let e = a.analyze(&db, ALEX, &huge, 0.0, &mut ids).unwrap_err();
    let e2 = a.analyze_bytes(&db, ALEX, huge.as_bytes(), 0.0, &mut ids).unwrap_err();
    assert!(t.elapsed() < Duration::from_millis(50), "took {:?}", t.elapsed());
    assert!(matches!(e, VerbalError::TextTooLong { limit: MAX_TEXT_BYTES, .. }), "{e}");
    assert_eq!(e, e2);
    // At the limit it is still analysed.
    let at_limit = "I feel bad. ".repeat(MAX_TEXT_BYTES / 12);
    assert!(at_limit.len() <= MAX_TEXT_BYTES);
    assert!(a.analyze(&db, ALEX, &at_limit, 0.0, &mut ids).is_ok());
}

#[test]
fn invalid_utf8_bytes() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    let mut bytes = b"Chat with me ".to_vec();
    bytes.extend([0xc3, 0x28, 0xff]);
    let e = a.analyze_bytes(&db, ALEX, &bytes, 0.0, &mut ids).unwrap_err();
    assert_eq!(e, VerbalError::InvalidUtf8 { valid_up_to: 13 });
    // Good bytes go through the same path.
    let ok =
        a.analyze_bytes(&db, ALEX, "Chat with me, I feel bad.".as_bytes(), 0.0, &mut ids).unwrap();
    assert_eq!(ok.functions, vec!["chat".to_string()]);
}

#[test]
fn unknown_device_is_rejected_before_anything_else() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    for device in ["10.0.0.99", "", "   "] {
        let e = a.analyze(&db, device, "Bring my medicine", 0.0, &mut ids).unwrap_err();
        assert!(matches!(e, VerbalError::UnknownDevice { .. }), "{e}");
        let e = a.analyze_bytes(&db, device, &[0xff], 0.0, &mut ids).unwrap_err();
        assert!(matches!(e, VerbalError::UnknownDevice { .. }), "{e}");
    }
    let empty = HumanDb::new();
    assert!(matches!(
        a.analyze(&empty, ALEX, "hi", 0.0, &mut ids),
        Err(VerbalError::UnknownDevice { .. })
    ));
    assert_eq!(ids.peek(), 1);
}

#[test]
fn bad_time_is_rejected() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    for t in [f64::NAN, -1.0, f64::INFINITY] {
        assert!(matches!(
            a.analyze(&db, ALEX, "chat", t, &mut ids),
            Err(VerbalError::Invalid { .. })
        ));
    }
}

#[test]
fn odd_text_never_panics() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    // A fixed pseudo-random walk over characters VADER and the matcher treat specially.
    let alphabet: Vec<char> =
        "aZ ,.!?'’-:;()\n\t0 n't NOT but kind of at least 😀 🙁 é ß İ ﬁ \u{0}\u{7f}\u{feff}"
            .chars()
            .collect();
    let mut state: u64 = 0x9e3779b97f4a7c15;
    for n in 0..2000 {
        let len = n % 40;
        let s: String = (0..len)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                alphabet[(state % alphabet.len() as u64) as usize]
            })
            .collect();
        match a.analyze(&db, ALEX, &s, 0.0, &mut ids) {
            Ok(r) => assert!(!r.reply.is_empty()),
            Err(e) => assert_eq!(e, VerbalError::EmptyText, "{s:?}"),
        }
    }
}

#[test]
fn random_bytes_never_panic() {
    let (db, a) = (common::household(), VerbalAnalyzer::default());
    let mut ids = SequentialIds::starting_at(1);
    let mut state: u64 = 0x2545f4914f6cdd1d;
    let (mut ok, mut bad_utf8) = (0, 0);
    for n in 0..3000 {
        let bytes: Vec<u8> = (0..n % 64)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                // Mostly ASCII letters and spaces, sometimes any byte.
                let b = (state >> 24) as u8;
                if b < 200 {
                    b"abcdefghij klmnopqrst uvwxyz,.!'"[(b % 32) as usize]
                } else {
                    b
                }
            })
            .collect();
        match a.analyze_bytes(&db, ALEX, &bytes, 0.0, &mut ids) {
            Ok(_) => ok += 1,
            Err(VerbalError::InvalidUtf8 { valid_up_to }) => {
                assert!(std::str::from_utf8(&bytes[..valid_up_to]).is_ok());
                bad_utf8 += 1;
            }
            Err(VerbalError::EmptyText) => {}
            Err(e) => panic!("{bytes:?}: unexpected {e}"),
        }
    }
    assert!(ok > 100 && bad_utf8 > 100, "both kinds were exercised: {ok} ok, {bad_utf8} invalid");
}

#[test]
fn bad_dictionary_files_name_file_and_field() {
    let base = considerate_verbal::dictionary::DEFAULT_YAML;
    let check = |text: String, field: &str| {
        let e = Dictionary::from_yaml_str(&text, "my_keywords.yaml").unwrap_err().to_string();
        assert!(e.contains("my_keywords.yaml") && e.contains(field), "want {field}: {e}");
    };
    check("functions: [".into(), "my_keywords.yaml");
    check(base.replace("negation_window: 4", "negation_window: 0"), "negation_window");
    check(base.replace("duration: 60", "duration: -60"), "functions[0].duration");
    check(
        base.replace("{target_state} may need to chat.", "{who} may need to chat."),
        "functions[0].reply",
    );
    check(
        base.replace("function: bring_water\n  - name: cough", "function: fly\n  - name: cough"),
        "conditions[2].function",
    );
    check(
        base.replace("[chat, talk to me", "[chat, headache, talk to me"),
        "conditions[0].phrases[0]",
    );
    check(
        base.replace(
            "reply: \"I will remind {target} {when}.\"",
            "reply: \"I will remind {target} {when}.\"\n    colour: red",
        ),
        "colour",
    );
    check(
        base.replace(
            "priority: physical\n    target: mentioned\n    duration: 30",
            "priority: urgent\n    target: mentioned\n    duration: 30",
        ),
        "urgent",
    );
    check(base.replace("[chat, talk to me", "[the, talk to me"), "functions[0].phrases[0]");
    // A file that is not there.
    let e = Dictionary::load(std::path::Path::new("no/such/keywords.yaml")).unwrap_err();
    assert!(matches!(e, VerbalError::Io { .. }) && e.to_string().contains("keywords.yaml"));
    // The shipped file on disk is the built-in one.
    let on_disk = Dictionary::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/keywords.yaml"),
    )
    .unwrap();
    assert_eq!(on_disk.spec, Dictionary::default_dictionary().spec);
}
