//! Real-time pacing: holding the simulation to the wall clock (`--real-time [FACTOR]`).
//!
//! Before each tick the pacer waits until the wall clock reaches `t / factor` since the
//! start: it sleeps until [`SPIN`] before the deadline (the OS wakes a sleeper late by tens
//! of microseconds), then spins. A tick whose deadline had already passed when the master
//! was ready is an overrun. The jitter of a tick is how late it was released (0 when on
//! time up to the clock's resolution); the report gives its distribution.

use std::time::{Duration, Instant};

use serde::Serialize;

use crate::stats::quantile;

/// How long before a deadline sleeping stops and spinning starts.
pub const SPIN: Duration = Duration::from_micros(500);

pub struct Pacer {
    factor: f64,
    wall_start: Instant,
    sim_start: f64,
    jitter_s: Vec<f64>,
    overruns: u64,
    worst_overrun_s: f64,
}

/// How well a `--real-time` run kept to the wall clock.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PacingReport {
    /// Simulated seconds per wall-clock second asked for.
    pub factor: f64,
    /// Ticks paced.
    pub ticks: usize,
    /// Ticks whose deadline had passed when the master was ready for them.
    pub overruns: u64,
    /// How late the latest of them was (ms).
    pub worst_overrun_ms: f64,
    /// How late ticks were released, median (µs).
    pub jitter_median_us: f64,
    /// Its 99th percentile (µs).
    pub jitter_p99_us: f64,
    /// Its maximum (µs).
    pub jitter_max_us: f64,
}

impl PacingReport {
    /// The report in one line.
    pub fn describe(&self) -> String {
        format!(
            "real time x{}: {} ticks, {} deadline overruns (worst {:.3} ms late); release \
             jitter median {:.1} us, p99 {:.1} us, max {:.1} us",
            self.factor,
            self.ticks,
            self.overruns,
            self.worst_overrun_ms,
            self.jitter_median_us,
            self.jitter_p99_us,
            self.jitter_max_us
        )
    }
}

impl Pacer {
    /// `factor` > 0: 1 is real time, 2 twice as fast.
    pub fn new(factor: f64, sim_start: f64) -> Pacer {
        Pacer {
            factor,
            wall_start: Instant::now(),
            sim_start,
            jitter_s: Vec::new(),
            overruns: 0,
            worst_overrun_s: 0.0,
        }
    }

    /// Waits for the wall-clock deadline of simulated time `t`.
    pub fn wait_for(&mut self, t: f64) {
        let offset = ((t - self.sim_start) / self.factor).max(0.0);
        let deadline = self.wall_start + Duration::from_secs_f64(offset);
        let now = Instant::now();
        if now > deadline {
            let late = (now - deadline).as_secs_f64();
            self.overruns += 1;
            self.worst_overrun_s = self.worst_overrun_s.max(late);
            self.jitter_s.push(late);
            return;
        }
        if deadline - now > SPIN {
            std::thread::sleep(deadline - now - SPIN);
        }
        while Instant::now() < deadline {
            std::hint::spin_loop();
        }
        self.jitter_s.push(
            Instant::now()
                .saturating_duration_since(deadline)
                .as_secs_f64(),
        );
    }

    pub fn report(&self) -> PacingReport {
        let us = |p: f64| quantile(&self.jitter_s, p).unwrap_or(0.0) * 1e6;
        PacingReport {
            factor: self.factor,
            ticks: self.jitter_s.len(),
            overruns: self.overruns,
            worst_overrun_ms: self.worst_overrun_s * 1e3,
            jitter_median_us: us(0.5),
            jitter_p99_us: us(0.99),
            jitter_max_us: us(1.0),
        }
    }
}
