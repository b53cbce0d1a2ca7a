//! Runs the paper's courses in-process (plant physics + tracker + MPC, no
//! FMI) and prints landing errors, tracking errors, torque and friction
//! figures: `cargo run --release -p fmu-controller --example course -- [1|2|3]
//! [--no-mpc] [--no-retime] [--resolve] [--ms-grid] [--rollout] [--single] [--sweep [--validate]]
//! [--trace]`.

#[path = "../tests/closed_loop/mod.rs"]
mod closed_loop;

use closed_loop::{library, report, run, RunConfig};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let case: u32 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(1);
    let mut cfg = RunConfig::case(case);
    if args.iter().any(|a| a == "--no-mpc") {
        cfg.tracker.mpc_enabled = false;
    }
    if args.iter().any(|a| a == "--no-retime") {
        cfg.scheduler.retime = false;
    }
    if args.iter().any(|a| a == "--resolve") {
        cfg.resolve_on_touchdown = true;
    }
    if args.iter().any(|a| a == "--single") {
        cfg.course.distances_m.truncate(1);
        cfg.course.heights_m.truncate(1);
        cfg.stop_time_s = 2.0;
    }
    if args.iter().any(|a| a == "--ms-grid") {
        cfg.mpc_timing = closed_loop::MpcTiming::MillisecondGrid;
    }
    if args.iter().any(|a| a == "--rollout") {
        cfg.mpc.state_reference = fmu_controller::gait_mpc::StateReference::Rollout;
    }
    closed_loop::env_overrides(&mut cfg);
    if args.iter().any(|a| a == "--sweep") {
        // Robustness: every case under small variations of what the controller
        // does not know (ground friction, payload, start position).
        let lib = library();
        let mut total = 0;
        let mut ok = 0;
        let mut line = String::new();
        for case in 1..=3 {
            let variations: [(f64, f64, f64); 6] = if args.iter().any(|a| a == "--validate") {
                [
                    (0.75, 0.0, 0.0),
                    (0.9, 0.0, 0.005),
                    (0.8, 0.2, 0.0),
                    (0.8, 0.15, -0.005),
                    (0.85, 0.1, 0.015),
                    (0.8, 0.0, -0.02),
                ]
            } else {
                [
                    (0.8, 0.0, 0.0),
                    (0.7, 0.0, 0.0),
                    (1.0, 0.0, 0.0),
                    (0.8, 0.3, 0.0),
                    (0.8, 0.0, 0.01),
                    (0.8, 0.0, -0.01),
                ]
            };
            for (mu, dm, x0) in variations {
                let mut c = cfg.clone();
                c.course = RunConfig::case(case).course;
                c.payload_kg = RunConfig::case(case).payload_kg + dm;
                c.ground_mu = mu;
                c.initial_x_m = x0;
                let r = run(&c, &lib);
                total += 1;
                ok += usize::from(r.success);
                let worst = r
                    .landings
                    .iter()
                    .map(|l| l.front_error_m.abs())
                    .fold(0.0, f64::max);
                line.push_str(&format!(
                    " {}:{}{}",
                    case,
                    r.stones_landed,
                    if r.success {
                        format!("({:.0})", 100.0 * worst)
                    } else {
                        "x".into()
                    }
                ));
            }
        }
        println!("sweep {ok}/{total}{line}");
        return;
    }
    let trace = args.iter().any(|a| a == "--trace");
    if trace {
        cfg.trace_every_ms = 5;
    }
    let lib = library();
    let r = run(&cfg, &lib);
    println!("{}", report(&format!("case {case}"), &r));
    if trace {
        for row in &r.trace {
            println!(
                "T {:.3} gt {:.3} seq {} x {:.3} z {:.3} p {:+.3} | com {:.3} {:.3} ref {:.3} {:.3} pref {:+.3} | c {:?} m {:?} | tau {:+.1} {:+.1} {:+.1} {:+.1} | f {:+.0} {:+.0} {:+.0} {:+.0} fr {:+.0} {:+.0} {:+.0} {:+.0} | feet {:.3},{:.3} {:.3},{:.3}",
                row.t, row.gait_t, row.seq, row.q[0], row.q[1], row.q[2], row.com[0], row.com[1],
                row.com_ref[0], row.com_ref[1], row.pitch_ref, row.contact, row.mode,
                row.tau[0], row.tau[1], row.tau[2], row.tau[3],
                row.f_mpc[0], row.f_mpc[1], row.f_mpc[2], row.f_mpc[3],
                row.f_ref[0], row.f_ref[1], row.f_ref[2], row.f_ref[3],
                row.foot[0][0], row.foot[0][1], row.foot[1][0], row.foot[1][1],
            );
        }
    }
}
