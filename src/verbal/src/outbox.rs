//! Where accepted requests go: the node's queue of instructions for the task planner,
//! with an id allocator that never hands out an id twice. The ROS adapter implements it
//! over its outbox file; `Perception::hear` drives it in the one order that loses nothing
//! (ids recorded as used, then each instruction on disk, then the speaker told yes).

use crate::error::Result;
use considerate_planning::InstructionSpec;

pub trait Outbox {
    /// What is queued and sent: the adapter's message type.
    type Message;
    /// The first id the next `reserve` hands out (nothing is recorded).
    fn next_id(&mut self) -> i64;
    /// Record `n` ids as used (durably, before any is sent) and return the first.
    /// Failures are `VerbalError::IdAllocator`.
    fn reserve(&mut self, n: usize) -> Result<i64>;
    /// The message for one instruction. Failures are `VerbalError::Outbox`.
    fn encode(&self, instruction: &InstructionSpec) -> Result<Self::Message>;
    /// Queue one message, on disk when this returns Ok. Failures are `VerbalError::Outbox`.
    fn push(&mut self, message: &Self::Message) -> Result<()>;
    /// Settle the planner's answers and send what is due.
    fn flush(&mut self);
}
