//! Instruction ids come from the caller (the task planner owns the id
//! space), through this trait.

pub trait IdAllocator {
    fn next_id(&mut self) -> i64;
}

/// Ids counting up from a start value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SequentialIds {
    next: i64,
}

impl SequentialIds {
    pub fn starting_at(first: i64) -> SequentialIds {
        SequentialIds { next: first }
    }

    /// The id the next call will hand out.
    pub fn peek(&self) -> i64 {
        self.next
    }
}

impl IdAllocator for SequentialIds {
    fn next_id(&mut self) -> i64 {
        let id = self.next;
        self.next += 1;
        id
    }
}

/// Any closure works too: `&mut || planner.fresh_id()`.
impl<F: FnMut() -> i64> IdAllocator for F {
    fn next_id(&mut self) -> i64 {
        self()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequential_and_closure_allocators() {
        let mut seq = SequentialIds::starting_at(7);
        assert_eq!((seq.next_id(), seq.next_id(), seq.peek()), (7, 8, 9));
        let mut taken = Vec::new();
        let mut next = 100;
        let mut from_planner = || {
            next += 10;
            taken.push(next);
            next
        };
        let alloc: &mut dyn IdAllocator = &mut from_planner;
        assert_eq!((alloc.next_id(), alloc.next_id()), (110, 120));
        assert_eq!(taken, [110, 120]);
    }
}
