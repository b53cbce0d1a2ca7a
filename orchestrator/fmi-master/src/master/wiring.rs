//! Building the data-flow graph of a bound system: one read per connection source and
//! observed variable (each with its slot), one input per connection, and each read's
//! direct dependencies on connected inputs from the FMU's ModelStructure.

use std::collections::HashMap;

use super::graph::{Graph, Input, Read, Source};
use super::slots::Slots;
use super::{Kind, SlotRef};
use crate::bind::{input_dependencies, Bound, VarInfo};

/// The data-flow graph of a bound system with `observed` extra reads, and the slots they
/// use; shared by the master and `validate`.
pub(crate) struct Wiring {
    pub(crate) graph: Graph,
    pub(crate) observed: Vec<SlotRef>,
    /// For each line: (connection, read).
    pub(crate) lines: Vec<(usize, usize)>,
    pub(crate) slots: Slots,
}

pub(crate) fn wire(bound: &Bound, observed: &[(usize, VarInfo)]) -> Wiring {
    let mut graph = Graph {
        comp_names: bound.components.iter().map(|c| c.name.clone()).collect(),
        conn_labels: bound.connections.iter().map(|c| c.label.clone()).collect(),
        ..Graph::default()
    };
    let mut slots = Slots::default();
    let mut read_of: HashMap<(usize, u32, Kind), usize> = HashMap::new();
    let mut read = |graph: &mut Graph, slots: &mut Slots, comp: usize, v: &VarInfo| -> usize {
        let kind = Kind::of(v.ty);
        *read_of.entry((comp, v.vr, kind)).or_insert_with(|| {
            graph.reads.push(Read {
                comp,
                vr: v.vr,
                kind,
                slot: slots.alloc(kind),
                name: v.name.clone(),
                deps_step: Vec::new(),
                deps_init: Vec::new(),
            });
            graph.reads.len() - 1
        })
    };
    let mut lines = Vec::new();
    // (component, variable index) of each connected input → input id.
    let mut input_of: HashMap<(usize, usize), usize> = HashMap::new();
    for (ci, c) in bound.connections.iter().enumerate() {
        let r = read(&mut graph, &mut slots, c.from.0, &c.from.1);
        let source = match c.latency {
            None => Source::Direct { read: r },
            Some(_) => {
                lines.push((ci, r));
                Source::Line {
                    line: lines.len() - 1,
                }
            }
        };
        input_of.insert((c.to.0, c.to.1.index), graph.inputs.len());
        graph.inputs.push(Input {
            comp: c.to.0,
            vr: c.to.1.vr,
            kind: Kind::of(c.to.1.ty),
            name: c.to.1.name.clone(),
            source,
            conn: ci,
        });
    }
    let observed: Vec<SlotRef> = observed
        .iter()
        .map(|(comp, v)| {
            let r = read(&mut graph, &mut slots, *comp, v);
            SlotRef {
                kind: graph.reads[r].kind,
                index: graph.reads[r].slot,
            }
        })
        .collect();
    // Dependencies, once every read exists.
    for r in &mut graph.reads {
        let md = &bound.components[r.comp].description;
        let index = md
            .model_variables
            .iter()
            .find(|v| v.value_reference == r.vr && Kind::of(v.var_type) == r.kind)
            .map(|v| v.index)
            .unwrap_or(0);
        let to_inputs = |deps: Vec<usize>| -> Vec<usize> {
            deps.into_iter()
                .filter_map(|d| input_of.get(&(r.comp, d)).copied())
                .collect()
        };
        r.deps_step = to_inputs(input_dependencies(md, index, false));
        r.deps_init = to_inputs(input_dependencies(md, index, true));
    }
    Wiring {
        graph,
        observed,
        lines,
        slots,
    }
}
