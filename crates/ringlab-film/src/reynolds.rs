//! Averaged Reynolds equation across the ring face with mass-conserving (JFO, Elrod–Adams)
//! or Swift–Stieber (Reynolds) cavitation, on the profile's nodes (finite volumes).
//!
//! Mass balance of the control volume around interior node i (faces j = i−½, i+½):
//!   F_{i+½} − F_{i−½} + V_i (θ_i h_i − θ_i⁰ h_i⁰)/Δt = 0,
//!   F_j = −φ_x h_j³/(12η) (p_{j+1} − p_j)/Δξ_j + (U/2)(h_j + w σ Φ_s) θ_up(j),
//! with the face gap h_j the mean of its two nodes and θ taken upwind (stable transport of
//! the partial film; in full film θ = 1 and the scheme is second order). Complementarity:
//! p_i ≥ p_lb,i, θ_i ≤ 1, (p_i − p_lb,i)(1 − θ_i) = 0. Solved by an active-set (semi-smooth
//! Newton) iteration: for a fixed set of full-film nodes the system is linear and
//! tridiagonal, with p the unknown at full nodes and θ at cavitated ones. The Swift–Stieber
//! mode drops the mass balance at cavitated nodes (p = p_lb, film assumed full).

use crate::flow_factors::{phi_s, PhiX};

/// Cavitation model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Cavitation {
    /// Jakobsson–Floberg–Olsson mass-conserving (Elrod–Adams p–θ complementarity).
    Jfo,
    /// Swift–Stieber (Reynolds) condition: p ≥ p_cav, film rupture without mass balance.
    Reynolds,
}

/// Inputs of one Reynolds solve (everything but the gap lives here; the gap is in the workspace).
#[derive(Debug, Clone, Copy)]
pub struct ReynoldsInput {
    pub u_m_s: f64,
    pub viscosity_pa_s: f64,
    pub p_bottom_pa: f64,
    pub p_top_pa: f64,
    /// Cavity pressure, already limited to ≤ min(p_bottom, p_top).
    pub p_cav_pa: f64,
    /// Composite roughness for the flow factors (0 = smooth Reynolds).
    pub sigma_m: f64,
    pub flow_factors: bool,
    /// Variance-ratio weight w = Vr_liner − Vr_ring of the shear flow term.
    pub shear_flow_weight: f64,
    /// Oil film thickness on the liner ahead of the inlet (None = flooded).
    pub supply_m: Option<f64>,
    /// 1/Δt for the squeeze term; 0 for a steady solve.
    pub inv_dt: f64,
    pub cavitation: Cavitation,
}

/// Which gas a partially filled node is vented to (its lower pressure bound).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Vent {
    /// Enclosed by full film: the cavity pressure.
    Enclosed,
    /// Connected to the bottom edge: max(p_bottom, p_cav).
    Bottom,
    /// Connected to the top edge: max(p_top, p_cav).
    Top,
    /// No full film anywhere: linear between the gas pressures.
    Through,
}

/// Why a Reynolds solve failed.
#[derive(Debug, Clone, PartialEq)]
pub enum ReynoldsFailure {
    /// The tridiagonal system had a zero or non-finite pivot.
    Singular { row: usize },
    /// The active set did not settle.
    ActiveSet { iterations: usize, violation: f64 },
}

/// Scratch space and solution of the Reynolds solver; allocate once per conjunction.
#[derive(Debug, Clone)]
pub struct ReynoldsWorkspace {
    n: usize,
    /// Total gap at the nodes (set by the caller before [`ReynoldsWorkspace::solve`]).
    pub h: Vec<f64>,
    /// Previous-step film content θ⁰h⁰ at the nodes (for the squeeze term).
    pub mass_old: Vec<f64>,
    /// Pressure at the nodes (solution), Pa.
    pub p: Vec<f64>,
    /// Fill fraction at the nodes (solution).
    pub theta: Vec<f64>,
    /// Full-film flag per node (warm-started from the previous solve).
    pub full: Vec<bool>,
    lb: Vec<f64>,
    xi: Vec<f64>,
    xi_last: f64,
    starved: bool,
    /// Venting class of each node for the lower bound (see [`ReynoldsWorkspace::vent_from_solution`]).
    pub vent: Vec<Vent>,
    c: Vec<f64>,
    /// Conductance in use: c, or 0 on faces between two partially filled nodes.
    ce: Vec<f64>,
    /// Whether each face conducts Poiseuille flow (see [`ReynoldsWorkspace::vent_from_solution`]).
    pub open: Vec<bool>,
    a: Vec<f64>,
    vol: Vec<f64>,
    dxi: Vec<f64>,
    lo: Vec<f64>,
    di: Vec<f64>,
    up: Vec<f64>,
    rhs: Vec<f64>,
    /// Per node for the current active set: p = kp + sp·x and θ = kt + st·x with x the
    /// node's unknown (p at a full node, θ at a cavitated one; none at the edges).
    kp: Vec<f64>,
    sp: Vec<f64>,
    kt: Vec<f64>,
    st: Vec<f64>,
    /// Largest |p| of the last linear solve.
    p_abs_max: f64,
    /// Flux entering through the inlet edge and leaving through the outlet edge, m²/s
    /// (inlet = bottom edge for U ≥ 0, top edge for U < 0).
    pub flow_in: f64,
    pub flow_out: f64,
    /// Rate of change of the film content Σ V (θh − θ⁰h⁰)/Δt, m²/s.
    pub stored_rate: f64,
    /// Active-set iterations of the last solve.
    pub iterations: usize,
    /// Work done since the workspace was made: Reynolds solves and linear (tridiagonal)
    /// solves (for benchmarks and the cost notes in docs/benchmarks/film.md).
    pub solves: u64,
    pub linear_solves: u64,
    /// Largest θ − 1 accepted at a cavitated node by the relaxed ending of the last solve
    /// (0 when the active set settled exactly); see [`ReynoldsWorkspace::solve`].
    pub theta_excess: f64,
    /// The solve is the cycle driver's last resort (Swift–Stieber after every mass-conserving
    /// attempt failed): a cycling active set is accepted up to [`LAST_RESORT_VIOLATION_MAX`]
    /// instead of 1e-6, and the violation is reported (`theta_excess`).
    pub last_resort: bool,
    /// Solves whose active set was accepted above 1e-6 as a last resort, and the largest
    /// violation so accepted (the caller resets them; the load balance solves many times).
    pub loose_accepts: u64,
    pub max_loose_violation: f64,
}

/// Largest complementarity violation (relative to the pressure scale 1 + max gas pressure,
/// or to the flux scale) at which a cycling Swift–Stieber active set of the last-resort step
/// is accepted. At 80 bar of gas pressure 1e-4 is a node 800 Pa below the cavity pressure,
/// against film pressures of tens of MPa: a load error of order 1e-5, in a step that already
/// does not conserve mass. Every such step is counted and reported.
pub const LAST_RESORT_VIOLATION_MAX: f64 = 1e-4;

/// Most negative fill a cavitated node may end with (round-off of the linear solve).
pub const THETA_DEFICIT_MAX: f64 = 1e-6;

/// Largest over-fill θ − 1 the relaxed ending of the active-set iteration accepts. The
/// cycling seen on the coupled cycle's inputs leaves ~1e-3; a node at θ = 1 + ε holds a
/// pressure rise of order ε·(Couette flux)/(conductance) that the solve does not resolve.
pub const THETA_EXCESS_MAX: f64 = 0.05;

impl ReynoldsWorkspace {
    /// Workspace for a profile with node positions `xi`.
    pub fn new(xi: &[f64]) -> Self {
        let n = xi.len();
        let dxi: Vec<f64> = xi.windows(2).map(|w| w[1] - w[0]).collect();
        let mut vol = vec![0.0; n];
        for i in 1..n - 1 {
            vol[i] = 0.5 * (dxi[i - 1] + dxi[i]);
        }
        let z = vec![0.0; n];
        ReynoldsWorkspace {
            n,
            h: z.clone(),
            mass_old: z.clone(),
            p: z.clone(),
            theta: vec![1.0; n],
            full: vec![true; n],
            lb: z.clone(),
            xi: xi.to_vec(),
            xi_last: xi[n - 1],
            starved: false,
            vent: vec![Vent::Enclosed; n],
            c: vec![0.0; n - 1],
            ce: vec![0.0; n - 1],
            open: vec![true; n - 1],
            a: vec![0.0; n - 1],
            vol,
            dxi,
            lo: z.clone(),
            di: z.clone(),
            up: z.clone(),
            rhs: z.clone(),
            kp: z.clone(),
            sp: z.clone(),
            kt: z.clone(),
            st: z,
            p_abs_max: 0.0,
            flow_in: 0.0,
            flow_out: 0.0,
            stored_rate: 0.0,
            iterations: 0,
            solves: 0,
            linear_solves: 0,
            theta_excess: 0.0,
            last_resort: false,
            loose_accepts: 0,
            max_loose_violation: 0.0,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.n
    }
    /// Always false; for clippy.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Face flux F_j (m²/s, along +ξ) of the current solution.
    pub fn face_flux(&self, j: usize, u: f64) -> f64 {
        let up = if u >= 0.0 { j } else { j + 1 };
        -self.ce[j] * (self.p[j + 1] - self.p[j]) + self.a[j] * self.theta[up]
    }

    /// Coefficients, bounds and inlet fill for the current gap `self.h`.
    fn prepare(&mut self, inp: &ReynoldsInput) {
        let n = self.n;
        let ff = inp.flow_factors && inp.sigma_m > 0.0;
        let k = 1.0 / (12.0 * inp.viscosity_pa_s);
        let half_u = 0.5 * inp.u_m_s;
        let faces = self.c.iter_mut().zip(self.a.iter_mut()).zip(self.h.windows(2)).zip(&self.dxi);
        if ff {
            let phi_x = PhiX::table();
            let inv_sigma = 1.0 / inp.sigma_m;
            let w = inp.shear_flow_weight;
            for (((c, a), h), dx) in faces {
                let hf = 0.5 * (h[0] + h[1]);
                let hs = hf * inv_sigma;
                let shear = if w != 0.0 { w * inp.sigma_m * phi_s(hs) } else { 0.0 };
                *c = phi_x.at(hs) * hf * hf * hf * k / dx;
                *a = half_u * (hf + shear);
            }
        } else {
            for (((c, a), h), dx) in faces {
                let hf = 0.5 * (h[0] + h[1]);
                *c = hf * hf * hf * k / dx;
                *a = half_u * hf;
            }
        }
        let u = inp.u_m_s;
        // inlet fill from the supply film: U h_oil = a θ at the inlet face
        let (inlet, inlet_face) = if u >= 0.0 { (0, 0) } else { (n - 1, n - 2) };
        let outlet = n - 1 - inlet;
        let theta_in = match inp.supply_m {
            Some(h_oil) if u != 0.0 && self.a[inlet_face] != 0.0 => (u * h_oil / self.a[inlet_face]).clamp(0.0, 1.0),
            _ => 1.0,
        };
        self.theta[inlet] = theta_in;
        self.theta[outlet] = 1.0;
        self.p[0] = inp.p_bottom_pa;
        self.p[n - 1] = inp.p_top_pa;
        self.starved = theta_in < 1.0;
        let (pb, pt, pc) = (inp.p_bottom_pa, inp.p_top_pa, inp.p_cav_pa);
        let b = self.xi_last;
        for i in 1..n - 1 {
            self.lb[i] = match self.vent[i] {
                Vent::Enclosed => pc,
                Vent::Bottom => pb.max(pc),
                Vent::Top => pt.max(pc),
                Vent::Through => pb + (pt - pb) * self.xi[i] / b,
            };
        }
    }

    /// Classify the partially filled runs of the current solution for the lower bounds of
    /// the next solve ("open" cavitation, lagged by one step so that each solve is an LCP
    /// with fixed bounds and the carried load stays continuous in h_min): a run of
    /// partially filled nodes reaching an edge is vented to that edge's gas — the outlet
    /// edge always, the inlet edge when the inlet is starved (a flooded inlet is sealed by
    /// oil); at U = 0 both edges count as outlets. Cavities enclosed by full film keep p_cav.
    /// With no full-film node gas passes the whole face: the bound is linear between the
    /// gas pressures. Returns whether any class changed.
    pub fn vent_from_solution(&mut self, u: f64) -> bool {
        let n = self.n;
        let first = (1..n - 1).find(|&i| self.full[i]);
        let last = (1..n - 1).rev().find(|&i| self.full[i]);
        let bottom_vented = u <= 0.0 || self.starved;
        let top_vented = u >= 0.0 || self.starved;
        let mut changed = false;
        for i in 1..n - 1 {
            let v = match (first, last) {
                (Some(f), Some(l)) => {
                    if i < f && bottom_vented {
                        Vent::Bottom
                    } else if i > l && top_vented {
                        Vent::Top
                    } else {
                        Vent::Enclosed
                    }
                }
                _ => Vent::Through,
            };
            if v != self.vent[i] {
                self.vent[i] = v;
                changed = true;
            }
        }
        // No Poiseuille flow between two partially filled nodes: there the oil is carried in
        // striations by the liner (Couette) and the gas, not the oil, holds the pressure
        // (Elrod's switch function). Boundary nodes count as full unless starved. Lagged like
        // the bounds, so each solve keeps fixed coefficients.
        for j in 0..n - 1 {
            let full_at = |k: usize| if k == 0 || k == n - 1 { self.theta[k] >= 1.0 } else { self.full[k] };
            let o = full_at(j) || full_at(j + 1);
            if o != self.open[j] {
                self.open[j] = o;
                changed = true;
            }
        }
        changed
    }

    /// Assemble and solve the linear system for the current active set.
    fn solve_linear(&mut self, inp: &ReynoldsInput) -> Result<(), ReynoldsFailure> {
        let n = self.n;
        self.linear_solves += 1;
        let u = inp.u_m_s;
        let jfo = inp.cavitation == Cavitation::Jfo;
        // No Poiseuille flow across faces closed by `vent_from_solution` (between two
        // partially filled nodes of the previous solution).
        // A face reopens as soon as one of its nodes is full in the current iterate (a full
        // node needs its conductances; at the switch p = p_lb, so with equal bounds on both
        // sides the flux is continuous).
        {
            let (full, open, c, ce) = (&self.full[..n], &self.open[..n - 1], &self.c[..n - 1], &mut self.ce[..n - 1]);
            for j in 0..n - 1 {
                let now_full = (j != 0 && full[j]) || (j + 1 != n - 1 && full[j + 1]);
                ce[j] = if open[j] || now_full { c[j] } else { 0.0 };
            }
        }
        // each node's pressure and fill in terms of its unknown
        {
            let (full, lb, p, theta) = (&self.full[..n], &self.lb[..n], &self.p[..n], &self.theta[..n]);
            let (kp, sp, kt, st) = (&mut self.kp[..n], &mut self.sp[..n], &mut self.kt[..n], &mut self.st[..n]);
            for k in 0..n {
                let (a, b, c, d) = if k == 0 || k == n - 1 {
                    (p[k], 0.0, theta[k], 0.0)
                } else if full[k] {
                    (0.0, 1.0, 1.0, 0.0)
                } else if jfo {
                    (lb[k], 0.0, 0.0, 1.0)
                } else {
                    (lb[k], 0.0, 1.0, 0.0)
                };
                kp[k] = a;
                sp[k] = b;
                kt[k] = c;
                st[k] = d;
            }
        }
        // row i: F_{i+½} − F_{i−½} + V_i (θ_i h_i − θ⁰h⁰_i)/Δt = 0, with the Poiseuille part
        // from the conductances and the Couette part upwind
        let forward = u >= 0.0;
        {
            let (full, lb, ce, a, h, vol, mo) = (&self.full[..n], &self.lb[..n], &self.ce[..n - 1], &self.a[..n - 1], &self.h[..n], &self.vol[..n], &self.mass_old[..n]);
            let (kp, sp, kt, st) = (&self.kp[..n], &self.sp[..n], &self.kt[..n], &self.st[..n]);
            let (lo, di, up, rhs) = (&mut self.lo[..n - 2], &mut self.di[..n - 2], &mut self.up[..n - 2], &mut self.rhs[..n - 2]);
            let inv_dt = inp.inv_dt;
            for i in 1..n - 1 {
                let r = i - 1;
                if !full[i] && !jfo {
                    // Swift–Stieber: p fixed at the bound
                    lo[r] = 0.0;
                    up[r] = 0.0;
                    di[r] = 1.0;
                    rhs[r] = lb[i];
                    continue;
                }
                let s = vol[i] * inv_dt;
                let (cl, cr) = (ce[i - 1], ce[i]);
                let (c0, c1, c2) = (-cl, cl + cr, -cr);
                let (t0, t1, t2) = if forward { (-a[i - 1], a[i] + s * h[i], 0.0) } else { (0.0, -a[i - 1] + s * h[i], a[i]) };
                lo[r] = c0 * sp[i - 1] + t0 * st[i - 1];
                di[r] = c1 * sp[i] + t1 * st[i];
                up[r] = c2 * sp[i + 1] + t2 * st[i + 1];
                let mut konst = -s * mo[i];
                konst += c0 * kp[i - 1] + t0 * kt[i - 1];
                konst += c1 * kp[i] + t1 * kt[i];
                konst += c2 * kp[i + 1] + t2 * kt[i + 1];
                rhs[r] = -konst;
            }
        }
        // Thomas algorithm (in place: `up` becomes c', `rhs` becomes d' then x)
        let m = n - 2;
        {
            let (lo, di, up, rhs) = (&self.lo[..m], &self.di[..m], &mut self.up[..m], &mut self.rhs[..m]);
            let (mut up_prev, mut rhs_prev) = (0.0, 0.0);
            for r in 0..m {
                let denom = di[r] - lo[r] * up_prev;
                if denom == 0.0 || !denom.is_finite() {
                    return Err(ReynoldsFailure::Singular { row: r + 1 });
                }
                let inv = 1.0 / denom;
                up[r] *= inv;
                rhs[r] = (rhs[r] - lo[r] * rhs_prev) * inv;
                up_prev = up[r];
                rhs_prev = rhs[r];
            }
            for r in (0..m.saturating_sub(1)).rev() {
                rhs[r] -= up[r] * rhs[r + 1];
            }
        }
        let mut p_abs_max = self.p[0].abs().max(self.p[n - 1].abs());
        {
            let (kp, sp, kt, st, x) = (&self.kp[..n], &self.sp[..n], &self.kt[..n], &self.st[..n], &self.rhs[..n - 2]);
            let (p, theta) = (&mut self.p[..n], &mut self.theta[..n]);
            for i in 1..n - 1 {
                let xi = x[i - 1];
                p[i] = kp[i] + sp[i] * xi;
                theta[i] = kt[i] + st[i] * xi;
                p_abs_max = p_abs_max.max(p[i].abs());
            }
        }
        self.p_abs_max = p_abs_max;
        Ok(())
    }

    /// Mass residual of node i (out − in + storage) for the current p, θ.
    fn residual(&self, i: usize, inp: &ReynoldsInput) -> f64 {
        self.face_flux(i, inp.u_m_s) - self.face_flux(i - 1, inp.u_m_s)
            + self.vol[i] * inp.inv_dt * (self.theta[i] * self.h[i] - self.mass_old[i])
    }

    /// Solve for p and θ with the gap in `self.h` (and `self.mass_old` if `inv_dt > 0`).
    pub fn solve(&mut self, inp: &ReynoldsInput) -> Result<(), ReynoldsFailure> {
        let n = self.n;
        self.solves += 1;
        self.prepare(inp);
        let steady_no_transport = inp.u_m_s == 0.0 && inp.inv_dt == 0.0;
        if steady_no_transport {
            // pure Poiseuille between the gas pressures: never below the bound, all full
            self.full.iter_mut().for_each(|f| *f = true);
        }
        let p_scale = 1.0 + inp.p_bottom_pa.abs().max(inp.p_top_pa.abs());
        let max_iter = 40 + 2 * n;
        self.theta_excess = 0.0;
        let mut it = 0;
        // anti-cycling watch: the node flipped last in the one-at-a-time phase, and how many
        // consecutive iterations flipped that same node (it toggling = a 2-cycle)
        let (mut last_flip, mut same_flips) = (usize::MAX, 0usize);
        loop {
            self.solve_linear(inp)?;
            it += 1;
            let p_tol = 1e-10 * (p_scale + self.p_abs_max);
            // flux scale for the Swift–Stieber test
            let q_scale = inp.u_m_s.abs() * self.h[0] + self.c[0] * p_scale;
            let q_tol = 1e-12 * q_scale;
            let mut worst = 0.0f64;
            let mut worst_i = 0;
            let mut changes = 0;
            let single = it > 20;
            let jfo = inp.cavitation == Cavitation::Jfo;
            for i in 1..n - 1 {
                // cheap test first; the violation's size only where it is violated
                let violated = if self.full[i] {
                    self.p[i] < self.lb[i] - p_tol
                } else if jfo {
                    self.theta[i] > 1.0 + 1e-10
                } else {
                    self.residual(i, inp) < -q_tol
                };
                if violated {
                    let violation = if self.full[i] {
                        (self.lb[i] - self.p[i]) / p_scale - 1e-10
                    } else if jfo {
                        self.theta[i] - 1.0 - 1e-10
                    } else {
                        // net inflow into a node held at the bound: pressure must build there
                        -self.residual(i, inp) / q_scale
                    };
                    if single {
                        if violation > worst {
                            worst = violation;
                            worst_i = i;
                        }
                    } else {
                        self.full[i] = !self.full[i];
                    }
                    changes += 1;
                    worst = worst.max(violation);
                }
            }
            if single && changes > 0 {
                self.full[worst_i] = !self.full[worst_i];
                same_flips = if worst_i == last_flip { same_flips + 1 } else { 0 };
                last_flip = worst_i;
            }
            if changes == 0 {
                break;
            }
            // one node toggling back and forth for 6 iterations cannot settle: end now
            // rather than spending the whole budget
            let cycling = same_flips >= 6;
            let accept = if self.last_resort && inp.cavitation != Cavitation::Jfo { LAST_RESORT_VIOLATION_MAX } else { 1e-6 };
            if (it >= max_iter || cycling) && worst <= accept {
                if worst > 1e-6 {
                    self.loose_accepts += 1;
                    self.max_loose_violation = self.max_loose_violation.max(worst);
                }
                // cycling on violations at round-off level (relative to the pressure scale,
                // or θ − 1): complementarity holds to 1e-6, accept the iterate
                self.theta_excess = worst.max(f64::MIN_POSITIVE);
                it += 1;
                break;
            }
            if it >= max_iter || cycling {
                // The active set cycles: with the lagged face switching (a face between two
                // partial nodes reopens when one of them turns full) the discrete
                // complementarity problem can have no exact solution — a node over-fills
                // (θ > 1) when cavitated and drops below its bound (p < p_lb) when full.
                // End monotonically instead: cavitate every full node below its bound
                // (each pass only removes full nodes, so it ends within n passes). The
                // result conserves mass exactly and keeps p ≥ p_lb; it is accepted when the
                // remaining over-fill is small.
                if inp.cavitation == Cavitation::Jfo {
                    if let Some(excess) = self.relaxed_ending(inp, p_scale)? {
                        if excess <= THETA_EXCESS_MAX {
                            self.theta_excess = excess;
                            it += 1;
                            break;
                        }
                    }
                }
                return Err(ReynoldsFailure::ActiveSet { iterations: it, violation: worst });
            }
        }

        self.iterations = it;
        if inp.cavitation == Cavitation::Jfo {
            // a cavitated node that drained below empty (θ < 0) is no solution: Poiseuille
            // flow out of a cavity (pushed by its gas into a full neighbour at a lower
            // pressure) can take more than it holds. Report it so the step is re-solved
            // (substeps, then Swift–Stieber) instead of carrying the deficit on.
            if let Some(i) = (1..n - 1).find(|&i| !self.full[i] && self.theta[i] < -THETA_DEFICIT_MAX) {
                return Err(ReynoldsFailure::ActiveSet { iterations: it, violation: -self.theta[i] });
            }
        }
        let u = inp.u_m_s;
        let (f_bottom, f_top) = (self.face_flux(0, u), self.face_flux(n - 2, u));
        if u >= 0.0 {
            self.flow_in = f_bottom;
            self.flow_out = f_top;
        } else {
            self.flow_in = -f_top;
            self.flow_out = -f_bottom;
        }
        let mut stored = 0.0;
        if inp.inv_dt > 0.0 {
            for i in 1..n - 1 {
                stored += self.vol[i] * inp.inv_dt * (self.theta[i] * self.h[i] - self.mass_old[i]);
            }
        }
        self.stored_rate = stored;
        Ok(())
    }

    /// Monotone ending of a cycling active set (JFO): repeatedly turn full nodes below their
    /// bound into cavitated ones and re-solve. Returns the largest θ − 1 left, or None when a
    /// node drained (θ < 0), which is not accepted.
    fn relaxed_ending(&mut self, inp: &ReynoldsInput, p_scale: f64) -> Result<Option<f64>, ReynoldsFailure> {
        let n = self.n;
        for _ in 0..n {
            self.solve_linear(inp)?;
            let p_tol = 1e-10 * (p_scale + self.p.iter().fold(0.0f64, |m, v| m.max(v.abs())));
            let mut changed = false;
            for i in 1..n - 1 {
                if self.full[i] && self.p[i] < self.lb[i] - p_tol {
                    self.full[i] = false;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let mut excess = 0.0f64;
        for i in 1..n - 1 {
            if !self.full[i] {
                if !(self.theta[i] >= -1e-10) {
                    return Ok(None);
                }
                excess = excess.max(self.theta[i] - 1.0);
            }
        }
        Ok(Some(excess))
    }

    /// Oil held in the control volumes for fill `theta` and gap `h`, m²: Σ V_i θ_i h_i.
    pub fn content(&self, theta: &[f64], h: &[f64]) -> f64 {
        (1..self.n - 1).map(|i| self.vol[i] * theta[i] * h[i]).sum()
    }

    /// Trapezoid integral of the pressure over the face, N/m.
    pub fn load(&self) -> f64 {
        let mut w = 0.0;
        for j in 0..self.n - 1 {
            w += 0.5 * (self.p[j] + self.p[j + 1]) * self.dxi[j];
        }
        w
    }

    /// Face widths Δξ_j.
    pub fn dxi(&self) -> &[f64] {
        &self.dxi
    }
}
