//! The sagittal 5-link A1 as a planar kinematic tree (paper Sec. III.A, eq. (1)).
//!
//! Generalised coordinates `q = [x, z, θ, q_fh, q_fk, q_rh, q_rk]` (see
//! [`crate::idx`]): `x, z` is the position in the world of the **trunk body
//! frame origin** (not the CoM — the paper's eq. (1) uses the CoM; the
//! trunk-origin choice keeps M(q) free of leg-angle-dependent base
//! coordinates; use [`crate::centroidal`] for the CoM), `θ` the trunk pitch
//! about +y, then hip (thigh joint) and knee (calf joint) angles of the front
//! and rear sagittal legs, all about +y with zero meaning "straight down".
//! The generalised velocities are `q̇` (world-frame `ẋ, ż`).
//!
//! The tree is 7 single-DoF bodies: two massless prismatic bodies (`x`, `z`),
//! the trunk (revolute `θ`), and two revolute thigh→calf chains. This is the
//! same tree Pinocchio builds from `PX → PZ → RY` plus four `RY` joints, which
//! the oracle test exploits.
//!
//! Each sagittal leg stands for the left and right legs moving together, so its
//! masses and inertias are twice one physical leg's, and a planar joint torque
//! is twice the per-motor torque ([`crate::actuation`]).

use nalgebra::Vector2;

use crate::params::{A1Params, ParamError, PlantParams};
use crate::planar::{Inertia, Motion, Xform};

/// Number of generalised coordinates / velocities.
pub const NQ: usize = 7;
/// Number of actuated (sagittal) joints.
pub const NJ: usize = 4;
/// Left + right legs per sagittal leg.
pub const LEGS_PER_SAGITTAL_LEG: f64 = 2.0;

/// Indices into `q`.
pub mod idx {
    /// Trunk-origin x in the world (m).
    pub const X: usize = 0;
    /// Trunk-origin z in the world (m).
    pub const Z: usize = 1;
    /// Trunk pitch about +y (rad); positive is nose down.
    pub const PITCH: usize = 2;
    /// Front hip (MuJoCo `F*_thigh_joint`) (rad); positive swings the leg back.
    pub const FRONT_HIP: usize = 3;
    /// Front knee (MuJoCo `F*_calf_joint`) (rad); negative, knee points back.
    pub const FRONT_KNEE: usize = 4;
    /// Rear hip (rad).
    pub const REAR_HIP: usize = 5;
    /// Rear knee (rad).
    pub const REAR_KNEE: usize = 6;
    /// First actuated coordinate; joints are `q[JOINTS..JOINTS + 4]`.
    pub const JOINTS: usize = 3;
}

/// Generalised coordinate vector.
pub type QVec = nalgebra::SVector<f64, NQ>;
/// Joint-space square matrix (mass matrix).
pub type QMat = nalgebra::SMatrix<f64, NQ, NQ>;
/// Vector of the four sagittal joint quantities `[fh, fk, rh, rk]`.
pub type JointVec = nalgebra::SVector<f64, NJ>;

/// The two sagittal legs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Leg {
    /// Front legs (FL + FR).
    Front,
    /// Rear legs (RL + RR).
    Rear,
}

impl Leg {
    /// Both legs, front first.
    pub const ALL: [Leg; 2] = [Leg::Front, Leg::Rear];

    /// 0 for front, 1 for rear.
    pub const fn index(self) -> usize {
        match self {
            Leg::Front => 0,
            Leg::Rear => 1,
        }
    }

    /// Index of the hip coordinate in `q`.
    pub const fn hip_q(self) -> usize {
        match self {
            Leg::Front => idx::FRONT_HIP,
            Leg::Rear => idx::REAR_HIP,
        }
    }

    /// Index of the knee coordinate in `q`.
    pub const fn knee_q(self) -> usize {
        self.hip_q() + 1
    }

    /// Body index of the thigh.
    pub const fn thigh_body(self) -> usize {
        self.hip_q()
    }

    /// Body index of the calf.
    pub const fn calf_body(self) -> usize {
        self.knee_q()
    }
}

/// Body indices of the tree; body `i` is moved by coordinate `q[i]`.
pub mod body {
    /// Massless body carrying the x translation.
    pub const BASE_X: usize = 0;
    /// Massless body carrying the z translation.
    pub const BASE_Z: usize = 1;
    /// Trunk (with hip motors and payload).
    pub const TRUNK: usize = 2;
    /// Front thigh pair.
    pub const FRONT_THIGH: usize = 3;
    /// Front calf pair.
    pub const FRONT_CALF: usize = 4;
    /// Rear thigh pair.
    pub const REAR_THIGH: usize = 5;
    /// Rear calf pair.
    pub const REAR_CALF: usize = 6;
}

/// Joint type of a tree body.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joint {
    /// Translation along the parent's x.
    Px,
    /// Translation along the parent's z.
    Pz,
    /// Rotation about +y.
    Ry,
}

impl Joint {
    /// Motion subspace `S` in the body frame.
    #[inline]
    pub fn subspace(self) -> Motion {
        match self {
            Joint::Px => Motion::new(0.0, 1.0, 0.0),
            Joint::Pz => Motion::new(0.0, 0.0, 1.0),
            Joint::Ry => Motion::new(1.0, 0.0, 0.0),
        }
    }

    /// `Sᵀ f`.
    #[inline]
    pub fn project(self, f: crate::planar::Force) -> f64 {
        match self {
            Joint::Px => f.fx,
            Joint::Pz => f.fz,
            Joint::Ry => f.n,
        }
    }

    /// Parent→child transform for coordinate `q` given the fixed placement
    /// (a pure translation: no tree placement here is rotated).
    #[inline]
    pub fn xform(self, q: f64, placement: Vector2<f64>) -> Xform {
        match self {
            Joint::Px => Xform::translation(placement.x + q, placement.y),
            Joint::Pz => Xform::translation(placement.x, placement.y + q),
            Joint::Ry => Xform::rotation_at(q, placement.x, placement.y),
        }
    }
}

/// One body of the tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Joint connecting it to its parent.
    pub joint: Joint,
    /// Parent body, `None` for the world.
    pub parent: Option<usize>,
    /// Joint-frame origin in the parent frame (m).
    pub placement: Vector2<f64>,
    /// Spatial inertia in the body frame.
    pub inertia: Inertia,
}

/// Geometry of the sagittal model needed by kinematics and collision (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Thigh-joint positions in the trunk frame, `[front, rear]`.
    pub hip_m: [Vector2<f64>; 2],
    /// Knee in the thigh frame.
    pub knee_in_thigh_m: Vector2<f64>,
    /// Foot sphere centre in the calf frame.
    pub foot_in_calf_m: Vector2<f64>,
    /// Foot sphere radius.
    pub foot_radius_m: f64,
    /// Knee collision radius.
    pub knee_radius_m: f64,
    /// Hip collision radius.
    pub hip_radius_m: f64,
    /// Trunk box half extents `(length/2, height/2)`, centred on the trunk origin.
    pub trunk_half_extents_m: Vector2<f64>,
}

/// Joint types of the tree [`PlanarModel`]'s constructors build (`PX → PZ → RY` base, two
/// `RY → RY` legs on the trunk).
pub(crate) const A1_JOINTS: [Joint; NQ] = [
    Joint::Px,
    Joint::Pz,
    Joint::Ry,
    Joint::Ry,
    Joint::Ry,
    Joint::Ry,
    Joint::Ry,
];

/// Parents of the bodies of that tree.
pub(crate) const A1_PARENTS: [Option<usize>; NQ] = [
    None,
    Some(body::BASE_X),
    Some(body::BASE_Z),
    Some(body::TRUNK),
    Some(body::FRONT_THIGH),
    Some(body::TRUNK),
    Some(body::REAR_THIGH),
];

/// The planar rigid-body model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanarModel {
    /// Tree bodies, in topological order (parent index < child index).
    pub bodies: [Body; NQ],
    /// Armature (reflected rotor inertia) added to the diagonal of M, per
    /// coordinate (kg m²; 0 for the base).
    pub armature: [f64; NQ],
    /// Gravity magnitude along −z (m/s²).
    pub gravity_m_s2: f64,
    /// Geometric data.
    pub geometry: Geometry,
}

impl PlanarModel {
    /// The controller's model: nominal robot, no payload, no armature.
    pub fn nominal() -> Self {
        Self::from_robot(&A1Params::nominal())
    }

    /// Model of `robot` without payload or drivetrain extras (what the
    /// trajectory optimiser and controller use). `robot` must be valid.
    pub fn from_robot(robot: &A1Params) -> Self {
        Self::assemble(&PlantParams {
            robot: *robot,
            ..PlantParams::default()
        })
    }

    /// Model for the plant: robot + payload + armature. Validates `params`.
    pub fn from_plant(params: &PlantParams) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self::assemble(params))
    }

    fn assemble(params: &PlantParams) -> Self {
        let r = &params.robot;
        let k = LEGS_PER_SAGITTAL_LEG;
        let part = |l: &crate::params::LinkInertia, n: f64| {
            Inertia::from_com(n * l.mass_kg, l.com_m[0], l.com_m[1], n * l.iyy_kg_m2)
        };
        // The trunk rigid body: shell + 2 front + 2 rear hip motors + payload,
        // all already in trunk coordinates.
        let p = &params.payload;
        let trunk = part(&r.trunk, 1.0)
            + part(&r.front_hip_motor, k)
            + part(&r.rear_hip_motor, k)
            + Inertia::from_com(p.mass_kg, p.position_m[0], p.position_m[1], p.iyy_kg_m2);
        let thigh = part(&r.thigh, k);
        let calf = part(&r.calf, k);
        let hip_f = Vector2::new(r.hip_x_front_m, 0.0);
        let hip_r = Vector2::new(r.hip_x_rear_m, 0.0);
        let knee = Vector2::new(0.0, -r.thigh_length_m);
        let zero = Vector2::zeros();
        let b = |joint, parent, placement, inertia| Body {
            joint,
            parent,
            placement,
            inertia,
        };
        let bodies = [
            b(Joint::Px, None, zero, Inertia::ZERO),
            b(Joint::Pz, Some(body::BASE_X), zero, Inertia::ZERO),
            b(Joint::Ry, Some(body::BASE_Z), zero, trunk),
            b(Joint::Ry, Some(body::TRUNK), hip_f, thigh),
            b(Joint::Ry, Some(body::FRONT_THIGH), knee, calf),
            b(Joint::Ry, Some(body::TRUNK), hip_r, thigh),
            b(Joint::Ry, Some(body::REAR_THIGH), knee, calf),
        ];
        let a = k * params.drivetrain.armature_kg_m2;
        Self {
            bodies,
            armature: [0.0, 0.0, 0.0, a, a, a, a],
            gravity_m_s2: r.gravity_m_s2,
            geometry: Geometry {
                hip_m: [hip_f, hip_r],
                knee_in_thigh_m: knee,
                foot_in_calf_m: Vector2::new(0.0, -r.calf_length_m),
                foot_radius_m: r.foot_radius_m,
                knee_radius_m: r.knee_radius_m,
                hip_radius_m: r.hip_radius_m,
                trunk_half_extents_m: Vector2::new(
                    0.5 * r.trunk_box_length_m,
                    0.5 * r.trunk_box_height_m,
                ),
            },
        }
    }

    /// Whether the tree's topology (joint types and parents) is the one the constructors
    /// build. The recursive algorithms then run on the compile-time topology
    /// [`A1_JOINTS`]/[`A1_PARENTS`] (unrolled, no branches on joint types): the same
    /// floating-point operations in the same order as on a topology read at run time, so
    /// bit-identical results, only faster. A hand-edited tree takes the run-time path.
    #[inline]
    pub(crate) fn is_a1_tree(&self) -> bool {
        self.bodies
            .iter()
            .zip(A1_JOINTS.iter().zip(A1_PARENTS.iter()))
            .all(|(b, (j, p))| b.joint == *j && b.parent == *p)
    }

    /// Joint types read from [`Self::bodies`].
    #[inline]
    pub(crate) fn joints(&self) -> [Joint; NQ] {
        core::array::from_fn(|i| self.bodies[i].joint)
    }

    /// Parents read from [`Self::bodies`].
    #[inline]
    pub(crate) fn parents(&self) -> [Option<usize>; NQ] {
        core::array::from_fn(|i| self.bodies[i].parent)
    }

    /// Total mass of the model (kg).
    pub fn total_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.inertia.m).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Payload;

    #[test]
    fn masses_are_doubled_per_sagittal_leg() {
        let m = PlanarModel::nominal();
        assert!((m.total_mass_kg() - 12.453).abs() < 1e-12);
        let r = A1Params::nominal();
        assert!((m.bodies[body::FRONT_THIGH].inertia.m - 2.0 * r.thigh.mass_kg).abs() < 1e-15);
        assert!((m.bodies[body::REAR_CALF].inertia.m - 2.0 * r.calf.mass_kg).abs() < 1e-15);
        let trunk = 4.713 + 4.0 * 0.696;
        assert!((m.bodies[body::TRUNK].inertia.m - trunk).abs() < 1e-12);
        // Thigh I_yy about its CoM is twice one thigh's.
        let i = m.bodies[body::FRONT_THIGH].inertia.iyy_com();
        assert!((i - 2.0 * r.thigh.iyy_kg_m2).abs() < 1e-15);
    }

    #[test]
    fn payload_and_armature_enter_the_plant_model_only() {
        let mut p = PlantParams::with_payload(Payload::point_mass(2.0, [0.1, 0.05]));
        p.drivetrain.armature_kg_m2 = 0.01;
        let plant = PlanarModel::from_plant(&p).expect("valid");
        let ctrl = PlanarModel::nominal();
        assert!((plant.total_mass_kg() - ctrl.total_mass_kg() - 2.0).abs() < 1e-12);
        assert_eq!(plant.armature[idx::FRONT_KNEE], 0.02);
        assert_eq!(ctrl.armature, [0.0; NQ]);
        let mut bad = p;
        bad.payload.mass_kg = -2.0;
        assert!(PlanarModel::from_plant(&bad).is_err());
    }
}
