use gyrorotor::physics::{Coefficients, PhasePortrait, Preset, State};
fn main() {
    let p = PhasePortrait::new(Coefficients::from_params(&Preset::FigureEight.params()));
    let y = State::new(1.2, 0.0);
    println!("{:?}", p.classify(y));
    println!("{:?}", p.well(1.2, p.coefficients.energy(y)));
    println!("{:?}", p.equilibria);
}
