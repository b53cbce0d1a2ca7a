//! `a1-emulator`: a Unitree A1 on loopback (see the crate docs) with a planar
//! ([`planar`]) or a 3D ([`mujoco`]) physics behind the [`physics::Physics`] trait, and
//! `a1-emulator evaluate`, the jump evaluation of a bridge run on the emulator's ground truth
//! ([`evaluate`]).
#![forbid(unsafe_code)]

use std::fs::File;
use std::io::{BufWriter, Write};
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use a1_emulator::{DelayLine, Impairment, LineCounts};
use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use fmi_master::{Literal, Overrides};
use fmu_bridge::robot::SensorErrors;
use fmu_bridge::wire::{LowCmd, WireError};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::physics::{normal, Physics};
use crate::planar::PlantNoise;

mod evaluate;
mod mujoco;
mod physics;
mod planar;
mod replay;

#[derive(Parser)]
#[command(about = "A Unitree A1 on loopback for the A1Bridge FMU")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the emulated robot until the bridge goes quiet.
    Run(RunArgs),
    /// Evaluate a bridge run on the emulator's ground truth.
    Evaluate(evaluate::EvalArgs),
    /// Replay the bridge's estimator offline on a ground-truth log.
    Replay(replay::ReplayArgs),
}

/// The robot's physics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum PhysicsKind {
    /// The packaged A1Plant FMU (`--fmu`): the sagittal model, left and right legs as one.
    Planar,
    /// The A1 of MuJoCo Menagerie in 3D (`fmu_plant_3d`, A1Plant3D's default parameters):
    /// twelve motors, abduction, roll and yaw.
    Mujoco,
}

#[derive(Parser)]
struct RunArgs {
    /// The physics behind the link.
    #[arg(long, value_enum, default_value_t = PhysicsKind::Planar)]
    physics: PhysicsKind,
    /// The plant FMU to host (planar physics only).
    #[arg(long, default_value = "target/fmu/A1Plant.fmu")]
    fmu: PathBuf,
    /// The scenario whose course and Plant parameters the robot stands on.
    #[arg(long)]
    scenario: PathBuf,
    /// UDP address to serve on (the A1's low-level port is 8007).
    #[arg(long, default_value = "127.0.0.1:8007")]
    listen: String,
    /// Ground-truth log (CSV, every millisecond).
    #[arg(long)]
    truth: PathBuf,
    /// Summary of the run (JSON).
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Packet loss probability, each direction.
    #[arg(long, default_value_t = 0.0)]
    loss: f64,
    /// Link latency (s), each direction.
    #[arg(long, default_value_t = 0.0)]
    latency: f64,
    /// Uniform jitter ±(s), each direction.
    #[arg(long, default_value_t = 0.0)]
    jitter: f64,
    /// Drop everything from this robot time on (s after the first servo command) ...
    #[arg(long)]
    cut_at: Option<f64>,
    /// ... for this long (s).
    #[arg(long, default_value_t = 0.05)]
    cut_for: f64,
    /// Seed of the link impairments, the IMU bias and the foot force noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// No valid command for this long: damping (s).
    #[arg(long, default_value_t = 0.02)]
    watchdog: f64,
    /// Kd of the emulator's damping (N m s/rad per motor).
    #[arg(long, default_value_t = 2.0)]
    damping_kd: f64,
    /// Encoder noise (rad), the plant's `joint_noise_std`.
    #[arg(long, default_value_t = 2e-4)]
    joint_noise: f64,
    /// Joint rate noise (rad/s), the plant's `joint_rate_noise_std`.
    #[arg(long, default_value_t = 0.02)]
    joint_rate_noise: f64,
    /// Gyroscope noise (rad/s).
    #[arg(long, default_value_t = 0.005)]
    gyro_noise: f64,
    /// Accelerometer noise (m/s²).
    #[arg(long, default_value_t = 0.1)]
    acc_noise: f64,
    /// Largest accelerometer bias per axis (m/s²; drawn uniformly from ±this, seeded).
    #[arg(long, default_value_t = 0.05)]
    acc_bias: f64,
    /// Bound of the IMU orientation's pitch bias (rad; drawn uniformly from ±this, seeded).
    /// A1's IMU fuses gyro and accelerometer; a few tenths of a degree of tilt error is what
    /// such a filter leaves (default 0.005 rad = 0.29°).
    #[arg(long, default_value_t = 0.005)]
    pitch_bias: f64,
    /// White noise of the IMU orientation's pitch (rad, standard deviation; default 0.002 rad
    /// = 0.11°).
    #[arg(long, default_value_t = 0.002)]
    pitch_noise: f64,
    /// Foot force sensor noise (N, uniform ±).
    #[arg(long, default_value_t = 2.0)]
    force_noise: f64,
    /// After the physics started, exit when no command came for this long (s).
    #[arg(long, default_value_t = 1.0)]
    idle_exit: f64,
    /// Exit after this much physics time at the latest (s; default: the scenario's stop time
    /// plus 5 s).
    #[arg(long)]
    max_time: Option<f64>,
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let r = match cli.command {
        Command::Run(a) => run(&a),
        Command::Evaluate(a) => evaluate::evaluate(&a),
        Command::Replay(a) => replay::replay(&a),
    };
    match r {
        Ok(true) => std::process::ExitCode::SUCCESS,
        Ok(false) => std::process::ExitCode::from(1),
        Err(e) => {
            eprintln!("a1-emulator: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

#[derive(Default)]
struct CmdCounts {
    received: u64,
    accepted: u64,
    crc_errors: u64,
    malformed: u64,
    stale: u64,
}

fn line_json(c: &LineCounts) -> String {
    format!(
        "{{\"offered\": {}, \"lost\": {}, \"cut\": {}, \"delivered\": {}}}",
        c.offered, c.lost, c.cut, c.delivered
    )
}

fn run(a: &RunArgs) -> Result<bool> {
    let loaded = fmi_master::load(&a.scenario, &Overrides::default(), orchestrator::TASKS)
        .with_context(|| format!("loading {}", a.scenario.display()))?;
    let stop = loaded.spec.stop.as_ref().map_or(15.0, |(r, _)| r.to_f64());
    let max_time = a.max_time.unwrap_or(stop + 5.0);
    let parameters: Vec<(String, Literal)> = loaded
        .spec
        .parameters
        .iter()
        .filter(|p| p.target.component == "Plant")
        .map(|p| (p.target.variable.clone(), p.value.clone()))
        .collect();
    let noise_seed = i64::from((a.seed % 1_000_000) as u32) + 1;
    let noise = PlantNoise {
        joint_rad: a.joint_noise,
        joint_rate_rad_s: a.joint_rate_noise,
        gyro_rad_s: a.gyro_noise,
        seed: noise_seed,
    };
    let mut physics: Box<dyn Physics> = match a.physics {
        PhysicsKind::Planar => Box::new(planar::Plant::new(
            &a.fmu,
            &parameters,
            noise,
            a.acc_noise,
            a.damping_kd,
        )?),
        PhysicsKind::Mujoco => Box::new(mujoco::Mujoco::new(
            &parameters,
            noise,
            a.acc_noise,
            a.damping_kd,
        )?),
    };
    let n_params = parameters.len();

    let mut rng = ChaCha8Rng::seed_from_u64(a.seed);
    rng.set_stream(2);
    let mut unit = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let mut errors = SensorErrors {
        accel_bias_m_s2: [
            (2.0 * unit() - 1.0) * a.acc_bias,
            (2.0 * unit() - 1.0) * a.acc_bias,
        ],
        gyro_bias_rad_s: 0.0,
        foot_force_noise_n: [0.0; 4],
        pitch_error_rad: 0.0,
    };
    // Drawn after the accelerometer bias, so a seed's accelerometer bias is what it was
    // before the pitch error existed.
    let pitch_bias = (2.0 * unit() - 1.0) * a.pitch_bias;

    let socket = UdpSocket::bind(&a.listen).with_context(|| format!("binding {}", a.listen))?;
    socket.set_nonblocking(true)?;
    // Impairments run on the robot clock from the first servo command (the cut's origin).
    let imp = Impairment {
        loss: a.loss,
        latency_s: a.latency,
        jitter_s: a.jitter,
        cut: None,
    };
    let mut inbound = DelayLine::new(imp, a.seed, 0);
    let mut outbound = DelayLine::new(imp, a.seed, 1);

    let mut truth = BufWriter::new(
        File::create(&a.truth).with_context(|| format!("creating {}", a.truth.display()))?,
    );
    let mut header = String::from("time,tick,damping,command_age");
    for n in physics.columns() {
        header.push(',');
        header.push_str(&n);
    }
    writeln!(truth, "{header}")?;
    eprintln!(
        "a1-emulator: {} on {} ({} Plant parameters from {}); loss {}, latency {} s, jitter \
         ±{} s{}",
        physics.describe(),
        a.listen,
        n_params,
        a.scenario.display(),
        a.loss,
        a.latency,
        a.jitter,
        a.cut_at.map_or(String::new(), |c| format!(
            ", cut at {c} s for {} s",
            a.cut_for
        ))
    );

    let start = Instant::now();
    let mut peer: Option<SocketAddr> = None;
    let mut counts = CmdCounts::default();
    let mut last_seq: Option<u32> = None;
    let mut last_cmd_tick: Option<u64> = None;
    let mut physics_from_tick: Option<u64> = None;
    let mut physics_t = 0.0;
    let mut damping_now = true;
    let mut watchdog_at: Vec<f64> = Vec::new();
    let mut overruns = 0u64;
    let mut worst_late = 0.0f64;
    let mut buf = [0u8; 2048];
    let mut row = String::new();
    let mut tick: u64 = 0;
    loop {
        // The robot clock: one tick per millisecond of wall time.
        let deadline = start + Duration::from_micros(tick * 1000);
        let now = Instant::now();
        if now > deadline + Duration::from_micros(1000) {
            overruns += 1;
            worst_late = worst_late.max((now - deadline).as_secs_f64());
        }
        if deadline > now {
            // Sleep only, no spinning: the master paces itself with a spin, and on a loaded
            // machine a second spinning process is what gets descheduled for milliseconds.
            // The OS wakes a sleeper tens of microseconds late, which is the robot's jitter.
            std::thread::sleep(deadline - now);
        }
        let now_s = tick as f64 * 1e-3;
        // In: everything waiting on the socket goes through the impaired line.
        loop {
            match socket.recv_from(&mut buf) {
                Ok((n, from)) => {
                    let mut d = buf[..n].to_vec();
                    d.extend_from_slice(&from.to_string().into_bytes());
                    d.push(n as u8);
                    d.push((n >> 8) as u8);
                    inbound.push(now_s, d);
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                Err(e) => return Err(e).context("receiving"),
            }
        }
        for d in inbound.due(now_s) {
            let len = d.len();
            if len < 2 {
                continue;
            }
            let n = usize::from(d[len - 2]) | (usize::from(d[len - 1]) << 8);
            let Some((payload, addr)) = d.get(..n).zip(d.get(n..len - 2)) else {
                continue;
            };
            counts.received += 1;
            match LowCmd::decode(payload) {
                Ok(cmd) => {
                    if last_seq.is_some_and(|s| cmd.reserve.wrapping_sub(s) as i32 <= 0) {
                        counts.stale += 1;
                        continue;
                    }
                    counts.accepted += 1;
                    last_seq = Some(cmd.reserve);
                    last_cmd_tick = Some(tick);
                    peer = std::str::from_utf8(addr).ok().and_then(|s| s.parse().ok());
                    let servo = !cmd.motor[..12].iter().all(fmu_bridge::mapping::is_damping);
                    if servo && physics_from_tick.is_none() {
                        physics_from_tick = Some(tick);
                        if let Some(c) = a.cut_at {
                            let cut = Some((now_s + c, a.cut_for));
                            inbound.set_cut(cut);
                            outbound.set_cut(cut);
                        }
                    }
                    physics.command(&cmd);
                    damping_now = false;
                }
                Err(WireError::Crc { .. }) => counts.crc_errors += 1,
                Err(_) => counts.malformed += 1,
            }
        }
        // The robot's own watchdog.
        let cmd_age = last_cmd_tick.map_or(f64::INFINITY, |t| (tick - t) as f64 * 1e-3);
        if physics_from_tick.is_some() && cmd_age > a.watchdog && !damping_now {
            damping_now = true;
            physics.damp(a.damping_kd);
            watchdog_at.push(physics_t);
            eprintln!(
                "a1-emulator: no valid command for {:.0} ms at t = {physics_t:.3} s: damping",
                cmd_age * 1e3
            );
        }
        if physics_from_tick.is_some() {
            physics.step(physics_t, 1e-3)?;
            physics_t = ((tick + 1 - physics_from_tick.unwrap_or(0)) as f64) * 1e-3;
        }
        // Out: the state, through the impaired line.
        for k in 0..4 {
            errors.foot_force_noise_n[k] = (2.0 * unit() - 1.0) * a.force_noise;
        }
        errors.pitch_error_rad = pitch_bias + a.pitch_noise * normal(&mut unit);
        let state = physics.low_state(
            &errors,
            physics_from_tick.is_some(),
            &mut unit,
            (tick * 1000) as u32,
            last_seq.unwrap_or(0),
        )?;
        outbound.push(now_s, state.encode().to_vec());
        for d in outbound.due(now_s) {
            if let Some(p) = peer {
                match socket.send_to(&d, p) {
                    Ok(_) => {}
                    Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => {}
                    Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {}
                    Err(e) => return Err(e).context("sending"),
                }
            }
        }
        if physics_from_tick.is_some() {
            row.clear();
            use std::fmt::Write as _;
            let _ = write!(
                row,
                "{physics_t},{},{},{}",
                (tick * 1000) as f64 * 1e-6,
                u8::from(damping_now),
                if cmd_age.is_finite() { cmd_age } else { -1.0 }
            );
            physics.row(&mut row)?;
            writeln!(truth, "{row}")?;
            if physics_t >= max_time {
                break;
            }
        }
        // The bridge went quiet (after the run, or it never started the physics).
        if last_cmd_tick.is_some() && cmd_age > a.idle_exit {
            break;
        }
        if last_cmd_tick.is_none() && now_s > 60.0 {
            bail!("no command from a bridge within 60 s");
        }
        tick += 1;
    }
    truth.flush()?;
    let summary = format!(
        "{{\n  \"physics_s\": {physics_t},\n  \"physics_from_tick_s\": {},\n  \"commands\": \
         {{\"received\": {}, \"accepted\": {}, \"crc_errors\": {}, \"malformed\": {}, \
         \"stale_or_duplicate\": {}}},\n  \"watchdog_damping_at_s\": {:?},\n  \"inbound\": \
         {},\n  \"outbound\": {},\n  \"loop_overruns\": {overruns},\n  \"worst_late_ms\": \
         {}\n}}\n",
        physics_from_tick.unwrap_or(0) as f64 * 1e-3,
        counts.received,
        counts.accepted,
        counts.crc_errors,
        counts.malformed,
        counts.stale,
        watchdog_at,
        line_json(&inbound.counts),
        line_json(&outbound.counts),
        worst_late * 1e3
    );
    eprint!("a1-emulator: done\n{summary}");
    if let Some(p) = &a.summary {
        std::fs::write(p, &summary).with_context(|| format!("writing {}", p.display()))?;
    }
    Ok(true)
}
