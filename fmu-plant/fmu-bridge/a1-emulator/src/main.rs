//! `a1-emulator`: a Unitree A1 on loopback (see the crate docs), and `a1-emulator evaluate`,
//! the jump evaluation of a bridge run on the emulator's ground truth.
#![forbid(unsafe_code)]

use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::net::{SocketAddr, UdpSocket};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use a1_emulator::{DelayLine, Impairment, LineCounts};
use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use fmi_master::{Fmu, Instance, Literal, Overrides};
use fmu_bridge::mapping::planar_command;
use fmu_bridge::robot::{low_state, Sensed, SensorErrors};
use fmu_bridge::wire::{LowCmd, WireError};
use model_description::{Causality, VarType};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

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
    Evaluate(EvalArgs),
    /// Replay the bridge's estimator offline on a ground-truth log.
    Replay(replay::ReplayArgs),
}

#[derive(Parser)]
struct RunArgs {
    /// The plant FMU to host.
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

#[derive(Parser)]
struct EvalArgs {
    /// The scenario the bridge ran.
    #[arg(long)]
    scenario: PathBuf,
    /// The emulator's ground-truth log.
    #[arg(long)]
    truth: PathBuf,
    /// The bridge run's results.csv (MPC signals; Plant.base_* are the estimates).
    #[arg(long)]
    results: PathBuf,
    /// Where to write the evaluation (JSON).
    #[arg(long)]
    output: PathBuf,
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let r = match cli.command {
        Command::Run(a) => run(&a),
        Command::Evaluate(a) => evaluate(&a),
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

/// The hosted A1Plant, by variable name.
struct Plant {
    inst: Instance,
    vars: HashMap<String, (u32, VarType)>,
    reals: Vec<(String, u32)>,
    ints: Vec<(String, u32)>,
    bools: Vec<(String, u32)>,
    cmd_vrs: [[u32; 4]; 5],
}

const JOINTS: [&str; 4] = ["front_hip", "front_knee", "rear_hip", "rear_knee"];

impl Plant {
    fn open(fmu: &Path) -> Result<(Fmu, Plant)> {
        let f = Fmu::open(fmu).with_context(|| format!("opening {}", fmu.display()))?;
        let md = f.model_description();
        let mut vars = HashMap::new();
        let (mut reals, mut ints, mut bools) = (Vec::new(), Vec::new(), Vec::new());
        for v in &md.model_variables {
            vars.insert(v.name.clone(), (v.value_reference, v.var_type));
            // The truth log has every output and every input (the commands the plant got).
            if matches!(v.causality, Causality::Output | Causality::Input) {
                let e = (v.name.clone(), v.value_reference);
                match v.var_type {
                    VarType::Real => reals.push(e),
                    VarType::Integer | VarType::Enumeration => ints.push(e),
                    VarType::Boolean => bools.push(e),
                    VarType::String => {}
                }
            }
        }
        let vr = |n: &str| -> Result<u32> {
            vars.get(n)
                .map(|x: &(u32, VarType)| x.0)
                .with_context(|| format!("{} has no variable {n}", fmu.display()))
        };
        let mut cmd_vrs = [[0; 4]; 5];
        for (f_i, field) in ["tau", "q_des", "dq_des", "kp", "kd"].iter().enumerate() {
            for (j, joint) in JOINTS.iter().enumerate() {
                cmd_vrs[f_i][j] = vr(&format!("{field}_{joint}"))?;
            }
        }
        let inst = f.instantiate("emulated A1", false, false)?;
        Ok((
            f,
            Plant {
                inst,
                vars,
                reals,
                ints,
                bools,
                cmd_vrs,
            },
        ))
    }

    fn set(&mut self, name: &str, value: &Literal) -> Result<()> {
        let (vr, ty) = *self
            .vars
            .get(name)
            .with_context(|| format!("the plant has no parameter {name}"))?;
        let text = value.to_string();
        match (ty, value) {
            (VarType::Real, Literal::Float(v)) => self.inst.set_real(&[vr], &[*v])?,
            (VarType::Real, Literal::Int(v)) => self.inst.set_real(&[vr], &[*v as f64])?,
            (VarType::Integer, Literal::Int(v)) => self
                .inst
                .set_integer(&[vr], &[i32::try_from(*v).context("integer out of range")?])?,
            (VarType::Boolean, Literal::Bool(v)) => self.inst.set_boolean(&[vr], &[*v])?,
            (VarType::Real, Literal::Text(t)) => self.inst.set_real(
                &[vr],
                &[t.parse().with_context(|| format!("{name} = {t}"))?],
            )?,
            _ => bail!("cannot set {name} ({ty:?}) to {text}"),
        }
        Ok(())
    }

    fn real(&self, name: &str) -> Result<f64> {
        let (vr, _) = *self
            .vars
            .get(name)
            .with_context(|| format!("the plant FMU has no variable {name}"))?;
        let mut v = [0.0];
        self.inst.get_real(&[vr], &mut v)?;
        Ok(v[0])
    }

    fn sensed(&self) -> Result<Sensed> {
        let r = |n: &str| self.real(n);
        let j = |p: &str| -> Result<[f64; 4]> {
            Ok([
                r(&format!("{p}_front_hip"))?,
                r(&format!("{p}_front_knee"))?,
                r(&format!("{p}_rear_hip"))?,
                r(&format!("{p}_rear_knee"))?,
            ])
        };
        Ok(Sensed {
            pitch_rad: r("imu_pitch")?,
            pitch_rate_rad_s: r("imu_pitch_rate")?,
            accel_body_m_s2: [r("imu_acc_x")?, r("imu_acc_z")?],
            q_rad: j("q")?,
            dq_rad_s: j("dq")?,
            tau_n_m: j("tau_applied")?,
            foot_force_n: [
                [r("force_front_x")?, r("force_front_z")?],
                [r("force_rear_x")?, r("force_rear_z")?],
            ],
        })
    }

    fn command(&mut self, c: &[[f64; 4]; 5]) -> Result<()> {
        for (f, row) in c.iter().enumerate() {
            self.inst.set_real(&self.cmd_vrs[f], row)?;
        }
        Ok(())
    }

    fn row(&self, out: &mut String) -> Result<()> {
        use std::fmt::Write as _;
        for (_, vr) in &self.reals {
            let mut v = [0.0];
            self.inst.get_real(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", v[0]);
        }
        for (_, vr) in &self.ints {
            let mut v = [0];
            self.inst.get_integer(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", v[0]);
        }
        for (_, vr) in &self.bools {
            let mut v = [false];
            self.inst.get_boolean(&[*vr], &mut v)?;
            let _ = write!(out, ",{}", u8::from(v[0]));
        }
        Ok(())
    }
}

/// Commands from the wire to the plant's inputs: the planar command, with damping (or a
/// zero gain) meaning no position loop.
fn plant_inputs(cmd: &LowCmd) -> [[f64; 4]; 5] {
    let p = planar_command(&cmd.motor);
    let mut q_des = p.q_des_rad;
    let mut dq_des = p.dq_des_rad_s;
    for k in 0..4 {
        // PosStopF / VelStopF, or any setpoint under a zero gain, is "no loop".
        if p.kp_n_m_per_rad[k] == 0.0 || q_des[k].abs() > 1e3 {
            q_des[k] = 0.0;
        }
        if p.kd_n_m_s_per_rad[k] == 0.0 || dq_des[k].abs() > 1e3 {
            dq_des[k] = 0.0;
        }
    }
    [
        p.tau_n_m,
        q_des,
        dq_des,
        p.kp_n_m_per_rad.map(|v| v.max(0.0)),
        p.kd_n_m_s_per_rad.map(|v| v.max(0.0)),
    ]
}

fn damping(kd: f64) -> [[f64; 4]; 5] {
    [[0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4], [kd; 4]]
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
    let (_fmu, mut plant) = Plant::open(&a.fmu)?;
    plant.inst.setup_experiment(None, 0.0, None)?;
    plant.inst.enter_initialization_mode()?;
    let mut n_params = 0;
    for p in &loaded.spec.parameters {
        if p.target.component == "Plant" {
            plant.set(&p.target.variable, &p.value)?;
            n_params += 1;
        }
    }
    let noise_seed = i64::from((a.seed % 1_000_000) as u32) + 1;
    for (name, v) in [
        ("joint_noise_std", Literal::Float(a.joint_noise)),
        ("joint_rate_noise_std", Literal::Float(a.joint_rate_noise)),
        ("imu_gyro_noise_std", Literal::Float(a.gyro_noise)),
        // The accelerometer is the emulator's own (see the loop).
        ("imu_acc_noise_std", Literal::Float(0.0)),
        ("noise_seed", Literal::Int(noise_seed)),
    ] {
        plant.set(name, &v)?;
    }
    plant.inst.exit_initialization_mode()?;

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
    for (n, _) in plant.reals.iter().chain(&plant.ints).chain(&plant.bools) {
        header.push(',');
        header.push_str(n);
    }
    writeln!(truth, "{header}")?;
    eprintln!(
        "a1-emulator: {} on {} ({} Plant parameters from {}); loss {}, latency {} s, jitter \
         ±{} s{}",
        a.fmu.display(),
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
    let mut inputs = damping(a.damping_kd);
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
    let mut v_prev = [0.0f64; 2];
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
                    inputs = plant_inputs(&cmd);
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
            inputs = damping(a.damping_kd);
            watchdog_at.push(physics_t);
            eprintln!(
                "a1-emulator: no valid command for {:.0} ms at t = {physics_t:.3} s: damping",
                cmd_age * 1e3
            );
        }
        if physics_from_tick.is_some() {
            plant.command(&inputs)?;
            plant.inst.do_step(physics_t, 1e-3, true)?;
            physics_t = ((tick + 1 - physics_from_tick.unwrap_or(0)) as f64) * 1e-3;
        }
        // Out: the state, through the impaired line.
        for k in 0..4 {
            errors.foot_force_noise_n[k] = (2.0 * unit() - 1.0) * a.force_noise;
        }
        errors.pitch_error_rad = pitch_bias + a.pitch_noise * normal(&mut unit);
        let mut s = plant.sensed()?;
        // The accelerometer as an IMU with internal oversampling reports it: the mean specific
        // force over the millisecond, from the change of the trunk velocity, plus noise. (The
        // plant's imu_acc_* is now also a 1 ms mean, of each internal step's value in its own
        // trunk frame; the emulator keeps this form, with which the bridge was measured. A
        // single 0.1 ms sample would catch a touchdown's contact spike, which a 1 kHz
        // integration turns into a velocity jump.)
        let v_now = [plant.real("base_vx")?, plant.real("base_vz")?];
        if physics_from_tick.is_some() {
            let g = a1_model::A1Params::nominal().gravity_m_s2;
            let f = [
                (v_now[0] - v_prev[0]) / 1e-3,
                (v_now[1] - v_prev[1]) / 1e-3 + g,
            ];
            let (sn, c) = s.pitch_rad.sin_cos();
            s.accel_body_m_s2 = [
                c * f[0] - sn * f[1] + a.acc_noise * normal(&mut unit),
                sn * f[0] + c * f[1] + a.acc_noise * normal(&mut unit),
            ];
        }
        v_prev = v_now;
        let state = low_state(&s, &errors, (tick * 1000) as u32, last_seq.unwrap_or(0));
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
            plant.row(&mut row)?;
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

/// A standard normal draw from uniform draws (Box–Muller).
fn normal(unit: &mut impl FnMut() -> f64) -> f64 {
    let u1 = unit().max(1e-300);
    let u2 = unit();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A CSV of numbers by column name.
struct Table {
    cols: HashMap<String, usize>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn read(path: &Path) -> Result<Table> {
        let (header, rows) =
            fmi_master::read_csv(path).with_context(|| format!("reading {}", path.display()))?;
        let cols = header
            .iter()
            .enumerate()
            .map(|(i, h)| (h.clone(), i))
            .collect();
        let rows = rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|v| v.parse::<f64>().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        Ok(Table { cols, rows })
    }

    fn col(&self, name: &str) -> Result<usize> {
        self.cols
            .get(name)
            .copied()
            .with_context(|| format!("no column {name}"))
    }
}

fn evaluate(a: &EvalArgs) -> Result<bool> {
    let loaded = fmi_master::load(&a.scenario, &Overrides::default(), orchestrator::TASKS)?;
    let Some(te) = loaded.spec.evaluator.clone() else {
        bail!("{} has no evaluation", a.scenario.display());
    };
    let mut ev = (te.make)();
    let truth = Table::read(&a.truth)?;
    let results = Table::read(&a.results)?;
    let t_col = truth.col("time")?;
    let tick_col = truth.col("tick")?;
    let Some(first) = truth.rows.first() else {
        bail!("{} is empty", a.truth.display());
    };
    let t0_tick = first[tick_col] - first[t_col];
    // Events: (physics time, group, values).
    let mut events: Vec<(f64, usize, Vec<f64>)> = Vec::new();
    let groups = ev.signals();
    let res_time = results.col("time")?;
    let res_tick = results.col("Plant.link_tick")?;
    // The run ends with the newest state the bridge received: after it the master has stopped,
    // the robot holds the last command until its own watchdog puts it in damping and then
    // sinks (the emulator runs on for a second), which is not part of the run.
    let physics_end = truth.rows.last().map_or(0.0, |r| r[t_col]);
    let run_end = results
        .rows
        .iter()
        .map(|r| r[res_tick] - t0_tick)
        .filter(|t| t.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let run_end = if run_end.is_finite() {
        run_end.min(physics_end)
    } else {
        physics_end
    };
    println!(
        "evaluated on the truth up to the run's end, t = {run_end:.3} s (the newest state the \
         bridge received; the emulator's log goes on to {physics_end:.3} s)"
    );
    for (g, group) in groups.iter().enumerate() {
        if group.component == "Plant" {
            let cols: Vec<usize> = group
                .variables
                .iter()
                .map(|v| truth.col(v))
                .collect::<Result<_>>()?;
            for r in truth.rows.iter().filter(|r| r[t_col] <= run_end) {
                events.push((r[t_col], g, cols.iter().map(|&c| r[c]).collect()));
            }
        } else {
            let cols: Vec<usize> = match group
                .variables
                .iter()
                .map(|v| results.col(&format!("{}.{v}", group.component)))
                .collect::<Result<Vec<_>>>()
            {
                Ok(c) => c,
                Err(_) if group.optional => continue,
                Err(e) => return Err(e),
            };
            // The master's time, mapped to the physics time of the state the bridge had.
            let mut last = f64::NEG_INFINITY;
            for r in &results.rows {
                let _ = r[res_time];
                let t = r[res_tick] - t0_tick;
                if t.is_finite() && t > last {
                    last = t;
                    events.push((t, g, cols.iter().map(|&c| r[c]).collect()));
                }
            }
        }
    }
    events.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    for (t, g, v) in &events {
        ev.sample(*g, *t, v);
    }
    let report = ev.finish(run_end, 0.0);
    println!("{}", report.text);

    // Estimator errors: the bridge's outputs at each logged step against the truth of the same
    // robot tick.
    let by_tick: BTreeMap<i64, usize> = truth
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| ((r[tick_col] * 1e6).round() as i64, i))
        .collect();
    let pairs = [
        ("Plant.base_x", "base_x"),
        ("Plant.base_z", "base_z"),
        ("Plant.base_pitch", "base_pitch"),
        ("Plant.base_vx", "base_vx"),
        ("Plant.base_vz", "base_vz"),
    ];
    let cols: Vec<(usize, usize)> = pairs
        .iter()
        .map(|(e, t)| Ok((results.col(e)?, truth.col(t)?)))
        .collect::<Result<_>>()?;
    // The first collision or fall in the truth: after it the robot tumbles and the errors
    // say more about the tumble than about the filter, so they are given both ways.
    let (cc, cf) = (truth.col("collision")?, truth.col("fallen")?);
    let t_fail = truth
        .rows
        .iter()
        .find(|r| r[t_col] <= run_end && (r[cc] != 0.0 || r[cf] != 0.0))
        .map_or(f64::INFINITY, |r| r[t_col]);
    let errors = |until: f64| {
        let mut sq = [0.0; 5];
        let mut max = [0.0f64; 5];
        let mut n = 0usize;
        for r in &results.rows {
            let Some(&i) = by_tick.get(&((r[res_tick] * 1e6).round() as i64)) else {
                continue;
            };
            if truth.rows[i][t_col] >= until {
                continue;
            }
            n += 1;
            for (k, (ce, ct)) in cols.iter().enumerate() {
                let mut d = r[*ce] - truth.rows[i][*ct];
                if k == 2 {
                    // Pitch: the shorter way round.
                    d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                }
                sq[k] += d * d;
                max[k] = max[k].max(d.abs());
            }
        }
        (n, sq.map(|s| (s / n.max(1) as f64).sqrt()), max)
    };
    let describe = |(n, rms, max): &(usize, [f64; 5], [f64; 5]), what: &str| {
        format!(
            "estimator vs truth {what} ({n} steps): base x RMS {:.2} cm, max {:.2} cm; base z \
             RMS {:.2} cm, max {:.2} cm; pitch RMS {:.3} deg, max {:.3} deg; vx RMS {:.3} m/s; \
             vz RMS {:.3} m/s (targets: max 3 cm, pitch 2 deg)",
            rms[0] * 100.0,
            max[0] * 100.0,
            rms[1] * 100.0,
            max[1] * 100.0,
            rms[2].to_degrees(),
            max[2].to_degrees(),
            rms[3],
            rms[4]
        )
    };
    let to_json = |(n, rms, max): &(usize, [f64; 5], [f64; 5])| {
        format!(
            "{{\"steps\": {n}, \"x_rms_m\": {}, \"x_max_m\": {}, \"z_rms_m\": {}, \"z_max_m\": \
             {}, \"pitch_rms_rad\": {}, \"pitch_max_rad\": {}, \"vx_rms_m_s\": {}, \
             \"vz_rms_m_s\": {}}}",
            rms[0], max[0], rms[1], max[1], rms[2], max[2], rms[3], rms[4]
        )
    };
    let whole = errors(f64::INFINITY);
    let before = errors(t_fail);
    println!("{}", describe(&whole, "over the run"));
    if t_fail.is_finite() {
        println!(
            "{}",
            describe(
                &before,
                &format!("before the first collision or fall, t < {t_fail:.3} s")
            )
        );
    }
    let json =
        format!(
        "{{\n  \"evaluation\": {},\n  \"estimator\": {},\n  \"estimator_before_failure\": {},\n  \
         \"first_collision_or_fall_s\": {}\n}}\n",
        report.json.trim(),
        to_json(&whole),
        to_json(&before),
        if t_fail.is_finite() { t_fail.to_string() } else { "null".into() }
    );
    std::fs::write(&a.output, json).with_context(|| format!("writing {}", a.output.display()))?;
    Ok(report.success)
}
