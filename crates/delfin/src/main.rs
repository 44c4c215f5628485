//! `delfin`: the command-line front end. Parses flags into typed case parameters, validates
//! them, and hands them to `delfin-cases`. With no arguments it runs the Taylor–Green
//! comparison at nx = 50 into `out/taylor-green`.

mod progress;
mod walls;

use clap::{Args, Parser, Subcommand};
use delfin_cases::compare::compare_taylor_green;
use delfin_cases::run::{run_taylor_green, RunOptions};
use delfin_cases::taylor_green::TaylorGreen;
use delfin_cases::CaseError;
use delfin_core::schemes::SchemeKind;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(name = "delfin", version, about = "δ⁺-SPH solver for fluids and swimming bodies", long_about = None)]
struct Cli {
    /// Print nothing but errors.
    #[arg(long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run the 2D Taylor–Green vortex with one scheme.
    TaylorGreen(TaylorGreenArgs),
    /// Run several schemes on one case and draw the comparison figures.
    Compare {
        #[command(subcommand)]
        case: CompareCase,
    },
    /// Measure particle-steps per second and nanoseconds per neighbour pair.
    Bench(BenchArgs),
    /// Run a validation study and record its tables and figures.
    Validate {
        #[command(subcommand)]
        case: ValidateCase,
    },
    /// List the schemes.
    Schemes,
    /// Run a preset (cavity, poiseuille, couette, hydrostatic, cylinder) or a case file.
    Run(RunArgs),
    /// Check a case file (and --set values) without running it.
    Check {
        /// The case file.
        file: PathBuf,
        /// Override a parameter: key=value (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// List the presets with one-line descriptions.
    Presets,
    /// Continue a run from the latest checkpoint in its directory.
    Resume {
        /// The run directory.
        dir: PathBuf,
        /// Worker threads (default: all cores; results do not depend on it).
        #[arg(long, allow_negative_numbers = true)]
        threads: Option<usize>,
    },
}

#[derive(Args, Debug)]
struct RunArgs {
    /// A preset name (see `delfin presets`) or a case file ending in .toml.
    case: String,
    /// Override a parameter: key=value (repeatable), e.g. --set re=1000 --set nx=100.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Output directory (default: out/<case>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores; results do not depend on it).
    #[arg(long, allow_negative_numbers = true)]
    threads: Option<usize>,
    /// Write a checkpoint every this much simulated time.
    #[arg(long, allow_negative_numbers = true)]
    checkpoint_every: Option<f64>,
    /// Do not write ParaView snapshots.
    #[arg(long)]
    no_snapshots: bool,
}

#[derive(Subcommand, Debug)]
enum ValidateCase {
    /// Convergence of the Taylor–Green vortex with resolution.
    TaylorGreen(ValidateArgs),
    /// Lid-driven cavity against Ghia et al. 1982, at several resolutions.
    Cavity(walls::ValidateArgs),
    /// Poiseuille start-up flow against the series solution, at several resolutions.
    Poiseuille(walls::ValidateArgs),
    /// Couette start-up flow against the series solution, at several resolutions.
    Couette(walls::ValidateArgs),
    /// Hydrostatic tank (pressure, rest, buoyancy), at several resolutions.
    Hydrostatic(walls::ValidateArgs),
    /// Towed cylinder: Cd, Cl amplitude, Strouhal number, wake length.
    Cylinder(walls::ValidateArgs),
}

impl ValidateCase {
    /// The preset name and options of a wall-case study.
    fn wall_case(&self) -> Option<(&'static str, &walls::ValidateArgs)> {
        match self {
            ValidateCase::Cavity(v) => Some(("cavity", v)),
            ValidateCase::Poiseuille(v) => Some(("poiseuille", v)),
            ValidateCase::Couette(v) => Some(("couette", v)),
            ValidateCase::Hydrostatic(v) => Some(("hydrostatic", v)),
            ValidateCase::Cylinder(v) => Some(("cylinder", v)),
            ValidateCase::TaylorGreen(_) => None,
        }
    }
}

#[derive(Args, Debug)]
struct ValidateArgs {
    #[command(flatten)]
    flow: FlowArgs,
    /// Comma-separated schemes (default: delta-plus, delta-sph, wcsph, tvf, edac).
    #[arg(long, value_delimiter = ',')]
    schemes: Option<Vec<String>>,
    /// Comma-separated resolutions.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "25,50,100",
        allow_negative_numbers = true
    )]
    nx: Vec<i64>,
    /// Extra resolutions for delta-plus only (e.g. 200).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    delta_plus_extra: Vec<i64>,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    threads: Option<usize>,
    /// Output directory.
    #[arg(long, default_value = "out/validate-taylor-green")]
    out: PathBuf,
}

#[derive(Subcommand, Debug)]
enum CompareCase {
    /// The Taylor–Green vortex.
    TaylorGreen(CompareArgs),
}

/// The flow parameters shared by every Taylor–Green command.
#[derive(Args, Debug, Clone)]
struct FlowArgs {
    /// Initial random perturbation as a fraction of Δx, in [0, 1).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    perturb: f64,
    /// Reynolds number.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    re: f64,
    /// Final time (errors are reported there).
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    tf: f64,
}

#[derive(Args, Debug, Clone)]
struct CaseArgs {
    /// Particles along each side.
    #[arg(long, default_value_t = 50, allow_negative_numbers = true)]
    nx: i64,
    #[command(flatten)]
    flow: FlowArgs,
    /// Time between outputs.
    #[arg(long, default_value_t = 0.04, allow_negative_numbers = true)]
    output_interval: f64,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    threads: Option<usize>,
}

#[derive(Args, Debug)]
struct TaylorGreenArgs {
    /// Scheme (delta-plus, delta-sph, iteration1, iteration2, iteration3, wcsph, tvf, edac).
    #[arg(long, default_value = "delta-plus")]
    scheme: String,
    #[command(flatten)]
    case: CaseArgs,
    /// Output directory.
    #[arg(long, default_value = "out/taylor-green-run")]
    out: PathBuf,
    /// Do not write ParaView snapshots.
    #[arg(long)]
    no_snapshots: bool,
    /// PST prefactor on m_j/(ρ_i + ρ_j): 1 or 2.
    #[arg(long, allow_negative_numbers = true)]
    shift_factor: Option<f64>,
    /// Acoustic CFL number of the δ family.
    #[arg(long, allow_negative_numbers = true)]
    cfl: Option<f64>,
    /// Freeze the diffusive terms over the RK4 stages (true/false).
    #[arg(long)]
    frozen_diffusion: Option<bool>,
}

#[derive(Args, Debug)]
struct CompareArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Output directory.
    #[arg(long, default_value = "out/taylor-green")]
    out: PathBuf,
    /// Comma-separated schemes (default: all).
    #[arg(long, value_delimiter = ',')]
    schemes: Option<Vec<String>>,
}

#[derive(Args, Debug)]
struct BenchArgs {
    /// Comma-separated schemes (default: delta-plus, wcsph, tvf, edac).
    #[arg(long, value_delimiter = ',')]
    schemes: Option<Vec<String>>,
    /// Comma-separated resolutions.
    #[arg(long, value_delimiter = ',', default_value = "100,200")]
    nx: Vec<usize>,
    /// Comma-separated thread counts.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    threads: Vec<usize>,
    /// Particle-steps per measurement.
    #[arg(long, default_value_t = 4.0e6, allow_negative_numbers = true)]
    work: f64,
    /// Where to write the JSON results.
    #[arg(long, default_value = "bench.json")]
    out: PathBuf,
}

/// Input errors exit with 2, run failures with 1.
pub(crate) enum Failure {
    Input(String),
    Run(String),
}

impl From<CaseError> for Failure {
    fn from(e: CaseError) -> Self {
        match e {
            CaseError::Parameter(p) => Failure::Input(format!(
                "invalid --{} = {}: allowed {}",
                p.field, p.value, p.allowed
            )),
            CaseError::Output { .. } => Failure::Input(format!("--out: {e}")),
            other => Failure::Run(other.to_string()),
        }
    }
}

fn case_from(args: &CaseArgs) -> Result<TaylorGreen, Failure> {
    if args.nx <= 0 {
        return Err(Failure::Input(format!(
            "invalid --nx = {}: allowed an integer in [4, 20000]",
            args.nx
        )));
    }
    let case = TaylorGreen {
        nx: args.nx as usize,
        perturb: args.flow.perturb,
        re: args.flow.re,
        tf: args.flow.tf,
        output_interval: args.output_interval,
        ..Default::default()
    };
    case.validate()
        .map_err(|e| Failure::from(CaseError::from(e)))?;
    Ok(case)
}

fn scheme_from(name: &str, option: &str) -> Result<SchemeKind, Failure> {
    name.parse::<SchemeKind>()
        .map_err(|e| Failure::Input(format!("{option}: {e}")))
}

pub(crate) fn threads(requested: Option<usize>) -> Result<usize, Failure> {
    match requested {
        Some(0) => Err(Failure::Input(
            "invalid --threads = 0: allowed an integer ≥ 1".into(),
        )),
        Some(k) => Ok(k),
        None => Ok(std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)),
    }
}

fn run(cli: Cli) -> Result<(), Failure> {
    let quiet = cli.quiet;
    // no subcommand: the main job, `compare taylor-green` on its defaults
    let command = match cli.command {
        Some(c) => c,
        None => Cli::parse_from(["delfin", "compare", "taylor-green"])
            .command
            .expect("subcommand"),
    };
    match command {
        Command::Schemes => {
            for k in SchemeKind::ALL {
                println!("{}", k.name());
            }
            Ok(())
        }
        Command::TaylorGreen(a) => {
            let case = case_from(&a.case)?;
            let kind = scheme_from(&a.scheme, "--scheme")?;
            let mut prm = case.scheme_parameters(kind);
            if let Some(f) = a.shift_factor {
                if !(f > 0.0 && f <= 4.0) {
                    return Err(Failure::Input(format!(
                        "invalid --shift-factor = {f}: allowed a number in (0, 4]"
                    )));
                }
                prm.shift_factor = f;
            }
            if let Some(c) = a.cfl {
                if !(c > 0.0 && c <= 4.0) {
                    return Err(Failure::Input(format!(
                        "invalid --cfl = {c}: allowed a number in (0, 4]"
                    )));
                }
                prm.cfl = c;
            }
            if let Some(z) = a.frozen_diffusion {
                prm.frozen_diffusion = z;
            }
            let options = RunOptions {
                out: a.out.clone(),
                snapshots: !a.no_snapshots,
                threads: threads(a.case.threads)?,
            };
            let mut bar = progress::Bar::new(quiet);
            let summary = run_taylor_green(&case, prm, &options, &mut bar)?;
            if let Some(f) = summary.failure {
                return Err(Failure::Run(format!(
                    "{f} (output so far is in {})",
                    a.out.display()
                )));
            }
            if !quiet {
                let m = summary.metrics.last().copied().unwrap_or_default();
                println!(
                    "{}: {} particles, {} steps, {:.2} s; at t = {:.3}: L1 = {:.3e}, L∞ = {:.3e}, p L1 = {:.3e} (local) {:.3e} (global) → {}",
                    summary.scheme, summary.particles, summary.steps, summary.wall_seconds, m.t, m.l1, m.linf, m.p_l1,
                    m.p_l1_global, a.out.display()
                );
            }
            Ok(())
        }
        Command::Compare {
            case: CompareCase::TaylorGreen(a),
        } => {
            let case = case_from(&a.case)?;
            let schemes = match &a.schemes {
                None => SchemeKind::ALL.to_vec(),
                Some(list) => list
                    .iter()
                    .map(|s| scheme_from(s, "--schemes"))
                    .collect::<Result<Vec<_>, _>>()?,
            };
            let mut bar = progress::Bar::new(quiet);
            let results =
                compare_taylor_green(&case, &schemes, &a.out, threads(a.case.threads)?, &mut bar)?;
            if !quiet {
                for r in &results {
                    let status = r.run.failure.as_deref().unwrap_or("completed");
                    println!(
                        "{:>11}: L1 {:.3e}  L∞ {:.3e}  p L1 {:.3e}/{:.3e}  {:6.2} s  {}",
                        r.run.scheme,
                        r.last.l1,
                        r.last.linf,
                        r.last.p_l1,
                        r.last.p_l1_global,
                        r.run.wall_seconds,
                        status
                    );
                }
                println!("figures and summary in {}", a.out.display());
            }
            Ok(())
        }
        Command::Run(a) => walls::run(&a, quiet),
        Command::Check { file, sets } => walls::check(&file, &sets),
        Command::Presets => {
            walls::presets();
            Ok(())
        }
        Command::Resume { dir, threads: t } => walls::resume(&dir, threads(t)?, quiet),
        Command::Validate {
            case: ValidateCase::TaylorGreen(v),
        } => {
            let all: Vec<i64> = v.nx.iter().chain(&v.delta_plus_extra).copied().collect();
            if all.iter().any(|&n| !(4..=20_000).contains(&n)) {
                return Err(Failure::Input(
                    "invalid --nx: allowed integers in [4, 20000]".into(),
                ));
            }
            let base = TaylorGreen {
                nx: v.nx[0] as usize,
                perturb: v.flow.perturb,
                re: v.flow.re,
                tf: v.flow.tf,
                ..Default::default()
            };
            base.validate()
                .map_err(|e| Failure::from(CaseError::from(e)))?;
            let schemes = match &v.schemes {
                None => vec![
                    SchemeKind::DeltaPlus,
                    SchemeKind::DeltaSph,
                    SchemeKind::Wcsph,
                    SchemeKind::Tvf,
                    SchemeKind::Edac,
                ],
                Some(list) => list
                    .iter()
                    .map(|s| scheme_from(s, "--schemes"))
                    .collect::<Result<Vec<_>, _>>()?,
            };
            let plan: Vec<(SchemeKind, Vec<usize>)> = schemes
                .into_iter()
                .map(|k| {
                    let mut n: Vec<usize> = v.nx.iter().map(|&x| x as usize).collect();
                    if k == SchemeKind::DeltaPlus {
                        n.extend(v.delta_plus_extra.iter().map(|&x| x as usize));
                    }
                    (k, n)
                })
                .collect();
            let mut bar = progress::Bar::new(quiet);
            let rows = delfin_cases::validate::convergence_study(
                &base,
                &plan,
                &v.out,
                threads(v.threads)?,
                &mut bar,
            )?;
            if !quiet {
                let md = std::fs::read_to_string(v.out.join("convergence.md")).unwrap_or_default();
                println!("{md}");
                println!(
                    "{} runs; tables and figure in {}",
                    rows.len(),
                    v.out.display()
                );
            }
            Ok(())
        }
        Command::Validate { case } => {
            let (name, v) = case
                .wall_case()
                .expect("the Taylor–Green study is matched above");
            walls::validate(name, v, quiet)
        }
        Command::Bench(b) => {
            let schemes = match &b.schemes {
                None => vec![
                    SchemeKind::DeltaPlus,
                    SchemeKind::Wcsph,
                    SchemeKind::Tvf,
                    SchemeKind::Edac,
                ],
                Some(list) => list
                    .iter()
                    .map(|s| scheme_from(s, "--schemes"))
                    .collect::<Result<Vec<_>, _>>()?,
            };
            if let Some(n) = b.nx.iter().find(|&&n| !(4..=20_000).contains(&n)) {
                return Err(Failure::Input(format!(
                    "invalid --nx = {n}: allowed integers in [4, 20000]"
                )));
            }
            if b.threads.contains(&0) {
                return Err(Failure::Input(
                    "invalid --threads = 0: allowed integers ≥ 1".into(),
                ));
            }
            if b.work.is_nan() || b.work <= 0.0 {
                return Err(Failure::Input(format!(
                    "invalid --work = {}: allowed a positive number",
                    b.work
                )));
            }
            let parent = b
                .out
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(std::path::Path::new("."));
            delfin_cases::run::prepare_output(parent).map_err(Failure::from)?;
            let config = delfin_cases::bench::BenchConfig {
                schemes,
                nx: b.nx.clone(),
                threads: b.threads.clone(),
                work: b.work,
                out: Some(b.out.clone()),
            };
            delfin_cases::bench::run_bench(&config, quiet)
                .map(|_| ())
                .map_err(Failure::from)
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                e.exit();
            }
            // one line: clap's first line names the option and the problem
            let text = e.to_string();
            eprintln!(
                "{}",
                text.lines().next().unwrap_or("error: invalid arguments")
            );
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(Failure::Run(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(1)
        }
    }
}
