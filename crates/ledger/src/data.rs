//! Loading the claims files (`derivations/<paper>/*.toml`): schema, parsing, and the
//! per-claim errors that name file, line and id.
//!
//! The schema is documented in the header of `derivations/arous-boubaker-2014/claims.toml`
//! and in the README (ledger section). Every name is resolved against one [`Registry`]: the
//! five-link's, or a robot file's ([`crate::robot`]). A claim that does not parse, uses an
//! unknown symbol or names an unknown target becomes a [`ClaimError`]; the other claims load
//! normally. `paper.toml`, the file that names a paper's robot file, is not a claims file and
//! is skipped.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use symbolic::print::Glyph;

use crate::expr::{Expr, ExprError, Literal, MatExpr};
use crate::registry::Registry;

/// Where a claim is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum At {
    /// Seeded random θ, θ̇, t, with perturbed robot and gait parameters.
    Random,
    /// θ = θeq = (π/2, …, π/2), θ̇ = 0 (the paper's "|θeq" constants); t still random. The
    /// five-link paper's only.
    ThetaEq,
    /// A heel-strike configuration of a robot file with `[walking]`: the swing point on the
    /// ground, ahead of the stance contact, the rest random ([`crate::robot`]). Robot files
    /// only.
    HeelStrike,
}

/// The body of a claim: its printed (or corrected) expression.
#[derive(Clone, Debug)]
pub enum Body {
    /// One scalar expression per target entry, row-major.
    Entries(Vec<Expr>),
    /// One matrix expression whose value has the target's shape.
    Matrix(MatExpr),
}

impl Body {
    /// Every quantity the body reads.
    pub fn symbols(&self) -> Vec<usize> {
        match self {
            Body::Entries(es) => es
                .iter()
                .flat_map(|e| e.symbols().iter().copied())
                .collect(),
            Body::Matrix(m) => m.symbols(),
        }
    }
}

/// What a claim says it equals.
#[derive(Clone, Debug)]
pub struct Target {
    /// The name as written (`M14`, `D`, `eq4_A`).
    pub name: String,
    /// Quantity indices of the entries, row-major.
    pub entries: Vec<usize>,
    /// Rows × columns of the target.
    pub shape: (usize, usize),
    /// Quantity indices of the object whose magnitude scales the residual (the whole family).
    pub scale: Vec<usize>,
}

/// One printed formula, loaded.
#[derive(Clone, Debug)]
pub struct Claim {
    /// Stable id (the paper's symbol).
    pub id: String,
    /// The paper's equation number.
    pub equation: String,
    /// File it was read from.
    pub file: PathBuf,
    /// 1-based line of its `[[claim]]` table.
    pub line: usize,
    /// What it claims to equal.
    pub target: Target,
    /// Where it is evaluated.
    pub at: At,
    /// The printed expression.
    pub printed: Body,
    /// The printed text, for reports (entries joined by "; ", rows by " | ").
    pub printed_text: String,
    /// The correction, if any.
    pub corrected: Option<Body>,
    /// Its text.
    pub corrected_text: Option<String>,
    /// Judged only where this is > 0.
    pub condition: Option<Expr>,
    /// Quantities bound to their printed claims instead of the truth.
    pub uses_printed: Vec<usize>,
    /// For target `ddth_cl17`: id of the claim whose printed torque drives the true model.
    pub torque_from: Option<String>,
    /// The claim's `aliases` (written symbol → the quantity it stands for).
    pub aliases: HashMap<String, String>,
    /// Free-text note.
    pub note: Option<String>,
}

/// An auxiliary expression (not a printed claim): a scalar used by consistency checks
/// (`V_geom`), or a named vector or matrix of scalar expressions that matrix-form claims may
/// use by its id (Goswami's `Qm`, `Qp`).
#[derive(Clone, Debug)]
pub struct Auxiliary {
    /// Its id (e.g. `V_geom`, `Qm`).
    pub id: String,
    /// Rows (1 for a scalar).
    pub rows: usize,
    /// Columns (1 for a scalar or a vector).
    pub cols: usize,
    /// The entries, row-major (one for a scalar).
    pub entries: Vec<Expr>,
    /// How its id prints in a typeset formula (`symbol = "Q^{+}"`, read by
    /// [`symbolic::typeset::symbol`]); `None`: by the default rule (`\mathit{Qp}`).
    pub symbol: Option<Glyph>,
    /// What it is.
    pub note: Option<String>,
}

impl Auxiliary {
    /// The expression of a scalar auxiliary (`expr` a string); `None` for a vector or matrix.
    pub fn scalar(&self) -> Option<&Expr> {
        (self.rows * self.cols == 1).then(|| &self.entries[0])
    }

    /// As a named matrix of the matrix language.
    pub fn literal(&self) -> Literal {
        Literal {
            name: self.id.clone(),
            rows: self.rows,
            cols: self.cols,
            entries: self.entries.clone(),
        }
    }
}

/// A claim (or auxiliary entry) that could not be loaded; the others still are.
#[derive(Clone, Debug, PartialEq, Serialize, thiserror::Error)]
#[error("{file}:{line}: claim `{id}`: {message}")]
pub struct ClaimError {
    /// File.
    pub file: String,
    /// 1-based line of the claim's table.
    pub line: usize,
    /// Claim id (`<missing id>` if it has none).
    pub id: String,
    /// What is wrong.
    pub message: String,
}

/// Errors that stop loading altogether.
#[derive(Debug, thiserror::Error)]
pub enum LedgerError {
    /// The directory or a file cannot be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// A file is not valid TOML (or lacks the `[[claim]]` array).
    #[error("{file}: {message}")]
    Toml {
        /// The file.
        file: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// The directory holds no `.toml` file.
    #[error("no claims file (*.toml) in {dir}")]
    NoFiles {
        /// The directory.
        dir: String,
    },
    /// A key of a folder's `paper.toml` has a value its checker cannot use
    /// ([`crate::paper`]).
    #[error("{file}: {key}: {message}")]
    Paper {
        /// The file.
        file: String,
        /// The key.
        key: String,
        /// What was expected.
        message: String,
    },
    /// A robot file's claims cannot be checked (its vocabulary, model or truth).
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),
    /// A `symbol` key that cannot be used: its value is no symbol's LaTeX (empty, not a
    /// string, outside the notation of [`symbolic::typeset::symbol`]), or it is given to a
    /// table that defines no name of the formulas (a `[[claim]]`). Unlike a claim that does
    /// not load, this stops loading: the report would print a formula in a notation nobody
    /// wrote.
    #[error("{file}:{line}: {table} `{id}`: symbol: {message}")]
    Symbol {
        /// The file.
        file: String,
        /// 1-based line of the table.
        line: usize,
        /// `auxiliary` or `claim`.
        table: &'static str,
        /// The table's id (`<missing id>` if it has none).
        id: String,
        /// What is wrong.
        message: String,
    },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    #[allow(dead_code)]
    paper: Option<String>,
    #[serde(default)]
    claim: Vec<toml::Spanned<toml::Table>>,
    #[serde(default)]
    auxiliary: Vec<toml::Spanned<toml::Table>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawClaim {
    id: String,
    equation: String,
    target: String,
    printed: toml::Value,
    form: Option<String>,
    at: Option<At>,
    condition: Option<String>,
    #[serde(default)]
    uses_printed: Vec<String>,
    #[serde(default)]
    aliases: HashMap<String, String>,
    corrected: Option<toml::Value>,
    torque_from: Option<String>,
    note: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAux {
    id: String,
    expr: toml::Value,
    note: Option<String>,
}
// (`symbol` is taken out of the table before it is read into `RawAux`: a bad one stops
// loading, see `read_symbol`.)

fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Resolves a target name: a quantity or a family.
fn resolve_target(name: &str, reg: &Registry) -> Option<Target> {
    if let Some(q) = reg.quantity(name) {
        let fam = reg.family_of(q);
        return Some(Target {
            name: name.to_string(),
            entries: vec![q],
            shape: (1, 1),
            scale: (fam.offset..fam.offset + fam.len()).collect(),
        });
    }
    let fam = reg.family(name)?;
    let all: Vec<usize> = (fam.offset..fam.offset + fam.len()).collect();
    Some(Target {
        name: name.to_string(),
        entries: all.clone(),
        shape: (fam.rows, fam.cols),
        scale: all,
    })
}

/// What names resolve against while a file is read: the registry and the named matrices.
#[derive(Clone, Copy)]
struct Vocabulary<'a> {
    reg: &'a Registry,
    literals: &'a [Literal],
}

fn body_from(
    value: &toml::Value,
    form: Option<&str>,
    target: &Target,
    aliases: &HashMap<String, String>,
    vocab: Vocabulary<'_>,
) -> Result<(Body, String), String> {
    let err = |e: ExprError, t: &str| format!("expression `{t}` {e}");
    match (form, value) {
        (Some("matrix"), toml::Value::String(s)) => {
            let m = MatExpr::parse(s, aliases, vocab.reg, vocab.literals).map_err(|e| err(e, s))?;
            // Dry run with harmless values to catch shape errors now.
            let v = m.eval_with(&mut |_| 0.5).map_err(|e| err(e, s))?;
            if (v.nrows(), v.ncols()) != target.shape {
                return Err(format!(
                    "matrix expression has shape {}×{}, target `{}` is {}×{}",
                    v.nrows(),
                    v.ncols(),
                    target.name,
                    target.shape.0,
                    target.shape.1
                ));
            }
            Ok((Body::Matrix(m), s.clone()))
        }
        (Some("matrix"), _) => Err("form = \"matrix\" needs one string".into()),
        (Some(f), _) if f != "scalar" && f != "entries" => Err(format!("unknown form `{f}`")),
        (_, v) => {
            let (texts, rows_txt) = entry_texts(v)?;
            if texts.len() != target.entries.len() {
                return Err(format!(
                    "{} entries written, target `{}` has {}",
                    texts.len(),
                    target.name,
                    target.entries.len()
                ));
            }
            let mut es = Vec::new();
            for t in &texts {
                es.push(Expr::parse(t, aliases, vocab.reg).map_err(|e| err(e, t))?);
            }
            Ok((Body::Entries(es), rows_txt.join(" | ")))
        }
    }
}

/// The entry texts of a string, an array of strings or an array of arrays of strings
/// (row-major), and each row's text (entries joined by ", ").
fn entry_texts(v: &toml::Value) -> Result<(Vec<String>, Vec<String>), String> {
    let mut texts: Vec<String> = Vec::new();
    let mut rows_txt: Vec<String> = Vec::new();
    {
        {
            match v {
                toml::Value::String(s) => {
                    texts.push(s.clone());
                    rows_txt.push(s.clone());
                }
                toml::Value::Array(a) => {
                    for item in a {
                        match item {
                            toml::Value::String(s) => {
                                texts.push(s.clone());
                                rows_txt.push(s.clone());
                            }
                            toml::Value::Array(row) => {
                                let mut r = Vec::new();
                                for x in row {
                                    let s = x.as_str().ok_or("matrix entries must be strings")?;
                                    texts.push(s.to_string());
                                    r.push(s.to_string());
                                }
                                rows_txt.push(r.join(", "));
                            }
                            _ => return Err("entries must be strings".into()),
                        }
                    }
                }
                _ => return Err("`printed` must be a string or an array of strings".into()),
            }
        }
    }
    Ok((texts, rows_txt))
}

fn claim_from(
    table: toml::Table,
    file: &Path,
    line: usize,
    vocab: Vocabulary<'_>,
) -> Result<Claim, ClaimError> {
    let reg = vocab.reg;
    let id_guess = table
        .get("id")
        .and_then(|v| v.as_str())
        .unwrap_or("<missing id>")
        .to_string();
    let fail = |message: String| ClaimError {
        file: file.display().to_string(),
        line,
        id: id_guess.clone(),
        message,
    };
    let raw: RawClaim = toml::Value::Table(table)
        .try_into()
        .map_err(|e: toml::de::Error| fail(e.message().to_string()))?;
    let target = resolve_target(&raw.target, reg)
        .ok_or_else(|| fail(format!("unknown target `{}`", raw.target)))?;
    let (printed, printed_text) = body_from(
        &raw.printed,
        raw.form.as_deref(),
        &target,
        &raw.aliases,
        vocab,
    )
    .map_err(|m| fail(format!("printed: {m}")))?;
    let (corrected, corrected_text) = match &raw.corrected {
        None => (None, None),
        Some(v) => {
            let (b, t) = body_from(v, raw.form.as_deref(), &target, &raw.aliases, vocab)
                .map_err(|m| fail(format!("corrected: {m}")))?;
            (Some(b), Some(t))
        }
    };
    let condition = match &raw.condition {
        None => None,
        Some(c) => Some(
            Expr::parse(c, &raw.aliases, reg).map_err(|e| fail(format!("condition `{c}` {e}")))?,
        ),
    };
    let mut uses_printed = Vec::new();
    for name in &raw.uses_printed {
        let name = raw.aliases.get(name).unwrap_or(name);
        if let Some(q) = reg.quantity(name) {
            uses_printed.push(q);
        } else if let Some(f) = reg.family(name) {
            uses_printed.extend(f.offset..f.offset + f.len());
        } else {
            return Err(fail(format!("uses_printed: unknown symbol `{name}`")));
        }
    }
    if target.name == "ddth_cl17" && raw.torque_from.is_none() {
        return Err(fail(
            "target `ddth_cl17` needs `torque_from` (the claim of the control law)".into(),
        ));
    }
    Ok(Claim {
        id: raw.id,
        equation: raw.equation,
        file: file.to_path_buf(),
        line,
        target,
        at: raw.at.unwrap_or(At::Random),
        printed,
        printed_text,
        corrected,
        corrected_text,
        condition,
        uses_printed,
        torque_from: raw.torque_from,
        aliases: raw.aliases,
        note: raw.note,
    })
}

/// Everything read from a claims directory.
#[derive(Clone, Debug, Default)]
pub struct Loaded {
    /// The claims that loaded, in file order.
    pub claims: Vec<Claim>,
    /// Auxiliary expressions.
    pub auxiliary: Vec<Auxiliary>,
    /// Claims that could not be loaded.
    pub errors: Vec<ClaimError>,
}

/// Parses one claims file's text against `reg` (`file` is used in messages only).
pub fn parse_str(text: &str, file: &Path, reg: &Registry) -> Result<Loaded, LedgerError> {
    let raw = read_raw(text, file)?;
    let mut out = Loaded::default();
    parse_auxiliary(&raw, reg, &mut out)?;
    parse_claims(raw, reg, &mut out)?;
    check_references(&mut out);
    Ok(out)
}

/// One file, read as TOML but not yet resolved.
struct RawText {
    file: PathBuf,
    text: String,
    raw: RawFile,
}

fn read_raw(text: &str, file: &Path) -> Result<RawText, LedgerError> {
    let raw: RawFile = toml::from_str(text).map_err(|e| LedgerError::Toml {
        file: file.display().to_string(),
        message: e.to_string(),
    })?;
    Ok(RawText {
        file: file.to_path_buf(),
        text: text.to_string(),
        raw,
    })
}

/// The `symbol` of an `[[auxiliary]]` table, read (see [`LedgerError::Symbol`]).
fn read_symbol(
    value: &toml::Value,
    file: &Path,
    line: usize,
    id: &str,
) -> Result<Glyph, LedgerError> {
    let fail = |message: String| LedgerError::Symbol {
        file: file.display().to_string(),
        line,
        table: "auxiliary",
        id: id.to_string(),
        message,
    };
    let text = value.as_str().ok_or_else(|| {
        fail(format!(
            "must be a string of LaTeX (e.g. \"Q^{{+}}\"), found {}",
            value.type_str()
        ))
    })?;
    if text.trim().is_empty() {
        return Err(fail(
            "is empty; give the name's printed form in LaTeX (e.g. \"Q^{+}\") or leave the key out"
                .into(),
        ));
    }
    symbolic::typeset::symbol(text).map_err(|e| fail(format!("\"{text}\" {e}")))
}

/// Reads the `[[auxiliary]]` tables of one file into `out` (before any claim, so that every
/// claim of every file can use every named matrix). A bad `symbol` stops loading; any other
/// error of a table is kept in `out.errors`.
fn parse_auxiliary(raw: &RawText, reg: &Registry, out: &mut Loaded) -> Result<(), LedgerError> {
    let file = &raw.file;
    for sp in &raw.raw.auxiliary {
        let line = line_of(&raw.text, sp.span().start);
        let mut table = sp.get_ref().clone();
        let id = table
            .get("id")
            .and_then(|v| v.as_str())
            .unwrap_or("<missing id>")
            .to_string();
        let symbol = table
            .remove("symbol")
            .map(|v| read_symbol(&v, file, line, &id))
            .transpose()?;
        let fail = |message: String| ClaimError {
            file: file.display().to_string(),
            line,
            id: id.clone(),
            message,
        };
        let parsed: Result<RawAux, _> = toml::Value::Table(table).try_into();
        let a = match parsed {
            Err(e) => {
                out.errors.push(fail(e.message().to_string()));
                continue;
            }
            Ok(a) => a,
        };
        if reg.contains(&a.id) || out.auxiliary.iter().any(|o| o.id == a.id) {
            out.errors.push(fail(format!(
                "auxiliary id `{}` is already a symbol or another auxiliary",
                a.id
            )));
            continue;
        }
        let (rows, cols) = match &a.expr {
            toml::Value::Array(r) => match r.first() {
                Some(toml::Value::Array(c)) => (r.len(), c.len()),
                _ => (r.len(), 1),
            },
            _ => (1, 1),
        };
        let texts = match entry_texts(&a.expr) {
            Ok((texts, _)) if texts.len() == rows * cols && !texts.is_empty() => texts,
            Ok(_) => {
                out.errors
                    .push(fail("expr: rows of different lengths".into()));
                continue;
            }
            Err(m) => {
                out.errors.push(fail(format!("expr: {m}")));
                continue;
            }
        };
        let mut entries = Vec::with_capacity(texts.len());
        for t in &texts {
            match Expr::parse(t, &HashMap::new(), reg) {
                Ok(e) => entries.push(e),
                Err(e) => {
                    out.errors.push(fail(format!("expression `{t}` {e}")));
                    break;
                }
            }
        }
        if entries.len() == texts.len() {
            out.auxiliary.push(Auxiliary {
                id: a.id,
                rows,
                cols,
                entries,
                symbol,
                note: a.note,
            });
        }
    }
    Ok(())
}

/// Reads the `[[claim]]` tables of one file into `out` (ids unique across `out`). A claim
/// with a `symbol` key stops loading ([`LedgerError::Symbol`]): a claim is no name of the
/// formulas, its formulas print the names they use.
fn parse_claims(raw: RawText, reg: &Registry, out: &mut Loaded) -> Result<(), LedgerError> {
    let literals: Vec<Literal> = out.auxiliary.iter().map(Auxiliary::literal).collect();
    let vocab = Vocabulary {
        reg,
        literals: &literals,
    };
    let file = &raw.file;
    let elsewhere = out.claims.len();
    for sp in raw.raw.claim {
        let line = line_of(&raw.text, sp.span().start);
        if sp.get_ref().contains_key("symbol") {
            return Err(LedgerError::Symbol {
                file: file.display().to_string(),
                line,
                table: "claim",
                id: sp
                    .get_ref()
                    .get("id")
                    .and_then(|v| v.as_str())
                    .unwrap_or("<missing id>")
                    .to_string(),
                message: "a claim defines no name its formulas print; give `symbol` to the [[auxiliary]] whose id the formulas use".into(),
            });
        }
        match claim_from(sp.into_inner(), file, line, vocab) {
            Ok(c) => {
                if let Some(k) = out.claims.iter().position(|o| o.id == c.id) {
                    out.errors.push(ClaimError {
                        file: file.display().to_string(),
                        line,
                        id: c.id.clone(),
                        message: if k < elsewhere {
                            "duplicate id (already defined in another file)".into()
                        } else {
                            "duplicate id".into()
                        },
                    });
                } else {
                    out.claims.push(c);
                }
            }
            Err(e) => out.errors.push(e),
        }
    }
    Ok(())
}

/// Moves every claim for which `refused` gives a message into the errors (in claim order).
pub(crate) fn refuse(l: &mut Loaded, refused: impl Fn(&Claim) -> Option<String>) {
    let mut kept = Vec::with_capacity(l.claims.len());
    for c in std::mem::take(&mut l.claims) {
        match refused(&c) {
            None => kept.push(c),
            Some(message) => l.errors.push(ClaimError {
                file: c.file.display().to_string(),
                line: c.line,
                id: c.id.clone(),
                message,
            }),
        }
    }
    l.claims = kept;
}

/// Moves claims whose `torque_from` names no loaded claim into the errors.
fn check_references(l: &mut Loaded) {
    let ids: Vec<String> = l.claims.iter().map(|c| c.id.clone()).collect();
    refuse(l, |c| {
        let t = c.torque_from.as_ref()?;
        (!ids.contains(t)).then(|| format!("torque_from: no claim `{t}`"))
    });
}

/// The message for a claim at heel strike where the robot has no `[walking]` table.
pub(crate) const HEEL_STRIKE_NEEDS_WALKING: &str =
    "at = \"heel_strike\" needs a robot file with a [walking] table";

/// The file of a paper's folder that names its robot file; not a claims file.
pub const PAPER_FILE: &str = "paper.toml";

/// Reads every `*.toml` file of `dir` (sorted by name) but `paper.toml`, against `reg`.
pub fn load_dir(dir: &Path, reg: &Registry) -> Result<Loaded, LedgerError> {
    let io = |source| LedgerError::Io {
        path: dir.display().to_string(),
        source,
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter(|p| p.file_name().is_none_or(|n| n != PAPER_FILE))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(LedgerError::NoFiles {
            dir: dir.display().to_string(),
        });
    }
    let mut raws = Vec::with_capacity(files.len());
    for f in files {
        let text = std::fs::read_to_string(&f).map_err(|source| LedgerError::Io {
            path: f.display().to_string(),
            source,
        })?;
        raws.push(read_raw(&text, &f)?);
    }
    let mut all = Loaded::default();
    for r in &raws {
        parse_auxiliary(r, reg, &mut all)?;
    }
    for r in raws {
        parse_claims(r, reg, &mut all)?;
    }
    check_references(&mut all);
    Ok(all)
}
