//! The A1's low-level UDP messages, `LowCmd` and `LowState`, byte for byte as Unitree's
//! `unitree_legged_sdk` **v3.2** declares them in `include/unitree_legged_sdk/comm.h`
//! (`#pragma pack(1)`, little-endian; read from the copy in the public repository
//! `Lr-2002/A1_raspi_py`, commit `1212bd28`, which is the A1's v3.2 header: `LowState` without
//! the `BmsState` that v3.3 inserts, `LowCmd` with `std::array<LED, 4> led` where v3.3 has
//! `BmsCmd bms`). Every offset below was written out by hand from that header and is checked
//! by a test; nothing is derived from a Rust struct layout.
//!
//! ```text
//! MotorCmd (33 B)   mode u8 @0, q f32 @1, dq f32 @5, tau f32 @9, Kp f32 @13, Kd f32 @17,
//!                   reserve [u32; 3] @21
//! LowCmd (730 B)    levelFlag u8 @0, commVersion u16 @1, robotID u16 @3, SN u32 @5,
//!                   bandWidth u8 @9, motorCmd [MotorCmd; 20] @10, led [u8 r,g,b; 4] @670,
//!                   wirelessRemote [u8; 40] @682, reserve u32 @722, crc u32 @726
//! IMU (53 B)        quaternion [f32; 4] (w,x,y,z) @0, gyroscope [f32; 3] @16,
//!                   accelerometer [f32; 3] @28, rpy [f32; 3] @40, temperature i8 @52
//! MotorState (38 B) mode u8 @0, q @1, dq @5, ddq @9, tauEst @13, q_raw @17, dq_raw @21,
//!                   ddq_raw @25 (f32), temperature i8 @29, reserve [u32; 2] @30
//! LowState (891 B)  levelFlag u8 @0, commVersion u16 @1, robotID u16 @3, SN u32 @5,
//!                   bandWidth u8 @9, imu @10, motorState [MotorState; 20] @63,
//!                   footForce [i16; 4] @823, footForceEst [i16; 4] @831, tick u32 @839,
//!                   wirelessRemote [u8; 40] @843, reserve u32 @883, crc u32 @887
//! ```
//!
//! **CRC.** The SDK computes `crc32_core((uint32_t*)&msg, (sizeof(msg) >> 2) - 1)`: the
//! bit-serial CRC-32 with polynomial `0x04C11DB7`, initial value `0xFFFFFFFF`, no reflection
//! and no final XOR, fed one 32-bit word at a time, most significant bit first, the words read
//! from memory in the host's (little-endian) order. With the packed sizes that covers the
//! first 181 words (724 bytes) of a `LowCmd` and the first 221 words (884 bytes) of a
//! `LowState`: the upper two bytes of `LowCmd.reserve` (724..726) and the upper three bytes of
//! `LowState.reserve` (884..887) are outside the checksum, exactly as with the SDK. [`crc32_words`] is that algorithm; a test checks it against an independent
//! byte-wise CRC-32/MPEG-2 (check value `0x0376E6E7` for `"123456789"`).
//!
//! Decoding never panics and never trusts the packet: a wrong length, a wrong `levelFlag` or a
//! CRC mismatch is a [`WireError`], and non-finite floats are reported by the consumer's checks
//! ([`LowState::is_finite`]).
//!
//! This layout has not been tried against a physical A1.

/// Motor slots in both messages (the A1 uses 12).
pub const MOTOR_SLOTS: usize = 20;
/// `levelFlag` of low-level messages (`LOWLEVEL` in comm.h).
pub const LOWLEVEL: u8 = 0xff;
/// Motor mode "servo" (closed-loop FOC): the driver applies `tau + Kp (q - q_m) + Kd (dq - dq_m)`.
pub const MODE_SERVO: u8 = 0x0A;
/// Motor mode "stop": the driver applies nothing.
pub const MODE_STOP: u8 = 0x00;
/// `PosStopF` of comm.h: a `q` that turns the position loop off.
pub const POS_STOP_F: f32 = 2.146e9;
/// `VelStopF` of comm.h: a `dq` that turns the velocity loop off.
pub const VEL_STOP_F: f32 = 16000.0;

/// `sizeof(MotorCmd)`.
pub const MOTOR_CMD_LEN: usize = 33;
/// `sizeof(MotorState)`.
pub const MOTOR_STATE_LEN: usize = 38;
/// `sizeof(IMU)`.
pub const IMU_LEN: usize = 53;
/// `sizeof(LowCmd)`: what goes on the wire.
pub const LOW_CMD_LEN: usize = 730;
/// `sizeof(LowState)`: what goes on the wire.
pub const LOW_STATE_LEN: usize = 891;

/// Byte offsets inside `MotorCmd`.
pub mod motor_cmd {
    /// `mode`.
    pub const MODE: usize = 0;
    /// `q` (rad).
    pub const Q: usize = 1;
    /// `dq` (rad/s).
    pub const DQ: usize = 5;
    /// `tau` (N m).
    pub const TAU: usize = 9;
    /// `Kp` (N m/rad).
    pub const KP: usize = 13;
    /// `Kd` (N m s/rad).
    pub const KD: usize = 17;
    /// `reserve[3]`.
    pub const RESERVE: usize = 21;
}

/// Byte offsets inside `LowCmd`.
pub mod low_cmd {
    /// `levelFlag`.
    pub const LEVEL_FLAG: usize = 0;
    /// `commVersion`.
    pub const COMM_VERSION: usize = 1;
    /// `robotID`.
    pub const ROBOT_ID: usize = 3;
    /// `SN`.
    pub const SN: usize = 5;
    /// `bandWidth`.
    pub const BAND_WIDTH: usize = 9;
    /// `motorCmd[0]`.
    pub const MOTOR_CMD: usize = 10;
    /// `led[0]`.
    pub const LED: usize = 670;
    /// `wirelessRemote[0]`.
    pub const WIRELESS_REMOTE: usize = 682;
    /// `reserve` (this implementation: the bridge's command sequence number).
    pub const RESERVE: usize = 722;
    /// `crc`.
    pub const CRC: usize = 726;
}

/// Byte offsets inside `IMU`.
pub mod imu {
    /// `quaternion[4]` (w, x, y, z).
    pub const QUATERNION: usize = 0;
    /// `gyroscope[3]` (rad/s).
    pub const GYROSCOPE: usize = 16;
    /// `accelerometer[3]` (m/s²).
    pub const ACCELEROMETER: usize = 28;
    /// `rpy[3]` (rad).
    pub const RPY: usize = 40;
    /// `temperature`.
    pub const TEMPERATURE: usize = 52;
}

/// Byte offsets inside `MotorState`.
pub mod motor_state {
    /// `mode`.
    pub const MODE: usize = 0;
    /// `q` (rad).
    pub const Q: usize = 1;
    /// `dq` (rad/s).
    pub const DQ: usize = 5;
    /// `ddq` (rad/s²).
    pub const DDQ: usize = 9;
    /// `tauEst` (N m).
    pub const TAU_EST: usize = 13;
    /// `q_raw`.
    pub const Q_RAW: usize = 17;
    /// `dq_raw`.
    pub const DQ_RAW: usize = 21;
    /// `ddq_raw`.
    pub const DDQ_RAW: usize = 25;
    /// `temperature`.
    pub const TEMPERATURE: usize = 29;
    /// `reserve[2]`.
    pub const RESERVE: usize = 30;
}

/// Byte offsets inside `LowState`.
pub mod low_state {
    /// `levelFlag`.
    pub const LEVEL_FLAG: usize = 0;
    /// `commVersion`.
    pub const COMM_VERSION: usize = 1;
    /// `robotID`.
    pub const ROBOT_ID: usize = 3;
    /// `SN`.
    pub const SN: usize = 5;
    /// `bandWidth`.
    pub const BAND_WIDTH: usize = 9;
    /// `imu`.
    pub const IMU: usize = 10;
    /// `motorState[0]`.
    pub const MOTOR_STATE: usize = 63;
    /// `footForce[4]`.
    pub const FOOT_FORCE: usize = 823;
    /// `footForceEst[4]`.
    pub const FOOT_FORCE_EST: usize = 831;
    /// `tick` (µs of the robot's motion controller).
    pub const TICK: usize = 839;
    /// `wirelessRemote[40]`.
    pub const WIRELESS_REMOTE: usize = 843;
    /// `reserve` (the emulator echoes the newest applied command's sequence number here).
    pub const RESERVE: usize = 883;
    /// `crc`.
    pub const CRC: usize = 887;
}

/// Why a datagram was not accepted.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WireError {
    /// Not the size of the message.
    #[error("{got} bytes, a {what} has {expected}")]
    Length {
        /// Which message.
        what: &'static str,
        /// Its size.
        expected: usize,
        /// The datagram's size.
        got: usize,
    },
    /// `levelFlag` is not `LOWLEVEL`.
    #[error("levelFlag 0x{0:02x}, expected 0xff (low level)")]
    LevelFlag(u8),
    /// The checksum does not match.
    #[error("CRC 0x{got:08x}, computed 0x{computed:08x}")]
    Crc {
        /// The packet's CRC field.
        got: u32,
        /// Computed over the packet.
        computed: u32,
    },
}

/// The SDK's `crc32_core`: CRC-32 (poly `0x04C11DB7`, init `0xFFFFFFFF`, MSB first, no
/// reflection, no final XOR) over 32-bit words.
pub fn crc32_words(words: impl IntoIterator<Item = u32>) -> u32 {
    const POLY: u32 = 0x04C1_1DB7;
    let mut crc: u32 = 0xFFFF_FFFF;
    for data in words {
        let mut bit: u32 = 1 << 31;
        for _ in 0..32 {
            if crc & 0x8000_0000 != 0 {
                crc = (crc << 1) ^ POLY;
            } else {
                crc <<= 1;
            }
            if data & bit != 0 {
                crc ^= POLY;
            }
            bit >>= 1;
        }
    }
    crc
}

/// The CRC the SDK computes over a message of `bytes.len()` bytes: the first
/// `(len >> 2) - 1` little-endian words.
pub fn message_crc(bytes: &[u8]) -> u32 {
    let words = (bytes.len() >> 2).saturating_sub(1);
    crc32_words(
        bytes[..words * 4]
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])),
    )
}

/// One motor's command.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorCmd {
    /// [`MODE_SERVO`] or [`MODE_STOP`].
    pub mode: u8,
    /// Position setpoint (rad).
    pub q_rad: f32,
    /// Velocity setpoint (rad/s).
    pub dq_rad_s: f32,
    /// Feed-forward torque (N m).
    pub tau_n_m: f32,
    /// Position gain (N m/rad).
    pub kp_n_m_per_rad: f32,
    /// Velocity gain (N m s/rad).
    pub kd_n_m_s_per_rad: f32,
}

/// The low-level command.
#[derive(Clone, Debug, PartialEq)]
pub struct LowCmd {
    /// `commVersion`.
    pub comm_version: u16,
    /// `robotID`.
    pub robot_id: u16,
    /// `SN`.
    pub sn: u32,
    /// `bandWidth`.
    pub band_width: u8,
    /// The motor slots (A1 order: FR 0-2, FL 3-5, RR 6-8, RL 9-11; abduction, hip, knee).
    pub motor: [MotorCmd; MOTOR_SLOTS],
    /// Foot LEDs `[r, g, b]`.
    pub led: [[u8; 3]; 4],
    /// `wirelessRemote`.
    pub wireless_remote: [u8; 40],
    /// `reserve`: the bridge puts its command sequence number here (the robot ignores it).
    pub reserve: u32,
}

impl Default for LowCmd {
    fn default() -> Self {
        Self {
            comm_version: 0,
            robot_id: 0,
            sn: 0,
            band_width: 0,
            motor: [MotorCmd::default(); MOTOR_SLOTS],
            led: [[0; 3]; 4],
            wireless_remote: [0; 40],
            reserve: 0,
        }
    }
}

/// The IMU block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Imu {
    /// Orientation `(w, x, y, z)`.
    pub quaternion: [f32; 4],
    /// Angular rate in the body frame (rad/s).
    pub gyroscope_rad_s: [f32; 3],
    /// Specific force in the body frame (m/s²).
    pub accelerometer_m_s2: [f32; 3],
    /// Roll, pitch, yaw (rad).
    pub rpy_rad: [f32; 3],
    /// Temperature (°C).
    pub temperature_c: i8,
}

/// One motor's state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorState {
    /// Mode.
    pub mode: u8,
    /// Angle (rad).
    pub q_rad: f32,
    /// Rate (rad/s).
    pub dq_rad_s: f32,
    /// Acceleration (rad/s²).
    pub ddq_rad_s2: f32,
    /// Estimated output torque (N m).
    pub tau_est_n_m: f32,
    /// Unfiltered angle (rad).
    pub q_raw_rad: f32,
    /// Unfiltered rate (rad/s).
    pub dq_raw_rad_s: f32,
    /// Unfiltered acceleration (rad/s²).
    pub ddq_raw_rad_s2: f32,
    /// Temperature (°C).
    pub temperature_c: i8,
}

/// The low-level state.
#[derive(Clone, Debug, PartialEq)]
pub struct LowState {
    /// `commVersion`.
    pub comm_version: u16,
    /// `robotID`.
    pub robot_id: u16,
    /// `SN`.
    pub sn: u32,
    /// `bandWidth`.
    pub band_width: u8,
    /// The IMU.
    pub imu: Imu,
    /// The motor slots.
    pub motor: [MotorState; MOTOR_SLOTS],
    /// Foot force sensors, raw counts (FR, FL, RR, RL).
    pub foot_force: [i16; 4],
    /// The motion controller's foot force estimate (FR, FL, RR, RL).
    pub foot_force_est: [i16; 4],
    /// The robot's clock (µs).
    pub tick: u32,
    /// `wirelessRemote`.
    pub wireless_remote: [u8; 40],
    /// `reserve` (the emulator: sequence number of the newest applied command).
    pub reserve: u32,
}

impl Default for LowState {
    fn default() -> Self {
        Self {
            comm_version: 0,
            robot_id: 0,
            sn: 0,
            band_width: 0,
            imu: Imu::default(),
            motor: [MotorState::default(); MOTOR_SLOTS],
            foot_force: [0; 4],
            foot_force_est: [0; 4],
            tick: 0,
            wireless_remote: [0; 40],
            reserve: 0,
        }
    }
}

impl LowState {
    /// Whether every float of the motors the A1 uses (0..12) and of the IMU is finite.
    pub fn is_finite(&self) -> bool {
        let imu = &self.imu;
        imu.quaternion
            .iter()
            .chain(&imu.gyroscope_rad_s)
            .chain(&imu.accelerometer_m_s2)
            .chain(&imu.rpy_rad)
            .all(|v| v.is_finite())
            && self.motor[..12]
                .iter()
                .all(|m| m.q_rad.is_finite() && m.dq_rad_s.is_finite() && m.tau_est_n_m.is_finite())
    }
}

struct Writer<'a> {
    buf: &'a mut [u8],
}

impl Writer<'_> {
    fn u8(&mut self, at: usize, v: u8) {
        self.buf[at] = v;
    }
    fn i8(&mut self, at: usize, v: i8) {
        self.buf[at] = v.to_le_bytes()[0];
    }
    fn u16(&mut self, at: usize, v: u16) {
        self.buf[at..at + 2].copy_from_slice(&v.to_le_bytes());
    }
    fn i16(&mut self, at: usize, v: i16) {
        self.buf[at..at + 2].copy_from_slice(&v.to_le_bytes());
    }
    fn u32(&mut self, at: usize, v: u32) {
        self.buf[at..at + 4].copy_from_slice(&v.to_le_bytes());
    }
    fn f32(&mut self, at: usize, v: f32) {
        self.buf[at..at + 4].copy_from_slice(&v.to_le_bytes());
    }
    fn bytes(&mut self, at: usize, v: &[u8]) {
        self.buf[at..at + v.len()].copy_from_slice(v);
    }
}

/// Reads from a buffer whose length was checked by the caller (every offset is a constant
/// below that length, so indexing cannot fail).
struct Reader<'a> {
    buf: &'a [u8],
}

impl Reader<'_> {
    fn u8(&self, at: usize) -> u8 {
        self.buf[at]
    }
    fn i8(&self, at: usize) -> i8 {
        i8::from_le_bytes([self.buf[at]])
    }
    fn u16(&self, at: usize) -> u16 {
        u16::from_le_bytes([self.buf[at], self.buf[at + 1]])
    }
    fn i16(&self, at: usize) -> i16 {
        i16::from_le_bytes([self.buf[at], self.buf[at + 1]])
    }
    fn u32(&self, at: usize) -> u32 {
        let b = &self.buf[at..at + 4];
        u32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }
    fn f32(&self, at: usize) -> f32 {
        f32::from_bits(self.u32(at))
    }
    fn f32s<const N: usize>(&self, at: usize) -> [f32; N] {
        std::array::from_fn(|k| self.f32(at + 4 * k))
    }
    fn bytes<const N: usize>(&self, at: usize) -> [u8; N] {
        std::array::from_fn(|k| self.buf[at + k])
    }
}

fn check_header(bytes: &[u8], what: &'static str, expected: usize) -> Result<(), WireError> {
    if bytes.len() != expected {
        return Err(WireError::Length {
            what,
            expected,
            got: bytes.len(),
        });
    }
    if bytes[0] != LOWLEVEL {
        return Err(WireError::LevelFlag(bytes[0]));
    }
    let crc_at = expected - 4;
    let got = u32::from_le_bytes([
        bytes[crc_at],
        bytes[crc_at + 1],
        bytes[crc_at + 2],
        bytes[crc_at + 3],
    ]);
    let computed = message_crc(bytes);
    if got != computed {
        return Err(WireError::Crc { got, computed });
    }
    Ok(())
}

impl LowCmd {
    /// The datagram, CRC included.
    pub fn encode(&self) -> [u8; LOW_CMD_LEN] {
        let mut buf = [0u8; LOW_CMD_LEN];
        let mut w = Writer { buf: &mut buf };
        w.u8(low_cmd::LEVEL_FLAG, LOWLEVEL);
        w.u16(low_cmd::COMM_VERSION, self.comm_version);
        w.u16(low_cmd::ROBOT_ID, self.robot_id);
        w.u32(low_cmd::SN, self.sn);
        w.u8(low_cmd::BAND_WIDTH, self.band_width);
        for (k, m) in self.motor.iter().enumerate() {
            let at = low_cmd::MOTOR_CMD + k * MOTOR_CMD_LEN;
            w.u8(at + motor_cmd::MODE, m.mode);
            w.f32(at + motor_cmd::Q, m.q_rad);
            w.f32(at + motor_cmd::DQ, m.dq_rad_s);
            w.f32(at + motor_cmd::TAU, m.tau_n_m);
            w.f32(at + motor_cmd::KP, m.kp_n_m_per_rad);
            w.f32(at + motor_cmd::KD, m.kd_n_m_s_per_rad);
        }
        for (k, led) in self.led.iter().enumerate() {
            w.bytes(low_cmd::LED + 3 * k, led);
        }
        w.bytes(low_cmd::WIRELESS_REMOTE, &self.wireless_remote);
        w.u32(low_cmd::RESERVE, self.reserve);
        let crc = message_crc(&buf);
        buf[low_cmd::CRC..low_cmd::CRC + 4].copy_from_slice(&crc.to_le_bytes());
        buf
    }

    /// Parses and checks a datagram (length, level flag, CRC).
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        check_header(bytes, "LowCmd", LOW_CMD_LEN)?;
        let r = Reader { buf: bytes };
        let mut cmd = LowCmd {
            comm_version: r.u16(low_cmd::COMM_VERSION),
            robot_id: r.u16(low_cmd::ROBOT_ID),
            sn: r.u32(low_cmd::SN),
            band_width: r.u8(low_cmd::BAND_WIDTH),
            wireless_remote: r.bytes(low_cmd::WIRELESS_REMOTE),
            reserve: r.u32(low_cmd::RESERVE),
            ..LowCmd::default()
        };
        for (k, m) in cmd.motor.iter_mut().enumerate() {
            let at = low_cmd::MOTOR_CMD + k * MOTOR_CMD_LEN;
            *m = MotorCmd {
                mode: r.u8(at + motor_cmd::MODE),
                q_rad: r.f32(at + motor_cmd::Q),
                dq_rad_s: r.f32(at + motor_cmd::DQ),
                tau_n_m: r.f32(at + motor_cmd::TAU),
                kp_n_m_per_rad: r.f32(at + motor_cmd::KP),
                kd_n_m_s_per_rad: r.f32(at + motor_cmd::KD),
            };
        }
        for (k, led) in cmd.led.iter_mut().enumerate() {
            *led = r.bytes(low_cmd::LED + 3 * k);
        }
        Ok(cmd)
    }
}

impl LowState {
    /// The datagram, CRC included.
    pub fn encode(&self) -> [u8; LOW_STATE_LEN] {
        let mut buf = [0u8; LOW_STATE_LEN];
        let mut w = Writer { buf: &mut buf };
        w.u8(low_state::LEVEL_FLAG, LOWLEVEL);
        w.u16(low_state::COMM_VERSION, self.comm_version);
        w.u16(low_state::ROBOT_ID, self.robot_id);
        w.u32(low_state::SN, self.sn);
        w.u8(low_state::BAND_WIDTH, self.band_width);
        let i = low_state::IMU;
        let imu_f = [
            (imu::QUATERNION, &self.imu.quaternion[..]),
            (imu::GYROSCOPE, &self.imu.gyroscope_rad_s[..]),
            (imu::ACCELEROMETER, &self.imu.accelerometer_m_s2[..]),
            (imu::RPY, &self.imu.rpy_rad[..]),
        ];
        for (at, vals) in imu_f {
            for (k, v) in vals.iter().enumerate() {
                w.f32(i + at + 4 * k, *v);
            }
        }
        w.i8(i + imu::TEMPERATURE, self.imu.temperature_c);
        for (k, m) in self.motor.iter().enumerate() {
            let at = low_state::MOTOR_STATE + k * MOTOR_STATE_LEN;
            w.u8(at + motor_state::MODE, m.mode);
            w.f32(at + motor_state::Q, m.q_rad);
            w.f32(at + motor_state::DQ, m.dq_rad_s);
            w.f32(at + motor_state::DDQ, m.ddq_rad_s2);
            w.f32(at + motor_state::TAU_EST, m.tau_est_n_m);
            w.f32(at + motor_state::Q_RAW, m.q_raw_rad);
            w.f32(at + motor_state::DQ_RAW, m.dq_raw_rad_s);
            w.f32(at + motor_state::DDQ_RAW, m.ddq_raw_rad_s2);
            w.i8(at + motor_state::TEMPERATURE, m.temperature_c);
        }
        for k in 0..4 {
            w.i16(low_state::FOOT_FORCE + 2 * k, self.foot_force[k]);
            w.i16(low_state::FOOT_FORCE_EST + 2 * k, self.foot_force_est[k]);
        }
        w.u32(low_state::TICK, self.tick);
        w.bytes(low_state::WIRELESS_REMOTE, &self.wireless_remote);
        w.u32(low_state::RESERVE, self.reserve);
        let crc = message_crc(&buf);
        buf[low_state::CRC..low_state::CRC + 4].copy_from_slice(&crc.to_le_bytes());
        buf
    }

    /// Parses and checks a datagram (length, level flag, CRC).
    pub fn decode(bytes: &[u8]) -> Result<Self, WireError> {
        check_header(bytes, "LowState", LOW_STATE_LEN)?;
        let r = Reader { buf: bytes };
        let i = low_state::IMU;
        let mut s = LowState {
            comm_version: r.u16(low_state::COMM_VERSION),
            robot_id: r.u16(low_state::ROBOT_ID),
            sn: r.u32(low_state::SN),
            band_width: r.u8(low_state::BAND_WIDTH),
            imu: Imu {
                quaternion: r.f32s(i + imu::QUATERNION),
                gyroscope_rad_s: r.f32s(i + imu::GYROSCOPE),
                accelerometer_m_s2: r.f32s(i + imu::ACCELEROMETER),
                rpy_rad: r.f32s(i + imu::RPY),
                temperature_c: r.i8(i + imu::TEMPERATURE),
            },
            tick: r.u32(low_state::TICK),
            wireless_remote: r.bytes(low_state::WIRELESS_REMOTE),
            reserve: r.u32(low_state::RESERVE),
            ..LowState::default()
        };
        for (k, m) in s.motor.iter_mut().enumerate() {
            let at = low_state::MOTOR_STATE + k * MOTOR_STATE_LEN;
            *m = MotorState {
                mode: r.u8(at + motor_state::MODE),
                q_rad: r.f32(at + motor_state::Q),
                dq_rad_s: r.f32(at + motor_state::DQ),
                ddq_rad_s2: r.f32(at + motor_state::DDQ),
                tau_est_n_m: r.f32(at + motor_state::TAU_EST),
                q_raw_rad: r.f32(at + motor_state::Q_RAW),
                dq_raw_rad_s: r.f32(at + motor_state::DQ_RAW),
                ddq_raw_rad_s2: r.f32(at + motor_state::DDQ_RAW),
                temperature_c: r.i8(at + motor_state::TEMPERATURE),
            };
        }
        for k in 0..4 {
            s.foot_force[k] = r.i16(low_state::FOOT_FORCE + 2 * k);
            s.foot_force_est[k] = r.i16(low_state::FOOT_FORCE_EST + 2 * k);
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Textbook byte-wise CRC-32/MPEG-2 (poly 0x04C11DB7, init 0xFFFFFFFF, refin/refout false,
    /// xorout 0): an implementation independent of [`crc32_words`].
    fn crc32_mpeg2(bytes: &[u8]) -> u32 {
        let mut crc: u32 = 0xFFFF_FFFF;
        for &b in bytes {
            crc ^= u32::from(b) << 24;
            for _ in 0..8 {
                crc = if crc & 0x8000_0000 != 0 {
                    (crc << 1) ^ 0x04C1_1DB7
                } else {
                    crc << 1
                };
            }
        }
        crc
    }

    #[test]
    fn crc_matches_crc32_mpeg2_over_big_endian_words() {
        // The catalogued check value of CRC-32/MPEG-2 (Greg Cook's CRC catalogue).
        assert_eq!(crc32_mpeg2(b"123456789"), 0x0376_E6E7);
        // crc32_core feeds each word MSB first: the same as CRC-32/MPEG-2 over the words'
        // big-endian bytes.
        let words = [0x3132_3334u32, 0x3536_3738, 0xdead_beef, 0, u32::MAX];
        let be: Vec<u8> = words.iter().flat_map(|w| w.to_be_bytes()).collect();
        assert_eq!(crc32_words(words), crc32_mpeg2(&be));
        // A fixed vector: "12345678" read as two little-endian words on the robot.
        let le = message_crc(b"12345678\0\0\0\0");
        assert_eq!(le, crc32_mpeg2(b"43218765"));
        assert_eq!(crc32_words([]), 0xFFFF_FFFF);
    }

    #[test]
    fn lengths_follow_from_the_packed_fields() {
        assert_eq!(MOTOR_CMD_LEN, 1 + 5 * 4 + 3 * 4);
        assert_eq!(MOTOR_STATE_LEN, 1 + 7 * 4 + 1 + 2 * 4);
        assert_eq!(IMU_LEN, 4 * 4 + 3 * 4 * 3 + 1);
        assert_eq!(
            LOW_CMD_LEN,
            1 + 2 + 2 + 4 + 1 + 20 * MOTOR_CMD_LEN + 4 * 3 + 40 + 4 + 4
        );
        assert_eq!(
            LOW_STATE_LEN,
            1 + 2 + 2 + 4 + 1 + IMU_LEN + 20 * MOTOR_STATE_LEN + 8 + 8 + 4 + 40 + 4 + 4
        );
        assert_eq!(LowCmd::default().encode().len(), LOW_CMD_LEN);
        assert_eq!(LowState::default().encode().len(), LOW_STATE_LEN);
        // The CRC covers (len >> 2) - 1 words.
        assert_eq!((LOW_CMD_LEN >> 2) - 1, 181);
        assert_eq!((LOW_STATE_LEN >> 2) - 1, 221);
    }

    fn f32_at(b: &[u8], at: usize) -> f32 {
        f32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
    }

    #[test]
    fn every_low_cmd_field_is_at_its_offset() {
        let mut c = LowCmd {
            comm_version: 0x1234,
            robot_id: 0x5678,
            sn: 0x9abc_def0,
            band_width: 0x3a,
            reserve: 0x0102_0304,
            ..LowCmd::default()
        };
        for k in 0..MOTOR_SLOTS {
            let f = k as f32;
            c.motor[k] = MotorCmd {
                mode: 0x0A + k as u8,
                q_rad: 1.0 + f,
                dq_rad_s: 2.0 + f,
                tau_n_m: 3.0 + f,
                kp_n_m_per_rad: 4.0 + f,
                kd_n_m_s_per_rad: 5.0 + f,
            };
        }
        c.led = [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12]];
        for (k, b) in c.wireless_remote.iter_mut().enumerate() {
            *b = 100 + k as u8;
        }
        let b = c.encode();
        assert_eq!(b[0], 0xff);
        assert_eq!(&b[1..3], &[0x34, 0x12]);
        assert_eq!(&b[3..5], &[0x78, 0x56]);
        assert_eq!(&b[5..9], &[0xf0, 0xde, 0xbc, 0x9a]);
        assert_eq!(b[9], 0x3a);
        for k in 0..MOTOR_SLOTS {
            let at = 10 + 33 * k;
            let f = k as f32;
            assert_eq!(b[at], 0x0A + k as u8);
            assert_eq!(f32_at(&b, at + 1), 1.0 + f);
            assert_eq!(f32_at(&b, at + 5), 2.0 + f);
            assert_eq!(f32_at(&b, at + 9), 3.0 + f);
            assert_eq!(f32_at(&b, at + 13), 4.0 + f);
            assert_eq!(f32_at(&b, at + 17), 5.0 + f);
            assert_eq!(&b[at + 21..at + 33], &[0; 12], "reserve of motor {k}");
        }
        assert_eq!(&b[670..682], &[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
        assert_eq!(b[682], 100);
        assert_eq!(b[721], 139);
        assert_eq!(&b[722..726], &[4, 3, 2, 1]);
        let crc = u32::from_le_bytes([b[726], b[727], b[728], b[729]]);
        let words: Vec<u32> = b[..724]
            .chunks(4)
            .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
            .collect();
        assert_eq!(crc, crc32_words(words));
        assert_eq!(LowCmd::decode(&b), Ok(c));
    }

    fn sample_state() -> LowState {
        let mut s = LowState {
            comm_version: 0x0302,
            robot_id: 0x0a01,
            sn: 0x1122_3344,
            band_width: 0x5c,
            imu: Imu {
                quaternion: [0.5, -0.25, 0.125, -0.0625],
                gyroscope_rad_s: [1.5, 2.5, 3.5],
                accelerometer_m_s2: [-4.5, 5.5, 9.81],
                rpy_rad: [0.01, -0.02, 0.03],
                temperature_c: -7,
            },
            foot_force: [10, -20, 300, -32768],
            foot_force_est: [1, 2, 3, 32767],
            tick: 0xcafe_f00d,
            reserve: 77,
            ..LowState::default()
        };
        for k in 0..MOTOR_SLOTS {
            let f = k as f32;
            s.motor[k] = MotorState {
                mode: k as u8,
                q_rad: 0.1 * f,
                dq_rad_s: -0.2 * f,
                ddq_rad_s2: 0.3 * f,
                tau_est_n_m: -0.4 * f,
                q_raw_rad: 0.5 * f,
                dq_raw_rad_s: -0.6 * f,
                ddq_raw_rad_s2: 0.7 * f,
                temperature_c: 30 + k as i8,
            };
        }
        s.wireless_remote[0] = 0xaa;
        s.wireless_remote[39] = 0xbb;
        s
    }

    #[test]
    fn every_low_state_field_is_at_its_offset() {
        let s = sample_state();
        let b = s.encode();
        assert_eq!(b[0], 0xff);
        assert_eq!(&b[1..3], &[0x02, 0x03]);
        assert_eq!(&b[3..5], &[0x01, 0x0a]);
        assert_eq!(&b[5..9], &[0x44, 0x33, 0x22, 0x11]);
        assert_eq!(b[9], 0x5c);
        assert_eq!(f32_at(&b, 10), 0.5);
        assert_eq!(f32_at(&b, 22), -0.0625);
        assert_eq!(f32_at(&b, 26), 1.5);
        assert_eq!(f32_at(&b, 34), 3.5);
        assert_eq!(f32_at(&b, 38), -4.5);
        assert_eq!(f32_at(&b, 46), 9.81);
        assert_eq!(f32_at(&b, 50), 0.01);
        assert_eq!(f32_at(&b, 58), 0.03);
        assert_eq!(b[62] as i8, -7);
        for k in 0..MOTOR_SLOTS {
            let at = 63 + 38 * k;
            let f = k as f32;
            assert_eq!(b[at], k as u8);
            assert_eq!(f32_at(&b, at + 1), 0.1 * f);
            assert_eq!(f32_at(&b, at + 5), -0.2 * f);
            assert_eq!(f32_at(&b, at + 9), 0.3 * f);
            assert_eq!(f32_at(&b, at + 13), -0.4 * f);
            assert_eq!(f32_at(&b, at + 17), 0.5 * f);
            assert_eq!(f32_at(&b, at + 21), -0.6 * f);
            assert_eq!(f32_at(&b, at + 25), 0.7 * f);
            assert_eq!(b[at + 29] as i8, 30 + k as i8);
            assert_eq!(&b[at + 30..at + 38], &[0; 8]);
        }
        assert_eq!(&b[823..825], &10i16.to_le_bytes());
        assert_eq!(&b[825..827], &(-20i16).to_le_bytes());
        assert_eq!(&b[827..829], &300i16.to_le_bytes());
        assert_eq!(&b[829..831], &(-32768i16).to_le_bytes());
        assert_eq!(&b[837..839], &32767i16.to_le_bytes());
        assert_eq!(&b[839..843], &0xcafe_f00du32.to_le_bytes());
        assert_eq!(b[843], 0xaa);
        assert_eq!(b[882], 0xbb);
        assert_eq!(&b[883..887], &77u32.to_le_bytes());
        let crc = u32::from_le_bytes([b[887], b[888], b[889], b[890]]);
        assert_eq!(crc, message_crc(&b[..884 + 4]));
        assert_eq!(crc, message_crc(&b));
        assert_eq!(LowState::decode(&b), Ok(s));
    }

    #[test]
    fn corrupt_short_and_foreign_packets_are_refused() {
        let good = sample_state().encode();
        // A flipped bit anywhere inside the checksummed words is caught.
        for at in [1usize, 10, 100, 500, 883] {
            let mut b = good;
            b[at] ^= 0x10;
            assert!(
                matches!(LowState::decode(&b), Err(WireError::Crc { .. })),
                "flip at {at}"
            );
        }
        let mut b = good;
        b[888] ^= 1; // the CRC field itself
        assert!(matches!(LowState::decode(&b), Err(WireError::Crc { .. })));
        assert!(matches!(
            LowState::decode(&good[..890]),
            Err(WireError::Length { got: 890, .. })
        ));
        assert!(matches!(
            LowState::decode(&[]),
            Err(WireError::Length { got: 0, .. })
        ));
        let mut b = good;
        b[0] = 0x00; // a high-level packet
        assert_eq!(LowState::decode(&b), Err(WireError::LevelFlag(0)));
        // A command is not a state and vice versa.
        assert!(LowState::decode(&LowCmd::default().encode()).is_err());
        assert!(LowCmd::decode(&good).is_err());
    }

    #[test]
    fn bytes_outside_the_checksum_are_those_the_sdk_leaves_out() {
        // LowCmd: bytes 724 and 725 (the upper half of reserve) are not checksummed.
        let c = LowCmd::default().encode();
        let mut b = c;
        b[724] ^= 0xff;
        b[725] ^= 0xff;
        assert!(LowCmd::decode(&b).is_ok());
        let mut b = c;
        b[723] ^= 0xff;
        assert!(LowCmd::decode(&b).is_err());
        // LowState: bytes 884..887 (the upper three bytes of reserve).
        let s = LowState::default().encode();
        let mut b = s;
        b[884] ^= 0xff;
        b[886] ^= 0xff;
        assert!(LowState::decode(&b).is_ok());
        let mut b = s;
        b[883] ^= 0xff;
        assert!(LowState::decode(&b).is_err());
    }
}
