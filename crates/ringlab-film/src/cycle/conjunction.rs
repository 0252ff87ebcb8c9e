//! The inputs and per-step results of a ring conjunction: its geometry, surfaces and model
//! switches, what drives one time step, what one step gives, and how the steps of a cycle
//! were solved.

use crate::contact::{AsperityContact, BoundaryFriction};
use crate::error::finite;
use crate::profile::FaceProfile;
use crate::reynolds::Cavitation;
use crate::FilmError;

/// One ring–liner conjunction: geometry, surfaces and model switches.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RingConjunction {
    /// Face profile h_s(ξ) (its nodes are the solver's grid).
    pub profile: FaceProfile,
    /// Greenwood–Tripp asperity contact (σ also scales the flow factors).
    pub contact: AsperityContact,
    /// Boundary friction of the surface pair.
    pub boundary: BoundaryFriction,
    /// Patir–Cheng flow and shear factors on/off.
    pub flow_factors: bool,
    /// Cavitation model.
    pub cavitation: Cavitation,
    /// Variance-ratio weight Vr_liner − Vr_ring of the Patir–Cheng shear-flow terms (0 for
    /// equally rough surfaces; a honed liner rougher than a lapped ring gives > 0).
    pub shear_flow_weight: f64,
    /// Cavity pressure (absolute, like the gas pressures). None: the lower of the two gas
    /// pressures at each step ("open" cavitation vented to the low-pressure side).
    pub cavity_pressure_pa: Option<f64>,
}

impl RingConjunction {
    /// A conjunction with JFO cavitation, flow factors on, no shear-flow term.
    pub fn new(profile: FaceProfile, contact: AsperityContact, boundary: BoundaryFriction) -> Self {
        RingConjunction {
            profile,
            contact,
            boundary,
            flow_factors: true,
            cavitation: Cavitation::Jfo,
            shear_flow_weight: 0.0,
            cavity_pressure_pa: None,
        }
    }

    /// Check the surfaces and switches.
    pub fn validate(&self) -> Result<(), FilmError> {
        self.contact.validate()?;
        self.boundary.validate()?;
        finite("ring.shear_flow_weight", self.shear_flow_weight, "")?;
        if self.shear_flow_weight.abs() > 1.0 {
            return Err(FilmError::invalid("ring.shear_flow_weight", self.shear_flow_weight, "", "must be in [-1, 1]"));
        }
        if let Some(p) = self.cavity_pressure_pa {
            finite("ring.cavity_pressure", p, "Pa")?;
        }
        Ok(())
    }
}

/// Operating conditions of one time step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FilmStepInput {
    /// Time since the previous step, s (used by the squeeze term).
    pub dt_s: f64,
    /// Liner speed relative to the ring along +ξ (= −piston velocity), m/s.
    pub u_m_s: f64,
    /// Radial load pushing the ring onto the liner, per unit circumference, N/m.
    pub load_n_per_m: f64,
    /// Gas pressure at the top edge (ξ = b), Pa.
    pub p_top_pa: f64,
    /// Gas pressure at the bottom edge (ξ = 0), Pa.
    pub p_bottom_pa: f64,
    /// Oil dynamic viscosity, Pa s.
    pub viscosity_pa_s: f64,
    /// Face tilt (twist + piston tilt), rad; positive opens the gap at the top edge.
    pub tilt_rad: f64,
    /// Oil film on the liner ahead of the inlet, m; None = flooded.
    pub supply_m: Option<f64>,
}

impl FilmStepInput {
    /// Check the step; `index` names it in the error. Allocates only when it fails, so
    /// it can run inside the time loop.
    pub fn validate(&self, index: usize) -> Result<(), FilmError> {
        let fail = |name: &str, value: f64, unit: &'static str, allowed: &str| {
            Err(FilmError::invalid(&format!("steps[{index}].{name}"), value, unit, allowed))
        };
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !pos(self.dt_s) {
            return fail("dt", self.dt_s, "s", "must be finite and > 0");
        }
        if !pos(self.viscosity_pa_s) {
            return fail("viscosity", self.viscosity_pa_s, "Pa s", "must be finite and > 0");
        }
        for (name, v, unit) in [
            ("u", self.u_m_s, "m/s"),
            ("load", self.load_n_per_m, "N/m"),
            ("p_top", self.p_top_pa, "Pa"),
            ("p_bottom", self.p_bottom_pa, "Pa"),
            ("tilt", self.tilt_rad, "rad"),
        ] {
            if !v.is_finite() {
                return fail(name, v, unit, "must be finite");
            }
        }
        if self.tilt_rad.abs() > 0.1 {
            return fail("tilt", self.tilt_rad, "rad", "must be within ±0.1 rad");
        }
        if let Some(h) = self.supply_m {
            if !(h.is_finite() && h >= 0.0) {
                return fail("supply", h, "m", "must be finite and >= 0");
            }
        }
        Ok(())
    }
}

/// Results of one step. Forces are per unit circumference; `friction_n_per_m` is the signed
/// force of the film and asperities on the RING along +ξ: the liner drags the ring along
/// with it, so it has the sign of U (it opposes the piston's motion).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FilmStepResult {
    pub h_min_m: f64,
    /// ∫ p dξ over the face (includes the gas pressures at the edges), N/m.
    pub hydro_load_n_per_m: f64,
    pub asperity_load_n_per_m: f64,
    /// Signed viscous shear force on the ring along +ξ, N/m.
    pub viscous_friction_n_per_m: f64,
    /// Signed boundary friction on the ring along +ξ, N/m.
    pub boundary_friction_n_per_m: f64,
    pub friction_n_per_m: f64,
    /// |friction · U|, W/m.
    pub friction_power_w_per_m: f64,
    /// Largest film + asperity pressure on the face, Pa.
    pub p_max_pa: f64,
    /// Oil left on the liner behind the ring (flow out / |U|), m; 0 at a reversal
    /// (|U| below 1e-6 m/s) and when nothing flows out.
    pub film_left_m: f64,
    /// Asperity share of the carried load.
    pub asperity_share: f64,
    /// Flow entering at the inlet edge (bottom for U ≥ 0), m²/s.
    pub flow_in_m2_s: f64,
    /// Flow leaving at the outlet edge, m²/s.
    pub flow_out_m2_s: f64,
    /// Rate of change of the oil held in the conjunction, m²/s (flow in − flow out).
    pub stored_rate_m2_s: f64,
    /// Real contact area per unit circumference, m.
    pub contact_area_m: f64,
}

/// How the steps of a cycle were solved where the exact solve did not succeed (all zero on
/// well-posed inputs; the integrator should warn when any is not).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepCounts {
    /// Steps whose cavitation active set cycled and ended by the relaxed, mass-conserving
    /// rule (a cavitated node left over-filled by at most `max_theta_excess`).
    pub relaxed_steps: usize,
    /// Largest over-fill θ − 1 accepted by a relaxed step.
    pub max_theta_excess: f64,
    /// Steps solved as 2, 4 or 8 substeps after the full step failed.
    pub substepped_steps: usize,
    /// Steps that fell back to Swift–Stieber cavitation (mass not conserved in that step).
    pub fallback_steps: usize,
    /// Of those, steps whose cycling active set was accepted above 1e-6 (up to
    /// `reynolds::LAST_RESORT_VIOLATION_MAX`), and the largest violation accepted.
    #[serde(default)]
    pub loose_fallback_steps: usize,
    #[serde(default)]
    pub max_fallback_violation: f64,
    /// Steps where no gap balanced the load: the gap was held at the search bound
    /// (1e-10 m: load above the film's and asperities' capacity; 1e-3 m: the ring lifts
    /// off) or at a jump of the carried load.
    pub saturated_steps: usize,
    /// Largest |q − W| / q of a saturated step.
    pub max_load_error: f64,
}
