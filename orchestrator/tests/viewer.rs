//! `orchestrator view` and `simulate --html` through the CLI: the pages are written from the
//! run's files, and a broken or truncated CSV is an error naming the file, the line and the
//! fault (never a page with nothing in it). The browser's view of the pages:
//! tests/python/test_viewer.py.

mod common;

use std::path::Path;

use common::cli_in;

/// A 3 s walk of the example gait as `dir/walk.csv`, with its viewer page.
fn simulate(dir: &Path) {
    let gait = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json");
    let output = cli_in(dir, &["simulate", "--params", gait, "--stop-time", "3", "-o", "walk.csv", "--html"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stdout).contains("wrote walk_viewer.html"));
}

#[test]
fn view_writes_one_page_of_two_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    simulate(dir.path());
    let single = std::fs::metadata(dir.path().join("walk_viewer.html")).expect("simulate --html wrote the page").len();
    // A directory with walk.csv (as best/ or a scenario's) and the CSV itself.
    let output = cli_in(dir.path(), &["view", ".", "walk.csv", "--label", "A", "--label", "B", "-o", "compare.html"]);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("A: ./walk.csv (3001 rows; 301 frames shown), no summary: recomputed from the CSV"), "{stdout}");
    let page = std::fs::read_to_string(dir.path().join("compare.html")).expect("page");
    assert!(page.contains("<title>A vs B</title>") && page.contains("\"label\":\"B\""), "labels");
    // Two runs: about twice one run's page, far under a megabyte for 3 s.
    let size = page.len() as u64;
    assert!(size > single && size < 2 * single && size < 1_000_000, "{size} bytes against {single}");
}

#[test]
fn a_broken_csv_is_an_error_naming_file_line_and_fault() {
    let dir = tempfile::tempdir().expect("tempdir");
    simulate(dir.path());
    let csv = std::fs::read_to_string(dir.path().join("walk.csv")).expect("csv");
    let lines: Vec<&str> = csv.lines().collect();
    // Truncated inside row 101 (line 102), as a copy cut short would be.
    let cut = lines[..101].join("\n") + "\n" + &lines[101][..lines[101].len() / 2];
    // A value that is not a number on line 51 (hip_l.angle, the second column).
    let mut damaged: Vec<String> = lines.iter().map(|l| (*l).to_owned()).collect();
    let mut fields: Vec<&str> = lines[50].split(',').collect();
    fields[1] = "oops";
    damaged[50] = fields.join(",");
    let cases = [
        ("cut.csv", cut, "line 102: "),
        ("damaged.csv", damaged.join("\n"), "line 51: column \"hip_l.angle\": \"oops\" is not a number"),
        ("empty.csv", String::new(), "the file is empty"),
        ("other.csv", "time,x\n0,1\n1,2\n".to_owned(), "line 1: no column pelvis.x"),
    ];
    for (name, contents, needle) in cases {
        std::fs::write(dir.path().join(name), contents).expect("write");
        let output = cli_in(dir.path(), &["view", name, "-o", "page.html"]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{name}: {stderr}");
        assert!(stderr.contains(&format!("error: walk CSV {name}")) && stderr.contains(needle), "{name}: {stderr}");
        assert!(!dir.path().join("page.html").exists(), "{name}: no page for a broken CSV");
    }
    let output = cli_in(dir.path(), &["view", "nowhere", "-o", "page.html"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("nowhere: no such file or directory"), "{stderr}");
    std::fs::create_dir(dir.path().join("empty")).expect("mkdir");
    let output = cli_in(dir.path(), &["view", "empty", "-o", "page.html"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("a directory without") && stderr.contains("best/walk.csv"), "{stderr}");
}
