//! What Figs. 1-6 draw, measured once per dust run from its snapshots
//! ([`measure`]) and kept as [`RunFigures`]: small enough to store, so that
//! a figure is redrawn without the snapshots. Serialised through serde, a
//! non-finite number as the string `"NaN"`, `"inf"` or `"-inf"` (JSON has
//! none), a finite one as a number; with serde_json's `float_roundtrip`
//! every value comes back with the same bits, so a redraw from the JSON
//! gives the same bytes as the draw from memory.

use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::audit::snapshot_data::{self, SnapshotData};
use crate::audit::DustRun;
use crate::report::maps::{sigma_profile, Field};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

const AU: f64 = crate::units::AU_CM;

/// Values on a regular grid of `nx` x `ny` cells spanning `x0_au..x1_au`
/// by `y0_au..y1_au`, row-major (x fastest), each value sampled at its
/// cell's centre.
#[derive(Serialize, Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Left edge, AU.
    #[serde(with = "crate::audit::reduction::num")]
    pub x0_au: f64,
    /// Right edge, AU.
    #[serde(with = "crate::audit::reduction::num")]
    pub x1_au: f64,
    /// Bottom edge, AU.
    #[serde(with = "crate::audit::reduction::num")]
    pub y0_au: f64,
    /// Top edge, AU.
    #[serde(with = "crate::audit::reduction::num")]
    pub y1_au: f64,
    /// `nx * ny` values, cell (i, j) at `j * nx + i`.
    #[serde(with = "crate::audit::reduction::nums")]
    pub values: Vec<f64>,
}

impl Grid {
    /// `f(x_au, y_au)` at every cell centre (parallel, in cell order).
    fn sample(
        (nx, ny): (usize, usize),
        (x0_au, x1_au): (f64, f64),
        (y0_au, y1_au): (f64, f64),
        f: impl Fn(f64, f64) -> f64 + Sync,
    ) -> Self {
        let values = (0..nx * ny)
            .into_par_iter()
            .map(|k| {
                let (i, j) = (k % nx, k / nx);
                let x = x0_au + (i as f64 + 0.5) * (x1_au - x0_au) / nx as f64;
                let y = y0_au + (j as f64 + 0.5) * (y1_au - y0_au) / ny as f64;
                f(x, y)
            })
            .collect();
        Grid {
            nx,
            ny,
            x0_au,
            x1_au,
            y0_au,
            y1_au,
            values,
        }
    }
}

/// A curve: `y` against `x`, one value of each per point (units in the
/// field's name that holds it).
#[derive(Serialize, Deserialize, Debug, Clone, Default)]
#[serde(deny_unknown_fields)]
pub struct Series {
    /// Abscissae.
    #[serde(with = "crate::audit::reduction::nums")]
    pub x: Vec<f64>,
    /// Ordinates.
    #[serde(with = "crate::audit::reduction::nums")]
    pub y: Vec<f64>,
}

impl Series {
    /// The points `(x, y)`.
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.x.iter().copied().zip(self.y.iter().copied()).collect()
    }
}

/// The dust density against height at R = 150 AU in one output (Fig. 5).
#[derive(Serialize, Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct RhoZ {
    /// Years after the dust was added.
    #[serde(with = "crate::audit::reduction::num")]
    pub t_yr: f64,
    /// x: z, AU; y: azimuthally averaged rho_d, g/cm^3.
    pub rho_d_g_cm3: Series,
}

/// The grains' v_z against z in 130 <= R < 170 AU in the output nearest
/// 400 yr after the dust was added, and eq. 22 there (Fig. 6).
#[derive(Serialize, Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct VzScatter {
    /// Years after the dust was added.
    #[serde(with = "crate::audit::reduction::num")]
    pub t_yr: f64,
    /// Each grain's height, AU.
    #[serde(with = "crate::audit::reduction::nums")]
    pub z_au: Vec<f64>,
    /// Each grain's v_z, m/s.
    #[serde(with = "crate::audit::reduction::nums")]
    pub vz_m_s: Vec<f64>,
    /// x: z, AU; y: the terminal v_z = -z Omega^2 t_s (eq. 22) at R = 150 AU,
    /// m/s, with t_s from eq. 19 at the simulated gas density and the
    /// model's c_s, capped at 1 / Omega (no terminal regime beyond).
    pub eq22_m_s: Series,
}

/// Everything Figs. 1-6 draw of one dust run (figures 7 and 8 draw the
/// audit's tables). Measured by [`measure`]; the drawing functions of
/// [`crate::report::figures`] read nothing else.
#[derive(Serialize, Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct RunFigures {
    /// `1 mm`.
    pub label: String,
    /// Grain radius, cm.
    #[serde(with = "crate::audit::reduction::num")]
    pub size_cm: f64,
    /// Years of dust phase at the last output.
    #[serde(with = "crate::audit::reduction::num")]
    pub dust_yr: f64,
    /// Fig. 1: rho_d in the midplane (z = 0) at the last output, g/cm^3, on
    /// x, y in AU.
    pub face_on_rho_d_g_cm3: Grid,
    /// Fig. 2: rho_d azimuthally averaged at the last output, g/cm^3, on
    /// R, z in AU.
    pub edge_on_rho_d_g_cm3: Grid,
    /// Fig. 3: mu = 1 / (Omega t_s) on R, z in AU at the last output, t_s
    /// from eq. 19 (Stokes above 9 lambda / 4) at the azimuthally averaged
    /// gas density and the model's c_s(R).
    pub mu: Grid,
    /// Fig. 4: gas Sigma against R at the last output (x AU, y g/cm^2).
    pub sigma_gas_g_cm2: Series,
    /// Fig. 4: dust Sigma against R at the last output (x AU, y g/cm^2).
    pub sigma_dust_g_cm2: Series,
    /// Fig. 4: gas rho in the midplane, azimuthally averaged, against R at
    /// the last output (x AU, y g/cm^3).
    pub rho_mid_gas_g_cm3: Series,
    /// Fig. 4: the same for the dust.
    pub rho_mid_dust_g_cm3: Series,
    /// Fig. 5: rho_d(z) at R = 150 AU in every output, in time order.
    pub rho_d_z_150au: Vec<RhoZ>,
    /// Fig. 6: v_z against z about 400 yr after the dust was added.
    pub vz_z: VzScatter,
}

/// Measure everything Figs. 1-6 draw of `run` (SPH interpolation of its
/// snapshots; the model gives Omega and c_s for mu and eq. 22). Reads every
/// output but the first and the last (`run.first` and `run.last` are
/// those), one at a time. Parallel over grid points and gathered in order:
/// the result does not depend on the thread count.
pub fn measure(model: &PowerLawDisk, run: &DustRun) -> Result<RunFigures, String> {
    let last_dust = Field::new(&run.last.dust);
    let last_gas = Field::new(&run.last.gas);
    let face_on = Grid::sample((140, 140), (-300.0, 300.0), (-300.0, 300.0), |x, y| {
        last_dust.rho([x * AU, y * AU, 0.0])
    });
    let edge_on = Grid::sample((120, 60), (0.0, 300.0), (-75.0, 75.0), |r, z| {
        last_dust.azimuthal(r * AU, z * AU, 8)
    });
    let s = run.size_cm;
    let mu = Grid::sample((100, 40), (2.0, 200.0), (0.0, 60.0), |r, z| {
        let (r, z) = (r * AU, z * AU);
        let rho = last_gas.azimuthal(r, z, 8).max(1e-30);
        let (ts, _) = dm::t_stop_h2(s, 1.0, rho, model.sound_speed(r));
        1.0 / (model.omega(r) * ts)
    });
    let sigma = |p| {
        let (rc, sg) = sigma_profile(p, 1.0 * AU, 300.0 * AU, 30);
        Series {
            x: rc.iter().map(|r| r / AU).collect(),
            y: sg,
        }
    };
    let radii_au: Vec<f64> = (0..40)
        .map(|k| 10f64.powf(k as f64 / 39.0 * (300f64).log10()))
        .collect();
    let midplane = |f: &Field| Series {
        x: radii_au.clone(),
        y: radii_au
            .par_iter()
            .map(|&r| f.azimuthal(r * AU, 0.0, 8))
            .collect(),
    };
    let n = run.outputs.len();
    let mut rho_z = Vec::with_capacity(n);
    for (k, (t, path)) in run.outputs.iter().enumerate() {
        let read;
        let snap: &SnapshotData = if k + 1 == n {
            &run.last
        } else if k == 0 {
            &run.first
        } else {
            read = snapshot_data::read(path)?;
            &read
        };
        let f = Field::new(&snap.dust);
        let z_au: Vec<f64> = (0..81).map(|j| -50.0 + j as f64 * 100.0 / 80.0).collect();
        let rho = z_au
            .par_iter()
            .map(|&z| f.azimuthal(150.0 * AU, z * AU, 16))
            .collect();
        rho_z.push(RhoZ {
            t_yr: *t,
            rho_d_g_cm3: Series { x: z_au, y: rho },
        });
    }
    Ok(RunFigures {
        label: run.label.clone(),
        size_cm: run.size_cm,
        dust_yr: run.dust_yr,
        face_on_rho_d_g_cm3: face_on,
        edge_on_rho_d_g_cm3: edge_on,
        mu,
        sigma_gas_g_cm2: sigma(&run.last.gas),
        sigma_dust_g_cm2: sigma(&run.last.dust),
        rho_mid_gas_g_cm3: midplane(&last_gas),
        rho_mid_dust_g_cm3: midplane(&last_dust),
        rho_d_z_150au: rho_z,
        vz_z: vz_scatter(model, run),
    })
}

/// [`VzScatter`] of `run` at `run.at400`.
fn vz_scatter(model: &PowerLawDisk, run: &DustRun) -> VzScatter {
    let s = &run.at400;
    let (mut z_au, mut vz_m_s) = (Vec::new(), Vec::new());
    for i in 0..s.dust.len() {
        if (130.0 * AU..170.0 * AU).contains(&s.dust.r(i)) {
            z_au.push(s.dust.pos[i][2] / AU);
            vz_m_s.push(s.dust.vel[i][2] / 100.0);
        }
    }
    let gas = Field::new(&s.gas);
    let rc = 150.0 * AU;
    let (om, cs) = (model.omega(rc), model.sound_speed(rc));
    let z: Vec<f64> = (0..81).map(|k| -40.0 + k as f64).collect();
    let v = z
        .par_iter()
        .map(|&z| {
            let rho = gas.azimuthal(rc, z * AU, 16).max(1e-30);
            let (ts, _) = dm::t_stop_h2(run.size_cm, 1.0, rho, cs);
            crate::analytic::settling::terminal_vz(z * AU, om, ts.min(1.0 / om)) / 100.0
        })
        .collect();
    VzScatter {
        t_yr: s.time_yr - run.first.time_yr,
        z_au,
        vz_m_s,
        eq22_m_s: Series { x: z, y: v },
    }
}
