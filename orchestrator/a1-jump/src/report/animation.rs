//! The animation of the planar robot over the stones: the frames are computed here from
//! results.csv with the one A1 geometry (`a1-model`), a small inline script plays them.
//!
//! The legs are drawn from the logged trunk pose and feet: hips by the model's kinematics,
//! knees by the two-link inverse kinematics with the A1's rearward knee, which is exact for
//! the planar leg, so the scenario need not log joint angles.

use std::fmt::Write as _;

use a1_model::kinematics::Poses;
use a1_model::{Leg, PlanarModel, QVec};
use nalgebra::Vector2;
use run_report::plot::esc;
use run_report::{Page, Run, Section};

/// Frames per second of the animation's data (the page interpolates nothing: 50 Hz is
/// smooth at real speed and keeps the page small).
const FPS: f64 = 50.0;
/// Force arrows: metres drawn per newton.
const ARROW_M_PER_N: f64 = 1.0e-3;

/// One drawn instant (world coordinates, m).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Simulated time (s).
    pub t: f64,
    /// Trunk origin x (what the test reads back from the page).
    pub base_x: f64,
    /// Trunk box corners.
    pub trunk: [Vector2<f64>; 4],
    /// Per leg `[front, rear]`: hip, knee, foot centre.
    pub legs: [[Vector2<f64>; 3]; 2],
    /// Per leg: the contact force's arrow tip (tail at the foot's sole).
    pub force_tip: [Vector2<f64>; 2],
    /// Per leg: in contact.
    pub contact: [bool; 2],
}

/// The frames of a run, at [`FPS`]; `None` when the trunk pose or the feet are not logged.
/// Also names the force columns used.
pub fn robot_frames(run: &Run) -> Option<(Vec<Frame>, String)> {
    let tab = &run.table;
    let col = |n: &str| tab.column(n);
    let (x, z, pitch) = (
        col("Plant.base_x")?,
        col("Plant.base_z")?,
        col("Plant.base_pitch")?,
    );
    let feet = [
        [col("Plant.foot_front_x")?, col("Plant.foot_front_z")?],
        [col("Plant.foot_rear_x")?, col("Plant.foot_rear_z")?],
    ];
    let (force, source) = match (col("Plant.force_front_x"), col("Plant.force_front_z")) {
        (Some(_), Some(_)) => ("Plant.force_", "the plant's contact forces"),
        _ => (
            "MPC.f_",
            "the MPC's commanded forces (the plant's are not logged)",
        ),
    };
    let forces =
        ["front", "rear"].map(|l| [col(&format!("{force}{l}_x")), col(&format!("{force}{l}_z"))]);
    let contact = ["front", "rear"].map(|l| col(&format!("Plant.contact_{l}")));
    let model = PlanarModel::nominal();
    let g = &model.geometry;
    let (l1, l2) = (g.knee_in_thigh_m.norm(), g.foot_in_calf_m.norm());
    let half = g.trunk_half_extents_m;
    let t = tab.time();
    let mut frames = Vec::new();
    let mut next = f64::NEG_INFINITY;
    for i in 0..t.len() {
        let last = i + 1 == t.len();
        if t[i] + 1e-9 < next && !last {
            continue;
        }
        next = t[i] + 1.0 / FPS;
        if ![x[i], z[i], pitch[i]].iter().all(|v| v.is_finite()) {
            continue;
        }
        let mut q = QVec::zeros();
        q[0] = x[i];
        q[1] = z[i];
        q[2] = pitch[i];
        let poses = Poses::new(&model, &q);
        let (c, s) = (pitch[i].cos(), pitch[i].sin());
        // Positive pitch tips the trunk's x axis down (nose down).
        let body = |bx: f64, bz: f64| Vector2::new(x[i] + c * bx + s * bz, z[i] - s * bx + c * bz);
        let trunk = [
            body(half.x, half.y),
            body(half.x, -half.y),
            body(-half.x, -half.y),
            body(-half.x, half.y),
        ];
        let mut legs = [[Vector2::zeros(); 3]; 2];
        let mut tips = [Vector2::zeros(); 2];
        let mut touching = [false; 2];
        for leg in Leg::ALL {
            let l = leg.index();
            let hip = poses.hip(leg);
            let foot = Vector2::new(feet[l][0][i], feet[l][1][i]);
            legs[l] = [hip, knee(hip, foot, l1, l2), foot];
            let sole = foot - Vector2::new(0.0, g.foot_radius_m);
            let f = match forces[l] {
                [Some(fx), Some(fz)] => Vector2::new(fx[i], fz[i]),
                _ => Vector2::zeros(),
            };
            let f = if f.iter().all(|v| v.is_finite()) {
                f
            } else {
                Vector2::zeros()
            };
            tips[l] = sole + f * ARROW_M_PER_N;
            touching[l] = contact[l].is_some_and(|c| c[i] > 0.5);
        }
        // A diverged run's NaN would not survive the page's JSON: such instants are skipped.
        let drawn = trunk.iter().chain(legs.iter().flatten()).chain(tips.iter());
        if !drawn.flat_map(|p| p.iter()).all(|v| v.is_finite()) {
            continue;
        }
        frames.push(Frame {
            t: t[i],
            base_x: x[i],
            trunk,
            legs,
            force_tip: tips,
            contact: touching,
        });
    }
    Some((frames, source.to_string()))
}

/// The knee of a two-link leg from hip to foot, on the rear side of the hip–foot line (the
/// A1's knees bend rearward); an out-of-reach foot gets the straight leg towards it.
fn knee(hip: Vector2<f64>, foot: Vector2<f64>, l1: f64, l2: f64) -> Vector2<f64> {
    let d_vec = foot - hip;
    let d = d_vec.norm().clamp(1e-9, l1 + l2);
    let u = d_vec / d_vec.norm().max(1e-9);
    let a = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
    let h = (l1 * l1 - a * a).max(0.0).sqrt();
    // For a leg pointing down (u = (0, -1)) this normal is (-1, 0): rearward.
    let n = Vector2::new(u.y, -u.x);
    hip + u * a + n * h
}

/// A stone for drawing: x of its rear face, length, top z.
type StoneBox = (f64, f64, f64);

fn plant_stones(run: &Run) -> Vec<StoneBox> {
    let n = run.parameter("Plant", "stone_count").unwrap_or(0.0) as usize;
    (0..n)
        .filter_map(|i| {
            Some((
                run.parameter("Plant", &format!("stone[{i}].x"))?,
                run.parameter("Plant", &format!("stone[{i}].length"))?,
                run.parameter("Plant", &format!("stone[{i}].height"))
                    .unwrap_or(0.0),
            ))
        })
        .collect()
}

/// The stones in the controller's map (x extents; it plans for level stones at z = 0).
fn known_stones(run: &Run) -> Vec<(f64, f64)> {
    let n = run
        .parameter("Tracker", "stone_count")
        .map_or(usize::MAX, |n| n as usize);
    (0..n.min(64))
        .map_while(|i| {
            let x = run.parameter("Tracker", &format!("stone[{i}].x"))?;
            let len = run.parameter("Tracker", &format!("stone[{i}].length"))?;
            Some((x, len))
        })
        .filter(|(_, len)| *len > 0.0)
        .collect()
}

/// The animation section.
pub fn add(run: &Run, page: &mut Page) {
    let mut sec = Section::new("animation", "Animation");
    let Some((frames, force_source)) = robot_frames(run) else {
        sec.html.push_str(
            r#"<p class="note">No animation: the trunk pose (Plant.base_x, base_z, base_pitch) or the feet (Plant.foot_*) are not logged.</p>"#,
        );
        page.sections.push(sec);
        return;
    };
    let stones = plant_stones(run);
    let known = known_stones(run);
    let floor = run.parameter("Plant", "floor_z").unwrap_or(-1.0);
    let mut scene = String::new();
    for (k, (x, len, top)) in stones.iter().enumerate() {
        let _ = write!(
            scene,
            r#"<rect class="stone" x="{x:.4}" y="{:.4}" width="{len:.4}" height="{:.4}"><title>plant stone {k}: x {x:.3} m, length {len:.3} m, top {top:.3} m</title></rect>"#,
            -top,
            top - floor
        );
    }
    for (k, (x, len)) in known.iter().enumerate() {
        // Shown where the controller's picture is wrong: no plant stone with this extent
        // whose top is level with the plan.
        let matches = stones.iter().any(|(px, pl, pt)| {
            (px - x).abs() < 1e-3 && (pl - len).abs() < 1e-3 && pt.abs() < 1e-3
        });
        if !matches {
            let _ = write!(
                scene,
                r#"<rect class="known-stone" x="{x:.4}" y="0" width="{len:.4}" height="0.04"><title>the controller's stone {k}: x {x:.3} m, length {len:.3} m, planned level (top 0 m)</title></rect>"#
            );
        }
    }
    let mut data = String::from("{\"t\":[");
    for (i, f) in frames.iter().enumerate() {
        let _ = write!(data, "{}{:.3}", if i > 0 { "," } else { "" }, f.t);
    }
    data.push_str("],\"x\":[");
    for (i, f) in frames.iter().enumerate() {
        let _ = write!(data, "{}{:.4}", if i > 0 { "," } else { "" }, f.base_x);
    }
    data.push_str("],\"p\":[");
    for (i, f) in frames.iter().enumerate() {
        if i > 0 {
            data.push(',');
        }
        data.push('[');
        let pts = f
            .trunk
            .iter()
            .chain(f.legs.iter().flatten())
            .chain(f.force_tip.iter());
        for (k, p) in pts.enumerate() {
            let _ = write!(
                data,
                "{}{:.4},{:.4}",
                if k > 0 { "," } else { "" },
                p.x,
                -p.y
            );
        }
        let _ = write!(
            data,
            ",{},{}]",
            u8::from(f.contact[0]),
            u8::from(f.contact[1])
        );
    }
    data.push_str("]}");
    let end = frames.last().map_or(0.0, |f| f.t);
    let _ = write!(
        sec.html,
        r##"<p>The robot as the plant logged it (trunk box, legs, feet), on the stones as the plant has them (grey, true heights){}. Arrows: {}, 1 mm per N. Stone-to-stone gaps fall to the floor at {floor} m.</p>
<div id="anim-controls"><button id="anim-play" type="button">play</button>
<input id="anim-slider" type="range" min="0" max="{}" value="0" step="1" style="width:50%">
<label>speed <select id="anim-speed"><option value="1">1×</option><option value="0.5">0.5×</option><option value="0.25" selected>0.25×</option><option value="0.1">0.1×</option></select></label>
<span id="anim-time">t = 0.000 s</span> of {end:.3} s</div>
<svg xmlns="http://www.w3.org/2000/svg" id="anim-scene" class="scene" viewBox="-1.3 -0.55 2.6 0.95" width="1040" height="380" data-frames="{}"><style>.stone{{fill:#bbb;stroke:#666;stroke-width:.004}}.known-stone{{fill:none;stroke:#c0f;stroke-width:.006;stroke-dasharray:.02 .012}}.trunk{{fill:#345;fill-opacity:.85;stroke:#123;stroke-width:.006}}.leg{{fill:none;stroke:#222;stroke-width:.014;stroke-linejoin:round}}.foot{{fill:#777}}.foot.on{{fill:#2a2}}.force{{stroke:#d60;stroke-width:.008}}.floor{{stroke:#999;stroke-width:.004}}</style><defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="4" markerHeight="4" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" fill="#d60"/></marker></defs>
<line class="floor" x1="-100" x2="100" y1="{:.3}" y2="{:.3}"/>{scene}
<g id="robot" data-x="{:.4}" data-frame="0"><polygon id="robot-trunk" class="trunk" points=""/><polyline id="leg-front" class="leg" points=""/><polyline id="leg-rear" class="leg" points=""/><circle id="foot-front" class="foot" r="0.02"/><circle id="foot-rear" class="foot" r="0.02"/><line id="force-front" class="force" marker-end="url(#arrow)"/><line id="force-rear" class="force" marker-end="url(#arrow)"/></g></svg>
<script id="anim-data" type="application/json">{data}</script>"##,
        if known.is_empty() {
            String::new()
        } else {
            ", and in dashed violet the stones as the controller knows them where they differ (it plans level stones)".into()
        },
        esc(&force_source),
        frames.len().saturating_sub(1),
        frames.len(),
        -floor,
        -floor,
        frames.first().map_or(0.0, |f| f.base_x),
    );
    page.sections.push(sec);
    page.scripts.push(ANIMATION_JS.to_string());
}

/// Plays the frames: a timer on the wall clock (`Date.now`, which headless browsers' virtual
/// time also advances), the camera following the trunk. `#play` in the URL starts it.
const ANIMATION_JS: &str = r#"(function(){
var D=JSON.parse(document.getElementById('anim-data').textContent);
var svg=document.getElementById('anim-scene'),robot=document.getElementById('robot');
var trunk=document.getElementById('robot-trunk'),slider=document.getElementById('anim-slider');
var btn=document.getElementById('anim-play'),speed=document.getElementById('anim-speed'),label=document.getElementById('anim-time');
var legs=[document.getElementById('leg-front'),document.getElementById('leg-rear')];
var feet=[document.getElementById('foot-front'),document.getElementById('foot-rear')];
var arrows=[document.getElementById('force-front'),document.getElementById('force-rear')];
var n=D.t.length,cur=0,timer=null,t0=0,sim0=0;
function pt(p,k){return p[2*k]+','+p[2*k+1];}
function show(i){cur=Math.max(0,Math.min(n-1,i));var p=D.p[cur];
  trunk.setAttribute('points',[0,1,2,3].map(function(k){return pt(p,k);}).join(' '));
  for(var l=0;l<2;l++){var b=4+3*l;legs[l].setAttribute('points',pt(p,b)+' '+pt(p,b+1)+' '+pt(p,b+2));
    feet[l].setAttribute('cx',p[2*(b+2)]);feet[l].setAttribute('cy',p[2*(b+2)+1]);
    feet[l].setAttribute('class','foot'+(p[20+l]?' on':''));
    var fx=p[2*(b+2)],fy=p[2*(b+2)+1]+0.02,tx=p[2*(10+l)],ty=p[2*(10+l)+1];
    arrows[l].setAttribute('x1',fx);arrows[l].setAttribute('y1',fy);arrows[l].setAttribute('x2',tx);arrows[l].setAttribute('y2',ty);
    arrows[l].style.display=(Math.abs(tx-fx)+Math.abs(ty-fy)>0.005)?'':'none';}
  svg.setAttribute('viewBox',(D.x[cur]-1.3)+' -0.55 2.6 0.95');
  robot.setAttribute('data-x',D.x[cur]);robot.setAttribute('data-frame',cur);
  slider.value=cur;label.textContent='t = '+D.t[cur].toFixed(3)+' s';}
function find(t){var lo=0,hi=n-1;while(hi-lo>1){var m=(lo+hi)>>1;if(D.t[m]<=t)lo=m;else hi=m;}return D.t[hi]<=t?hi:lo;}
function tick(){var t=sim0+(Date.now()-t0)/1000*(+speed.value);var i=find(t);show(i);if(i>=n-1)stop();}
function play(){if(cur>=n-1)cur=0;t0=Date.now();sim0=D.t[cur];timer=setInterval(tick,20);btn.textContent='pause';}
function stop(){if(timer)clearInterval(timer);timer=null;btn.textContent='play';}
btn.addEventListener('click',function(){if(timer)stop();else play();});
slider.addEventListener('input',function(){stop();show(+slider.value);});
speed.addEventListener('change',function(){if(timer){stop();play();}});
show(0);
if(location.hash.indexOf('play')>=0){speed.value='1';play();}
})();"#;

/// Frames per second of the animated SVG (README): a quarter of the page's, to keep the
/// file small; the motion is still readable at real speed.
const SMIL_FPS: f64 = 25.0;
/// Seconds shown after the last landing (the robot settling), so the loop is mostly jumps.
const SMIL_TAIL_S: f64 = 1.0;

/// A standalone animated SVG (SMIL, no script, so it plays in a README on GitHub) of the
/// robot over the stones at real speed, looping; `None` without the trunk pose and feet.
pub fn animated_svg(run: &Run, last_landing_s: Option<f64>) -> Option<String> {
    let (frames, _) = robot_frames(run)?;
    let end = last_landing_s.map_or(f64::INFINITY, |t| t + SMIL_TAIL_S);
    let mut picked: Vec<&Frame> = Vec::new();
    let mut next = f64::NEG_INFINITY;
    for f in frames.iter().filter(|f| f.t <= end) {
        if f.t + 1e-9 >= next {
            picked.push(f);
            next = f.t + 1.0 / SMIL_FPS;
        }
    }
    let first = picked.first()?;
    let dur = picked.last().map_or(1.0, |l| l.t - first.t).max(0.1) + 1.0 / SMIL_FPS;
    let stones = plant_stones(run);
    let floor = run.parameter("Plant", "floor_z").unwrap_or(-1.0);
    let pts = |ps: &[Vector2<f64>]| {
        ps.iter()
            .map(|p| format!("{:.3},{:.3}", p.x, -p.y))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let values =
        |f: &dyn Fn(&Frame) -> String| picked.iter().map(|p| f(p)).collect::<Vec<_>>().join(";");
    let anim = |attr: &str, v: String| {
        format!(
            r#"<animate attributeName="{attr}" dur="{dur:.3}s" repeatCount="indefinite" calcMode="discrete" values="{v}"/>"#
        )
    };
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="-1.3 -0.55 2.6 0.95" width="780" height="285"><title>A1 jumping, Case I (real speed)</title><rect x="-1.3" y="-0.55" width="2.6" height="0.95" fill="#fff"/><g>"##
    );
    // The camera follows the trunk: the whole world moves by −x.
    let _ = write!(
        s,
        r#"<animateTransform attributeName="transform" type="translate" dur="{dur:.3}s" repeatCount="indefinite" calcMode="discrete" values="{}"/>"#,
        values(&|f| format!("{:.3} 0", -f.base_x))
    );
    let _ = write!(
        s,
        r##"<line x1="-100" x2="100" y1="{:.3}" y2="{:.3}" stroke="#999" stroke-width="0.004"/>"##,
        -floor, -floor
    );
    for (x, len, top) in &stones {
        let _ = write!(
            s,
            r##"<rect x="{x:.4}" y="{:.4}" width="{len:.4}" height="{:.4}" fill="#bbb" stroke="#666" stroke-width="0.004"/>"##,
            -top,
            top - floor
        );
    }
    let _ = write!(
        s,
        r##"<polygon fill="#345" stroke="#123" stroke-width="0.006">{}</polygon>"##,
        anim("points", values(&|f| pts(&f.trunk)))
    );
    for l in 0..2 {
        let _ = write!(
            s,
            r##"<polyline fill="none" stroke="#222" stroke-width="0.014" stroke-linejoin="round">{}</polyline>"##,
            anim("points", values(&|f| pts(&f.legs[l])))
        );
        let _ = write!(
            s,
            r##"<circle r="0.02" fill="#2a2">{}{}{}</circle>"##,
            anim("cx", values(&|f| format!("{:.3}", f.legs[l][2].x))),
            anim("cy", values(&|f| format!("{:.3}", -f.legs[l][2].y))),
            anim(
                "fill",
                values(&|f| if f.contact[l] {
                    "#2a2".into()
                } else {
                    "#777".into()
                })
            )
        );
    }
    s.push_str("</g></svg>\n");
    Some(s)
}
