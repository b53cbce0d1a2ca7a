//! The sagittal A1 written once more, generic over the scalar type, so that the
//! trajectory optimizer can differentiate it with forward-mode dual numbers
//! (`num-dual`). Every number is read from `a1-model` ([`a1_model::PlanarModel`]
//! for the tree and inertias, [`a1_model::A1Params`] for limits); nothing is
//! copied. `tests/model_matches_a1.rs` checks `M(q)`, the bias forces, the foot
//! kinematics and the contact Jacobian against `a1-model` at random states.
//!
//! Coordinates are `a1-model`'s: `q = [x, z, θ, q_fh, q_fk, q_rh, q_rk]` with
//! `(x, z)` the trunk-frame origin in the world and every angle about +y (a
//! frame rotated by `φ` maps body `(x, z)` to world `(c x + s z, −s x + c z)`).
//!
//! The formulation is projected Newton–Euler on the planar tree: each body's
//! inertial force `F = m a_o + α ŷ×h − ω² h` and moment about its own origin
//! `N_o = I_o α + (h × a_o)_y` (with `h = m c` its first moment, world frame,
//! and gravity entering as an upward acceleration of the world), summed up the
//! tree into the generalized forces. It is the same physics as `a1-model`'s
//! RNEA, written without spatial-vector types so that it is a few dozen scalar
//! operations on any [`Real`].

use a1_model::{body, A1Params, PlanarModel};
use num_dual::DualNum;
use thiserror::Error;

/// Scalar types the model evaluates on: `f64` and the `num-dual` numbers.
pub trait Real: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> Real for T {}

/// Number of generalized coordinates.
pub const NQ: usize = a1_model::NQ;
/// Number of actuated joints.
pub const NJ: usize = a1_model::NJ;
/// Number of configuration coordinates the dynamics and kinematics depend on
/// nonlinearly: pitch and the four joint angles (`q[2..7]`). Neither depends on
/// the base position `(x, z)` (translation invariance).
pub const NTH: usize = 5;

/// A model parameter that the optimizer cannot work with.
#[derive(Debug, Error)]
pub enum ModelError {
    /// `a1-model` rejected the parameter set.
    #[error("invalid A1 parameters: {0}")]
    Params(#[from] a1_model::ParamError),
    /// A body the optimizer needs has no mass.
    #[error("body {0} of the planar model has no mass")]
    Massless(&'static str),
}

/// Planar inertia about the body-frame origin, in body coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyInertia {
    /// Mass (kg).
    pub m: f64,
    /// First moment `m c_x` (kg m).
    pub hx: f64,
    /// First moment `m c_z` (kg m).
    pub hz: f64,
    /// Moment of inertia about the frame origin (kg m²).
    pub io: f64,
}

impl BodyInertia {
    fn of(model: &PlanarModel, b: usize) -> Self {
        let i = model.bodies[b].inertia;
        Self {
            m: i.m,
            hx: i.hx,
            hz: i.hz,
            io: i.io,
        }
    }
}

/// Everything the optimizer needs to know about the robot, read from `a1-model`.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitModel {
    /// The parameter set it was built from.
    pub params: A1Params,
    /// Gravity magnitude along −z (m/s²).
    pub gravity: f64,
    /// Trunk with hip motors, about the trunk origin.
    pub trunk: BodyInertia,
    /// One sagittal thigh (left + right), about the hip joint.
    pub thigh: BodyInertia,
    /// One sagittal calf with foot (left + right), about the knee.
    pub calf: BodyInertia,
    /// Thigh-joint positions in the trunk frame, `[front, rear]` (m).
    pub hip: [[f64; 2]; 2],
    /// Knee in the thigh frame (m).
    pub knee: [f64; 2],
    /// Foot-sphere centre in the calf frame (m).
    pub foot: [f64; 2],
    /// Foot sphere radius (m).
    pub foot_radius: f64,
    /// Knee collision radius (m).
    pub knee_radius: f64,
    /// Hip-motor collision radius about the thigh joint (m).
    pub hip_radius: f64,
    /// Trunk box half extents `(length/2, height/2)` about the trunk origin (m).
    pub trunk_half: [f64; 2],
    /// Hip range (rad).
    pub hip_range: [f64; 2],
    /// Knee range (rad).
    pub knee_range: [f64; 2],
    /// Sagittal joint torque limit: both motors of a pair (N m), (2i).
    pub tau_max: f64,
    /// Joint speed limit (rad/s), (2h).
    pub qd_max: f64,
    /// Total mass (kg).
    pub mass: f64,
}

impl GaitModel {
    /// The nominal Menagerie A1.
    pub fn nominal() -> Self {
        // The nominal parameter set is valid by construction (a1-model tests it).
        Self::from_params(&A1Params::nominal()).unwrap_or_else(|e| unreachable!("{e}"))
    }

    /// The model of `params`.
    pub fn from_params(params: &A1Params) -> Result<Self, ModelError> {
        params.validate()?;
        let pm = PlanarModel::from_robot(params);
        let g = &pm.geometry;
        let trunk = BodyInertia::of(&pm, body::TRUNK);
        let thigh = BodyInertia::of(&pm, body::FRONT_THIGH);
        let calf = BodyInertia::of(&pm, body::FRONT_CALF);
        // Front and rear legs are the same parts in a1-model's assembly; the
        // optimizer relies on it, so check rather than assume.
        if BodyInertia::of(&pm, body::REAR_THIGH) != thigh
            || BodyInertia::of(&pm, body::REAR_CALF) != calf
        {
            unreachable!("a1-model assembles identical front and rear legs");
        }
        for (name, b) in [("trunk", &trunk), ("thigh", &thigh), ("calf", &calf)] {
            if b.m <= 0.0 {
                return Err(ModelError::Massless(name));
            }
        }
        Ok(Self {
            params: *params,
            gravity: pm.gravity_m_s2,
            trunk,
            thigh,
            calf,
            hip: [[g.hip_m[0].x, g.hip_m[0].y], [g.hip_m[1].x, g.hip_m[1].y]],
            knee: [g.knee_in_thigh_m.x, g.knee_in_thigh_m.y],
            foot: [g.foot_in_calf_m.x, g.foot_in_calf_m.y],
            foot_radius: g.foot_radius_m,
            knee_radius: g.knee_radius_m,
            hip_radius: g.hip_radius_m,
            trunk_half: [g.trunk_half_extents_m.x, g.trunk_half_extents_m.y],
            hip_range: params.hip_range_rad,
            knee_range: params.knee_range_rad,
            tau_max: a1_model::actuation::planar_torque_from_motor(params.motor_torque_limit_n_m),
            qd_max: params.motor_speed_limit_rad_s,
            mass: pm.total_mass_kg(),
        })
    }

    /// The `a1-model` fingerprint of the parameter set, recorded in gait files.
    pub fn fingerprint_hex(&self) -> String {
        self.params.fingerprint_hex()
    }

    /// Robot weight `m g` (N), the scale of the dynamics residuals.
    pub fn weight(&self) -> f64 {
        self.mass * self.gravity
    }

    /// Joint range of coordinate `j` in `0..4` (`[fh, fk, rh, rk]`).
    pub fn joint_range(&self, j: usize) -> [f64; 2] {
        if j % 2 == 0 {
            self.hip_range
        } else {
            self.knee_range
        }
    }

    /// Inverse dynamics `M(q) a + C(q, v) v + g(q)` (eq. (1) without the
    /// actuation and contact terms); `gravity` is the magnitude used (pass
    /// `self.gravity`, or 0 for `M(q) a + C v` alone).
    pub fn inverse_dynamics<T: Real>(
        &self,
        q: &[T; NQ],
        v: &[T; NQ],
        a: &[T; NQ],
        gravity: f64,
    ) -> [T; NQ] {
        let a0 = [a[0], a[1] + gravity];
        let (w0, al0) = (v[2], a[2]);
        let (s0, c0) = q[2].sin_cos();
        let (f_tr, n_tr) = body_wrench(&self.trunk, c0, s0, w0, al0, a0);
        let mut out = [T::zero(); NQ];
        let (mut fx, mut fz, mut n0) = (f_tr[0], f_tr[1], n_tr);
        for leg in 0..2 {
            let jh = 3 + 2 * leg;
            let hip_w = rot(c0, s0, self.hip[leg][0], self.hip[leg][1]);
            let a_h = point_acc(a0, w0, al0, hip_w);
            let ph = q[2] + q[jh];
            let (w1, al1) = (w0 + v[jh], al0 + a[jh]);
            let (s1, c1) = ph.sin_cos();
            let knee_w = rot(c1, s1, self.knee[0], self.knee[1]);
            let a_k = point_acc(a_h, w1, al1, knee_w);
            let (s2, c2) = (ph + q[jh + 1]).sin_cos();
            let (w2, al2) = (w1 + v[jh + 1], al1 + a[jh + 1]);
            let (f_c, n_c) = body_wrench(&self.calf, c2, s2, w2, al2, a_k);
            let (f_t, n_t) = body_wrench(&self.thigh, c1, s1, w1, al1, a_h);
            // Subtree of the thigh, moments about the hip joint.
            let f_leg = [f_t[0] + f_c[0], f_t[1] + f_c[1]];
            let n_leg = n_t + n_c + cross_y(knee_w, f_c);
            out[jh + 1] = n_c;
            out[jh] = n_leg;
            fx += f_leg[0];
            fz += f_leg[1];
            n0 += n_leg + cross_y(hip_w, f_leg);
        }
        out[0] = fx;
        out[1] = fz;
        out[2] = n0;
        out
    }

    /// Positions of the points the gait constraints use, relative to the trunk
    /// origin (world axes) or in the trunk frame, from `θ = q[2..7]`.
    pub fn points<T: Real>(&self, th: &[T; NTH]) -> Points<T> {
        let (s0, c0) = th[0].sin_cos();
        let r = self.foot_radius;
        let mut p = Points {
            hip: [[T::zero(); 2]; 2],
            knee: [[T::zero(); 2]; 2],
            foot: [[T::zero(); 2]; 2],
            contact: [[T::zero(); 2]; 2],
            knee_body: [[T::zero(); 2]; 2],
            foot_body: [[T::zero(); 2]; 2],
            trunk_bottom: [[T::zero(); 2]; 2],
        };
        for leg in 0..2 {
            let (qh, qk) = (th[1 + 2 * leg], th[2 + 2 * leg]);
            let hip_w = rot(c0, s0, self.hip[leg][0], self.hip[leg][1]);
            let ph = th[0] + qh;
            let (s1, c1) = ph.sin_cos();
            let kw = rot(c1, s1, self.knee[0], self.knee[1]);
            let knee_w = [hip_w[0] + kw[0], hip_w[1] + kw[1]];
            let pc = ph + qk;
            let (s2, c2) = pc.sin_cos();
            let fw = rot(c2, s2, self.foot[0], self.foot[1]);
            let foot_w = [knee_w[0] + fw[0], knee_w[1] + fw[1]];
            p.hip[leg] = hip_w;
            p.knee[leg] = knee_w;
            p.foot[leg] = foot_w;
            // Rolling contact: a sphere of radius r rolling without slip has its
            // centre advance by r per radian of calf rotation, so x − r φ_calf is
            // the fixed ground point (its Jacobian is the material contact
            // point's, see `contact_force`).
            p.contact[leg] = [foot_w[0] - pc * r, foot_w[1] - r];
            let (sh, ch) = qh.sin_cos();
            let kb = rot(ch, sh, self.knee[0], self.knee[1]);
            let knee_b = [kb[0] + self.hip[leg][0], kb[1] + self.hip[leg][1]];
            let (sk, ck) = (qh + qk).sin_cos();
            let fb = rot(ck, sk, self.foot[0], self.foot[1]);
            p.knee_body[leg] = knee_b;
            p.foot_body[leg] = [knee_b[0] + fb[0], knee_b[1] + fb[1]];
        }
        let [hl, hh] = self.trunk_half;
        p.trunk_bottom = [rot(c0, s0, hl, -hh), rot(c0, s0, -hl, -hh)];
        p
    }

    /// Generalized force `J_cᵀ f` of the world force `f` applied by the ground
    /// at the contact point (bottom of the foot sphere) of leg `leg`.
    pub fn contact_force<T: Real>(&self, th: &[T; NTH], leg: usize, f: [T; 2]) -> [T; NQ] {
        let p = self.points(th);
        let pm = [p.foot[leg][0], p.foot[leg][1] - self.foot_radius];
        let jh = 3 + 2 * leg;
        let mut out = [T::zero(); NQ];
        out[0] = f[0];
        out[1] = f[1];
        out[2] = cross_y(pm, f);
        out[jh] = cross_y([pm[0] - p.hip[leg][0], pm[1] - p.hip[leg][1]], f);
        out[jh + 1] = cross_y([pm[0] - p.knee[leg][0], pm[1] - p.knee[leg][1]], f);
        out
    }
}

/// Constraint points of one configuration (see [`GaitModel::points`]); index
/// `[leg][axis]`, leg 0 front and 1 rear, axis 0 x and 1 z.
#[derive(Clone, Copy, Debug)]
pub struct Points<T> {
    /// Thigh joints, relative to the trunk origin, world axes.
    pub hip: [[T; 2]; 2],
    /// Knees, relative to the trunk origin, world axes.
    pub knee: [[T; 2]; 2],
    /// Foot-sphere centres, relative to the trunk origin, world axes.
    pub foot: [[T; 2]; 2],
    /// Rolling contact reference point `foot − (r φ_calf, r)`, relative to the
    /// trunk origin; it is what (2b)–(2d) constrain.
    pub contact: [[T; 2]; 2],
    /// Knees in the trunk frame.
    pub knee_body: [[T; 2]; 2],
    /// Foot-sphere centres in the trunk frame.
    pub foot_body: [[T; 2]; 2],
    /// Bottom corners of the trunk box `[front, rear]`, relative to the trunk
    /// origin, world axes.
    pub trunk_bottom: [[T; 2]; 2],
}

#[inline]
fn rot<T: Real>(c: T, s: T, x: f64, z: f64) -> [T; 2] {
    [c * x + s * z, c * z - s * x]
}

/// `(r × f)_y = r_z f_x − r_x f_z`.
#[inline]
fn cross_y<T: Real>(r: [T; 2], f: [T; 2]) -> T {
    r[1] * f[0] - r[0] * f[1]
}

/// Acceleration of the point at world offset `r` from a point accelerating at
/// `a`, on a body turning at `w` with angular acceleration `al`:
/// `a + α ŷ×r − ω² r`.
#[inline]
fn point_acc<T: Real>(a: [T; 2], w: T, al: T, r: [T; 2]) -> [T; 2] {
    let w2 = w * w;
    [a[0] + al * r[1] - w2 * r[0], a[1] - al * r[0] - w2 * r[1]]
}

/// Inertial force and moment about the body origin of a body whose origin
/// accelerates at `a_o` (gravity included): `F = m a_o + α ŷ×h − ω² h`,
/// `N_o = I_o α + (h × a_o)_y`, with `h` its world-frame first moment.
#[inline]
fn body_wrench<T: Real>(b: &BodyInertia, c: T, s: T, w: T, al: T, a_o: [T; 2]) -> ([T; 2], T) {
    let h = rot(c, s, b.hx, b.hz);
    let w2 = w * w;
    let f = [
        a_o[0] * b.m + al * h[1] - w2 * h[0],
        a_o[1] * b.m - al * h[0] - w2 * h[1],
    ];
    let n = al * b.io + cross_y(h, a_o);
    (f, n)
}
