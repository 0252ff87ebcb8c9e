//! Axis ranges, tick positions and tick labels. Everything is computed here (not by
//! plotters) so that ticks are "nice" (1-2-2.5-5 steps, decades on log axes, multiples of
//! 90° on crank-angle axes) and labels are formatted the same way on every platform.
//!
//! Log axes are handled by transforming values to log10 before plotting: plotters then
//! only ever sees a linear f64 axis, and one drawing path serves all four lin/log combinations.

use super::PlotError;

/// One axis in "plot space" (log10 of the value on a log axis).
#[derive(Debug, Clone)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// Tick positions with labels (plot space).
    pub major: Vec<f64>,
    /// Light grid lines without labels (plot space).
    pub minor: Vec<f64>,
    step: f64,
}

/// A value in plot space, or None when it cannot be shown (NaN, inf, ≤ 0 on a log axis).
pub fn to_plot(v: f64, log: bool) -> Option<f64> {
    if !v.is_finite() {
        return None;
    }
    if log {
        (v > 0.0).then(|| v.log10())
    } else {
        Some(v)
    }
}

/// Smallest and largest of the finite values, if any.
pub fn finite_bounds(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}

/// An automatic range from data bounds (plot space): `pad` is the fraction added at each
/// end; a degenerate range is widened so that a constant series sits in the middle.
pub fn auto_range(bounds: Option<(f64, f64)>, pad: f64, log: bool) -> (f64, f64) {
    match bounds {
        // nothing to show: 0 … 1 (1 … 10 on a log axis)
        None => (0.0, 1.0),
        Some((a, b)) if b - a <= 1e-12 * a.abs().max(b.abs()).max(1e-300) => {
            let w = if log { 0.5 } else if a == 0.0 { 1.0 } else { 0.1 * a.abs() };
            (a - w, b + w)
        }
        Some((a, b)) => {
            let w = (b - a) * pad;
            (a - w, b + w)
        }
    }
}

/// A user-given range (data units) checked and moved to plot space.
pub fn user_range(title: &str, axis: &'static str, r: (f64, f64), log: bool) -> Result<(f64, f64), PlotError> {
    let bad = |why: &'static str| PlotError::InvalidRange { title: title.to_string(), axis, lo: r.0, hi: r.1, why };
    if !r.0.is_finite() || !r.1.is_finite() {
        return Err(bad("both ends must be finite"));
    }
    if r.0 >= r.1 {
        return Err(bad("the lower end must be below the upper end"));
    }
    if log && r.0 <= 0.0 {
        return Err(bad("a log axis needs a range > 0"));
    }
    Ok(if log { (r.0.log10(), r.1.log10()) } else { r })
}

fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let m = raw / mag;
    // the nice step nearest to the raw one (in ratio), so the tick count stays near target
    let nice = if m < 1.45 {
        1.0
    } else if m < 2.25 {
        2.0
    } else if m < 3.5 {
        2.5
    } else if m < 7.1 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

/// Steps for an angle axis in degrees: engineers read crank angles in multiples of 90°.
fn angle_step(span: f64, target: usize) -> Option<f64> {
    if span < 60.0 {
        return None;
    }
    let raw = span / target.max(1) as f64;
    [15.0, 30.0, 45.0, 90.0, 180.0, 360.0, 720.0].into_iter().find(|s| *s >= raw)
}

fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let eps = 1e-9;
    let first = (lo / step - eps).ceil() as i64;
    let last = (hi / step + eps).floor() as i64;
    if last < first || last - first > 1000 {
        return Vec::new();
    }
    (first..=last).map(|i| if i == 0 { 0.0 } else { i as f64 * step }).collect()
}

impl Axis {
    /// Ticks for a range in plot space. `target` is the wished number of intervals;
    /// `angle` asks for multiples of 15/30/45/90/180° (axis labels that mention degrees).
    pub fn new(lo: f64, hi: f64, log: bool, target: usize, angle: bool) -> Axis {
        if log {
            let (major, minor, step) = log_ticks(lo, hi, target);
            return Axis { lo, hi, log, major, minor, step };
        }
        let span = hi - lo;
        let step = if angle { angle_step(span, target) } else { None }.unwrap_or_else(|| nice_step(span, target));
        Axis { lo, hi, log, major: multiples(lo, hi, step), minor: Vec::new(), step }
    }

    /// The same linear axis with ticks on whole numbers only (step ≥ 1): steps of a
    /// schedule, counts.
    pub fn whole(&self) -> Axis {
        if self.log || self.step >= 1.0 || self.step.is_nan() {
            return self.clone();
        }
        let step = if self.step <= 0.0 { 1.0 } else { (self.step.ceil()).max(1.0) };
        Axis { major: multiples(self.lo, self.hi, step), minor: Vec::new(), step, ..self.clone() }
    }

    /// For equal-aspect plots: both linear axes with the larger of their two steps, so the
    /// grid is made of squares.
    pub fn same_step(x: &Axis, y: &Axis) -> (Axis, Axis) {
        if x.log || y.log {
            return (x.clone(), y.clone());
        }
        let step = x.step.max(y.step);
        let with = |a: &Axis| Axis { lo: a.lo, hi: a.hi, log: false, major: multiples(a.lo, a.hi, step), minor: Vec::new(), step };
        (with(x), with(y))
    }

    /// Move ends that fall just short of a tick (within `frac` of the span) onto it, so
    /// that 0…719.5° shows its 720° tick. Log axes snap to decades.
    pub fn snapped(&self, frac: f64, target: usize, angle: bool) -> Axis {
        let step = if self.log { 1.0 } else { self.step };
        if step.is_nan() || step <= 0.0 {
            return self.clone();
        }
        let tol = frac * (self.hi - self.lo);
        let down = (self.lo / step).floor() * step;
        let up = (self.hi / step).ceil() * step;
        let lo = if self.lo - down <= tol { down } else { self.lo };
        let hi = if up - self.hi <= tol { up } else { self.hi };
        Axis::new(lo, hi, self.log, target, angle)
    }

    /// The label of a tick at plot-space position `t`.
    pub fn label(&self, t: f64) -> String {
        if self.log {
            fmt_log(t)
        } else {
            fmt_linear(t, self.step)
        }
    }

    pub fn contains(&self, t: f64) -> bool {
        t >= self.lo && t <= self.hi
    }
}

/// Decade ticks; for less than ~2 decades also 2× and 5×; minor lines at 2…9 × 10^k.
fn log_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, Vec<f64>, f64) {
    let (d0, d1) = ((lo - 1e-9).ceil() as i64, (hi + 1e-9).floor() as i64);
    let decades = hi - lo;
    let mut major = Vec::new();
    let mut minor = Vec::new();
    let every = ((decades / target.max(1) as f64).ceil() as i64).max(1);
    let (k0, k1) = (lo.floor() as i64, hi.ceil() as i64);
    if k1 - k0 > 400 {
        return (major, minor, 1.0);
    }
    for k in k0..=k1 {
        let dec = k as f64;
        if k >= d0 && k <= d1 && k.rem_euclid(every) == 0 {
            major.push(dec);
        }
        if decades <= 8.0 {
            for m in 2..=9 {
                let t = dec + f64::from(m).log10();
                if t < lo || t > hi {
                    continue;
                }
                // short spans need more labelled ticks: 2× and 5× below ~2 decades, every
                // integer multiple below one decade
                if decades < 1.0 || (decades < 2.2 && (m == 2 || m == 5)) {
                    major.push(t);
                } else {
                    minor.push(t);
                }
            }
        }
    }
    major.sort_by(f64::total_cmp);
    (major, minor, 1.0)
}

/// A log-axis label: plain for 0.001 … 10000, otherwise `2e-6` style.
fn fmt_log(t: f64) -> String {
    let v = 10f64.powf(t);
    let k = t.floor();
    let m = (v / 10f64.powf(k)).round();
    let (m, k) = if m >= 10.0 { (1.0, k + 1.0) } else { (m, k) };
    if (-3.0..=4.0).contains(&k) {
        let v = m * 10f64.powf(k);
        let dec = if k < 0.0 { (-k) as usize } else { 0 };
        format!("{v:.dec$}")
    } else {
        format!("{m}e{k}")
    }
}

/// A linear-axis label with as many decimals as the step needs; scientific notation for
/// very large or very small steps. Never prints "-0".
pub fn fmt_linear(v: f64, step: f64) -> String {
    if v.abs() < step * 1e-6 || v == 0.0 {
        return "0".into();
    }
    let step_exp = (step.log10() + 1e-9).floor();
    let mantissa = step / 10f64.powf(step_exp);
    let extra = usize::from((mantissa - 2.5).abs() < 1e-6);
    if !(1e-4..1e6).contains(&step) {
        let exp = (v.abs().log10() + 1e-9).floor();
        let digits = ((exp - step_exp).max(0.0) as usize) + extra;
        let s = format!("{v:.digits$e}");
        return s;
    }
    let dec = if step_exp < 0.0 { (-step_exp) as usize + extra } else { extra.min(usize::from(step < 10.0)) };
    format!("{v:.dec$}")
}

/// A value with 3 significant digits (bar values, contour labels).
pub fn fmt_sig3(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let r = ringlab_common::units::round_sig(v, 3);
    let mag = r.abs().log10().floor();
    if !(-3.0..6.0).contains(&mag) {
        return format!("{r:.2e}");
    }
    let dec = (2.0 - mag).max(0.0) as usize;
    format!("{r:.dec$}")
}

/// Widen the narrower axis so that one data unit has the same length on screen in x and y.
/// `w`, `h` are the plotting area in pixels. Ranges are in plot space.
pub fn equalize(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    if w <= 0.0 || h <= 0.0 {
        return (x, y);
    }
    let ux = (x.1 - x.0) / w;
    let uy = (y.1 - y.0) / h;
    if ux > uy {
        let c = 0.5 * (y.0 + y.1);
        let half = 0.5 * ux * h;
        (x, (c - half, c + half))
    } else {
        let c = 0.5 * (x.0 + x.1);
        let half = 0.5 * uy * w;
        ((c - half, c + half), y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(a: &Axis) -> Vec<String> {
        a.major.iter().map(|t| a.label(*t)).collect()
    }

    #[test]
    fn linear_ticks_are_nice() {
        let a = Axis::new(0.0, 1.0, false, 5, false);
        assert_eq!(labels(&a), ["0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
        let a = Axis::new(-0.3, 0.31, false, 6, false);
        assert_eq!(labels(&a), ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"]);
        let a = Axis::new(0.0, 10.0, false, 4, false);
        assert_eq!(labels(&a), ["0", "2.5", "5.0", "7.5", "10.0"]);
        let a = Axis::new(0.0, 3.0e-6, false, 3, false);
        assert_eq!(labels(&a), ["0", "1e-6", "2e-6", "3e-6"]);
        let a = Axis::new(1000.0, 13000.0, false, 6, false);
        assert_eq!(labels(&a), ["2000", "4000", "6000", "8000", "10000", "12000"]);
    }

    #[test]
    fn crank_angle_ticks_are_multiples_of_90() {
        let a = Axis::new(0.0, 720.0, false, 8, true);
        assert_eq!(labels(&a), ["0", "90", "180", "270", "360", "450", "540", "630", "720"]);
        let a = Axis::new(-180.0, 180.0, false, 5, true);
        assert_eq!(labels(&a), ["-180", "-90", "0", "90", "180"]);
    }

    #[test]
    fn log_ticks_are_decades() {
        let a = Axis::new(-6.0, 0.0, true, 8, false);
        assert_eq!(labels(&a), ["1e-6", "1e-5", "1e-4", "0.001", "0.01", "0.1", "1"]);
        assert_eq!(a.minor.len(), 6 * 8);
        let a = Axis::new(0.0, 1.0, true, 8, false);
        assert_eq!(labels(&a), ["1", "2", "5", "10"]);
        let a = Axis::new(2f64.log10(), 5f64.log10(), true, 8, false);
        assert_eq!(labels(&a), ["2", "3", "4", "5"]);
        let a = Axis::new(-3.7, -3.2, true, 8, false);
        assert_eq!(labels(&a), ["2e-4", "3e-4", "4e-4", "5e-4", "6e-4"], "10^-3.7 = 1.995e-4 is inside");
    }

    #[test]
    fn equal_aspect_axes_share_the_step() {
        let (x, y) = Axis::same_step(&Axis::new(-1.6, 1.6, false, 6, false), &Axis::new(-1.1, 1.1, false, 8, false));
        assert_eq!(x.step, y.step);
        assert_eq!(x.step, 0.5);
        assert_eq!(y.major, vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
    }

    #[test]
    fn ends_snap_to_a_near_tick() {
        let a = Axis::new(0.0, 719.5, false, 8, true).snapped(0.02, 8, true);
        assert_eq!((a.lo, a.hi), (0.0, 720.0));
        assert_eq!(a.major.last(), Some(&720.0));
        let a = Axis::new(0.0, 650.0, false, 8, true).snapped(0.02, 8, true);
        assert_eq!(a.hi, 650.0, "too far from 720: kept");
    }

    #[test]
    fn ranges() {
        assert_eq!(auto_range(None, 0.05, false), (0.0, 1.0));
        assert_eq!(auto_range(Some((2.0, 2.0)), 0.05, false), (1.8, 2.2));
        assert_eq!(auto_range(Some((0.0, 10.0)), 0.05, false), (-0.5, 10.5));
        assert!(user_range("t", "x", (1.0, 0.0), false).is_err());
        assert!(user_range("t", "x", (0.0, 1.0), true).is_err());
        assert!(user_range("t", "x", (f64::NAN, 1.0), false).is_err());
        let (lo, hi) = user_range("t", "x", (0.1, 100.0), true).unwrap();
        approx::assert_abs_diff_eq!(lo, -1.0, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(hi, 2.0, epsilon = 1e-12);
    }

    #[test]
    fn equal_aspect_widens_the_narrow_axis() {
        let (x, y) = equalize((0.0, 10.0), (0.0, 1.0), 500.0, 250.0);
        assert_eq!(x, (0.0, 10.0));
        approx::assert_abs_diff_eq!(y.1 - y.0, 5.0, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(0.5 * (y.0 + y.1), 0.5, epsilon = 1e-12);
        let (x, _) = equalize((0.0, 1.0), (0.0, 10.0), 500.0, 250.0);
        approx::assert_abs_diff_eq!(x.1 - x.0, 20.0, epsilon = 1e-12);
    }
}
