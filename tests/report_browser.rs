//! `report.html` opens in headless Chromium without console errors, the paper's first
//! screen and a suite's at 1280 px read at a glance. Skips (with a
//! message) when no Chromium is installed; CI installs Debian's `chromium`.

mod common;
mod fixtures;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn find_browser() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|d| ["chromium", "chromium-browser", "google-chrome"].map(|b| d.join(b)))
        .find(|p| p.is_file())
}

/// Loads `page` headless; returns (the DOM after scripts ran, the browser's log).
fn load(browser: &Path, page: &Path) -> (String, String) {
    load_with(browser, page, &[])
}

/// [`load`] with more arguments for the browser (`--window-size=...`).
fn load_with(browser: &Path, page: &Path, extra: &[&str]) -> (String, String) {
    let profile = tempfile::tempdir().unwrap();
    let mut child = Command::new(browser)
        .args(extra)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
            "--dump-dom",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("file://{}", page.display()))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start chromium");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        out.read_to_string(&mut s).ok();
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        err.read_to_string(&mut s).ok();
        s
    });
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(120) {
            child.kill().ok();
            child.wait().ok();
            panic!("chromium did not finish in 120 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    (t_out.join().unwrap(), t_err.join().unwrap())
}

/// Console errors in Chromium's log: `CONSOLE` lines reporting an error or an uncaught
/// exception.
fn console_errors(log: &str) -> Vec<&str> {
    log.lines()
        .filter(|l| l.contains("CONSOLE") && (l.contains("Uncaught") || l.contains("rror")))
        .collect()
}

#[test]
fn report_html_has_no_console_errors() {
    let Some(browser) = find_browser() else {
        eprintln!(
            "SKIPPED report_html_has_no_console_errors: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend(fixtures::records("corridor"));
    fixtures::render(
        dir.path(),
        &records,
        &fixtures::problems(),
        &optbench::report::ReportSettings::default(),
    )
    .unwrap();

    // The detector sees a deliberate error (so a clean result means something).
    let bad = dir.path().join("bad.html");
    std::fs::write(
        &bad,
        "<!DOCTYPE html><html><body><script>no_such_function();</script></body></html>",
    )
    .unwrap();
    let (_, log) = load(&browser, &bad);
    assert!(
        !console_errors(&log).is_empty(),
        "the deliberate error was not detected:\n{log}"
    );

    let (dom, log) = load(&browser, &dir.path().join("report.html"));
    let errors = console_errors(&log);
    assert!(errors.is_empty(), "console errors:\n{}", errors.join("\n"));
    assert!(
        dom.contains("data-ready=\"1\""),
        "the page's script did not run to its end"
    );
    assert!(
        dom.matches("<svg").count() >= 10,
        "charts missing from the DOM"
    );
}

/// Appended to a copy of a page: measures its layout once parsed and writes it into the
/// DOM (`data-measure` on `<body>`), which `--dump-dom` returns: the page's width against
/// the window's, the widest table, and the first figure (its caption, top and bottom)
/// and whether a table comes before it.
const MEASURE: &str = r#"<script>
(function () {
  var tables = Array.prototype.slice.call(document.querySelectorAll("table"));
  var fig = document.querySelector("figure");
  var first = document.querySelector("figure, table");
  var r = {
    scroll: document.documentElement.scrollWidth,
    inner: window.innerWidth,
    height: window.innerHeight,
    widest: Math.max.apply(null, [0].concat(tables.map(function (t) {
      return t.getBoundingClientRect().right;
    }))),
    tables: tables.length,
    caption: fig ? fig.querySelector("figcaption").textContent : "",
    top: fig ? fig.getBoundingClientRect().top : -1,
    bottom: fig ? fig.getBoundingClientRect().bottom : -1,
    figure_first: first !== null && first.tagName === "FIGURE"
  };
  document.body.setAttribute("data-measure", JSON.stringify(r));
})();
</script>
"#;

/// Opens `page` (a copy with [`MEASURE`]) at 1280 x 800 and returns the measures.
fn measure(browser: &Path, page: &Path) -> serde_json::Value {
    let html = std::fs::read_to_string(page).unwrap();
    let copy = page.with_file_name("measured.html");
    std::fs::write(&copy, html.replace("</body>", &format!("{MEASURE}</body>"))).unwrap();
    let (dom, log) = load_with(browser, &copy, &["--window-size=1280,800"]);
    let at = dom
        .find("data-measure=\"")
        .unwrap_or_else(|| panic!("no measure in the DOM; log:\n{log}"));
    let rest = &dom[at + "data-measure=\"".len()..];
    let text = rest[..rest.find('"').unwrap()]
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap()
}

/// Issue 28: a suite's report opens with its runtime ECDFs per dimension and function
/// group, above the fold of a 1280 x 800 window, then the ranking, and nothing of it
/// (tables included) is wider than the window.
#[test]
fn a_suite_report_opens_with_ecdfs_and_fits_1280_px() {
    let Some(browser) = find_browser() else {
        eprintln!(
            "SKIPPED a_suite_report_opens_with_ecdfs_and_fits_1280_px: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    // The detector sees a page wider than the window and a figure below the fold.
    let bad = dir.path().join("bad.html");
    std::fs::write(
        &bad,
        "<!DOCTYPE html><html><body><div style=\"height:900px\"></div><table><tr>\
         <td><div style=\"width:2000px\">x</div></td></tr></table><figure><svg width=\"10\" height=\"10\">\
         </svg><figcaption>c</figcaption></figure></body></html>",
    )
    .unwrap();
    let m = measure(&browser, &bad);
    assert!(m["scroll"].as_f64() > m["inner"].as_f64(), "{m}");
    assert!(m["top"].as_f64() > m["height"].as_f64(), "{m}");
    assert_eq!(m["figure_first"], false, "{m}");

    let out = suite_report(
        dir.path(),
        "id = \"bbob\"\nfunctions = \"1-24\"\ndimensions = [2, 5, 10]\ninstances = \"1-2\"",
        &["random", "de", "cmaes@ipop", "nelder_mead"],
    );
    let m = opens_with_ecdfs(&browser, &out, "bbob");
    assert!(m["tables"].as_u64() > Some(3), "{m}");
    // The ranking follows the pictures, then the tables.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let at = |s: &str| md.find(s).unwrap_or_else(|| panic!("no `{s}` in {md}"));
    assert!(at("coco_ecdf_bbob_d10.svg") < at("### Ranking"));
    assert!(at("### Ranking") < at("| suite | dimension |"));
    assert!(at("| suite | dimension |") < at("## Per function and dimension"));
    assert!(
        md.contains("| f24 10-D | "),
        "cells named as cocopp names them"
    );
}

/// Runs a one-repetition experiment on the `[[suites]]` entry `suite` (its TOML keys) with
/// `optimizers` (ids, or an `[[optimizers]]` table's keys), 20 evaluations per dimension, into `dir/out`, and returns that directory.
fn suite_report(dir: &Path, suite: &str, optimizers: &[&str]) -> PathBuf {
    let out = dir.join("out");
    let registry = optbench::Registry::default();
    let mut text = format!(
        "name = \"suite\"\nseed = 1\nrepetitions = 1\nout = \"{}\"\n\
         [budget]\nevaluations_per_dim = 20\n\
         [report]\nsweeps = false\ndownstream = false\nioh = false\n\
         [[suites]]\n{suite}\n",
        out.display()
    );
    for o in optimizers {
        // An id, or the table's keys.
        let table = if o.contains('=') {
            o.to_string()
        } else {
            format!("id = \"{o}\"")
        };
        text.push_str(&format!("[[optimizers]]\n{table}\n"));
    }
    let exp =
        optbench::experiment::Experiment::parse(&text, &dir.join("s.toml"), &registry).unwrap();
    optbench::pipeline::run(
        &registry,
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap();
    out
}

/// Asserts that the report in `out` of suite `id`, at 1280 x 800, scrolls not sideways,
/// has no table wider than the window, and opens with the suite's 2-D runtime ECDFs,
/// above the fold, before any table; returns the measures.
fn opens_with_ecdfs(browser: &Path, out: &Path, id: &str) -> serde_json::Value {
    let m = measure(browser, &out.join("report.html"));
    assert!(
        m["scroll"].as_f64() <= m["inner"].as_f64(),
        "{id}: the page scrolls sideways: {m}"
    );
    assert!(
        m["widest"].as_f64() <= m["inner"].as_f64() && m["tables"].as_u64() > Some(0),
        "{id}: {m}"
    );
    assert_eq!(
        m["figure_first"], true,
        "{id}: a table before the first figure: {m}"
    );
    assert!(
        m["caption"]
            .as_str()
            .unwrap()
            .starts_with(&format!("{id} 2-D: runtime ECDFs")),
        "{id}: {m}"
    );
    // Above the fold: the figure starts in the first half of the window, and its first
    // row of panels (its upper half) shows.
    let (top, bottom, height) = (
        m["top"].as_f64().unwrap(),
        m["bottom"].as_f64().unwrap(),
        m["height"].as_f64().unwrap(),
    );
    assert!(
        top < height / 2.0 && top + 0.5 * (bottom - top) < height,
        "{id}: {m}"
    );
    m
}

/// Issue 28: the other kinds of suite open their reports as bbob does: two objectives
/// (hypervolume-target ECDFs), constraints (their feasibility table after the pictures
/// and the ranking, not before) and noise.
#[test]
fn other_suite_reports_open_with_ecdfs_and_fit_1280_px() {
    let Some(browser) = find_browser() else {
        eprintln!(
            "SKIPPED other_suite_reports_open_with_ecdfs_and_fit_1280_px: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    for (id, functions, optimizers) in [
        ("bbob-biobj", "1-10", ["random", "nsga2"]),
        ("bbob-constrained", "1-12", ["random", "de"]),
        (
            "bbob-noisy",
            "101-112",
            ["random", "id = \"de\"\nadapt = [\"ignore_noise\"]"],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let suite = format!(
            "id = \"{id}\"\nfunctions = \"{functions}\"\ndimensions = [2, 5]\ninstances = \"1-2\""
        );
        let out = suite_report(dir.path(), &suite, &optimizers);
        opens_with_ecdfs(&browser, &out, id);
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        let at = |s: &str| {
            md.find(s)
                .unwrap_or_else(|| panic!("{id}: no `{s}` in {md}"))
        };
        assert!(
            at(&format!("coco_ecdf_{id}_d05.svg")) < at("### Ranking"),
            "{id}"
        );
        assert!(at("### Ranking") < at("## Experiment"), "{id}");
        if id == "bbob-constrained" {
            assert!(at("### Ranking") < at("| optimizer | dimension | runs | feasible runs"));
        }
    }
}

/// Appended to a copy of a report page: measures the laid-out page at the window's size
/// and writes the numbers, as JSON, into `data-measure` of `<body>` (read from the dumped
/// DOM). Independent of the page's own script and style: it reads what the browser
/// computed.
const PROBE: &str = r#"<script>
(function () {
  var m = {scroll_width: document.documentElement.scrollWidth,
           inner_width: innerWidth, inner_height: innerHeight};
  var claims = Array.prototype.find.call(document.querySelectorAll("table"), function (t) {
    var th = t.querySelector("th");
    return th && th.textContent === "claim";
  });
  if (claims) {
    var row = claims.tBodies[0].rows[0];
    m.claim_text_align = getComputedStyle(row.cells[0]).textAlign;
    m.claim_header_align = getComputedStyle(claims.querySelector("th")).textAlign;
    var mark = row.cells[1].querySelector("span");
    m.verdict_word = mark ? mark.textContent : "";
    m.verdict_class = mark ? mark.className : "";
    m.verdict_background = mark ? getComputedStyle(mark).backgroundColor : "";
    m.claims_right = claims.getBoundingClientRect().right;
  }
  var num = document.querySelector("td.num");
  m.number_text_align = num ? getComputedStyle(num).textAlign : "";
  m.number_text = num ? num.textContent : "";
  var pic = document.querySelector("figure svg, figure img");
  m.figure_top = pic ? pic.getBoundingClientRect().top + scrollY : -1;
  document.body.setAttribute("data-measure", JSON.stringify(m));
})();
</script>
"#;

#[test]
fn the_paper_reports_first_screen_reads_at_a_glance() {
    let Some(browser) = find_browser() else {
        eprintln!(
            "SKIPPED the_paper_reports_first_screen_reads_at_a_glance: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = common::run_reduced_paper(dir.path(), "");
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let probed = out.join("probed.html");
    std::fs::write(&probed, page.replace("</body>", &format!("{PROBE}</body>"))).unwrap();
    let (dom, log) = load_with(&browser, &probed, &["--window-size=1280,800"]);
    let errors = console_errors(&log);
    assert!(errors.is_empty(), "console errors:\n{}", errors.join("\n"));
    let json = dom
        .split("data-measure=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or_else(|| panic!("the probe did not run:\n{log}"))
        .replace("&quot;", "\"");
    let m: serde_json::Value = serde_json::from_str(&json).unwrap();
    let num = |k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k} in {m}"));
    let text = |k: &str| m[k].as_str().unwrap_or_else(|| panic!("{k} in {m}"));
    assert_eq!(num("inner_width"), 1280.0, "{m}");
    // No sideways scroll: nothing is wider than the window.
    assert!(num("scroll_width") <= 1280.0, "{m}");
    assert!(num("claims_right") <= 1280.0, "{m}");
    // A picture on the first screen (the window's viewport, at most 800 px high).
    let fold = num("inner_height").min(800.0);
    assert!(fold >= 600.0, "{m}");
    assert!(
        (0.0..fold).contains(&num("figure_top")),
        "no figure above the fold: {m}"
    );
    // Text left, numbers right.
    assert!(["left", "start"].contains(&text("claim_text_align")), "{m}");
    assert!(
        ["left", "start"].contains(&text("claim_header_align")),
        "{m}"
    );
    assert_eq!(text("number_text_align"), "right", "{m}");
    assert!(text("number_text").parse::<f64>().is_ok(), "{m}");
    // The verdict: its word, with a colour of its own.
    assert!(
        ["holds", "holds only when", "does not hold", "not tested"].contains(&text("verdict_word")),
        "{m}"
    );
    assert!(text("verdict_class").contains("v-"), "{m}");
    let bg = text("verdict_background");
    assert!(
        !bg.is_empty() && bg != "rgba(0, 0, 0, 0)" && bg != "rgb(255, 255, 255)",
        "{m}"
    );
}
