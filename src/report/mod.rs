//! The reproduction report: the paper's figures (and those it lacks) drawn
//! from the cached runs of the two studies, the audit of each, and the
//! provenance, written as `reports/<profile>/report.md` and `index.html`
//! with the images beside them.

pub mod figure_data;
pub mod figures;
pub mod maps;
pub mod multigrain;
pub mod verification;

use crate::audit::{self, fmt_measured, Audit, Status};
use crate::config::study::Study;
use std::path::{Path, PathBuf};

/// One dust run's snapshots, as the figures use them.
pub use crate::audit::DustRun as RunData;

/// A figure of the report.
struct Figure {
    title: String,
    paper: &'static str,
    files: Vec<PathBuf>,
    checks: &'static [&'static str],
}

/// The value after `key` and the separator on the first line of a /proc
/// file that starts with `key`.
fn proc_value(file: &str, key: &str) -> Option<String> {
    let t = std::fs::read_to_string(file).ok()?;
    let l = t.lines().find(|l| l.starts_with(key))?;
    Some(
        l[key.len()..]
            .trim_start_matches([' ', '\t', ':'])
            .trim()
            .to_string(),
    )
}

fn machine() -> String {
    let cpu = proc_value("/proc/cpuinfo", "model name").unwrap_or_else(|| "unknown CPU".into());
    let mem = proc_value("/proc/meminfo", "MemTotal")
        .and_then(|v| v.split_whitespace().next()?.parse::<f64>().ok())
        .map_or("?".into(), |k| format!("{:.0} GiB", k / 1048576.0));
    format!(
        "{cpu}, {} cores, {mem}",
        std::thread::available_parallelism().map_or(0, |n| n.get())
    )
}

/// The study of an audit, by its file's stem (`lowres`).
fn study_of(a: &Audit) -> String {
    Path::new(&a.file)
        .file_stem()
        .map_or_else(|| a.file.clone(), |s| s.to_string_lossy().into_owned())
}

fn audit_rows(a: &Audit, prefixes: &[&str]) -> Vec<String> {
    let study = study_of(a);
    a.checks
        .iter()
        .filter(|c| prefixes.iter().any(|p| c.name.starts_with(p)))
        .map(|c| {
            format!(
                "| {study} | {} | {} | {} | {} |",
                c.name,
                c.measured.map_or("-".into(), fmt_measured),
                c.expected.replace('|', "/"),
                match &c.status {
                    Status::Pass => "pass".to_string(),
                    Status::Fail => "**FAIL**".to_string(),
                    Status::NotAssessable(w) => format!("n/a: {w}"),
                }
            )
        })
        .collect()
}

/// Markdown table rows appended to the Markdown and, as HTML rows, to the
/// HTML.
fn push_rows(md: &mut String, html: &mut String, rows: &[String]) {
    for r in rows {
        md.push_str(r);
        md.push('\n');
        html.push_str(&html_row(r));
    }
}

/// A markdown table row as an HTML row (a failed check in red).
fn html_row(md_row: &str) -> String {
    let mut h = String::from("<tr>");
    for c in md_row.trim_matches('|').split(" | ") {
        let c = c.trim();
        let cls = if c.contains("FAIL") {
            " class=\"fail\""
        } else {
            ""
        };
        h.push_str(&format!(
            "<td{cls}>{}</td>",
            html_escape(&c.replace("**", ""))
        ));
    }
    h + "</tr>"
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A measured cause of a failed check (`reference/findings.yaml`).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Finding {
    /// The check's name, or a prefix of it.
    pub check: String,
    /// The study file's stem (`lowres`).
    pub study: String,
    /// The profile.
    pub profile: String,
    /// The cause, as measured.
    pub cause: String,
    /// The command or file that measured it.
    pub measured_by: String,
}

/// The findings file, compiled in.
pub const FINDINGS: &str = include_str!("../../reference/findings.yaml");

/// The measured causes of failed checks.
pub fn findings() -> Vec<Finding> {
    serde_saphyr::from_str(FINDINGS).expect("reference/findings.yaml parses")
}

/// The claim numbers a check's name is about: `claim4.x` -> 4,
/// `claim11-13` -> 11, 12, 13; none for other checks.
pub fn claim_numbers(name: &str) -> Vec<u32> {
    let Some(rest) = name.strip_prefix("claim") else {
        return Vec::new();
    };
    let digits = |s: &str| -> (Option<u32>, usize) {
        let n = s.chars().take_while(|c| c.is_ascii_digit()).count();
        (s[..n].parse().ok(), n)
    };
    let (Some(a), n) = digits(rest) else {
        return Vec::new();
    };
    match rest[n..].strip_prefix('-').map(digits) {
        Some((Some(b), _)) if b >= a => (a..=b).collect(),
        _ => vec![a],
    }
}

/// The measured cause of a failed check of study `st` at `profile`, in
/// words (with what measured it), if `reference/findings.yaml` has one.
fn cause_of(found: &[Finding], c: &audit::Check, st: &str, profile: &str) -> Option<String> {
    found
        .iter()
        .find(|f| c.name.starts_with(&f.check) && f.study == st && f.profile == profile)
        .map(|f| format!("{} (measured by {})", f.cause, f.measured_by))
}

/// The claims no check is about (settings, or statements without a
/// number: reference/paper_reading.md sect. 4).
const NO_CHECK: [u32; 5] = [1, 2, 23, 24, 25];

/// The failed checks that are about no claim, with their measured causes:
/// Markdown rows (study: check, cause).
fn other_failures(audits: &[Audit], profile: &str) -> Vec<String> {
    let found = findings();
    let mut rows = Vec::new();
    for a in audits {
        let st = study_of(a);
        for c in &a.checks {
            if c.status == Status::Fail && claim_numbers(&c.name).is_empty() {
                let cause = cause_of(&found, c, &st, profile)
                    .unwrap_or_else(|| "cause not yet measured".to_string());
                rows.push(format!(
                    "| {st} | {} | {} | {} |",
                    c.name,
                    c.measured.map_or("-".into(), fmt_measured),
                    cause.replace('|', "/")
                ));
            }
        }
    }
    rows
}

/// The verdict on each of the paper's 25 claims over the audits: FAIL if a
/// check of it failed, pass if one passed and none failed, else not
/// assessable with the checks' reason. Markdown rows: claim, verdict,
/// checks, cause of a failure.
fn verdict_rows(audits: &[Audit], profile: &str) -> Vec<String> {
    let found = findings();
    let missing_runs = audits
        .iter()
        .any(|a| a.checks.iter().any(|c| c.name.starts_with("run[")));
    (1..=25u32)
        .map(|n| {
            let mut checks = Vec::new();
            for a in audits {
                for c in &a.checks {
                    if claim_numbers(&c.name).contains(&n) {
                        checks.push((study_of(a), c));
                    }
                }
            }
            let failed: Vec<_> = checks.iter().filter(|(_, c)| c.status == Status::Fail).collect();
            let passed = checks.iter().any(|(_, c)| c.status == Status::Pass);
            let verdict = if !failed.is_empty() {
                "**FAIL**".to_string()
            } else if passed {
                "pass".to_string()
            } else if let Some((_, c)) = checks.first() {
                match &c.status {
                    Status::NotAssessable(w) => format!("n/a: {w}"),
                    _ => "n/a".into(),
                }
            } else if NO_CHECK.contains(&n) {
                "n/a: no check (a setting or a qualitative statement; reference/paper_reading.md sect. 4)".into()
            } else if missing_runs {
                "n/a: no check of it in these audits (some of the studies' runs are missing, see their `run[...]` rows; reference/paper_reading.md sect. 4 names its check, if it has one)".into()
            } else {
                "n/a: no check (a setting or a qualitative statement; reference/paper_reading.md sect. 4)".into()
            };
            let names: Vec<String> = checks
                .iter()
                .map(|(st, c)| {
                    format!(
                        "{st}: {} ({})",
                        c.name,
                        match &c.status {
                            Status::Pass => "pass",
                            Status::Fail => "FAIL",
                            Status::NotAssessable(_) => "n/a",
                        }
                    )
                })
                .collect();
            let causes: Vec<String> = failed
                .iter()
                .map(|(st, c)| {
                    let cause = cause_of(&found, c, st, profile)
                        .unwrap_or_else(|| "cause not yet measured".to_string());
                    format!("{}: {cause}", c.name)
                })
                .collect();
            format!(
                "| [{n}](../../reference/paper_reading.md#claim{n}) | {verdict} | {} | {} |",
                names.join("; ").replace('|', "/"),
                causes.join("; ").replace('|', "/")
            )
        })
        .collect()
}

/// The relaxed gas disk's state per radial bin, Markdown rows.
fn gas_state_rows(study: &str, red: &audit::StudyReduction) -> Vec<String> {
    red.relaxed
        .iter()
        .flat_map(|r| &r.state)
        .map(|r| {
            format!(
                "| {study} | {:.1}-{:.0} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.4} |",
                r.r_au.0,
                r.r_au.1,
                r.n,
                r.sigma_vr_over_cs,
                r.sigma_vz_over_cs,
                r.z_rms_over_h,
                r.h_over_h,
                r.rotation_lag
            )
        })
        .collect()
}

/// One dust run's figure data in a reduction file (`<id>.figures.cbor.gz`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct FigureReduction {
    /// [`audit::reduction::REDUCTION_VERSION`].
    pub version: u32,
    /// The data.
    pub figures: figures::RunFigures,
}

/// The figure data of a study's dust runs, in the study's order: measured
/// from the runs done in `runs` (and written to `dir`), else read back
/// from `dir`; runs neither done nor reduced are left out.
pub fn figure_reductions(
    study: &Study,
    runs: &Path,
    dir: &Path,
) -> Result<Vec<figures::RunFigures>, String> {
    use audit::reduction::{self as red, REDUCTION_VERSION};
    let model = audit::disk_model(study).ok_or("the study is not a disk")?;
    let mut out = Vec::new();
    for r in study
        .runs
        .iter()
        .filter(|r| r.experiment.add_dust.is_some())
    {
        let mut p = red::path(dir, &r.id, "figures");
        let loaded = audit::load_dust_run(r, runs)?;
        if loaded.is_none() && !p.exists() {
            // the same run by an earlier engine, as the audit reads it
            if let Some(id) = red::earlier_engine_id(dir, study, r)? {
                p = red::path(dir, &id, "figures");
            }
        }
        match loaded {
            Some(d) => {
                let f = red::through_encoding(&FigureReduction {
                    version: REDUCTION_VERSION,
                    figures: figures::measure(&model, &d)?,
                })?;
                red::write_gz(&p, &f)?;
                out.push(f.figures);
            }
            None if p.exists() => {
                let v = red::version_of(&p)?;
                if v != REDUCTION_VERSION {
                    return Err(format!(
                        "{}: reduction version {v}, this build reads {REDUCTION_VERSION}: remake it from the runs",
                        p.display()
                    ));
                }
                out.push(red::read_gz::<FigureReduction>(&p)?.figures);
            }
            None => {}
        }
    }
    Ok(out)
}

/// One study as the report draws it: its audit, its reductions and its
/// runs' figure data.
pub struct StudyResults<'a> {
    /// The study.
    pub study: &'a Study,
    /// Its audit.
    pub audit: &'a Audit,
    /// Its reductions.
    pub reduction: &'a audit::StudyReduction,
    /// Its dust runs' figure data.
    pub figures: &'a [figures::RunFigures],
}

/// Draw every figure and write the report for the studies (the first the
/// low-resolution one, the second the high-resolution one) under `out`,
/// from their reductions (`runs`: the run cache they were measured from,
/// named in the report); return the files written.
pub fn write(
    low: &StudyResults,
    high: &StudyResults,
    runs: &Path,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    figures::register_font();
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let audits = [low.audit.clone(), high.audit.clone()];
    let audits = &audits[..];
    let l: Vec<&figures::RunFigures> = low.figures.iter().collect();
    let h: Vec<&figures::RunFigures> = high.figures.iter().collect();
    // the high-resolution figures fall back on the low-resolution runs when
    // the high-resolution study has none at this profile, and say so
    let (h, h_note) = if h.is_empty() && !l.is_empty() {
        (
            l.clone(),
            " (drawn from the LOW-resolution runs: the high-resolution study has no runs at this profile)",
        )
    } else {
        (h, "")
    };
    let low_reduction = low.reduction;
    let high_s = high;
    let low = low.study;
    let high = high.study;
    let figs = vec![
        Figure {
            title: "Fig. 1: face-on dust density, low resolution".into(),
            paper: "Dust density contours, disk face-on, at the end of the low-resolution runs; one quadrant per grain size; a colour bar in g cm^-3 (reference/paper_reading.md, Fig. 1). Claims 10-15: 10 m no density increase; 1 m inner settling and pile-up; 10 cm efficient loss to the star; 1 cm strong enhancement; 1 mm outer disk depleted; 1 um indistinguishable from the initial distribution.",
            files: figures::fig1(out, &l)?,
            checks: &["claim10", "claim11", "claim12", "claim13", "claim14", "claim15"],
        },
        Figure {
            title: "Fig. 2: edge-on dust density, low resolution".into(),
            paper: "The edge-on (r-z) views of the low-resolution runs, the sequence across sizes (caption missing from the OCR). Claims 16 and 22: flared dust disks for s > 1 m and s < 10 um; intermediate sizes depleted at a given height.",
            files: figures::fig2(out, &l)?,
            checks: &["claim16", "claim22"],
        },
        Figure {
            title: format!("Fig. 3: mu = 1 contours, high resolution{h_note}"),
            paper: "The mu = 1 contours (eq. 21) at the end of the high-resolution runs for 100 um, 1 mm and 1 cm; 10 cm never reaches mu = 1, so its contour is drawn at mu = 0.5; r 0-200 AU, z to ~40 AU. Inside a contour drag dominates (claim 7).",
            files: figures::fig3(out, &h)?,
            checks: &["claim7", "claim8"],
        },
        Figure {
            title: format!("Fig. 4: Sigma(r) and midplane rho(r), high resolution{h_note}"),
            paper: "Surface density (top) and midplane volume density (bottom) against r at the end of the high-resolution runs, dust x100. Claim 17: the dust/gas volume density ratio rises from 1e-2 to ~10 at some radii; the surface density shows much less.",
            files: figures::fig4(out, &h)?,
            checks: &["claim17"],
        },
        Figure {
            title: format!("Fig. 5: rho_d(z) at 150 AU for 100 um{h_note}"),
            paper: "rho against z at r = 150 AU for 100 um dust at several times from injection (lightest) to the end (darkest), compared with Garaud & Lin (2004). Claim 19: self-similar settling with a much smaller density rise.",
            files: figures::fig5(out, &h)?,
            checks: &["claim19"],
        },
        Figure {
            title: format!("Fig. 6: v_z against z with Garaud's law{h_note}"),
            paper: "v_z against z beside eq. 22 evaluated with the simulated gas density and the code's c_s law, for 1 mm and 100 um at 400 yr after the dust is added (caption missing from the OCR). Claim 20: v_z ∝ -z, clear for 1 mm, weaker or noisier for 100 um.",
            files: figures::fig6(out, &h)?,
            checks: &["settling_vs_support", "garaud_slope", "claim20"],
        },
        Figure {
            title: "Migration rate against grain size (not in the paper)".into(),
            paper: "Claim 18: the radial migration rate peaks at 1 cm (Weidenschilling 1977: 1 m) and drops quickly either side; no figure in the paper.",
            files: figures::fig7(
                out,
                &audit::disk_model(low).ok_or("the low-resolution study is not a disk")?,
                audits
                    .iter()
                    .find(|a| a.file == low.file.display().to_string())
                    .map_or(&[][..], |a| &a.drift[..]),
            )?,
            checks: &["drift_", "claim18"],
        },
        Figure {
            title: "The realised stopping time in the disk against eq. 19 (not in the paper)".into(),
            paper: "Eq. 19-20: t_s = rho_s s / (rho_g c_s) in the Epstein regime, Stokes for s > 9 lambda / 4 (claims 3-4: Re < 1, Epstein for 1 um to 1 m). Here t_s is measured from the dynamics: the drag acceleration the engine realised over each grain's last step, divided by the slip the audit measures, per (R, z) bin, for grains with t_s > 100 drag steps.",
            files: figures::fig8(
                out,
                audits
                    .iter()
                    .find(|a| a.file == low.file.display().to_string())
                    .map_or(&[][..], |a| &a.coupling[..]),
            )?,
            checks: &["coupling_rate", "claim3", "claim4"],
        },
    ];
    // provenance: the manifests the reductions carry
    let mut prov = Vec::new();
    let mut total = 0.0;
    let mut seen = std::collections::BTreeSet::new();
    for (s, red) in [(low, low_reduction), (high, high_s.reduction)] {
        let read_back = &red.read_back;
        let manifests = red
            .relaxed
            .iter()
            .map(|r| (&r.manifest, &r.measured_at))
            .chain(red.runs.iter().map(|r| (&r.manifest, &r.measured_at)));
        for (m, measured_at) in manifests {
            if !seen.insert(m.id.clone()) {
                continue;
            }
            total += m.wall_s;
            let label = match &m.point {
                Some(p) => format!("{}[{p}]", m.stage),
                None => m.stage.clone(),
            };
            prov.push(format!(
                "| {} | {label} | {} | {} | {:.1} | {} | {} |",
                s.name,
                m.id,
                m.state.name(),
                m.wall_s,
                m.commit,
                if red.earlier_engine.contains(&label) {
                    format!(
                        "committed reduction of the run by engine {} (not yet run again by this one, whose id for it differs), measured at {measured_at}",
                        m.version
                    )
                } else if read_back.contains(&label) {
                    format!("committed reduction, measured at {measured_at}")
                } else {
                    "run cache".to_string()
                }
            ));
        }
        if red.relaxed.is_none() {
            prov.push(format!(
                "| {} | relax | - | missing | - | - | neither run nor reduced |",
                s.name
            ));
        }
        for l in &red.missing {
            prov.push(format!(
                "| {} | dust[grain_size = {l}] | - | missing | - | - | neither run nor reduced |",
                s.name
            ));
        }
    }
    let profile = low.profile.clone().unwrap_or_else(|| "none".into());
    let (commit, machine) = (crate::pipeline::cache::current_commit(), machine());
    // the cache as a reader can find it: below the working directory
    // relative to it, below the home directory as ~/..., else as given (a
    // report redrawn in another checkout then reads the same)
    let shown_path = |p: &Path| -> String {
        let abs = std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
        if let Some(r) = std::env::current_dir()
            .ok()
            .and_then(|d| std::fs::canonicalize(d).ok())
            .and_then(|d| abs.strip_prefix(&d).ok().map(Path::to_path_buf))
        {
            return r.display().to_string();
        }
        if let Some(r) = std::env::var_os("HOME")
            .map(PathBuf::from)
            .and_then(|h| abs.strip_prefix(&h).ok().map(Path::to_path_buf))
        {
            return format!("~/{}", r.display());
        }
        p.display().to_string()
    };
    let rel = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let mut md = format!(
        "# dustsph reproduction of Barrière-Fouchet et al. 2005, profile `{profile}`\n\n\
         Generated by `dustsph report` from the run cache `{}` and, for the runs absent from it, their committed reductions (`reduced/`; the provenance table says which); commit `{}`; {}.\n\
         Each figure: the paper's statement (from the project's reading of the paper, `reference/paper_reading.md` sect. 3 and 4), the figure drawn from this profile's runs, and the audit checks that belong to it. \
         At a reduced profile (`smoke`, `quick`) the dust phase is shorter than the paper's 8000 yr and the particle count lower: the checks on the final state and on the resolution say so (n/a).\n\n",
        shown_path(runs),
        commit,
        machine
    );
    let mut html = format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>dustsph reproduction, profile {profile}</title>\
         <style>body{{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em}}img{{max-width:100%;border:1px solid #ccc}}\
         table{{border-collapse:collapse;font-size:13px}}td,th{{border:1px solid #bbb;padding:2px 6px}}.fail{{color:#b00;font-weight:bold}}</style></head><body>\
         <h1>dustsph reproduction of Barrière-Fouchet et al. 2005, profile <code>{profile}</code></h1>\
         <p>Run cache <code>{}</code>; commit <code>{}</code>; {}.</p>",
        html_escape(&runs.display().to_string()),
        html_escape(&commit),
        html_escape(&machine)
    );
    // the verdict on each claim
    let vrows = verdict_rows(audits, &profile);
    md.push_str("## The paper's claims\n\nEach claim of `reference/paper_reading.md` sect. 4 with the verdict of its checks over both studies: FAIL if one failed, pass if one passed and none failed, else not assessable with why; a failure's measured cause from `reference/findings.yaml`.\n\n| claim | verdict | checks | cause of a failure |\n| --- | --- | --- | --- |\n");
    html.push_str("<h2>The paper's claims</h2><table><tr><th>claim</th><th>verdict</th><th>checks</th><th>cause of a failure</th></tr>");
    push_rows(&mut md, &mut html, &vrows);
    md.push('\n');
    html.push_str("</table>");
    let other = other_failures(audits, &profile);
    if !other.is_empty() {
        md.push_str("**The failed checks about no claim**, with their measured causes:\n\n| study | check | measured | cause |\n| --- | --- | --- | --- |\n");
        html.push_str("<p><b>The failed checks about no claim</b>, with their measured causes:</p><table><tr><th>study</th><th>check</th><th>measured</th><th>cause</th></tr>");
        push_rows(&mut md, &mut html, &other);
        md.push('\n');
        html.push_str("</table>");
    }
    // the relaxed gas disk
    md.push_str("## The gas disk after the relaxation\n\nPer radial bin, about the star: the particles' velocity dispersion over the model's c_s (the SPH noise the paper calls \"velocity dispersion\"), the layer's rms z and the median h over the model's H, and the rotation's lag `1 - <v_phi / v_K(R, z)>`.\n\n| study | R [AU] | gas | sigma_vR/c_s | sigma_vz/c_s | z_rms/H | h/H | lag |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    html.push_str("<h2>The gas disk after the relaxation</h2><table><tr><th>study</th><th>R [AU]</th><th>gas</th><th>sigma_vR/c_s</th><th>sigma_vz/c_s</th><th>z_rms/H</th><th>h/H</th><th>lag</th></tr>");
    for (st, red) in [(low, low_reduction), (high, high_s.reduction)] {
        push_rows(&mut md, &mut html, &gas_state_rows(&st.name, red));
    }
    md.push('\n');
    html.push_str("</table>");
    for f in &figs {
        md.push_str(&format!("## {}\n\n**The paper:** {}\n\n", f.title, f.paper));
        html.push_str(&format!(
            "<h2>{}</h2><p><b>The paper:</b> {}</p>",
            html_escape(&f.title),
            html_escape(f.paper)
        ));
        for p in f
            .files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
        {
            md.push_str(&format!("![{}]({})\n\n", f.title, rel(p)));
            html.push_str(&format!(
                "<p><img src=\"{}\" alt=\"{}\"></p>",
                rel(p),
                html_escape(&f.title)
            ));
            // the same figure at the quick profile, as a thumbnail: what
            // the resolution changes
            let quick = out.parent().map(|d| d.join("quick").join(rel(p)));
            if profile != "quick" && quick.as_ref().is_some_and(|q| q.exists()) {
                md.push_str(&format!(
                    "<img src=\"../quick/{0}\" width=\"320\" alt=\"the quick profile\"> *the same at the quick profile (2000 gas)*\n\n",
                    rel(p)
                ));
                html.push_str(&format!(
                    "<p><img src=\"../quick/{0}\" style=\"width:320px\" alt=\"the quick profile\"> the same at the quick profile (2000 gas)</p>",
                    rel(p)
                ));
            }
        }
        let mut rows = Vec::new();
        for a in audits {
            rows.extend(audit_rows(a, f.checks));
        }
        md.push_str("**This run:** the checks that belong to the figure.\n\n| study | check | measured | expected | status |\n| --- | --- | --- | --- | --- |\n");
        html.push_str("<p><b>This run:</b> the checks that belong to the figure.</p><table><tr><th>study</th><th>check</th><th>measured</th><th>expected</th><th>status</th></tr>");
        for r in &rows {
            md.push_str(r);
            md.push('\n');
            html.push_str(&html_row(r));
        }
        md.push('\n');
        html.push_str("</table>");
    }
    md.push_str("## The measurements behind the audit\n\n");
    html.push_str("<h2>The measurements behind the audit</h2>");
    for a in audits {
        let t = a.tables_markdown();
        md.push_str(&t);
        html.push_str(&format!("<pre>{}</pre>", html_escape(&t)));
    }
    md.push_str("## The whole audit\n\n");
    html.push_str("<h2>The whole audit</h2>");
    for a in audits {
        md.push_str(&format!("```\n{}```\n\n", a.table()));
        html.push_str(&format!("<pre>{}</pre>", html_escape(&a.table())));
    }
    md.push_str(&format!(
        "## Provenance\n\nCommit `{}`, machine: {}. Total wall time of the runs: {:.1} s.\n\n| study | run | id | state | wall [s] | commit | from |\n| --- | --- | --- | --- | --- | --- | --- |\n{}\n",
        commit,
        machine,
        total,
        prov.join("\n")
    ));
    html.push_str(&format!(
        "<h2>Provenance</h2><p>Total wall time of the runs: {total:.1} s.</p><table><tr><th>study</th><th>run</th><th>id</th><th>state</th><th>wall [s]</th><th>commit</th><th>from</th></tr>"
    ));
    for r in &prov {
        html.push_str(&html_row(r));
    }
    // marks the page with the number of images that failed to load (the
    // test suite renders it in headless Chromium and reads this back)
    html.push_str(
        "</table><script>window.addEventListener('load',function(){var n=0;\
         for(var i of document.images){if(!i.complete||i.naturalWidth===0)n++;}\
         document.body.setAttribute('data-missing-images',String(n));});</script></body></html>\n",
    );
    let mdp = out.join("report.md");
    let hp = out.join("index.html");
    crate::io::atomic::write_bytes(&mdp, md.as_bytes())?;
    crate::io::atomic::write_bytes(&hp, html.as_bytes())?;
    let mut files: Vec<PathBuf> = figs.into_iter().flat_map(|f| f.files).collect();
    files.push(mdp);
    files.push(hp);
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::claim_numbers;

    #[test]
    fn a_check_name_gives_the_claims_it_is_about() {
        assert_eq!(claim_numbers("claim4.rho_gas_max"), vec![4]);
        assert_eq!(claim_numbers("claim11-13"), vec![11, 12, 13]);
        assert_eq!(claim_numbers("claim20.vz_vs_z[1 mm]"), vec![20]);
        assert!(claim_numbers("coupling_rate[1 mm, 20-300 AU]").is_empty());
        assert!(claim_numbers("claims").is_empty());
    }

    #[test]
    fn the_findings_file_parses_and_names_known_studies() {
        for f in super::findings() {
            assert!(
                ["lowres", "highres", "drift_peak"].contains(&f.study.as_str()),
                "{f:?}"
            );
            assert!(!f.cause.is_empty() && !f.measured_by.is_empty(), "{f:?}");
        }
    }
}
