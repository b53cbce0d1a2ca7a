//! The trunk's orientation from the IMU's quaternion: pitch as the planar path has always
//! read it, and roll and yaw with their rates as A1Plant3D defines them.
//!
//! - **Pitch** (`base_pitch`, positive nose down): `θ = atan2(2 (w y − x z), 1 − 2 (x² + y²))`,
//!   exact over the whole circle for a rotation in the sagittal plane (a somersaulting fall
//!   does not fold at ±90°). It is the pitch of the yaw-roll-pitch (Z-X-Y) decomposition
//!   whatever the roll, and agrees with the Z-Y-X pitch to second order in roll.
//! - **Roll and yaw** (`base_roll`, `base_yaw`): the aerospace Z-Y-X Euler angles,
//!   `R = R_z(ψ) R_y(θ) R_x(φ)`, as A1Plant3D reports them (its `base_roll`, `base_yaw`), so a
//!   bridge run and a 3D plant run compare angle for angle.
//! - **Rates** (`base_roll_rate`, `base_yaw_rate`): the time derivatives of those Z-Y-X angles
//!   from the gyroscope's body-frame `ω = (p, q, r)`: `φ̇ = p + (sφ q + cφ r) tθ`,
//!   `ψ̇ = (sφ q + cφ r) / cθ` (singular at |pitch| = 90°, where roll and yaw are undefined;
//!   reported as 0 there).

use nalgebra::{Matrix3, Vector3};

/// The rotation matrix (body → world) of a `(w, x, y, z)` quaternion, normalized first
/// (the IMU's f32 quaternion is unit to ~1e-7 only; a zero one gives the identity).
pub fn rotation(q: [f64; 4]) -> Matrix3<f64> {
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !n.is_finite() || n <= 0.0 {
        return Matrix3::identity();
    }
    let [w, x, y, z] = q.map(|v| v / n);
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// Pitch (rad, positive nose down, about +y) of a `(w, x, y, z)` quaternion:
/// `atan2(2 (w y − z x), 1 − 2 (x² + y²))` (see the module docs).
pub fn quaternion_pitch(q: [f32; 4]) -> f64 {
    let [w, x, y, z] = q.map(f64::from);
    (2.0 * (w * y - z * x)).atan2(1.0 - 2.0 * (x * x + y * y))
}

/// The quaternion of a pure pitch `θ` about +y.
pub fn pitch_quaternion(theta_rad: f64) -> [f32; 4] {
    let (s, c) = (0.5 * theta_rad).sin_cos();
    [c as f32, 0.0, s as f32, 0.0]
}

/// Z-Y-X Euler angles `(roll, pitch, yaw)` (rad) of a `(w, x, y, z)` quaternion (pitch within
/// ±90°): A1Plant3D's `base_roll`, `base_pitch`, `base_yaw`, and what the SDK's `IMU.rpy`
/// holds.
pub fn zyx_rpy(q: [f64; 4]) -> [f64; 3] {
    let r = rotation(q);
    [
        r[(2, 1)].atan2(r[(2, 2)]),
        (-r[(2, 0)]).clamp(-1.0, 1.0).asin(),
        r[(1, 0)].atan2(r[(0, 0)]),
    ]
}

/// Time derivatives (rad/s) of the Z-Y-X angles `rpy` for the body-frame angular velocity
/// `omega_body_rad_s` (the gyroscope); all 0 at |pitch| = 90°.
pub fn zyx_rates(rpy: [f64; 3], omega_body_rad_s: Vector3<f64>) -> [f64; 3] {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    if cp.abs() < 1e-9 {
        return [0.0; 3];
    }
    let [p, q, r] = [omega_body_rad_s.x, omega_body_rad_s.y, omega_body_rad_s.z];
    let yaw = (sr * q + cr * r) / cp;
    [p + sp * yaw, cr * q - sr * r, yaw]
}

/// The quaternion `(w, x, y, z)` of Z-Y-X angles `(roll, pitch, yaw)`: `q_z(ψ) q_y(θ) q_x(φ)`.
pub fn zyx_quaternion(rpy: [f64; 3]) -> [f64; 4] {
    let (sx, cx) = (0.5 * rpy[0]).sin_cos();
    let (sy, cy) = (0.5 * rpy[1]).sin_cos();
    let (sz, cz) = (0.5 * rpy[2]).sin_cos();
    let zy = quaternion_product([cz, 0.0, 0.0, sz], [cy, 0.0, sy, 0.0]);
    quaternion_product(zy, [cx, sx, 0.0, 0.0])
}

/// The Hamilton product `a b` of two `(w, x, y, z)` quaternions.
pub fn quaternion_product(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitch_survives_the_quaternion_over_the_whole_circle() {
        for th in [-3.0, -1.2, -0.3, 0.0, 0.136, 1.0, 1.8, 3.1] {
            assert!(
                (quaternion_pitch(pitch_quaternion(th)) - th).abs() < 1e-6,
                "{th}"
            );
        }
    }

    #[test]
    fn euler_angles_come_back_from_their_quaternions() {
        for rpy in [
            [0.0, 0.2, 0.0],
            [0.3, 0.0, 0.0],
            [0.0, 0.0, -2.5],
            [-0.15, 0.25, 0.7],
            [0.4, -1.2, 3.0],
            [-2.8, 0.6, -0.1],
        ] {
            let q = zyx_quaternion(rpy);
            let back = zyx_rpy(q.map(|v| f64::from(v as f32)));
            for k in 0..3 {
                assert!((back[k] - rpy[k]).abs() < 2e-6, "{rpy:?}: {back:?}");
            }
            // The matrix is the product of the three elementary rotations.
            let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), rpy[2]);
            let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), rpy[1]);
            let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), rpy[0]);
            let m = (rz * ry * rx).into_inner();
            assert!((rotation(q) - m).abs().max() < 1e-12, "{rpy:?}");
            // The planar pitch is the Z-Y-X pitch when there is no roll, else
            // `atan2(sin θ, cos θ cos φ)`.
            let p = quaternion_pitch(q.map(|v| v as f32));
            let want = rpy[1].sin().atan2(rpy[1].cos() * rpy[0].cos());
            assert!((p - want).abs() < 1e-6, "{rpy:?}: pitch {p}, want {want}");
        }
    }

    #[test]
    fn rates_are_the_derivatives_of_the_angles_along_a_known_motion() {
        // All three angles moving: finite differences of the angles decoded from the motion's
        // quaternions against the rates from its body angular velocity, ω = 2 q* q̇.
        let at = |t: f64| [0.2 * (3.0 * t).cos(), 0.3 * (2.0 * t).sin(), 0.5 * t - 1.0];
        let h = 1e-5;
        for k in 0..20 {
            let t = 0.1 * f64::from(k);
            let (q0, q1, qm) = (
                zyx_quaternion(at(t - h)),
                zyx_quaternion(at(t + h)),
                zyx_quaternion(at(t)),
            );
            let dq = [0, 1, 2, 3].map(|i| (q1[i] - q0[i]) / (2.0 * h));
            let w = quaternion_product([qm[0], -qm[1], -qm[2], -qm[3]], dq);
            let omega = Vector3::new(2.0 * w[1], 2.0 * w[2], 2.0 * w[3]);
            let rates = zyx_rates(zyx_rpy(qm), omega);
            for (a, rate) in rates.iter().enumerate() {
                let want = (at(t + h)[a] - at(t - h)[a]) / (2.0 * h);
                assert!(
                    (rate - want).abs() < 1e-4,
                    "axis {a} at {t}: {rate} vs {want}"
                );
            }
        }
    }
}
