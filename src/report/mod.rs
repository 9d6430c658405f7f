//! The reproduction report: the paper's figures (and those it lacks) drawn
//! from the cached runs of the two studies, the audit of each, and the
//! provenance, written as `reports/<profile>/report.md` and `index.html`
//! with the images beside them.

pub mod figures;
pub mod maps;

use crate::audit::{self, Audit, Status};
use crate::config::study::Study;
use crate::pipeline::cache::RunDir;
use std::path::{Path, PathBuf};

/// One dust run's snapshots, as the figures use them.
pub use crate::audit::DustRun as RunData;

/// A figure of the report.
struct Figure {
    title: &'static str,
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

fn audit_rows(a: &Audit, prefixes: &[&str]) -> Vec<String> {
    a.checks
        .iter()
        .filter(|c| prefixes.iter().any(|p| c.name.starts_with(p)))
        .map(|c| {
            format!(
                "| {} | {} | {} | {} |",
                c.name,
                c.measured.map_or("-".into(), |m| format!("{m:.4}")),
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

/// Draw every figure and write the report for the studies (the first the
/// low-resolution one, the second the high-resolution one) under
/// `out`; return the files written.
pub fn write(
    low: &Study,
    high: &Study,
    runs: &Path,
    out: &Path,
    audits: &[Audit],
) -> Result<Vec<PathBuf>, String> {
    figures::register_font();
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let model = audit::disk_model(low).ok_or("the low-resolution study is not a disk")?;
    let lr = audit::load_dust_runs(low, runs)?;
    let hr = audit::load_dust_runs(high, runs)?;
    let l: Vec<&RunData> = lr.iter().collect();
    let h: Vec<&RunData> = hr.iter().collect();
    let figs = vec![
        Figure {
            title: "Fig. 1: face-on dust density, low resolution",
            paper: "Dust density contours, disk face-on, at the end of the low-resolution runs; one quadrant per grain size; a colour bar in g cm^-3 (reading.md sect. 7, Fig. 1). Claims 10-15: 10 m no density increase; 1 m inner settling and pile-up; 10 cm efficient loss to the star; 1 cm strong enhancement; 1 mm outer disk depleted; 1 um indistinguishable from the initial distribution.",
            files: figures::fig1(out, &l)?,
            checks: &["claim10", "claim11", "claim14", "claim15"],
        },
        Figure {
            title: "Fig. 2: edge-on dust density, low resolution",
            paper: "The edge-on (r-z) views of the low-resolution runs, the sequence across sizes (caption missing from the OCR). Claims 16 and 22: flared dust disks for s > 1 m and s < 10 um; intermediate sizes depleted at a given height.",
            files: figures::fig2(out, &l)?,
            checks: &["claim16", "claim22"],
        },
        Figure {
            title: "Fig. 3: mu = 1 contours, high resolution",
            paper: "The mu = 1 contours (eq. 21) at the end of the high-resolution runs for 100 um, 1 mm and 1 cm; 10 cm never reaches mu = 1, so its contour is drawn at mu = 0.5; r 0-200 AU, z to ~40 AU. Inside a contour drag dominates (claim 7).",
            files: figures::fig3(out, &model, &h)?,
            checks: &["claim7", "claim8"],
        },
        Figure {
            title: "Fig. 4: Sigma(r) and midplane rho(r), high resolution",
            paper: "Surface density (top) and midplane volume density (bottom) against r at the end of the high-resolution runs, dust x100. Claim 17: the dust/gas volume density ratio rises from 1e-2 to ~10 at some radii; the surface density shows much less.",
            files: figures::fig4(out, &h)?,
            checks: &["claim17"],
        },
        Figure {
            title: "Fig. 5: rho_d(z) at 150 AU for 100 um",
            paper: "rho against z at r = 150 AU for 100 um dust at several times from injection (lightest) to the end (darkest), compared with Garaud & Lin (2004). Claim 19: self-similar settling with a much smaller density rise.",
            files: figures::fig5(out, &h)?,
            checks: &["claim19"],
        },
        Figure {
            title: "Fig. 6: v_z against z with Garaud's law",
            paper: "v_z against z beside eq. 22 evaluated with the simulated gas density and the code's c_s law, for 1 mm and 100 um at 400 yr after the dust is added (caption missing from the OCR). Claim 20: v_z ∝ -z, clear for 1 mm, weaker or noisier for 100 um.",
            files: figures::fig6(out, &model, &h)?,
            checks: &["settling_vs_support", "garaud_slope", "claim20"],
        },
        Figure {
            title: "Migration rate against grain size (not in the paper)",
            paper: "Claim 18: the radial migration rate peaks at 1 cm (Weidenschilling 1977: 1 m) and drops quickly either side; no figure in the paper.",
            files: figures::fig7(
                out,
                &model,
                audits
                    .iter()
                    .find(|a| a.file == low.file.display().to_string())
                    .map_or(&[][..], |a| &a.drift[..]),
            )?,
            checks: &["drift_", "claim18"],
        },
        Figure {
            title: "The realised stopping time in the disk against eq. 19 (not in the paper)",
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
    // provenance
    let mut prov = Vec::new();
    let mut total = 0.0;
    let mut seen = std::collections::BTreeSet::new();
    for s in [low, high] {
        for r in &s.runs {
            if !seen.insert(r.id.clone()) {
                continue;
            }
            let m = RunDir::new(runs, &r.id).manifest().ok().flatten();
            let wall = m.as_ref().map_or(0.0, |m| m.wall_s);
            total += wall;
            prov.push(format!(
                "| {} | {} | {} | {} | {:.1} | {} |",
                s.name,
                r.label(),
                r.id,
                m.as_ref()
                    .map_or("missing".into(), |m| m.state.name().to_string()),
                wall,
                m.as_ref().map_or("-".into(), |m| m.commit.clone())
            ));
        }
    }
    let profile = low.profile.clone().unwrap_or_else(|| "none".into());
    let (commit, machine) = (crate::pipeline::cache::current_commit(), machine());
    let rel = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let mut md = format!(
        "# dustsph reproduction of Barrière-Fouchet et al. 2005, profile `{profile}`\n\n\
         Generated by `dustsph report` from the run cache `{}`; commit `{}`; {}.\n\
         Each figure: the paper's statement (from `../shared/paper/reading.md` sect. 7), the figure drawn from this profile's runs, and the audit checks that belong to it. \
         At a reduced profile (`smoke`, `quick`) the dust phase is shorter than the paper's 8000 yr and the particle count lower: the checks on the final state and on the resolution say so (n/a).\n\n",
        runs.display(),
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
    for f in &figs {
        md.push_str(&format!("## {}\n\n**The paper:** {}\n\n", f.title, f.paper));
        html.push_str(&format!(
            "<h2>{}</h2><p><b>The paper:</b> {}</p>",
            html_escape(f.title),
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
                html_escape(f.title)
            ));
        }
        let mut rows = Vec::new();
        for a in audits {
            rows.extend(audit_rows(a, f.checks));
        }
        md.push_str("**This run:** the checks that belong to the figure.\n\n| check | measured | expected | status |\n| --- | --- | --- | --- |\n");
        html.push_str("<p><b>This run:</b> the checks that belong to the figure.</p><table><tr><th>check</th><th>measured</th><th>expected</th><th>status</th></tr>");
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
        "## Provenance\n\nCommit `{}`, machine: {}. Total wall time of the runs: {:.1} s.\n\n| study | run | id | state | wall [s] | commit |\n| --- | --- | --- | --- | --- | --- |\n{}\n",
        commit,
        machine,
        total,
        prov.join("\n")
    ));
    html.push_str(&format!(
        "<h2>Provenance</h2><p>Total wall time of the runs: {total:.1} s.</p><table><tr><th>study</th><th>run</th><th>id</th><th>state</th><th>wall [s]</th><th>commit</th></tr>"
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
