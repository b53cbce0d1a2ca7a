//! The progress bars of `run` and `sweep`: shown only on a terminal; `run`'s only once a run
//! has taken more than a second, so short runs and piped output stay quiet.

use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

const SHOW_AFTER: Duration = Duration::from_secs(1);

pub struct Progress {
    enabled: bool,
    started: Instant,
    bar: Option<ProgressBar>,
    last_draw: Instant,
}

impl Progress {
    pub fn new(terminal: bool) -> Progress {
        Progress {
            enabled: terminal,
            started: Instant::now(),
            bar: None,
            last_draw: Instant::now(),
        }
    }

    /// Simulated time `t` of `stop` seconds.
    pub fn update(&mut self, t: f64, stop: f64) {
        // Every tick calls this; redrawing 20 times a second is plenty.
        if !self.enabled || self.last_draw.elapsed() < Duration::from_millis(50) {
            return;
        }
        self.last_draw = Instant::now();
        let ms = |s: f64| (s.max(0.0) * 1e3) as u64;
        match &self.bar {
            Some(bar) => bar.set_position(ms(t)),
            None if self.started.elapsed() >= SHOW_AFTER => {
                let bar = ProgressBar::new(ms(stop));
                bar.set_style(
                    ProgressStyle::with_template(
                        "{bar:40} {msg} simulated, {elapsed_precise} elapsed, eta {eta}",
                    )
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                bar.set_position(ms(t));
                self.bar = Some(bar);
            }
            None => {}
        }
        if let Some(bar) = &self.bar {
            bar.set_message(format!("{t:.3}/{stop:.3} s"));
        }
    }

    pub fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

/// Courses done of a sweep; updated from the worker threads.
pub struct Courses {
    bar: Option<ProgressBar>,
}

impl Courses {
    pub fn new(terminal: bool) -> Courses {
        Courses {
            bar: terminal.then(|| {
                let bar = ProgressBar::new(0);
                bar.set_style(
                    ProgressStyle::with_template(
                        "{bar:40} {pos}/{len} courses, {elapsed_precise} elapsed, eta {eta}",
                    )
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                bar
            }),
        }
    }

    pub fn update(&self, done: usize, total: usize) {
        if let Some(bar) = &self.bar {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        }
    }

    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
