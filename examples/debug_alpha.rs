use microlauncher::controller::ControllerParams;
use microlauncher::frames::*;
use microlauncher::mission::fly;
use microlauncher::plant::PlantConfig;
fn main() {
    for t_end in [200.0, 230.0, 300.0, 398.0, 420.0] {
        let f = fly(PlantConfig::reference(), ControllerParams::default(), 0.01, t_end, |_| {}).unwrap();
        let p = &f.plant;
        let s = p.state();
        let a_vg = velocity_from_geographic(s.climb_gamma_rad, s.track_chi_rad);
        let a_bg_geo = body_from_geographic(&s.geographic);
        let a_bg_start = body_from_start(&s.start) * p.frames().start_from_eci * p.frames().geographic_from_eci(s.latitude_rad, s.longitude_rad, p.time_s()).transpose();
        let aa1 = aero_angles_from_matrix(&(a_bg_geo * a_vg.transpose()));
        let aa2 = aero_angles_from_matrix(&(a_bg_start * a_vg.transpose()));
        let g2 = geographic_angles_from_matrix(&a_bg_start);
        println!("t={t_end}: integrated alpha {:.3} beta {:.3} mu {:.3} | from geo {:.3} {:.3} {:.3} | from start {:.3} {:.3} {:.3} | geo int ({:.3},{:.3},{:.3}) geo from start ({:.3},{:.3},{:.3})",
          s.aero.incidence_alpha_rad.to_degrees(), s.aero.sideslip_beta_rad.to_degrees(), s.aero.bank_mu_rad.to_degrees(),
          aa1.incidence_alpha_rad.to_degrees(), aa1.sideslip_beta_rad.to_degrees(), aa1.bank_mu_rad.to_degrees(),
          aa2.incidence_alpha_rad.to_degrees(), aa2.sideslip_beta_rad.to_degrees(), aa2.bank_mu_rad.to_degrees(),
          s.geographic.roll_phi_g_rad.to_degrees(), s.geographic.yaw_psi_g_rad.to_degrees(), s.geographic.pitch_theta_g_rad.to_degrees(),
          g2.roll_phi_g_rad.to_degrees(), g2.yaw_psi_g_rad.to_degrees(), g2.pitch_theta_g_rad.to_degrees());
    }
}
