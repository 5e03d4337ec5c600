//! The library's modules import downward only (ARCHITECTURE.md): each
//! module may use the modules of the layers below its own and the modules
//! listed before it in its own layer, never one after it, so there are no
//! cycles; nothing in the library uses the C layer (`src/ffi/`).
//!
//! The test reads the sources: every `crate::name` path outside comments and
//! outside `#[cfg(test)] mod tests` is an import of module `name` (or of the
//! module that defines the re-exported item `name`).

use std::collections::BTreeSet;
use std::path::Path;

/// The core crate's sources: the other products are crates of their own,
/// which the compiler keeps to the core's public API.
const CORE: &str = "crates/jm-core/src";

/// The layers, bottom first, and the modules of each in their allowed order.
const LAYERS: &[(&str, &[&str])] = &[
    (
        "model",
        &[
            "error", "profile", "domain", "mode", "header", "shaper", "problem",
        ],
    ),
    (
        "solver",
        &[
            "jerk", "solve", "posicast", "closed", "search", "state", "range",
        ],
    ),
    ("output", &["text", "table", "sweep", "shaped", "print"]),
    ("api", &["pipeline", "trajectory", "plan"]),
    ("tools", &["json", "demo"]),
];

/// The crate root's re-exported items, by the module that defines them.
const ITEMS: &[(&str, &str)] = &[
    ("Error", "error"),
    ("ErrorKind", "error"),
    ("Code", "error"),
    ("Entry", "error"),
    ("Family", "error"),
    ("Profile", "profile"),
    ("Header", "header"),
    ("AxisHeader", "header"),
    ("Sync", "header"),
    ("Move", "problem"),
    ("Cancel", "problem"),
    ("Mode", "mode"),
    ("Posicast", "mode"),
    ("MAX_AXES", "problem"),
    ("Solution", "solve"),
    ("Pva", "table"),
    ("TableRef", "table"),
    ("Axis", "trajectory"),
    ("Generator", "trajectory"),
    ("Row", "trajectory"),
    ("Timing", "problem"),
    ("Trajectory", "trajectory"),
];

/// The folders that only group modules (`crate::solver::closed` is `closed`).
const FOLDERS: &[&str] = &["model", "solver", "output"];

/// `(layer, position in layer)` of a module.
fn rank(module: &str) -> Option<(usize, usize)> {
    LAYERS
        .iter()
        .enumerate()
        .find_map(|(l, (_, mods))| mods.iter().position(|m| *m == module).map(|p| (l, p)))
}

/// The code of a file without comments and without its unit-test module.
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    };
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules a piece of code names through `crate::`.
fn imports(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        let mut names: Vec<String> = Vec::new();
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').expect("a closed use group");
            for part in group[..end].split(',') {
                let first = part.trim().split("::").next().unwrap_or("").trim();
                if !first.is_empty() {
                    names.push(first.to_string());
                }
            }
        } else {
            let mut segs = rest.split("::").map(|s| {
                s.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect::<String>()
            });
            let mut first = segs.next().unwrap_or_default();
            if FOLDERS.contains(&first.as_str()) {
                first = segs.next().unwrap_or_default();
            }
            names.push(first);
        }
        for n in names {
            let m = ITEMS
                .iter()
                .find(|(item, _)| *item == n)
                .map_or(n.as_str(), |(_, m)| m);
            out.insert(m.to_string());
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module a core file belongs to (`output/shaped.rs` is `shaped`), or
/// `None` for the crate root and the folders' `mod.rs`.
fn module_of(path: &Path) -> Option<String> {
    let rel = path.strip_prefix(CORE).unwrap();
    let parts: Vec<&str> = rel.iter().map(|s| s.to_str().unwrap()).collect();
    match parts.as_slice() {
        ["lib.rs"] | ["ffi", ..] | ["bin", ..] | [_, "mod.rs"] => None,
        [file] => Some(file.trim_end_matches(".rs").to_string()),
        [folder, file] if FOLDERS.contains(folder) => {
            Some(file.trim_end_matches(".rs").to_string())
        }
        [_, sub, ..] => Some(sub.trim_end_matches(".rs").to_string()),
        [] => None,
    }
}

#[test]
fn every_library_module_imports_downward_only() {
    let mut files = Vec::new();
    rust_files(Path::new(CORE), &mut files);
    files.sort();
    let mut checked = 0;
    let mut wrong = Vec::new();
    for f in &files {
        let Some(module) = module_of(f) else { continue };
        let own = rank(&module).unwrap_or_else(|| panic!("{} is in no layer", f.display()));
        let text = std::fs::read_to_string(f).unwrap();
        for dep in imports(&code(&text)) {
            if dep == module || dep == "TestRng" {
                continue;
            }
            assert_ne!(dep, "ffi", "{} uses the C layer", f.display());
            let Some(theirs) = rank(&dep) else {
                panic!("{} imports {dep}, which is in no layer", f.display())
            };
            if theirs >= own {
                wrong.push(format!("{} ({module}) imports {dep}", f.display()));
            }
        }
        checked += 1;
    }
    assert!(checked >= 20, "read {checked} library files");
    assert!(wrong.is_empty(), "upward imports:\n{}", wrong.join("\n"));
}

#[test]
fn the_reader_sees_imports_and_skips_comments_and_unit_tests() {
    let src = "use crate::error::{Error, Family};\nuse crate::{Move, Profile};\n\
               // crate::trajectory in a comment\nfn f() { crate::solver::closed::plain(); }\n\
               #[cfg(test)]\nmod tests { use crate::Generator; }\n";
    let got: Vec<String> = imports(&code(src)).into_iter().collect();
    assert_eq!(got, ["closed", "error", "problem", "profile"]);
}
