//! `fluxgate`: the fluxgate model on the command line (work in progress).

fn main() {}
