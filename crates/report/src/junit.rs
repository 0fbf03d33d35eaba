//! `fivelink verify --junit FILE`: the run as JUnit XML, for CI systems that show test results
//! (GitHub, GitLab, Jenkins), written with `quick-junit` (nextest's JUnit writer).
//!
//! Two test suites per paper ([`render`] for one; [`render_papers`] names them
//! `<paper>/own-checks` and `<paper>/claims`):
//! * `own-checks`: one test case per own check of the tool; a failing check is a `<failure>`
//!   with its value and limit, so CI turns red when the tool itself is wrong.
//! * `claims`: one test case per printed claim of the paper. A claim that fails is a finding
//!   about the paper, not a defect of the tool: it is reported as `<skipped message="...">`
//!   with the verdict, how it was decided and the readings under which it holds. Skipped
//!   rather than a `<property>`, because test-result viewers list skipped cases with their
//!   message while most of them hide properties; and not a failure, so that a paper's errata
//!   do not make CI red (the regression gate, `--check`, is what fails when a verdict changes).
//!
//! No timestamps or durations are written: the file is a function of the summary, identical on
//! every machine.

use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};

use crate::summary::{CheckStatus, Summary};

/// The JUnit XML of a verify run of one paper named `name` (the paper's folder name).
pub fn render(name: &str, summary: &Summary) -> Result<String, quick_junit::SerializeError> {
    let mut report = Report::new(format!("fivelink verify {name}"));
    let (checks, claims) = suites("", summary);
    report.add_test_suite(checks);
    report.add_test_suite(claims);
    report.to_string()
}

/// The JUnit XML of a verify run of several papers: two suites per paper,
/// `<paper>/own-checks` and `<paper>/claims`, in the order given.
pub fn render_papers(papers: &[(String, &Summary)]) -> Result<String, quick_junit::SerializeError> {
    let mut report = Report::new("fivelink verify");
    for (name, summary) in papers {
        let (checks, claims) = suites(&format!("{name}/"), summary);
        report.add_test_suite(checks);
        report.add_test_suite(claims);
    }
    report.to_string()
}

/// The two suites of one summary, their names prefixed by `prefix`.
fn suites(prefix: &str, summary: &Summary) -> (TestSuite, TestSuite) {
    let mut checks = TestSuite::new(format!("{prefix}own-checks"));
    for c in &summary.checks {
        let status = match c.status {
            CheckStatus::Pass => TestCaseStatus::success(),
            CheckStatus::Fail => {
                let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                s.set_message(format!(
                    "{} = {:e} exceeds its limit {:e}",
                    c.id, c.value, c.limit
                ));
                s
            }
        };
        let mut case = TestCase::new(c.id.as_str(), status);
        case.set_classname("own-checks");
        checks.add_test_case(case);
    }
    let mut claims = TestSuite::new(format!("{prefix}claims"));
    for c in &summary.claims {
        let status = if c.status == "holds" {
            TestCaseStatus::success()
        } else {
            let mut s = TestCaseStatus::skipped();
            let how = if c.method.is_empty() {
                String::new()
            } else {
                format!(" ({})", c.method)
            };
            let under = if c.holds_under.is_empty() {
                "under no reading".to_owned()
            } else {
                format!("holds under {}", c.holds_under.join(", "))
            };
            let mut message = format!(
                "finding: eq ({}) {} {}{how}, residual {:e}; {under}",
                c.equation, c.id, c.status, c.residual
            );
            if let Some(d) = &c.difference {
                message.push_str(&format!("; printed − true = {d}"));
            }
            s.set_message(message);
            s
        };
        let mut case = TestCase::new(c.id.as_str(), status);
        case.set_classname(format!("claims.eq{}", c.equation));
        claims.add_test_case(case);
    }
    (checks, claims)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summary::{CheckRow, ClaimRow};

    fn claim(id: &str, status: &str) -> ClaimRow {
        ClaimRow {
            id: id.into(),
            equation: "3".into(),
            status: status.into(),
            method: "exact".into(),
            residual: 0.5,
            holds_under: vec![],
            difference: Some("m4 l1".into()),
            generated: None,
        }
    }

    #[test]
    fn a_failing_check_is_a_failure_and_a_failing_claim_a_finding() {
        let summary = Summary {
            claims: vec![claim("M14", "fails"), claim("M11", "holds")],
            checks: vec![
                CheckRow {
                    id: "a.ok".into(),
                    status: CheckStatus::Pass,
                    value: 1e-15,
                    limit: 1e-12,
                },
                CheckRow {
                    id: "b.bad".into(),
                    status: CheckStatus::Fail,
                    value: 2.0,
                    limit: 1.0,
                },
            ],
            sections: vec![],
        };
        let xml = render("paper", &summary).unwrap();
        assert_eq!(xml.matches("<testcase ").count(), 4);
        assert_eq!(xml.matches("<failure").count(), 1);
        assert!(xml.contains("b.bad = 2e0 exceeds its limit 1e0"), "{xml}");
        assert_eq!(xml.matches("<skipped ").count(), 1);
        assert!(xml.contains("printed − true = m4 l1"), "{xml}");
        assert!(!xml.contains("timestamp"), "{xml}");
        let two = render_papers(&[("a".into(), &summary), ("b".into(), &summary)]).unwrap();
        assert_eq!(two.matches("<testsuite ").count(), 4);
        assert!(two.contains("name=\"b/claims\""), "{two}");
        assert_eq!(two.matches("<failure").count(), 2);
    }
}
