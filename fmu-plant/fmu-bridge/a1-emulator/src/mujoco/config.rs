//! A scenario's Plant parameters as a [`Plant3dConfig`]: A1Plant3D's parameter names (every
//! A1Plant parameter a scenario sets for the course and the start has the same name there),
//! applied over A1Plant3D's defaults ([`Plant3dConfig::default`]). A name A1Plant3D does not
//! have is an error that names it, never silently dropped.

use anyhow::{bail, Context, Result};
use fmi_master::Literal;
use fmu_plant_3d::{Integrator, Plant3dConfig, Stone};

fn real(name: &str, v: &Literal) -> Result<f64> {
    match v {
        Literal::Float(x) => Ok(*x),
        Literal::Int(i) => Ok(*i as f64),
        Literal::Text(t) => t
            .parse()
            .with_context(|| format!("Plant parameter {name} = {t:?} is not a number")),
        Literal::Bool(b) => bail!("Plant parameter {name} = {b} must be a number"),
    }
}

fn boolean(name: &str, v: &Literal) -> Result<bool> {
    match v {
        Literal::Bool(b) => Ok(*b),
        // From the command line (`--set`), as the importer reads a Boolean.
        Literal::Text(t) if t == "true" || t == "1" => Ok(true),
        Literal::Text(t) if t == "false" || t == "0" => Ok(false),
        other => bail!("Plant parameter {name} = {other} must be true or false"),
    }
}

/// `stone[i].field` → `(i, field)`.
fn stone_field(name: &str) -> Option<(usize, &str)> {
    let rest = name.strip_prefix("stone[")?;
    let (i, field) = rest.split_once("].")?;
    Some((i.parse().ok()?, field))
}

/// The configuration the scenario's Plant `parameters` describe.
pub(crate) fn plant_config(parameters: &[(String, Literal)]) -> Result<Plant3dConfig> {
    let mut c = Plant3dConfig::default();
    let mut count: Option<usize> = None;
    // Stones by index; the default course is used only if the scenario gives none.
    let mut stones: Vec<[Option<f64>; 3]> = Vec::new();
    let mut on_first_stone = true;
    let mut init_x = 0.0;
    for (name, v) in parameters {
        let name = name.as_str();
        if let Some((i, field)) = stone_field(name) {
            let k = match field {
                "x" => 0,
                "length" => 1,
                "height" => 2,
                _ => bail!("Plant parameter {name}: a stone has x, length and height"),
            };
            if stones.len() <= i {
                stones.resize(i + 1, [None; 3]);
            }
            stones[i][k] = Some(real(name, v)?);
            continue;
        }
        let mut init_q = |k: usize| -> Result<()> {
            c.initial.joint_angles_rad[k] = real(name, v)?;
            Ok(())
        };
        match name {
            "stone_count" => {
                let n = real(name, v)?;
                if !(n >= 1.0 && n.fract() == 0.0) {
                    bail!("Plant parameter stone_count = {n} must be a whole number >= 1");
                }
                count = Some(n as usize);
            }
            "init_q_front_hip" => init_q(0)?,
            "init_q_front_knee" => init_q(1)?,
            "init_q_rear_hip" => init_q(2)?,
            "init_q_rear_knee" => init_q(3)?,
            "stone_width" => c.stone_width_m = real(name, v)?,
            "floor_z" => c.floor_z_m = real(name, v)?,
            "friction_mu" => c.friction_mu = real(name, v)?,
            "payload_mass" => c.payload.mass_kg = real(name, v)?,
            "payload_x" => c.payload.position_m[0] = real(name, v)?,
            "payload_z" => c.payload.position_m[1] = real(name, v)?,
            "trunk_com_offset_x" => c.trunk_com_offset_m[0] = real(name, v)?,
            "trunk_com_offset_y" => c.trunk_com_offset_m[1] = real(name, v)?,
            "joint_damping" => c.joint_damping_n_m_s_per_rad = real(name, v)?,
            "joint_armature" => c.joint_armature_kg_m2 = real(name, v)?,
            "joint_frictionloss" => c.joint_frictionloss_n_m = real(name, v)?,
            "init_pitch" => c.initial.pitch_rad = real(name, v)?,
            "init_yaw" => c.initial.yaw_rad = real(name, v)?,
            "init_on_first_stone" => on_first_stone = boolean(name, v)?,
            "init_x" => init_x = real(name, v)?,
            "init_y" => c.initial.y_m = real(name, v)?,
            "init_foot_clearance" => c.initial.foot_clearance_m = real(name, v)?,
            "internal_step" => c.internal_step_s = real(name, v)?,
            "integrator" => {
                let Literal::Text(t) = v else {
                    bail!("Plant parameter integrator = {v} must be a MuJoCo integrator's name");
                };
                c.integrator = Integrator::from_name(t).with_context(|| {
                    let names: Vec<&str> = Integrator::ALL.iter().map(|(_, n)| *n).collect();
                    format!(
                        "Plant parameter integrator = {t:?} is not one of {}",
                        names.join(", ")
                    )
                })?;
            }
            other => bail!(
                "Plant parameter {other}: the 3D physics (A1Plant3D's parameters) has no such \
                 parameter"
            ),
        }
    }
    c.initial.x_m = (!on_first_stone).then_some(init_x);
    if let Some(n) = count {
        if stones.len() > n {
            bail!(
                "Plant parameters give stone[{}] but stone_count = {n}",
                stones.len() - 1
            );
        }
        c.stones = (0..n)
            .map(|i| {
                let s = stones.get(i).copied().unwrap_or([None; 3]);
                let get = |k: usize, f: &str| {
                    s[k].with_context(|| format!("Plant parameters give no stone[{i}].{f}"))
                };
                Ok(Stone::new(
                    get(0, "x")?,
                    get(1, "length")?,
                    get(2, "height")?,
                ))
            })
            .collect::<Result<_>>()?;
    } else if !stones.is_empty() {
        bail!("Plant parameters give stones but no stone_count");
    }
    c.validate()
        .map_err(|e| anyhow::anyhow!("the scenario's Plant parameters: {e}"))?;
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(name: &str, v: Literal) -> (String, Literal) {
        (name.to_string(), v)
    }

    #[test]
    fn a_course_and_a_start_become_the_3d_plants_configuration() {
        let c = plant_config(&[
            p("stone_count", Literal::Int(2)),
            p("stone[0].x", Literal::Float(-0.5)),
            p("stone[0].length", Literal::Float(1.0)),
            p("stone[0].height", Literal::Float(0.0)),
            p("stone[1].x", Literal::Float(0.9)),
            p("stone[1].length", Literal::Float(0.5)),
            p("stone[1].height", Literal::Float(0.1)),
            p("init_on_first_stone", Literal::Bool(false)),
            p("init_x", Literal::Float(0.0)),
            p("init_pitch", Literal::Float(-0.137)),
        ])
        .unwrap();
        assert_eq!(
            c.stones,
            vec![Stone::new(-0.5, 1.0, 0.0), Stone::new(0.9, 0.5, 0.1)]
        );
        assert_eq!(c.initial.x_m, Some(0.0));
        assert_eq!(c.initial.pitch_rad, -0.137);
        // Everything else is A1Plant3D's default.
        let d = Plant3dConfig::default();
        assert_eq!(c.friction_mu, d.friction_mu);
        assert_eq!(c.internal_step_s, d.internal_step_s);
        assert_eq!(c.joint_damping_n_m_s_per_rad, d.joint_damping_n_m_s_per_rad);
        // No parameters: the default plant itself.
        assert_eq!(plant_config(&[]).unwrap(), d);
    }

    #[test]
    fn errors_name_the_parameter() {
        let e = plant_config(&[p("contact_stiffness", Literal::Float(1.0))]).unwrap_err();
        assert!(format!("{e}").contains("contact_stiffness"), "{e}");
        let e = plant_config(&[
            p("stone_count", Literal::Int(2)),
            p("stone[0].x", Literal::Float(-0.5)),
            p("stone[0].length", Literal::Float(1.0)),
            p("stone[0].height", Literal::Float(0.0)),
        ])
        .unwrap_err();
        assert!(format!("{e}").contains("stone[1].x"), "{e}");
        let e = plant_config(&[p("init_x", Literal::Bool(true))]).unwrap_err();
        assert!(format!("{e}").contains("init_x"), "{e}");
        let e = plant_config(&[p("integrator", Literal::Text("Verlet".into()))]).unwrap_err();
        assert!(format!("{e:#}").contains("Verlet"), "{e:#}");
    }
}
