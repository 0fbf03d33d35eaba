//! The HTML report in a real browser: headless Chromium loads `index.html` from disk and the
//! page's own script reports how many figures, and how many typeset formulas (MathML), rendered
//! with a non-zero bounding box.
//!
//! Needs `chromium` or `chromium-browser` on PATH (or `FIVELINK_CHROMIUM=/path/to/it`).
//! Without one the test prints "skipped: chromium not installed" and passes — unless
//! `FIVELINK_REQUIRE_BROWSER=1`, then it fails (CI sets it after installing Chromium).

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FIVELINK_CHROMIUM") {
        let p = PathBuf::from(p);
        return p.is_file().then_some(p);
    }
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser"] {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// Chromium, or `None` after saying the test is skipped — unless `FIVELINK_REQUIRE_BROWSER=1`
/// (CI), where a missing browser fails the test instead of skipping it.
fn chromium_or_skip() -> Option<PathBuf> {
    let found = find_chromium();
    if found.is_none() {
        assert!(
            std::env::var("FIVELINK_REQUIRE_BROWSER").as_deref() != Ok("1"),
            "FIVELINK_REQUIRE_BROWSER=1 but no chromium or chromium-browser on PATH \
             (install the Debian package `chromium`, or set FIVELINK_CHROMIUM)"
        );
        println!("skipped: chromium not installed");
    }
    found
}

/// A fresh, empty directory, removed with its contents when the guard drops.
fn fresh_dir(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("fivelink-browser-{name}-"))
        .tempdir()
        .expect("temp dir")
}

/// Runs Chromium headless on `page` and returns the DOM after load (`--dump-dom`); its
/// profile and the dumped DOM go into `scratch`.
fn dump_dom(chromium: &Path, page: &Path, scratch: &Path) -> String {
    let url = format!("file://{}", page.display());
    let profile = scratch.join("profile");
    let out_path = scratch.join("dom.html");
    std::fs::create_dir_all(scratch).expect("scratch dir");
    let out = std::fs::File::create(&out_path).expect("dom file");
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-dev-shm-usage",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .stdout(out)
        .stderr(Stdio::null())
        .spawn()
        .expect("start chromium");
    // A page of inline SVG loads in well under a second; 90 s covers a cold start on a
    // loaded 2-core machine.
    let deadline = Instant::now() + Duration::from_secs(90);
    loop {
        match child.try_wait().expect("wait for chromium") {
            Some(_) => break,
            None if Instant::now() > deadline => {
                let _ = child.kill();
                let _ = child.wait();
                panic!("chromium did not finish within 90 s on {url}");
            }
            None => std::thread::sleep(Duration::from_millis(100)),
        }
    }
    std::fs::read_to_string(&out_path).expect("read dumped DOM")
}

/// The value of `attr="…"` on the `<body>` element of a dumped DOM.
fn body_attr(dom: &str, attr: &str) -> Option<String> {
    let start = dom.find("<body")?;
    let tag = &dom[start..start + dom[start..].find('>')?];
    let key = format!("{attr}=\"");
    let i = tag.find(&key)? + key.len();
    Some(tag[i..i + tag[i..].find('"')?].to_string())
}

#[test]
fn every_figure_renders_in_headless_chromium() {
    let Some(chromium) = chromium_or_skip() else {
        return;
    };
    let tmp = fresh_dir("report");
    let dir = tmp.path().join("report");
    let input = support::report_input();
    let mut files: Vec<(String, String)> = input
        .figures
        .iter()
        .map(|f| (f.file_name.clone(), f.svg.clone()))
        .collect();
    files.push(("index.html".into(), report::html::render(&input)));
    report::atomic::write_files(&dir, &files).expect("write report");

    let dom = dump_dom(
        &chromium,
        &dir.join("index.html"),
        &tmp.path().join("chromium"),
    );
    let total = input.figures.len().to_string();
    let ok = body_attr(&dom, "data-figures-ok");
    let seen_total = body_attr(&dom, "data-figures-total");
    let errors = body_attr(&dom, "data-load-errors");
    assert_eq!(
        seen_total.as_deref(),
        Some(total.as_str()),
        "script did not run or saw another figure count; DOM starts {:?}",
        &dom.chars().take(300).collect::<String>()
    );
    assert_eq!(
        ok.as_deref(),
        Some(total.as_str()),
        "figures rendered: {ok:?} of {total}"
    );
    assert_eq!(errors.as_deref(), Some("0"), "load errors on the page");
    assert_eq!(
        dom.matches("data-rendered=\"true\"").count(),
        input.figures.len()
    );
    // Every typeset formula (MathML) renders with a non-zero box.
    let maths = report::html::render(&input).matches("<math ").count();
    assert!(maths >= 3);
    assert_eq!(
        body_attr(&dom, "data-math-total"),
        Some(maths.to_string()),
        "MathML elements seen"
    );
    assert_eq!(
        body_attr(&dom, "data-math-ok"),
        Some(maths.to_string()),
        "MathML elements rendered"
    );

    // Negative control: a page with one empty SVG and one hidden formula must report one
    // figure and one formula short, so the counts above really measure rendering.
    let mut broken = input.clone();
    broken.figures[0].svg =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"504\" height=\"336\"></svg>".into();
    let page = report::html::render(&broken).replacen("<math ", "<math style=\"display:none\" ", 1);
    let dir2 = tmp.path().join("broken");
    report::atomic::write_files(&dir2, &[("index.html", page)]).expect("write broken report");
    let dom = dump_dom(
        &chromium,
        &dir2.join("index.html"),
        &tmp.path().join("chromium2"),
    );
    let short = (input.figures.len() - 1).to_string();
    assert_eq!(
        body_attr(&dom, "data-figures-ok").as_deref(),
        Some(short.as_str())
    );
    assert_eq!(
        body_attr(&dom, "data-math-ok"),
        Some((maths - 1).to_string())
    );
}

/// The real report: the verify pipeline ([`report::pipeline::run`]) on the default case writes
/// index.html, headless Chromium loads it from disk,
/// and every figure of the report renders with no load error.
#[test]
fn the_verify_report_renders_in_headless_chromium() {
    let Some(chromium) = chromium_or_skip() else {
        return;
    };
    let tmp = fresh_dir("verify");
    let dir = tmp.path().join("report");
    let derivations =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../derivations/arous-boubaker-2014");
    let verified = report::pipeline::run(
        &gait::Case::default(),
        &derivations,
        &report::pipeline::Options::default(),
    )
    .expect("the pipeline runs on the default case");
    report::atomic::write_files(&dir, &verified.files()).expect("write report");
    // Every figure REPORT.md links to exists next to it.
    let md = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    let linked: Vec<&str> = md
        .split("](")
        .skip(1)
        .filter_map(|s| s.split(')').next())
        .filter(|s| s.ends_with(".svg"))
        .collect();
    assert!(
        linked.len() >= 8,
        "REPORT.md links {} figures",
        linked.len()
    );
    for f in &linked {
        assert!(
            dir.join(f).is_file(),
            "REPORT.md links {f}, which is missing"
        );
    }
    let dom = dump_dom(
        &chromium,
        &dir.join("index.html"),
        &tmp.path().join("chromium"),
    );
    let total = body_attr(&dom, "data-figures-total");
    assert!(
        total
            .as_deref()
            .and_then(|t| t.parse::<usize>().ok())
            .is_some_and(|n| n >= 8),
        "{total:?}"
    );
    assert_eq!(
        body_attr(&dom, "data-figures-ok"),
        total,
        "every figure renders"
    );
    // Every printed claim (97) and every erratum's correction is typeset as MathML, and every
    // formula renders with a non-zero box.
    let maths = body_attr(&dom, "data-math-total")
        .and_then(|t| t.parse::<usize>().ok())
        .unwrap_or(0);
    assert!(
        maths > verified.document.claims.len(),
        "{maths} MathML elements"
    );
    assert_eq!(
        body_attr(&dom, "data-math-ok"),
        Some(maths.to_string()),
        "every formula renders"
    );
    assert_eq!(body_attr(&dom, "data-load-errors").as_deref(), Some("0"));
}

/// The robot paper's report (derivations/goswami-1998 through [`report::pipeline::verify_paper`])
/// renders too: its three walking figures and every typeset claim (13, each with a MathML
/// formula), with no load error.
#[test]
fn the_compass_gait_report_renders_in_headless_chromium() {
    let Some(chromium) = chromium_or_skip() else {
        return;
    };
    let tmp = fresh_dir("goswami");
    let dir = tmp.path().join("report");
    let derivations = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../derivations/goswami-1998");
    let verified = report::pipeline::verify_paper(
        &derivations,
        &report::pipeline::Inputs::default(),
        &report::pipeline::Options::default(),
    )
    .expect("the robot pipeline runs");
    report::atomic::write_files(&dir, &verified.files()).expect("write report");
    let dom = dump_dom(
        &chromium,
        &dir.join("index.html"),
        &tmp.path().join("chromium"),
    );
    assert_eq!(body_attr(&dom, "data-figures-total").as_deref(), Some("3"));
    assert_eq!(body_attr(&dom, "data-figures-ok").as_deref(), Some("3"));
    let maths = body_attr(&dom, "data-math-total")
        .and_then(|t| t.parse::<usize>().ok())
        .unwrap_or(0);
    assert!(
        maths >= verified.document.claims.len(),
        "{maths} MathML elements for {} claims",
        verified.document.claims.len()
    );
    assert_eq!(
        body_attr(&dom, "data-math-ok"),
        Some(maths.to_string()),
        "every formula renders"
    );
    assert_eq!(body_attr(&dom, "data-load-errors").as_deref(), Some("0"));
}
