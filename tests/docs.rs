//! The documentation holds together: every relative link of the README, the
//! changelog, the benchmarks and the guide (`docs/*.md`) reaches an existing
//! file and, where it names one, an existing heading; every guide page with
//! Rust examples is compiled as a doctest; and the figures page shows the
//! committed figures table.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The guide's pages, sorted.
fn guide() -> Vec<PathBuf> {
    let mut pages: Vec<_> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    pages.sort();
    pages
}

/// The text outside fenced code blocks, line by line.
fn prose(text: &str) -> Vec<&str> {
    let mut fenced = false;
    text.lines()
        .filter(|l| {
            if l.starts_with("```") {
                fenced = !fenced;
                return false;
            }
            !fenced
        })
        .collect()
}

/// `paragraph` without its inline code spans (which may run over a line
/// end, never past a paragraph).
fn without_code(paragraph: &str) -> String {
    paragraph.split('`').step_by(2).collect::<Vec<_>>().join("")
}

/// GitHub's anchor for a heading: lower case, punctuation dropped, spaces
/// as hyphens; a repeated heading gets `-1`, `-2`, …
fn anchors(text: &str) -> HashSet<String> {
    let mut seen = HashSet::new();
    for line in prose(text) {
        let Some(title) = line.strip_prefix('#') else {
            continue;
        };
        let title = title.trim_start_matches('#').trim();
        let slug: String = title
            .to_lowercase()
            .chars()
            .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
            .map(|c| if c == ' ' { '-' } else { c })
            .collect();
        let mut a = slug.clone();
        let mut n = 0;
        while seen.contains(&a) {
            n += 1;
            a = format!("{slug}-{n}");
        }
        seen.insert(a);
    }
    seen
}

/// The targets of the inline links and images in `text`'s prose.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let prose = prose(text).join("\n");
    for paragraph in prose.split("\n\n") {
        let paragraph = without_code(paragraph);
        let mut rest = paragraph.as_str();
        while let Some(i) = rest.find("](") {
            let tail = &rest[i + 2..];
            let end = tail.find(')').expect("a link's closing parenthesis");
            out.push(tail[..end].to_string());
            rest = &tail[end..];
        }
    }
    out
}

#[test]
fn every_relative_link_reaches_a_file_and_heading() {
    let mut pages = vec![
        root().join("README.md"),
        root().join("CHANGELOG.md"),
        root().join("BENCHMARKS.md"),
    ];
    pages.extend(guide());
    let mut checked = 0;
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        for target in links(&text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
            let dest = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            assert!(dest.exists(), "{}: {target}: no such file", page.display());
            if !anchor.is_empty() {
                let there = std::fs::read_to_string(&dest).unwrap();
                assert!(
                    anchors(&there).contains(anchor),
                    "{}: {target}: no such heading",
                    page.display()
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked} links");
}

#[test]
fn anchors_are_githubs() {
    let a = anchors("# The memo's figures\n## Which profile, and in what units\n## jm\n## jm\n");
    for x in [
        "the-memos-figures",
        "which-profile-and-in-what-units",
        "jm",
        "jm-1",
    ] {
        assert!(a.contains(x), "{x}: {a:?}");
    }
    assert_eq!(
        links("see [a](b.md#c) and `[x](y)`\n```\n[p](q)\n```\n"),
        ["b.md#c"]
    );
    assert_eq!(links("a `code\nspan` [l](m)\n\n`x` [n](o)"), ["m", "o"]);
}

#[test]
fn every_guide_page_with_rust_examples_is_a_doctest() {
    let lib = std::fs::read_to_string(root().join("src/lib.rs")).unwrap();
    let mut pages = 0;
    for page in guide() {
        let text = std::fs::read_to_string(&page).unwrap();
        if !text.contains("```rust\n") {
            continue;
        }
        let name = page.file_name().unwrap().to_str().unwrap();
        let include = format!("include_str!(\"../docs/{name}\")");
        assert!(lib.contains(&include), "src/lib.rs lacks {include}");
        pages += 1;
    }
    assert!(pages >= 2, "{pages}");
    assert!(lib.contains("include_str!(\"../README.md\")"));
}

#[test]
fn the_figures_page_shows_the_committed_table() {
    let page = std::fs::read_to_string(root().join("docs/figures.md")).unwrap();
    let table = std::fs::read_to_string(root().join("docs/figures/figures.txt")).unwrap();
    assert!(page.contains(&format!("```text\n{table}```\n")));
}

/// The README's control loops in C and Python are the guide's, which the
/// C suite compiles and runs (docs/c.md) and the Python tests run
/// (docs/python.md): the same blocks, so the README's run too.
#[test]
fn readme_control_loops_are_the_guides() {
    fn block<'a>(text: &'a str, heading: &str, lang: &str) -> &'a str {
        let at = text.find(heading).expect(heading);
        let open = format!("```{lang}\n");
        let start = at + text[at..].find(&open).expect("a block") + open.len();
        let len = text[start..].find("\n```\n").expect("its end");
        &text[start..start + len]
    }
    let read = |p: &str| std::fs::read_to_string(root().join(p)).unwrap();
    let readme = read("README.md");
    for (page, lang) in [("docs/c.md", "c"), ("docs/python.md", "python")] {
        assert_eq!(
            block(&readme, "### A control loop", lang),
            block(&read(page), "## A control loop", lang),
            "{page}"
        );
    }
}
