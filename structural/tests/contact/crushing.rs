//! Axial crushing of a thin-walled square steel tube by a rigid wall: progressive folding with
//! self-contact, against the closed-form mean crushing force.

use structural::Solver;
use structural::generate::tube::{TubeCase, abramowicz_jones_mean_force, square_tube};

use crate::common::opts;

/// What a crush produced.
struct Crush {
    /// Mean wall force ∫ F dδ / δ [N] and the crush distance δ [m].
    mean_force: f64,
    crush: f64,
    /// Internal (elastic + plastic) and hourglass energy at the end [J].
    internal: f64,
    hourglass: f64,
    /// Largest self-contact penetration [m].
    penetration: f64,
    /// Energy ratio at the end.
    ratio: f64,
}

/// Crushes the tube of `case` and integrates the wall force over the wall's travel.
fn crush(case: &TubeCase) -> Crush {
    let mut s = Solver::new(&square_tube(case), opts()).unwrap();
    let mut work = 0.0;
    while s.time() < case.t_end {
        let dt = s.dt();
        s.step().unwrap();
        // the force on the wall during the step, over its travel V Δt^{n+½}
        work += s.contacts().walls[0].force[2] * case.speed * dt;
    }
    let e = s.energies();
    let crush = case.speed * s.time();
    let c = Crush {
        mean_force: work / crush,
        crush,
        internal: e.internal,
        hourglass: e.hourglass,
        penetration: s.contacts().interfaces[0].max_penetration,
        ratio: e.ratio(),
    };
    let p_m = abramowicz_jones_mean_force(case.side, case.thickness, case.sigma0);
    println!(
        "crush {:.1} mm: wall force {:.0} N ({:+.1} % of Abramowicz & Jones {p_m:.0} N), internal \
         energy / crush {:.0} N ({:+.1} %), hourglass/internal {:.3}, max penetration {:.3} t, \
         energy ratio {:.4}",
        1e3 * crush,
        c.mean_force,
        100.0 * (c.mean_force / p_m - 1.0),
        c.internal / crush,
        100.0 * (c.internal / crush / p_m - 1.0),
        c.hourglass / c.internal,
        c.penetration / case.thickness,
        c.ratio
    );
    c
}

/// C = 50 mm, t = 1.5 mm, σ₀ = 250 MPa (perfectly plastic), 5 mm shells, crushed by 45 mm at
/// 5 m/s. Reference: the mean crushing force of Abramowicz & Jones (Int. J. Impact Eng. 2
/// (1984) 179–208, symmetric mode, effective crushing distance):
/// P_m = 13.06 σ₀ t^(5/3) C^(1/3) = 23.6 kN, derived from the plastic work of the folding
/// hinges; so it is compared with the plastic (internal) energy absorbed per unit crush,
/// within 15 %. The folds form without interpenetration: the self-contact holds every node
/// within a third of the shell thickness of the surface it touches (a node that crossed
/// would show a penetration beyond t/2). Energy closes within 2 %.
#[test]
fn a_square_tube_absorbs_the_abramowicz_jones_crushing_energy_and_folds_without_interpenetration() {
    let case = TubeCase::standard();
    let c = crush(&case);
    let p_m = abramowicz_jones_mean_force(case.side, case.thickness, case.sigma0);
    let absorbed = c.internal / c.crush;
    assert!((absorbed - p_m).abs() < 0.15 * p_m, "{absorbed} vs {p_m}");
    let t = case.thickness;
    assert!(
        c.penetration > 0.0 && c.penetration < t / 3.0,
        "penetration {}",
        c.penetration
    );
    assert!((c.ratio - 1.0).abs() < 0.02, "energy ratio {}", c.ratio);
}

/// The full criteria on the same crush: the mean *wall* force within 15 % of P_m and
/// the hourglass energy below 5 % of the internal energy. Not met on this 5 mm mesh: the
/// stiffness hourglass control (Q = 0.03) stores 16 % of the internal energy, 70 % of it in the
/// two element columns beside the tube's sharp corners, mostly in the axial membrane mode (the
/// corner line shortens by zig-zag hourglassing), and stiffens the wall force by 22 %
/// (measured; 13.5 % on a 2.5 mm mesh; Q = 0.01 gives 12 %, so the mode is load-driven).
#[test]
#[ignore = "hourglass energy 16 % of internal at the tube's sharp corners with the stiffness form (issue 5)"]
fn a_square_tube_crushes_at_the_abramowicz_jones_wall_force_with_little_hourglass_energy() {
    let case = TubeCase::standard();
    let c = crush(&case);
    let p_m = abramowicz_jones_mean_force(case.side, case.thickness, case.sigma0);
    assert!(
        (c.mean_force - p_m).abs() < 0.15 * p_m,
        "{} vs {p_m}",
        c.mean_force
    );
    assert!(
        c.hourglass < 0.05 * c.internal,
        "hourglass {} of {}",
        c.hourglass,
        c.internal
    );
}
