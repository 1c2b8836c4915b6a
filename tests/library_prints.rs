//! Library code never prints: only the CLI (`src/cli.rs`, `src/main.rs` and the writer
//! it prints through, `src/console.rs`) writes to stdout and stderr. Everything else
//! returns what it has to say (a value, an error, a note) to its caller. Comments, doc
//! comments (their examples may print), string literals and unit-test modules are left
//! out; benches and tests are not library code.

mod common;

use common::{before_tests, rust_sources};
use std::path::Path;

/// The printing macros.
const PRINTS: [&str; 4] = ["println!", "eprintln!", "print!", "eprint!"];

/// The files that may print, relative to the workspace root.
const FRONT_END: [&str; 3] = ["src/cli.rs", "src/main.rs", "src/console.rs"];

/// `text` with comments removed and the contents of string and character literals
/// blanked (`"..."`, `r#"..."#`, `b"..."`, `'x'`), line breaks kept, so that what is
/// left is code.
fn code_only(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    // Whether c[i] starts a token (not the middle of an identifier such as `bar`).
    let starts = |i: usize| i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_');
    while i < c.len() {
        match c[i] {
            '/' if c.get(i + 1) == Some(&'/') => {
                while i < c.len() && c[i] != '\n' {
                    i += 1;
                }
            }
            '/' if c.get(i + 1) == Some(&'*') => {
                let mut depth = 0;
                while i < c.len() {
                    if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                        depth += 1;
                        i += 2;
                    } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        if c[i] == '\n' {
                            out.push('\n');
                        }
                        i += 1;
                    }
                }
            }
            'r' | 'b' if starts(i) && raw_string_at(&c, i).is_some() => {
                let (hashes, open) = raw_string_at(&c, i).unwrap_or_default();
                out.push_str("\"\"");
                i = open + 1;
                let close: Vec<char> = std::iter::once('"')
                    .chain(std::iter::repeat_n('#', hashes))
                    .collect();
                while i < c.len() && !c[i..].starts_with(&close) {
                    if c[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
                i += close.len();
            }
            '"' => {
                out.push_str("\"\"");
                i += 1;
                while i < c.len() && c[i] != '"' {
                    // An escape is two characters: `\"`, or `\` before a line break.
                    let n = if c[i] == '\\' { 2 } else { 1 };
                    out.extend(c[i..(i + n).min(c.len())].iter().filter(|&&ch| ch == '\n'));
                    i += n;
                }
                i += 1;
            }
            // A character literal ('x', '\n', '\''); a lifetime (`'a`) is code.
            '\'' if c.get(i + 1) == Some(&'\\') || c.get(i + 2) == Some(&'\'') => {
                out.push_str("' '");
                // Past the quote and the first character (or the escape's two).
                i += if c.get(i + 1) == Some(&'\\') { 3 } else { 2 };
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            }
            ch => {
                out.push(ch);
                i += 1;
            }
        }
    }
    out
}

/// At `i`, a raw string's `r`, `br` or `r#...#"`: its number of `#` and where its
/// opening quote is.
fn raw_string_at(c: &[char], i: usize) -> Option<(usize, usize)> {
    let r = if c[i] == 'b' { i + 1 } else { i };
    if c.get(r) != Some(&'r') {
        return None;
    }
    let hashes = c[r + 1..].iter().take_while(|&&ch| ch == '#').count();
    (c.get(r + 1 + hashes) == Some(&'"')).then_some((hashes, r + 1 + hashes))
}

/// `file:line: text` of every printing macro in the code of `text` (before its unit-test
/// module).
fn prints(file: &str, text: &str) -> Vec<String> {
    let code = code_only(before_tests(text));
    let written: Vec<&str> = text.lines().collect();
    code.lines()
        .enumerate()
        .filter(|(_, l)| {
            PRINTS.iter().any(|m| {
                l.match_indices(m).any(|(at, _)| {
                    let before = l[..at].chars().next_back();
                    !before.is_some_and(|b| b.is_alphanumeric() || b == '_')
                })
            })
        })
        .map(|(i, _)| format!("{file}:{}: {}", i + 1, written[i].trim()))
        .collect()
}

#[test]
fn the_detector_finds_prints_in_code_only() {
    let text = "//! println!(\"a doc example\");\n\
                fn a() {\n    \
                    eprintln!(\"x\"); // one\n    \
                    let s = \"println!(\\\"in a string\\\")\";\n    \
                    let r = r#\"print!(\"raw\")\"#;\n    \
                    /* eprint!(\"block\")\n       print!(\"still\") */\n    \
                    let c = '\"'; print!(\"{c}\");\n    \
                    my_println!(\"not std's\"); let e = '\\''; let t = \"a\\\n b\";\n\
                }\n\
                fn b<'a>(x: &'a str) { eprint!(\"{x}\") }\n\
                #[cfg(test)]\nmod tests {\n    fn t() { println!(\"a test\"); }\n}\n";
    assert_eq!(
        prints("x.rs", text),
        [
            "x.rs:3: eprintln!(\"x\"); // one",
            "x.rs:8: let c = '\"'; print!(\"{c}\");",
            "x.rs:12: fn b<'a>(x: &'a str) { eprint!(\"{x}\") }",
        ]
    );
}

#[test]
fn library_code_never_prints() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["src", "core/src", "optimizers/src", "problems/src"] {
        rust_sources(&root.join(dir), &mut files);
    }
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        rust_sources(&e.path().join("src"), &mut files);
    }
    assert!(
        files.contains(&root.join("crates/report/src/lib.rs"))
            && files.contains(&root.join("problems/src/lib.rs")),
        "the library crates are among the sources"
    );
    let mut found = Vec::new();
    for f in &files {
        let name = f.strip_prefix(root).unwrap().display().to_string();
        if FRONT_END.contains(&name.as_str()) {
            continue;
        }
        found.extend(prints(&name, &std::fs::read_to_string(f).unwrap()));
    }
    assert!(
        found.is_empty(),
        "library code prints (return the text, an error or a note to the caller; the CLI \
         prints):\n{}",
        found.join("\n")
    );
}
