//! The size budget (docs/guarantees.md, "The size budget"): what a scenario will build, counted
//! from the scenario alone before anything large is allocated, and refused when its estimated
//! memory is above the budget. An allocation that fails anyway is an error, not an abort
//! ([`reserve`](crate::string::reserve)), but a machine that overcommits memory may accept an
//! allocation it cannot back, so the estimate is checked first.

use crate::Error;
use crate::beam::NODE_DOFS;
use crate::config::Scenario;
use crate::string::{MAX_ELEMENTS, section_props};
use crate::system::build::{material, mesh_rule, sections};

/// Heap bytes of a running model per element, beside its contact points: the element with its
/// Gauss frames, its rows of the iteration matrix, the band factorization and the state
/// vectors, at the start's peak, and one saved FMU state. Measured with a counting allocator
/// (`tests/size_budget.rs` asserts the estimate within 10 % of the measured peak). The three
/// constants are fitted to that test's three meshes (140 elements with 4 points each, 527 with
/// 16, 1045 with 2), measured 2026-12-21 after the state became one value: estimates within
/// 0.2 % of each.
pub const BYTES_PER_ELEMENT: f64 = 24_400.0;
/// Heap bytes per contact point, with its share of a saved state and of the model's checkpoint
/// (fitted as above).
pub const BYTES_PER_CONTACT_POINT: f64 = 1_050.0;
/// Heap bytes of a model independent of its size (fitted as above): the cut history, the
/// stick-slip window, the sensors, the bit, and the peak of the state's serialization that the
/// smallest mesh shows above its per-element share.
pub const BYTES_FIXED: f64 = 500_000.0;

/// What a scenario builds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Size {
    /// Beam elements (counted up to one past what the budget allows).
    pub elements: usize,
    /// Coordinates, 7 per node.
    pub unknowns: usize,
    /// Contact points, `points_per_element` per element.
    pub contact_points: usize,
    /// Estimated heap bytes of the run and one saved state.
    pub bytes: f64,
}

impl Size {
    /// The size of the run `sc` describes, its elements counted up to one past what `budget`
    /// bytes hold (so a rule of absurdly short elements is refused without being laid out).
    pub fn of(sc: &Scenario, budget: f64) -> Size {
        let secs = sections(sc);
        let props = section_props(&secs, &material(sc));
        let elements = mesh_rule(sc).element_count(&secs, &props, cap(sc, budget));
        Size::counted(sc, elements)
    }

    /// The size of `elements` elements meshed as `sc` says.
    fn counted(sc: &Scenario, elements: usize) -> Size {
        let contact_points = elements.saturating_mul(sc.contact.points_per_element);
        Size {
            elements,
            unknowns: elements.saturating_add(1).saturating_mul(NODE_DOFS),
            contact_points,
            bytes: BYTES_FIXED
                + BYTES_PER_ELEMENT * elements as f64
                + BYTES_PER_CONTACT_POINT * contact_points as f64,
        }
    }
}

/// Refuses a scenario whose estimated memory is above its `memory_budget`, naming the key that
/// sets the element count, the counts, the estimate and the limit.
pub fn check(sc: &Scenario) -> Result<Size, Error> {
    let budget = sc.limits.memory_budget;
    let size = Size::of(sc, budget);
    let cap = cap(sc, budget);
    if size.bytes <= budget && size.elements <= cap {
        return Ok(size);
    }
    let rule = mesh_rule(sc);
    let key = if rule.max_frequency > 0.0 {
        format!(
            "mesh.max_frequency {} Hz with mesh.max_element_length {} m",
            rule.max_frequency, rule.max_element_length
        )
    } else {
        format!("mesh.max_element_length {} m", rule.max_element_length)
    };
    // Past the cap the elements were not all counted: say what the cap's count already needs.
    let (more, shown) = if size.elements > cap {
        ("more than ", Size::counted(sc, cap))
    } else {
        ("", size)
    };
    let limit = if shown.elements >= MAX_ELEMENTS {
        format!("above the {MAX_ELEMENTS} elements a mesh may have (32-bit matrix positions)")
    } else {
        format!(
            "above the size budget memory_budget = {} (raise memory_budget to run it; \
             docs/guarantees.md)",
            bytes(budget)
        )
    };
    Err(Error::Memory(format!(
        "{key} gives {more}{} elements ({more}{} unknowns, {more}{} contact points at \
         contact.points_per_element {}): an estimated {more}{} of memory, {limit}",
        shown.elements,
        shown.unknowns,
        shown.contact_points,
        sc.contact.points_per_element,
        bytes(shown.bytes),
    )))
}

/// Elements counted in full whatever the budget (a millisecond's work), so that a refusal
/// gives the scenario's own count and estimate.
const COUNTED_IN_FULL: f64 = 1e6;

/// The most elements counted for `budget` bytes: what it holds with their contact points, at
/// least [`COUNTED_IN_FULL`], at most [`MAX_ELEMENTS`].
fn cap(sc: &Scenario, budget: f64) -> usize {
    let per_element =
        BYTES_PER_ELEMENT + BYTES_PER_CONTACT_POINT * sc.contact.points_per_element as f64;
    ((budget - BYTES_FIXED) / per_element)
        .max(COUNTED_IN_FULL)
        .min(MAX_ELEMENTS as f64) as usize
}

/// Bytes as a reader takes them: 4.2 GB, 310 MB, 12 kB.
pub fn bytes(b: f64) -> String {
    let (v, unit) = [(1e9, "GB"), (1e6, "MB"), (1e3, "kB")]
        .into_iter()
        .find(|(s, _)| b >= *s)
        .map_or((b, "B"), |(s, u)| (b / s, u));
    format!("{v:.1} {unit}")
}
