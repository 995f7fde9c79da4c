//! The ROS side of verbal perception (node `verbal_perception`): reading spoken
//! text from raw message bytes (so that invalid UTF-8 reaches the analyser and is
//! answered, instead of being dropped by the deserialiser), and the conversions between
//! considerate_msgs and `considerate_verbal`.

use crate::error::{Error, Result};
use considerate_planning::InstructionSpec;
use considerate_verbal::{Gender, Human};
use rosrust_msg::considerate_msgs::{
    Human as HumanMsg, Instruction as InstructionMsg, RegisterHumanReq, UpdateHumanReq,
};
use std::io::Read;
use std::marker::PhantomData;

/// A message of type `T` kept as its serialised bytes: it subscribes with `T`'s type
/// and md5sum, and decoding never fails, so the node sees every message it is sent.
pub struct Raw<T> {
    pub bytes: Vec<u8>,
    kind: PhantomData<fn() -> T>,
}

impl<T> Raw<T> {
    pub fn new(bytes: Vec<u8>) -> Raw<T> {
        Raw { bytes, kind: PhantomData }
    }
}

impl<T> Clone for Raw<T> {
    fn clone(&self) -> Self {
        Raw::new(self.bytes.clone())
    }
}
impl<T> Default for Raw<T> {
    fn default() -> Self {
        Raw::new(Vec::new())
    }
}
impl<T> PartialEq for Raw<T> {
    fn eq(&self, other: &Self) -> bool {
        self.bytes == other.bytes
    }
}
impl<T> std::fmt::Debug for Raw<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Raw({} bytes)", self.bytes.len())
    }
}

impl<T: rosrust::Message> rosrust::Message for Raw<T> {
    fn msg_definition() -> String {
        T::msg_definition()
    }
    fn md5sum() -> String {
        T::md5sum()
    }
    fn msg_type() -> String {
        T::msg_type()
    }
}

impl<T: rosrust::Message> rosrust::RosMsg for Raw<T> {
    fn encode<W: std::io::Write>(&self, mut w: W) -> std::io::Result<()> {
        w.write_all(&self.bytes)
    }
    fn decode<R: Read>(mut r: R) -> std::io::Result<Self> {
        let mut bytes = Vec::new();
        r.read_to_end(&mut bytes)?;
        Ok(Raw::new(bytes))
    }
}

/// A cursor over ROS-serialised bytes (little-endian; a string is a u32 length and bytes).
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn u32(&mut self, field: &str) -> Result<u32> {
        let b = self.take(4, field)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn take(&mut self, n: usize, field: &str) -> Result<&'a [u8]> {
        if self.bytes.len() - self.at < n {
            return Err(Error::message(
                "malformed message",
                format!(
                    "{field} needs {n} bytes at offset {}, only {} left",
                    self.at,
                    self.bytes.len() - self.at
                ),
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    /// A string's bytes, not checked for UTF-8.
    fn string(&mut self, field: &str) -> Result<&'a [u8]> {
        let n = self.u32(field)? as usize;
        self.take(n, field)
    }
}

/// `considerate_msgs/SpokenText`, with its strings still as bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct SpokenBytes {
    pub stamp: rosrust::Time,
    pub device_address: Vec<u8>,
    pub text: Vec<u8>,
}

/// Parse the body of a `considerate_msgs/SpokenText` (Header, device_address, text).
pub fn parse_spoken_text(bytes: &[u8]) -> Result<SpokenBytes> {
    let mut r = Reader { bytes, at: 0 };
    let _seq = r.u32("header.seq")?;
    let sec = r.u32("header.stamp")?;
    let nsec = r.u32("header.stamp")?;
    let _frame = r.string("header.frame_id")?;
    let device_address = r.string("device_address")?.to_vec();
    let text = r.string("text")?.to_vec();
    Ok(SpokenBytes { stamp: rosrust::Time { sec, nsec }, device_address, text })
}

/// Parse the body of a `std_msgs/String`: its bytes, not checked for UTF-8.
pub fn parse_string(bytes: &[u8]) -> Result<&[u8]> {
    Reader { bytes, at: 0 }.string("data")
}

/// The message for an instruction the analyser produced (report-back fields empty).
pub fn instruction_msg(x: &InstructionSpec) -> Result<InstructionMsg> {
    let what = || format!("instruction {}", x.id);
    let fits = |v: i64, field: &str| {
        i32::try_from(v)
            .map(|_| ())
            .map_err(|_| Error::message(what(), format!("{field} {v} does not fit an int32")))
    };
    let (Some(gamma), Some(beta)) = (x.gamma, x.beta) else {
        return Err(Error::message(what(), "gamma and beta must be set"));
    };
    fits(x.id, "id")?;
    if let Some(p) = x.previous_id {
        fits(p, "previous_id")?;
    }
    fits(x.destination, "destination")?;
    let typed = x.with_reward(gamma, beta);
    Ok(crate::instruction_msg::to_msg(&typed, InstructionMsg::PENDING, 0.0, 0.0, ""))
}

/// The Human database record for a `RegisterHuman` request. Values the database
/// refuses (a negative node id, an over-long name ...) are left for its validation,
/// which names the field.
pub fn human_from_request(req: &RegisterHumanReq) -> Human {
    let h = &req.human;
    let node = |v: i32, unknown: i32| if v == unknown { None } else { Some(v as i64) };
    Human {
        name: h.name.clone(),
        device_address: h.device_address.clone(),
        gender: Some(if h.gender { Gender::Male } else { Gender::Female }),
        age: if h.age > 0 { Some(h.age as u8) } else { None },
        shirt_color: h.shirt_color.clone(),
        location: node(h.location, HumanMsg::LOCATION_UNKNOWN),
        room: node(req.room, RegisterHumanReq::ROOM_UNKNOWN),
        activity: if req.activity.trim().is_empty() { None } else { Some(req.activity.clone()) },
        schedules: h.schedules.clone(),
    }
}

/// What an `UpdateHuman` request changes in a record: the location (a node id, unknown,
/// or kept), the activity and the shirt colours when given. The rest of the record stays.
pub fn apply_update(req: &UpdateHumanReq, h: &mut Human) -> Result<()> {
    match req.location {
        UpdateHumanReq::LOCATION_KEEP => {}
        HumanMsg::LOCATION_UNKNOWN => h.location = None,
        l if l >= 0 => h.location = Some(l as i64),
        l => {
            return Err(Error::message(
                "location",
                format!("{l} is neither a node id, -1 (unknown) nor -2 (keep)"),
            ))
        }
    }
    if !req.activity.trim().is_empty() {
        h.activity = Some(req.activity.trim().to_string());
    }
    if !req.shirt_color.is_empty() {
        if req.shirt_color.len() % 3 != 0 {
            return Err(Error::message(
                "shirt_color",
                format!("{} values are not RGB triples", req.shirt_color.len()),
            ));
        }
        h.shirt_color = req.shirt_color.clone();
    }
    Ok(())
}

/// Topic name for a per-device topic of `~device_topics`: relative names go under `/speech/`.
pub fn device_topic(name: &str) -> Result<String> {
    let name = name.trim();
    let full = if name.starts_with('/') { name.to_string() } else { format!("/speech/{name}") };
    let ok = full.len() > 1
        && full[1..].split('/').all(|part| {
            let mut c = part.chars();
            matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic())
                && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
        });
    if ok {
        Ok(full)
    } else {
        Err(Error::param("~device_topics", format!("{name:?} is not a valid ROS topic name (letters, digits, '_' and '/', each part starting with a letter)")))
    }
}

/// Printable and short: for log lines that quote user text.
pub fn excerpt(bytes: &[u8], max_chars: usize) -> String {
    let s = String::from_utf8_lossy(&bytes[..bytes.len().min(max_chars * 4)]);
    let mut out: String =
        s.chars().take(max_chars).map(|c| if c.is_control() { ' ' } else { c }).collect();
    if s.chars().count() > max_chars || bytes.len() > max_chars * 4 {
        out.push_str("...");
    }
    out
}

/// A database record as considerate_msgs/Human (its activity class id is
/// unknown here: ListHumans carries the activity by name beside it).
pub fn human_to_msg(h: &Human) -> HumanMsg {
    HumanMsg {
        name: h.name.clone(),
        device_address: h.device_address.clone(),
        gender: matches!(h.gender, Some(Gender::Male)),
        age: h.age.map_or(0, |a| a.min(127) as i8),
        shirt_color: h.shirt_color.clone(),
        location: h.location.map_or(HumanMsg::LOCATION_UNKNOWN, |l| l as i32),
        activity: HumanMsg::ACTIVITY_UNKNOWN,
        schedules: h.schedules.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_planning::InstructionType;
    use considerate_planning::Priority;
    use rosrust::RosMsg;
    use rosrust_msg::considerate_msgs::{Human as HumanMsg, SpokenText};
    use rosrust_msg::std_msgs::{Header, String as StringMsg};

    fn body<T: RosMsg>(m: &T) -> Vec<u8> {
        m.encode_vec().unwrap()[4..].to_vec()
    }

    #[test]
    fn spoken_text_is_parsed_from_its_bytes_like_the_generated_type() {
        let m = SpokenText {
            header: Header {
                seq: 3,
                stamp: rosrust::Time { sec: 7, nsec: 9 },
                frame_id: "phone".into(),
            },
            device_address: "10.0.0.11".into(),
            text: "Chat with me, I feel bad.".into(),
        };
        let b = body(&m);
        let p = parse_spoken_text(&b).unwrap();
        assert_eq!(p.stamp, rosrust::Time { sec: 7, nsec: 9 });
        assert_eq!(p.device_address, b"10.0.0.11");
        assert_eq!(p.text, b"Chat with me, I feel bad.");
        // the raw wrapper decodes the same bytes without looking at them
        let raw = Raw::<SpokenText>::decode_slice(&m.encode_vec().unwrap()).unwrap();
        assert_eq!(raw.bytes, b);
        assert_eq!(
            <Raw<SpokenText> as rosrust::Message>::md5sum(),
            <SpokenText as rosrust::Message>::md5sum()
        );
        assert_eq!(<Raw<StringMsg> as rosrust::Message>::msg_type(), "std_msgs/String");
    }

    #[test]
    fn invalid_utf8_and_truncation() {
        let mut b = body(&StringMsg { data: "ab".into() });
        b[4] = 0xff;
        assert_eq!(parse_string(&b).unwrap(), &[0xff, b'b']);
        assert!(parse_string(&b[..5]).unwrap_err().to_string().contains("malformed"));
        assert!(parse_spoken_text(&[1, 2, 3]).unwrap_err().to_string().contains("header.seq"));
        let mut s = body(&SpokenText {
            device_address: "x".into(),
            text: "hello".into(),
            ..Default::default()
        });
        let n = s.len();
        s[n - 9] = 200; // text length larger than what follows
        assert!(parse_spoken_text(&s).unwrap_err().to_string().contains("text"));
    }

    #[test]
    fn instruction_conversion_keeps_every_field() {
        let spec = InstructionSpec {
            id: 12,
            previous_id: Some(11),
            gamma: Some(3.0),
            beta: Some(0.94),
            priority: Some(Priority::Neutral),
            kind: InstructionType::Human,
            start_time: 100.5,
            duration: 4.0,
            source: "Carol".into(),
            target: "Carol".into(),
            status: "neutral".into(),
            function: "report".into(),
            destination: 8,
        };
        let m = instruction_msg(&spec).unwrap();
        assert_eq!(
            (m.id, m.previous_id, m.gamma, m.beta, m.type_),
            (12, 11, 3.0, 0.94, InstructionMsg::TYPE_HUMAN)
        );
        assert_eq!(
            (m.start_time, m.duration, m.destination, m.state),
            (100.5, 4.0, 8, InstructionMsg::PENDING)
        );
        assert_eq!(
            (m.source.as_str(), m.target.as_str(), m.status.as_str(), m.function.as_str()),
            ("Carol", "Carol", "neutral", "report")
        );
        let first =
            instruction_msg(&InstructionSpec { previous_id: None, ..spec.clone() }).unwrap();
        assert_eq!(first.previous_id, InstructionMsg::NONE);
        assert!(instruction_msg(&InstructionSpec { id: 1 << 40, ..spec.clone() }).is_err());
        assert!(instruction_msg(&InstructionSpec { gamma: None, ..spec }).is_err());
    }

    #[test]
    fn register_request_maps_unknowns() {
        let req = RegisterHumanReq {
            human: HumanMsg {
                name: "Fay".into(),
                device_address: "10.0.0.16".into(),
                gender: false,
                age: 0,
                shirt_color: vec![1, 2, 3],
                location: HumanMsg::LOCATION_UNKNOWN,
                activity: 3,
                schedules: vec!["07:00 walk".into()],
            },
            room: 5,
            activity: " ".into(),
        };
        let h = human_from_request(&req);
        assert_eq!(
            (h.gender, h.age, h.location, h.room, h.activity.clone()),
            (Some(Gender::Female), None, None, Some(5), None)
        );
        assert_eq!(h.shirt_color, [1, 2, 3]);
        let h2 = human_from_request(&RegisterHumanReq {
            human: HumanMsg { age: 70, location: 4, gender: true, ..req.human.clone() },
            room: RegisterHumanReq::ROOM_UNKNOWN,
            activity: "reading".into(),
        });
        assert_eq!(
            (h2.gender, h2.age, h2.location, h2.room),
            (Some(Gender::Male), Some(70), Some(4), None)
        );
        assert_eq!(h2.activity.as_deref(), Some("reading"));
    }

    #[test]
    fn update_requests_change_only_what_they_give() {
        let mut h = Human { location: Some(3), ..Human::new("Fay", "10.0.0.16") };
        let keep = UpdateHumanReq {
            name: "Fay".into(),
            location: UpdateHumanReq::LOCATION_KEEP,
            ..Default::default()
        };
        apply_update(&keep, &mut h).unwrap();
        assert_eq!((h.location, h.activity.as_deref()), (Some(3), None));
        let seen = UpdateHumanReq {
            location: 5,
            activity: " reading ".into(),
            shirt_color: vec![1, 2, 3],
            ..keep.clone()
        };
        apply_update(&seen, &mut h).unwrap();
        assert_eq!((h.location, h.activity.as_deref()), (Some(5), Some("reading")));
        assert_eq!(h.shirt_color, [1, 2, 3]);
        let gone = UpdateHumanReq { location: HumanMsg::LOCATION_UNKNOWN, ..keep.clone() };
        apply_update(&gone, &mut h).unwrap();
        assert_eq!(h.location, None);
        let bad = UpdateHumanReq { location: -3, ..keep.clone() };
        assert_eq!(
            apply_update(&bad, &mut h).unwrap_err().to_string(),
            "location: -3 is neither a node id, -1 (unknown) nor -2 (keep)"
        );
        let odd = UpdateHumanReq { shirt_color: vec![1, 2], ..keep };
        assert_eq!(
            apply_update(&odd, &mut h).unwrap_err().to_string(),
            "shirt_color: 2 values are not RGB triples"
        );
    }

    #[test]
    fn topics_and_excerpts() {
        assert_eq!(device_topic("alex_phone").unwrap(), "/speech/alex_phone");
        assert_eq!(device_topic("/phones/bob").unwrap(), "/phones/bob");
        assert!(device_topic("10.0.0.11").is_err());
        assert!(device_topic("").is_err());
        assert_eq!(excerpt(b"hi\nthere", 20), "hi there");
        assert_eq!(excerpt(&[b'a'; 100], 5), "aaaaa...");
        assert_eq!(excerpt(&[0xff, b'a'], 5), "\u{fffd}a");
    }
}
