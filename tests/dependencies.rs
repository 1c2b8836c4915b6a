//! Every crate of the workspace uses each of its `[dependencies]` (a `cargo machete`-style
//! check): a dependency no source file of the crate names is build time for nothing.

use std::path::{Path, PathBuf};

/// The workspace members, from the root `Cargo.toml`, with the root package itself.
fn members(root: &Path) -> Vec<PathBuf> {
    let text = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let manifest: toml::Table = text.parse().unwrap();
    let mut dirs = vec![root.to_path_buf()];
    for m in manifest["workspace"]["members"].as_array().unwrap() {
        dirs.push(root.join(m.as_str().unwrap()));
    }
    dirs
}

/// The text of every `.rs` file under `dir` (recursively), and `build.rs` beside it.
fn sources(dir: &Path, out: &mut String) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push_str(&std::fs::read_to_string(&path).unwrap());
            out.push('\n');
        }
    }
}

#[test]
fn every_crate_uses_each_of_its_dependencies() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut unused = Vec::new();
    for dir in members(root) {
        let text = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        let manifest: toml::Table = text.parse().unwrap();
        let Some(deps) = manifest.get("dependencies").and_then(|d| d.as_table()) else {
            continue;
        };
        let mut code = String::new();
        sources(&dir.join("src"), &mut code);
        if dir.join("build.rs").is_file() {
            code.push_str(&std::fs::read_to_string(dir.join("build.rs")).unwrap());
        }
        for name in deps.keys() {
            let ident = name.replace('-', "_");
            let used = [
                format!("{ident}::"),
                format!("use {ident};"),
                format!("extern crate {ident}"),
            ]
            .iter()
            .any(|p| code.contains(p.as_str()));
            if !used {
                unused.push(format!("{}: {name}", dir.join("Cargo.toml").display()));
            }
        }
    }
    assert!(
        unused.is_empty(),
        "dependencies no source file names (remove them, or move them to \
         [dev-dependencies]): {unused:#?}"
    );
}
