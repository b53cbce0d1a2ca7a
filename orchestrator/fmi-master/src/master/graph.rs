//! The variable-level data-flow graph of a system, and the per-tick evaluation plans
//! compiled from it.
//!
//! Nodes are the variables the master reads (connection sources and logged variables, each
//! with its own slot) and the inputs it sets (connection destinations). Edges: an input
//! waits for its source to be read (unless the connection is buffered: a latency or a unit
//! delay, whose value is known before the tick starts), and a read waits for the inputs of
//! its own component it depends on directly (ModelStructure). Component-level cycles such as
//! plant → controller → plant are not loops: the plant's outputs depend on its state, not on
//! its torque inputs. Only a cycle of direct feedthrough is an algebraic loop.
//!
//! A plan, for one set of due components, alternates two phases until nothing is left:
//! set every input whose source value is known, then read every output whose inputs are all
//! set, batching each phase per component and type into one fmi2Set*/fmi2Get* call.
//! Components that are not due are not touched: their outputs are the values read at their
//! last tick (zero-order hold), and their inputs are set at their next tick.

use super::error::LoopError;
use super::Kind;

/// Where a connected input's value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Source {
    /// The source's slot, read earlier in the same tick (or held).
    Direct { read: usize },
    /// A delay line whose value was fixed before this tick.
    Line { line: usize },
}

#[derive(Clone, Debug)]
pub(crate) struct Read {
    pub(crate) comp: usize,
    pub(crate) vr: u32,
    pub(crate) kind: Kind,
    pub(crate) slot: usize,
    pub(crate) name: String,
    /// Connected inputs (ids) this variable depends on directly, in step mode.
    pub(crate) deps_step: Vec<usize>,
    /// ... and during initialization (InitialUnknowns).
    pub(crate) deps_init: Vec<usize>,
}

#[derive(Clone, Debug)]
pub(crate) struct Input {
    pub(crate) comp: usize,
    pub(crate) vr: u32,
    pub(crate) kind: Kind,
    pub(crate) name: String,
    pub(crate) source: Source,
    /// Index into the master's connections.
    pub(crate) conn: usize,
}

#[derive(Clone, Debug, Default)]
pub(crate) struct Graph {
    pub(crate) comp_names: Vec<String>,
    pub(crate) reads: Vec<Read>,
    pub(crate) inputs: Vec<Input>,
    /// Labels of the connections, `A.y -> B.u`.
    pub(crate) conn_labels: Vec<String>,
}

#[derive(Clone, Debug)]
pub(crate) struct GetBatch {
    pub(crate) comp: usize,
    pub(crate) kind: Kind,
    pub(crate) vrs: Vec<u32>,
    pub(crate) reads: Vec<usize>,
}

#[derive(Clone, Debug)]
pub(crate) struct SetBatch {
    pub(crate) comp: usize,
    pub(crate) kind: Kind,
    pub(crate) vrs: Vec<u32>,
    pub(crate) inputs: Vec<usize>,
}

#[derive(Clone, Debug)]
pub(crate) enum Op {
    Get(GetBatch),
    Set(SetBatch),
}

/// The evaluation of one tick with a given set of due components.
#[derive(Clone, Debug, Default)]
pub(crate) struct Plan {
    pub(crate) ops: Vec<Op>,
}

/// Which dependencies a plan follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mode {
    Step,
    Init,
}

const KINDS: [Kind; 4] = [Kind::Real, Kind::Int, Kind::Bool, Kind::Str];

impl Graph {
    /// The plan for the components with `due[c]` set.
    pub(crate) fn compile(&self, due: &[bool], mode: Mode) -> Result<Plan, LoopError> {
        let ncomp = self.comp_names.len();
        let mut read_done: Vec<bool> = self.reads.iter().map(|r| !due[r.comp]).collect();
        // Buffered inputs are known at once in step mode; during initialization they are not
        // set at all (the destination starts from its start value), which is what lets a
        // delay break a loop there too.
        let mut input_done: Vec<bool> = self
            .inputs
            .iter()
            .map(|i| {
                !due[i.comp] || (mode == Mode::Init && matches!(i.source, Source::Line { .. }))
            })
            .collect();
        let mut ops = Vec::new();
        loop {
            let mut progress = false;
            // Set phase: one batch per component and type.
            for comp in 0..ncomp {
                for kind in KINDS {
                    let mut batch = SetBatch {
                        comp,
                        kind,
                        vrs: Vec::new(),
                        inputs: Vec::new(),
                    };
                    for (id, input) in self.inputs.iter().enumerate() {
                        if input_done[id] || input.comp != comp || input.kind != kind {
                            continue;
                        }
                        let ready = match input.source {
                            Source::Direct { read } => read_done[read],
                            Source::Line { .. } => true,
                        };
                        if ready {
                            batch.vrs.push(input.vr);
                            batch.inputs.push(id);
                        }
                    }
                    if !batch.inputs.is_empty() {
                        for &id in &batch.inputs {
                            input_done[id] = true;
                        }
                        ops.push(Op::Set(batch));
                        progress = true;
                    }
                }
            }
            // Get phase.
            for comp in 0..ncomp {
                for kind in KINDS {
                    let mut batch = GetBatch {
                        comp,
                        kind,
                        vrs: Vec::new(),
                        reads: Vec::new(),
                    };
                    for (id, read) in self.reads.iter().enumerate() {
                        if read_done[id] || read.comp != comp || read.kind != kind {
                            continue;
                        }
                        let deps = match mode {
                            Mode::Step => &read.deps_step,
                            Mode::Init => &read.deps_init,
                        };
                        if deps.iter().all(|&i| input_done[i]) {
                            batch.vrs.push(read.vr);
                            batch.reads.push(id);
                        }
                    }
                    if !batch.reads.is_empty() {
                        for &id in &batch.reads {
                            read_done[id] = true;
                        }
                        ops.push(Op::Get(batch));
                        progress = true;
                    }
                }
            }
            if !progress {
                break;
            }
        }
        if read_done.iter().all(|&d| d) && input_done.iter().all(|&d| d) {
            Ok(Plan { ops })
        } else {
            Err(self.find_loop(&read_done, &input_done, mode))
        }
    }

    /// Follows what is still waiting until a node repeats: that is the loop.
    fn find_loop(&self, read_done: &[bool], input_done: &[bool], mode: Mode) -> LoopError {
        #[derive(Clone, Copy, PartialEq, Eq, Debug)]
        enum Node {
            Read(usize),
            Input(usize),
        }
        let next = |n: Node| -> Option<Node> {
            match n {
                Node::Input(i) => match self.inputs[i].source {
                    Source::Direct { read } if !read_done[read] => Some(Node::Read(read)),
                    _ => None,
                },
                Node::Read(r) => {
                    let deps = match mode {
                        Mode::Step => &self.reads[r].deps_step,
                        Mode::Init => &self.reads[r].deps_init,
                    };
                    deps.iter()
                        .find(|&&i| !input_done[i])
                        .map(|&i| Node::Input(i))
                }
            }
        };
        let start = self
            .inputs
            .iter()
            .enumerate()
            .find(|(i, _)| !input_done[*i])
            .map(|(i, _)| Node::Input(i))
            .or_else(|| read_done.iter().position(|d| !d).map(Node::Read));
        let mut path: Vec<Node> = Vec::new();
        let mut cur = start;
        while let Some(n) = cur {
            if let Some(pos) = path.iter().position(|&p| p == n) {
                path.drain(..pos);
                break;
            }
            path.push(n);
            cur = next(n);
        }
        // Walk the loop in data-flow order: source output, input, dependent output, ...
        path.reverse();
        let name = |n: &Node| match *n {
            Node::Read(r) => format!(
                "{}.{}",
                self.comp_names[self.reads[r].comp], self.reads[r].name
            ),
            Node::Input(i) => format!(
                "{}.{}",
                self.comp_names[self.inputs[i].comp], self.inputs[i].name
            ),
        };
        let variables: Vec<String> = path.iter().map(name).collect();
        let connections: Vec<String> = path
            .iter()
            .filter_map(|n| match *n {
                Node::Input(i) => Some(self.conn_labels[self.inputs[i].conn].clone()),
                Node::Read(_) => None,
            })
            .collect();
        LoopError {
            init: mode == Mode::Init,
            variables,
            connections,
        }
    }

    /// The plan in words, for `validate`.
    pub(crate) fn describe(&self, plan: &Plan) -> Vec<String> {
        plan.ops
            .iter()
            .map(|op| match op {
                Op::Set(b) => format!(
                    "set {}: {}",
                    self.comp_names[b.comp],
                    b.inputs
                        .iter()
                        .map(|&i| {
                            let input = &self.inputs[i];
                            match input.source {
                                Source::Direct { .. } => input.name.clone(),
                                Source::Line { .. } => format!("{} (buffered)", input.name),
                            }
                        })
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                Op::Get(b) => format!(
                    "get {}: {}",
                    self.comp_names[b.comp],
                    b.reads
                        .iter()
                        .map(|&r| self.reads[r].name.clone())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            })
            .collect()
    }
}
