//! # a1-emulator: a Unitree A1 on loopback
//!
//! The robot at the other end of the A1Bridge's link, for tests and `cargo xtask bridge`: it
//! hosts the packaged `A1Plant.fmu` through the project's importer (so the emulated physics is
//! exactly the validated FMU), steps it in real time at 1 kHz, and speaks the A1's low-level
//! UDP messages ([`fmu_bridge::wire`]). It reports what the robot reports and nothing else
//! ([`fmu_bridge::robot`]): encoders and gyroscope with the plant's seeded white noise, an
//! accelerometer that reports the mean specific force over each millisecond (from the trunk's
//! velocity change, as an oversampling IMU does) with seeded noise and bias,
//! foot force sensors with noise; never the base position. It applies the motor commands as the
//! A1's motor drivers do (`tau + Kp (q_d − q) + Kd (dq_d − dq)`, saturated: the plant's motor
//! PD), has its own watchdog (no valid command for 20 ms → damping), and writes its ground
//! truth, every millisecond, to a CSV log.
//!
//! `--physics mujoco` puts the A1 of MuJoCo Menagerie in 3D behind the same link instead
//! (`fmu_plant_3d`'s library API with A1Plant3D's default parameters and the scenario's course
//! and start): twelve motors each applying its own command, every motor's encoder and torque,
//! the full IMU (quaternion, gyroscope, accelerometer) and the four foot sensors from the 3D
//! physics, and a ground-truth log with A1Plant3D's output names (base y, roll, yaw, every
//! foot in 3D). The default stays the planar physics.
//!
//! The link can be impaired ([`Impairment`], seeded): packet loss, latency, jitter, and a cut
//! (everything dropped, both ways, for a while).
//!
//! Before the first servo command the physics waits (the robot stands where the scenario puts
//! it) while the robot clock (`tick`) runs, as a robot that has not been commanded yet.

use std::collections::BTreeMap;

use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What the link does to datagrams (each direction on its own, same settings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impairment {
    /// Probability that a datagram is lost (0..1).
    pub loss: f64,
    /// Fixed delay (s).
    pub latency_s: f64,
    /// Uniform jitter ±this (s) on top of the delay (never before it was sent).
    pub jitter_s: f64,
    /// Everything is dropped in `[cut.0, cut.0 + cut.1)` (s of robot clock).
    pub cut: Option<(f64, f64)>,
}

impl Impairment {
    /// A perfect link.
    pub const NONE: Impairment = Impairment {
        loss: 0.0,
        latency_s: 0.0,
        jitter_s: 0.0,
        cut: None,
    };
}

/// Counts of what a [`DelayLine`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LineCounts {
    /// Datagrams offered.
    pub offered: u64,
    /// Lost at random.
    pub lost: u64,
    /// Dropped by the cut.
    pub cut: u64,
    /// Handed on.
    pub delivered: u64,
}

/// One direction of an impaired link: datagrams in, datagrams out when due.
#[derive(Clone, Debug)]
pub struct DelayLine {
    imp: Impairment,
    rng: ChaCha8Rng,
    /// Due time (µs), arrival order → datagram.
    queue: BTreeMap<(u64, u64), Vec<u8>>,
    order: u64,
    /// What happened.
    pub counts: LineCounts,
}

fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    // 53 random bits → [0, 1).
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

impl DelayLine {
    /// A line with its own ChaCha8 stream (`seed`, `stream`): reproducible.
    pub fn new(imp: Impairment, seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self {
            imp,
            rng,
            queue: BTreeMap::new(),
            order: 0,
            counts: LineCounts::default(),
        }
    }

    /// Sets (or clears) the cut window.
    pub fn set_cut(&mut self, cut: Option<(f64, f64)>) {
        self.imp.cut = cut;
    }

    /// Offers a datagram at time `now_s`. Two random draws per datagram whatever happens, so
    /// a run's draws do not depend on the outcome.
    pub fn push(&mut self, now_s: f64, datagram: Vec<u8>) {
        self.counts.offered += 1;
        let lose = uniform(&mut self.rng);
        let jitter = (2.0 * uniform(&mut self.rng) - 1.0) * self.imp.jitter_s;
        if let Some((start, len)) = self.imp.cut {
            if now_s >= start && now_s < start + len {
                self.counts.cut += 1;
                return;
            }
        }
        if lose < self.imp.loss {
            self.counts.lost += 1;
            return;
        }
        let due = now_s + (self.imp.latency_s + jitter).max(0.0);
        let due_us = (due * 1e6).round().max(0.0) as u64;
        self.order += 1;
        self.queue.insert((due_us, self.order), datagram);
    }

    /// The datagrams due at `now_s`, in due order (jitter can reorder them).
    pub fn due(&mut self, now_s: f64) -> Vec<Vec<u8>> {
        let now_us = (now_s * 1e6).round().max(0.0) as u64;
        let later = self.queue.split_off(&(now_us + 1, 0));
        let due = std::mem::replace(&mut self.queue, later);
        self.counts.delivered += due.len() as u64;
        due.into_values().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(imp: Impairment, seed: u64) -> (LineCounts, Vec<(u64, u8)>) {
        let mut line = DelayLine::new(imp, seed, 0);
        let mut out = Vec::new();
        for k in 0..10_000u64 {
            let t = k as f64 * 1e-3;
            line.push(t, vec![(k % 251) as u8]);
            for d in line.due(t) {
                out.push((k, d[0]));
            }
        }
        for d in line.due(1e9) {
            out.push((u64::MAX, d[0]));
        }
        (line.counts, out)
    }

    #[test]
    fn loss_is_seeded_reproducible_and_near_its_rate() {
        let imp = Impairment {
            loss: 0.01,
            ..Impairment::NONE
        };
        let (a, out_a) = run(imp, 5);
        let (b, out_b) = run(imp, 5);
        assert_eq!(a, b);
        assert_eq!(out_a, out_b);
        // 10 000 draws at p = 0.01: mean 100, sd 9.9; 4 sd either side.
        assert!((60..=140).contains(&a.lost), "{a:?}");
        assert_eq!(a.delivered + a.lost, 10_000);
        let (c, _) = run(imp, 6);
        assert_ne!(
            a.lost, c.lost,
            "another seed, another draw (fails with p ~ 4 %)"
        );
    }

    #[test]
    fn latency_delays_by_whole_steps_and_jitter_stays_in_its_band() {
        let (c, out) = run(
            Impairment {
                latency_s: 0.002,
                ..Impairment::NONE
            },
            1,
        );
        assert_eq!(c.delivered, 10_000);
        // Sent at step k, delivered at step k + 2 (the last two after the end).
        assert!(out[..9_998]
            .iter()
            .enumerate()
            .all(|(i, &(k, v))| k == i as u64 + 2 && v == (i % 251) as u8));
        let mut line = DelayLine::new(
            Impairment {
                latency_s: 0.001,
                jitter_s: 0.0005,
                ..Impairment::NONE
            },
            3,
            0,
        );
        let mut reordered = 0;
        let mut last = -1i64;
        for k in 0..5_000u64 {
            let t = k as f64 * 1e-3;
            line.push(t, (k as u32).to_le_bytes().to_vec());
            // Poll at 0.1 ms to see the jitter.
            for sub in 0..10 {
                let now = t + sub as f64 * 1e-4;
                for d in line.due(now) {
                    let sent = i64::from(u32::from_le_bytes([d[0], d[1], d[2], d[3]]));
                    let delay = now - sent as f64 * 1e-3;
                    assert!(
                        (0.0005 - 1e-9..=0.0015 + 1e-4 + 1e-9).contains(&delay),
                        "delay {delay}"
                    );
                    if sent < last {
                        reordered += 1;
                    }
                    last = last.max(sent);
                }
            }
        }
        assert_eq!(line.counts.lost, 0);
        // ±0.5 ms at 1 kHz: reordering is impossible (a packet leaves at most 1 ms after the
        // previous one, which left at least 0.5 ms after its send).
        assert_eq!(reordered, 0);
    }

    #[test]
    fn a_cut_drops_everything_in_its_window_both_ways() {
        let imp = Impairment {
            cut: Some((1.0, 0.05)),
            ..Impairment::NONE
        };
        let (c, out) = run(imp, 1);
        assert_eq!(c.cut, 50);
        assert!(out.iter().all(|&(k, _)| !(1000..1050).contains(&k)));
    }
}
