//! `REPORT.md`: the report as GitHub-flavoured Markdown, figures as relative links to the
//! `.svg` files written beside it.

use crate::document::{ReportInput, number};

/// Escapes text for a Markdown table cell: `|` and newlines would break the row.
fn cell(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('|', "\\|")
        .replace(['\r', '\n'], " ")
}

/// A formula as inline code (if it has no backtick), escaped for a table cell.
fn code(s: &str) -> String {
    if s.is_empty() {
        return String::new();
    }
    if s.contains('`') {
        cell(s)
    } else {
        format!("`{}`", s.replace('|', "\\|").replace(['\r', '\n'], " "))
    }
}

fn table(out: &mut String, header: &[&str], rows: &[Vec<String>]) {
    out.push_str(&format!("| {} |\n", header.join(" | ")));
    out.push_str(&format!(
        "|{}\n",
        header.iter().map(|_| "---|").collect::<String>()
    ));
    for r in rows {
        out.push_str(&format!("| {} |\n", r.join(" | ")));
    }
    out.push('\n');
}

/// Renders `REPORT.md`. Deterministic: the same input gives the same text.
pub fn render(input: &ReportInput) -> String {
    let mut out = String::new();
    out.push_str(&format!("# {}\n\n", input.title.replace('\n', " ")));
    out.push_str(&format!("{}\n\n", input.tally()));
    for n in &input.notes {
        out.push_str(&format!("{n}\n\n"));
    }

    out.push_str("## Claims\n\n");
    if input.claims.is_empty() {
        out.push_str("No claims were checked.\n\n");
    } else {
        let rows: Vec<Vec<String>> = input
            .claims
            .iter()
            .map(|c| {
                vec![
                    cell(&c.id),
                    cell(&c.equation),
                    format!("**{}**", cell(&c.status)),
                    number(c.residual),
                    cell(&c.holds_under_text()),
                    cell(&c.diagnosis),
                ]
            })
            .collect();
        table(
            &mut out,
            &[
                "id",
                "equation",
                "verdict",
                "residual",
                "holds under",
                "diagnosis",
            ],
            &rows,
        );
    }

    out.push_str("## Errata\n\n");
    if input.errata.is_empty() {
        out.push_str("No errata.\n\n");
    } else {
        let rows: Vec<Vec<String>> = input
            .errata
            .iter()
            .map(|e| {
                vec![
                    cell(&e.equation),
                    code(&e.printed),
                    code(&e.corrected),
                    cell(&e.evidence),
                ]
            })
            .collect();
        table(
            &mut out,
            &["equation", "printed", "corrected", "evidence"],
            &rows,
        );
    }

    out.push_str("## Figures\n\n");
    for (i, f) in input.figures.iter().enumerate() {
        out.push_str(&format!("### Figure {}. {}\n\n", i + 1, f.title));
        out.push_str(&format!("![{}]({})\n\n", cell(&f.title), f.file_name));
        out.push_str(&format!("*{}*\n\n", f.caption));
    }

    out.push_str("## Consistency\n\n");
    if input.consistency.is_empty() {
        out.push_str("No consistency results.\n\n");
    } else {
        let rows: Vec<Vec<String>> = input
            .consistency
            .iter()
            .map(|c| {
                vec![
                    cell(&c.id),
                    cell(&c.description),
                    number(c.value),
                    c.limit.map_or("—".to_string(), number),
                    if c.ok {
                        "consistent"
                    } else {
                        "**inconsistent**"
                    }
                    .to_string(),
                ]
            })
            .collect();
        table(&mut out, &["id", "what", "value", "limit", "result"], &rows);
    }

    out.push_str("## Own checks\n\n");
    if input.checks.is_empty() {
        out.push_str("No checks were run.\n\n");
    } else {
        let rows: Vec<Vec<String>> = input
            .checks
            .iter()
            .map(|c| {
                vec![
                    cell(&c.id),
                    cell(&c.description),
                    number(c.value),
                    number(c.limit),
                    if c.status_text() == "pass" {
                        "pass".to_string()
                    } else {
                        "**FAIL**".to_string()
                    },
                ]
            })
            .collect();
        table(&mut out, &["id", "what", "value", "limit", "status"], &rows);
    }
    if !input.case_summary.is_empty() {
        out.push_str("## Case\n\n");
        let rows: Vec<Vec<String>> = input
            .case_summary
            .iter()
            .map(|e| vec![code(&e.key), cell(&e.value)])
            .collect();
        table(&mut out, &["key", "value"], &rows);
    }

    // Exactly one trailing newline.
    while out.ends_with("\n\n") {
        out.pop();
    }
    out
}
