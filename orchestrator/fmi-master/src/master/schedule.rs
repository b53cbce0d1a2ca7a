//! Which components are due when, in exact ticks.
//!
//! Component `c` with period `p_c` ticks is due at ticks `0, p_c, 2 p_c, ...` up to and
//! including the stop tick, and steps (fmi2DoStep) at each of them whose step ends by the
//! stop tick. Observation clocks (the CSV's output period) fire the same way, and the stop
//! tick itself is always visited so the results end at the stop time. The master visits only
//! the union of these ticks: with periods of 1/30 s and 1/1000 s the base tick is 1/3000 s,
//! and 10 s take 10,201 visits, the plant's 10,001 and the 200 MPC ticks at k/30 s that
//! fall between two plant ticks. At those the MPC samples the plant's outputs as held since
//! the plant's last tick (zero-order hold), which is what exact rates mean; rounding the MPC
//! to the plant's grid instead (libcosim's decimation) would make its period 33 or 34 ms.

/// One visited tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Due {
    /// Ticks since the start.
    pub n: u64,
    /// Bit `c` set when component `c` is due.
    pub components: u64,
    /// Bit `k` set when observation clock `k` fires.
    pub clocks: u64,
    /// The stop tick.
    pub last: bool,
}

impl Due {
    /// Whether component `c` is due at this tick.
    pub fn is_due(&self, c: usize) -> bool {
        self.components & (1 << c) != 0
    }

    /// Whether observation clock `k` fires at this tick.
    pub fn clock(&self, k: usize) -> bool {
        self.clocks & (1 << k) != 0
    }
}

#[derive(Clone, Debug)]
pub struct Schedule {
    periods: Vec<u64>,
    next: Vec<u64>,
    clocks: Vec<u64>,
    clock_next: Vec<u64>,
    stop: u64,
    done: bool,
}

/// At most this many components or clocks (one bit each in [`Due`]).
pub const MAX_CLOCKS: usize = 64;

impl Schedule {
    /// `periods` and `clocks` in ticks (all > 0), `stop` in ticks since the start.
    pub fn new(periods: Vec<u64>, clocks: Vec<u64>, stop: u64) -> Schedule {
        let next = vec![0; periods.len()];
        let clock_next = vec![0; clocks.len()];
        Schedule {
            periods,
            next,
            clocks,
            clock_next,
            stop,
            done: false,
        }
    }

    pub fn stop(&self) -> u64 {
        self.stop
    }

    /// Component `c`'s period in ticks (the tests check the schedule against it).
    #[cfg(test)]
    pub fn period(&self, c: usize) -> u64 {
        self.periods[c]
    }

    /// Whether component `c`, due at `n`, steps from there (its step ends by the stop).
    pub fn steps_at(&self, c: usize, n: u64) -> bool {
        n + self.periods[c] <= self.stop
    }

    /// The tick [`Schedule::next_due`] will return next, without advancing.
    pub fn peek(&self) -> Option<u64> {
        if self.done {
            return None;
        }
        let n = self
            .next
            .iter()
            .chain(&self.clock_next)
            .copied()
            .min()
            .unwrap_or(self.stop);
        Some(n.min(self.stop))
    }

    /// The next tick with something due, advancing past it; `None` after the stop tick.
    pub fn next_due(&mut self) -> Option<Due> {
        if self.done {
            return None;
        }
        let n = self
            .next
            .iter()
            .chain(&self.clock_next)
            .copied()
            .min()
            .unwrap_or(self.stop)
            .min(self.stop);
        let mut components = 0u64;
        for (c, next) in self.next.iter_mut().enumerate() {
            if *next == n {
                components |= 1 << c;
                *next += self.periods[c];
            }
        }
        let mut clocks = 0u64;
        for (k, next) in self.clock_next.iter_mut().enumerate() {
            if *next == n {
                clocks |= 1 << k;
                *next += self.clocks[k];
            }
        }
        let last = n == self.stop;
        self.done = last;
        Some(Due {
            n,
            components,
            clocks,
            last,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_seconds_of_mpc_and_plant_are_300_and_10000_steps() {
        // Base 1/3000 s: the MPC (1/30) is 100 ticks, the plant (1/1000) 3.
        let mut s = Schedule::new(vec![100, 3], vec![], 30_000);
        let (mut due, mut steps) = ([0u64; 2], [0u64; 2]);
        let mut visits = 0;
        while let Some(d) = s.next_due() {
            visits += 1;
            for c in 0..2 {
                if d.is_due(c) {
                    due[c] += 1;
                    assert_eq!(d.n % s.period(c), 0);
                    if s.steps_at(c, d.n) {
                        steps[c] += 1;
                    }
                }
            }
        }
        assert_eq!(steps, [300, 10_000]);
        // Each is also evaluated at the stop tick, without stepping.
        assert_eq!(due, [301, 10_001]);
        // Plant ticks, plus the 200 MPC ticks (k/30 s, k not a multiple of 3) that fall
        // between two plant ticks: there the MPC samples the plant's held outputs.
        assert_eq!(visits, 10_001 + 200);
    }

    #[test]
    fn the_stop_tick_is_visited_even_off_every_grid() {
        let mut s = Schedule::new(vec![4], vec![6], 10);
        let mut ticks = Vec::new();
        while let Some(d) = s.next_due() {
            ticks.push((d.n, d.components, d.clocks, d.last));
        }
        assert_eq!(
            ticks,
            vec![
                (0, 1, 1, false),
                (4, 1, 0, false),
                (6, 0, 1, false),
                (8, 1, 0, false),
                (10, 0, 0, true)
            ]
        );
        // The period-4 component steps at 0 and 4 only: a step from 8 would end past 10.
        assert!(s.steps_at(0, 4) && !s.steps_at(0, 8));
    }
}
