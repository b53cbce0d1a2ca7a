#!/usr/bin/env python3
"""CasADi + IPOPT oracle for the gait library's trajectory optimization problem (2).

The problem `gait-optimizer` solves with its own SQP, transcribed again here
from its *data* only (`gaitgen export-problem`, JSON: model parameters, grid,
contact schedule, boundary conditions, bounds, weights, variable layout and
scales, the cold initial guess and the stored solution). None of the Rust
functions is called: the dynamics, kinematics, constraints and cost are
written below in CasADi symbolics.

Dynamics. `pinocchio.casadi` is not in PyPI's `pin` wheel (4.1.0), so the
equations of motion are derived here by Lagrange's equations with CasADi's
algorithmic differentiation — a different route from the Rust crate's
projected Newton-Euler recursion: T(q, v) = sum of 1/2 m |v_c|^2 + 1/2 I_yy w^2
over the five sagittal bodies, V = sum of m g z_c, M = d2T/dv2,
h = (d2T/dv dq) v - dT/dq + dV/dq. The inertias (mass, sagittal centre of mass,
I_yy about it) are Pinocchio's composition of the raw MuJoCo Menagerie numbers
from `pinocchio_oracle.py` (left + right legs, hip motors in the trunk), not
a1-model's; they are compared with the exported a1-model values, and the
CasADi inverse dynamics is compared with numeric `pinocchio.rnea` on the model
`pinocchio_oracle.build_model` builds, at every knot of the stored gait.

Transcription (as `gaits/gait-optimizer/src/transcription.rs` documents it):
scaled variables y (x = s * y, torques by the torque limit, forces by m g),
knots k = 0..N with q_k, v_k, tau_k and the forces of the feet in stance in
step k; rows in the Rust order: per step the kinematic rows
(q_{k+1} - q_k)/dt - v_{k+1} and the dynamics
[M(q_k)(v_{k+1} - v_k)/dt + h(q_k, (v_k + v_{k+1})/2) - S tau_k - sum J_c^T f_k]/(m g);
then the contact-point equalities (2b)-(2c), the boundary rows (2a) and the
pre-landing rows (2f); then the inequalities g <= 0: ground (2d), geometry
(2l), friction (2k). Objective: obj_scale * (cost + regularization), with
cost = sum_{k<N} w_q |q_J,k - q_ref|^2 + w_tau |tau_k|^2 and regularization =
sum_k w_a/dt |v_J,k+1 - v_J,k|^2 + w_f sum |(f_k+1 - f_k)/(m g)|^2 (the force
against zero at lift-off). The oracle's rows are compared with the Rust values
exported at the initial guess and at the stored solution.

Usage:
    ipopt_oracle.py check-kkt PROBLEM.json        # check (a)
    ipopt_oracle.py cold PROBLEM.json             # IPOPT from the cold guess
    ipopt_oracle.py compare --gaitgen BIN 0.6 0.9 # check (b): both solvers, one run
    ipopt_oracle.py library --gaitgen BIN         # check (a) for all 18 library gaits
Each prints a JSON report on stdout (human-readable lines on stderr);
check-kkt and library exit with status 1 if the check fails, 2 on an error.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

try:
    import casadi as ca
    import numpy as np
except ImportError as exc:  # pragma: no cover - reported to the Rust test
    print(json.dumps({"error": f"cannot import casadi/numpy: {exc}"}))
    sys.exit(2)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pinocchio_oracle as po  # noqa: E402  (Menagerie numbers, Pinocchio model)

NQ, NJ = 7, 4


def log(*a):
    print(*a, file=sys.stderr, flush=True)


# ---------------------------------------------------------------- model ----
def sagittal_inertias():
    """(m, c_x, c_z, I_yy about the c.o.m.) of trunk, thigh pair, calf pair,
    composed by Pinocchio from the Menagerie numbers (pinocchio_oracle.py)."""
    out = {}
    tr = po.trunk_inertia()
    th, cf = po.leg_inertias("F")
    th_r, cf_r = po.leg_inertias("R")
    for a, b in ((th, th_r), (cf, cf_r)):
        if abs(a.mass - b.mass) > 1e-15 or np.abs(a.lever - b.lever).max() > 1e-15:
            raise ValueError("front and rear legs differ in the Menagerie composition")
    for name, i in (("trunk", tr), ("thigh", th), ("calf", cf)):
        out[name] = (float(i.mass), float(i.lever[0]), float(i.lever[2]), float(i.inertia[1, 1]))
    return out


def rot(phi, x, z):
    """World offset of body offset (x, z) in a frame turned by phi about +y."""
    c, s = ca.cos(phi), ca.sin(phi)
    return ca.vertcat(c * x + s * z, -s * x + c * z)


class Model:
    """Sagittal A1: kinematics and Lagrangian dynamics in CasADi SX."""

    def __init__(self, exp):
        em = exp["model"]
        self.g = em["gravity"]
        self.inert = sagittal_inertias()
        self.hip = [[po.HIP_X["F"], 0.0], [po.HIP_X["R"], 0.0]]
        self.knee = [0.0, -po.THIGH_LEN]
        self.foot = [0.0, -po.CALF_LEN]
        self.r = em["foot_radius"]
        self.mass = sum(self.inert[b][0] * (1 if b == "trunk" else 2) for b in self.inert)
        self.weight = self.mass * self.g
        self.model_diff = self._compare(em)
        q = ca.SX.sym("q", NQ)
        v = ca.SX.sym("v", NQ)
        a = ca.SX.sym("a", NQ)
        pts = self.points(q)
        T, V = 0, 0
        for (m, cx, cz, iyy), origin, phi, wvel in self._bodies(q, v):
            pc = origin + rot(phi, cx, cz)
            vc = ca.jtimes(pc, q, v)
            T += 0.5 * m * ca.dot(vc, vc) + 0.5 * iyy * wvel ** 2
            V += m * self.g * pc[1]
        dTdv = ca.gradient(T, v)
        M = ca.jacobian(dTdv, v)
        h = ca.jacobian(dTdv, q) @ v - ca.gradient(T, q) + ca.gradient(V, q)
        self.id_fun = ca.Function("inverse_dynamics", [q, v, a], [M @ a + h])
        f = ca.SX.sym("f", 2)
        jcf = []
        for leg in range(2):
            jc = ca.jacobian(pts["contact"][leg], q)  # rolling contact point
            jcf.append(ca.Function(f"jc{leg}", [q, f], [jc.T @ f]))
        self.jcf = jcf
        self.points_fun = ca.Function(
            "points", [q], [ca.vertcat(*[ca.vertcat(*pts[k]) for k in sorted(pts)])])

    def _bodies(self, q, v):
        th = q[2]
        base = ca.vertcat(q[0], q[1])
        out = [(self.inert["trunk"], base, th, v[2])]
        for leg in range(2):
            jh = 3 + 2 * leg
            hip_w = base + rot(th, *self.hip[leg])
            p1 = th + q[jh]
            knee_w = hip_w + rot(p1, *self.knee)
            out.append((self.inert["thigh"], hip_w, p1, v[2] + v[jh]))
            out.append((self.inert["calf"], knee_w, p1 + q[jh + 1], v[2] + v[jh] + v[jh + 1]))
        return out

    def points(self, q):
        """World positions (hip, knee, foot centre, rolling contact point, trunk
        bottom corners) and trunk-frame knee / foot centres, per leg."""
        th = q[2]
        base = ca.vertcat(q[0], q[1])
        p = {k: [] for k in ("hip", "knee", "foot", "contact", "knee_body", "foot_body",
                             "trunk_bottom")}
        for leg in range(2):
            jh = 3 + 2 * leg
            qh, qk = q[jh], q[jh + 1]
            hip_w = base + rot(th, *self.hip[leg])
            p1 = th + qh
            knee_w = hip_w + rot(p1, *self.knee)
            p2 = p1 + qk
            foot_w = knee_w + rot(p2, *self.foot)
            p["hip"].append(hip_w)
            p["knee"].append(knee_w)
            p["foot"].append(foot_w)
            p["contact"].append(ca.vertcat(foot_w[0] - self.r * p2, foot_w[1] - self.r))
            kb = ca.DM(self.hip[leg]) + rot(qh, *self.knee)
            p["knee_body"].append(kb)
            p["foot_body"].append(kb + rot(qh + qk, *self.foot))
        return p

    def _compare(self, em):
        """Largest difference of these parameters from the exported a1-model ones."""
        d = {}
        for name in ("trunk", "thigh", "calf"):
            m, cx, cz, iyy = self.inert[name]
            e = em[name]
            # a1-model: first moment h = m c and inertia about the frame origin.
            io = iyy + m * (cx * cx + cz * cz)
            d[name] = max(abs(m - e["m"]), abs(m * cx - e["hx"]), abs(m * cz - e["hz"]),
                          abs(io - e["io"]))
        d["geometry"] = max(abs(a - b) for a, b in zip(
            [*self.hip[0], *self.hip[1], *self.knee, *self.foot],
            [*em["hip"][0], *em["hip"][1], *em["knee"], *em["foot"]]))
        d["mass"] = abs(sum(self.inert[b][0] for b in self.inert)
                        + self.inert["thigh"][0] + self.inert["calf"][0] - em["mass"])
        return d


def check_against_pinocchio(model, states):
    """Max |CasADi inverse dynamics - pinocchio.rnea| over `states` (N m / N)."""
    pmodel, _ = po.build_model(None, model.g)
    data = pmodel.createData()
    worst = 0.0
    for q, v, a in states:
        ref = po.pin.rnea(pmodel, data, q, v, a)
        got = np.array(model.id_fun(q, v, a)).ravel()
        worst = max(worst, float(np.abs(ref - got).max()))
    return worst


# -------------------------------------------------------- transcription ----
class Problem:
    def __init__(self, exp):
        self.exp = exp
        self.m = Model(exp)
        st = exp["settings"]
        self.st = st
        self.n = exp["n_steps"]
        self.stances = [tuple(s) for s in exp["stances"]]
        self.layout = self._layout()
        lay = exp["layout"]
        if (self.layout["q"] != lay["q"] or self.layout["v"] != lay["v"]
                or self.layout["tau"] != lay["tau"] or self.layout["f"] != lay["f"]
                or self.layout["n"] != lay["n"]):
            raise ValueError("the oracle's variable layout differs from the export")
        self.scale = np.array(exp["scales"])
        self._check_scales_and_bounds()
        self._build()

    def _layout(self):
        off = 0
        q, v, tau, f = [], [], [], []
        for k in range(self.n + 1):
            q.append(off)
            off += NQ
            v.append(off)
            off += NQ
            if k < self.n:
                tau.append(off)
                off += NJ
                fk = [None, None]
                for leg in range(2):
                    if self.stances[k][leg]:
                        fk[leg] = off
                        off += 2
                f.append(fk)
        return {"q": q, "v": v, "tau": tau, "f": f, "n": off}

    def _check_scales_and_bounds(self):
        """Scales and bounds rebuilt from the parameters must equal the export's."""
        em, st, L = self.exp["model"], self.st, self.layout
        n = L["n"]
        s = np.ones(n)
        lo, hi = np.full(n, -np.inf), np.full(n, np.inf)
        for k in range(self.n + 1):
            for j in range(NJ):
                rng = em["hip_range"] if j % 2 == 0 else em["knee_range"]
                lo[L["q"][k] + 3 + j], hi[L["q"][k] + 3 + j] = rng
                lo[L["v"][k] + 3 + j], hi[L["v"][k] + 3 + j] = -em["qd_max"], em["qd_max"]
            if k < self.n:
                for j in range(NJ):
                    s[L["tau"][k] + j] = em["tau_max"]
                    lo[L["tau"][k] + j], hi[L["tau"][k] + j] = -em["tau_max"], em["tau_max"]
                for o in L["f"][k]:
                    if o is not None:
                        s[o] = s[o + 1] = em["weight"]
                        lo[o + 1] = st["f_min"]
                        hi[o + 1] = st["f_max_body_weights"] * em["weight"]
        lo, hi = lo / s, hi / s
        nz = lambda a: np.array([np.inf if x is None else x for x in a])  # noqa: E731
        elo = -nz([None if x is None else -x for x in self.exp["lower_bounds_scaled"]])
        ehi = nz(self.exp["upper_bounds_scaled"])
        if not (np.array_equal(s, self.scale) and np.array_equal(lo, elo)
                and np.array_equal(hi, ehi)):
            raise ValueError("scales or bounds rebuilt from the parameters differ from the export")
        self.lbx, self.ubx = lo, hi
        self.obj_scale = 1.0 / (self.n * st["w_tau"] * em["tau_max"] ** 2)
        if abs(self.obj_scale - self.exp["obj_scale"]) > 1e-15 * self.obj_scale:
            raise ValueError("objective scale differs")

    def _build(self):
        exp, st, L, m = self.exp, self.st, self.layout, self.m
        em = exp["model"]
        N, h = self.n, st["dt"]
        W = m.weight
        y = ca.SX.sym("y", L["n"])
        x = y * ca.DM(self.scale)
        Q = [x[L["q"][k]:L["q"][k] + NQ] for k in range(N + 1)]
        Vv = [x[L["v"][k]:L["v"][k] + NQ] for k in range(N + 1)]
        eq, ineq = [], []
        # Dynamics per step.
        for k in range(N):
            eq.append((Q[k + 1] - Q[k]) / h - Vv[k + 1])
            acc = (Vv[k + 1] - Vv[k]) / h
            vbar = 0.5 * (Vv[k] + Vv[k + 1])
            r = m.id_fun(Q[k], vbar, acc)
            tau = x[L["tau"][k]:L["tau"][k] + NJ]
            r = r - ca.vertcat(0, 0, 0, tau)
            for leg in range(2):
                o = L["f"][k][leg]
                if o is not None:
                    r = r - m.jcf[leg](Q[k], x[o:o + 2])
            eq.append(r / W)
        # Kinematic rows per knot, in the Rust order.
        kind = exp["boundary"]["kind"]
        fixed = (lambda k: k == N) if kind in ("periodic", "start") else (lambda k: k == 0)
        targets = [[0.0, 0.0], [-exp["foot_distance"], 0.0]]
        c, rk, rh, rf = st["terrain_clearance"], em["knee_radius"], em["hip_radius"], em["foot_radius"]
        hl, hh = em["trunk_half"]
        margin, sep = st["trunk_margin"], st["leg_separation"]
        kin_eq, kin_in = [], []
        for k in range(N + 1):
            if fixed(k):
                continue
            q = Q[k]
            p = m.points(q)
            base = ca.vertcat(q[0], q[1])
            for leg in range(2):
                before = k > 0 and self.stances[k - 1][leg]
                after = k < N and self.stances[k][leg]
                cw = p["contact"][leg]
                if before or after:
                    kin_eq += [cw[0] - targets[leg][0], cw[1] - targets[leg][1]]
                else:
                    kin_in.append(-cw[1])
            for leg in range(2):
                kin_in.append(-p["knee"][leg][1] + rk + c)
                kin_in.append(-p["hip"][leg][1] + rh + c)
                corner = base + rot(q[2], hl if leg == 0 else -hl, -hh)
                kin_in.append(-corner[1] + c)
                kin_in.append(p["knee_body"][leg][1] + hh + rk + margin)
                kin_in.append(p["foot_body"][leg][1] + hh + rf + margin)
            rad = {"knee_body": rk, "foot_body": rf}
            for fa in ("knee_body", "foot_body"):
                for ra in ("knee_body", "foot_body"):
                    kin_in.append(-p[fa][0][0] + p[ra][1][0] + rad[fa] + rad[ra] + sep)
        # Linear rows (physical units, as in the Rust code).
        lin_eq = []
        b = exp["boundary"]
        stand = exp["stand_q"]
        if kind == "periodic":
            for i in range(NQ):
                lin_eq.append(Q[N][i] - Q[0][i] - (b["distance"] if i == 0 else 0.0))
            for i in range(NQ):
                lin_eq.append(Vv[N][i] - Vv[0][i])
        elif kind == "start":
            lin_eq += [Q[0][i] - stand[i] for i in range(3)]
            lin_eq += [Vv[0][i] for i in range(NQ)]
            for i in range(NQ):
                lin_eq += [Q[N][i] - b["end"]["q"][i], Vv[N][i] - b["end"]["v"][i]]
        else:
            for i in range(NQ):
                lin_eq += [Q[0][i] - b["start"]["q"][i], Vv[0][i] - b["start"]["v"][i]]
            lin_eq += [Q[N][i] - stand[i] for i in range(3)]
            for i in range(NQ):
                lin_eq += [Vv[N][i], Vv[N - 1][i]]
        if self.stances[N - 1] == (False, False):
            first = max(N + 1 - st["prelanding_knots"], 0)
            last = N - 1 if kind == "start" else N
            for k in range(first, last + 1):
                lin_eq += [Vv[k][3 + j] for j in range(NJ)]
        lin_in = []
        for k in range(N):
            for o in L["f"][k]:
                if o is not None:
                    lin_in += [x[o] - st["mu"] * x[o + 1], -x[o] - st["mu"] * x[o + 1]]
        # Objective.
        cost = 0
        for k in range(N):
            qj = Q[k][3:]
            tau = x[L["tau"][k]:L["tau"][k] + NJ]
            cost += st["w_q"] * ca.sumsqr(qj - ca.DM(st["q_ref"])) + st["w_tau"] * ca.sumsqr(tau)
        reg = 0
        for k in range(N):
            reg += st["w_acc"] / h * ca.sumsqr(Vv[k + 1][3:] - Vv[k][3:])
        if st["w_force_rate"] != 0.0:
            for k in range(N):
                for leg in range(2):
                    a = L["f"][k][leg]
                    if a is not None and k + 1 < N:
                        bb = L["f"][k + 1][leg]
                        fa = x[a:a + 2] / W
                        fb = x[bb:bb + 2] / W if bb is not None else 0
                        reg += st["w_force_rate"] * ca.sumsqr(fb - fa)
        self.y = y
        self.g_eq = ca.vertcat(*eq, *kin_eq, *lin_eq)
        self.g_in = ca.vertcat(*kin_in, *lin_in)
        self.m_eq, self.m_in = self.g_eq.shape[0], self.g_in.shape[0]
        d = exp["dims"]
        if (self.m_eq, self.m_in, L["n"]) != (d["m_eq"], d["m_in"], d["n"]):
            raise ValueError(f"sizes differ: oracle n={L['n']} m_eq={self.m_eq} m_in={self.m_in}, "
                             f"export {d}")
        self.obj = self.obj_scale * (cost + reg)
        self.g = ca.vertcat(self.g_eq, self.g_in)
        self.lbg = np.concatenate([np.zeros(self.m_eq), np.full(self.m_in, -np.inf)])
        self.ubg = np.zeros(self.m_eq + self.m_in)
        self.fun = ca.Function("eval", [y], [self.obj, self.g, cost, reg])
        self.grad = ca.Function("grad", [y], [ca.gradient(self.obj, y), ca.jacobian(self.g, y)])

    # -- helpers --
    def scaled(self, xphys):
        return np.asarray(xphys) / self.scale

    def evaluate(self, yv):
        obj, g, cost, reg = self.fun(yv)
        g = np.array(g).ravel()
        return float(obj), g, float(cost), float(reg)

    def violation(self, yv, g=None):
        if g is None:
            g = self.evaluate(yv)[1]
        v = max(np.abs(g[:self.m_eq]).max(), max(g[self.m_eq:].max(), 0.0))
        vb = max(np.maximum(self.lbx - yv, 0).max(), np.maximum(yv - self.ubx, 0).max())
        return float(max(v, vb))

    def solve(self, y0, lam_g0=None, lam_x0=None, warm=None, max_iter=3000, print_level=0,
              per_iteration=False, tol=1e-6, constr_viol_tol=1e-8, bound_relax=None):
        # Tolerances as the SQP's: tol_opt = tol_compl = 1e-6, tol_feas = 1e-8.
        opts = {
            "ipopt.tol": tol,
            "ipopt.constr_viol_tol": constr_viol_tol,
            "ipopt.compl_inf_tol": tol,
            "ipopt.dual_inf_tol": tol,
            "ipopt.max_iter": max_iter,
            "ipopt.nlp_scaling_method": "none",  # the problem is the Rust one, scaled as it is
            "ipopt.print_level": print_level,
            "ipopt.linear_solver": "mumps",
            "ipopt.sb": "yes",  # no banner on stdout, which carries the JSON report
            "print_time": False,
        }
        if warm == "multipliers":  # primal and dual start from a KKT point
            opts.update({
                "ipopt.warm_start_init_point": "yes",
                "ipopt.warm_start_bound_push": 1e-9,
                "ipopt.warm_start_bound_frac": 1e-9,
                "ipopt.warm_start_slack_bound_push": 1e-9,
                "ipopt.warm_start_slack_bound_frac": 1e-9,
                "ipopt.warm_start_mult_bound_push": 1e-9,
                "ipopt.mu_init": 1e-9,
                "ipopt.bound_relax_factor": 0.0,
            })
        elif warm == "primal":  # primal only: IPOPT's own multiplier estimates
            opts.update({
                "ipopt.bound_push": 1e-9,
                "ipopt.bound_frac": 1e-9,
                "ipopt.slack_bound_push": 1e-9,
                "ipopt.slack_bound_frac": 1e-9,
                "ipopt.mu_init": 1e-9,
                "ipopt.bound_relax_factor": 0.0,
                "ipopt.bound_mult_init_method": "mu-based",
                "ipopt.constr_mult_init_max": 1e6,
            })
        if bound_relax is not None:
            opts["ipopt.bound_relax_factor"] = bound_relax
        t0 = time.perf_counter()
        solver = ca.nlpsol("ipopt", "ipopt", {"x": self.y, "f": self.obj, "g": self.g}, opts)
        t_build = time.perf_counter() - t0
        args = dict(x0=y0, lbx=self.lbx, ubx=self.ubx, lbg=self.lbg, ubg=self.ubg)
        if lam_g0 is not None:
            args["lam_g0"] = lam_g0
        if lam_x0 is not None:
            args["lam_x0"] = lam_x0
        t0 = time.perf_counter()
        sol = solver(**args)
        t_solve = time.perf_counter() - t0
        stats = solver.stats()
        yv = np.array(sol["x"]).ravel()
        obj, g, cost, reg = self.evaluate(yv)
        return {
            "status": stats["return_status"],
            "success": bool(stats["success"]),
            "iterations": int(stats["iter_count"]),
            "objective": obj,
            "cost": cost,
            "regularization": reg,
            "constraint_violation": self.violation(yv, g),
            "wall_time_s": t_solve,
            "build_time_s": t_build,
            # CasADi's evaluation of f, g, their derivatives and the Hessian of the
            # Lagrangian; the rest of wall_time_s is IPOPT itself (MUMPS, line search).
            "eval_time_s": float(sum(stats.get(f"t_wall_nlp_{k}", 0.0)
                                     for k in ("f", "g", "grad_f", "jac_g", "hess_l"))),
            "per_iteration": {k: [float(v) for v in stats["iterations"][k]]
                              for k in ("inf_pr", "inf_du", "mu", "obj")
                              if k in stats.get("iterations", {})} if per_iteration else None,
            "y": yv,
        }

    def bound_multipliers(self, yv, lam_g):
        """lam_x = -(grad f + J^T lam_g): the bound multipliers that make the
        Lagrangian stationary (CasADi's sign: positive at an upper bound)."""
        gf, jac = self.grad(yv)
        return -(np.array(gf).ravel() + np.array(jac.T @ ca.DM(lam_g)).ravel())


def rows_vs_rust(p, yv, ref):
    obj, g, cost, reg = p.evaluate(yv)
    rg = np.array(ref["constraints"])
    rel = lambda a, b: abs(a - b) / max(abs(b), 1e-300) if b != 0 else abs(a)  # noqa: E731
    return {
        "objective_rel_diff": rel(obj, ref["objective"]),
        "cost_rel_diff": rel(cost, ref["cost"]),
        "regularization_rel_diff": rel(reg, ref["regularization"]),
        "rows_max_abs_diff": float(np.abs(g - rg).max()),
    }


def build(path):
    with open(path) as fh:
        exp = json.load(fh)
    t0 = time.perf_counter()
    p = Problem(exp)
    log(f"oracle built in {time.perf_counter() - t0:.2f} s: n={p.layout['n']} "
        f"m_eq={p.m_eq} m_in={p.m_in}")
    return exp, p


def identity_report(exp, p):
    """How the oracle's problem compares with the Rust one (data and rows)."""
    rep = {"model_param_max_diff": p.m.model_diff}
    xs = np.array(exp["stored"]["x"]) if "x" in exp["stored"] else None
    if xs is not None:
        L = p.layout
        states = []
        for k in range(p.n):
            q = xs[L["q"][k]:L["q"][k] + NQ]
            v0, v1 = xs[L["v"][k]:L["v"][k] + NQ], xs[L["v"][k + 1]:L["v"][k + 1] + NQ]
            states.append((q, 0.5 * (v0 + v1), (v1 - v0) / p.st["dt"]))
        rep["inverse_dynamics_vs_pinocchio_rnea_max_abs"] = check_against_pinocchio(p.m, states)
    rep["at_initial_guess"] = rows_vs_rust(p, p.scaled(exp["initial_guess_x"]),
                                           exp["reference"]["at_initial_guess"])
    if "at_stored_solution" in exp["reference"]:
        rep["at_stored_solution"] = rows_vs_rust(p, p.scaled(xs),
                                                 exp["reference"]["at_stored_solution"])
    return rep


def check_kkt(path, rel_tol=1e-6, max_iters=10, primal_only=False):
    exp, p = build(path)
    rep = {"problem": path, "kind": exp["kind"], "distance": exp["distance"],
           "load_average": os.getloadavg()}
    rep["identity"] = identity_report(exp, p)
    ys = p.scaled(exp["stored"]["x"])
    obj0 = p.evaluate(ys)[0]
    rep["stored"] = {"objective": obj0, "constraint_violation": p.violation(ys),
                     "rust_objective": exp["stored"]["objective"]}
    lam_g = None
    if "sqp" in exp:
        same = float(np.abs(np.array(exp["sqp"]["x"]) - np.array(exp["stored"]["x"])).max())
        rep["sqp_resolve_vs_stored_max_abs"] = same
        lam_g = np.array(exp["sqp"]["y"])
    if primal_only:
        lam_g = None
    lam_x = p.bound_multipliers(ys, lam_g) if lam_g is not None else None
    rep["started_with"] = "primal and SQP multipliers" if lam_g is not None else "primal only"
    r = p.solve(ys, lam_g0=lam_g, lam_x0=lam_x,
                warm="multipliers" if lam_g is not None else "primal", per_iteration=True)
    yv = r.pop("y")
    r["objective_rel_change"] = abs(r["objective"] - obj0) / abs(obj0)
    r["max_abs_step_from_stored"] = float(np.abs(yv - ys).max())
    rep["ipopt_from_stored"] = r
    ident = rep["identity"]
    ok = (r["success"] and r["iterations"] <= max_iters and r["objective_rel_change"] <= rel_tol
          and r["constraint_violation"] <= 1e-8
          and ident["at_stored_solution"]["rows_max_abs_diff"] <= 1e-8
          and ident["at_stored_solution"]["objective_rel_diff"] <= 1e-12)
    rep["pass"] = bool(ok)
    log(f"IPOPT from the stored solution: {r['status']}, {r['iterations']} iterations, "
        f"objective {r['objective']:.12g} (stored {obj0:.12g}, rel. change "
        f"{r['objective_rel_change']:.2e}), violation {r['constraint_violation']:.2e}, "
        f"{r['wall_time_s']:.2f} s -> {'PASS' if ok else 'FAIL'}")
    return rep


def cold(path, tol=1e-6, constr_viol_tol=1e-8, bound_relax=None):
    exp, p = build(path)
    rep = {"problem": path, "kind": exp["kind"], "distance": exp["distance"]}
    rep["identity"] = identity_report(exp, p)
    y0 = p.scaled(exp["initial_guess_x"])
    la0 = os.getloadavg()
    r = p.solve(y0, tol=tol, constr_viol_tol=constr_viol_tol, bound_relax=bound_relax)
    r["tol"], r["constr_viol_tol"], r["bound_relax_factor"] = tol, constr_viol_tol, bound_relax
    yv = r.pop("y")
    r["load_average_before"] = la0
    rep["ipopt_cold"] = r
    if "sqp" in exp:
        s = exp["sqp"]
        ysq = p.scaled(s["x"])
        rep["sqp_cold"] = {k: s[k] for k in ("status", "iterations", "objective", "cost",
                                             "regularization", "wall_time_s",
                                             "constraint_violation")}
        rep["sqp_cold"]["objective_in_oracle"] = p.evaluate(ysq)[0]
        rep["sqp_cold"]["violation_in_oracle"] = p.violation(ysq)
        rep["max_abs_diff_ipopt_vs_sqp_scaled"] = float(np.abs(yv - ysq).max())
        rep["objective_rel_diff_ipopt_vs_sqp"] = (r["objective"] - s["objective"]) / abs(s["objective"])
    return rep


def compare(gaitgen, distances, tol=1e-6):
    rows = []
    for d in distances:
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, f"p{d}.json")
            la = os.getloadavg()
            subprocess.run([gaitgen, "export-problem", "--distance", str(d), "--solve",
                            "--out", path], check=True)
            rep = cold(path, tol)
            rep["load_average_before_sqp"] = la
            rows.append(rep)
    log(f"IPOPT tol {tol:g} (constr_viol_tol 1e-8); load average before: "
        f"{rows[0]['load_average_before_sqp']}, after: {os.getloadavg()}")
    log(f"{'D (m)':>6} | {'SQP obj':>14} {'it':>4} {'wall s':>7} | {'IPOPT obj':>14} {'it':>4} "
        f"{'wall s':>7} {'eval s':>7} {'status':>16} | rel. diff   max|dy|")
    for r in rows:
        s, i = r["sqp_cold"], r["ipopt_cold"]
        log(f"{r['distance']:>6.2f} | {s['objective']:>14.10f} {s['iterations']:>4} "
            f"{s['wall_time_s']:>7.3f} | {i['objective']:>14.10f} {i['iterations']:>4} "
            f"{i['wall_time_s']:>7.3f} {i['eval_time_s']:>7.3f} {i['status']:>16} | {r['objective_rel_diff_ipopt_vs_sqp']:+.2e} "
            f"{r['max_abs_diff_ipopt_vs_sqp_scaled']:.2e}")
    return {"rows": rows, "load_average_after": os.getloadavg()}


def library(gaitgen, distances, kinds, primal_only):
    """Check (a) for every library gait: one line each."""
    rows = []
    for d in distances:
        for kind in kinds:
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, f"{kind}_{d}.json")
                cmd = [gaitgen, "export-problem", "--kind", kind, "--distance", str(d),
                       "--out", path]
                if not primal_only:
                    cmd.append("--solve")
                subprocess.run(cmd, check=True)
                rep = check_kkt(path, primal_only=primal_only)
            r = rep["ipopt_from_stored"]
            rows.append({"kind": kind, "distance": d, "pass": rep["pass"],
                         "started_with": rep["started_with"],
                         "iterations": r["iterations"], "status": r["status"],
                         "objective_stored": rep["stored"]["objective"],
                         "objective_ipopt": r["objective"],
                         "objective_rel_change": r["objective_rel_change"],
                         "constraint_violation": r["constraint_violation"],
                         "rows_max_abs_diff": rep["identity"]["at_stored_solution"]["rows_max_abs_diff"]})
    log(f"{'gait':>14} | {'it':>3} {'stored obj':>15} {'IPOPT obj':>15} {'rel. change':>11} "
        f"{'violation':>9} | rows diff")
    for r in rows:
        log(f"{r['kind']:>8} {r['distance']:.2f} | {r['iterations']:>3} {r['objective_stored']:>15.12f} "
            f"{r['objective_ipopt']:>15.12f} {r['objective_rel_change']:>11.2e} "
            f"{r['constraint_violation']:>9.1e} | {r['rows_max_abs_diff']:.1e} "
            f"{'PASS' if r['pass'] else 'FAIL'}")
    return {"rows": rows, "pass": all(r["pass"] for r in rows), "load_average": os.getloadavg()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("check-kkt")
    a.add_argument("problem")
    a.add_argument("--primal-only", action="store_true",
                   help="ignore the SQP multipliers of the export: IPOPT estimates its own")
    b = sub.add_parser("cold")
    b.add_argument("problem")
    b.add_argument("--tol", type=float, default=1e-6)
    b.add_argument("--constr-viol-tol", type=float, default=1e-8)
    b.add_argument("--bound-relax-factor", type=float, default=None,
                   help="IPOPT's bound relaxation (default: IPOPT's 1e-8)")
    c = sub.add_parser("compare")
    c.add_argument("--gaitgen", required=True)
    c.add_argument("distances", nargs="+", type=float)
    c.add_argument("--tol", type=float, default=1e-6)
    e = sub.add_parser("library")
    e.add_argument("--gaitgen", required=True)
    e.add_argument("--primal-only", action="store_true")
    e.add_argument("--kinds", nargs="+", default=["periodic", "start", "stop"],
                   choices=["periodic", "start", "stop"])
    e.add_argument("distances", nargs="*", type=float, default=[0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
    args = ap.parse_args()
    try:
        if args.cmd == "check-kkt":
            rep = check_kkt(args.problem, primal_only=args.primal_only)
        elif args.cmd == "cold":
            rep = cold(args.problem, args.tol, args.constr_viol_tol, args.bound_relax_factor)
        elif args.cmd == "library":
            rep = library(args.gaitgen, args.distances, args.kinds, args.primal_only)
        else:
            rep = compare(args.gaitgen, args.distances, args.tol)
    except Exception as exc:  # noqa: BLE001 - reported as JSON
        import traceback
        traceback.print_exc()
        print(json.dumps({"error": f"{type(exc).__name__}: {exc}"}))
        sys.exit(2)
    rep["casadi_version"] = ca.__version__
    print(json.dumps(rep, indent=1))
    if args.cmd in ("check-kkt", "library") and not rep["pass"]:
        sys.exit(1)


if __name__ == "__main__":
    main()
