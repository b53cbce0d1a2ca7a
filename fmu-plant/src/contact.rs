//! Contact force law: Hunt–Crossley normal force and stick–slip Coulomb
//! friction with a tangential anchor spring.
//!
//! Normal (Hunt & Crossley 1975, in the Marhefka–Orin form):
//!
//! `f_n = max(0, k δⁿ (1 + d δ̇))`
//!
//! with penetration `δ > 0`, its rate `δ̇`, Hertz exponent `n = 3/2`,
//! stiffness `k` and dissipation `d` (s/m). The damping is proportional to
//! `δⁿ`, so the force is continuous at touch-down (no impulsive "sticky"
//! jump as a linear Kelvin–Voigt damper has), and the `max` makes it never
//! pull. For small `d v` the coefficient of restitution is `e ≈ 1 − (2/3) d v⁻`.
//!
//! Friction: each contact carries a tangential spring elongation `s` (the
//! anchor). While `|−k_t s − c_t v_t| ≤ μ f_n` the contact sticks and the spring
//! holds the foot in place — no drift under a constant tangential load, unlike
//! a viscous (`f_t ∝ v_t`) regularisation. When the trial force exceeds the
//! cone the contact slips: `f_t = ±μ f_n`, and the anchor moves only as far
//! as the spring itself leaves the cone (`|k_t s| ≤ μ f_n`; the elasto-plastic
//! form: a slip is the plastic part of the tangential displacement).
//!
//! All parameters are for one **sagittal** contact point, i.e. for the two
//! physical feet (or knees, ...) that it stands for together.

use serde::{Deserialize, Serialize};

use a1_model::ParamError;

use crate::check::{non_negative as nonneg, positive as pos};

/// Contact law parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// Hunt–Crossley stiffness `k` (N/mⁿ).
    pub stiffness_n_per_m_pow: f64,
    /// Penetration exponent `n` (1.5 = Hertz sphere on flat).
    pub exponent: f64,
    /// Hunt–Crossley dissipation `d` (s/m).
    pub dissipation_s_per_m: f64,
    /// Coulomb friction coefficient μ (stiction = kinetic).
    pub friction_coefficient: f64,
    /// Tangential anchor spring stiffness (N/m).
    pub tangential_stiffness_n_per_m: f64,
    /// Tangential anchor damping (N s/m).
    pub tangential_damping_n_s_per_m: f64,
}

impl ContactParams {
    /// Default law. `k = 3·10⁷ N/m^1.5` keeps the foot penetration of the
    /// 12.45 kg robot dropped from 0.3 m on its PD-held legs at 1.35 mm
    /// (≤ 3 mm required; `drop` test) and the standing penetration at
    /// 0.18 mm; `d = 0.5 s/m` makes foot impacts at ~2.4 m/s strongly
    /// dissipative (`e ≈ 1 − ⅔ d v` would be ≈ 0.2) while `cΔt/m` stays
    /// ≈ 0.3 at the default step; μ = 0.8 is the ground friction of the study
    /// (also Menagerie's foot `friction`); the 3·10⁴ N/m anchor springs
    /// deflect ≈ 0.1 mm under the ≈ 2.5 N standing shear.
    pub const DEFAULT: ContactParams = ContactParams {
        stiffness_n_per_m_pow: 3.0e7,
        exponent: 1.5,
        dissipation_s_per_m: 0.5,
        friction_coefficient: 0.8,
        tangential_stiffness_n_per_m: 3.0e4,
        tangential_damping_n_s_per_m: 60.0,
    };

    /// Checks the fields; the error names the first offending one.
    pub fn validate(&self) -> Result<(), ParamError> {
        pos("contact.stiffness_n_per_m_pow", self.stiffness_n_per_m_pow)?;
        pos("contact.exponent", self.exponent)?;
        nonneg("contact.dissipation_s_per_m", self.dissipation_s_per_m)?;
        nonneg("contact.friction_coefficient", self.friction_coefficient)?;
        pos(
            "contact.tangential_stiffness_n_per_m",
            self.tangential_stiffness_n_per_m,
        )?;
        nonneg(
            "contact.tangential_damping_n_s_per_m",
            self.tangential_damping_n_s_per_m,
        )?;
        Ok(())
    }

    /// Hunt–Crossley normal force for penetration `depth_m > 0` growing at
    /// `depth_rate_m_s` (N, ≥ 0).
    #[inline]
    pub fn normal_force(&self, depth_m: f64, depth_rate_m_s: f64) -> f64 {
        // δ√δ is exact for the Hertz exponent and ~5× cheaper than powf.
        let power = if self.exponent == 1.5 {
            depth_m * depth_m.sqrt()
        } else {
            depth_m.powf(self.exponent)
        };
        let elastic = self.stiffness_n_per_m_pow * power;
        (elastic * (1.0 + self.dissipation_s_per_m * depth_rate_m_s)).max(0.0)
    }

    /// Elastic energy stored at penetration `depth_m`: `k δⁿ⁺¹ / (n + 1)` (J).
    pub fn normal_potential_j(&self, depth_m: f64) -> f64 {
        let n1 = self.exponent + 1.0;
        self.stiffness_n_per_m_pow * depth_m.max(0.0).powf(n1) / n1
    }

    /// Stick–slip friction. `anchor_m` is the spring elongation `s` along the
    /// tangent, `tangential_vel_m_s` the slip velocity of the contact point.
    /// Returns the tangential force and the (possibly re-set) elongation.
    #[inline]
    pub fn friction(
        &self,
        normal_n: f64,
        anchor_m: f64,
        tangential_vel_m_s: f64,
    ) -> FrictionResult {
        let (k, c) = (
            self.tangential_stiffness_n_per_m,
            self.tangential_damping_n_s_per_m,
        );
        let trial = -k * anchor_m - c * tangential_vel_m_s;
        let limit = self.friction_coefficient * normal_n;
        if trial.abs() <= limit {
            FrictionResult {
                force_n: trial,
                anchor_m,
                slipping: false,
            }
        } else {
            let force = limit.copysign(trial);
            FrictionResult {
                force_n: force,
                // Plastic slip moves the anchor only as far as the spring
                // itself leaves the cone: its elongation is clipped to
                // `|k s| ≤ μ f_n`, and a trial force that is outside only
                // because of the damper is clipped without moving the anchor.
                // (Re-set for the spring to carry the whole sliding force,
                // `s = −f/k`, every crossing of the cone by the damper term
                // alone moved the anchor by up to `c v_t / k`; how often that
                // happened depended on Δt, and a bouncing robot's trunk moved
                // by 2.7 cm over 1 s between 0.1 and 0.0125 ms steps;
                // `tests/convergence.rs`.)
                anchor_m: anchor_m.clamp(-limit / k, limit / k),
                slipping: true,
            }
        }
    }
}

impl Default for ContactParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Outcome of [`ContactParams::friction`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionResult {
    /// Tangential force along the contact tangent (N).
    pub force_n: f64,
    /// Anchor elongation after a possible re-set (m).
    pub anchor_m: f64,
    /// Whether the contact slipped.
    pub slipping: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_force_never_pulls_and_is_continuous_at_touchdown() {
        let c = ContactParams::DEFAULT;
        assert_eq!(c.normal_force(0.0, 5.0), 0.0);
        assert!(c.normal_force(1e-9, 5.0) < 1e-5);
        // Fast separation: damping would pull, the law clips to 0.
        assert_eq!(c.normal_force(1e-3, -10.0), 0.0);
        let f = c.normal_force(1e-3, 0.0);
        assert!((f - 3.0e7 * 1e-3_f64.powf(1.5)).abs() < 1e-9);
        // Potential is the integral of the elastic force.
        let (a, b) = (0.0, 2e-3);
        let n = 2000;
        let h = (b - a) / n as f64;
        let quad: f64 = (0..n)
            .map(|i| c.normal_force(a + (i as f64 + 0.5) * h, 0.0) * h)
            .sum();
        assert!((quad - c.normal_potential_j(b)).abs() < 1e-6 * quad);
    }

    #[test]
    fn friction_sticks_inside_the_cone_and_slides_on_it() {
        let c = ContactParams::DEFAULT;
        let r = c.friction(100.0, 1e-3, 0.0);
        assert!(!r.slipping);
        assert_eq!(r.force_n, -30.0);
        assert_eq!(r.anchor_m, 1e-3);
        let r = c.friction(100.0, 1e-2, 0.5);
        assert!(r.slipping);
        assert_eq!(r.force_n, -80.0);
        // The spring was beyond the cone: it is clipped onto it.
        assert!((r.anchor_m * c.tangential_stiffness_n_per_m - 80.0).abs() < 1e-9);
        // Only the damper term is beyond the cone: the force is clipped, the
        // anchor stays where the spring had it.
        let r = c.friction(100.0, 1e-3, 2.0);
        assert!(r.slipping);
        assert_eq!(r.force_n, -80.0);
        assert_eq!(r.anchor_m, 1e-3);
        let r = c.friction(0.0, 1e-3, 0.0);
        assert!(r.slipping && r.force_n == 0.0 && r.anchor_m == 0.0);
    }
}
