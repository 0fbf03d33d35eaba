//! The names a claim may use: every symbol of the paper and every derived quantity the
//! checker knows how to compute, grouped into families (vectors and matrices).
//!
//! A *quantity* is one scalar (`M14`, `th3`, `C2`); a *family* is a named vector or matrix of
//! quantities (`M` is 5×5 of `M11`..`M55`, `foot` is 2×1 of `foot_x`, `foot_y`). Families
//! give matrix expressions their operands and give residuals their scale: an entry's error
//! is measured against the magnitude of the whole object it belongs to (see
//! [`crate::check`]). Every scalar not in a vector or matrix is its own 1×1 family.

use std::collections::HashMap;
use std::sync::OnceLock;

/// A named vector or matrix of quantities, stored row by row.
#[derive(Clone, Debug)]
pub struct Family {
    /// The family's name (`M`, `hcoef`, `eq4_A`, `t`, ...).
    pub name: String,
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// Index of the first member; members are contiguous, row-major.
    pub offset: usize,
}

impl Family {
    /// Index of entry `(r, c)` (0-based) in the quantity table.
    pub fn at(&self, r: usize, c: usize) -> usize {
        self.offset + r * self.cols + c
    }
    /// Number of entries.
    pub fn len(&self) -> usize {
        self.rows * self.cols
    }
    /// Whether the family has no entries (never true for a registered family).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Whether a quantity is a free input (parameter, state, time) or derived from the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Robot or gait parameter, state, time, or π: set by the sampled point.
    Input,
    /// Computed by the model or gait crates (the truth), or by a printed claim.
    Derived,
}

/// The table of all quantities and families of one vocabulary: the five-link paper's
/// ([`Registry::five_link`]) or a robot file's ([`crate::robot::vocabulary`]).
#[derive(Clone, Debug)]
pub struct Registry {
    names: Vec<String>,
    kinds: Vec<Kind>,
    family_of: Vec<usize>,
    index: HashMap<String, usize>,
    families: Vec<Family>,
    family_index: HashMap<String, usize>,
    /// The coordinates, in order (quantity indices).
    coordinates: Vec<usize>,
    /// Their velocities, in the same order.
    velocities: Vec<usize>,
    /// The family of ∂G_i/∂q_j (`dG_dth` for the five-link, `dG_dq` for a robot file).
    gravity_jacobian: Option<String>,
}

fn vec_names(prefix: &str, suffix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}{i}{suffix}")).collect()
}

fn mat_names(n: usize, m: usize, f: impl Fn(usize, usize) -> String) -> Vec<String> {
    let mut v = Vec::with_capacity(n * m);
    for i in 1..=n {
        for j in 1..=m {
            v.push(f(i, j));
        }
    }
    v
}

impl Registry {
    /// An empty registry (quantities are added with [`Registry::add`]).
    pub(crate) fn empty() -> Registry {
        Registry {
            names: Vec::new(),
            kinds: Vec::new(),
            family_of: Vec::new(),
            index: HashMap::new(),
            families: Vec::new(),
            family_index: HashMap::new(),
            coordinates: Vec::new(),
            velocities: Vec::new(),
            gravity_jacobian: None,
        }
    }

    fn build() -> Registry {
        let mut r = Registry::empty();
        use Kind::{Derived, Input};
        // Inputs.
        r.add("mass", 5, 1, vec_names("m", "", 5), Input);
        r.add("length", 5, 1, vec_names("l", "", 5), Input);
        r.add("com", 5, 1, vec_names("k", "", 5), Input);
        r.add("inertia", 5, 1, vec_names("I", "", 5), Input);
        for s in ["g", "t", "T", "alpha", "t0", "tf", "th10", "th1f", "pi"] {
            r.add(s, 1, 1, vec![s.to_string()], Input);
        }
        r.add("th", 5, 1, vec_names("th", "", 5), Input);
        r.add("dth", 5, 1, vec_names("dth", "", 5), Input);
        r.add("kp", 5, 1, vec_names("kp", "", 5), Input);
        r.add("kv", 5, 1, vec_names("kv", "", 5), Input);
        // Derived: the model (3), (1), (2).
        r.add(
            "M",
            5,
            5,
            mat_names(5, 5, |i, j| format!("M{i}{j}")),
            Derived,
        );
        r.add(
            "hcoef",
            5,
            5,
            mat_names(5, 5, |i, j| format!("h{i}{j}")),
            Derived,
        );
        r.add("H", 5, 1, vec_names("H_", "", 5), Derived);
        r.add("G", 5, 1, vec_names("G", "", 5), Derived);
        r.add(
            "dG_dth",
            5,
            5,
            mat_names(5, 5, |i, j| format!("dG{i}_dth{j}")),
            Derived,
        );
        r.add(
            "D",
            5,
            5,
            mat_names(5, 5, |i, j| format!("D{i}{j}")),
            Derived,
        );
        r.add(
            "foot",
            2,
            1,
            vec!["foot_x".into(), "foot_y".into()],
            Derived,
        );
        r.add(
            "J",
            2,
            5,
            mat_names(2, 5, |i, j| format!("J{i}{j}")),
            Derived,
        );
        // Derived: the gait (6)-(15).
        r.add("thd", 5, 1, vec_names("th", "d", 5), Derived);
        r.add("dthd", 5, 1, vec_names("dth", "d", 5), Derived);
        r.add("ddthd", 5, 1, vec_names("ddth", "d", 5), Derived);
        for s in [
            "U1eq",
            "M1",
            "H1",
            "K",
            "M2",
            "F",
            "f_gravity",
            "f_inertia",
            "Omega",
            "h_t",
            "s_t",
            "C1",
            "C2",
            "C3",
            "r1",
            "r2",
            "theta1",
        ] {
            r.add(s, 1, 1, vec![s.to_string()], Derived);
        }
        r.add("theta_eq", 5, 1, vec_names("theta_eq", "", 5), Derived);
        r.add(
            "eq4_A",
            10,
            10,
            mat_names(10, 10, |i, j| format!("A_{i}_{j}")),
            Derived,
        );
        r.add(
            "eq4_B",
            10,
            5,
            mat_names(10, 5, |i, j| format!("B_{i}_{j}")),
            Derived,
        );
        r.add("U_lin", 5, 1, vec_names("U_lin", "", 5), Derived);
        r.add("U_full", 5, 1, vec_names("U_full", "", 5), Derived);
        r.add("u_ct", 5, 1, vec_names("u_ct", "", 5), Derived);
        r.add("ddth_cl17", 5, 1, vec_names("ddth_cl17_", "", 5), Derived);
        r.set_state("th", "dth", "dG_dth");
        r
    }

    /// Declares the coordinate and velocity families and the family of ∂G/∂q (all added
    /// before).
    pub(crate) fn set_state(
        &mut self,
        coordinates: &str,
        velocities: &str,
        gravity_jacobian: &str,
    ) {
        let members = |r: &Registry, f: &str| {
            r.family(f)
                .map_or(Vec::new(), |f| (f.offset..f.offset + f.len()).collect())
        };
        self.coordinates = members(self, coordinates);
        self.velocities = members(self, velocities);
        self.gravity_jacobian = Some(gravity_jacobian.to_string());
    }

    /// Adds a family of quantities (members row-major). The caller makes every name unique.
    pub(crate) fn add(
        &mut self,
        family: &str,
        rows: usize,
        cols: usize,
        members: Vec<String>,
        kind: Kind,
    ) {
        debug_assert_eq!(members.len(), rows * cols);
        let fid = self.families.len();
        let offset = self.names.len();
        for m in members {
            self.index.insert(m.clone(), self.names.len());
            self.names.push(m);
            self.kinds.push(kind);
            self.family_of.push(fid);
        }
        self.family_index.insert(family.to_string(), fid);
        self.families.push(Family {
            name: family.to_string(),
            rows,
            cols,
            offset,
        });
    }

    /// The registry of the paper's five-link biped (built on first use): the vocabulary of
    /// `derivations/arous-boubaker-2014`.
    pub fn five_link() -> &'static Registry {
        static R: OnceLock<Registry> = OnceLock::new();
        R.get_or_init(Registry::build)
    }

    /// The five-link registry, [`Registry::five_link`] (the name its callers have used since
    /// there was one registry).
    pub fn get() -> &'static Registry {
        Registry::five_link()
    }

    /// The registry of a robot file's symbols ([`crate::robot::vocabulary`] lists them).
    pub fn for_robot(
        spec: &model::spec::RobotSpec,
    ) -> Result<Registry, crate::robot::VocabularyError> {
        Ok(crate::robot::vocabulary::build(spec)?.registry)
    }

    /// Whether `name` is already a quantity or a family.
    pub fn contains(&self, name: &str) -> bool {
        self.index.contains_key(name) || self.family_index.contains_key(name)
    }

    /// The coordinates' quantities, in order (`th1`..`th5`; a robot file's, in file order).
    pub fn coordinates(&self) -> &[usize] {
        &self.coordinates
    }

    /// The velocities' quantities, in the coordinates' order.
    pub fn velocities(&self) -> &[usize] {
        &self.velocities
    }

    /// The number of coordinates: the size of the matrix language's `I` and `Z`.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// The families G (n × 1) and ∂G/∂q (n × n), when the registry has both.
    pub fn gravity_families(&self) -> Option<(&Family, &Family)> {
        let g = self.family("G")?;
        let dg = self.family(self.gravity_jacobian.as_deref()?)?;
        Some((g, dg))
    }

    /// Number of quantities.
    pub fn len(&self) -> usize {
        self.names.len()
    }
    /// Whether the registry is empty (never).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
    /// Index of a quantity by name.
    pub fn quantity(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }
    /// A family by name.
    pub fn family(&self, name: &str) -> Option<&Family> {
        self.family_index.get(name).map(|&i| &self.families[i])
    }
    /// Name of quantity `q`.
    pub fn name(&self, q: usize) -> &str {
        &self.names[q]
    }
    /// Kind of quantity `q`.
    pub fn kind(&self, q: usize) -> Kind {
        self.kinds[q]
    }
    /// The family quantity `q` belongs to.
    pub fn family_of(&self, q: usize) -> &Family {
        &self.families[self.family_of[q]]
    }
    /// All families.
    pub fn families(&self) -> &[Family] {
        &self.families
    }
}

/// Offsets of frequently used families, resolved once (for filling truth tables fast).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slots {
    pub mass: usize,
    pub length: usize,
    pub com: usize,
    pub inertia: usize,
    pub th: usize,
    pub dth: usize,
    pub kp: usize,
    pub kv: usize,
    pub m: usize,
    pub hcoef: usize,
    pub h: usize,
    pub g_vec: usize,
    pub dg: usize,
    pub d: usize,
    pub foot: usize,
    pub j: usize,
    pub thd: usize,
    pub dthd: usize,
    pub ddthd: usize,
    pub theta_eq: usize,
    pub a: usize,
    pub b: usize,
    pub u_lin: usize,
    pub u_full: usize,
    pub u_ct: usize,
}

impl Slots {
    pub(crate) fn get() -> Slots {
        let r = Registry::get();
        let f = |n: &str| r.family(n).map(|f| f.offset).unwrap_or(usize::MAX);
        Slots {
            mass: f("mass"),
            length: f("length"),
            com: f("com"),
            inertia: f("inertia"),
            th: f("th"),
            dth: f("dth"),
            kp: f("kp"),
            kv: f("kv"),
            m: f("M"),
            hcoef: f("hcoef"),
            h: f("H"),
            g_vec: f("G"),
            dg: f("dG_dth"),
            d: f("D"),
            foot: f("foot"),
            j: f("J"),
            thd: f("thd"),
            dthd: f("dthd"),
            ddthd: f("ddthd"),
            theta_eq: f("theta_eq"),
            a: f("eq4_A"),
            b: f("eq4_B"),
            u_lin: f("U_lin"),
            u_full: f("U_full"),
            u_ct: f("u_ct"),
        }
    }
}

/// Index of a scalar input or derived quantity that must exist (names fixed in this file).
pub(crate) fn q(name: &str) -> usize {
    Registry::get().quantity(name).unwrap_or(usize::MAX)
}
