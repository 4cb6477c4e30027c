//! Case C2-56 on the coarse meshes (issue 7): the supply vessel's bow against the deformable
//! semi-submersible column with its sponson (paper §3.2, §4.3), through the hydro3dof FMU file
//! and the structural slave at H = 1e-3 s. Self-contact is left out to keep CI short; the
//! two-pass bow–column interface with friction 0.3 is in.

use std::sync::Arc;

use master::case::setup::{self, ModelOptions};
use master::case::{self, CaseOptions, PaperCase};
use master::fmu::StderrSink;
use shipcosim_tests::hydro::packed_fmu;
use structural::contact::interface::ContactKind;
use structural::generate::MeshSize;

/// Simulated time [s]: the first part of the loading phase, in which the paper's contact area
/// is "approximately symmetric to the initial contact point" (§4.3) and the force ratio near
/// its first-2-s mean. (Later, from about 0.9 s on the coarse meshes, the FE model gains
/// energy the ship did not lose, as the bow crushes deep into the sponson: its own energy
/// ratio is 1.05 by 1.1 s without self-contact, 1.07 with it, 1.02 without friction; so the
/// whole run does not yet close to 1 %.)
const WINDOW: f64 = 0.4;

/// The merged model: bow and column side by side with no initial overlap, one bow–column
/// interface, the column's boundary fixed, only the ship moving at t = 0.
#[test]
fn c2_56_model_holds_the_bow_and_the_fixed_column_with_one_interface() {
    let c = PaperCase::find("C2-56").unwrap();
    let m = setup::build(
        c,
        ModelOptions {
            mesh: MeshSize::Coarse,
            self_contact: true,
        },
    )
    .unwrap();
    m.model.validate().unwrap();
    assert!(!m.bow_parts.is_empty() && m.struck_parts.len() == 7);
    let kinds: Vec<_> = m.model.contacts.iter().map(|c| &c.kind).collect();
    assert_eq!(kinds.len(), 3, "bow-column, bow self, column self");
    assert!(matches!(
        kinds[0],
        ContactKind::SurfaceToSurface { slave, master }
            if *slave == m.bow_parts && *master == m.struck_parts
    ));
    for c in &m.model.contacts {
        assert_eq!(c.friction.fs, 0.3);
    }
    // The bodies start apart, with the first contact close: the nearest bow and column nodes
    // are at least the clearance plus the two half thicknesses apart (mid-surfaces), and less
    // than one coarse element (0.3 m) further.
    let node_of = |parts: &[usize]| {
        let mut on = vec![false; m.model.mesh.x.len()];
        for s in &m.model.mesh.shells {
            if parts.contains(&s.part) {
                s.nodes.iter().for_each(|&n| on[n] = true);
            }
        }
        on
    };
    let (on_bow, on_column) = (node_of(&m.bow_parts), node_of(&m.struck_parts));
    let pick = |on: &[bool]| -> Vec<[f64; 3]> {
        (0..on.len())
            .filter(|&n| on[n])
            .map(|n| m.model.mesh.x[n])
            .collect()
    };
    let (bow, column) = (pick(&on_bow), pick(&on_column));
    let nearest = bow
        .iter()
        .flat_map(|p| {
            column.iter().map(move |q| {
                ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
            })
        })
        .fold(f64::INFINITY, f64::min);
    // 25 mm sponson shell and the bow's thickest part.
    let thickest = m
        .bow_parts
        .iter()
        .map(|&p| m.model.parts[p].section.thickness)
        .fold(0.0, f64::max);
    let faces = setup::CLEARANCE + 0.5 * (0.025 + thickest);
    assert!(
        nearest >= faces - 1e-9 && nearest < faces + 0.3,
        "nearest bow-column nodes {nearest} m"
    );
    assert!(
        (0..on_bow.len()).all(|n| !(on_bow[n] && on_column[n])),
        "no node is shared"
    );
}

/// C2-56 coarse over the first 0.4 s of contact.
///
/// References:
/// - energy balance (DESIGN.md; issue 7): ship kinetic energy lost = structure + contacts +
///   hydrodynamic dissipation within 1 % of the initial kinetic energy (19 MJ, §3.3);
/// - both bodies absorb strain energy (§4.3: "both the striking and the struck objects deform
///   and dissipate energy"): the column's 18–25 mm plates are two to three times the bow's
///   7–12.5 mm, so the bow takes most (over half), the column a share above 1 % (a column
///   that stayed rigid, or was never reached, takes none);
/// - force ratio F_Y0/F_X0 within 0.1 of the decoupled λ(56°, μ = 0.3) = 0.311 (eq. 13), which
///   the paper finds its coupled first-2-s mean 0.28 "close to" (§4.3, Fig. 20). Inverting
///   eq. 13, the band 0.21–0.41 is an effective collision angle of 56° ± 5° at μ = 0.3, or an
///   effective friction coefficient of 0.2–0.41 at 56°: a frictionless contact (cot 56° =
///   0.67) or a contact pushing along the wrong normal (a negative ratio) fails.
#[test]
fn c2_56_coarse_loads_bow_and_column_at_the_papers_early_force_ratio() {
    let out = tempfile::tempdir().unwrap();
    let c = PaperCase::find("C2-56").unwrap();
    let options = CaseOptions {
        mesh: MeshSize::Coarse,
        self_contact: false,
        stop_time: WINDOW,
        frame_interval: None,
        progress: false,
        ..CaseOptions::new(packed_fmu().to_path_buf(), out.path().to_path_buf())
    };
    let s = case::run(c, &options, Arc::new(StderrSink)).unwrap();
    println!("{}", s.table());
    assert!(s.contact_start.is_some_and(|t| t < 0.05), "{s:?}");
    assert!(s.energy_residual < 0.01, "residual {}", s.energy_residual);
    let lost = s.ship_kinetic_initial - s.ship_kinetic_final;
    let column = s.strain_energy_struck.unwrap();
    let bow = s.strain_energy_bow;
    assert!(
        bow > 0.5 * (bow + column) && column > 0.01 * (bow + column),
        "bow {:.3} MJ, column {:.3} MJ, ship lost {:.3} MJ",
        bow / 1e6,
        column / 1e6,
        lost / 1e6
    );
    let r = s.force_ratio_early.unwrap();
    assert!((r - 0.311).abs() < 0.1, "force ratio {r}");
}
