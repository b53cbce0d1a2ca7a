//! results.csv as an MCAP file, which Foxglove opens natively: one topic per component
//! (`/Plant`, `/MPC`, …), one JSON message per logged row at its simulated time, each with
//! a JSON schema naming the variables and their units, and run.json as the file's metadata.
//! Foxglove's Plot panel then plots any variable (`/Plant.base_z`), its Raw Messages panel
//! shows each row, and the timeline scrubs through the run.

use std::collections::BTreeMap;
use std::io::BufWriter;
use std::path::Path;

use serde_json::{Map, Number, Value};

use crate::error::ReportError;
use crate::record::Run;

/// What was written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct McapSummary {
    /// Topics, one per component.
    pub topics: Vec<String>,
    /// Messages over all topics.
    pub messages: u64,
}

/// Writes `run`'s results to `path` as MCAP (uncompressed chunks).
pub fn write_mcap(run: &Run, path: &Path) -> Result<McapSummary, ReportError> {
    let fail = |e: mcap::McapError| ReportError::Missing {
        path: path.to_path_buf(),
        what: format!("cannot write MCAP: {e}"),
    };
    // Columns per component, in results.csv order.
    let mut components: BTreeMap<&str, Vec<(usize, &str)>> = BTreeMap::new();
    for (c, name) in run.table.names.iter().enumerate().skip(1) {
        if let Some((component, variable)) = name.split_once('.') {
            components.entry(component).or_default().push((c, variable));
        }
    }
    let file = std::fs::File::create(path).map_err(|e| ReportError::io(path, e))?;
    let mut w = mcap::WriteOptions::new()
        .compression(None)
        .profile("")
        .create(BufWriter::new(file))
        .map_err(fail)?;
    let mut channels = Vec::new();
    for (component, vars) in &components {
        let mut properties = Map::new();
        properties.insert(
            "time".into(),
            serde_json::json!({"type": "number", "description": "simulated time (s)"}),
        );
        for (c, v) in vars {
            let unit = run.unit(&run.table.names[*c]);
            properties.insert(
                v.to_string(),
                serde_json::json!({"type": ["number", "null"], "description": if unit.is_empty() { "(1)".to_string() } else { format!("({unit})") }}),
            );
        }
        let schema =
            serde_json::json!({"type": "object", "title": component, "properties": properties});
        let schema_id = w
            .add_schema(component, "jsonschema", schema.to_string().as_bytes())
            .map_err(fail)?;
        let id = w
            .add_channel(
                schema_id,
                &format!("/{component}"),
                "json",
                &BTreeMap::new(),
            )
            .map_err(fail)?;
        channels.push((id, vars));
    }
    let t = run.table.time();
    let mut messages = 0u64;
    let mut data = Vec::new();
    for (row, &time) in t.iter().enumerate() {
        // Simulated time from 0, in nanoseconds: what Foxglove's timeline shows.
        let ns = (time.max(0.0) * 1e9).round() as u64;
        for (sequence, (id, vars)) in channels.iter().enumerate() {
            let mut m = Map::new();
            m.insert("time".into(), num(time));
            for (c, v) in vars.iter() {
                m.insert(v.to_string(), num(run.table.columns[*c][row]));
            }
            data.clear();
            serde_json::to_writer(&mut data, &Value::Object(m)).map_err(|e| {
                ReportError::Missing {
                    path: path.to_path_buf(),
                    what: e.to_string(),
                }
            })?;
            let header = mcap::records::MessageHeader {
                channel_id: *id,
                sequence: (row * channels.len() + sequence) as u32,
                log_time: ns,
                publish_time: ns,
            };
            w.write_to_known_channel(&header, &data).map_err(fail)?;
            messages += 1;
        }
    }
    let record = serde_json::to_string(&run.record).unwrap_or_default();
    w.write_metadata(&mcap::records::Metadata {
        name: "run.json".into(),
        metadata: BTreeMap::from([("run.json".to_string(), record)]),
    })
    .map_err(fail)?;
    w.finish().map_err(fail)?;
    Ok(McapSummary {
        topics: components.keys().map(|c| format!("/{c}")).collect(),
        messages,
    })
}

/// A JSON number; `null` for NaN and infinities, which JSON cannot hold.
fn num(v: f64) -> Value {
    Number::from_f64(v).map_or(Value::Null, Value::Number)
}
