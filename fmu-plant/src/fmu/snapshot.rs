//! Bit-exact (de)serialization of everything that evolves in a [`Plant`], for the FMU state
//! functions (fmi2Get/SetFMUstate, fmi2(De)SerializeFMUstate). The configuration is not part of
//! it: it is rebuilt from the FMU parameters, which are serialized beside it.

use a1_model::{JointVec, QVec};
use fmi2::export::{DecodeError, Decoder, Encoder};
use nalgebra::Vector2;

use crate::collide::{Feature, MAX_SPHERE_CONTACTS};
use crate::plant::{Anchor, IMU_WINDOW_CAPACITY, N_POINTS};
use crate::Plant;

fn put_feature(out: &mut Encoder, f: Option<Feature>) {
    match f {
        None => out.u32(0),
        Some(Feature::Floor) => out.u32(1),
        Some(Feature::Stone(i)) => out.u32(2 + u32::from(i)),
    }
}

fn get_feature(input: &mut Decoder<'_>) -> Result<Option<Feature>, DecodeError> {
    Ok(match input.u32()? {
        0 => None,
        1 => Some(Feature::Floor),
        n => Some(Feature::Stone(u16::try_from(n - 2).map_err(|_| {
            input.error(format!("stone index {} out of range", n - 2))
        })?)),
    })
}

fn put_stone(out: &mut Encoder, s: Option<u16>) {
    out.u32(s.map_or(0, |i| u32::from(i) + 1));
}

fn get_stone(input: &mut Decoder<'_>) -> Result<Option<u16>, DecodeError> {
    match input.u32()? {
        0 => Ok(None),
        n => u16::try_from(n - 1)
            .map(Some)
            .map_err(|_| input.error(format!("stone index {} out of range", n - 1))),
    }
}

fn put_slice(out: &mut Encoder, v: &[f64]) {
    for x in v {
        out.f64(*x);
    }
}

fn get_slice(input: &mut Decoder<'_>, v: &mut [f64]) -> Result<(), DecodeError> {
    for x in v {
        *x = input.f64()?;
    }
    Ok(())
}

/// Writes the evolving part of `plant`.
pub fn serialize(plant: &Plant, out: &mut Encoder) {
    let st = &plant.state;
    put_slice(out, st.q.as_slice());
    put_slice(out, st.qd.as_slice());
    out.u64(st.substeps);
    out.bool(st.fallen);
    for point in &st.anchors {
        for a in point {
            put_feature(out, a.feature);
            out.f64(a.elongation_m);
        }
    }
    let last = &plant.last;
    put_slice(out, last.qdd.as_slice());
    for f in &last.foot_force_n {
        put_slice(out, f.as_slice());
    }
    for i in 0..2 {
        out.bool(last.foot_contact[i]);
        put_stone(out, last.foot_stone[i]);
        out.bool(last.foot_slipping[i]);
        out.f64(last.foot_penetration_m[i]);
    }
    put_slice(out, last.motor_torque_n_m.as_slice());
    out.f64(last.max_penetration_m);
    out.bool(last.collision);
    out.bool(last.floor_contact);
    out.bool(plant.step_collision);
    out.f64(plant.step_max_penetration_m);
    out.u64(u64::from(st.accel_count));
    for a in &st.accel_window {
        put_slice(out, a);
    }
}

/// Reads what [`serialize`] wrote into `plant` (built from the same parameters).
pub fn deserialize(plant: &mut Plant, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
    let mut q = QVec::zeros();
    let mut qd = QVec::zeros();
    get_slice(input, q.as_mut_slice())?;
    get_slice(input, qd.as_mut_slice())?;
    let substeps = input.u64()?;
    let fallen = input.bool()?;
    let mut anchors = [[Anchor::default(); MAX_SPHERE_CONTACTS]; N_POINTS];
    for point in &mut anchors {
        for a in point {
            a.feature = get_feature(input)?;
            a.elongation_m = input.f64()?;
        }
    }
    let mut last = plant.last;
    get_slice(input, last.qdd.as_mut_slice())?;
    for f in &mut last.foot_force_n {
        let mut v = Vector2::zeros();
        get_slice(input, v.as_mut_slice())?;
        *f = v;
    }
    for i in 0..2 {
        last.foot_contact[i] = input.bool()?;
        last.foot_stone[i] = get_stone(input)?;
        last.foot_slipping[i] = input.bool()?;
        last.foot_penetration_m[i] = input.f64()?;
    }
    let mut tau = JointVec::zeros();
    get_slice(input, tau.as_mut_slice())?;
    last.motor_torque_n_m = tau;
    last.max_penetration_m = input.f64()?;
    last.collision = input.bool()?;
    last.floor_contact = input.bool()?;
    let step_collision = input.bool()?;
    let step_max_penetration_m = input.f64()?;
    let accel_count = u32::try_from(input.u64()?).unwrap_or(u32::MAX);
    let mut accel_window = [[0.0; 2]; IMU_WINDOW_CAPACITY];
    for a in &mut accel_window {
        get_slice(input, a)?;
    }
    // Commit only once everything decoded: a truncated state leaves the plant untouched.
    plant.state.q = q;
    plant.state.qd = qd;
    plant.state.substeps = substeps;
    plant.state.fallen = fallen;
    plant.state.anchors = anchors;
    plant.state.accel_count = accel_count.min(plant.imu_window() as u32);
    plant.state.accel_slot = (substeps % plant.imu_window() as u64) as u32;
    plant.state.accel_window = accel_window;
    plant.last = last;
    plant.step_collision = step_collision;
    plant.step_max_penetration_m = step_max_penetration_m;
    Ok(())
}
