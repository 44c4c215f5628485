//! A progress bar with an ETA, shown on a terminal once a run has lasted a second.

use delfin_cases::driver::Progress;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Progress bar over simulated time.
pub struct Bar {
    enabled: bool,
    bar: Option<ProgressBar>,
    label: String,
    t_end: f64,
    started: Instant,
}

impl Bar {
    /// A bar that draws only on a terminal and never when `quiet`.
    pub fn new(quiet: bool) -> Self {
        Bar {
            enabled: !quiet && std::io::stderr().is_terminal(),
            bar: None,
            label: String::new(),
            t_end: 1.0,
            started: Instant::now(),
        }
    }
}

const SCALE: f64 = 1000.0;

impl Progress for Bar {
    fn start(&mut self, label: &str, t_end: f64) {
        self.label = label.to_string();
        self.t_end = t_end;
        self.started = Instant::now();
        self.bar = None;
    }

    fn advance(&mut self, t: f64, step: u64) {
        if !self.enabled {
            return;
        }
        if self.bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            let bar = ProgressBar::with_draw_target(
                Some((self.t_end * SCALE) as u64),
                ProgressDrawTarget::stderr(),
            );
            bar.set_style(
                ProgressStyle::with_template(
                    "{prefix:>11} [{bar:40}] t = {msg} ({elapsed} elapsed, ETA {eta})",
                )
                .expect("template")
                .progress_chars("=> "),
            );
            bar.set_prefix(self.label.clone());
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position((t * SCALE) as u64);
            if step.is_multiple_of(10) {
                bar.set_message(format!("{t:.3}/{:.3}, step {step}", self.t_end));
            }
        }
    }

    fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}
