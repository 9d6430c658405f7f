//! The snapshot schema: one table of every per-particle field written, with
//! its HDF5 name, unit and description (SWIFT's `io_make_output_field`).
//! The writer loops over this table; nothing else names a dataset.

use crate::particles::Particles;
use crate::units;

/// One column of particle data, for a subset of particles.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Scalars.
    F64(Vec<f64>),
    /// 3-vectors.
    Vec3(Vec<[f64; 3]>),
    /// Unsigned integers.
    U64(Vec<u64>),
}

/// One entry of the schema.
pub struct Field {
    /// Dataset name (GADGET names where a convention exists).
    pub name: &'static str,
    /// Unit in code units, as text.
    pub unit: &'static str,
    /// Factor converting the code value to cgs.
    pub cgs: fn() -> f64,
    /// What the field is.
    pub description: &'static str,
    /// Extract the column for the given particle indices.
    pub extract: fn(&Particles, &[usize]) -> Column,
}

fn one() -> f64 {
    1.0
}

/// Every per-particle field in a snapshot.
pub const SCHEMA: &[Field] = &[
    Field {
        name: "Coordinates",
        unit: "100 AU",
        cgs: || units::LENGTH_CM,
        description: "Particle positions",
        extract: |p, ix| Column::Vec3(ix.iter().map(|&i| p.pos[i].into()).collect()),
    },
    Field {
        name: "Velocities",
        unit: "100 AU / (1000/(2 pi) yr)",
        cgs: units::velocity_cm_s,
        description: "Particle velocities",
        extract: |p, ix| Column::Vec3(ix.iter().map(|&i| p.vel[i].into()).collect()),
    },
    Field {
        name: "Masses",
        unit: "Msun",
        cgs: || units::MASS_G,
        description: "Particle masses",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.mass[i]).collect()),
    },
    Field {
        name: "SmoothingLength",
        unit: "100 AU",
        cgs: || units::LENGTH_CM,
        description: "Smoothing length h (kernel support 2h), h = eta n^(-1/3)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.h[i]).collect()),
    },
    Field {
        name: "Density",
        unit: "Msun / (100 AU)^3",
        cgs: units::density_g_cm3,
        description: "SPH mass density of the particle's own phase",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.rho[i]).collect()),
    },
    Field {
        name: "NumberDensity",
        unit: "(100 AU)^-3",
        cgs: || units::LENGTH_CM.powi(-3),
        description: "SPH number density that sets h",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.number_density[i]).collect()),
    },
    Field {
        name: "SoundSpeed",
        unit: "100 AU / (1000/(2 pi) yr)",
        cgs: units::velocity_cm_s,
        description: "Isothermal sound speed at the particle",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.sound_speed[i]).collect()),
    },
    Field {
        name: "OtherPhaseDensity",
        unit: "Msun / (100 AU)^3",
        cgs: units::density_g_cm3,
        description:
            "SPH density of the other phase at the particle (gas density at a dust particle)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.rho_other[i]).collect()),
    },
    Field {
        name: "VolumeFraction",
        unit: "dimensionless",
        cgs: one,
        description: "Void fraction theta of the particle's phase (paper sect. 2)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.volume_fraction[i]).collect()),
    },
    Field {
        name: "GrainSize",
        unit: "100 AU",
        cgs: || units::LENGTH_CM,
        description: "Grain radius s (dust; 0 for gas)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.grain_size[i]).collect()),
    },
    Field {
        name: "DustSpecies",
        unit: "dimensionless",
        cgs: one,
        description: "Dust species: 1, 2, ... by ascending grain radius (then intrinsic density) among the dust of the snapshot, one per (GrainSize, GrainDensity); 0 for gas. Select one species with DustSpecies == k",
        extract: |p, ix| {
            let species = crate::particles::dust_species(p);
            Column::U64(ix.iter().map(|&i| species[i]).collect())
        },
    },
    Field {
        name: "GrainDensity",
        unit: "Msun / (100 AU)^3",
        cgs: units::density_g_cm3,
        description: "Intrinsic grain density (dust; inf for point grains, 0 for gas)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.grain_density[i]).collect()),
    },
    Field {
        name: "StoppingTime",
        unit: "1000/(2 pi) yr",
        cgs: units::time_s,
        description: "Stopping time of the configured convention (dust; inf without drag)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.stopping_time[i]).collect()),
    },
    Field {
        name: "HydroAcceleration",
        unit: "100 AU / (1000/(2 pi) yr)^2",
        cgs: || units::velocity_cm_s() / units::time_s(),
        description: "Hydrodynamic acceleration of the particle's last force pass: pressure and viscosity (gas), the mixed pressure (dust); no gravity, no drag",
        extract: |p, ix| Column::Vec3(ix.iter().map(|&i| p.acc_hydro[i].into()).collect()),
    },
    Field {
        name: "DragAcceleration",
        unit: "100 AU / (1000/(2 pi) yr)^2",
        cgs: || units::velocity_cm_s() / units::time_s(),
        description: "Mean drag acceleration over the particle's last drag step: the velocity change the drag operator made / DragStep (dust; 0 before the first)",
        extract: |p, ix| Column::Vec3(ix.iter().map(|&i| p.acc_drag[i].into()).collect()),
    },
    Field {
        name: "DragStep",
        unit: "1000/(2 pi) yr",
        cgs: units::time_s,
        description: "Length of the particle's last drag step (dust; 0 before the first)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.drag_dt[i]).collect()),
    },
    Field {
        name: "DragRegime",
        unit: "dimensionless",
        cgs: one,
        description: "0 Epstein, 1 Stokes Re<1, 2 Stokes 1<=Re<800, 3 Stokes Re>=800, 255 none",
        extract: |p, ix| Column::U64(ix.iter().map(|&i| p.drag_regime[i] as u64).collect()),
    },
    Field {
        name: "ReynoldsNumber",
        unit: "dimensionless",
        cgs: one,
        description: "Reynolds number of the grain's motion through the gas (dust)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.reynolds[i]).collect()),
    },
    Field {
        name: "GaraudMu",
        unit: "dimensionless",
        cgs: one,
        description: "Garaud et al. (2004) mu = 1/(Omega_K t_s) (dust, with a star; else 0)",
        extract: |p, ix| Column::F64(ix.iter().map(|&i| p.garaud_mu[i]).collect()),
    },
    Field {
        name: "ParticleIDs",
        unit: "dimensionless",
        cgs: one,
        description: "Persistent particle identifiers",
        extract: |p, ix| Column::U64(ix.iter().map(|&i| p.id[i]).collect()),
    },
];
