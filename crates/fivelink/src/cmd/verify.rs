//! `fivelink verify`: checks every paper under `derivations/` (or one, `--derivations DIR`)
//! with [`report::pipeline::verify_loaded`] (every own check, the ledger of printed claims, the
//! figures), writes one report per paper to `OUT/<paper>/` (summary.json, REPORT.md,
//! index.html, errata.tex, SVG figures) and the index of `OUT` (index.html, README.md) — and
//! runs the regression gate against each paper's `OUT/<paper>/baseline.json` (`--check`), the
//! only way to change it being `--bless`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;

use super::load_case;
use crate::error::{CliError, one_line, pipeline_error};

/// Arguments of `fivelink verify`.
#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// Case file (TOML) for the five-link gait paper; without it the built-in default case
    /// (Table 1, the paper's gait).
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// Output directory: one folder per paper and an index.
    #[arg(long, value_name = "DIR", default_value = "reports")]
    pub out: PathBuf,
    /// Compare each paper's new summary with its baseline and exit 1 on a regression.
    #[arg(long)]
    pub check: bool,
    /// Rewrite each paper's baseline from this run (the only way it changes).
    #[arg(long, conflicts_with = "check")]
    pub bless: bool,
    /// Baseline file (default `OUT/<paper>/baseline.json`); only with --derivations.
    #[arg(long, value_name = "FILE", requires = "derivations")]
    pub baseline: Option<PathBuf>,
    /// One paper's folder of claims, or a folder of paper folders (default: every folder of
    /// derivations/ in the current directory, else of the source tree this binary was built
    /// from).
    #[arg(long, value_name = "DIR")]
    pub derivations: Option<PathBuf>,
    /// A robot file replacing the one the paper's paper.toml names; only with --derivations.
    #[arg(long, value_name = "FILE", requires = "derivations")]
    pub robot: Option<PathBuf>,
    /// Also write the run as JUnit XML to FILE: a failing own check is a failure, a failing
    /// claim of a paper a skipped test case with the finding as its message.
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
}

/// The derivations root: `derivations/` under the current directory, else the one of the
/// source tree this binary was built from.
fn derivations_root() -> Result<PathBuf, CliError> {
    let here = PathBuf::from("derivations");
    if here.is_dir() {
        return Ok(here);
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../derivations");
    if built.is_dir() {
        return Ok(built);
    }
    Err(CliError::Input(
        "no derivations/ folder here or in the source tree; pass --derivations DIR".into(),
    ))
}

/// The paper folders to check: `--derivations DIR`, else every folder of the root.
pub fn paper_dirs(arg: Option<&Path>) -> Result<Vec<PathBuf>, CliError> {
    if let Some(p) = arg {
        if !p.is_dir() {
            return Err(CliError::Input(format!(
                "--derivations {}: not a directory",
                p.display()
            )));
        }
        // A folder of paper folders (`--derivations derivations`) stands for all of them.
        let has_toml = |d: &Path| {
            std::fs::read_dir(d).is_ok_and(|mut it| {
                it.any(|e| e.is_ok_and(|e| e.path().extension().is_some_and(|x| x == "toml")))
            })
        };
        if !has_toml(p) {
            let papers: Vec<PathBuf> = ledger::paper::folders(p)
                .map_err(|e| CliError::Input(one_line(&e.to_string())))?
                .into_iter()
                .filter(|d| has_toml(d))
                .collect();
            if !papers.is_empty() {
                return Ok(papers);
            }
        }
        return Ok(vec![p.to_path_buf()]);
    }
    let root = derivations_root()?;
    let dirs =
        ledger::paper::folders(&root).map_err(|e| CliError::Input(one_line(&e.to_string())))?;
    if dirs.is_empty() {
        return Err(CliError::Input(format!(
            "{}: no paper folders",
            root.display()
        )));
    }
    Ok(dirs)
}

/// A paper's checker refused an input (named as its flag), or failed.
fn paper_run_error(e: report::pipeline::PaperRunError) -> CliError {
    match e {
        report::pipeline::PaperRunError::Input { what, message } => {
            CliError::Input(format!("--{what}: {message}"))
        }
        report::pipeline::PaperRunError::Pipeline(e) => pipeline_error(e),
    }
}

/// The papers' folder names, for messages.
fn names(papers: &[ledger::paper::Paper]) -> String {
    papers
        .iter()
        .map(|p| p.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// A paper's folder name, which names its report folder.
fn folder_name(dir: &Path) -> String {
    dir.file_name()
        .map_or_else(|| "paper".to_string(), |n| n.to_string_lossy().into_owned())
}

/// Run `fivelink verify`.
pub fn run(args: &VerifyArgs) -> Result<u8, CliError> {
    let start = Instant::now();
    let dirs = paper_dirs(args.derivations.as_deref())?;
    // Each folder's paper.toml first: inputs its checker does not take are refused before
    // any file is read or any work done.
    let papers = dirs
        .iter()
        .map(|d| ledger::paper::load(d).map_err(|e| CliError::Input(one_line(&e.to_string()))))
        .collect::<Result<Vec<_>, _>>()?;
    if papers.len() > 1 {
        for (given, flag) in [
            (args.robot.is_some(), "--robot"),
            (args.baseline.is_some(), "--baseline"),
        ] {
            if given {
                return Err(CliError::Input(format!(
                    "{flag}: applies to one paper; --derivations names {} ({})",
                    papers.len(),
                    names(&papers)
                )));
            }
        }
    }
    let five_link = |p: &ledger::paper::Paper| p.checker == ledger::paper::Checker::FiveLinkGait;
    if let [paper] = papers.as_slice() {
        report::pipeline::accepts(paper, args.case.is_some(), args.robot.is_some())
            .map_err(paper_run_error)?;
    } else if args.case.is_some() && !papers.iter().any(five_link) {
        return Err(CliError::Input(format!(
            "--case: {} is checked on a robot file, not on a five-link case",
            names(&papers)
        )));
    }
    let case = match &args.case {
        Some(p) => Some(load_case(Some(p))?),
        None => None,
    };
    if let Some(r) = &args.robot
        && !r.is_file()
    {
        return Err(CliError::Input(format!(
            "--robot {}: no such file",
            r.display()
        )));
    }
    let baseline_of = |dir: &Path| {
        args.baseline
            .clone()
            .unwrap_or_else(|| args.out.join(folder_name(dir)).join("baseline.json"))
    };
    // Fail early, before any work, when the gate has nothing to compare with.
    if args.check {
        for d in &dirs {
            let b = baseline_of(d);
            if !b.is_file() {
                return Err(CliError::Input(format!(
                    "no baseline at {}: run `fivelink verify --bless` to create it",
                    b.display()
                )));
            }
        }
    }
    // The case goes to the five-link papers, the robot file to the robot papers.
    let inputs: Vec<report::pipeline::Inputs> = papers
        .iter()
        .map(|p| report::pipeline::Inputs {
            case: if five_link(p) { case.as_ref() } else { None },
            robot: if five_link(p) {
                None
            } else {
                args.robot.as_deref()
            },
        })
        .collect();
    let opts = report::pipeline::Options::default();
    // The papers are independent: verify them side by side (one thread each).
    let results: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = dirs
            .iter()
            .zip(&papers)
            .zip(&inputs)
            .map(|((d, p), i)| s.spawn(move || report::pipeline::verify_loaded(p, d, i, &opts)))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .map_err(|_| CliError::Failed("a verify thread panicked".into()))
            })
            .collect()
    });
    let mut verified = Vec::with_capacity(dirs.len());
    for (d, r) in dirs.iter().zip(results) {
        let v = r?.map_err(paper_run_error)?;
        verified.push((d.clone(), v));
    }

    report::atomic::ensure_dir(&args.out).map_err(|e| CliError::Input(format!("--out: {e}")))?;
    for (d, v) in &verified {
        let dir = args.out.join(folder_name(d));
        report::atomic::ensure_dir(&dir).map_err(|e| CliError::Input(format!("--out: {e}")))?;
        report::atomic::write_files(&dir, &v.files())
            .map_err(|e| CliError::Input(format!("--out: {e}")))?;
    }
    let entries =
        report::index::scan(&args.out).map_err(|e| CliError::Failed(format!("--out: {e}")))?;
    report::atomic::write_files(
        &args.out,
        &[
            (
                "index.html".to_string(),
                report::index::html(&entries).into_bytes(),
            ),
            (
                "README.md".to_string(),
                report::index::markdown(&entries).into_bytes(),
            ),
        ],
    )
    .map_err(|e| CliError::Input(format!("--out: {e}")))?;

    if let Some(path) = &args.junit {
        let papers: Vec<(String, &report::summary::Summary)> = verified
            .iter()
            .map(|(d, v)| (folder_name(d), &v.summary))
            .collect();
        let xml = report::junit::render_papers(&papers)
            .map_err(|e| CliError::Failed(format!("--junit: cannot write the XML: {e}")))?;
        report::atomic::write_atomic(path, xml.as_bytes())
            .map_err(|e| CliError::Input(format!("--junit {}: {e}", path.display())))?;
    }

    let mut code = 0;
    for (d, v) in &verified {
        let name = folder_name(d);
        println!("== {name}: {}", v.paper.title);
        println!("{}", v.ledger.table());
        for e in &v.figure_errors {
            eprintln!("fivelink: warning: {name}: figure not drawn: {e}");
        }
        let failed = v.failed_checks();
        println!(
            "own checks: {} of {} pass{}",
            v.summary.checks.len() - failed.len(),
            v.summary.checks.len(),
            if failed.is_empty() {
                String::new()
            } else {
                format!(
                    "; failing: {}",
                    failed
                        .iter()
                        .map(|c| c.id.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        );
        if !failed.is_empty() {
            code = 1;
        }
        let baseline = baseline_of(d);
        if args.bless {
            report::atomic::write_atomic(&baseline, v.summary_json.as_bytes())
                .map_err(|e| CliError::Input(format!("--bless: {e}")))?;
            println!("baseline {} rewritten from this run", baseline.display());
        }
        if args.check {
            let cmp = v
                .compare_with(&baseline)
                .map_err(|e| CliError::Input(e.to_string()))?;
            print!("{}", cmp.to_text());
            if cmp.has_regression() {
                println!("regression against {}", baseline.display());
                code = 1;
            } else {
                println!("no regression against {}", baseline.display());
            }
        }
    }
    println!(
        "{} report{} written to {} in {:.2} s",
        verified.len(),
        if verified.len() == 1 { "" } else { "s" },
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(code)
}
