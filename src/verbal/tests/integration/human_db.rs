//! The Human database: round trip, mode 0600, atomic replacement, clear
//! errors naming file and field, register / update / lookup.

use crate::common;

use considerate_verbal::{Gender, Human, HumanDb, Registered, VerbalError};
use std::path::Path;

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn load_err(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "people.yaml", text);
    let e = HumanDb::load(&p).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("people.yaml"), "the error names the file: {msg}");
    msg
}

#[test]
fn round_trip_keeps_every_field() {
    let db = common::household();
    assert_eq!(db.len(), 5);
    let alex = db.by_device("10.0.0.11").unwrap();
    assert_eq!(alex.name, "Alex");
    assert_eq!(alex.gender, Some(Gender::Male));
    assert_eq!(alex.age, Some(34));
    assert_eq!(alex.shirt_color, vec![3]);
    assert_eq!(alex.location, Some(0));
    assert_eq!(alex.activity.as_deref(), Some("working"));
    assert_eq!(alex.schedules, vec!["09:00 work in the office".to_string()]);

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("people.yaml");
    db.save(&path).unwrap();
    let again = HumanDb::load(&path).unwrap();
    assert_eq!(again, db);
    assert_eq!(again.people(), db.people());
}

#[cfg(unix)]
#[test]
fn saved_file_is_private_and_replaced_atomically() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    // An existing world-readable file is replaced by a 0600 one.
    let path = write(dir.path(), "people.yaml", "people: []\n");
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o644)).unwrap();
    let mut db = HumanDb::new();
    db.register(Human::new("Fay", "10.0.0.20")).unwrap();
    db.save(&path).unwrap();
    let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);
    // No temporary file is left behind.
    let names: Vec<_> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, vec![std::ffi::OsString::from("people.yaml")]);
    assert_eq!(HumanDb::load(&path).unwrap().by_device("10.0.0.20").unwrap().name, "Fay");
}

#[test]
fn save_into_missing_folder_is_an_error_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let e = HumanDb::new().save(&dir.path().join("no/such/folder/people.yaml")).unwrap_err();
    assert!(matches!(e, VerbalError::Io { .. }), "{e}");
}

#[test]
fn corrupt_files_name_file_and_field() {
    // YAML syntax error.
    assert!(load_err("people: [ {name: Alex, device_address: 1").contains("people.yaml"));
    // Wrong type, with the field path from the parser.
    let m = load_err("people:\n  - {name: Alex, device_address: 10.0.0.1, age: old}\n");
    assert!(m.contains("age"), "{m}");
    // A misspelt field is refused, not ignored.
    let m = load_err("people:\n  - {name: Alex, device_adress: 10.0.0.1}\n");
    assert!(m.contains("device_adress"), "{m}");
    // Values out of range.
    let m = load_err("people:\n  - {name: Alex, device_address: 10.0.0.1, age: 200}\n");
    assert!(m.contains("people[0].age"), "{m}");
    let m = load_err("people:\n  - {name: Alex, device_address: 10.0.0.1, location: -3}\n");
    assert!(m.contains("people[0].location"), "{m}");
    let m =
        load_err("people:\n  - {name: Alex, device_address: 10.0.0.1, shirt_color: [1, 300]}\n");
    assert!(m.contains("shirt_color"), "{m}");
    let m = load_err("people:\n  - {name: '', device_address: 10.0.0.1}\n");
    assert!(m.contains("people[0].name"), "{m}");
    let m = load_err("people:\n  - {name: Alex, device_address: '10.0.0.1 x'}\n");
    assert!(m.contains("people[0].device_address"), "{m}");
    // Duplicates.
    let m = load_err(
        "people:\n  - {name: Alex, device_address: a}\n  - {name: alex, device_address: b}\n",
    );
    assert!(m.contains("people[1].name") && m.contains("people[0]"), "{m}");
    let m = load_err(
        "people:\n  - {name: Alex, device_address: a}\n  - {name: Bob, device_address: A}\n",
    );
    assert!(m.contains("people[1].device_address") && m.contains("Alex"), "{m}");
    // Not text, not a mapping, not there.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("people.yaml");
    std::fs::write(&p, [0xff, 0xfe, 0x00, 0x41]).unwrap();
    assert!(matches!(HumanDb::load(&p), Err(VerbalError::Parse { .. })));
    assert!(load_err("- just\n- a list\n").contains("people.yaml"));
    assert!(matches!(HumanDb::load(&dir.path().join("missing.yaml")), Err(VerbalError::Io { .. })));
}

#[test]
fn empty_file_is_an_empty_database() {
    assert!(HumanDb::from_yaml_str("", "x").unwrap().is_empty());
    assert!(HumanDb::from_yaml_str("# nobody yet\n", "x").unwrap().is_empty());
}

#[test]
fn register_update_and_lookup() {
    let mut db = common::household();
    // Unknown device: rejected with the reason.
    let e = db.by_device("192.168.1.50").unwrap_err();
    assert_eq!(e, VerbalError::UnknownDevice { address: "192.168.1.50".into() });
    assert!(e.to_string().contains("192.168.1.50"));

    let mut fay = Human::new("Fay", "192.168.1.50");
    fay.room = Some(5);
    assert_eq!(db.register(fay.clone()).unwrap(), Registered::Added);
    assert_eq!(db.by_device(" 192.168.1.50 ").unwrap().name, "Fay");
    assert_eq!(db.by_name("fay").unwrap().room, Some(5));

    // Same name again: an update; the old device address is released.
    fay.device_address = "192.168.1.51".into();
    fay.age = Some(70);
    assert_eq!(db.register(fay.clone()).unwrap(), Registered::Updated);
    assert!(db.by_device("192.168.1.50").is_err());
    assert_eq!(db.by_device("192.168.1.51").unwrap().age, Some(70));
    assert_eq!(db.len(), 6);

    // Someone else's device is refused, naming the owner.
    let e = db.register(Human::new("Gus", "10.0.0.11")).unwrap_err();
    assert!(e.to_string().contains("Alex"), "{e}");
    // An invalid record is refused with the field.
    let mut bad = Human::new("Gus", "10.0.0.30");
    bad.age = Some(130);
    let e = db.register(bad).unwrap_err().to_string();
    assert!(e.contains("register") && e.contains("age"), "{e}");
    assert!(db.by_name("Gus").is_none());

    // Live updates from visual perception.
    db.set_location("Dana", Some(5)).unwrap();
    db.set_activity("Dana", Some("watching tv".into())).unwrap();
    assert_eq!(db.by_name("Dana").unwrap().whereabouts(), Some(5));
    db.set_location("Dana", None).unwrap();
    assert_eq!(db.by_name("Dana").unwrap().whereabouts(), Some(1), "back to the room");
    assert!(db.set_location("Nobody", Some(1)).is_err());
    assert!(db.set_location("Dana", Some(-1)).is_err());
}

#[test]
fn register_and_save_keeps_memory_and_file_in_step() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("people.yaml");
    let mut db = common::household();
    assert_eq!(
        db.register_and_save(Human::new("Fay", "10.0.0.20"), &path).unwrap(),
        Registered::Added
    );
    assert_eq!(HumanDb::load(&path).unwrap(), db);
    // The file cannot be written: the record is not kept in memory either.
    let unwritable = dir.path().join("missing/people.yaml");
    assert!(db.register_and_save(Human::new("Gus", "10.0.0.21"), &unwritable).is_err());
    assert!(db.by_name("Gus").is_none());
    // An invalid record touches neither.
    assert!(db.register_and_save(Human::new("", "10.0.0.22"), &path).is_err());
    assert_eq!(HumanDb::load(&path).unwrap(), db);
}
