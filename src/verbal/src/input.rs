//! Checks on raw input before any analysis: size first (so a 10 MB string
//! is refused in constant time), then UTF-8, then emptiness.

use crate::error::{Result, VerbalError};

/// Longest accepted text, in bytes. A spoken request is a sentence or two;
/// 8 KiB is several minutes of dictation, and bounds the work per message.
pub const MAX_TEXT_BYTES: usize = 8 * 1024;

/// Validate text that arrived as raw bytes (a ROS string carries bytes and
/// a phone app may send anything).
pub fn text_from_bytes(bytes: &[u8]) -> Result<&str> {
    check_len(bytes.len())?;
    let text = std::str::from_utf8(bytes)
        .map_err(|e| VerbalError::InvalidUtf8 { valid_up_to: e.valid_up_to() })?;
    check_text(text)
}

/// Validate text that is already a `str`; returns it trimmed.
pub fn check_text(text: &str) -> Result<&str> {
    check_len(text.len())?;
    let trimmed = text.trim();
    if !trimmed.chars().any(char::is_alphanumeric) {
        return Err(VerbalError::EmptyText);
    }
    Ok(trimmed)
}

fn check_len(len: usize) -> Result<()> {
    if len > MAX_TEXT_BYTES {
        Err(VerbalError::TextTooLong { len, limit: MAX_TEXT_BYTES })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits() {
        assert_eq!(check_text("  hi  "), Ok("hi"));
        assert_eq!(check_text(" ?! "), Err(VerbalError::EmptyText));
        assert_eq!(
            text_from_bytes(&[b'a', 0xff]),
            Err(VerbalError::InvalidUtf8 { valid_up_to: 1 })
        );
        let long = "a".repeat(MAX_TEXT_BYTES + 1);
        assert!(matches!(check_text(&long), Err(VerbalError::TextTooLong { .. })));
        assert_eq!(check_text(&long[..MAX_TEXT_BYTES]).map(str::len), Ok(MAX_TEXT_BYTES));
    }
}
