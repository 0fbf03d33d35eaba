//! `derivations/<paper>/paper.toml`: what a derivation folder is about — the paper's title, which
//! checker judges its claims, the robot file they are about, and the published periodic gait
//! to reproduce, if any.
//!
//! ```toml
//! title = "Goswami, Thuilot & Espiau (1998), A study of the passive gait of a compass-like biped robot"
//! checker = "robot"                         # or "five-link gait"
//! robot = "../../robots/compass-gait.toml"  # relative to this file; checker = "robot" only
//!
//! [cycle]                                   # optional; a robot with a [walking] table
//! published = [0.2187, -0.3234, -1.0918, -0.3772]  # post-impact q then q̇, the file's order
//! decimals = 4                              # as published: the check allows half a unit
//! guess_scale = 1.1                         # Newton starts from published × guess_scale
//! source = "Spong, Holm & Lee (2007), ..."
//! ```
//!
//! * `checker = "five-link gait"`: the claims use the five-link vocabulary of
//!   `crate::registry` and are judged with the paper's reduced model, closed form and
//!   controller on a case (`gait::Case`) — Arous & Boubaker (2014).
//! * `checker = "robot"`: the claims use the vocabulary of the robot file (`robot`) and are
//!   judged against its model.
//!
//! Errors are [`LedgerError`]s: `Io` and `Toml` as for the claims files, `Paper` for a key
//! whose value the checker cannot use.
//!
//! A folder without `paper.toml` is read as `checker = "five-link gait"` titled by its name,
//! so that a folder of five-link claims written before this file existed keeps working.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::data::LedgerError;

/// The name of the file this module reads; the claims loaders skip it.
pub use crate::data::PAPER_FILE;

/// What a derivation folder is about.
#[derive(Clone, Debug, PartialEq)]
pub struct Paper {
    /// The folder's name (`goswami-1998`): the name of its report folder.
    pub name: String,
    /// The paper, as the report's title cites it.
    pub title: String,
    /// Which checker judges the claims.
    pub checker: Checker,
    /// A published periodic gait to reproduce (`[cycle]`).
    pub cycle: Option<CycleReference>,
}

/// Which checker judges a folder's claims.
#[derive(Clone, Debug, PartialEq)]
pub enum Checker {
    /// The five-link vocabulary and the gait of (14)–(17) on a case.
    FiveLinkGait,
    /// The vocabulary of a robot file, judged against its model.
    Robot {
        /// The robot file, resolved relative to the folder.
        robot: PathBuf,
    },
}

/// A published periodic gait (post-impact state) of the robot, with its precision.
#[derive(Clone, Debug, PartialEq)]
pub struct CycleReference {
    /// The published post-impact state: q then q̇ in the robot file's coordinate order.
    pub published: Vec<f64>,
    /// Decimals as published (the state is reproduced when within half a unit of the last).
    pub decimals: u32,
    /// Newton's method starts from `published × guess_scale`.
    pub guess_scale: f64,
    /// Where the numbers are published.
    pub source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPaper {
    title: String,
    checker: String,
    robot: Option<String>,
    cycle: Option<RawCycle>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCycle {
    published: Vec<f64>,
    decimals: u32,
    guess_scale: f64,
    source: String,
}

/// Reads `dir/paper.toml` (see the module docs).
pub fn load(dir: &Path) -> Result<Paper, LedgerError> {
    let name = dir.file_name().map_or_else(
        || dir.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    if !dir.is_dir() {
        return Err(LedgerError::Io {
            path: dir.display().to_string(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "not a directory"),
        });
    }
    let file = dir.join(PAPER_FILE);
    if !file.exists() {
        return Ok(Paper {
            title: name.clone(),
            name,
            checker: Checker::FiveLinkGait,
            cycle: None,
        });
    }
    let text = std::fs::read_to_string(&file).map_err(|source| LedgerError::Io {
        path: file.display().to_string(),
        source,
    })?;
    parse(&text, &file, name)
}

/// Parses the text of a `paper.toml` at `file` for the folder called `name`.
pub fn parse(text: &str, file: &Path, name: String) -> Result<Paper, LedgerError> {
    let shown = file.display().to_string();
    let raw: RawPaper = toml::from_str(text).map_err(|e| LedgerError::Toml {
        file: shown.clone(),
        message: e.message().to_string()
            + &e.span()
                .map(|s| format!(" (line {})", text[..s.start].matches('\n').count() + 1))
                .unwrap_or_default(),
    })?;
    let value = |key: &str, message: String| LedgerError::Paper {
        file: shown.clone(),
        key: key.to_string(),
        message,
    };
    let checker = match (raw.checker.as_str(), raw.robot) {
        ("five-link gait", None) => Checker::FiveLinkGait,
        ("five-link gait", Some(_)) => {
            return Err(value(
                "robot",
                "only with checker = \"robot\" (the five-link gait takes its robot from the case)"
                    .into(),
            ));
        }
        ("robot", Some(r)) => Checker::Robot {
            robot: file.parent().unwrap_or(Path::new(".")).join(r),
        },
        ("robot", None) => {
            return Err(value(
                "robot",
                "missing: checker = \"robot\" needs the robot file".into(),
            ));
        }
        (other, _) => {
            return Err(value(
                "checker",
                format!("expected \"five-link gait\" or \"robot\", found \"{other}\""),
            ));
        }
    };
    let cycle = match raw.cycle {
        None => None,
        Some(c) => {
            if c.published.is_empty() || c.published.iter().any(|x| !x.is_finite()) {
                return Err(value(
                    "cycle.published",
                    "expected a non-empty list of finite numbers (q then q̇)".into(),
                ));
            }
            if !(c.guess_scale.is_finite() && c.guess_scale > 0.0) {
                return Err(value(
                    "cycle.guess_scale",
                    format!("expected a positive number, found {}", c.guess_scale),
                ));
            }
            if c.decimals > 15 {
                return Err(value(
                    "cycle.decimals",
                    format!("expected at most 15, found {}", c.decimals),
                ));
            }
            Some(CycleReference {
                published: c.published,
                decimals: c.decimals,
                guess_scale: c.guess_scale,
                source: c.source,
            })
        }
    };
    if cycle.is_some() && checker == Checker::FiveLinkGait {
        return Err(value(
            "cycle",
            "only with checker = \"robot\" (a robot file with a [walking] table)".into(),
        ));
    }
    Ok(Paper {
        name,
        title: raw.title,
        checker,
        cycle,
    })
}

/// The derivation folders under `root` (every sub-folder, sorted by name).
pub fn folders(root: &Path) -> Result<Vec<PathBuf>, LedgerError> {
    let io = |source| LedgerError::Io {
        path: root.display().to_string(),
        source,
    };
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    Ok(dirs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_text(text: &str) -> Result<Paper, LedgerError> {
        parse(text, Path::new("d/x/paper.toml"), "x".into())
    }

    #[test]
    fn a_robot_paper_resolves_its_robot_relative_to_the_file() {
        let p = parse_text(
            "title = \"T\"\nchecker = \"robot\"\nrobot = \"../../robots/r.toml\"\n[cycle]\npublished = [1.0, 2.0]\ndecimals = 4\nguess_scale = 1.1\nsource = \"S\"\n",
        )
        .unwrap();
        assert_eq!(
            p.checker,
            Checker::Robot {
                robot: PathBuf::from("d/x/../../robots/r.toml")
            }
        );
        assert_eq!(p.cycle.unwrap().published, [1.0, 2.0]);
    }

    #[test]
    fn bad_papers_name_the_key() {
        for (text, key) in [
            ("title = \"T\"\nchecker = \"walk\"\n", "checker"),
            ("title = \"T\"\nchecker = \"robot\"\n", "robot"),
            (
                "title = \"T\"\nchecker = \"five-link gait\"\nrobot = \"r.toml\"\n",
                "robot",
            ),
            (
                "title = \"T\"\nchecker = \"robot\"\nrobot = \"r\"\n[cycle]\npublished = []\ndecimals = 4\nguess_scale = 1.1\nsource = \"S\"\n",
                "cycle.published",
            ),
            (
                "title = \"T\"\nchecker = \"robot\"\nrobot = \"r\"\n[cycle]\npublished = [1.0]\ndecimals = 4\nguess_scale = -1.0\nsource = \"S\"\n",
                "cycle.guess_scale",
            ),
        ] {
            let e = parse_text(text).unwrap_err().to_string();
            assert!(e.contains(&format!(": {key}: ")), "{e}");
        }
        let e = parse_text("title = \"T\"\nchecker = \"robot\"\nrobt = \"r\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("robt") && e.contains("line 3"), "{e}");
    }
}
