//! The index of a reports folder (`reports/index.html` and `reports/README.md`): one row per
//! paper report found in it (`reports/<paper>/summary.json`), with its title, how many claims
//! hold and fail (and how many were judged exactly), its own checks, and links to its
//! `index.html` and `REPORT.md`.
//!
//! The index is a function of the summaries alone (read back from their files, sorted by folder
//! name), so it is as deterministic as they are, and a run that verifies one paper
//! (`--derivations DIR`) still lists every report in the folder.

use std::path::Path;

use crate::html::escape;
use crate::summary::{CheckStatus, Summary};

/// One paper's row of the index.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The report folder's name (`goswami-1998`).
    pub name: String,
    /// The paper (the summary's `paper` section; the folder name if it has none).
    pub title: String,
    /// Claims judged.
    pub claims: usize,
    /// Claims that hold.
    pub holds: usize,
    /// Claims judged exactly.
    pub exact: usize,
    /// Own checks run.
    pub checks: usize,
    /// Own checks that fail.
    pub failing_checks: usize,
}

impl Entry {
    /// The row of the report folder `name` with summary `s`.
    pub fn from_summary(name: &str, s: &Summary) -> Entry {
        let title = s
            .sections
            .iter()
            .find(|(k, _)| k == "paper")
            .and_then(|(_, v)| v.as_str().map(str::to_string))
            .unwrap_or_else(|| name.to_string());
        Entry {
            name: name.to_string(),
            title,
            claims: s.claims.len(),
            holds: s.claims.iter().filter(|c| c.status == "holds").count(),
            exact: s.claims.iter().filter(|c| c.method == "exact").count(),
            checks: s.checks.len(),
            failing_checks: s
                .checks
                .iter()
                .filter(|c| c.status == CheckStatus::Fail)
                .count(),
        }
    }
}

/// Why the index cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum IndexError {
    /// The folder cannot be listed or a summary cannot be read.
    #[error("cannot read {path}: {message}")]
    Read {
        /// The path.
        path: String,
        /// The cause.
        message: String,
    },
}

/// The rows of every `<root>/<name>/summary.json`, sorted by folder name.
pub fn scan(root: &Path) -> Result<Vec<Entry>, IndexError> {
    let err = |p: &Path, e: &dyn std::fmt::Display| IndexError::Read {
        path: p.display().to_string(),
        message: e.to_string(),
    };
    let mut dirs: Vec<_> = std::fs::read_dir(root)
        .map_err(|e| err(root, &e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("summary.json").is_file())
        .collect();
    dirs.sort();
    dirs.iter()
        .map(|d| {
            let file = d.join("summary.json");
            let text = std::fs::read_to_string(&file).map_err(|e| err(&file, &e))?;
            let s = Summary::from_json_str(&text).map_err(|e| err(&file, &e))?;
            let name = d
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            Ok(Entry::from_summary(&name, &s))
        })
        .collect()
}

fn claims_text(e: &Entry) -> String {
    format!(
        "{} of {} hold ({} judged exactly)",
        e.holds, e.claims, e.exact
    )
}

fn checks_text(e: &Entry) -> String {
    if e.failing_checks == 0 {
        format!("all {} pass", e.checks)
    } else {
        format!("{} of {} FAIL", e.failing_checks, e.checks)
    }
}

/// `index.html` of the reports folder: self-contained, no script, no network.
pub fn html(entries: &[Entry]) -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>fivelink: verified papers</title>\n<style>\nbody { margin: 0 auto; max-width: 1100px; padding: 1.5rem; color: #1a1a1a; font: 15px/1.5 -apple-system, \"Segoe UI\", Helvetica, Arial, \"Liberation Sans\", \"DejaVu Sans\", sans-serif; }\ntable { border-collapse: collapse; width: 100%; }\nth, td { text-align: left; vertical-align: top; padding: .3rem .5rem; border-bottom: 1px solid #d8d8d8; }\nth { background: #f3f3f3; }\na { color: #0072B2; }\n.bad { color: #D55E00; font-weight: 600; }\n</style>\n</head>\n<body>\n<h1>fivelink: verified papers</h1>\n<p>One report per folder of <code>derivations/</code>, written by <code>fivelink verify</code>. A claim that fails is a finding about the paper; an own check that fails is a defect of the tool.</p>\n<table>\n<thead><tr><th>paper</th><th>claims</th><th>own checks</th><th>report</th></tr></thead>\n<tbody>\n",
    );
    for e in entries {
        let checks = if e.failing_checks == 0 {
            escape(&checks_text(e))
        } else {
            format!("<span class=\"bad\">{}</span>", escape(&checks_text(e)))
        };
        out.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td><a href=\"{n}/index.html\">{n}/index.html</a> · <a href=\"{n}/REPORT.md\">REPORT.md</a></td></tr>\n",
            escape(&e.title),
            escape(&claims_text(e)),
            checks,
            n = escape(&e.name),
        ));
    }
    out.push_str("</tbody>\n</table>\n</body>\n</html>\n");
    out
}

/// `README.md` of the reports folder (what GitHub shows for it).
pub fn markdown(entries: &[Entry]) -> String {
    let mut out = String::from(
        "# fivelink: verified papers\n\nOne report per folder of `derivations/`, written by `fivelink verify`. A claim that fails is a finding about the paper; an own check that fails is a defect of the tool.\n\n| paper | claims | own checks | report |\n|---|---|---|---|\n",
    );
    for e in entries {
        out.push_str(&format!(
            "| {} | {} | {} | [{n}/REPORT.md]({n}/REPORT.md) |\n",
            e.title.replace('|', "\\|"),
            claims_text(e),
            checks_text(e),
            n = e.name,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summary::{CheckRow, ClaimRow};

    fn summary(holds: &[bool], failing_checks: usize) -> Summary {
        Summary {
            claims: holds
                .iter()
                .enumerate()
                .map(|(i, h)| ClaimRow {
                    id: format!("c{i}"),
                    status: if *h { "holds" } else { "fails" }.into(),
                    method: if i == 0 { "exact" } else { "sampled" }.into(),
                    ..ClaimRow::default()
                })
                .collect(),
            checks: (0..3)
                .map(|i| CheckRow {
                    id: format!("k{i}"),
                    status: if i < failing_checks {
                        CheckStatus::Fail
                    } else {
                        CheckStatus::Pass
                    },
                    value: 0.0,
                    limit: 0.0,
                })
                .collect(),
            sections: vec![("paper".into(), serde_json::json!("A & B (2000) <x>"))],
        }
    }

    #[test]
    fn the_index_counts_claims_and_checks_and_escapes_titles() {
        let e = Entry::from_summary("a-2000", &summary(&[true, false, true], 1));
        assert_eq!(
            (e.claims, e.holds, e.exact, e.checks, e.failing_checks),
            (3, 2, 1, 3, 1)
        );
        let h = html(std::slice::from_ref(&e));
        assert!(h.contains("A &amp; B (2000) &lt;x&gt;"), "{h}");
        assert!(h.contains("2 of 3 hold (1 judged exactly)"));
        assert!(h.contains("<span class=\"bad\">1 of 3 FAIL</span>"));
        assert!(h.contains("href=\"a-2000/index.html\""));
        let m = markdown(&[e]);
        assert!(m.contains("| A & B (2000) <x> | 2 of 3 hold (1 judged exactly) | 1 of 3 FAIL | [a-2000/REPORT.md](a-2000/REPORT.md) |"), "{m}");
    }

    #[test]
    fn scan_reads_every_report_folder_sorted() {
        let dir = tempfile::tempdir().unwrap();
        for (name, s) in [("b", summary(&[true], 0)), ("a", summary(&[false], 0))] {
            std::fs::create_dir(dir.path().join(name)).unwrap();
            std::fs::write(
                dir.path().join(name).join("summary.json"),
                s.to_json_string(&Default::default()),
            )
            .unwrap();
        }
        std::fs::create_dir(dir.path().join("empty")).unwrap();
        let names: Vec<String> = scan(dir.path())
            .unwrap()
            .into_iter()
            .map(|e| e.name)
            .collect();
        assert_eq!(names, ["a", "b"]);
    }
}
