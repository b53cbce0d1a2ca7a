//! Delay lines: connections whose value reaches the input a fixed time after the source
//! produced it (a computation latency, or the unit delay that breaks an algebraic loop).
//!
//! A sample read from the source at tick `n` is released at tick `n + latency`; at each of
//! its ticks the destination gets the latest released sample. Before the first release it
//! gets the source's value from initialization.

use std::collections::VecDeque;

/// A value on a line.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Sample {
    Real(f64),
    Int(i32),
    Bool(bool),
    Str(String),
}

#[derive(Clone, Debug)]
pub(crate) struct Line {
    /// Latency in ticks, > 0.
    pub(crate) latency: u64,
    /// The source's slot.
    pub(crate) read: usize,
    pub(crate) source_comp: usize,
    pub(crate) current: Sample,
    queue: VecDeque<(u64, Sample)>,
}

impl Line {
    pub(crate) fn new(latency: u64, read: usize, source_comp: usize) -> Line {
        Line {
            latency,
            read,
            source_comp,
            current: Sample::Real(0.0),
            queue: VecDeque::new(),
        }
    }

    /// Records the source's sample taken at tick `n`.
    pub(crate) fn push(&mut self, n: u64, sample: Sample) {
        self.queue.push_back((n + self.latency, sample));
    }

    /// The value the destination sees at tick `n`.
    pub(crate) fn at(&mut self, n: u64) -> &Sample {
        while self.queue.front().is_some_and(|(release, _)| *release <= n) {
            if let Some((_, s)) = self.queue.pop_front() {
                self.current = s;
            }
        }
        &self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_arrive_after_the_latency_and_are_held() {
        let mut l = Line::new(5, 0, 0);
        l.current = Sample::Real(-1.0);
        l.push(0, Sample::Real(0.0));
        assert_eq!(l.at(0), &Sample::Real(-1.0));
        assert_eq!(l.at(4), &Sample::Real(-1.0));
        l.push(3, Sample::Real(3.0));
        assert_eq!(l.at(5), &Sample::Real(0.0));
        assert_eq!(l.at(7), &Sample::Real(0.0));
        assert_eq!(l.at(8), &Sample::Real(3.0));
        // A destination slower than the source sees the latest released sample.
        l.push(10, Sample::Real(10.0));
        l.push(11, Sample::Real(11.0));
        assert_eq!(l.at(20), &Sample::Real(11.0));
    }
}
