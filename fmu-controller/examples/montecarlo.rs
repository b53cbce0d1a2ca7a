//! In-process Monte Carlo over random courses (plant physics + tracker + MPC,
//! no FMI), for tuning the controller quickly; the user-facing sweep is
//! `orchestrator sweep`. `cargo run --release -p fmu-controller --example
//! montecarlo -- [--n N] [--seed S] [--gap LO,HI] [--height H] [--payload LO,HI]
//! [--mu LO,HI] [--latency LO,HI] [--sense MS] [--threads T] [--verbose [--all]]`
//! (latency in whole milliseconds, drawn uniformly from LO..=HI).
//!
//! The tracker's slip detector runs as in the FMUs (`NO_SLIP=1`: off; `SLIP_DIST`,
//! `SLIP_SETTLE`, `SLIP_FZ`, `SLIP_MU`, `SLIP_CONE` set its thresholds); the counts of courses
//! it fired on, and the friction its first slide revealed, are printed by true μ.
//!
//! `NO_SLIP=1 LOW_LIB=DIR [LOW_MU=0.6] [LOW_CONE=0.5]`: an oracle for a friction estimate, what
//! knowing the ground were worth: courses whose ground friction is below `LOW_MU` run with the
//! gait library in `DIR` (e.g. `gaits/library/low_friction`, planned for μ = 0.5) and the
//! MPC's friction cone at `LOW_CONE`.

#[path = "../tests/closed_loop/mod.rs"]
mod closed_loop;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use a1_model::A1Params;
use gaits::library::Library;

use closed_loop::{library, run, Course, RunConfig};

/// The friction oracle of the module docs.
struct FrictionOracle {
    library: Arc<Library>,
    below_mu: f64,
    cone_mu: f64,
}

fn friction_oracle() -> Option<FrictionOracle> {
    let dir = std::env::var("LOW_LIB").ok()?;
    let number = |name: &str, default: f64| {
        std::env::var(name)
            .ok()
            .map_or(default, |v| v.parse().expect("a number"))
    };
    let library = Library::load_dir(std::path::Path::new(&dir), &A1Params::nominal())
        .expect("the LOW_LIB library loads");
    Some(FrictionOracle {
        library: Arc::new(library),
        below_mu: number("LOW_MU", 0.6),
        cone_mu: number("LOW_CONE", 0.5),
    })
}

/// SplitMix64: enough for drawing test courses reproducibly.
struct Rng(u64);

impl Rng {
    fn new(seed: u64, index: u64) -> Self {
        let mut r = Rng(seed);
        let s = r.next();
        let mut r = Rng(s ^ index);
        let s = r.next();
        Rng(s)
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

fn pair(args: &[String], name: &str, default: (f64, f64)) -> (f64, f64) {
    let Some(i) = args.iter().position(|a| a == name) else {
        return default;
    };
    let v: Vec<f64> = args[i + 1]
        .split(',')
        .map(|x| x.parse().expect("a number"))
        .collect();
    if v.len() == 1 {
        (v[0], v[0])
    } else {
        (v[0], v[1])
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n = pair(&args, "--n", (40.0, 40.0)).0 as usize;
    let seed = pair(&args, "--seed", (1.0, 1.0)).0 as u64;
    let gap = pair(&args, "--gap", (0.6, 0.9));
    let height = pair(&args, "--height", (0.06, 0.06)).0;
    let payload = pair(&args, "--payload", (0.0, 2.0));
    let mu = pair(&args, "--mu", (0.8, 0.8));
    let latency = pair(&args, "--latency", (0.0, 0.0));
    let sense = pair(&args, "--sense", (0.0, 0.0)).0 as usize;
    let threads = pair(&args, "--threads", (2.0, 2.0)).0 as usize;
    let verbose = args.iter().any(|a| a == "--verbose");
    // With `--verbose`, one line for every successful course too (its landing errors).
    let all = verbose && args.iter().any(|a| a == "--all");
    let only = pair(&args, "--only", (-1.0, -1.0)).0;
    let trace = args.iter().any(|a| a == "--trace");
    let lib = library();
    let oracle = friction_oracle();
    let configs: Vec<RunConfig> = (0..n)
        .map(|i| {
            let mut rng = Rng::new(seed, i as u64);
            let mut cfg = RunConfig::case(1);
            let distances: Vec<f64> = (0..10).map(|_| rng.uniform(gap.0, gap.1)).collect();
            let heights: Vec<f64> = (0..10).map(|_| rng.uniform(-height, height)).collect();
            cfg.course = Course {
                distances_m: distances,
                heights_m: heights,
                stone_length_m: 0.5,
                end_length_m: 1.0,
            };
            cfg.payload_kg = rng.uniform(payload.0, payload.1);
            cfg.ground_mu = rng.uniform(mu.0, mu.1);
            cfg.actuation_latency_ms = rng.uniform(latency.0, latency.1 + 1.0).floor() as usize;
            cfg.actuation_latency_ms = cfg.actuation_latency_ms.min(latency.1 as usize);
            cfg.sensing_latency_ms = sense;
            cfg.stop_time_s = 11.0;
            closed_loop::env_overrides(&mut cfg);
            if let Some(o) = oracle.as_ref().filter(|o| cfg.ground_mu < o.below_mu) {
                cfg.mpc.plan.limits.friction_coefficient = o.cone_mu;
            }
            cfg
        })
        .collect();
    if only >= 0.0 {
        let mut c = configs[only as usize].clone();
        c.trace_every_ms = if trace {
            std::env::var("TRACE_MS")
                .ok()
                .and_then(|v| v.parse().ok())
                .unwrap_or(5)
        } else {
            0
        };
        let r = run(&c, &lib);
        println!("{}", closed_loop::report("course", &r));
        println!(
            "heights {:?}",
            c.course
                .heights_m
                .iter()
                .map(|h| (h * 100.0).round() as i32)
                .collect::<Vec<_>>()
        );
        println!("centres {:?}", c.course.centres());
        // The exact draw, to rebuild the course elsewhere (a regression test).
        println!(
            "distances_m {:?}\nheights_m {:?}\npayload_kg {:?} ground_mu {:?} latency_ms {}",
            c.course.distances_m,
            c.course.heights_m,
            c.payload_kg,
            c.ground_mu,
            c.actuation_latency_ms
        );
        for row in &r.trace {
            println!(
                "T {:.3} gt {:.3} seq {} x {:.3} z {:.3} p {:+.3} qj {:+.2} {:+.2} {:+.2} {:+.2} | c {:?} m {:?} | tau {:+.1} {:+.1} {:+.1} {:+.1} | feet {:.3},{:.3} {:.3},{:.3} | com {:.3} {:.3} ref {:.3} {:.3} pref {:+.3} | f {:+.0} {:+.0} {:+.0} {:+.0} fr {:+.0} {:+.0} {:+.0} {:+.0}",
                row.t, row.gait_t, row.seq, row.q[0], row.q[1], row.q[2], row.q[3], row.q[4], row.q[5], row.q[6],
                row.contact, row.mode,
                row.tau[0], row.tau[1], row.tau[2], row.tau[3],
                row.foot[0][0], row.foot[0][1], row.foot[1][0], row.foot[1][1],
                row.com[0], row.com[1], row.com_ref[0], row.com_ref[1], row.pitch_ref,
                row.f_mpc[0], row.f_mpc[1], row.f_mpc[2], row.f_mpc[3], row.f_ref[0], row.f_ref[1], row.f_ref[2], row.f_ref[3],
            );
        }
        return;
    }
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= configs.len() {
                    break;
                }
                let l = match &oracle {
                    Some(o) if configs[i].ground_mu < o.below_mu => &o.library,
                    _ => &lib,
                };
                let r = run(&configs[i], l);
                results.lock().expect("no panic").push((i, r));
            });
        }
    });
    let mut results = results.into_inner().expect("no panic");
    results.sort_by_key(|(i, _)| *i);
    let ok = results.iter().filter(|(_, r)| r.success).count();
    let (mut sf, mut sr, mut nl) = (0.0, 0.0, 0usize);
    let mut reasons: std::collections::BTreeMap<String, usize> = Default::default();
    for (i, r) in &results {
        for l in &r.landings {
            sf += l.front_error_m.powi(2);
            sr += l.rear_error_m.powi(2);
            nl += 1;
        }
        if r.failure.is_none() && all {
            let c = &configs[*i];
            println!(
                "  ok #{i}: front errors {:?} | payload {:.2} mu {:.2} lat {} | D {:?} H {:?}",
                r.landings
                    .iter()
                    .map(|l| (l.front_error_m * 100.0).round() as i32)
                    .collect::<Vec<_>>(),
                c.payload_kg,
                c.ground_mu,
                c.actuation_latency_ms,
                c.course
                    .distances_m
                    .iter()
                    .map(|d| (d * 100.0).round() as i32)
                    .collect::<Vec<_>>(),
                c.course
                    .heights_m
                    .iter()
                    .map(|d| (d * 100.0).round() as i32)
                    .collect::<Vec<_>>()
            );
        }
        if let Some((t, why)) = &r.failure {
            let key: String = why
                .split(|c: char| c == ':' || c.is_ascii_digit())
                .next()
                .unwrap_or("")
                .trim()
                .to_string();
            *reasons.entry(key).or_default() += 1;
            if verbose {
                let c = &configs[*i];
                let tf = r.tracker_failure.map_or(String::new(), |(t, f)| {
                    format!(" [tracker: {f:?} at {t:.3}]")
                });
                println!(
                    "  #{i}: stones {} t={t:.2} {why}{tf} | payload {:.2} mu {:.2} lat {} | D {:?} H {:?}",
                    r.stones_landed,
                    c.payload_kg,
                    c.ground_mu,
                    c.actuation_latency_ms,
                    c.course.distances_m.iter().map(|d| (d * 100.0).round() as i32).collect::<Vec<_>>(),
                    c.course.heights_m.iter().map(|d| (d * 100.0).round() as i32).collect::<Vec<_>>()
                );
            }
        }
    }
    let nl = nl.max(1) as f64;
    println!(
        "success {ok}/{n} ({:.1} %), RMS landing front {:.1} cm rear {:.1} cm, failures {:?}",
        100.0 * ok as f64 / n as f64,
        100.0 * (sf / nl).sqrt(),
        100.0 * (sr / nl).sqrt(),
        reasons
    );
    let slips: Vec<f64> = results
        .iter()
        .filter(|(_, r)| r.slip_at_s.is_some())
        .map(|(i, _)| configs[*i].ground_mu)
        .collect();
    if !slips.is_empty() {
        let band = |lo: f64, hi: f64| slips.iter().filter(|&&m| lo <= m && m < hi).count();
        println!(
            "slip switch fired in {} courses: μ < 0.6 {}, 0.6–0.7 {}, 0.7–0.8 {}, ≥ 0.8 {}",
            slips.len(),
            band(0.0, 0.6),
            band(0.6, 0.7),
            band(0.7, 0.8),
            band(0.8, f64::INFINITY)
        );
    }
    // What the slides revealed of the ground: the first estimate per course, by true μ.
    let mut bands = [(0usize, 0.0f64, f64::INFINITY, 0.0f64); 4];
    for (i, r) in &results {
        if let Some(&mu) = r.slip_estimates.first() {
            let b = (((configs[*i].ground_mu - 0.5) * 10.0).floor().max(0.0) as usize).min(3);
            let e = &mut bands[b];
            e.0 += 1;
            e.1 += mu;
            e.2 = e.2.min(mu);
            e.3 = e.3.max(mu);
        }
    }
    if bands.iter().any(|b| b.0 > 0) {
        let text: Vec<String> = bands
            .iter()
            .enumerate()
            .filter(|(_, b)| b.0 > 0)
            .map(|(k, b)| {
                format!(
                    "μ {:.1}–{:.1}: {} courses, mean {:.3} [{:.3}, {:.3}]",
                    0.5 + 0.1 * k as f64,
                    0.6 + 0.1 * k as f64,
                    b.0,
                    b.1 / b.0 as f64,
                    b.2,
                    b.3
                )
            })
            .collect();
        println!("first slide's friction estimate: {}", text.join("; "));
    }
}
