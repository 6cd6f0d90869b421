//! The drillstring mesh: elements from the section table along the well path, global
//! coordinate layout and the sparse pattern of the iteration matrix (docs/physics.md, "Equations
//! of motion and the driven top").
//!
//! Global coordinates are node-major, 7 per node (r, θ, r'), node 0 at the top. The top node is
//! driven by the top drive and clamped in direction; its slope is stored in the top path frame as
//! (μ1, μ2, λ) with r' = μ1 N1 + μ2 N2 + λ T, so that the clamp prescribes μ1 = μ2 = 0 while the
//! stretch λ stays free (a clamp fixes the direction of r', not its length). The prescribed
//! coordinates are the first [`FIRST_FREE`]: r, θ, μ1, μ2 of the top node.

#![deny(missing_docs)]

use crate::Error;
use crate::beam::{
    ELEMENT_DOFS, Element, ElementMatrix, ElementVector, GaussFrame, NODE_DOFS, SectionProps,
};
use crate::motor::Motor;
use crate::solver::SparsePattern;
use crate::well::WellPath;

/// One entry of the string table, top to bit (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct SectionSpec {
    /// A label.
    pub name: String,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m); 0 for a solid part.
    pub id: f64,
    /// Length (m).
    pub length: f64,
    /// Mass per length (kg/m); derived from od, id and the density when absent.
    pub mass_per_length: Option<f64>,
    /// Polar mass moment of inertia per length (kg·m); derived when absent.
    pub inertia_per_length: Option<f64>,
    /// A mud motor's data if the section is one: the last section, or the one above the bit's.
    pub motor: Option<Motor>,
}

/// The pipe material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio ν.
    pub poisson_ratio: f64,
    /// Density (kg/m³), for the mass and inertia of sections that do not give theirs.
    pub density: f64,
}

impl Default for Material {
    /// Steel as in the paper: E = 210 GPa, ν = 0.3.
    fn default() -> Self {
        Material {
            youngs_modulus: 210e9,
            poisson_ratio: 0.3,
            density: 7850.0,
        }
    }
}

/// How long the elements are (docs/physics.md, "The mesh"; the scenario key `mesh`).
///
/// A chain of elements (twist linear in each, consistent mass) passes torsional waves only up
/// to its cut-off f_c = √3 c/(π L_e); above it a wave cannot travel, and what the bottom-hole
/// assembly excites there stays trapped at the bit (docs/convergence.md). So every element is
/// at most √3 c/(π f) long, f = `max_frequency`, c the slower of its section's torsional
/// √(GJ/I_ρ) and axial √(EA/m) wave speeds. With `return_decay` N > 0 the elements may grow
/// with the distance d from the bit, to 2√3 √(c β_k d / N): every wave the grading's cut-off
/// reflects there loses N e-folds to the stiffness-proportional damping β_k on its way down and
/// back, 2d β_k ω²/(2c) ≥ N (an option: it changes whirl, docs/convergence.md). No element is
/// longer than `max_element_length`; `max_frequency` = 0 gives equal elements of at most
/// `max_element_length` in each section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshRule {
    /// Longest element (m).
    pub max_element_length: f64,
    /// The elements' torsional cut-off (Hz); 0: no frequency rule.
    pub max_frequency: f64,
    /// N: the e-folds a wave reflected by the grading loses before it is back at the bit (1);
    /// 0: no grading.
    pub return_decay: f64,
    /// β_k (s): the stiffness-proportional damping that attenuates the waves.
    pub damping: f64,
}

impl MeshRule {
    /// Equal elements of at most `max_element_length` per section, no frequency rule.
    pub fn uniform(max_element_length: f64) -> Self {
        MeshRule {
            max_element_length,
            max_frequency: 0.0,
            return_decay: 0.0,
            damping: 0.0,
        }
    }

    /// Refuses a rule that cannot mesh: each value finite and at least its bound (the element
    /// length above it).
    fn check(&self) -> Result<(), Error> {
        let limits = [
            ("max_element_length", self.max_element_length, 0.0, false),
            ("max_frequency", self.max_frequency, 0.0, true),
            ("return_decay", self.return_decay, 0.0, true),
            ("damping", self.damping, 0.0, true),
        ];
        for (key, v, lo, closed) in limits {
            let ok = v.is_finite() && (v > lo || (closed && v == lo));
            if !ok {
                let need = if closed { ">=" } else { ">" };
                return Err(Error::Mesh(format!(
                    "mesh: {key} must be {need} {lo}, got {v}"
                )));
            }
        }
        Ok(())
    }

    /// The longest element the rule allows in a section whose lower end is `d` above the bit
    /// (m): √3 c/(π f), with grading at least 2√3 √(c β_k d / N), at most `max_element_length`.
    pub fn allowed_length(&self, p: &SectionProps, d: f64) -> f64 {
        if self.max_frequency == 0.0 {
            return self.max_element_length;
        }
        let c = (p.gj / p.polar_inertia).sqrt().min((p.ea / p.mass).sqrt());
        let carrying = 3f64.sqrt() * c / (std::f64::consts::PI * self.max_frequency);
        let graded = if self.return_decay > 0.0 {
            2.0 * 3f64.sqrt() * (c * self.damping * d / self.return_decay).sqrt()
        } else {
            0.0
        };
        carrying.max(graded).min(self.max_element_length)
    }

    /// The element lengths of each section, top to bit. Without a frequency rule, equal
    /// elements per section; with one, laid from the bit upwards, each the longest the rule
    /// allows at its lower end, a section's last two sharing what remains so that none is a
    /// sliver. More than [`MAX_ELEMENTS`] elements, or storage the machine cannot give, is an
    /// error.
    pub fn element_lengths(
        &self,
        sections: &[SectionSpec],
        props: &[SectionProps],
    ) -> Result<Vec<Vec<f64>>, Error> {
        let mut counts = vec![0usize; sections.len()];
        let mut total = 0;
        self.lay(sections, props, |k, _| {
            counts[k] += 1;
            total += 1;
            total <= MAX_ELEMENTS
        });
        if total > MAX_ELEMENTS {
            return Err(Error::Memory(format!(
                "mesh: more than {MAX_ELEMENTS} elements (the matrix positions are 32-bit)"
            )));
        }
        let mut out = Vec::new();
        for &n in &counts {
            let mut les = Vec::new();
            reserve(&mut les, n, "the element lengths")?;
            out.push(les);
        }
        self.lay(sections, props, |k, le| {
            out[k].push(le);
            true
        });
        out.iter_mut().for_each(|les| les.reverse());
        Ok(out)
    }

    /// The number of elements the rule lays, counted up to `cap + 1` (a size budget's check
    /// needs no more, and a rule with absurdly short elements is not laid out in full).
    pub fn element_count(
        &self,
        sections: &[SectionSpec],
        props: &[SectionProps],
        cap: usize,
    ) -> usize {
        let mut count = 0;
        self.lay(sections, props, |_, _| {
            count += 1;
            count <= cap
        });
        count
    }

    /// Lays the elements section by section from the bit upwards, calling `emit(section,
    /// length)` for each until it returns false.
    fn lay(
        &self,
        sections: &[SectionSpec],
        props: &[SectionProps],
        mut emit: impl FnMut(usize, f64) -> bool,
    ) {
        let mut d = 0.0;
        for k in (0..sections.len()).rev() {
            let length = sections[k].length;
            if self.max_frequency == 0.0 {
                let n = (length / self.max_element_length - 1e-9).ceil().max(1.0);
                for _ in 0..n as u64 {
                    if !emit(k, length / n) {
                        return;
                    }
                }
                continue;
            }
            let mut remaining = length;
            while remaining > 1e-9 * length {
                let allowed = self.allowed_length(&props[k], d);
                let le = if remaining <= allowed * (1.0 + 1e-9) {
                    remaining
                } else if remaining < 2.0 * allowed {
                    remaining / 2.0
                } else {
                    allowed
                };
                if !emit(k, le) {
                    return;
                }
                remaining -= le;
                d += le;
            }
        }
    }
}

/// Reserves room for `n` more items in `v`, or says which buffer could not be had.
pub fn reserve<T>(v: &mut Vec<T>, n: usize, what: &str) -> Result<(), Error> {
    v.try_reserve_exact(n).map_err(|_| {
        Error::Memory(format!(
            "{what}: {n} items of {} bytes could not be allocated",
            std::mem::size_of::<T>()
        ))
    })
}

/// The most elements a mesh may have: the element matrices' value positions are 32-bit.
pub const MAX_ELEMENTS: usize = (u32::MAX as usize) / (4 * ELEMENT_DOFS * ELEMENT_DOFS);

/// Number of prescribed coordinates (the top node's r, θ, μ1, μ2).
pub const FIRST_FREE: usize = 6;

/// Entry marking a prescribed row or column in [`DrillString`]'s element-to-matrix map.
const PRESCRIBED: u32 = u32::MAX;

/// The meshed string.
#[derive(Clone, Debug)]
pub struct DrillString {
    /// The elements, top to bit.
    pub elements: Vec<Element>,
    /// Reference measured depth of each node (top first).
    pub node_md: Vec<f64>,
    /// Index into the section table of each element.
    pub element_section: Vec<usize>,
    /// The section table the string was meshed from.
    pub sections: Vec<SectionSpec>,
    /// Columns N1, N2, T of the top path frame: the top slope is this times (μ1, μ2, λ).
    top_basis: nalgebra::Matrix3<f64>,
    pattern: SparsePattern,
    /// For each element, the value position of each (row, col) of its 14×14 matrix.
    positions: Vec<[u32; ELEMENT_DOFS * ELEMENT_DOFS]>,
}

/// The cross-section properties of each part of the string table.
pub fn section_props(sections: &[SectionSpec], material: &Material) -> Vec<SectionProps> {
    sections
        .iter()
        .map(|s| {
            SectionProps::tube(
                s.od,
                s.id,
                material.youngs_modulus,
                material.poisson_ratio,
                material.density,
                s.mass_per_length,
                s.inertia_per_length,
            )
        })
        .collect()
}

impl DrillString {
    /// Meshes the string so that its last node is the bit at `bit_md`, with element lengths
    /// from `rule` (docs/physics.md, "The mesh") and element breaks at every section boundary.
    pub fn mesh(
        sections: &[SectionSpec],
        material: &Material,
        path: &WellPath,
        bit_md: f64,
        rule: &MeshRule,
    ) -> Result<Self, Error> {
        if sections.is_empty() {
            return Err(Error::Mesh("string: at least one section is needed".into()));
        }
        rule.check()?;
        let props = section_props(sections, material);
        let lengths = rule.element_lengths(sections, &props)?;
        let n_el: usize = lengths.iter().map(Vec::len).sum();
        let total: f64 = sections.iter().map(|s| s.length).sum();
        let mut md = bit_md - total;
        let mut node_md = Vec::new();
        let mut elements = Vec::new();
        let mut element_section = Vec::new();
        reserve(&mut node_md, n_el + 1, "the nodes")?;
        reserve(&mut elements, n_el, "the elements")?;
        reserve(&mut element_section, n_el, "the elements' sections")?;
        node_md.push(md);
        for (k, les) in lengths.iter().enumerate() {
            for &le in les {
                let md0 = md;
                elements.push(Element::new(le, props[k], |x| {
                    GaussFrame::from_path(&path.at(md0 + x))
                }));
                element_section.push(k);
                md += le;
                node_md.push(md);
            }
        }
        // The sum of the lengths may miss the bit by rounding; the bit is where it was asked.
        if let Some(last) = node_md.last_mut() {
            *last = bit_md;
        }
        let motors: Vec<usize> = (0..sections.len())
            .filter(|&k| sections[k].motor.is_some())
            .collect();
        if let Some(&k) = motors.iter().find(|&&k| k + 2 < sections.len()) {
            return Err(Error::Mesh(format!(
                "string[{k}].motor: a mud motor must be directly above the bit (the last \
                 section or the one above it)"
            )));
        }
        if motors.len() > 1 {
            return Err(Error::Mesh("string: one mud motor at most".into()));
        }
        let rotor = !motors.is_empty();
        let (pattern, positions) = chain_pattern(elements.len(), rotor)?;
        let top = path.at(node_md[0]);
        Ok(DrillString {
            top_basis: nalgebra::Matrix3::from_columns(&[top.normal1, top.normal2, top.tangent]),
            elements,
            node_md,
            element_section,
            sections: sections.to_vec(),
            pattern,
            positions,
        })
    }

    /// Number of nodes (elements + 1).
    pub fn nodes(&self) -> usize {
        self.node_md.len()
    }

    /// Number of global coordinates: the nodes', then the motor's rotor angle if there is one.
    pub fn dofs(&self) -> usize {
        NODE_DOFS * self.nodes() + usize::from(self.motor().is_some())
    }

    /// The mud motor above the bit and the index of its rotor's angle relative to the housing
    /// (docs/physics.md, "The mud motor"), if the last section or the one above it (the bit's)
    /// is a motor.
    pub fn motor(&self) -> Option<(usize, Motor)> {
        let motor = self.sections.iter().rev().take(2).find_map(|s| s.motor)?;
        Some((NODE_DOFS * self.nodes(), motor))
    }

    /// Pattern of the iteration matrix over the free coordinates.
    pub fn pattern(&self) -> &SparsePattern {
        &self.pattern
    }

    /// The stress-free reference: nodes on the path, slopes along its tangent, no rotation.
    pub fn reference_coordinates(&self, path: &WellPath) -> Vec<f64> {
        let mut q = vec![0.0; self.dofs()];
        for (i, &md) in self.node_md.iter().enumerate() {
            let p = path.at(md);
            let node = &mut q[NODE_DOFS * i..NODE_DOFS * (i + 1)];
            node[0..3].copy_from_slice(p.position.as_slice());
            node[4..7].copy_from_slice(p.tangent.as_slice());
        }
        q[4..7].copy_from_slice(&[0.0, 0.0, 1.0]);
        q
    }

    /// The 14 coordinates of element e from a global vector.
    #[inline]
    pub fn gather(&self, e: usize, x: &[f64]) -> ElementVector {
        let mut out = [0.0; ELEMENT_DOFS];
        out.copy_from_slice(&x[NODE_DOFS * e..NODE_DOFS * e + ELEMENT_DOFS]);
        if e == 0 {
            let slope = self.top_basis * nalgebra::Vector3::new(out[4], out[5], out[6]);
            out[4..7].copy_from_slice(slope.as_slice());
        }
        out
    }

    /// Adds an element vector (forces conjugate to its coordinates) into a global one.
    #[inline]
    pub fn scatter(&self, e: usize, f: &ElementVector, out: &mut [f64]) {
        let mut f = *f;
        if e == 0 {
            let local = self.top_basis.transpose() * nalgebra::Vector3::new(f[4], f[5], f[6]);
            f[4..7].copy_from_slice(local.as_slice());
        }
        for (o, v) in out[NODE_DOFS * e..NODE_DOFS * e + ELEMENT_DOFS]
            .iter_mut()
            .zip(f)
        {
            *o += v;
        }
    }

    /// Adds the free part of an element matrix into the iteration-matrix values.
    #[inline]
    pub fn scatter_matrix(&self, e: usize, k: &ElementMatrix, values: &mut [f64]) {
        let mut k = *k;
        if e == 0 {
            let mut t = ElementMatrix::identity();
            t.fixed_view_mut::<3, 3>(4, 4).copy_from(&self.top_basis);
            k = t.transpose() * k * t;
        }
        let pos = &self.positions[e];
        for j in 0..ELEMENT_DOFS {
            for i in 0..ELEMENT_DOFS {
                let p = pos[j * ELEMENT_DOFS + i];
                if p != PRESCRIBED {
                    values[p as usize] += k[(i, j)];
                }
            }
        }
    }

    /// Total length (m) and mass (kg) of the string.
    pub fn length_and_mass(&self) -> (f64, f64) {
        self.elements
            .iter()
            .map(|e| (e.le, e.le * e.props.mass))
            .fold((0.0, 0.0), |(l, m), (a, b)| (l + a, m + b))
    }
}

/// A chain's sparse pattern and each element's map from its 14×14 entries to value positions.
type ChainPattern = (SparsePattern, Vec<[u32; ELEMENT_DOFS * ELEMENT_DOFS]>);

/// Pattern of a chain of `n_el` elements over the free coordinates (global index minus
/// [`FIRST_FREE`]), with a motor's rotor angle after the nodes (coupled to the bit node) if
/// `rotor`, and each element's map from its 14×14 entries to value positions.
fn chain_pattern(n_el: usize, rotor: bool) -> Result<ChainPattern, Error> {
    let nodes = NODE_DOFS * (n_el + 1);
    let n = nodes + usize::from(rotor) - FIRST_FREE;
    let mut columns = Vec::new();
    reserve(&mut columns, n, "the matrix columns")?;
    columns.resize(n, Vec::new());
    let mut couple = |first: usize, end: usize| {
        let free: Vec<usize> = (first..end)
            .filter_map(|g| g.checked_sub(FIRST_FREE))
            .collect();
        for &c in &free {
            columns[c].extend_from_slice(&free);
        }
    };
    for e in 0..n_el {
        couple(NODE_DOFS * e, NODE_DOFS * e + ELEMENT_DOFS);
    }
    if rotor {
        // The bit's load couples the rotor angle to the bit node's position and rotation.
        couple(nodes - NODE_DOFS, nodes + 1);
    }
    let mut col_ptr = Vec::new();
    reserve(&mut col_ptr, n + 1, "the matrix columns")?;
    col_ptr.push(0);
    let mut row_idx = Vec::new();
    reserve(
        &mut row_idx,
        n * (ELEMENT_DOFS + NODE_DOFS),
        "the matrix pattern",
    )?;
    for mut rows in columns {
        rows.sort_unstable();
        rows.dedup();
        row_idx.extend(rows);
        col_ptr.push(row_idx.len());
    }
    let pattern = SparsePattern {
        n,
        col_ptr,
        row_idx,
    };
    let mut positions = Vec::new();
    reserve(&mut positions, n_el, "the element matrices' positions")?;
    positions.extend((0..n_el).map(|e| {
        let mut pos = [PRESCRIBED; ELEMENT_DOFS * ELEMENT_DOFS];
        for j in 0..ELEMENT_DOFS {
            for i in 0..ELEMENT_DOFS {
                let free = |l: usize| (NODE_DOFS * e + l).checked_sub(FIRST_FREE);
                if let (Some(r), Some(c)) = (free(i), free(j)) {
                    let p = pattern.position(r, c).expect("element entry in pattern");
                    pos[j * ELEMENT_DOFS + i] = p as u32;
                }
            }
        }
        pos
    }));
    Ok((pattern, positions))
}
