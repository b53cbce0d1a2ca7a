//! Bit-exact (de)serialization of a [`Plant3dState`] for the FMU state functions
//! (fmi2Get/SetFMUstate, fmi2(De)SerializeFMUstate): MuJoCo's integration state, the plant's
//! bookkeeping and its signals. The configuration is not part of it: it is rebuilt from the
//! FMU parameters, which are serialized beside it.

use fmi2::export::{Decode, DecodeError, Decoder, Encoder};

use crate::plant::{Bookkeeping, Plant3dState, IMU_WINDOW_CAPACITY};
use crate::truth::{FootTruth, Truth3d};

fn put_foot(out: &mut Encoder, f: &FootTruth) {
    out.put(&f.position_m);
    out.put(&f.velocity_m_s);
    out.bool(f.contact);
    out.put(&f.force_n);
    out.put(&f.stone.map(|s| s as u64));
}

fn get_foot(input: &mut Decoder<'_>) -> Result<FootTruth, DecodeError> {
    Ok(FootTruth {
        position_m: Decode::decode(input)?,
        velocity_m_s: Decode::decode(input)?,
        contact: input.bool()?,
        force_n: Decode::decode(input)?,
        stone: match Option::<u64>::decode(input)? {
            None => None,
            Some(s) => {
                Some(usize::try_from(s).map_err(|_| input.error(format!("stone index {s}")))?)
            }
        },
    })
}

fn put_truth(out: &mut Encoder, t: &Truth3d) {
    out.f64(t.time_s);
    out.put(&t.base_position_m);
    out.put(&t.base_quat_wxyz);
    out.put(&t.base_rpy_rad);
    out.put(&t.base_rpy_rate_rad_s);
    out.put(&t.base_velocity_world_m_s);
    out.put(&t.base_velocity_body_m_s);
    out.put(&t.base_angular_velocity_world_rad_s);
    out.put(&t.base_angular_velocity_body_rad_s);
    out.put(&t.accelerometer_m_s2);
    out.put(&t.joint_angles_rad);
    out.put(&t.joint_rates_rad_s);
    out.put(&t.applied_torques_n_m);
    for f in &t.feet {
        put_foot(out, f);
    }
    out.put(&t.com_m);
    out.put(&t.com_velocity_m_s);
    out.bool(t.collision);
    out.bool(t.fallen);
    out.f64(t.max_penetration_m);
}

fn get_truth(input: &mut Decoder<'_>) -> Result<Truth3d, DecodeError> {
    let mut t = Truth3d {
        time_s: input.f64()?,
        base_position_m: Decode::decode(input)?,
        base_quat_wxyz: Decode::decode(input)?,
        base_rpy_rad: Decode::decode(input)?,
        base_rpy_rate_rad_s: Decode::decode(input)?,
        base_velocity_world_m_s: Decode::decode(input)?,
        base_velocity_body_m_s: Decode::decode(input)?,
        base_angular_velocity_world_rad_s: Decode::decode(input)?,
        base_angular_velocity_body_rad_s: Decode::decode(input)?,
        accelerometer_m_s2: Decode::decode(input)?,
        joint_angles_rad: Decode::decode(input)?,
        joint_rates_rad_s: Decode::decode(input)?,
        applied_torques_n_m: Decode::decode(input)?,
        ..Truth3d::default()
    };
    for f in &mut t.feet {
        *f = get_foot(input)?;
    }
    t.com_m = Decode::decode(input)?;
    t.com_velocity_m_s = Decode::decode(input)?;
    t.collision = input.bool()?;
    t.fallen = input.bool()?;
    t.max_penetration_m = input.f64()?;
    Ok(t)
}

/// Writes `state`.
pub(crate) fn serialize(state: &Plant3dState, out: &mut Encoder) {
    out.put(&state.integration);
    let b = &state.bookkeeping;
    out.u64(b.steps);
    out.bool(b.fallen);
    out.bool(b.collision);
    out.f64(b.max_penetration_m);
    out.put(&b.applied_torques_n_m);
    for a in &b.accel_window {
        out.put(a);
    }
    out.u32(b.accel_count);
    put_truth(out, &state.truth);
}

/// Reads what [`serialize`] wrote.
pub(crate) fn deserialize(input: &mut Decoder<'_>) -> Result<Plant3dState, DecodeError> {
    let integration = Vec::<f64>::decode(input)?;
    let mut b = Bookkeeping {
        steps: input.u64()?,
        fallen: input.bool()?,
        collision: input.bool()?,
        max_penetration_m: input.f64()?,
        applied_torques_n_m: Decode::decode(input)?,
        ..Bookkeeping::default()
    };
    let mut window = [[0.0; 3]; IMU_WINDOW_CAPACITY];
    for a in &mut window {
        *a = Decode::decode(input)?;
    }
    b.accel_window = window;
    b.accel_count = input.u32()?;
    let truth = get_truth(input)?;
    Ok(Plant3dState {
        integration,
        bookkeeping: b,
        truth,
    })
}
