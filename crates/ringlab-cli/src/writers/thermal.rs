//! The folder of `ringlab chamfer --thermal-study`: `thermal.csv`, `summary.json`, plots and
//! one `.vtu` per substrate at its hottest step.

use super::vtk::write_vtu;
use crate::error::CliError;
use crate::plots::fem::{von_mises_map, write};
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_fem::thermal_study::{thermal_summary, ThermalStep, ThermalStudy};
use ringlab_report::{Chart, Series};

fn slug(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect()
}

/// Write the study folder. `png` also writes PNG copies of the figures.
pub fn write_thermal(out: &OutputDir, s: &ThermalStudy, png: bool) -> Result<(), CliError> {
    let mut t = Table::new([
        "substrate", "time_s", "temperature_C", "back_u_r_um", "face_u_r_um", "free_back_u_r_um", "free_face_u_r_um", "restraint_back_pct",
        "restraint_face_pct", "height_change_um", "mismatch_strain", "coating_stress_biaxial_MPa", "coating_hoop_stress_mid_MPa", "interface_shear_max_MPa", "interface_peel_max_MPa",
        "coating_von_mises_max_MPa",
    ]);
    let mut disp = Chart::new("Thermal displacement of the ring faces", "time (s)", "radial displacement (µm)")
        .caption("Mean radial displacement of the back face and of the contact face of the MoS₂-coated section heated uniformly to the ring temperature.");
    let mut restr = Chart::new("Restraint of the substrate expansion by the coating", "time (s)", "restraint (%)")
        .caption("100·(free − coated)/free radial displacement at the back and contact faces; free = the substrate expanding alone.");
    let mut shear = Chart::new("Interface shear during heating", "time (s)", "interface shear, max (MPa)").caption("Averaged interface shear from the mismatch of the coating and substrate expansion.");
    for r in &s.runs {
        for st in &r.steps {
            t.push(vec![
                Cell::from(r.name.clone()), Cell::from(st.time_s), Cell::from(st.temperature_c), Cell::from(st.back_u_r_m * 1e6), Cell::from(st.face_u_r_m * 1e6),
                Cell::from(st.free_back_u_r_m * 1e6), Cell::from(st.free_face_u_r_m * 1e6), Cell::from(st.restraint_back_pct), Cell::from(st.restraint_face_pct),
                Cell::from(st.height_change_m * 1e6), Cell::from(st.mismatch_strain), Cell::from(st.coating_stress_biaxial_pa / 1e6), Cell::from(st.coating_hoop_stress_mid_pa / 1e6),
                Cell::from(st.interface_shear_max_pa / 1e6), Cell::from(st.interface_peel_max_pa / 1e6), Cell::from(st.coating_von_mises_max_pa / 1e6),
            ]);
        }
        let x: Vec<f64> = r.steps.iter().map(|s| s.time_s).collect();
        let col = |f: &dyn Fn(&ThermalStep) -> f64| r.steps.iter().map(f).collect::<Vec<f64>>();
        disp = disp.series(Series::line(format!("{} back", r.name), x.clone(), col(&|s| s.back_u_r_m * 1e6)));
        disp = disp.series(Series::line(format!("{} face", r.name), x.clone(), col(&|s| s.face_u_r_m * 1e6)));
        restr = restr.series(Series::line(format!("{} back", r.name), x.clone(), col(&|s| s.restraint_back_pct)));
        restr = restr.series(Series::line(format!("{} face", r.name), x.clone(), col(&|s| s.restraint_face_pct)));
        shear = shear.series(Series::line(r.name.clone(), x, col(&|s| s.interface_shear_max_pa / 1e6)));
        let tag = slug(&r.name);
        let map = von_mises_map(&r.mesh, &r.hottest, &format!("Thermal von Mises, {} + MoS₂ at t = {:.0} s", r.name, r.hottest_time_s), "Uniformly heated free section at its hottest step; nodal values per material.", None);
        write(out, &format!("thermal_von_mises_{tag}"), map.into(), png)?;
        // the coating and the face are a sliver of the whole section: the outer 0.5 mm again
        let g = &r.mesh.geometry;
        let ro = g.outer_radius_m();
        let win = [ro - 0.5e-3, ro, 0.0, g.axial_height_m];
        let zoom = von_mises_map(&r.mesh, &r.hottest, &format!("Thermal von Mises near the face, {} + MoS₂ at t = {:.0} s", r.name, r.hottest_time_s), "Outer 0.5 mm of the section (coating, face, interface) at its hottest step; nodal values per material.", Some(win));
        write(out, &format!("thermal_von_mises_face_{tag}"), zoom.into(), png)?;
        write_vtu(out, &format!("thermal_{tag}.vtu"), &r.mesh, &r.hottest)?;
    }
    out.write_table("thermal.csv", &t)?;
    write(out, "thermal_displacement", disp.into(), png)?;
    write(out, "thermal_restraint", restr.into(), png)?;
    write(out, "thermal_interface_shear", shear.into(), png)?;
    out.write_json("summary.json", &thermal_summary(s))?;
    Ok(())
}

