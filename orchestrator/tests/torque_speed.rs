//! Torque-speed envelopes (#22): `scenario walk` writes them into its summary and plots them,
//! their figures agree with the recorded CSV (computed here independently), and
//! `orchestrator torque-speed` compares runs and refuses what it cannot read. Needs the FMUs of
//! `cargo xtask fmu`.

use std::collections::HashMap;
use std::path::Path;

mod common;
use common::cli_in;

/// The CSV's columns by name.
fn read_csv(path: &Path) -> HashMap<String, Vec<f64>> {
    let mut reader = csv::Reader::from_path(path).expect("csv");
    let names: Vec<String> = reader.headers().expect("header").iter().map(str::to_owned).collect();
    let mut columns: HashMap<String, Vec<f64>> = names.iter().map(|n| (n.clone(), Vec::new())).collect();
    for record in reader.records() {
        for (name, field) in names.iter().zip(record.expect("row").iter()) {
            columns.get_mut(name).expect("column").push(field.parse().expect("number"));
        }
    }
    columns
}

#[test]
fn a_walk_s_envelopes_match_its_recording_and_runs_compare() {
    let dir = tempfile::tempdir().expect("tempdir");
    let gait = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/effort-1.33.json");
    let output = cli_in(dir.path(), &["scenario", "walk", "--stop-time", "5", "--params", gait, "--out-dir", "walk"]);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("  knee drive (both legs, after start-up): peak "), "{stdout}");
    let png = std::fs::metadata(dir.path().join("walk/walk_torque_speed.png")).expect("walk_torque_speed.png");
    assert!(png.len() > 10_000, "{} bytes", png.len());

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("walk/walk_summary.json")).expect("summary")).expect("json");
    let envelopes = summary["gait"]["torque_speed"].as_array().expect("torque_speed");
    let columns = read_csv(&dir.path().join("walk/walk.csv"));
    let time = &columns["time"];
    for (envelope, joint) in envelopes.iter().zip(["hip", "knee", "ankle"]) {
        assert_eq!(envelope["joint"], joint);
        let corners: Vec<(f64, f64)> = envelope["envelope"]
            .as_array()
            .expect("corners")
            .iter()
            .map(|p| (p["speed_rad_per_s"].as_f64().expect("speed"), p["torque_Nm"].as_f64().expect("torque")))
            .collect();
        // Every sample of both legs after the 1 s start-up (the last one holds for no time).
        let (mut peak_torque, mut peak_speed, mut squared, mut samples) = (0.0f64, 0.0f64, 0.0, 0usize);
        for side in ["l", "r"] {
            let (tau, speed) = (&columns[&format!("{joint}_{side}.torque")], &columns[&format!("{joint}_{side}.velocity")]);
            for k in 0..time.len() - 1 {
                if time[k] < 1.0 {
                    continue;
                }
                let (t, w) = (tau[k].abs(), speed[k].abs());
                peak_torque = peak_torque.max(t);
                peak_speed = peak_speed.max(w);
                squared += t * t;
                samples += 1;
                // Covered: some corner at least as fast and as strong.
                assert!(corners.iter().any(|&(cw, ct)| cw >= w && ct >= t), "{joint}_{side} at {} s: {w} rad/s, {t} N·m", time[k]);
            }
        }
        // The CSV holds the values to 17 digits, as the summary does.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(close(envelope["peak_abs_torque_Nm"].as_f64().expect("peak"), peak_torque), "{joint}: {envelope}");
        assert!(close(envelope["peak_speed_rad_per_s"].as_f64().expect("speed"), peak_speed), "{joint}: {envelope}");
        // Uniform 1 ms steps: the time-weighted RMS is the plain one.
        assert!(close(envelope["rms_torque_Nm"].as_f64().expect("rms"), (squared / samples as f64).sqrt()), "{joint}: {envelope}");
        assert!(corners.windows(2).all(|c| c[0].0 < c[1].0 && c[0].1 > c[1].1), "{joint}: corners not a front");
        assert!(peak_torque > 10.0 && peak_speed > 1.0, "{joint}: a walking joint works");
    }

    // Two runs compared (the same walk under two labels): a row per run and joint, one plot.
    let output = cli_in(dir.path(), &["torque-speed", "walk", "walk/walk_summary.json", "--label", "a", "--label", "b", "-o", "cmp.png"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let table = std::fs::read_to_string(dir.path().join("cmp.csv")).expect("cmp.csv");
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows.len(), 7, "{table}");
    assert!(rows[1].starts_with("a,75,") && rows[4].starts_with("b,75,") && rows[3].contains(",ankle,"), "{table}");
    assert!(std::fs::metadata(dir.path().join("cmp.png")).expect("cmp.png").len() > 10_000);

    // What it cannot read: clear errors, nothing written.
    let mut old = summary.clone();
    old["gait"].as_object_mut().expect("gait").remove("torque_speed");
    std::fs::write(dir.path().join("old.json"), old.to_string()).expect("write");
    for (args, needle) in [
        (vec!["torque-speed", "walk", "--label", "a", "--label", "b"], "2 labels for 1 runs"),
        (vec!["torque-speed", "nowhere"], "nowhere: no such run directory or summary file"),
        (vec!["torque-speed", "."], "neither best/summary.json"),
        (vec!["torque-speed", "old.json"], "no torque-speed envelopes (written by an older orchestrator)"),
        (vec!["torque-speed", "walk/walk.csv"], "not a walk summary"),
    ] {
        let output = cli_in(dir.path(), &args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && stderr.contains(needle), "{args:?}: {stderr}");
    }
    assert!(!dir.path().join("torque_speed.png").exists());
}
