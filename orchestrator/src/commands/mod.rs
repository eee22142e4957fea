//! The subcommands of `orchestrator`, one module each: its arguments (clap) and the driver that
//! runs it and prints what it found. `main.rs` only parses and dispatches; the work itself lives
//! in the library's other modules (the master, the walking evaluation, the optimiser, SSP).

pub mod bench;
pub mod check;
pub mod export_ssp;
pub mod inspect;
pub mod optimize;
pub mod robustness;
pub mod scenario;
pub mod simulate;
pub mod study;
pub mod torque_speed;
pub mod view;

use crate::locate;
use crate::system::ResolvedSystem;

/// The system's warnings (unconnected inputs and the like), on standard error.
pub(crate) fn print_warnings(system: &ResolvedSystem) {
    for warning in &system.warnings {
        eprintln!("warning: {warning}");
    }
}

/// After a walk with the controller's default parameters (curves fitted to Winter's healthy
/// gait, not tuned to this body) that did not last: how to see one that does.
pub(crate) fn hint_when_defaults_fall(outcome: &crate::walking::WalkingOutcome) {
    use crate::walking::scoring::StopReason;
    // A fall only: not a completed run, nor an FMU failure, which the gait would not cure.
    if !matches!(outcome.stop, StopReason::JointOutOfRange { .. } | StopReason::ComHeight { .. }) {
        return;
    }
    let gait = locate::example_gait().map_or_else(
        || "a run directory's best/params.json".to_owned(),
        |path| path.display().to_string(),
    );
    eprintln!(
        "note: the controller's default parameters (curves fitted to Winter's healthy gait, not tuned to this body) do not keep it walking; for a tuned gait add --params {gait} (or run `orchestrator optimize`)"
    );
}

/// The gait analysis of a walk: heel strikes, the steady cycle, the correlation with Winter's,
/// stride and cadence against healthy adults, the filtered ground force, effort per joint.
pub(crate) fn print_gait(g: &crate::gait::GaitSummary) {
    println!(
        "gait: {} left / {} right heel strikes after start-up, {}, speed after start-up {:.3} m/s",
        g.heel_strikes_left.len(),
        g.heel_strikes_right.len(),
        if g.alternating { "alternating" } else { "NOT alternating" },
        g.speed_after_startup_mps
    );
    if let Some(c) = &g.cycle {
        println!(
            "steady cycle at {:.3} s: {:.3} s, stride {:.3} m, stance {:.0} %, double support {:.0} %",
            c.start_s,
            c.duration_s,
            c.stride_length_m,
            100.0 * c.stance_fraction,
            100.0 * c.double_support_fraction
        );
        println!(
            "correlation with Winter: hip r = {:.3}, knee r = {:.3}, ankle r = {:.3} (RMS {:.1}°, {:.1}°, {:.1}°)",
            c.correlation.hip,
            c.correlation.knee,
            c.correlation.ankle,
            c.rms_difference_deg.hip,
            c.rms_difference_deg.knee,
            c.rms_difference_deg.ankle
        );
    }
    if let Some(s) = &g.spatiotemporal {
        println!(
            "strides after start-up: {}, {:.3} m/s, stride {:.3} m in {:.3} s, cadence {:.1} steps/min; a healthy adult (hip height {:.3} m, Alexander 1976): stride {:.3} m, cadence {:.1} steps/min (ratios {:.2}, {:.2})",
            s.strides,
            s.speed_mps,
            s.stride_length_m,
            s.stride_time_s,
            s.cadence_steps_per_min,
            s.hip_height_m,
            s.predicted_stride_length_alexander1976_m,
            s.predicted_cadence_alexander1976_steps_per_min,
            s.stride_length_ratio,
            s.cadence_ratio
        );
    }
    let f = &g.ground_force;
    println!(
        "vertical ground force ({} Hz zero-lag Butterworth{}, body weight {:.1} N){}:",
        f.filter.cutoff_hz,
        if f.filter.applied { "" } else { ", not applied: the step is too coarse" },
        f.body_weight_n,
        if f.double_support_fraction.is_finite() {
            format!(", double support {:.0} %", 100.0 * f.double_support_fraction)
        } else {
            String::new()
        }
    );
    for (name, foot) in [("left", &f.left), ("right", &f.right)] {
        if foot.stances.is_empty() {
            // A walker that fell before a whole stride: nothing but the peak force to show.
            println!("  {name}: no steady stance, max {:.2} BW", foot.max_filtered_bw);
            continue;
        }
        println!(
            "  {name}: {} stances, peaks {:.2} / {:.2} BW, valley {:.2} BW, max {:.2} BW, stance {:.0} %; {}",
            foot.stances.len(),
            foot.first_peak_bw,
            foot.second_peak_bw,
            foot.valley_bw,
            foot.max_filtered_bw,
            100.0 * foot.stance_fraction,
            if foot.meets_targets {
                "meets the targets (peaks in [1.0, 1.5], valley < 0.9, none above 1.5)".to_owned()
            } else {
                let mut missed = Vec::new();
                if !foot.peaks_within_1_0_to_1_5_bw {
                    missed.push("peaks outside [1.0, 1.5]");
                }
                if !foot.valley_below_0_9_bw {
                    missed.push("valley not below 0.9");
                }
                if !foot.no_sample_above_1_5_bw {
                    missed.push("samples above 1.5");
                }
                if foot.stances.is_empty() {
                    missed.push("no steady stance");
                }
                format!("misses: {}", missed.join(", "))
            }
        );
    }
    let effort: Vec<String> = g
        .joint_effort
        .iter()
        .map(|j| format!("{} {:.0}/{:.0} N·m {:.1} rad/s", j.joint, j.peak_abs_torque_nm, j.mean_abs_torque_nm, j.peak_speed_rad_per_s))
        .collect();
    println!("effort per joint (peak/mean |τ|, peak speed): {}", effort.join(", "));
    for t in &g.torque_speed {
        println!(
            "  {} drive (both legs, after start-up): peak {:.0} N·m, mean {:.0} N·m, RMS {:.0} N·m, {:.1} rad/s (99 % of the time under {:.0} N·m, {:.1} rad/s), power {:.0} W / braking {:.0} W",
            t.joint,
            t.peak_abs_torque_nm,
            t.mean_abs_torque_nm,
            t.rms_torque_nm,
            t.peak_speed_rad_per_s,
            t.p99_abs_torque_nm,
            t.p99_speed_rad_per_s,
            t.peak_power_w,
            t.peak_braking_power_w
        );
    }
}
