//! The command line as clap types: the commands, their options and defaults.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// `delfin [--quiet] [COMMAND]`.
#[derive(Parser, Debug)]
#[command(name = "delfin", version, about = "δ⁺-SPH solver for fluids and swimming bodies", long_about = None)]
pub struct Cli {
    /// Print nothing but errors.
    #[arg(long, global = true)]
    pub quiet: bool,
    /// The command (none: the main job, a coarse free swimmer; see [`MAIN_JOB`]).
    #[command(subcommand)]
    pub command: Option<Command>,
}

impl Cli {
    /// The command to run: the one given or, with none, the main job: a coarse free swimmer
    /// (30 particles per chord, 6 periods, a 6 L × 2 L tank with the head 3 L from its left
    /// end; a few minutes on 2 cores) into `out/swimmer`, with its speed history and vorticity
    /// pictures (no ParaView frames: `delfin run swimmer` writes them). The Taylor–Green
    /// comparison is `delfin compare taylor-green`.
    pub fn command_or_default(self) -> Command {
        match self.command {
            Some(c) => c,
            None => Cli::parse_from(MAIN_JOB).command.expect("subcommand"),
        }
    }
}

/// The main job, as a command line (README, "Quick start").
pub const MAIN_JOB: [&str; 14] = [
    "delfin",
    "run",
    "swimmer",
    "--set",
    "nx=30",
    "--set",
    "cycles=6",
    "--set",
    "length=6",
    "--set",
    "width=2",
    "--set",
    "start=3",
    "--no-snapshots",
];

/// The commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run the 2D Taylor–Green vortex with one scheme.
    TaylorGreen(TaylorGreenArgs),
    /// Run several schemes on one case and draw the comparison figures.
    Compare {
        /// The case to compare the schemes on.
        #[command(subcommand)]
        case: CompareCase,
    },
    /// Measure particle-steps per second and nanoseconds per neighbour pair.
    Bench(BenchArgs),
    /// Run a validation study and record its tables and figures.
    Validate {
        /// The study.
        #[command(subcommand)]
        case: ValidateCase,
    },
    /// List the schemes.
    Schemes,
    /// Run a registered case (see the list below and `delfin presets`) or a case file.
    Run(RunArgs),
    /// Check a case file (and --set values) without running it.
    Check {
        /// The case file.
        file: PathBuf,
        /// Override a parameter: key=value (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// Accept a case whose memory estimate exceeds this machine's memory.
        #[arg(long)]
        allow_large: bool,
    },
    /// List the presets with one-line descriptions.
    Presets,
    /// Run a case over the product of parameter values, with a table and figures.
    Sweep(SweepArgs),
    /// Continue a run from the latest checkpoint in its directory.
    Resume {
        /// The run directory.
        dir: PathBuf,
        /// Worker threads (default: all cores; results do not depend on it).
        #[arg(long, allow_negative_numbers = true)]
        threads: Option<usize>,
        /// Run to another end time: `tf=…` (`cycles=…` for the swimmers), the only keys a
        /// resume may change (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// Draw a finished run's or sweep's figures again from the series it stored.
    Redraw {
        /// The run directory (with its case.toml) or sweep directory (with its sweep.json).
        dir: PathBuf,
        /// Where to draw them (default: the directory itself).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// The resource guards' overrides.
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct GuardArgs {
    /// Run even where the memory estimate (1 KiB per particle) exceeds this machine's memory.
    #[arg(long)]
    pub allow_large: bool,
    /// Run even above 10⁹ time steps or 10⁵ outputs.
    #[arg(long)]
    pub allow_long: bool,
}

impl GuardArgs {
    /// The limits these flags leave.
    pub fn limits(self) -> delfin_cases::case::guard::Limits {
        delfin_cases::case::guard::Limits {
            allow_large: self.allow_large,
            allow_long: self.allow_long,
        }
    }
}

/// Options of `run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// A preset name (see `delfin presets`) or a case file ending in .toml.
    pub case: String,
    /// Override a parameter: key=value (repeatable), e.g. --set re=1000 --set nx=100.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Output directory (default: out/<case>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: all cores; results do not depend on it).
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Write a checkpoint every this much simulated time.
    #[arg(long, allow_hyphen_values = true)]
    pub checkpoint_every: Option<f64>,
    /// Do not write ParaView snapshots.
    #[arg(long)]
    pub no_snapshots: bool,
    /// Overrides of the resource guards.
    #[command(flatten)]
    pub guards: GuardArgs,
}

/// Options of `sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// A preset name (see `delfin presets`) or a case file ending in .toml.
    pub case: String,
    /// A parameter and its values, KEY=V1,V2,… (repeatable: the runs are every combination).
    #[arg(long = "vary", value_name = "KEY=V1,V2,...", required = true)]
    pub vary: Vec<String>,
    /// Override a parameter in every run: key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Runs at once, each its own process (default 1: in sequence).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Worker threads of each run (default: the cores divided by --jobs).
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Output directory (default: out/sweep-<case>); each run in a subdirectory KEY=V_….
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write each run's ParaView snapshots (off by default in a sweep).
    #[arg(long)]
    pub snapshots: bool,
    /// Write each run's checkpoint every this much simulated time, so that `delfin resume
    /// OUT/KEY=V_… --set tf=…` (`cycles=…` for the swimmers) can run it on.
    #[arg(long)]
    pub checkpoint_every: Option<f64>,
    /// Overrides of the resource guards.
    #[command(flatten)]
    pub guards: GuardArgs,
}

/// The studies of `validate`: the Taylor–Green convergence study over schemes, or any
/// registered case against its reference (`validate CASE [--set K=V]… [--nx N,…]`; the cases
/// are listed below the help, and by `delfin presets`).
#[derive(Subcommand, Debug)]
pub enum ValidateCase {
    /// Convergence of the Taylor–Green vortex with resolution, for several schemes.
    TaylorGreen(ValidateArgs),
    /// A registered case at several resolutions against its reference: its name, then
    /// [`CaseValidateArgs`].
    #[command(external_subcommand)]
    Case(Vec<String>),
}

/// Options of `validate taylor-green`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Perturbation, Reynolds number, final time.
    #[command(flatten)]
    pub flow: FlowArgs,
    /// Comma-separated schemes (default: delta-plus, delta-sph, wcsph, tvf, edac).
    #[arg(long, value_delimiter = ',')]
    pub schemes: Option<Vec<String>>,
    /// Comma-separated resolutions.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "25,50,100",
        allow_negative_numbers = true
    )]
    pub nx: Vec<i64>,
    /// Extra resolutions for delta-plus only (e.g. 200).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub delta_plus_extra: Vec<i64>,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Output directory.
    #[arg(long, default_value = "out/validate-taylor-green")]
    pub out: PathBuf,
}

/// `validate CASE` with its options, parsed from the words after `validate`.
#[derive(Parser, Debug)]
pub struct CaseValidate {
    /// Print nothing but errors (the global flag, given after the case's name).
    #[arg(long)]
    pub quiet: bool,
    /// The options.
    #[command(flatten)]
    pub args: CaseValidateArgs,
}

/// Options of `validate CASE`.
#[derive(Args, Debug)]
pub struct CaseValidateArgs {
    /// Override a parameter: key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Comma-separated resolutions (particles across the reference length; default per case).
    #[arg(long, value_delimiter = ',')]
    pub nx: Option<Vec<usize>>,
    /// Output directory (default: out/validate-<case>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
}

/// The cases of `compare`.
#[derive(Subcommand, Debug)]
pub enum CompareCase {
    /// The Taylor–Green vortex.
    TaylorGreen(CompareArgs),
}

/// The flow parameters shared by every Taylor–Green command.
#[derive(Args, Debug, Clone)]
pub struct FlowArgs {
    /// Initial random perturbation as a fraction of Δx, in [0, 1).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub perturb: f64,
    /// Reynolds number.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub re: f64,
    /// Final time (errors are reported there).
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    pub tf: f64,
}

/// The Taylor–Green case of one run: resolution, flow, outputs, threads.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// Particles along each side.
    #[arg(long, default_value_t = 50, allow_negative_numbers = true)]
    pub nx: i64,
    /// Perturbation, Reynolds number, final time.
    #[command(flatten)]
    pub flow: FlowArgs,
    /// Time between outputs.
    #[arg(long, default_value_t = 0.04, allow_hyphen_values = true)]
    pub output_interval: f64,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
}

/// Options of `taylor-green`.
#[derive(Args, Debug)]
pub struct TaylorGreenArgs {
    /// Scheme (`delfin schemes` lists them).
    #[arg(long, default_value = "delta-plus")]
    pub scheme: String,
    /// The case: resolution, flow, outputs, threads.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output directory.
    #[arg(long, default_value = "out/taylor-green-run")]
    pub out: PathBuf,
    /// Do not write ParaView snapshots.
    #[arg(long)]
    pub no_snapshots: bool,
    /// PST prefactor on m_j/(ρ_i + ρ_j): 1 or 2.
    #[arg(long, allow_hyphen_values = true)]
    pub shift_factor: Option<f64>,
    /// Acoustic CFL number of the δ family.
    #[arg(long, allow_hyphen_values = true)]
    pub cfl: Option<f64>,
    /// Freeze the diffusive terms over the RK4 stages (true/false).
    #[arg(long)]
    pub frozen_diffusion: Option<bool>,
    /// Overrides of the resource guards.
    #[command(flatten)]
    pub guards: GuardArgs,
}

/// Options of `compare taylor-green`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The case: resolution, flow, outputs, threads.
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output directory.
    #[arg(long, default_value = "out/taylor-green")]
    pub out: PathBuf,
    /// Comma-separated schemes (default: all).
    #[arg(long, value_delimiter = ',')]
    pub schemes: Option<Vec<String>>,
}

/// Options of `bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Measure a registered case or a case file (the swimmer, the towed cylinder, …) in place
    /// of the Taylor–Green vortex, from its initial state; its scheme is the case's own.
    #[arg(long)]
    pub case: Option<String>,
    /// Measure from the checkpoint of a run directory (its case as it was run, from the state
    /// it reached: lists, bodies and flow as a long run has them), in place of a case's start.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["case", "schemes", "nx"])]
    pub from: Option<PathBuf>,
    /// With --case: override a parameter, key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE", requires = "case")]
    pub sets: Vec<String>,
    /// Comma-separated schemes (default: delta-plus, wcsph, tvf, edac; not with --case).
    #[arg(long, value_delimiter = ',', conflicts_with = "case")]
    pub schemes: Option<Vec<String>>,
    /// Comma-separated resolutions (default: 100,200; with --case: the case's own nx, or one
    /// measurement per value given).
    #[arg(long, value_delimiter = ',')]
    pub nx: Option<Vec<usize>>,
    /// Comma-separated thread counts.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub threads: Vec<usize>,
    /// Particle-steps per measurement.
    #[arg(long, default_value_t = 4.0e6, allow_hyphen_values = true)]
    pub work: f64,
    /// Where to write the JSON results.
    #[arg(long, default_value = "bench.json")]
    pub out: PathBuf,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn main_job_is_a_free_swimmer_run_without_snapshots() {
        let cli = Cli::try_parse_from(["delfin"]).expect("no arguments parse");
        match cli.command_or_default() {
            Command::Run(a) => {
                assert_eq!(a.case, "swimmer");
                assert!(a.no_snapshots);
                assert!(a.sets.iter().any(|s| s == "nx=30"), "{:?}", a.sets);
            }
            other => panic!("the main job is {other:?}"),
        }
    }
}
