//! `delfin validate CASE`: a validation study over resolutions, with its tables and figures:
//! the Taylor–Green convergence study over schemes, or a registered case against its reference.

use super::resolve_case;
use crate::args::{CaseValidate, CaseValidateArgs, ValidateArgs, ValidateCase};
use crate::checks;
use crate::failure::Failure;
use crate::progress::Bar;
use clap::Parser;
use delfin_cases::taylor_green::TaylorGreen;
use delfin_cases::CaseError;
use delfin_core::schemes::SchemeKind;
use std::path::PathBuf;

/// The schemes of the Taylor–Green study when `--schemes` is not given.
const DEFAULT_SCHEMES: [SchemeKind; 5] = [
    SchemeKind::DeltaPlus,
    SchemeKind::DeltaSph,
    SchemeKind::Wcsph,
    SchemeKind::Tvf,
    SchemeKind::Edac,
];

/// Runs the study `case` names.
pub fn run(case: &ValidateCase, quiet: bool) -> Result<(), Failure> {
    match case {
        ValidateCase::TaylorGreen(v) => taylor_green(v, quiet),
        ValidateCase::Case(words) => {
            let (name, rest) = words
                .split_first()
                .expect("clap gives the subcommand's name");
            if delfin_cases::registry::entry(name).is_none() {
                return Err(Failure::Input(format!(
                    "unknown study `{name}` (allowed: {})",
                    delfin_cases::registry::names().join(", ")
                )));
            }
            let argv =
                std::iter::once(format!("delfin validate {name}")).chain(rest.iter().cloned());
            let parsed = CaseValidate::try_parse_from(argv).map_err(crate::failure::from_clap)?;
            registered(name, &parsed.args, quiet || parsed.quiet)
        }
    }
}

/// The Taylor–Green convergence study; prints its table.
fn taylor_green(v: &ValidateArgs, quiet: bool) -> Result<(), Failure> {
    let all: Vec<i64> = v.nx.iter().chain(&v.delta_plus_extra).copied().collect();
    checks::nx_list(&all, false)?;
    let base = TaylorGreen {
        nx: v.nx[0] as usize,
        perturb: v.flow.perturb,
        re: v.flow.re,
        tf: v.flow.tf,
        ..Default::default()
    };
    base.validate()
        .map_err(|e| Failure::from(CaseError::from(e)))?;
    let schemes = checks::schemes(v.schemes.as_deref(), &DEFAULT_SCHEMES)?;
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
    let mut bar = Bar::new(quiet);
    let rows = delfin_cases::studies::convergence::convergence_study(
        &base,
        &plan,
        &v.out,
        checks::threads(v.threads)?,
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

/// The study of the registered case `case`; prints its report.
fn registered(case: &str, args: &CaseValidateArgs, quiet: bool) -> Result<(), Failure> {
    let resolved = resolve_case(case, &args.sets)?;
    let study = resolved.study().ok_or_else(|| {
        Failure::input(format!(
            "the {case} case has no validation study yet (it runs with `delfin run {case}`)"
        ))
    })?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/validate-{case}")));
    let threads = checks::threads(args.threads)?;
    let mut bar = Bar::new(quiet);
    let report = delfin_cases::studies::validation::validate(
        study,
        args.nx.as_deref(),
        &out,
        threads,
        &mut bar,
    )
    .map_err(Failure::from_case_keys)?;
    if !quiet {
        println!("{report}");
    }
    Ok(())
}
