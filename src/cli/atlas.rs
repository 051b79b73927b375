//! `gyrorotor atlas`: the regime of the phase portrait over a grid of two parameters.

use clap::Args;
use serde::Serialize;

use super::UsageError;
use super::parse::{flag_of, parse_any_finite, parse_count, parse_motion_param};
use super::progress::Progress;
use crate::physics::fields::Typed;
use crate::physics::regime::atlas_parallel;
use crate::physics::{ParamField, Params, Regime, linspace};

/// Most grid values along one axis.
pub const MAX_AXIS_SAMPLES: u64 = 4096;
/// Rows classified between two updates of the progress bar (at least one per core).
const ROWS_PER_BLOCK: usize = 8;

/// `atlas`'s arguments.
#[derive(Debug, Args)]
pub struct AtlasArgs {
    /// Parameter along x: e, r, beta_deg, a, omega2 or g.
    #[arg(long, value_name = "NAME", value_parser = parse_motion_param)]
    pub x: ParamField,
    /// First x value, in the parameter's allowed range.
    #[arg(long, value_name = "X", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub x_from: Typed,
    /// Last x value (> x-from), in the parameter's allowed range.
    #[arg(long, value_name = "X", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub x_to: Typed,
    /// Parameter along y (not the one along x).
    #[arg(long, value_name = "NAME", value_parser = parse_motion_param)]
    pub y: ParamField,
    /// First y value, in the parameter's allowed range.
    #[arg(long, value_name = "Y", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub y_from: Typed,
    /// Last y value (> y-from), in the parameter's allowed range.
    #[arg(long, value_name = "Y", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub y_to: Typed,
    /// Grid values along x (both ends included), in [2, 4096].
    #[arg(long, value_name = "N", default_value = "64", allow_hyphen_values = true, value_parser = parse_nx)]
    pub nx: u64,
    /// Grid values along y (both ends included), in [2, 4096].
    #[arg(long, value_name = "M", default_value = "64", allow_hyphen_values = true, value_parser = parse_nx)]
    pub ny: u64,
}

fn parse_nx(s: &str) -> Result<u64, String> {
    parse_count(s, MAX_AXIS_SAMPLES)
}

#[derive(Serialize)]
struct Axis {
    param: &'static str,
    values: Vec<f64>,
}

#[derive(Serialize)]
struct AtlasOut {
    x: Axis,
    y: Axis,
    /// Centres per cell, `ny` rows of `nx`.
    centers: Vec<Vec<u8>>,
    /// Saddles per cell.
    saddles: Vec<Vec<u8>>,
    /// Degenerate equilibria per cell (on a transition, to rounding).
    degenerate: Vec<Vec<u8>>,
    /// Whether V is constant there.
    potential_constant: Vec<Vec<bool>>,
    /// Sign of Ω² = k_c (0 where it vanishes).
    omega_sq_sign: Vec<Vec<i8>>,
    /// Whether the cell is a symmetric case (k_a = 0 or k_g = 0).
    symmetric: Vec<Vec<bool>>,
}

/// The sweep [from, to] of one axis, checked: the flag of the first bad end, with the range.
fn axis(
    field: ParamField,
    [from, to]: [&Typed; 2],
    n: u64,
    flags: [&str; 2],
    value_name: &str,
) -> Result<Vec<f64>, UsageError> {
    let to_flag = format!("{} <{value_name}>", flags[1]);
    super::parse::check_sweep(
        field,
        &field.to_string(),
        flags,
        [flags[0], &to_flag],
        [from, to],
    )?;
    // n ≤ MAX_AXIS_SAMPLES: fits usize.
    Ok(linspace(from.value, to.value, n as usize))
}

pub(super) fn atlas(params: &Params, args: &AtlasArgs) -> Result<String, UsageError> {
    if args.x == args.y {
        return Err(UsageError::invalid_value(
            "--y <NAME>",
            args.y.name(),
            "the same parameter as --x; allowed: any other of e, r, beta_deg, a, omega2, g",
        ));
    }
    let xs = axis(
        args.x,
        [&args.x_from, &args.x_to],
        args.nx,
        ["--x-from", "--x-to"],
        "X",
    )?;
    let ys = axis(
        args.y,
        [&args.y_from, &args.y_to],
        args.ny,
        ["--y-from", "--y-to"],
        "Y",
    )?;
    // Rows a few at a time (each cell is classified on its own: the grid is the same), so
    // that the progress bar moves.
    let progress = Progress::new("atlas", (xs.len() * ys.len()) as u64, "cells");
    let rows_per_block = ROWS_PER_BLOCK.max(crate::physics::parallel::available_threads());
    let mut cells = Vec::with_capacity(xs.len() * ys.len());
    for rows in ys.chunks(rows_per_block) {
        let block = atlas_parallel(params, args.x, &xs, args.y, rows)
            .map_err(|e| UsageError::invalid_for(flag_of(e.field, true), e))?;
        progress.inc(block.len() as u64);
        cells.extend(block);
    }
    drop(progress);
    let grid = |f: &dyn Fn(&Regime) -> u8| -> Vec<Vec<u8>> {
        cells
            .chunks(xs.len())
            .map(|row| row.iter().map(f).collect())
            .collect()
    };
    let flags = |f: &dyn Fn(&Regime) -> bool| -> Vec<Vec<bool>> {
        cells
            .chunks(xs.len())
            .map(|row| row.iter().map(f).collect())
            .collect()
    };
    let out = AtlasOut {
        centers: grid(&|r| r.centers),
        saddles: grid(&|r| r.saddles),
        degenerate: grid(&|r| r.degenerate),
        potential_constant: flags(&|r| r.potential_constant),
        omega_sq_sign: cells
            .chunks(xs.len())
            .map(|row| row.iter().map(|r| r.omega_sq_sign).collect())
            .collect(),
        symmetric: flags(&|r| r.symmetric),
        x: Axis {
            param: args.x.name(),
            values: xs,
        },
        y: Axis {
            param: args.y.name(),
            values: ys,
        },
    };
    super::report::json(&out)
}
