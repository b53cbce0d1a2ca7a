//! The Case I command log that the 3D plant's MuJoCo oracle replays: its format, shared by
//! the test that writes and re-checks it (`tests/tests/plant3d_case1_log.rs`) and the oracle
//! (`fmu-plant/fmu-plant-3d/tests/oracle.rs`), which includes this file by path, since the two
//! crates share no library (fmu-plant-3d cannot depend on the orchestrator, which runs it).
//!
//! Two files under `tests/golden/`:
//!
//! - [`MANIFEST`], JSON: the scenario and stop time, the communication step, the 20 command
//!   columns ([`COLUMNS`]), the Plant parameters the master set (run.json's `parameters_set`,
//!   in that order), and FNV-1a hashes of the Plant's state ([`state_outputs`]) after every
//!   step, one per [`BLOCK_STEPS`] steps;
//! - [`COMMANDS`], binary: the Plant's 20 planar command inputs at every communication point
//!   `t_k = k ms`, held over the step from `t_k`. Per step a little-endian `u32` mask (bit `c`
//!   set: column `c` differs in bits from the step before; every bit on the first step), then
//!   the little-endian IEEE 754 binary64 of each set column in column order. Text would not
//!   do: 2500 steps of 20 shortest-round-trip decimals are 490 kB even leaving repeated
//!   values out, against 203 kB here; the bits are what the replay needs anyway.
//!
//! A hash instead of the states themselves: 2500 × 37 binary64 are 740 kB; a 64-bit hash
//! per 100 ms block still pins every bit of every step and says where a replay first departs.
#![allow(dead_code)] // the writer and the reader use different halves

use std::path::Path;

use serde_json::{json, Value};

/// The manifest, relative to the workspace root.
pub const MANIFEST: &str = "tests/golden/plant3d_case1_commands.json";

/// The commands, relative to the workspace root.
pub const COMMANDS: &str = "tests/golden/plant3d_case1_commands.bin";

/// How both files are made again (after a change of the controller or the plant).
pub const REGENERATE: &str =
    "cargo xtask fmus && BLESS=1 cargo test -p tests --test plant3d_case1_log";

/// The scenario the log is a run of, relative to the workspace root.
pub const SCENARIO: &str = "scenarios/3d/case1.toml";

/// Its stop time as a fraction (s): standing, the start jump, its landing, and two periodic
/// jumps (takeoffs at about 0.6, 1.2, 1.8 and 2.4 s).
pub const STOP_TIME_S: (u64, u64) = (5, 2);

/// The master's communication step of the Plant and the Tracker (s), as a fraction.
pub const STEP_S: (u64, u64) = (1, 1000);

/// The four planar joints, in `PlanarCommand` order.
pub const PAIRS: [&str; 4] = ["front_hip", "front_knee", "rear_hip", "rear_knee"];

/// The five command quantities of a motor, in `MotorCommand` order.
pub const QUANTITIES: [&str; 5] = ["tau", "q_des", "dq_des", "kp", "kd"];

/// The 20 planar command inputs of the Plant (`{quantity}_{pair}`, quantity-major), which the
/// Tracker's outputs of the same names drive in the jumping system.
pub const COLUMNS: [&str; 20] = [
    "tau_front_hip",
    "tau_front_knee",
    "tau_rear_hip",
    "tau_rear_knee",
    "q_des_front_hip",
    "q_des_front_knee",
    "q_des_rear_hip",
    "q_des_rear_knee",
    "dq_des_front_hip",
    "dq_des_front_knee",
    "dq_des_rear_hip",
    "dq_des_rear_knee",
    "kp_front_hip",
    "kp_front_knee",
    "kp_rear_hip",
    "kp_rear_knee",
    "kd_front_hip",
    "kd_front_knee",
    "kd_rear_hip",
    "kd_rear_knee",
];

/// The A1Plant3D motor names in motor order (the oracle checks them against the crate's).
pub const MOTOR_NAMES: [&str; 12] = [
    "FR_abduction",
    "FR_thigh",
    "FR_calf",
    "FL_abduction",
    "FL_thigh",
    "FL_calf",
    "RR_abduction",
    "RR_thigh",
    "RR_calf",
    "RL_abduction",
    "RL_thigh",
    "RL_calf",
];

/// How many of [`state_outputs`] are MuJoCo's qpos (the rest are its qvel).
pub const QPOS_LEN: usize = 19;

/// The Plant outputs that are MuJoCo's qpos then qvel, exactly (no sensor noise in Case I):
/// the free joint's position and quaternion, the twelve joint angles; the free joint's linear
/// velocity and body-frame angular velocity (the IMU rates), the twelve joint rates.
pub fn state_outputs() -> Vec<String> {
    let base_qpos = [
        "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz",
    ];
    let base_qvel = [
        "base_vx",
        "base_vy",
        "base_vz",
        "imu_roll_rate",
        "imu_pitch_rate",
        "imu_yaw_rate",
    ];
    let mut v: Vec<String> = base_qpos.iter().map(|s| s.to_string()).collect();
    v.extend(MOTOR_NAMES.iter().map(|m| format!("q_{m}")));
    v.extend(base_qvel.iter().map(|s| s.to_string()));
    v.extend(MOTOR_NAMES.iter().map(|m| format!("dq_{m}")));
    v
}

/// Steps per state hash: 100 ms.
pub const BLOCK_STEPS: usize = 100;

/// The commands of one communication step, in [`COLUMNS`] order.
pub type Row = [f64; 20];

/// The log.
#[derive(Clone, Debug, PartialEq)]
pub struct Log {
    /// The Plant parameters the master set, in its order, with run.json's values.
    pub parameters: Vec<(String, Value)>,
    /// The commands of step `k` (from `t_k = k ms`), for every step of the run.
    pub commands: Vec<Row>,
    /// [`block_hashes`] of the Plant's state after each step.
    pub state_hashes: Vec<String>,
}

/// The communication step (s) as the master passes it to fmi2DoStep: the binary64 nearest
/// to [`STEP_S`].
pub fn step_s() -> f64 {
    STEP_S.0 as f64 / STEP_S.1 as f64
}

/// Communication point `k` as the master passes it: the binary64 nearest to `k` steps
/// (one correctly rounded division, as the master computes it from its exact clock).
pub fn time_s(k: usize) -> f64 {
    (k as u64 * STEP_S.0) as f64 / STEP_S.1 as f64
}

/// The number of steps of the run.
pub fn steps() -> usize {
    ((STOP_TIME_S.0 * STEP_S.1) / (STOP_TIME_S.1 * STEP_S.0)) as usize
}

/// FNV-1a (64 bit) over the little-endian bytes of binary64 values: not cryptographic, but
/// nothing here is adversarial, and a single flipped bit changes it.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a(u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a {
    pub fn add(&mut self, x: f64) {
        for b in x.to_bits().to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    pub fn hex(&self) -> String {
        format!("{:016x}", self.0)
    }
}

/// One hash per [`BLOCK_STEPS`] consecutive states (each [`state_outputs`] long, the last
/// block possibly shorter).
pub fn block_hashes(states: &[Vec<f64>]) -> Vec<String> {
    states
        .chunks(BLOCK_STEPS)
        .map(|block| {
            let mut h = Fnv1a::default();
            block.iter().flatten().for_each(|&x| h.add(x));
            h.hex()
        })
        .collect()
}

/// The binary command file of `rows` (see the module docs).
pub fn encode(rows: &[Row]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut prev: Option<&Row> = None;
    for row in rows {
        let mut mask = 0u32;
        for (c, x) in row.iter().enumerate() {
            if prev.is_none_or(|p| p[c].to_bits() != x.to_bits()) {
                mask |= 1 << c;
            }
        }
        out.extend_from_slice(&mask.to_le_bytes());
        for (c, x) in row.iter().enumerate() {
            if mask & (1 << c) != 0 {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        prev = Some(row);
    }
    out
}

/// The rows of a binary command file; why not, naming the step.
pub fn decode(bytes: &[u8]) -> Result<Vec<Row>, String> {
    let mut rows: Vec<Row> = Vec::new();
    let mut rest = bytes;
    while !rest.is_empty() {
        let step = rows.len();
        let (mask, tail) =
            split::<4>(rest).ok_or(format!("step {step}: the file ends in its mask"))?;
        rest = tail;
        let mask = u32::from_le_bytes(mask);
        if mask >> COLUMNS.len() != 0 {
            return Err(format!("step {step}: mask {mask:#x} names no column"));
        }
        let mut row = match rows.last() {
            Some(r) => *r,
            None if mask == (1 << COLUMNS.len()) - 1 => [f64::NAN; 20],
            None => return Err("the first step must give every column".into()),
        };
        for (c, x) in row.iter_mut().enumerate() {
            if mask & (1 << c) != 0 {
                let (b, tail) = split::<8>(rest)
                    .ok_or(format!("step {step}: the file ends in {}", COLUMNS[c]))?;
                rest = tail;
                *x = f64::from_le_bytes(b);
            }
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The first `N` bytes of `b` and the rest, if it has them.
fn split<const N: usize>(b: &[u8]) -> Option<([u8; N], &[u8])> {
    let (head, tail) = b.split_at_checked(N)?;
    Some((head.try_into().ok()?, tail))
}

impl Log {
    /// The manifest's text and the command file's bytes.
    pub fn to_files(&self) -> (String, Vec<u8>) {
        let manifest = json!({
            "about": "Case I of the paper on A1Plant3D (scenarios/3d/case1.toml) through \
                      fmi-master: the Plant's 20 planar command inputs (the Tracker's outputs) \
                      at every communication point, for the MuJoCo oracle \
                      (fmu-plant/fmu-plant-3d/tests/oracle.rs) to replay. Format: \
                      tests/tests/plant3d_replay/mod.rs.",
            "regenerate": REGENERATE,
            "scenario": SCENARIO,
            "stop_time_s": format!("{}/{}", STOP_TIME_S.0, STOP_TIME_S.1),
            "step_s": format!("{}/{}", STEP_S.0, STEP_S.1),
            "steps": self.commands.len(),
            "columns": COLUMNS,
            "commands": COMMANDS,
            "plant_parameters": self
                .parameters
                .iter()
                .map(|(n, v)| json!([n, v]))
                .collect::<Vec<_>>(),
            "state": state_outputs(),
            "state_block_steps": BLOCK_STEPS,
            "state_fnv1a64": self.state_hashes,
        });
        let text = serde_json::to_string_pretty(&manifest).expect("a JSON value serializes") + "\n";
        (text, encode(&self.commands))
    }

    /// The committed log of the workspace at `root`; why not.
    pub fn read(root: &Path) -> Result<Log, String> {
        let path = root.join(MANIFEST);
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let m: Value =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let bad = |what: &str| format!("{}: {what}", path.display());
        let columns: Vec<&str> = m["columns"]
            .as_array()
            .ok_or_else(|| bad("no columns"))?
            .iter()
            .filter_map(Value::as_str)
            .collect();
        if columns != COLUMNS {
            return Err(bad(&format!("columns {columns:?}, expected {COLUMNS:?}")));
        }
        if m["state"] != json!(state_outputs()) || m["state_block_steps"] != json!(BLOCK_STEPS) {
            return Err(bad("another state layout than this reader's"));
        }
        let parameters = m["plant_parameters"]
            .as_array()
            .ok_or_else(|| bad("no plant_parameters"))?
            .iter()
            .map(|p| match (p[0].as_str(), &p[1]) {
                (Some(n), v) if !v.is_null() => Ok((n.to_string(), v.clone())),
                _ => Err(bad(&format!("plant parameter {p}"))),
            })
            .collect::<Result<_, _>>()?;
        let state_hashes = m["state_fnv1a64"]
            .as_array()
            .ok_or_else(|| bad("no state_fnv1a64"))?
            .iter()
            .map(|h| h.as_str().map(str::to_string).ok_or_else(|| bad("a hash")))
            .collect::<Result<_, _>>()?;
        let bin = root.join(COMMANDS);
        let bytes = std::fs::read(&bin).map_err(|e| format!("{}: {e}", bin.display()))?;
        let commands = decode(&bytes).map_err(|e| format!("{}: {e}", bin.display()))?;
        if m["steps"] != json!(commands.len()) || commands.len() != steps() {
            return Err(bad(&format!(
                "{} steps of commands, the manifest says {}, {}/{} s at {}/{} s is {}",
                commands.len(),
                m["steps"],
                STOP_TIME_S.0,
                STOP_TIME_S.1,
                STEP_S.0,
                STEP_S.1,
                steps()
            )));
        }
        Ok(Log {
            parameters,
            commands,
            state_hashes,
        })
    }
}
