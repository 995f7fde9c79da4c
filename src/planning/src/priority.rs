//! Priority classes and their (gamma, beta) defaults — Table 5-5 of the
//! thesis: a descending Fibonacci sequence of initial rewards and slower
//! decay for more urgent requests. Configurable from YAML.

use crate::error::{PlanError, Result};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Priority {
    /// Physical help (headache, fall, medicine, ...).
    Physical,
    /// The person is in a negative mood.
    Negative,
    Neutral,
    Positive,
    /// The robot's own idea (offer music to someone reading, a reminder).
    #[serde(alias = "self-generated", alias = "self")]
    SelfGenerated,
}

impl Priority {
    pub const ALL: [Priority; 5] = [
        Priority::Physical,
        Priority::Negative,
        Priority::Neutral,
        Priority::Positive,
        Priority::SelfGenerated,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Priority::Physical => "physical",
            Priority::Negative => "negative",
            Priority::Neutral => "neutral",
            Priority::Positive => "positive",
            Priority::SelfGenerated => "self_generated",
        }
    }

    pub fn from_name(s: &str) -> Option<Priority> {
        Priority::ALL
            .into_iter()
            .find(|p| p.name() == s || (s == "self-generated" && *p == Priority::SelfGenerated))
    }
}

/// Initial reward and decay factor of one priority class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RewardModel {
    pub gamma: f64,
    pub beta: f64,
}

/// The (gamma, beta) of every priority class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PriorityTable {
    pub physical: RewardModel,
    pub negative: RewardModel,
    pub neutral: RewardModel,
    pub positive: RewardModel,
    pub self_generated: RewardModel,
}

impl Default for PriorityTable {
    /// Table 5-5.
    fn default() -> Self {
        PriorityTable {
            physical: RewardModel { gamma: 8.0, beta: 0.98 },
            negative: RewardModel { gamma: 5.0, beta: 0.96 },
            neutral: RewardModel { gamma: 3.0, beta: 0.94 },
            positive: RewardModel { gamma: 2.0, beta: 0.92 },
            self_generated: RewardModel { gamma: 1.0, beta: 0.90 },
        }
    }
}

impl PriorityTable {
    pub fn get(&self, p: Priority) -> RewardModel {
        match p {
            Priority::Physical => self.physical,
            Priority::Negative => self.negative,
            Priority::Neutral => self.neutral,
            Priority::Positive => self.positive,
            Priority::SelfGenerated => self.self_generated,
        }
    }

    /// Every class must itself be a valid reward model.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        for p in Priority::ALL {
            let m = self.get(p);
            check_gamma(m.gamma, &format!("{prefix}.{}.gamma", p.name()))?;
            check_beta(m.beta, &format!("{prefix}.{}.beta", p.name()))?;
        }
        Ok(())
    }

    pub fn from_yaml_str(text: &str) -> Result<PriorityTable> {
        let t: PriorityTable =
            serde_yaml_ng::from_str(text).map_err(|e| PlanError::Parse(e.to_string()))?;
        t.validate("priorities")?;
        Ok(t)
    }
}

/// gamma: the initial reward, a finite number > 0 (Eq. 4-2).
pub fn check_gamma(gamma: f64, field: &str) -> Result<()> {
    if gamma.is_finite() && gamma > 0.0 {
        Ok(())
    } else {
        Err(PlanError::invalid(field, format!("{gamma} must be a finite number > 0")))
    }
}

/// beta: the decay per second, strictly between 0 and 1 (Eq. 4-2).
pub fn check_beta(beta: f64, field: &str) -> Result<()> {
    if beta.is_finite() && beta > 0.0 && beta < 1.0 {
        Ok(())
    } else {
        Err(PlanError::invalid(field, format!("{beta} must be strictly between 0 and 1")))
    }
}
