//! The MuJoCo scene: Menagerie's A1 as published, edited with MjSpec into the plant's robot,
//! and the stepping-stone course around it.
//!
//! Edits to `a1.xml` (everything else stays as published: joint ranges, inertias including the
//! trunk CoM 4.1 mm off the mid-plane, collision geoms, margins, `cone="elliptic"`,
//! `impratio="100"`):
//! - visual geoms, meshes, textures and materials are discarded (they need asset files that
//!   are not shipped, and do not touch the physics);
//! - the 12 position servos become torque motors: gear 1, `ctrlrange` ±33.5 N m, so `ctrl` is
//!   the motor torque the plant's motor driver computes;
//! - every hinge gets the configured damping, armature and frictionloss;
//! - the trunk CoM moves by `trunk_com_offset_m`; a payload body (no joint, no geom) is welded
//!   to the trunk;
//! - timestep and integrator come from the configuration.
//!
//! The course: each stone a box from the floor up to its top, the floor a plane. Menagerie's
//! feet have `priority="1"`, so in a foot–stone contact MuJoCo would take the foot's friction
//! (0.8) whatever the stone says; the stones and the floor get priority 2 and carry the foot's
//! own contact parameters (condim 6, torsional 0.02 and rolling 0.01 friction, solimp
//! 0.015 1 0.031) with sliding friction `friction_mu`. A foot–stone contact is then exactly
//! Menagerie's foot contact with μ = `friction_mu`; other robot geoms hitting a stone get the
//! same parameters (such a contact is a `collision` anyway).

use std::sync::Arc;

use a1_model::motors::{MENAGERIE_JOINT_NAMES, MOTORS, MOTOR_TORQUE_LIMIT_N_M};
use mujoco_rs::mujoco_c::mjtIntegrator;
use mujoco_rs::prelude::{MjModel, MjSpec, MjtGeomBase, MjtJoint, MjtObjBase};
use mujoco_rs::wrappers::mj_editing::{MjsGeom, MjtLimited, SpecElement, SpecItem};
use mujoco_rs::wrappers::mj_model::MjtEq;

use crate::config::{Integrator, Plant3dConfig};
use crate::error::Plant3dError;

/// Menagerie's foot `solimp` (class `foot`): `0.015 1 0.031`, MuJoCo's defaults for the rest.
const FOOT_SOLIMP: [f64; 5] = [0.015, 1.0, 0.031, 0.5, 2.0];
/// Menagerie's foot torsional and rolling friction.
const FOOT_SPIN_ROLL_FRICTION: [f64; 2] = [0.02, 0.01];
/// Menagerie's foot `condim`.
const FOOT_CONDIM: i32 = 6;
/// Priority of the terrain geoms: above Menagerie's feet (1).
const TERRAIN_PRIORITY: i32 = 2;
/// Payload inertia: a solid sphere of this radius (m), small against the trunk.
const PAYLOAD_RADIUS_M: f64 = 0.05;
/// The sagittal lock's carrier mass (kg) and principal inertia (kg m²): 0.08 % of the robot's
/// mass and a fraction of a percent of the trunk's pitch inertia, so x, z and pitch barely
/// notice it. Not smaller: MuJoCo regularizes a constraint by the inverse inertia of both its
/// bodies, so a lighter carrier makes the weld softer (a 1 g carrier lets 5 N m roll the trunk
/// by 8°, and a nearly massless one goes unstable).
const CARRIER_MASS_KG: f64 = 1e-2;
const CARRIER_INERTIA_KG_M2: f64 = 1e-4;
/// The weld's `solref` (time constant, damping ratio) and `solimp`: stiffer and harder than
/// MuJoCo's defaults (0.02 s; 0.9 0.95 0.001) so 20 N sideways and 5 N m of roll and yaw
/// move the trunk by about 20 µm and 0.05° (checked on a 12 kg box), and the time constant
/// still above the two timesteps MuJoCo needs for stability at the default 0.5 ms step.
const CARRIER_WELD_SOLREF: [f64; 2] = [0.002, 1.0];
const CARRIER_WELD_SOLIMP: [f64; 5] = [0.99, 0.999, 0.001, 0.5, 2.0];
/// Name of the carrier body (its joints follow the robot's in `qpos`).
pub const CARRIER_BODY: &str = "sagittal_carrier";

/// Names of the bodies, joints and geoms the plant reads, in the compiled model.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneIds {
    /// The trunk body.
    pub trunk_body: usize,
    /// `qpos` address of the trunk's free joint (position, then quaternion w x y z).
    pub free_qpos: usize,
    /// `qvel` address of the free joint (world linear velocity, then body angular velocity).
    pub free_dof: usize,
    /// `qpos` address of each motor's joint, motor order.
    pub joint_qpos: [usize; MOTORS],
    /// `qvel` address of each motor's joint.
    pub joint_dof: [usize; MOTORS],
    /// Actuator of each motor.
    pub actuator: [usize; MOTORS],
    /// The foot sphere geom of each leg (FR, FL, RR, RL).
    pub foot_geom: [usize; 4],
    /// Foot sphere radius (m).
    pub foot_radius_m: f64,
    /// Per geom: what it is in the course.
    pub geom_role: Vec<GeomRole>,
    /// With the sagittal lock, the `qpos` address of the carrier's x slide (then z, then
    /// pitch).
    pub carrier_qpos: Option<usize>,
}

/// What a geom of the compiled model is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeomRole {
    /// A foot of leg `0..4`.
    Foot(u8),
    /// Another geom of leg `0..4`'s calf body (the shin capsules).
    Shin(u8),
    /// Another robot geom (trunk, hips, thighs).
    Robot,
    /// Stone `i`.
    Stone(u16),
    /// The floor.
    Floor,
    /// Anything else in the world body.
    Other,
}

/// Parses the MJCF text (without compiling it): a first check of a model file.
pub fn parse(a1_xml: &str) -> Result<MjSpec, Plant3dError> {
    if a1_xml.contains('\0') {
        return Err(Plant3dError::Model("the text contains a NUL byte".into()));
    }
    let _capture = crate::guard::Capture::start();
    MjSpec::from_xml_string(a1_xml).map_err(|e| Plant3dError::Model(e.to_string()))
}

/// Builds and compiles the scene of `config` from the MJCF text of Menagerie's `a1.xml`.
pub fn build(
    config: &Plant3dConfig,
    a1_xml: &str,
) -> Result<(Arc<MjModel>, SceneIds), Plant3dError> {
    let mut spec = parse(a1_xml)?;
    let _capture = crate::guard::Capture::start();
    spec.discard_visual()
        .map_err(|e| Plant3dError::Model(format!("discarding the visual elements: {e}")))?;

    let mut seen = [false; MOTORS];
    for act in spec.actuator_iter_mut() {
        let target = act.target().to_owned();
        let Some(m) = MENAGERIE_JOINT_NAMES.iter().position(|j| *j == target) else {
            return Err(Plant3dError::Model(format!(
                "actuator '{}' drives '{target}', which is not one of the A1's 12 joints",
                act.name()
            )));
        };
        seen[m] = true;
        act.set_to_motor();
        *act.gear_mut() = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        *act.ctrlrange_mut() = [-MOTOR_TORQUE_LIMIT_N_M, MOTOR_TORQUE_LIMIT_N_M];
        act.set_ctrllimited(MjtLimited::mjLIMITED_TRUE);
    }
    if let Some(m) = seen.iter().position(|s| !s) {
        return Err(Plant3dError::Model(format!(
            "no actuator drives joint '{}'",
            MENAGERIE_JOINT_NAMES[m]
        )));
    }

    for joint in spec.joint_iter_mut() {
        if joint.type_() != MjtJoint::mjJNT_HINGE {
            continue;
        }
        let damping = joint.damping_mut();
        damping.fill(0.0);
        damping[0] = config.joint_damping_n_m_s_per_rad;
        joint.set_armature(config.joint_armature_kg_m2);
        joint.set_frictionloss(config.joint_frictionloss_n_m);
    }

    let trunk = spec
        .body_mut("trunk")
        .ok_or_else(|| Plant3dError::Model("no body 'trunk'".into()))?;
    let ipos = trunk.ipos_mut();
    ipos[0] += config.trunk_com_offset_m[0];
    ipos[1] += config.trunk_com_offset_m[1];
    if config.payload.mass_kg > 0.0 {
        let m = config.payload.mass_kg;
        let i = 0.4 * m * PAYLOAD_RADIUS_M * PAYLOAD_RADIUS_M;
        let payload = trunk.add_body().with_name("payload").with_pos([
            config.payload.position_m[0],
            0.0,
            config.payload.position_m[1],
        ]);
        payload.set_mass(m);
        *payload.inertia_mut() = [i, i, i];
        payload.set_explicitinertial(true);
    }

    if config.sagittal_lock {
        add_sagittal_carrier(&mut spec, config.initial.y_m);
    }

    let floor = config.floor_z_m;
    let mu = config.friction_mu;
    let world = spec.world_body_mut();
    for (k, s) in config.stones.iter().enumerate() {
        let half_h = 0.5 * (s.top_z_m - floor);
        let geom = world
            .add_geom()
            .with_name(&format!("stone_{k}"))
            .with_type(MjtGeomBase::mjGEOM_BOX)
            .with_size([0.5 * s.length_m, 0.5 * config.stone_width_m, half_h])
            .with_pos([s.x_start_m + 0.5 * s.length_m, 0.0, floor + half_h]);
        terrain_contact(geom, mu);
    }
    let geom = world
        .add_geom()
        .with_name("floor")
        .with_type(MjtGeomBase::mjGEOM_PLANE)
        .with_size([0.0, 0.0, 1.0])
        .with_pos([0.0, 0.0, floor]);
    terrain_contact(geom, mu);

    let opt = spec.option_mut();
    opt.timestep = config.internal_step_s;
    opt.integrator = match config.integrator {
        Integrator::Euler => mjtIntegrator::mjINT_EULER,
        Integrator::Rk4 => mjtIntegrator::mjINT_RK4,
        Integrator::Implicit => mjtIntegrator::mjINT_IMPLICIT,
        Integrator::ImplicitFast => mjtIntegrator::mjINT_IMPLICITFAST,
    } as i32;

    let model = spec
        .compile()
        .map_err(|e| Plant3dError::Compile(e.to_string()))?;
    let ids = scene_ids(&model, config.stones.len())?;
    Ok((Arc::new(model), ids))
}

/// The sagittal lock: a carrier body after the robot in the world body (so its three joints
/// come after the robot's in `qpos` and every robot address stays as without it) with slides
/// in x and z and a hinge about y, welded to the trunk with the identity relative pose. The
/// weld removes the trunk's lateral, roll and yaw freedoms and leaves x, z and pitch to the
/// carrier's joints; the carrier carries no geom, so it touches nothing.
fn add_sagittal_carrier(spec: &mut MjSpec, y_m: f64) {
    let world = spec.world_body_mut();
    let carrier = world
        .add_body()
        .with_name(CARRIER_BODY)
        .with_pos([0.0, y_m, 0.0]);
    carrier.set_mass(CARRIER_MASS_KG);
    *carrier.inertia_mut() = [CARRIER_INERTIA_KG_M2; 3];
    carrier.set_explicitinertial(true);
    for (name, kind, axis) in [
        ("sagittal_x", MjtJoint::mjJNT_SLIDE, [1.0, 0.0, 0.0]),
        ("sagittal_z", MjtJoint::mjJNT_SLIDE, [0.0, 0.0, 1.0]),
        ("sagittal_pitch", MjtJoint::mjJNT_HINGE, [0.0, 1.0, 0.0]),
    ] {
        let joint = carrier.add_joint().with_name(name).with_type(kind);
        *joint.axis_mut() = axis;
        // Lossless: the lock must not add damping or friction the robot does not have.
        joint.damping_mut().fill(0.0);
        joint.set_armature(0.0);
        joint.set_frictionloss(0.0);
    }
    let weld = spec
        .add_equality()
        .with_name("sagittal_lock")
        .with_type(MjtEq::mjEQ_WELD)
        .with_name1(CARRIER_BODY)
        .with_name2("trunk");
    weld.set_objtype(MjtObjBase::mjOBJ_BODY);
    // A weld's data: the anchor on the trunk (3), the trunk's pose in the carrier frame,
    // position (3) and quaternion (4), then the torque scale; the rest keeps MuJoCo's
    // defaults. The anchor is the trunk origin (mjs_defaultEquality leaves (0, 1, 0) there)
    // and the identity pose says the trunk frame is the carrier frame (a zero quaternion
    // would take the pose at qpos0 instead).
    weld.data_mut()[0..11]
        .copy_from_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    *weld.solref_mut() = CARRIER_WELD_SOLREF;
    *weld.solimp_mut() = CARRIER_WELD_SOLIMP;
}

/// The terrain's contact parameters (see the module docs).
fn terrain_contact(geom: &mut MjsGeom, mu: f64) {
    geom.set_priority(TERRAIN_PRIORITY);
    geom.set_condim(FOOT_CONDIM);
    *geom.friction_mut() = [mu, FOOT_SPIN_ROLL_FRICTION[0], FOOT_SPIN_ROLL_FRICTION[1]];
    *geom.solimp_mut() = FOOT_SOLIMP;
}

fn scene_ids(model: &MjModel, n_stones: usize) -> Result<SceneIds, Plant3dError> {
    let m = model.ffi();
    let missing = |what: String| Plant3dError::Model(format!("the compiled scene has no {what}"));
    let trunk_body = model
        .name_to_id(MjtObjBase::mjOBJ_BODY, "trunk")
        .ok_or_else(|| missing("body 'trunk'".into()))?;
    let jnt_type = model.jnt_type();
    let jnt_qposadr = model.jnt_qposadr();
    let jnt_dofadr = model.jnt_dofadr();
    let jnt_bodyid = model.jnt_bodyid();
    let free = (0..jnt_type.len())
        .find(|&j| jnt_type[j] == MjtJoint::mjJNT_FREE && jnt_bodyid[j] as usize == trunk_body)
        .ok_or_else(|| missing("free joint on the trunk".into()))?;
    let adr = |v: i32| usize::try_from(v).map_err(|_| missing("valid joint address".into()));
    let mut joint_qpos = [0; MOTORS];
    let mut joint_dof = [0; MOTORS];
    let mut actuator = [0; MOTORS];
    let trnid = model.actuator_trnid();
    for (k, name) in MENAGERIE_JOINT_NAMES.iter().enumerate() {
        let j = model
            .name_to_id(MjtObjBase::mjOBJ_JOINT, name)
            .ok_or_else(|| missing(format!("joint '{name}'")))?;
        joint_qpos[k] = adr(jnt_qposadr[j])?;
        joint_dof[k] = adr(jnt_dofadr[j])?;
        actuator[k] = trnid
            .iter()
            .position(|t| t[0] as usize == j)
            .ok_or_else(|| missing(format!("actuator on joint '{name}'")))?;
    }
    let ngeom = usize::try_from(m.ngeom).unwrap_or(0);
    let geom_bodyid = model.geom_bodyid();
    let geom_type = model.geom_type();
    let mut geom_role = vec![GeomRole::Other; ngeom];
    let mut foot_geom = [usize::MAX; 4];
    for (leg, foot) in foot_geom.iter_mut().enumerate() {
        let calf = format!("{}_calf", a1_model::motors::LEG_NAMES[leg]);
        let body = model
            .name_to_id(MjtObjBase::mjOBJ_BODY, &calf)
            .ok_or_else(|| missing(format!("body '{calf}'")))?;
        *foot = (0..ngeom)
            .find(|&g| {
                geom_bodyid[g] as usize == body && geom_type[g] == MjtGeomBase::mjGEOM_SPHERE
            })
            .ok_or_else(|| missing(format!("foot sphere in body '{calf}'")))?;
    }
    for (g, role) in geom_role.iter_mut().enumerate() {
        if geom_bodyid[g] != 0 {
            *role = GeomRole::Robot;
        }
    }
    for (leg, &g) in foot_geom.iter().enumerate() {
        let calf = geom_bodyid[g];
        for (h, role) in geom_role.iter_mut().enumerate() {
            if geom_bodyid[h] == calf {
                *role = GeomRole::Shin(leg as u8);
            }
        }
        geom_role[g] = GeomRole::Foot(leg as u8);
    }
    for k in 0..n_stones {
        let g = model
            .name_to_id(MjtObjBase::mjOBJ_GEOM, &format!("stone_{k}"))
            .ok_or_else(|| missing(format!("geom 'stone_{k}'")))?;
        geom_role[g] = GeomRole::Stone(k as u16);
    }
    let floor = model
        .name_to_id(MjtObjBase::mjOBJ_GEOM, "floor")
        .ok_or_else(|| missing("geom 'floor'".into()))?;
    geom_role[floor] = GeomRole::Floor;
    let foot_radius_m = model.geom_size()[foot_geom[0]][0];
    let carrier_qpos = match model.name_to_id(MjtObjBase::mjOBJ_JOINT, "sagittal_x") {
        Some(j) => Some(adr(jnt_qposadr[j])?),
        None => None,
    };
    Ok(SceneIds {
        trunk_body,
        free_qpos: adr(jnt_qposadr[free])?,
        free_dof: adr(jnt_dofadr[free])?,
        joint_qpos,
        joint_dof,
        actuator,
        foot_geom,
        foot_radius_m,
        geom_role,
        carrier_qpos,
    })
}
