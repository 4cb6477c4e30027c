//! `cargo bench -p structural`: µs per element-cycle of the BLT shell loop on 1 and 2 threads
//! (100 000 shells, 5 points, power-law plasticity), beside the OpenRadioss anchor.

/// Optional arguments: `--elements N`, `--steps N`, `--threads N` (one thread count instead of
/// 1 and 2); cargo's own `--bench` is ignored.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, default: usize| {
        args.iter()
            .position(|a| a == name)
            .and_then(|k| args.get(k + 1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let elements = arg("--elements", 100_000);
    let steps = arg("--steps", 50);
    let run = |threads| match structural::bench::shell_loop(elements, steps, threads, true) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("benchmark failed: {e}");
            std::process::exit(1);
        }
    };
    let (one, two) = match arg("--threads", 0) {
        0 => (run(1), Some(run(2))),
        n => (run(n), None),
    };
    let load = structural::bench::load_average();
    for line in structural::bench::shell_loop_report(&one, two.as_ref(), load) {
        println!("{line}");
    }
}
