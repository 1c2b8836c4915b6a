//! `report.html` opens in headless Chromium without console errors, and the paper's
//! first screen at 1280 px reads at a glance. Skips (with a message) when no Chromium is
//! installed; CI installs Debian's `chromium`.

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
    let profile = tempfile::tempdir().unwrap();
    let mut child = Command::new(browser)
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
            "--window-size=1280,800",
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
    let (dom, log) = load(&browser, &probed);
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
