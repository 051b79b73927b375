//! The `gyrorotor` binary: the command line, or the app when no subcommand is given.
//! On wasm32 it starts the web app (`gyrorotor::web::start`) on the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
use std::process::ExitCode;

/// Gives the graphics stack a valid runtime directory when the environment has none (a
/// server, CI, a container): without it libwayland prints "XDG_RUNTIME_DIR is invalid or not
/// set" on stderr during adapter probing, which is noise on a command that succeeded.
#[cfg(all(unix, not(target_arch = "wasm32")))]
fn ensure_runtime_dir() {
    use std::os::unix::fs::PermissionsExt as _;
    let valid =
        std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
    if valid {
        return;
    }
    let user = std::env::var("USER").unwrap_or_else(|_| "user".to_owned());
    let dir = std::env::temp_dir().join(format!("gyrorotor-runtime-{user}"));
    if std::fs::create_dir_all(&dir).is_ok()
        && std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700)).is_ok()
    {
        // SAFETY: called first thing in `main`, before any other thread exists, so nothing
        // can read the environment concurrently.
        #[allow(unsafe_code)]
        unsafe {
            std::env::set_var("XDG_RUNTIME_DIR", &dir);
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    gyrorotor::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> ExitCode {
    #[cfg(unix)]
    ensure_runtime_dir();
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
