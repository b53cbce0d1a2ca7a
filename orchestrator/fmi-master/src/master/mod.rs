//! The multi-rate master algorithm.
//!
//! ## Time
//!
//! Every period, latency, the start and stop times and the output period are exact
//! rationals; the master's clock counts ticks of their common base (see [`crate::time`]).
//! Component `c` with period `p_c/q_c` s is due at its ticks `t_k = t_0 + k p_c/q_c`, and at
//! each one whose step ends by the stop time it is stepped with
//! `fmi2DoStep(t_k, h_c)`, where `t_k` and `h_c = p_c/q_c` are the binary64 numbers nearest
//! to the exact values. Nothing accumulates, so after 10 s a 1/30 s controller has stepped
//! exactly 300 times and a 1/1000 s plant 10,000 times, and the 300th communication point
//! is exactly `300.0 / 30.0`.
//!
//! ## One tick
//!
//! At tick `t`, with `D` the components due:
//!
//! 1. inputs and outputs are resolved in the order of the variable-level data flow
//!    (module `graph`): an input of a due component is set as soon as its source value at `t` is
//!    known; an output of a due component is read (fmi2Get*) as soon as every input it
//!    depends on directly (its ModelStructure dependencies) has been set at `t`. The
//!    outputs of components not in `D` are the values read at their last tick: zero-order
//!    hold. Inputs of components not in `D` are not touched until their next tick.
//! 2. Then every component in `D` is stepped from `t`.
//!
//! This is Gauss–Seidel in the data-flow order, but at a single communication point: no
//! component steps before the values it feeds forward at `t` have been read. A controller
//! output that depends directly on the plant's state (a feedthrough input) is computed from
//! the plant's outputs at `t` and reaches the plant's input before the plant steps from `t`:
//! the sampled-data loop `u(t_k) = K(y(t_k))` with no artificial delay. A Jacobi master
//! (read all outputs, then set all inputs, then step all) reads the controller's output
//! before giving it `y(t_k)` and so delays every feedthrough path by one step; and a
//! Gauss–Seidel master that steps a component before its consumers read it hands them
//! values from `t + h`, a step ahead.
//!
//! A cycle of direct feedthrough through connections is an algebraic loop: it is found when
//! the master is built and reported with its variables ([`LoopError`]). Marking one of its
//! connections `delay = true` makes it a unit delay (the input gets the value the source
//! had one source period earlier), which breaks the loop.
//!
//! ## Latency
//!
//! A connection with `latency = L` (exact seconds, ≥ 0) is a delay line (module `line`): the
//! value the source produced at its tick `t_s` becomes visible at `t_s + L`, and the
//! destination, which samples at its own ticks, sees the latest visible value. `L` should be
//! a multiple of the destination's period (e.g. 5 ms for a 1 ms controller); otherwise the
//! value is picked up at the destination's next tick after `t_s + L`, so the effective
//! latency is `L` rounded up to that grid (`validate` says so). The latency's denominator is
//! part of the time base, so its release time is exact. Before the first release the
//! destination sees the source's value from initialization. `delay = true` is a latency of
//! one period of the source component.
//!
//! ## Initialization
//!
//! For every component: fmi2Instantiate, fmi2SetupExperiment(start, stop), the parameters
//! (fmi2Set* in the Instantiated state, as FMI 2.0 allows for `initial = exact | approx`),
//! fmi2EnterInitializationMode, the given values of unconnected inputs; then the initial
//! outputs are propagated through the direct connections in the data-flow order of
//! `<InitialUnknowns>` (buffered connections are left at the destination's start value);
//! then fmi2ExitInitializationMode for every component. The first tick at the start time
//! then evaluates everything again in step mode before the first step.
//!
//! ## Errors and termination
//!
//! An fmi2DoStep returning fmi2Discard after which fmi2GetBooleanStatus(fmi2Terminated) is
//! true is the FMU ending the simulation, not a failure (FMI 2.0.4 section 4.2.3): the run
//! ends normally at that component's fmi2LastSuccessfulTime ([`Termination`]), its outputs
//! are read once more there (a master may read them in state stepFailed), no other component
//! steps from that tick, and fmi2Terminate is called as usual.
//!
//! Any other call returning fmi2Discard, fmi2Error or fmi2Fatal, and any NaN on a connection,
//! stops the run with an error naming the component, the call or the connection, and the
//! time. Dropping the master frees every instance; [`Master::terminate`] first calls
//! fmi2Terminate on those that are still healthy.

mod error;
pub(crate) mod graph;
mod line;
pub mod schedule;
mod slots;
mod timing;
mod wiring;

use model_description::Causality;

pub use error::{LoopError, RunError};
pub use schedule::{Due, Schedule};
pub use slots::{Kind, SlotRef, ValueRef};
pub use timing::Timing;

use crate::bind::{Bound, BoundParameter, VarInfo};
use crate::import::{CallError, Fmu, Instance, Status, StatusKind};
use crate::input::InputSignal;
use crate::time::{Rational, Timebase};
use crate::value::Value;
use graph::{GetBatch, Graph, Input, Mode, Op, Plan, SetBatch, Source};
use line::{Line, Sample};
use slots::Slots;
pub(crate) use wiring::wire;

#[derive(Debug, Default)]
struct Scratch {
    reals: Vec<f64>,
    ints: Vec<i32>,
    bools: Vec<bool>,
    strs: Vec<String>,
}

struct Comp {
    name: String,
    instance: Instance,
    /// The step size handed to fmi2DoStep.
    h: f64,
    steps: u64,
    /// A call failed: no further calls, fmi2Terminate included.
    failed: bool,
    /// Parameters and calculated parameters, for the run record.
    parameters: Vec<VarInfo>,
}

struct Conn {
    linear: Option<(f64, f64)>,
    label: String,
}

/// An FMU ended the simulation itself: fmi2DoStep returned fmi2Discard and
/// fmi2GetBooleanStatus(fmi2Terminated) said true.
#[derive(Clone, Debug, PartialEq)]
pub struct Termination {
    /// The component.
    pub component: String,
    /// The communication point its refused step started from (s).
    pub step_from_s: f64,
    /// Its fmi2LastSuccessfulTime, where the run ends (s); the step's start when the FMU
    /// does not report one.
    pub at_s: f64,
    /// What the FMU logged with the refusal.
    pub message: String,
}

/// What the master is built from.
pub struct MasterConfig<'a> {
    /// The bound system.
    pub bound: &'a Bound,
    /// One loaded FMU per component of `bound`, in order (components may share one).
    pub fmus: Vec<&'a Fmu>,
    /// Variables to hold in slots for observers, beyond the connections' sources.
    pub observed: &'a [(usize, VarInfo)],
    /// Observation clock periods (s).
    pub clocks: &'a [Rational],
    /// `loggingOn` for fmi2Instantiate.
    pub fmu_logging: bool,
}

/// A running co-simulation. See the module documentation for its semantics.
pub struct Master {
    base: Timebase,
    start_ticks: u64,
    schedule: Schedule,
    comps: Vec<Comp>,
    graph: Graph,
    conns: Vec<Conn>,
    lines: Vec<Line>,
    slots: Slots,
    scratch: Scratch,
    plans: Vec<(u64, Plan)>,
    init_plan: Plan,
    observed: Vec<SlotRef>,
    initialized: bool,
    terminated: bool,
    /// The last tick whose evaluation (all reads and sets) completed.
    evaluated: Option<Due>,
    /// Set when an FMU ended the simulation; no tick runs after it.
    ended: Option<Termination>,
    /// Time series for unconnected inputs (`--input`), set before each tick's evaluation.
    inputs: Vec<InputSignal>,
}

impl std::fmt::Debug for Master {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Master")
            .field("components", &self.component_names())
            .finish_non_exhaustive()
    }
}

/// Bits for the components marked in `due`.
fn mask(due: &[bool]) -> u64 {
    due.iter()
        .enumerate()
        .fold(0, |m, (c, &d)| if d { m | (1 << c) } else { m })
}

impl Master {
    /// Checks the timing and the data flow, and instantiates every component.
    pub fn new(config: MasterConfig<'_>) -> Result<Master, RunError> {
        let bound = config.bound;
        let ncomp = bound.components.len();
        if ncomp > schedule::MAX_CLOCKS || config.clocks.len() > schedule::MAX_CLOCKS {
            return Err(RunError::Setup(format!(
                "{ncomp} components: this master runs at most {}",
                schedule::MAX_CLOCKS
            )));
        }
        if config.fmus.len() != ncomp {
            return Err(RunError::Setup(format!(
                "{} FMUs for {ncomp} components",
                config.fmus.len()
            )));
        }
        let timing = Timing::of(bound, config.clocks)?;
        let wiring = wire(bound, config.observed);
        let all = vec![true; ncomp];
        let init_plan = wiring.graph.compile(&all, Mode::Init)?;
        let full = wiring.graph.compile(&all, Mode::Step)?;

        let lines = wiring
            .lines
            .iter()
            .map(|&(conn, read)| {
                let latency = timing.latencies[conn].unwrap_or(1).max(1);
                Line::new(latency, read, wiring.graph.reads[read].comp)
            })
            .collect();
        let conns = bound
            .connections
            .iter()
            .map(|c| Conn {
                linear: c.linear,
                label: c.label.clone(),
            })
            .collect();

        // Instances are dropped (fmi2FreeInstance) if a later one fails.
        let mut comps = Vec::with_capacity(ncomp);
        for (c, fmu) in bound.components.iter().zip(&config.fmus) {
            let instance = fmu.instantiate(&c.name, false, config.fmu_logging)?;
            let parameters = c
                .description
                .model_variables
                .iter()
                .filter(|v| {
                    matches!(
                        v.causality,
                        Causality::Parameter | Causality::CalculatedParameter
                    )
                })
                .map(VarInfo::of)
                .collect();
            comps.push(Comp {
                name: c.name.clone(),
                instance,
                h: c.period.to_f64(),
                steps: 0,
                failed: false,
                parameters,
            });
        }

        let schedule = Schedule::new(timing.periods, timing.clocks, timing.stop_ticks);
        Ok(Master {
            base: timing.base,
            start_ticks: timing.start_ticks,
            schedule,
            comps,
            conns,
            lines,
            slots: wiring.slots,
            scratch: Scratch::default(),
            plans: vec![(mask(&all), full)],
            init_plan,
            observed: wiring.observed,
            graph: wiring.graph,
            initialized: false,
            terminated: false,
            evaluated: None,
            ended: None,
            inputs: Vec::new(),
        })
    }

    /// The components' names, in system order.
    pub fn component_names(&self) -> Vec<&str> {
        self.comps.iter().map(|c| c.name.as_str()).collect()
    }

    /// Ticks per second of the common time base.
    pub fn timebase(&self) -> Timebase {
        self.base
    }

    /// The binary64 time of tick `n` (since the start).
    pub fn time(&self, n: u64) -> f64 {
        self.base.seconds(self.start_ticks + n)
    }

    /// The start time (s).
    pub fn start_time(&self) -> f64 {
        self.time(0)
    }

    /// The stop time (s).
    pub fn stop_time(&self) -> f64 {
        self.time(self.schedule.stop())
    }

    /// The time of the tick [`Master::step`] runs next; `None` when the run is over.
    pub fn next_time(&self) -> Option<f64> {
        self.schedule.peek().map(|n| self.time(n))
    }

    /// The last tick whose values were all read, even if a step from it then failed: after
    /// an error, the observers can still record that tick.
    pub fn evaluated(&self) -> Option<Due> {
        self.evaluated
    }

    /// Whether, and how, an FMU ended the simulation itself.
    pub fn termination(&self) -> Option<&Termination> {
        self.ended.as_ref()
    }

    /// Completed fmi2DoStep calls of component `c`.
    pub fn steps(&self, c: usize) -> u64 {
        self.comps[c].steps
    }

    /// The slot of the `i`-th observed variable given in [`MasterConfig::observed`].
    pub fn observed(&self, i: usize) -> SlotRef {
        self.observed[i]
    }

    /// The value last read into a slot.
    pub fn value(&self, slot: SlotRef) -> ValueRef<'_> {
        match slot.kind {
            Kind::Real => ValueRef::Real(self.slots.reals[slot.index]),
            Kind::Int => ValueRef::Int(self.slots.ints[slot.index]),
            Kind::Bool => ValueRef::Bool(self.slots.bools[slot.index]),
            Kind::Str => ValueRef::Str(&self.slots.strs[slot.index]),
        }
    }

    /// A slot's value as f64: integers exact, Booleans 0 or 1, strings NaN.
    pub fn real(&self, slot: SlotRef) -> f64 {
        match self.value(slot) {
            ValueRef::Real(x) => x,
            ValueRef::Int(i) => f64::from(i),
            ValueRef::Bool(b) => f64::from(u8::from(b)),
            ValueRef::Str(_) => f64::NAN,
        }
    }

    /// Direct access to an instance, e.g. for a test's extra checks.
    pub fn instance(&mut self, c: usize) -> &mut Instance {
        &mut self.comps[c].instance
    }

    /// Time series for unconnected inputs, bound with [`crate::InputFile::bind`]: each is set
    /// in Initialization Mode (its value at the start time, before any step in the signal
    /// there) and then at every tick its component is due, before that tick's outputs are
    /// read, so outputs at `t` are computed from the inputs at `t`. Call before
    /// [`Master::initialize`].
    pub fn set_inputs(&mut self, inputs: Vec<InputSignal>) {
        self.inputs = inputs;
    }

    /// Sets the input time series of the components in `due` (all when `None`) at `time`.
    fn apply_inputs(
        &mut self,
        due: Option<Due>,
        time: f64,
        after_event: bool,
        at: Option<f64>,
    ) -> Result<(), RunError> {
        for k in 0..self.inputs.len() {
            let s = &self.inputs[k];
            let c = s.component;
            if due.is_some_and(|d| !d.is_due(c)) {
                continue;
            }
            let vr = [s.var.vr];
            let inst = &mut self.comps[c].instance;
            let r = match s.value(time, after_event) {
                Value::Real(x) => inst.set_real(&vr, &[x]),
                Value::Integer(i) => inst.set_integer(&vr, &[i]),
                Value::Boolean(b) => inst.set_boolean(&vr, &[b]),
                Value::String(_) => Ok(()), // refused when bound
            };
            self.check_call(c, at, r)?;
        }
        Ok(())
    }

    /// Sets up, parameterizes and initializes every component (see the module docs).
    pub fn initialize(&mut self, parameters: &[BoundParameter]) -> Result<(), RunError> {
        let start = self.start_time();
        let stop = self.stop_time();
        for c in 0..self.comps.len() {
            let r = self.comps[c]
                .instance
                .setup_experiment(None, start, Some(stop));
            self.check_call(c, None, r)?;
        }
        for p in parameters
            .iter()
            .filter(|p| p.var.causality != Causality::Input)
        {
            self.apply_parameter(p)?;
        }
        for c in 0..self.comps.len() {
            let r = self.comps[c].instance.enter_initialization_mode();
            self.check_call(c, None, r)?;
        }
        for p in parameters
            .iter()
            .filter(|p| p.var.causality == Causality::Input)
        {
            self.apply_parameter(p)?;
        }
        // As FMPy does: the value at the start time, before a step in the signal there.
        self.apply_inputs(None, start, false, None)?;
        let plan = std::mem::take(&mut self.init_plan);
        let result = self.execute(&plan, 0, None);
        self.init_plan = plan;
        result?;
        for c in 0..self.comps.len() {
            let r = self.comps[c].instance.exit_initialization_mode();
            self.check_call(c, None, r)?;
        }
        for line in &mut self.lines {
            let read = &self.graph.reads[line.read];
            line.current = self.slots.sample(read.kind, read.slot);
        }
        self.initialized = true;
        Ok(())
    }

    fn apply_parameter(&mut self, p: &BoundParameter) -> Result<(), RunError> {
        let inst = &mut self.comps[p.component].instance;
        let vr = [p.var.vr];
        let r = match &p.value {
            Value::Real(x) => inst.set_real(&vr, &[*x]),
            Value::Integer(i) => inst.set_integer(&vr, &[*i]),
            Value::Boolean(b) => inst.set_boolean(&vr, &[*b]),
            Value::String(s) => inst.set_string(&vr, &[s.as_str()]),
        };
        r.map_err(|e| {
            self.comps[p.component].failed = true;
            RunError::Parameter {
                origin: p.origin.clone(),
                message: format!(
                    "setting {}.{} = {}: {e}",
                    self.comps[p.component].name, p.var.name, p.value
                ),
            }
        })
    }

    fn check_call(
        &mut self,
        c: usize,
        time: Option<f64>,
        r: Result<(), CallError>,
    ) -> Result<(), RunError> {
        r.map_err(|source| {
            self.comps[c].failed = true;
            RunError::Call { time, source }
        })
    }

    /// Runs the next tick: evaluation, then the steps. `None` once the stop tick is done.
    pub fn step(&mut self) -> Result<Option<Due>, RunError> {
        if !self.initialized {
            return Err(RunError::Setup("step before initialize".to_string()));
        }
        if self.ended.is_some() {
            return Ok(None);
        }
        let Some(due) = self.schedule.next_due() else {
            return Ok(None);
        };
        let t = self.time(due.n);
        if due.components != 0 {
            self.apply_inputs(Some(due), t, true, Some(t))?;
            let index = match self.plans.iter().position(|(m, _)| *m == due.components) {
                Some(i) => i,
                None => {
                    let flags: Vec<bool> = (0..self.comps.len()).map(|c| due.is_due(c)).collect();
                    let plan = self.graph.compile(&flags, Mode::Step)?;
                    self.plans.push((due.components, plan));
                    self.plans.len() - 1
                }
            };
            // Taken out for the call so the plan and the instances can be borrowed apart.
            let plan = std::mem::take(&mut self.plans[index].1);
            let result = self.execute(&plan, due.n, Some(t));
            self.plans[index].1 = plan;
            result?;

            for line in &mut self.lines {
                if due.is_due(line.source_comp) {
                    let read = &self.graph.reads[line.read];
                    line.push(due.n, self.slots.sample(read.kind, read.slot));
                }
            }
            self.evaluated = Some(due);
            for c in 0..self.comps.len() {
                if due.is_due(c) && self.schedule.steps_at(c, due.n) {
                    let h = self.comps[c].h;
                    let r = self.comps[c].instance.do_step(t, h, true);
                    let r = match r {
                        Err(e) if e.status() == Some(Status::Discard) => {
                            match self.termination_of(c, t, &e) {
                                Some(end) => {
                                    self.ended = Some(end);
                                    return Ok(Some(due));
                                }
                                None => Err(e),
                            }
                        }
                        r => r,
                    };
                    self.check_call(c, Some(t), r)?;
                    self.comps[c].steps += 1;
                }
            }
        }
        self.evaluated = Some(due);
        Ok(Some(due))
    }

    /// After component `c`'s step from `t` was discarded: the termination, if the FMU says
    /// it terminated. A failing status query counts as "not terminated", so the Discard is
    /// reported as the error it then is.
    fn termination_of(&self, c: usize, t: f64, e: &CallError) -> Option<Termination> {
        let inst = &self.comps[c].instance;
        if !inst.get_boolean_status(StatusKind::Terminated).ok()? {
            return None;
        }
        let at_s = inst
            .get_real_status(StatusKind::LastSuccessfulTime)
            .ok()
            .filter(|x| x.is_finite() && *x >= t)
            .unwrap_or(t);
        let message = e
            .messages()
            .iter()
            .map(|m| m.message.as_str())
            .collect::<Vec<_>>()
            .join("; ");
        Some(Termination {
            component: self.comps[c].name.clone(),
            step_from_s: t,
            at_s,
            message,
        })
    }

    /// After a [`Termination`], once the observers have recorded the tick it happened at:
    /// reads the terminated component's outputs again, at its last successful time, for a
    /// final row there. Does nothing without a termination.
    pub fn read_at_termination(&mut self) -> Result<(), RunError> {
        let Some(end) = &self.ended else {
            return Ok(());
        };
        let at = Some(end.at_s);
        let Some(c) = self.comps.iter().position(|x| x.name == end.component) else {
            return Ok(());
        };
        let full = mask(&vec![true; self.comps.len()]);
        let Some(index) = self.plans.iter().position(|(m, _)| *m == full) else {
            return Ok(());
        };
        let plan = std::mem::take(&mut self.plans[index].1);
        let mut result = Ok(());
        for op in &plan.ops {
            if let Op::Get(b) = op {
                if b.comp == c {
                    result = self.get_batch(b, at);
                    if result.is_err() {
                        break;
                    }
                }
            }
        }
        self.plans[index].1 = plan;
        result
    }

    fn execute(&mut self, plan: &Plan, n: u64, time: Option<f64>) -> Result<(), RunError> {
        for op in &plan.ops {
            match op {
                Op::Set(b) => self.set_batch(b, n, time)?,
                Op::Get(b) => self.get_batch(b, time)?,
            }
        }
        Ok(())
    }

    fn get_batch(&mut self, b: &GetBatch, time: Option<f64>) -> Result<(), RunError> {
        let Master {
            comps,
            graph,
            slots,
            scratch,
            ..
        } = self;
        let inst = &comps[b.comp].instance;
        let len = b.vrs.len();
        let r = match b.kind {
            Kind::Real => {
                scratch.reals.resize(len, 0.0);
                inst.get_real(&b.vrs, &mut scratch.reals[..len]).map(|()| {
                    for (i, &id) in b.reads.iter().enumerate() {
                        slots.reals[graph.reads[id].slot] = scratch.reals[i];
                    }
                })
            }
            Kind::Int => {
                scratch.ints.resize(len, 0);
                inst.get_integer(&b.vrs, &mut scratch.ints[..len])
                    .map(|()| {
                        for (i, &id) in b.reads.iter().enumerate() {
                            slots.ints[graph.reads[id].slot] = scratch.ints[i];
                        }
                    })
            }
            Kind::Bool => {
                scratch.bools.resize(len, false);
                inst.get_boolean(&b.vrs, &mut scratch.bools[..len])
                    .map(|()| {
                        for (i, &id) in b.reads.iter().enumerate() {
                            slots.bools[graph.reads[id].slot] = scratch.bools[i];
                        }
                    })
            }
            Kind::Str => inst.get_string(&b.vrs).map(|values| {
                for (value, &id) in values.into_iter().zip(&b.reads) {
                    slots.strs[graph.reads[id].slot] = value;
                }
            }),
        };
        self.check_call(b.comp, time, r)
    }

    fn set_batch(&mut self, b: &SetBatch, n: u64, time: Option<f64>) -> Result<(), RunError> {
        let Master {
            comps,
            graph,
            slots,
            scratch,
            lines,
            conns,
            ..
        } = self;
        let mismatch = |input: &Input| {
            RunError::Setup(format!(
                "internal: the delay line into {} carries another type",
                input.name
            ))
        };
        let inst = &mut comps[b.comp].instance;
        let r = match b.kind {
            Kind::Real => {
                scratch.reals.clear();
                for &id in &b.inputs {
                    let input = &graph.inputs[id];
                    let mut v = match input.source {
                        Source::Direct { read } => slots.reals[graph.reads[read].slot],
                        Source::Line { line } => match lines[line].at(n) {
                            Sample::Real(x) => *x,
                            _ => return Err(mismatch(input)),
                        },
                    };
                    let conn = &conns[input.conn];
                    if let Some((factor, offset)) = conn.linear {
                        v = factor * v + offset;
                    }
                    if v.is_nan() {
                        return Err(RunError::NotANumber {
                            time,
                            message: format!(
                                "NaN on connection {} (into component {:?}, variable {:?})",
                                conn.label, comps[b.comp].name, input.name
                            ),
                        });
                    }
                    scratch.reals.push(v);
                }
                inst.set_real(&b.vrs, &scratch.reals)
            }
            Kind::Int => {
                scratch.ints.clear();
                for &id in &b.inputs {
                    let input = &graph.inputs[id];
                    scratch.ints.push(match input.source {
                        Source::Direct { read } => slots.ints[graph.reads[read].slot],
                        Source::Line { line } => match lines[line].at(n) {
                            Sample::Int(i) => *i,
                            _ => return Err(mismatch(input)),
                        },
                    });
                }
                inst.set_integer(&b.vrs, &scratch.ints)
            }
            Kind::Bool => {
                scratch.bools.clear();
                for &id in &b.inputs {
                    let input = &graph.inputs[id];
                    scratch.bools.push(match input.source {
                        Source::Direct { read } => slots.bools[graph.reads[read].slot],
                        Source::Line { line } => match lines[line].at(n) {
                            Sample::Bool(x) => *x,
                            _ => return Err(mismatch(input)),
                        },
                    });
                }
                inst.set_boolean(&b.vrs, &scratch.bools)
            }
            Kind::Str => {
                scratch.strs.clear();
                for &id in &b.inputs {
                    let input = &graph.inputs[id];
                    scratch.strs.push(match input.source {
                        Source::Direct { read } => slots.strs[graph.reads[read].slot].clone(),
                        Source::Line { line } => match lines[line].at(n) {
                            Sample::Str(s) => s.clone(),
                            _ => return Err(mismatch(input)),
                        },
                    });
                }
                inst.set_string(&b.vrs, &scratch.strs)
            }
        };
        self.check_call(b.comp, time, r)
    }

    /// Every parameter and calculated parameter of every component, as the FMUs report them
    /// now (for the run record).
    pub fn parameter_values(&self) -> Result<Vec<(String, String, Value)>, RunError> {
        let mut out = Vec::new();
        for c in &self.comps {
            if c.failed {
                continue;
            }
            for v in &c.parameters {
                let vr = [v.vr];
                let value = match Kind::of(v.ty) {
                    Kind::Real => {
                        let mut x = [0.0];
                        c.instance.get_real(&vr, &mut x).map(|()| Value::Real(x[0]))
                    }
                    Kind::Int => {
                        let mut x = [0];
                        c.instance
                            .get_integer(&vr, &mut x)
                            .map(|()| Value::Integer(x[0]))
                    }
                    Kind::Bool => {
                        let mut x = [false];
                        c.instance
                            .get_boolean(&vr, &mut x)
                            .map(|()| Value::Boolean(x[0]))
                    }
                    Kind::Str => c
                        .instance
                        .get_string(&vr)
                        .map(|mut s| Value::String(s.pop().unwrap_or_default())),
                };
                let value = value.map_err(|source| RunError::Call { time: None, source })?;
                out.push((c.name.clone(), v.name.clone(), value));
            }
        }
        Ok(out)
    }

    /// fmi2Terminate on every component that has not failed. Instances are freed when the
    /// master is dropped, whether or not this was called.
    pub fn terminate(&mut self) -> Result<(), RunError> {
        if self.terminated {
            return Ok(());
        }
        self.terminated = true;
        let mut first = None;
        for c in 0..self.comps.len() {
            if self.comps[c].failed {
                continue;
            }
            let r = self.comps[c].instance.terminate();
            if let Err(e) = self.check_call(c, None, r) {
                first.get_or_insert(e);
            }
        }
        first.map_or(Ok(()), Err)
    }

    /// The step-mode evaluation order for the given due components, in words.
    pub fn describe_plan(&self, due: &[bool]) -> Result<Vec<String>, LoopError> {
        let plan = self.graph.compile(due, Mode::Step)?;
        Ok(self.graph.describe(&plan))
    }
}

/// The evaluation orders a bound system would use, for `validate`: (initialization, a tick
/// where every component is due), or the loop.
pub fn evaluation_order(bound: &Bound) -> Result<(Vec<String>, Vec<String>), LoopError> {
    let wiring = wire(bound, &[]);
    let all = vec![true; bound.components.len()];
    let init = wiring.graph.compile(&all, Mode::Init)?;
    let step = wiring.graph.compile(&all, Mode::Step)?;
    Ok((wiring.graph.describe(&init), wiring.graph.describe(&step)))
}
