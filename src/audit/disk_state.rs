//! The gas disk's state per radial bin, about the star: the particles'
//! velocity dispersion against the sound speed (the SPH noise the paper
//! calls "velocity dispersion"), the layer's thickness and the smoothing
//! length against the model's scale height, and the rotation's lag behind
//! the circular speed of the star's gravity alone.

use super::snapshot_data::SnapshotData;
use super::AU;
use crate::analytic::disk_model::PowerLawDisk;
use serde::{Deserialize, Serialize};

/// Radial bin edges of the table, AU.
pub const R_EDGES_AU: [f64; 12] = [
    0.5, 2.0, 6.0, 10.0, 20.0, 40.0, 60.0, 80.0, 100.0, 150.0, 200.0, 300.0,
];

/// One radial bin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GasStateRow {
    /// The bin, AU.
    pub r_au: (f64, f64),
    /// Gas particles in it.
    pub n: usize,
    /// Standard deviation of v_R over c_s(R) (the bin's mean of c_s).
    pub sigma_vr_over_cs: f64,
    /// Standard deviation of v_z over c_s.
    pub sigma_vz_over_cs: f64,
    /// Root-mean-square z over H(R).
    pub z_rms_over_h: f64,
    /// Median h / H(R).
    pub h_over_h: f64,
    /// `1 - mean(v_phi / v_K(R, z))`, v_K the circular speed of the star's
    /// gravity alone at the particle's height.
    pub rotation_lag: f64,
}

fn std_dev(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n).sqrt()
}

/// The table of a snapshot's gas (bins with fewer than 20 particles are
/// left out).
pub fn gas_state(model: &PowerLawDisk, s: &SnapshotData) -> Vec<GasStateRow> {
    let g = &s.gas;
    let mut rows = Vec::new();
    for e in R_EDGES_AU.windows(2) {
        let ix: Vec<usize> = (0..g.len())
            .filter(|&i| g.r(i) >= e[0] * AU && g.r(i) < e[1] * AU)
            .collect();
        if ix.len() < 20 {
            continue;
        }
        let (mut vr, mut vz, mut z2, mut hh, mut lag) =
            (Vec::new(), Vec::new(), 0.0, Vec::new(), 0.0);
        let mut cs = 0.0;
        for &i in &ix {
            let r = g.r(i);
            let [x, y, z] = g.pos[i];
            let [u, v, w] = g.vel[i];
            vr.push(g.v_r(i));
            vz.push(w);
            let big_h = model.scale_height(r);
            z2 += (z / big_h).powi(2);
            hh.push(g.h[i] / big_h);
            cs += model.sound_speed(r);
            let v_phi = (x * v - y * u) / r;
            let vk = model.v_kepler(r) * (r / (r * r + z * z).sqrt()).powf(1.5);
            lag += 1.0 - v_phi / vk;
        }
        let n = ix.len() as f64;
        let cs = cs / n;
        rows.push(GasStateRow {
            r_au: (e[0], e[1]),
            n: ix.len(),
            sigma_vr_over_cs: std_dev(&vr) / cs,
            sigma_vz_over_cs: std_dev(&vz) / cs,
            z_rms_over_h: (z2 / n).sqrt(),
            h_over_h: super::median(hh),
            rotation_lag: lag / n,
        });
    }
    rows
}
