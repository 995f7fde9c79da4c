//! The 80 COCO object classes, in the order YOLO's class scores use
//! (the set-up's coco.names must match; `check_names` says where it does not).

use crate::error::{Error, Result};

pub const CLASSES: [&str; 80] = [
    "person",
    "bicycle",
    "car",
    "motorbike",
    "aeroplane",
    "bus",
    "train",
    "truck",
    "boat",
    "traffic light",
    "fire hydrant",
    "stop sign",
    "parking meter",
    "bench",
    "bird",
    "cat",
    "dog",
    "horse",
    "sheep",
    "cow",
    "elephant",
    "bear",
    "zebra",
    "giraffe",
    "backpack",
    "umbrella",
    "handbag",
    "tie",
    "suitcase",
    "frisbee",
    "skis",
    "snowboard",
    "sports ball",
    "kite",
    "baseball bat",
    "baseball glove",
    "skateboard",
    "surfboard",
    "tennis racket",
    "bottle",
    "wine glass",
    "cup",
    "fork",
    "knife",
    "spoon",
    "bowl",
    "banana",
    "apple",
    "sandwich",
    "orange",
    "broccoli",
    "carrot",
    "hot dog",
    "pizza",
    "donut",
    "cake",
    "chair",
    "sofa",
    "pottedplant",
    "bed",
    "diningtable",
    "toilet",
    "tvmonitor",
    "laptop",
    "mouse",
    "remote",
    "keyboard",
    "cell phone",
    "microwave",
    "oven",
    "toaster",
    "sink",
    "refrigerator",
    "book",
    "clock",
    "vase",
    "scissors",
    "teddy bear",
    "hair drier",
    "toothbrush",
];

pub const PERSON: usize = 0;

/// Darknet's coco.names spells a few classes differently from the COCO
/// annotations (sofa/couch, tvmonitor/tv, ...): accept both spellings.
pub fn canonical(name: &str) -> &str {
    match name {
        "couch" => "sofa",
        "tv" => "tvmonitor",
        "dining table" => "diningtable",
        "potted plant" => "pottedplant",
        "motorcycle" => "motorbike",
        "airplane" => "aeroplane",
        other => other,
    }
}

pub fn class_id(name: &str) -> Option<usize> {
    let n = canonical(name);
    CLASSES.iter().position(|c| *c == n)
}

/// Compare a names file (one class per line; `origin` names it) with the built-in order.
pub fn check_names(origin: &str, text: &str) -> Result<()> {
    let names: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    if names.len() != CLASSES.len() {
        return Err(Error::invalid(
            origin,
            format!("{} class names, expected {}", names.len(), CLASSES.len()),
        ));
    }
    for (i, (a, b)) in names.iter().zip(CLASSES.iter()).enumerate() {
        if canonical(a) != *b {
            return Err(Error::invalid(origin, format!("class {i} is {a:?}, expected {b:?}")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings() {
        assert_eq!(class_id("couch"), class_id("sofa"));
        assert_eq!(class_id("tv"), Some(62));
        assert_eq!(class_id("cell phone"), Some(67));
        assert_eq!(class_id("unicorn"), None);
        assert!(check_names("n", &CLASSES.join("\n")).is_ok());
        let e = check_names("coco.names", "person\n").unwrap_err().to_string();
        assert_eq!(e, "coco.names: 1 class names, expected 80");
    }
}
