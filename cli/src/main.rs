#![forbid(unsafe_code)]
//! `springs`: the chapter's figures and solver from the command line.

/// `outln!(buf, "…", args)`: a line into a `String` report.
macro_rules! outln {
    ($out:expr, $($fmt:tt)*) => {{
        $out.push_str(&format!($($fmt)*));
        $out.push('\n');
    }};
}

mod args;
mod budget;
mod certify;
mod chapter;
mod escape;
mod incremental;
mod order;
mod out_file;
mod render;
mod scene;
mod solve;
mod source;

use std::process::ExitCode;

use args::{Args, UsageError};

/// A command: parsed arguments in, its report (or why not) out.
type Command = fn(&Args) -> Result<String, Failure>;

pub enum Failure {
    /// Bad arguments: exit 2.
    Usage(UsageError),
    /// Bad input (a file, a scene): exit 1, with the file and line.
    Input(String),
}

const HELP: &str = "\
springs: the engine behind chapter 15's live figures, from the command line

Usage:
  springs solve FILE.g2o [--init chordal|odometry|file] [--method dogleg|lm|gn] [--kernel l2|huber:K|cauchy:C|gm:C] [--json] [--out RESULT.g2o [--force]] [--memory-limit SIZE]
  springs certify FILE.g2o [--weights sesync|bound] [--json]
  springs order FILE.g2o | --preset SCENE [--seed N] [--json]
  springs render smoother|sparsity|orderings|kernels --out FILE.png [--scene S] [--seed N] [--width W --height H] [--dpr D]
  springs scene apartment|hub|loop|chain[:N]|synthetic:N [--seed N] --out FILE.g2o|FILE.json
  springs chapter [--json]
  springs incremental FILE.g2o [--threshold T] [--skip N] [--json]
  springs help COMMAND

Run `springs COMMAND --help` for a command's options.";

fn main() -> ExitCode {
    let raw: Vec<String> = std::env::args().skip(1).collect();
    let Some((command, rest)) = raw.split_first() else {
        eprintln!("{HELP}");
        return ExitCode::from(2);
    };
    let (spec, help, run): (&args::Spec, &str, Command) = match command.as_str() {
        "solve" => (&solve::SPEC, solve::HELP, solve::run),
        "certify" => (&certify::SPEC, certify::HELP, certify::run),
        "order" => (&order::SPEC, order::HELP, order::run),
        "chapter" => (&chapter::SPEC, chapter::HELP, chapter::run),
        "render" => (&render::SPEC, render::HELP, render::run),
        "scene" => (&scene::SPEC, scene::HELP, scene::run),
        "incremental" => (&incremental::SPEC, incremental::HELP, incremental::run),
        "help" | "--help" | "-h" => {
            match rest.first().map(String::as_str) {
                Some("solve") => println!("{}", solve::HELP),
                Some("certify") => println!("{}", certify::HELP),
                Some("order") => println!("{}", order::HELP),
                Some("chapter") => println!("{}", chapter::HELP),
                Some("render") => println!("{}", render::HELP),
                Some("scene") => println!("{}", scene::HELP),
                Some("incremental") => println!("{}", incremental::HELP),
                _ => println!("{HELP}"),
            }
            return ExitCode::SUCCESS;
        }
        other => {
            let other = escape::for_terminal(other);
            eprintln!("springs: unknown command '{other}'\n\n{HELP}");
            return ExitCode::from(2);
        }
    };
    let args = match Args::parse(rest, spec) {
        Ok(a) => a,
        Err(e) => {
            let e = escape::for_terminal(&e.to_string());
            eprintln!("springs {command}: {e}\n\n{help}");
            return ExitCode::from(2);
        }
    };
    if args.switch("help") {
        println!("{help}");
        return ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok(text) => {
            // A closed pipe (`springs solve … | head`) is not an error.
            let text = escape::for_terminal(&text);
            let _ = std::io::Write::write_all(&mut std::io::stdout().lock(), text.as_bytes());
            ExitCode::SUCCESS
        }
        Err(Failure::Usage(e)) => {
            let e = escape::for_terminal(&e.to_string());
            eprintln!("springs {command}: {e}\n\n{help}");
            ExitCode::from(2)
        }
        Err(Failure::Input(message)) => {
            let message = escape::for_terminal(&message);
            eprintln!("springs {command}: {message}");
            ExitCode::from(1)
        }
    }
}
