//! A smoke run of the paper's protocol at small size: a gas disk relaxes,
//! its final snapshot is reused, 1 mm dust is laid on top of the gas with
//! its velocity (1% of the mass, one dust particle per gas particle), and
//! the dusty disk runs on with Epstein drag. Checks the protocol's
//! bookkeeping and that every grain's t_s is the paper's eq. 20.
use dustsph::config::Experiment;
use dustsph::io::snapshot::{self, Provenance};
use dustsph::particles::Phase;
use dustsph::runner::{self, RunOptions};
use dustsph::units;
use std::path::Path;

const GAS: &str = r#"
name: smoke_relax
seed: 3
setup: { kind: disk, n_gas: 2000, r_in: 5 AU, r_out: 300 AU, sigma_index: 1.5, disk_mass: 0.01 Msun }
physics:
  eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375 }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 4 AU }
  h_floor_scale_height: true
integrator: { t_end: 0.3 code }
"#;

fn dust_yaml(snapshot: &Path) -> String {
    format!(
        r#"
name: smoke_dust
setup: {{ kind: snapshot, path: "{}" }}
add_dust: {{ grains: {{ size: 0.1 cm, density: 1.0 g/cm3 }}, dust_to_gas: 0.01, per_gas: 1 }}
physics:
  eos: {{ kind: locally_isothermal, c0: 0.1 code, q: 0.375 }}
  viscosity: {{ alpha: 0.1, beta: 0.0 }}
  star: {{ mass: 1.0 Msun, accretion_radius: 4 AU }}
  h_floor_scale_height: true
  drag: {{ law: {{ kind: physical }}, subcycles: {{ kind: paper }} }}
integrator: {{ t_end: 0.6 code }}
"#,
        snapshot.display()
    )
}

#[test]
fn relax_then_add_dust_protocol_runs_and_gives_epstein_stopping_times() {
    let dir = std::env::temp_dir().join(format!("dustsph_smoke_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = RunOptions {
        quiet: true,
        ..Default::default()
    };
    let gas = Experiment::from_yaml(GAS, Path::new("smoke_relax.yaml")).unwrap();
    let relaxed = runner::run(&gas, &dir, &Provenance::default(), opts.clone()).unwrap();
    let n_gas0 = 2000;
    let dust =
        Experiment::from_yaml(&dust_yaml(&relaxed.snapshot), Path::new("smoke_dust.yaml")).unwrap();
    // the dust run starts from the relaxed snapshot, not a recomputation
    let start = runner::build(&dust).unwrap();
    assert!(
        (start.time - 0.3).abs() < 1e-12,
        "starts at the snapshot time, got {}",
        start.time
    );
    let p = &start.particles;
    let (ng, nd) = (p.count(Phase::Gas), p.count(Phase::Dust));
    assert_eq!(ng, nd, "one dust particle per gas particle");
    let mg: f64 = (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Gas)
        .map(|i| p.mass[i])
        .sum();
    let md: f64 = (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Dust)
        .map(|i| p.mass[i])
        .sum();
    assert!((md / mg - 0.01).abs() < 1e-12, "dust-to-gas {}", md / mg);
    let fin = runner::run(&dust, &dir, &Provenance::default(), opts).unwrap();
    let l = snapshot::read(&fin.snapshot).unwrap();
    let star = l.star.unwrap();
    eprintln!(
        "smoke: {} steps of the dusty disk, {} gas + {} dust left, {} accreted ({:.2e} of the disk mass)",
        fin.steps,
        l.particles.count(Phase::Gas),
        l.particles.count(Phase::Dust),
        star.accreted.count,
        star.accreted.mass / 0.0101
    );
    // sanity only (the <1% bar is for the 8000-yr relaxation): the sharp inner
    // edge at 5 AU, 1.25 accretion radii out, sheds ~1.5% of the mass in 0.6
    assert!(ng <= n_gas0 && star.accreted.mass < 0.05 * 0.0101);
    // every grain: Epstein, t_s = rho_grain s / (rho_g c_s), mu = 1/(Omega t_s)
    let f = hdf5::File::open(&fin.snapshot).unwrap();
    let d = f.group("PartType3").unwrap();
    let get = |n: &str| -> Vec<f64> { d.dataset(n).unwrap().read_raw().unwrap() };
    let (ts, rho_g, cs, mu) = (
        get("StoppingTime"),
        get("OtherPhaseDensity"),
        get("SoundSpeed"),
        get("GaraudMu"),
    );
    let regime: Vec<u64> = d.dataset("DragRegime").unwrap().read_raw().unwrap();
    let x: ndarray::Array2<f64> = d.dataset("Coordinates").unwrap().read_2d().unwrap();
    let (s, rho_grain) = (0.1 / units::LENGTH_CM, 1.0 / units::density_g_cm3());
    let mut worst: f64 = 0.0;
    for i in 0..ts.len() {
        assert_eq!(regime[i], 0, "1 mm grains beyond 4 AU are Epstein");
        let want = rho_grain * s / (rho_g[i] * cs[i]);
        worst = worst.max((ts[i] / want - 1.0).abs());
        let r = ((x[[i, 0]] - star.pos[0]).powi(2) + (x[[i, 1]] - star.pos[1]).powi(2)).sqrt();
        let omega = (star.mass / r.powi(3)).sqrt();
        assert!(
            (mu[i] * omega * ts[i] - 1.0).abs() < 1e-9,
            "mu of grain {i}"
        );
    }
    eprintln!("smoke: worst |t_s / (rho_grain s / (rho_g c_s)) - 1| = {worst:.2e}");
    assert!(worst < 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}
