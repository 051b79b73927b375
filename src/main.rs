//! The `gyrorotor` binary: the command line, or the app when no subcommand is given.

use std::process::ExitCode;

fn main() -> ExitCode {
    match gyrorotor::cli::run(std::env::args_os()) {
        Ok(gyrorotor::cli::Outcome::Print(text)) => match gyrorotor::cli::print(&text) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: could not write the output: {e}");
                ExitCode::FAILURE
            }
        },
        Ok(gyrorotor::cli::Outcome::OpenApp(start)) => match gyrorotor::app::run_native(start) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: could not open the app window: {e}");
                ExitCode::FAILURE
            }
        },
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
    }
}
