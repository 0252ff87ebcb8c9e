//! Specific heats of the cylinder gas against temperature (docs/model/cylinder.md, "Gas
//! properties"): NASA 7-coefficient polynomials of N₂, O₂, CO₂ and H₂O (GRI-Mech 3.0
//! thermodynamic data, Smith et al. 1999), and Heywood's fit for iso-octane vapour (Heywood
//! 1988, table 4.8), mixed by mass for the unburned charge and for the burned gas.

/// Universal gas constant (J/(mol K)).
const R_U: f64 = 8.314_462_618;

/// One species: molar mass (kg/mol) and NASA polynomial coefficients a1..a5 of
/// cp/R = a1 + a2 T + a3 T² + a4 T³ + a5 T⁴, for 300–1000 K and 1000–5000 K.
struct Nasa7 {
    molar_mass: f64,
    low: [f64; 5],
    high: [f64; 5],
}

impl Nasa7 {
    /// cp in J/(kg K); the polynomial is held at its end values outside 200–5000 K.
    fn cp_mass(&self, t: f64) -> f64 {
        let t = t.clamp(200.0, 5000.0);
        let a = if t < 1000.0 { &self.low } else { &self.high };
        R_U / self.molar_mass * (a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * a[4]))))
    }
}

const N2: Nasa7 = Nasa7 {
    molar_mass: 28.0134e-3,
    low: [3.298677, 1.4082404e-3, -3.963222e-6, 5.641515e-9, -2.444854e-12],
    high: [2.92664, 1.4879768e-3, -5.68476e-7, 1.0097038e-10, -6.753351e-15],
};
const O2: Nasa7 = Nasa7 {
    molar_mass: 31.9988e-3,
    low: [3.78245636, -2.99673416e-3, 9.84730201e-6, -9.68129509e-9, 3.24372837e-12],
    high: [3.28253784, 1.48308754e-3, -7.57966669e-7, 2.09470555e-10, -2.16717794e-14],
};
const CO2: Nasa7 = Nasa7 {
    molar_mass: 44.0095e-3,
    low: [2.35677352, 8.98459677e-3, -7.12356269e-6, 2.45919022e-9, -1.43699548e-13],
    high: [3.85746029, 4.41437026e-3, -2.21481404e-6, 5.23490188e-10, -4.72084164e-14],
};
const H2O: Nasa7 = Nasa7 {
    molar_mass: 18.0153e-3,
    low: [4.19864056, -2.0364341e-3, 6.52040211e-6, -5.48797062e-9, 1.77197817e-12],
    high: [3.03399249, 2.17691804e-3, -1.64072518e-7, -9.7041987e-11, 1.68200992e-14],
};

/// Iso-octane vapour, Heywood 1988 table 4.8: c̃p = A1 + A2 t + A3 t² + A4 t³ + A5/t² in
/// cal/(mol K), t = T/1000 K (fitted over 300–1500 K; held at 1500 K above).
fn cp_isooctane(t: f64) -> f64 {
    let t = t.clamp(300.0, 1500.0) / 1000.0;
    let cal = -0.55313 + t * (181.62 + t * (-97.787 + t * 20.402)) - 0.03095 / (t * t);
    cal * 4.184 / 114.232e-3
}

/// Mass fractions of the products of stoichiometric iso-octane combustion without
/// dissociation, C₈H₁₈ + 12.5 (O₂ + 3.773 N₂) → 8 CO₂ + 9 H₂O + 47.16 N₂.
const BURNED: [f64; 3] = [0.1918, 0.0883, 0.7199];
/// Oxygen's mass share of air (O₂ : N₂ = 1 : 3.773 by moles, argon counted with N₂).
const AIR_O2: f64 = 0.2324;

/// cp (J/(kg K)) of air.
pub fn cp_air(t: f64) -> f64 {
    AIR_O2 * O2.cp_mass(t) + (1.0 - AIR_O2) * N2.cp_mass(t)
}

/// cp (J/(kg K)) of burned gas (stoichiometric products, [`BURNED`]).
pub fn cp_burned(t: f64) -> f64 {
    BURNED[0] * CO2.cp_mass(t) + BURNED[1] * H2O.cp_mass(t) + BURNED[2] * N2.cp_mass(t)
}

/// cp (J/(kg K)) of the unburned charge: air, fuel vapour at the air–fuel ratio, and the
/// residual gas's mass share `residual`.
pub fn cp_unburned(t: f64, air_fuel_ratio: f64, residual: f64) -> f64 {
    let y_fuel = 1.0 / (1.0 + air_fuel_ratio);
    let fresh = (1.0 - y_fuel) * cp_air(t) + y_fuel * cp_isooctane(t);
    (1.0 - residual) * fresh + residual * cp_burned(t)
}

/// The cylinder gas's specific heats: unburned and burned mixtures blended by the burned
/// mass fraction, with c_v = c_p − R for the model's gas constant R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasProperties {
    pub air_fuel_ratio: f64,
    /// Residual gas share of the unburned charge.
    pub residual: f64,
    /// Specific gas constant of the model (J/(kg K)).
    pub r_gas: f64,
}

impl GasProperties {
    pub fn cp(&self, t: f64, burned: f64) -> f64 {
        let x = burned.clamp(0.0, 1.0);
        (1.0 - x) * cp_unburned(t, self.air_fuel_ratio, self.residual) + x * cp_burned(t)
    }
    pub fn cv(&self, t: f64, burned: f64) -> f64 {
        self.cp(t, burned) - self.r_gas
    }
    pub fn gamma(&self, t: f64, burned: f64) -> f64 {
        let cp = self.cp(t, burned);
        cp / (cp - self.r_gas)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Molar cp against the JANAF tables (Chase 1998, NIST-JANAF 4th ed.) at 300, 1000 and
    /// 2000 K. The GRI polynomials reproduce JANAF to ≈ 0.1 % (their fitting error); 0.5 %
    /// allows for the tables' own rounding and would still catch a wrong coefficient (a
    /// digit off moves cp by several per cent).
    #[test]
    fn cp_matches_janaf() {
        let table: [(&Nasa7, [f64; 3]); 4] = [
            (&N2, [29.125, 32.697, 35.988]),
            (&O2, [29.385, 34.870, 37.744]),
            (&CO2, [37.221, 54.308, 60.350]),
            (&H2O, [33.596, 41.268, 51.762]),
        ];
        for (k, (s, cps)) in table.iter().enumerate() {
            for (t, janaf) in [300.0, 1000.0, 2000.0].into_iter().zip(cps) {
                let molar = s.cp_mass(t) * s.molar_mass;
                assert!((molar / janaf - 1.0).abs() < 5e-3, "species {k} at {t} K: {molar} vs {janaf}");
            }
        }
        // iso-octane vapour at 300 K: 189.7 J/(mol K) from the fit; NIST (TRC) gives 188.9
        // at 298.15 K; 1 % covers the 2 K and the fit
        let molar = cp_isooctane(300.0) * 114.232e-3;
        assert!((molar / 188.9 - 1.0).abs() < 0.01, "{molar}");
    }

    /// Air at 300 K: cp 1005 J/(kg K), γ 1.400 (Incropera & DeWitt table A.4: 1007); burned
    /// gas near 2000 K: γ ≈ 1.25–1.28 (Heywood 1988 fig. 4-19 region for burned mixtures).
    #[test]
    fn mixture_values_are_the_textbook_ones() {
        assert!((cp_air(300.0) - 1006.0).abs() < 6.0, "{}", cp_air(300.0));
        let g = GasProperties { air_fuel_ratio: 13.2, residual: 0.0, r_gas: 287.0 };
        let gb = g.gamma(2000.0, 1.0);
        assert!(gb > 1.22 && gb < 1.29, "{gb}");
        assert!(g.gamma(300.0, 0.0) > 1.33 && g.gamma(300.0, 0.0) < 1.40);
        // cp rises with temperature for both mixtures
        for t in [300.0, 600.0, 1200.0, 2400.0] {
            assert!(g.cp(t + 100.0, 0.0) > g.cp(t, 0.0) && g.cp(t + 100.0, 1.0) > g.cp(t, 1.0));
        }
    }
}
