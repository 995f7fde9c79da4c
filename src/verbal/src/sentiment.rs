//! Sentiment with VADER (the `vader_sentiment` crate, a port of the
//! published rule-based model) and the thesis's thresholds (Section 3.3):
//! compound >= 0.05 positive, <= -0.05 negative, neutral in between.

use crate::error::{Result, VerbalError};
use serde::{Deserialize, Serialize};
use vader_sentiment::SentimentIntensityAnalyzer;

/// Compound scores at or beyond these bounds count as positive / negative.
pub const POSITIVE_THRESHOLD: f64 = 0.05;
pub const NEGATIVE_THRESHOLD: f64 = -0.05;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mood {
    Negative,
    Neutral,
    Positive,
}

impl Mood {
    pub fn from_compound(compound: f64) -> Mood {
        if compound >= POSITIVE_THRESHOLD {
            Mood::Positive
        } else if compound <= NEGATIVE_THRESHOLD {
            Mood::Negative
        } else {
            Mood::Neutral
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Mood::Negative => "negative",
            Mood::Neutral => "neutral",
            Mood::Positive => "positive",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sentiment {
    /// VADER's normalised compound score in [-1, 1].
    pub compound: f64,
    pub mood: Mood,
}

/// Holds the analyser; the lexicon itself is built once per process.
pub struct SentimentAnalyzer {
    vader: SentimentIntensityAnalyzer<'static>,
}

impl Default for SentimentAnalyzer {
    fn default() -> Self {
        SentimentAnalyzer { vader: SentimentIntensityAnalyzer::new() }
    }
}

impl SentimentAnalyzer {
    pub fn new() -> Self {
        Self::default()
    }

    /// Score one text. The third-party analyser is guarded so that a bug in
    /// it on some odd input becomes an error value, not a crashed node.
    pub fn score(&self, text: &str) -> Result<Sentiment> {
        let vader = &self.vader;
        let compound = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            vader.polarity_scores(text).get("compound").copied()
        }))
        .ok()
        .flatten()
        .filter(|c| c.is_finite())
        .ok_or(VerbalError::Sentiment)?;
        Ok(Sentiment { compound, mood: Mood::from_compound(compound) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thresholds_are_inclusive() {
        assert_eq!(Mood::from_compound(0.05), Mood::Positive);
        assert_eq!(Mood::from_compound(0.0499), Mood::Neutral);
        assert_eq!(Mood::from_compound(-0.05), Mood::Negative);
        assert_eq!(Mood::from_compound(-0.0499), Mood::Neutral);
    }

    #[test]
    fn thesis_sentence_matches_reference_vader() {
        // Python vaderSentiment 3.3.2 gives -0.5423 for this sentence.
        let s = SentimentAnalyzer::new().score("Chat with me, I feel bad.").unwrap();
        assert!((s.compound - -0.5423).abs() < 1e-4, "{}", s.compound);
        assert_eq!(s.mood, Mood::Negative);
    }
}
