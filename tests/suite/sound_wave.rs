//! An isothermal sound wave travels at c_s, more exactly at higher
//! resolution, and exactly at the speed the discrete SPH system implies.
use crate::common::{experiment, tol};
use dustsph::config::SetupConfig;
use dustsph::verification;

#[test]
fn sound_wave_travels_at_sound_speed_and_converges() {
    let base = experiment("experiments/verification/soundwave.yaml");
    let mut errors = vec![];
    for cells in [32usize, 64] {
        let mut e = base.clone();
        if let SetupConfig::SoundWave {
            cells_per_wavelength,
            ..
        } = &mut e.setup
        {
            *cells_per_wavelength = cells;
        }
        let r = verification::sound_wave(&e).unwrap();
        let discrete_error = (r.speed - r.discrete_speed).abs() / r.discrete_speed;
        eprintln!(
            "sound wave: {cells} cells/wavelength: speed {:.6}, error vs c_s {:.3e}, discrete-SPH speed {:.6}, error vs it {:.3e}",
            r.speed, r.relative_error, r.discrete_speed, discrete_error
        );
        assert!(
            r.relative_error < tol("sound_wave_speed"),
            "{cells}/wavelength: error {}",
            r.relative_error
        );
        assert!(
            discrete_error < tol("sound_wave_speed_vs_discrete"),
            "{cells}/wavelength: {discrete_error}"
        );
        errors.push(r.relative_error);
    }
    assert!(
        errors[1] < errors[0],
        "error must shrink with resolution: {errors:?}"
    );
}
