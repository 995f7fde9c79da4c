//! Goal status (actionlib_msgs/GoalStatus codes), navigator states and recovery triggers.

#[derive(Debug, Clone, PartialEq)]
pub enum GoalStatus {
    /// no goal yet
    Idle,
    Active,
    Preempted,
    Succeeded,
    Aborted(String),
    Rejected(String),
}

impl GoalStatus {
    /// actionlib_msgs/GoalStatus status code (Idle reports PENDING).
    pub fn code(&self) -> u8 {
        match self {
            GoalStatus::Idle => 0,
            GoalStatus::Active => 1,
            GoalStatus::Preempted => 2,
            GoalStatus::Succeeded => 3,
            GoalStatus::Aborted(_) => 4,
            GoalStatus::Rejected(_) => 5,
        }
    }

    /// The status text (empty unless aborted or rejected).
    pub fn text(&self) -> &str {
        match self {
            GoalStatus::Aborted(t) | GoalStatus::Rejected(t) => t,
            _ => "",
        }
    }

    pub fn is_terminal(&self) -> bool {
        !matches!(self, GoalStatus::Idle | GoalStatus::Active)
    }
}

/// move_base's MoveBaseState.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NavState {
    Idle,
    Planning,
    Controlling,
    Clearing,
}

/// move_base's RecoveryTrigger: why the navigator went to CLEARING.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RecoveryTrigger {
    Planning,
    Controlling,
    Oscillation,
}

impl RecoveryTrigger {
    /// move_base's abort text for each trigger.
    pub fn abort_text(&self) -> &'static str {
        match self {
            RecoveryTrigger::Planning => {
                "Failed to find a valid plan. Even after executing recovery behaviors."
            }
            RecoveryTrigger::Controlling => {
                "Failed to find a valid control. Even after executing recovery behaviors."
            }
            RecoveryTrigger::Oscillation => {
                "Robot is oscillating. Even after executing recovery behaviors."
            }
        }
    }
}
