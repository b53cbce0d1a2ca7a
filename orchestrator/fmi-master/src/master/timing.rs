//! A bound system's times in ticks of its common base.

use super::RunError;
use crate::bind::Bound;
use crate::time::{Rational, Timebase};

/// The timebase, start tick and stop tick of a bound system, and every period, latency and
/// clock in ticks.
pub struct Timing {
    /// The common base of every time of the system.
    pub base: Timebase,
    /// The start time in ticks.
    pub start_ticks: u64,
    /// The stop time in ticks.
    pub stop_ticks: u64,
    /// Each component's period in ticks.
    pub periods: Vec<u64>,
    /// Each connection's latency in ticks, `None` for direct.
    pub latencies: Vec<Option<u64>>,
    /// Each observation clock's period in ticks.
    pub clocks: Vec<u64>,
}

impl Timing {
    /// The timing of `bound` with observation clocks of these periods (s).
    pub fn of(bound: &Bound, clocks: &[Rational]) -> Result<Timing, RunError> {
        let stop = bound.stop.ok_or_else(|| {
            RunError::Setup(
                "no stop time: give --stop-time, stop_time in the scenario, or stopTime in the \
                 SSP's DefaultExperiment"
                    .to_string(),
            )
        })?;
        let start = bound.start;
        let less = |a: Rational, b: Rational| {
            u128::from(a.num()) * u128::from(b.den()) < u128::from(b.num()) * u128::from(a.den())
        };
        if less(stop, start) {
            return Err(RunError::Setup(format!(
                "the stop time {stop} s is before the start time {start} s"
            )));
        }
        let mut all: Vec<Rational> = vec![start, stop];
        all.extend(bound.components.iter().map(|c| c.period));
        all.extend(bound.connections.iter().filter_map(|c| c.latency));
        all.extend(clocks.iter().copied());
        let base = Timebase::common(&all, "the periods, latencies, start and stop times").map_err(
            |e| match bound.components.iter().max_by_key(|c| c.period.den()) {
                // Name the finest period and where it was written: that is what to fix.
                Some(c) if c.period.den() > crate::time::PERIOD_MAX_DENOMINATOR => {
                    RunError::Setup(format!(
                        "{}: component {:?}: period {} s has a denominator of {}: {e}; write it \
                         as a fraction (e.g. \"1/30\") or as the correctly rounded decimal of \
                         one with a denominator up to {}",
                        c.period_origin,
                        c.name,
                        c.period,
                        c.period.den(),
                        crate::time::PERIOD_MAX_DENOMINATOR
                    ))
                }
                _ => RunError::from(e),
            },
        )?;
        let start_ticks = base.ticks(start)?;
        let stop_abs = base.ticks(stop)?;
        let periods = bound
            .components
            .iter()
            .map(|c| base.ticks(c.period))
            .collect::<Result<Vec<_>, _>>()?;
        let latencies = bound
            .connections
            .iter()
            .map(|c| c.latency.map(|l| base.ticks(l)).transpose())
            .collect::<Result<Vec<_>, _>>()?;
        let clocks = clocks
            .iter()
            .map(|c| base.ticks(*c))
            .collect::<Result<Vec<_>, _>>()?;
        if periods.iter().chain(&clocks).any(|&p| p == 0) {
            return Err(RunError::Setup("a period of 0 s".to_string()));
        }
        Ok(Timing {
            base,
            start_ticks,
            stop_ticks: stop_abs - start_ticks,
            periods,
            latencies,
            clocks,
        })
    }
}
