//! Axis helpers shared by the plots over time.

/// The time axis' grid steps [s] (fine, medium, labelled) for a window of any width: the
/// labelled step on a 1–2–5 sequence, about six labels across (at least three) (egui_plot's powers of ten
/// leave a 10 s window a single label where 1 s apart is too tight for the text).
pub fn time_grid_steps(input: egui_plot::GridInput) -> [f64; 3] {
    let span_s = (input.bounds.1 - input.bounds.0).abs();
    let wanted_s = (span_s / 6.0).max(input.base_step_size).max(1e-9);
    // The 1–2–5 step nearest to the wanted one (in ratio): within a factor √2.5 of it.
    let decade_s = 10f64.powf(wanted_s.log10().floor());
    let labelled_s = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade_s)
        .min_by(|a, b| {
            let off = |s: f64| (s / wanted_s).ln().abs();
            off(*a).total_cmp(&off(*b))
        })
        .unwrap_or(decade_s);
    [labelled_s / 10.0, labelled_s / 2.0, labelled_s]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(lo: f64, hi: f64) -> egui_plot::GridInput {
        egui_plot::GridInput {
            bounds: (lo, hi),
            base_step_size: (hi - lo) / 100.0,
        }
    }

    #[test]
    fn every_window_gets_three_to_ten_labelled_ticks_on_a_one_two_five_step() {
        for &(lo, hi) in &[
            (0.0, 5.0),
            (37.5, 47.5),
            (0.0, 10.0),
            (100.0, 130.0),
            (0.0, 60.0),
            (0.0, 0.01),
            (0.0, 35.0),
            (0.0, 14.0),
            (1.0e4, 1.0e4 + 7.3),
        ] {
            let [fine, medium, labelled] = time_grid_steps(input(lo, hi));
            let ticks = ((hi - lo) / labelled).floor();
            assert!(
                (3.0..=10.0).contains(&ticks),
                "[{lo}, {hi}]: {ticks} ticks of {labelled}"
            );
            let mantissa = labelled / 10f64.powf(labelled.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9),
                "{labelled}"
            );
            assert!(fine < medium && medium < labelled);
        }
        // A 10 s window: ticks every 2 s (egui_plot's default gave one label, at 10 s).
        assert_eq!(time_grid_steps(input(0.0, 10.0))[2], 2.0);
    }
}
