//! The bifurcation diagram's data: the equilibria φ*(p) over one parameter's slider range
//! joined into branches, every transition located exactly, the separatrix energies against
//! p. The view (`ui::bifurcation`) and the figure (`figure`) draw it.

use crate::physics::transitions::{ParamSweep, Transition};
use crate::physics::{Equilibria, EquilibriumKind, ParamField, Params, linspace};

use super::ranges::slider_range;

/// Parameter values across the slider range.
const VALUES: usize = 400;
/// Largest jump in φ* [rad] between neighbouring values that still continues a branch.
const BRANCH_JUMP_RAD: f64 = 0.35;

/// One continuous branch of equilibria of one kind: (p, φ*) points.
#[derive(Clone, Debug)]
pub struct Branch {
    /// Centre, saddle or degenerate, all along the branch.
    pub kind: EquilibriumKind,
    /// (p in the parameter's unit, φ* [rad]), p ascending.
    pub points: Vec<[f64; 2]>,
}

/// The diagram for one parameter at fixed others (the view's and the SVG figure's).
#[derive(Clone, Debug)]
pub struct Diagram {
    /// The swept parameter.
    pub field: ParamField,
    /// The other parameters it was computed for (the swept one set to its slider minimum).
    pub others: Params,
    /// The equilibria joined into branches.
    pub branches: Vec<Branch>,
    /// Every change in the number of equilibria over the slider range, located exactly.
    pub transitions: Vec<Transition>,
    /// The separatrix energies against p: polylines (p, E) [1/s²], the lower and (where
    /// there are two saddle energies) the upper one, broken where their number changes.
    pub separatrix_energies: Vec<Vec<[f64; 2]>>,
}

/// The diagram over the slider range of `field`, the others as in `others` (`None` where
/// `field` does not enter the motion or a value is out of range).
pub fn diagram(others: Params, field: ParamField) -> Option<Diagram> {
    let (lo, hi) = slider_range(field);
    let sweep = ParamSweep::new(others, field).ok()?;
    let values = linspace(lo, hi, VALUES);
    let mut equilibria: Vec<Equilibria> = Vec::with_capacity(VALUES);
    sweep.equilibria_into(&values, &mut equilibria).ok()?;
    let transitions = sweep.transitions(lo, hi).unwrap_or_default();
    let mut energies: Vec<(f64, Vec<f64>)> = Vec::with_capacity(VALUES);
    for (&p, eq) in values.iter().zip(&equilibria) {
        let c = sweep.coefficients_at(p).ok()?;
        energies.push((p, c.separatrix_energies(eq).as_slice().to_vec()));
    }
    Some(Diagram {
        field,
        others,
        branches: branches(&values, &equilibria),
        transitions,
        separatrix_energies: energy_curves(&energies),
    })
}

/// Polylines of the lower and upper separatrix energy against p, each broken where the
/// number of distinct saddle energies changes (a saddle born or gone, or two meeting).
fn energy_curves(energies: &[(f64, Vec<f64>)]) -> Vec<Vec<[f64; 2]>> {
    let mut done: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut open: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut open_count = 0;
    for (p, e) in energies {
        if e.len() != open_count {
            done.append(&mut open);
            open = vec![Vec::new(); e.len()];
            open_count = e.len();
        }
        for (curve, &energy) in open.iter_mut().zip(e) {
            curve.push([*p, energy]);
        }
    }
    done.append(&mut open);
    done.retain(|c| !c.is_empty());
    done
}

/// Joins the equilibria at neighbouring values into branches: an equilibrium continues the
/// branch of the one of the same kind nearest to it at the previous value, within
/// [`BRANCH_JUMP_RAD`] (and not across the seam ±π); else it starts a branch.
fn branches(values: &[f64], equilibria: &[Equilibria]) -> Vec<Branch> {
    let mut done: Vec<Branch> = Vec::new();
    let mut open: Vec<Branch> = Vec::new();
    for (&p, eqs) in values.iter().zip(equilibria) {
        let mut next: Vec<Branch> = Vec::new();
        for e in eqs.iter() {
            let nearest = open
                .iter()
                .enumerate()
                .filter(|(_, b)| b.kind == e.kind)
                .filter_map(|(i, b)| {
                    let last = b.points.last()?;
                    let jump = (last[1] - e.phi_rad).abs();
                    (jump <= BRANCH_JUMP_RAD).then_some((i, jump))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i);
            match nearest {
                Some(i) => {
                    let mut b = open.swap_remove(i);
                    b.points.push([p, e.phi_rad]);
                    next.push(b);
                }
                None => next.push(Branch {
                    kind: e.kind,
                    points: vec![[p, e.phi_rad]],
                }),
            }
        }
        done.append(&mut open);
        open = next;
    }
    done.append(&mut open);
    done
}
