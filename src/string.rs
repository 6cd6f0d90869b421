//! The drillstring mesh: elements from the section table along the well path, global
//! coordinate layout and the sparse pattern of the iteration matrix (DESIGN.md §3.2).
//!
//! Global coordinates are node-major, 7 per node (r, θ, r'), node 0 at the top. The top node is
//! driven by the top drive, so its 7 coordinates are prescribed and the unknowns start at 7.

use crate::beam::{
    ELEMENT_DOFS, Element, ElementMatrix, ElementVector, GaussFrame, NODE_DOFS, SectionProps,
};
use crate::solver::SparsePattern;
use crate::well::WellPath;

/// One entry of the string table, top to bit (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct SectionSpec {
    pub name: String,
    pub od: f64,
    /// Inner diameter; 0 for a solid part.
    pub id: f64,
    pub length: f64,
    /// Mass per length (kg/m); derived from od, id and the density when absent.
    pub mass_per_length: Option<f64>,
    /// Polar mass moment of inertia per length (kg·m); derived when absent.
    pub inertia_per_length: Option<f64>,
}

/// The pipe material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub youngs_modulus: f64,
    pub poisson_ratio: f64,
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

/// Entry marking a prescribed row or column in [`DrillString`]'s element-to-matrix map.
const PRESCRIBED: u32 = u32::MAX;

/// The meshed string.
#[derive(Clone, Debug)]
pub struct DrillString {
    pub elements: Vec<Element>,
    /// Reference measured depth of each node (top first).
    pub node_md: Vec<f64>,
    /// Index into the section table of each element.
    pub element_section: Vec<usize>,
    pub sections: Vec<SectionSpec>,
    pattern: SparsePattern,
    /// For each element, the value position of each (row, col) of its 14×14 matrix.
    positions: Vec<[u32; ELEMENT_DOFS * ELEMENT_DOFS]>,
}

impl DrillString {
    /// Meshes the string so that its last node is the bit at `bit_md`, with elements no longer
    /// than `max_element_length` and element breaks at every section boundary.
    pub fn mesh(
        sections: &[SectionSpec],
        material: &Material,
        path: &WellPath,
        bit_md: f64,
        max_element_length: f64,
    ) -> Result<Self, String> {
        if sections.is_empty() {
            return Err("string: at least one section is needed".into());
        }
        if max_element_length.is_nan() || max_element_length <= 0.0 {
            return Err(format!(
                "mesh: max_element_length must be > 0, got {max_element_length}"
            ));
        }
        let total: f64 = sections.iter().map(|s| s.length).sum();
        let mut md = bit_md - total;
        let mut node_md = vec![md];
        let mut elements = Vec::new();
        let mut element_section = Vec::new();
        for (k, s) in sections.iter().enumerate() {
            let props = SectionProps::tube(
                s.od,
                s.id,
                material.youngs_modulus,
                material.poisson_ratio,
                material.density,
                s.mass_per_length,
                s.inertia_per_length,
            );
            let n = (s.length / max_element_length - 1e-9).ceil().max(1.0) as usize;
            let le = s.length / n as f64;
            for _ in 0..n {
                let md0 = md;
                elements.push(Element::new(le, props, |x| {
                    GaussFrame::from_path(&path.at(md0 + x))
                }));
                element_section.push(k);
                md += le;
                node_md.push(md);
            }
        }
        let (pattern, positions) = block_tridiagonal(elements.len());
        Ok(DrillString {
            elements,
            node_md,
            element_section,
            sections: sections.to_vec(),
            pattern,
            positions,
        })
    }

    pub fn nodes(&self) -> usize {
        self.node_md.len()
    }

    /// Number of global coordinates.
    pub fn dofs(&self) -> usize {
        NODE_DOFS * self.nodes()
    }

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
        q
    }

    /// The 14 coordinates of element e from a global vector.
    #[inline]
    pub fn gather(&self, e: usize, x: &[f64]) -> ElementVector {
        let mut out = [0.0; ELEMENT_DOFS];
        out.copy_from_slice(&x[NODE_DOFS * e..NODE_DOFS * e + ELEMENT_DOFS]);
        out
    }

    /// Adds an element vector into a global one.
    #[inline]
    pub fn scatter(&self, e: usize, f: &ElementVector, out: &mut [f64]) {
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

/// Pattern of a chain of `n_el` elements whose first node is prescribed: dense 7×7 blocks
/// between neighbouring free nodes, and the element-to-value map.
fn block_tridiagonal(n_el: usize) -> (SparsePattern, Vec<[u32; ELEMENT_DOFS * ELEMENT_DOFS]>) {
    let n = NODE_DOFS * n_el;
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::new();
    col_ptr.push(0);
    for c in 0..n {
        let node = c / NODE_DOFS;
        let first = node.saturating_sub(1);
        let last = (node + 1).min(n_el - 1);
        row_idx.extend(NODE_DOFS * first..NODE_DOFS * (last + 1));
        col_ptr.push(row_idx.len());
    }
    let pattern = SparsePattern {
        n,
        col_ptr,
        row_idx,
    };
    let positions = (0..n_el)
        .map(|e| {
            let mut pos = [PRESCRIBED; ELEMENT_DOFS * ELEMENT_DOFS];
            for j in 0..ELEMENT_DOFS {
                for i in 0..ELEMENT_DOFS {
                    let (gi, gj) = (NODE_DOFS * e + i, NODE_DOFS * e + j);
                    if gi >= NODE_DOFS && gj >= NODE_DOFS {
                        let p = pattern
                            .position(gi - NODE_DOFS, gj - NODE_DOFS)
                            .expect("element entry in pattern");
                        pos[j * ELEMENT_DOFS + i] = p as u32;
                    }
                }
            }
            pos
        })
        .collect();
    (pattern, positions)
}
