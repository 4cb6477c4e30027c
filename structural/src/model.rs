//! The neutral structural model the solver runs: mesh, parts, sections, materials, curves, sets,
//! boundary conditions, initial conditions, loads, rigid-body motion and run control.
//!
//! Every file format is a loader into this one type (the LS-DYNA keyword reader in
//! [`crate::input`] parses a raw deck, then converts it into a `Model`); no file format reaches
//! the solver. All cross references are *indices* into the vectors of this struct (0-based),
//! checked by [`Model::validate`]; user ids (`PID`, `MID`, `LCID`, `SID`, ...) are kept in the
//! entities for messages and output.
//!
//! # Units
//! The model is in one consistent unit system, the deck's own ([`UnitSystem`]); the solver never
//! converts. Quantities below are documented in SI (m, kg, s, N, Pa); in the mm–tonne–s system
//! read mm, t, s, N, MPa instead. [`UnitSystem`] gives the factors to SI that the co-simulation
//! interface (always SI) needs.
//!
//! # Contact (issue 5)
//! `contacts` are penalty interfaces whose surfaces are parts (segments = the shells of those
//! parts; an eroded shell leaves the contact) and `rigid_walls` analytic planes; the solver adds
//! their nodal forces between the internal-force pass and the velocity update
//! ([`crate::contact`]).

// `!(x > 0.0)` is deliberate throughout: it rejects NaN as well as out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::error::StructuralError;
use crate::mesh::Mesh;

/// The unit system of a model. The keyword format has no unit card in this subset; the reader
/// takes it from a `$ units: SI` / `$ units: mm-t-s` comment line or a caller's choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UnitSystem {
    /// m, kg, s, N, Pa.
    #[default]
    Si,
    /// mm, tonne (1000 kg), s, N, MPa.
    MmTonneS,
}

impl UnitSystem {
    /// Metres per model length unit.
    pub fn length_to_si(self) -> f64 {
        match self {
            UnitSystem::Si => 1.0,
            UnitSystem::MmTonneS => 1e-3,
        }
    }
    /// Newtons per model force unit (N in both systems).
    pub fn force_to_si(self) -> f64 {
        1.0
    }
    /// Joules per model energy unit (N·mm = 1e-3 J in mm–t–s).
    pub fn energy_to_si(self) -> f64 {
        self.force_to_si() * self.length_to_si()
    }
}

/// One complete structural model.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Model {
    /// Title (`*TITLE` or a caller's name).
    pub title: String,
    /// Unit system all quantities are in.
    pub units: UnitSystem,
    /// Nodes and shell elements.
    pub mesh: Mesh,
    /// Parts; [`crate::mesh::Shell::part`] indexes this.
    pub parts: Vec<Part>,
    /// Materials; [`Part::material`] indexes this.
    pub materials: Vec<Material>,
    /// Load and hardening curves.
    pub curves: Vec<Curve>,
    /// Node sets (`*SET_NODE_LIST`).
    pub node_sets: Vec<NodeSet>,
    /// Part sets (`*SET_PART_LIST`).
    pub part_sets: Vec<PartSet>,
    /// Fixed degrees of freedom (`*BOUNDARY_SPC_NODE`, `*BOUNDARY_SPC_SET`).
    pub spcs: Vec<Spc>,
    /// Initial velocities (`*INITIAL_VELOCITY`, `*INITIAL_VELOCITY_GENERATION`).
    pub initial_velocities: Vec<InitialVelocity>,
    /// Nodal loads following curves (`*LOAD_NODE_POINT` / `*LOAD_NODE_SET`).
    pub nodal_loads: Vec<NodalLoad>,
    /// Prescribed motion of rigid parts (`*BOUNDARY_PRESCRIBED_MOTION_RIGID`).
    pub rigid_motions: Vec<RigidMotion>,
    /// Penalty contact interfaces (`*CONTACT_AUTOMATIC_...`).
    pub contacts: Vec<crate::contact::interface::ContactDef>,
    /// Analytic rigid walls (`*RIGIDWALL_PLANAR...`).
    pub rigid_walls: Vec<crate::contact::rigid_wall::RigidWall>,
    /// Run control.
    pub control: Control,
    /// Result files asked for (`*DATABASE_...`).
    pub output: crate::output::database::Requests,
}

/// A part: the shells that share a section and a material (`*PART`).
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// User part id (`PID`).
    pub id: u64,
    /// Heading (`*PART` title line).
    pub name: String,
    /// Shell section (`*SECTION_SHELL`).
    pub section: ShellSection,
    /// Index into [`Model::materials`].
    pub material: usize,
    /// Hourglass control of this part (`*HOURGLASS` via `HGID`); `None` uses
    /// [`Control::hourglass`].
    pub hourglass: Option<Hourglass>,
    /// Given mass properties of a rigid part (`*PART_INERTIA`); `None` computes them from the
    /// elements (ρ t A). Ignored for deformable parts.
    pub rigid_inertia: Option<RigidInertia>,
}

impl Part {
    /// True when the part is rigid, i.e. its material is [`MaterialLaw::Rigid`]
    /// (LS-DYNA: rigidity is a property of the material, `*MAT_RIGID`).
    pub fn is_rigid(&self, materials: &[Material]) -> bool {
        matches!(
            materials.get(self.material),
            Some(Material {
                law: MaterialLaw::Rigid { .. },
                ..
            })
        )
    }
}

/// Shell section (`*SECTION_SHELL`, ELFORM = 2, Belytschko–Lin–Tsay).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellSection {
    /// User section id (`SECID`).
    pub id: u64,
    /// Initial thickness t [m] (T1; T2–T4 equal in this subset).
    pub thickness: f64,
    /// Number of through-thickness integration points (`NIP`, 1..=10, default 5; Gauss rule).
    pub nip: usize,
    /// Transverse shear correction factor κ (`SHRF`, default 5/6).
    pub shear_factor: f64,
}

impl ShellSection {
    /// A section of thickness `t` [m] with the defaults NIP = 5, κ = 5/6.
    pub fn new(id: u64, thickness: f64) -> ShellSection {
        ShellSection {
            id,
            thickness,
            nip: 5,
            shear_factor: 5.0 / 6.0,
        }
    }
}

/// Hourglass control of the one-point shell (`*CONTROL_HOURGLASS`, `*HOURGLASS`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hourglass {
    /// Formulation (`IHQ`).
    pub kind: HourglassKind,
    /// Coefficient Q_hg (`QH`/`QM`), default 0.03 (the paper's value; LS-DYNA default 0.1).
    pub coefficient: f64,
}

impl Default for Hourglass {
    fn default() -> Self {
        Hourglass {
            kind: HourglassKind::Stiffness,
            coefficient: 0.03,
        }
    }
}

/// Hourglass formulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HourglassKind {
    /// Viscous, Flanagan–Belytschko rate form (`IHQ` = 1, 2, 3).
    Viscous,
    /// Stiffness, Flanagan–Belytschko form (`IHQ` = 4, 5, 6; shells treat them alike).
    Stiffness,
}

/// Given mass properties of a rigid part (`*PART_INERTIA`), in the global frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidInertia {
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass [m].
    pub centre: [f64; 3],
    /// Inertia tensor about the centre of mass [kg·m²], row-major
    /// `[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]`.
    pub inertia: [[f64; 3]; 3],
}

/// A material model. Elastic constants: density ρ [kg/m³], Young's modulus E [Pa], Poisson's
/// ratio ν [-].
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// User material id (`MID`).
    pub id: u64,
    /// Constitutive law.
    pub law: MaterialLaw,
    /// Element erosion (`*MAT_ADD_EROSION`, or `FAIL` of `*MAT_024`); `None`: never eroded.
    pub erosion: Option<Erosion>,
}

/// Constitutive law of a [`Material`].
#[derive(Debug, Clone, PartialEq)]
pub enum MaterialLaw {
    /// Isotropic linear elastic (`*MAT_ELASTIC`, `*MAT_001`).
    Elastic { rho: f64, young: f64, nu: f64 },
    /// J2 plasticity with power-law hardening (`*MAT_POWER_LAW_PLASTICITY`, `*MAT_018`):
    /// σ_y = k (ε_yp + ε̄_p)^n with ε_yp = (E/k)^(1/(n−1)) when `sigy` = 0, else
    /// ε_yp = (σ_y0/k)^(1/n) (LS-DYNA Keyword Manual, `*MAT_018`). Rate effects (SRC, SRP) are
    /// not in this subset. `k` [Pa], `n` in (0, 1), `sigy` [Pa].
    PowerLaw {
        rho: f64,
        young: f64,
        nu: f64,
        k: f64,
        n: f64,
        sigy: f64,
    },
    /// J2 plasticity with piecewise-linear hardening (`*MAT_PIECEWISE_LINEAR_PLASTICITY`,
    /// `*MAT_024`): with `curve` = Some(c), σ_y(ε̄_p) is curve c (abscissa effective plastic
    /// strain, ordinate yield stress [Pa]; extrapolated with the last slope); with `None`,
    /// bilinear σ_y = `sigy` + E_p ε̄_p where E_p = E·`etan` / (E − `etan`).
    PiecewiseLinear {
        rho: f64,
        young: f64,
        nu: f64,
        sigy: f64,
        etan: f64,
        curve: Option<usize>,
    },
    /// Rigid (`*MAT_RIGID`, `*MAT_020`); E and ν are kept for contact stiffness.
    Rigid { rho: f64, young: f64, nu: f64 },
}

/// Element erosion criterion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Erosion {
    /// Effective plastic strain at failure ε_f [-] (0.3 in the paper).
    pub failure_strain: f64,
    /// Number of failed through-thickness points before the element is deleted (`NUMFIP`,
    /// default 1).
    pub numfip: usize,
}

impl Material {
    /// Density, Young's modulus and Poisson's ratio (ρ, E, ν) of any law.
    pub fn elastic_constants(&self) -> (f64, f64, f64) {
        match self.law {
            MaterialLaw::Elastic { rho, young, nu }
            | MaterialLaw::PowerLaw { rho, young, nu, .. }
            | MaterialLaw::PiecewiseLinear { rho, young, nu, .. }
            | MaterialLaw::Rigid { rho, young, nu } => (rho, young, nu),
        }
    }
}

/// A piecewise-linear curve (`*DEFINE_CURVE`), scale factors and offsets already applied.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// User curve id (`LCID`).
    pub id: u64,
    /// Points (abscissa, ordinate), abscissae strictly increasing.
    pub points: Vec<(f64, f64)>,
}

impl Curve {
    /// Value at `x`, linear between points, held constant beyond the ends (load-curve
    /// convention).
    pub fn eval(&self, x: f64) -> f64 {
        let p = &self.points;
        if x <= p[0].0 {
            return p[0].1;
        }
        match p.iter().position(|q| q.0 >= x) {
            None => p[p.len() - 1].1,
            Some(k) => {
                let (a, b) = (p[k - 1], p[k]);
                a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
            }
        }
    }
}

/// A node set (`*SET_NODE_LIST`).
#[derive(Debug, Clone, PartialEq)]
pub struct NodeSet {
    /// User set id (`SID`).
    pub id: u64,
    /// Node indices.
    pub nodes: Vec<usize>,
}

/// A part set (`*SET_PART_LIST`).
#[derive(Debug, Clone, PartialEq)]
pub struct PartSet {
    /// User set id (`SID`).
    pub id: u64,
    /// Part indices.
    pub parts: Vec<usize>,
}

/// Which nodes a boundary condition or load acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeTarget {
    /// One node index.
    Node(usize),
    /// A node set index into [`Model::node_sets`].
    Set(usize),
}

/// Degree-of-freedom flags, bit k for dof k: 0–2 translations x, y, z; 3–5 rotations about x,
/// y, z (global axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Dofs(pub u8);

impl Dofs {
    /// All six dofs.
    pub const ALL: Dofs = Dofs(0b11_1111);
    /// From LS-DYNA's six 0/1 flags `DOFX DOFY DOFZ DOFRX DOFRY DOFRZ`.
    pub fn from_flags(flags: [bool; 6]) -> Dofs {
        Dofs(flags.iter().enumerate().map(|(k, &f)| (f as u8) << k).sum())
    }
    /// True when dof `k` (0..6) is set.
    pub fn has(self, k: usize) -> bool {
        self.0 >> k & 1 == 1
    }
}

/// Fixed degrees of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spc {
    /// Constrained nodes.
    pub target: NodeTarget,
    /// Fixed dofs.
    pub dofs: Dofs,
}

/// Which nodes an initial velocity applies to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityTarget {
    /// Every node.
    AllNodes,
    /// A node set index.
    NodeSet(usize),
    /// A part index: the nodes of its shells (a rigid part's body velocity).
    Part(usize),
    /// A part set index.
    PartSet(usize),
}

/// Initial velocity v(x) = v + ω × (x − centre) of a group of nodes; the nodes' angular
/// velocity is set to ω (`*INITIAL_VELOCITY` has ω = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialVelocity {
    /// Nodes affected.
    pub target: VelocityTarget,
    /// Translational velocity [m/s].
    pub v: [f64; 3],
    /// Angular velocity [rad/s].
    pub omega: [f64; 3],
    /// Centre of rotation [m].
    pub centre: [f64; 3],
}

/// A nodal force or moment following a curve: value(t) = `scale` · curve(t) [N or N·m] on dof
/// `dof` (0–5, see [`Dofs`]) of every target node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodalLoad {
    /// Loaded nodes.
    pub target: NodeTarget,
    /// Dof 0..6.
    pub dof: usize,
    /// Index into [`Model::curves`] (abscissa time [s]).
    pub curve: usize,
    /// Scale factor `SF`.
    pub scale: f64,
}

/// Prescribed motion of one dof of a rigid part's centre of mass
/// (`*BOUNDARY_PRESCRIBED_MOTION_RIGID`), active for `birth` ≤ t < `death`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidMotion {
    /// Rigid part index.
    pub part: usize,
    /// Dof 0..6 (translation x, y, z; rotation about global x, y, z).
    pub dof: usize,
    /// What the curve prescribes.
    pub kind: MotionKind,
    /// Index into [`Model::curves`] (abscissa time [s]).
    pub curve: usize,
    /// Scale factor `SF`.
    pub scale: f64,
    /// Activation time [s].
    pub birth: f64,
    /// Deactivation time [s] (`f64::INFINITY` for never).
    pub death: f64,
}

/// Quantity a [`RigidMotion`] curve gives (`VAD`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionKind {
    /// Velocity [m/s or rad/s] (`VAD` = 0).
    Velocity,
    /// Displacement from the initial pose [m or rad] (`VAD` = 2).
    Displacement,
}

/// Run control (`*CONTROL_TERMINATION`, `*CONTROL_TIMESTEP`, `*CONTROL_HOURGLASS`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// End time [s] (`ENDTIM`).
    pub termination_time: f64,
    /// Time-step scale factor on the critical step (`TSSFAC`, default 0.9).
    pub dt_scale: f64,
    /// Mass-scaling target step [s] (`DT2MS`): elements whose scaled critical step is below it
    /// get added density so that it equals the target; `None` for no mass scaling.
    pub mass_scaling_dt: Option<f64>,
    /// Default hourglass control (`*CONTROL_HOURGLASS`).
    pub hourglass: Hourglass,
    /// Interval of energy (glstat) output [s]; `None`: 1/100 of the termination time.
    pub energy_interval: Option<f64>,
    /// Interval of VTK frames [s]; `None`: 1/20 of the termination time.
    pub frame_interval: Option<f64>,
    /// Averaging window for the force/moment on rigid parts [s]; `None`: the energy interval.
    pub rigid_force_window: Option<f64>,
    /// Global contact settings (`*CONTROL_CONTACT`).
    pub contact: ContactControl,
}

/// Global contact settings (`*CONTROL_CONTACT`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactControl {
    /// Penalty scale of every interface's SOFT = 0 stiffness (SLSFAC, default 0.1).
    pub slsfac: f64,
    /// Single-surface contacts take the full section thickness (SSTHK = 1) instead of at most
    /// 40 % of each shell's shortest edge (SSTHK = 0, the default;
    /// `crate::contact::self_contact::EDGE_FRACTION`).
    pub full_thickness: bool,
}

impl Default for ContactControl {
    fn default() -> Self {
        ContactControl {
            slsfac: crate::contact::penalty::SLSFAC,
            full_thickness: false,
        }
    }
}

impl Default for Control {
    fn default() -> Self {
        Control {
            termination_time: 0.0,
            dt_scale: 0.9,
            mass_scaling_dt: None,
            hourglass: Hourglass::default(),
            energy_interval: None,
            frame_interval: None,
            rigid_force_window: None,
            contact: ContactControl::default(),
        }
    }
}

fn invalid(what: String, expected: &str, got: impl std::fmt::Display) -> StructuralError {
    StructuralError::InvalidModel {
        what,
        expected: expected.to_string(),
        got: got.to_string(),
    }
}

fn check_index(what: impl Fn() -> String, i: usize, len: usize) -> Result<(), StructuralError> {
    if i < len {
        Ok(())
    } else {
        Err(invalid(what(), &format!("an index < {len}"), i))
    }
}

impl Model {
    /// The nodes of a [`NodeTarget`] (after validation; unknown sets give no nodes).
    pub fn target_nodes<'a>(&'a self, target: &'a NodeTarget) -> &'a [usize] {
        match target {
            NodeTarget::Node(n) => std::slice::from_ref(n),
            NodeTarget::Set(s) => self.node_sets.get(*s).map_or(&[], |s| &s.nodes[..]),
        }
    }

    /// Checks every value that cannot change during a run and every cross reference. Errors
    /// name the entity by its user id and the field, with the expected range.
    pub fn validate(&self) -> Result<(), StructuralError> {
        let nn = self.mesh.x.len();
        if self.mesh.node_ids.len() != nn {
            return Err(invalid(
                "mesh.node_ids".into(),
                &format!("{nn} ids"),
                self.mesh.node_ids.len(),
            ));
        }
        for (i, x) in self.mesh.x.iter().enumerate() {
            if !x.iter().all(|c| c.is_finite()) {
                return Err(invalid(
                    format!("node {} coordinates", self.mesh.node_ids[i]),
                    "finite",
                    format!("{x:?}"),
                ));
            }
        }
        for s in &self.mesh.shells {
            check_index(|| format!("shell {} part", s.id), s.part, self.parts.len())?;
            for &n in &s.nodes {
                check_index(|| format!("shell {} node", s.id), n, nn)?;
            }
            let [a, b, c, d] = s.nodes;
            if a == b || a == c || b == c || (a == d) || (b == d) {
                return Err(invalid(
                    format!("shell {} nodes", s.id),
                    "4 distinct nodes or a triangle with n3 = n4",
                    format!("{:?}", s.nodes),
                ));
            }
        }
        for p in &self.parts {
            check_index(
                || format!("part {} material", p.id),
                p.material,
                self.materials.len(),
            )?;
            let sec = &p.section;
            if !(sec.thickness > 0.0 && sec.thickness.is_finite()) {
                return Err(invalid(
                    format!("part {} section {} thickness T1", p.id, sec.id),
                    "> 0",
                    sec.thickness,
                ));
            }
            if !(1..=10).contains(&sec.nip) {
                return Err(invalid(
                    format!("part {} section {} NIP", p.id, sec.id),
                    "1..=10",
                    sec.nip,
                ));
            }
            if !(sec.shear_factor > 0.0 && sec.shear_factor <= 1.0) {
                return Err(invalid(
                    format!("part {} section {} SHRF", p.id, sec.id),
                    "in (0, 1]",
                    sec.shear_factor,
                ));
            }
            if let Some(h) = p.hourglass {
                check_hourglass(&format!("part {} hourglass QM", p.id), h)?;
            }
            if let Some(ri) = p.rigid_inertia
                && !(ri.mass > 0.0)
            {
                return Err(invalid(
                    format!("part {} inertia mass", p.id),
                    "> 0",
                    ri.mass,
                ));
            }
        }
        for m in &self.materials {
            self.check_material(m)?;
        }
        for c in &self.curves {
            if c.points.is_empty() {
                return Err(invalid(format!("curve {}", c.id), "at least 1 point", 0));
            }
            for w in c.points.windows(2) {
                if !(w[1].0 > w[0].0) {
                    return Err(invalid(
                        format!("curve {} abscissa", c.id),
                        "strictly increasing",
                        format!("{} after {}", w[1].0, w[0].0),
                    ));
                }
            }
            if !c.points.iter().all(|p| p.0.is_finite() && p.1.is_finite()) {
                return Err(invalid(
                    format!("curve {} points", c.id),
                    "finite",
                    "a non-finite value",
                ));
            }
        }
        for s in &self.node_sets {
            for &n in &s.nodes {
                check_index(|| format!("node set {} node", s.id), n, nn)?;
            }
        }
        for s in &self.part_sets {
            for &p in &s.parts {
                check_index(|| format!("part set {} part", s.id), p, self.parts.len())?;
            }
        }
        let check_target = |what: &str, t: NodeTarget| match t {
            NodeTarget::Node(n) => check_index(|| format!("{what} node"), n, nn),
            NodeTarget::Set(s) => {
                check_index(|| format!("{what} node set"), s, self.node_sets.len())
            }
        };
        for (k, s) in self.spcs.iter().enumerate() {
            check_target(&format!("SPC #{}", k + 1), s.target)?;
        }
        for (k, v) in self.initial_velocities.iter().enumerate() {
            let what = || format!("initial velocity #{}", k + 1);
            match v.target {
                VelocityTarget::AllNodes => {}
                VelocityTarget::NodeSet(s) => check_index(what, s, self.node_sets.len())?,
                VelocityTarget::Part(p) => check_index(what, p, self.parts.len())?,
                VelocityTarget::PartSet(s) => check_index(what, s, self.part_sets.len())?,
            }
            if !v
                .v
                .iter()
                .chain(&v.omega)
                .chain(&v.centre)
                .all(|c| c.is_finite())
            {
                return Err(invalid(what(), "finite components", "a non-finite value"));
            }
        }
        for (k, l) in self.nodal_loads.iter().enumerate() {
            let what = format!("nodal load #{}", k + 1);
            check_target(&what, l.target)?;
            check_index(|| format!("{what} curve"), l.curve, self.curves.len())?;
            check_index(|| format!("{what} dof"), l.dof, 6)?;
        }
        for (k, r) in self.rigid_motions.iter().enumerate() {
            let what = format!("prescribed rigid motion #{}", k + 1);
            check_index(|| format!("{what} part"), r.part, self.parts.len())?;
            if !self.parts[r.part].is_rigid(&self.materials) {
                return Err(invalid(
                    format!("{what} part {}", self.parts[r.part].id),
                    "a rigid part (*MAT_RIGID)",
                    "a deformable part",
                ));
            }
            check_index(|| format!("{what} curve"), r.curve, self.curves.len())?;
            check_index(|| format!("{what} dof"), r.dof, 6)?;
            if !(r.death > r.birth) {
                return Err(invalid(format!("{what} DEATH"), "> BIRTH", r.death));
            }
        }
        for ci in &self.contacts {
            ci.validate(self.parts.len(), nn)?;
        }
        for w in &self.rigid_walls {
            if let Some(&n) = w.nodes.iter().find(|&&n| n >= nn) {
                return Err(invalid(
                    format!("rigid wall {} node", w.id),
                    &format!("an index < {nn}"),
                    n,
                ));
            }
        }
        let c = &self.control;
        if !(c.termination_time >= 0.0 && c.termination_time.is_finite()) {
            return Err(invalid(
                "*CONTROL_TERMINATION ENDTIM".into(),
                ">= 0",
                c.termination_time,
            ));
        }
        if !(c.dt_scale > 0.0 && c.dt_scale <= 1.0) {
            return Err(invalid(
                "*CONTROL_TIMESTEP TSSFAC".into(),
                "in (0, 1]",
                c.dt_scale,
            ));
        }
        if let Some(dt) = c.mass_scaling_dt
            && !(dt > 0.0 && dt.is_finite())
        {
            return Err(invalid("*CONTROL_TIMESTEP DT2MS".into(), "> 0", dt));
        }
        check_hourglass("*CONTROL_HOURGLASS QH", c.hourglass)?;
        for (what, v) in [
            ("energy interval", c.energy_interval),
            ("frame interval", c.frame_interval),
            ("rigid force window", c.rigid_force_window),
        ] {
            if let Some(v) = v
                && !(v > 0.0 && v.is_finite())
            {
                return Err(invalid(format!("control {what}"), "> 0", v));
            }
        }
        Ok(())
    }

    fn check_material(&self, m: &Material) -> Result<(), StructuralError> {
        let (rho, young, nu) = m.elastic_constants();
        let name = |f: &str| format!("material {} {f}", m.id);
        if !(rho > 0.0 && rho.is_finite()) {
            return Err(invalid(name("RO"), "> 0", rho));
        }
        if !(young > 0.0 && young.is_finite()) {
            return Err(invalid(name("E"), "> 0", young));
        }
        if !(nu > -1.0 && nu < 0.5) {
            return Err(invalid(name("PR"), "in (-1, 0.5)", nu));
        }
        match m.law {
            MaterialLaw::PowerLaw { k, n, sigy, .. } => {
                if !(k > 0.0 && k.is_finite()) {
                    return Err(invalid(name("K"), "> 0", k));
                }
                if !(n > 0.0 && n < 1.0) {
                    return Err(invalid(name("N"), "in (0, 1)", n));
                }
                if !(sigy >= 0.0 && sigy < k) {
                    return Err(invalid(name("SIGY"), "in [0, K)", sigy));
                }
            }
            MaterialLaw::PiecewiseLinear {
                sigy, etan, curve, ..
            } => match curve {
                Some(c) => {
                    check_index(|| name("LCSS"), c, self.curves.len())?;
                    let pts = &self.curves[c].points;
                    if !(pts[0].0 == 0.0 && pts[0].1 > 0.0) {
                        return Err(invalid(
                            name("LCSS curve"),
                            "a first point at eps_p = 0 with yield stress > 0",
                            format!("{:?}", pts[0]),
                        ));
                    }
                    if pts.windows(2).any(|w| w[1].1 < w[0].1) {
                        return Err(invalid(
                            name("LCSS curve"),
                            "non-decreasing yield stress",
                            "a softening segment",
                        ));
                    }
                }
                None => {
                    if !(sigy > 0.0) {
                        return Err(invalid(name("SIGY"), "> 0", sigy));
                    }
                    if !(etan >= 0.0 && etan < young) {
                        return Err(invalid(name("ETAN"), "in [0, E)", etan));
                    }
                }
            },
            MaterialLaw::Elastic { .. } | MaterialLaw::Rigid { .. } => {}
        }
        if let Some(e) = m.erosion {
            if !(e.failure_strain > 0.0) {
                return Err(invalid(name("failure strain"), "> 0", e.failure_strain));
            }
            if e.numfip == 0 {
                return Err(invalid(name("NUMFIP"), ">= 1", e.numfip));
            }
        }
        Ok(())
    }
}

fn check_hourglass(what: &str, h: Hourglass) -> Result<(), StructuralError> {
    if h.coefficient >= 0.0 && h.coefficient <= 0.5 {
        Ok(())
    } else {
        Err(invalid(what.to_string(), "in [0, 0.5]", h.coefficient))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plate_model() -> Model {
        let (mesh, _) = Mesh::plate(1.0, 0.5, 4, 2, 0);
        Model {
            title: "plate".into(),
            mesh,
            parts: vec![Part {
                id: 1,
                name: "plate".into(),
                section: ShellSection::new(1, 0.01),
                material: 0,
                hourglass: None,
                rigid_inertia: None,
            }],
            materials: vec![Material {
                id: 1,
                law: MaterialLaw::PowerLaw {
                    rho: 7850.0,
                    young: 2.1e11,
                    nu: 0.3,
                    k: 7.0e8,
                    n: 0.2,
                    sigy: 0.0,
                },
                erosion: Some(Erosion {
                    failure_strain: 0.3,
                    numfip: 1,
                }),
            }],
            control: Control {
                termination_time: 1e-3,
                ..Control::default()
            },
            ..Model::default()
        }
    }

    #[test]
    fn a_plate_validates() {
        let m = plate_model();
        assert_eq!(m.mesh.shells.len(), 8);
        assert_eq!(m.mesh.n_nodes(), 15);
        m.validate().unwrap();
    }

    #[test]
    fn errors_name_the_entity_and_the_range() {
        let mut m = plate_model();
        m.parts[0].section.thickness = -1.0;
        let e = m.validate().unwrap_err().to_string();
        assert!(
            e.contains("part 1 section 1 thickness T1") && e.contains("> 0"),
            "{e}"
        );

        let mut m = plate_model();
        m.materials[0].law = MaterialLaw::PowerLaw {
            rho: 7850.0,
            young: 2.1e11,
            nu: 0.3,
            k: 7.0e8,
            n: 1.5,
            sigy: 0.0,
        };
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("material 1 N") && e.contains("(0, 1)"), "{e}");

        let mut m = plate_model();
        m.mesh.shells[3].nodes[1] = 99;
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("shell 4 node") && e.contains("< 15"), "{e}");

        let mut m = plate_model();
        m.rigid_motions.push(RigidMotion {
            part: 0,
            dof: 0,
            kind: MotionKind::Velocity,
            curve: 0,
            scale: 1.0,
            birth: 0.0,
            death: f64::INFINITY,
        });
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("a rigid part"), "{e}");
    }

    #[test]
    fn curves_interpolate_and_hold_their_ends() {
        let c = Curve {
            id: 1,
            points: vec![(0.0, 0.0), (1.0, 2.0), (3.0, 2.0)],
        };
        assert_eq!(c.eval(-1.0), 0.0);
        assert_eq!(c.eval(0.25), 0.5);
        assert_eq!(c.eval(2.0), 2.0);
        assert_eq!(c.eval(9.0), 2.0);
    }
}
