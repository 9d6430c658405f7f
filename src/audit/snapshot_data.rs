//! A disk snapshot as the audit reads it: every field it needs, in cgs,
//! positions and velocities about the star, and SPH interpolation of the
//! gas at any point (scatter form, each gas particle with its own h).

use crate::kernel::{CubicSpline, Kernel};
use crate::neighbours::KdTree;
use crate::particles::Vec3;
use crate::units;
use std::path::Path;

/// One phase's particles, cgs, about the star.
#[derive(Debug, Clone, Default)]
pub struct PhaseData {
    /// Ids.
    pub id: Vec<u64>,
    /// Positions, cm.
    pub pos: Vec<[f64; 3]>,
    /// Velocities, cm/s.
    pub vel: Vec<[f64; 3]>,
    /// Masses, g.
    pub mass: Vec<f64>,
    /// Smoothing lengths, cm.
    pub h: Vec<f64>,
    /// Own-phase SPH density, g/cm^3.
    pub rho: Vec<f64>,
    /// Sound speed at the particle, cm/s.
    pub cs: Vec<f64>,
    /// Grain radius, cm (dust).
    pub grain_size: Vec<f64>,
    /// Grain density, g/cm^3 (dust).
    pub grain_density: Vec<f64>,
    /// Stopping time, s, as the drag law evaluated it (dust).
    pub stopping_time: Vec<f64>,
    /// Drag regime code, 0 Epstein (dust).
    pub regime: Vec<f64>,
    /// Reynolds number (dust).
    pub reynolds: Vec<f64>,
    /// mu = 1 / (Omega t_s) (dust).
    pub mu: Vec<f64>,
    /// Hydrodynamic acceleration (pressure, viscosity) of the last force
    /// pass, cm/s^2 (empty in snapshots older than results version 5).
    pub acc_hydro: Vec<[f64; 3]>,
    /// Mean drag acceleration over the last drag step, cm/s^2 (dust; empty
    /// in snapshots older than results version 5).
    pub acc_drag: Vec<[f64; 3]>,
    /// Length of the last drag step, s (dust).
    pub drag_dt: Vec<f64>,
}

impl PhaseData {
    /// Cylindrical radius, cm.
    pub fn r(&self, i: usize) -> f64 {
        (self.pos[i][0].powi(2) + self.pos[i][1].powi(2)).sqrt()
    }
    /// Radial velocity, cm/s.
    pub fn v_r(&self, i: usize) -> f64 {
        let r = self.r(i).max(1e-300);
        (self.pos[i][0] * self.vel[i][0] + self.pos[i][1] * self.vel[i][1]) / r
    }
    /// Specific orbital energy about the star of mass `m_star_g`, erg/g:
    /// positive for a particle that is not bound to it.
    pub fn specific_energy(&self, i: usize, m_star_g: f64) -> f64 {
        let [x, y, z] = self.pos[i];
        let [u, v, w] = self.vel[i];
        let r = (x * x + y * y + z * z).sqrt().max(1e-300);
        0.5 * (u * u + v * v + w * w) - crate::units::G_CGS * m_star_g / r
    }
    /// Number of particles with positive energy about a star of `m_star_g`.
    pub fn unbound(&self, m_star_g: f64) -> usize {
        (0..self.len())
            .filter(|&i| self.specific_energy(i, m_star_g) > 0.0)
            .count()
    }
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.mass.len()
    }
    /// Whether empty.
    pub fn is_empty(&self) -> bool {
        self.mass.is_empty()
    }
}

/// A snapshot: gas, dust, star.
#[derive(Debug, Clone, Default)]
pub struct SnapshotData {
    /// Time, yr.
    pub time_yr: f64,
    /// Gas.
    pub gas: PhaseData,
    /// Dust.
    pub dust: PhaseData,
    /// Mass accreted by the star so far, g.
    pub accreted_g: f64,
    /// The star's position in the simulation's frame, cm (the phases'
    /// positions are about it).
    pub star_pos: [f64; 3],
}

fn read_phase(f: &hdf5::File, group: &str, star: ([f64; 3], [f64; 3])) -> hdf5::Result<PhaseData> {
    let Ok(g) = f.group(group) else {
        return Ok(PhaseData::default());
    };
    let l = units::LENGTH_CM;
    let v = units::velocity_cm_s();
    let m = units::MASS_G;
    let rho = units::density_g_cm3();
    let t = units::time_s();
    let vec3 = |name: &str, scale: f64, origin: [f64; 3]| -> hdf5::Result<Vec<[f64; 3]>> {
        let a: ndarray::Array2<f64> = g.dataset(name)?.read_2d()?;
        Ok((0..a.nrows())
            .map(|i| {
                [
                    (a[[i, 0]] - origin[0]) * scale,
                    (a[[i, 1]] - origin[1]) * scale,
                    (a[[i, 2]] - origin[2]) * scale,
                ]
            })
            .collect())
    };
    let s = |name: &str, scale: f64| -> hdf5::Result<Vec<f64>> {
        match g.dataset(name) {
            Ok(d) => Ok(d
                .read_raw::<f64>()?
                .into_iter()
                .map(|x| x * scale)
                .collect()),
            Err(_) => Ok(Vec::new()),
        }
    };
    Ok(PhaseData {
        id: g.dataset("ParticleIDs")?.read_raw()?,
        pos: vec3("Coordinates", l, star.0)?,
        vel: vec3("Velocities", v, star.1)?,
        mass: s("Masses", m)?,
        h: s("SmoothingLength", l)?,
        rho: s("Density", rho)?,
        cs: s("SoundSpeed", v)?,
        grain_size: s("GrainSize", l)?,
        grain_density: s("GrainDensity", rho)?,
        stopping_time: s("StoppingTime", t)?,
        regime: s("DragRegime", 1.0)?,
        reynolds: s("ReynoldsNumber", 1.0)?,
        mu: s("GaraudMu", 1.0)?,
        acc_hydro: if g.dataset("HydroAcceleration").is_ok() {
            vec3("HydroAcceleration", v / t, [0.0; 3])?
        } else {
            Vec::new()
        },
        acc_drag: if g.dataset("DragAcceleration").is_ok() {
            vec3("DragAcceleration", v / t, [0.0; 3])?
        } else {
            Vec::new()
        },
        drag_dt: s("DragStep", t)?,
    })
}

/// Read a snapshot written by the engine.
pub fn read(path: &Path) -> Result<SnapshotData, String> {
    crate::io::snapshot::verify(path)?;
    let go = || -> hdf5::Result<SnapshotData> {
        let f = hdf5::File::open(path)?;
        let time: f64 = f.group("Header")?.attr("Time")?.read_scalar()?;
        let (star, accreted) = match f.group("Star") {
            Ok(st) => {
                let p: Vec<f64> = st.attr("Position")?.read_raw()?;
                let v: Vec<f64> = st.attr("Velocity")?.read_raw()?;
                let a: f64 = st.attr("AccretedMass")?.read_scalar()?;
                (([p[0], p[1], p[2]], [v[0], v[1], v[2]]), a)
            }
            Err(_) => (([0.0; 3], [0.0; 3]), 0.0),
        };
        Ok(SnapshotData {
            time_yr: units::code_to_years(time),
            gas: read_phase(&f, "PartType0", star)?,
            dust: read_phase(&f, "PartType3", star)?,
            accreted_g: accreted * units::MASS_G,
            star_pos: star.0.map(|x| x * units::LENGTH_CM),
        })
    };
    go().map_err(|e| format!("{}: {e}", path.display()))
}

/// The gas at one point, interpolated from its particles (cgs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasSample {
    /// Density `sum_j m_j W(|x - x_j|, h_j)`.
    pub rho: f64,
    /// Velocity, normalised: `sum_j V_j v_j W / sum_j V_j W`, `V_j = m_j / rho_j`.
    pub vel: [f64; 3],
    /// Velocity, mass-weighted: `sum_j m_j v_j W / sum_j m_j W`.
    pub vel_mass_weighted: [f64; 3],
    /// The gas particles' hydrodynamic acceleration (pressure and
    /// viscosity, as the engine's force pass gave them), normalised like
    /// `vel`: the support the gas has and a grain lacks (NaN when the
    /// snapshot has none).
    pub acc_hydro: [f64; 3],
    /// Kernel-weighted mean smoothing length of the gas there.
    pub h: f64,
}

/// SPH interpolation of the gas at points: density and velocity.
pub struct GasField<'a> {
    gas: &'a PhaseData,
    tree: KdTree,
}

impl<'a> GasField<'a> {
    /// Build over the gas (a k-d tree of positions and h).
    pub fn new(gas: &'a PhaseData) -> Self {
        let pos: Vec<Vec3> = gas
            .pos
            .iter()
            .map(|p| Vec3::new(p[0], p[1], p[2]))
            .collect();
        let tree = KdTree::build(&pos, &gas.h, crate::domain::Domain::open());
        GasField { gas, tree }
    }

    /// Density sum_j m_j W(|x - x_j|, h_j) and the normalised velocity
    /// sum_j (m_j / rho_j) v_j W / sum_j (m_j / rho_j) W at `x`.
    pub fn at(&self, x: [f64; 3]) -> (f64, [f64; 3]) {
        let g = self.gas;
        let (mut rho, mut norm, mut v) = (0.0, 0.0, [0.0; 3]);
        self.tree.for_each_symmetric(
            Vec3::new(x[0], x[1], x[2]),
            0.0,
            CubicSpline::SUPPORT_Q,
            |j, _dx, r2| {
                let w = CubicSpline::w(r2.sqrt(), g.h[j]);
                rho += g.mass[j] * w;
                let vol = g.mass[j] / g.rho[j].max(1e-300);
                norm += vol * w;
                for (vk, gk) in v.iter_mut().zip(g.vel[j]) {
                    *vk += vol * w * gk;
                }
            },
        );
        if norm > 0.0 {
            for c in &mut v {
                *c /= norm;
            }
        }
        (rho, v)
    }

    /// Density, velocity, hydrodynamic acceleration and h of the gas at
    /// `x` (the neighbours summed in particle order: independent of the
    /// tree's walk).
    pub fn sample(&self, x: [f64; 3]) -> GasSample {
        let g = self.gas;
        let mut near: Vec<(usize, f64)> = Vec::new();
        self.tree.for_each_symmetric(
            Vec3::new(x[0], x[1], x[2]),
            0.0,
            CubicSpline::SUPPORT_Q,
            |j, _dx, r2| near.push((j, r2.sqrt())),
        );
        near.sort_unstable_by_key(|n| n.0);
        let with_acc = g.acc_hydro.len() == g.len();
        let (mut rho, mut norm, mut h_bar) = (0.0, 0.0, 0.0);
        let (mut vel, mut vel_m, mut acc) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        for &(j, r) in &near {
            let w = CubicSpline::w(r, g.h[j]);
            rho += g.mass[j] * w;
            let vol = g.mass[j] / g.rho[j].max(1e-300);
            norm += vol * w;
            h_bar += vol * w * g.h[j];
            for c in 0..3 {
                vel[c] += vol * w * g.vel[j][c];
                vel_m[c] += g.mass[j] * w * g.vel[j][c];
                if with_acc {
                    acc[c] += vol * w * g.acc_hydro[j][c];
                }
            }
        }
        if norm <= 0.0 || rho <= 0.0 {
            return GasSample {
                rho,
                vel,
                vel_mass_weighted: vel_m,
                acc_hydro: [f64::NAN; 3],
                h: f64::NAN,
            };
        }
        for c in 0..3 {
            vel[c] /= norm;
            vel_m[c] /= rho;
            acc[c] = if with_acc { acc[c] / norm } else { f64::NAN };
        }
        GasSample {
            rho,
            vel,
            vel_mass_weighted: vel_m,
            acc_hydro: acc,
            h: h_bar / norm,
        }
    }
}
