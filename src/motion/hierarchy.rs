//! Skeleton hierarchies from clients: the parents form one tree with one root and no cycles,
//! and every canonical bone the rig provides (both ends mapped) has a positive, finite length.
//! Rigs may still hold zero-length helper bones (Unreal's `ik_foot_root` sits on `root`): they
//! map onto no canonical joint and never orient anything.

use crate::skeleton::{Joint, JointMap, JointSource};
use glam::Vec3;

/// A canonical bone shorter than this (metres) has no direction to correct a rest pose by.
pub const MIN_BONE_LENGTH: f32 = 1e-4;

/// What is wrong with a hierarchy; joint indices are the rig's own.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HierarchyError {
    #[error("joint {joint}: parent {parent} is not -1 or another joint's index (0..{count})")]
    BadParent {
        joint: usize,
        parent: i64,
        count: usize,
    },
    #[error("no root: every joint has a parent (the root's parent is -1)")]
    NoRoot,
    #[error("joint {joint} is a second root (joint {first} is the first): a skeleton has one root")]
    SecondRoot { joint: usize, first: usize },
    #[error("joint {joint} is its own ancestor: the parents form a cycle")]
    Cycle { joint: usize },
    #[error(
        "joint {joint} (canonical {canonical}): the bone to its parent is {length} m long; \
         bones must be finite and at least {MIN_BONE_LENGTH} m"
    )]
    BoneLength {
        joint: usize,
        canonical: &'static str,
        length: f32,
    },
}

impl HierarchyError {
    /// The rig joint at fault, when there is one.
    pub fn joint(&self) -> Option<usize> {
        match *self {
            HierarchyError::BadParent { joint, .. }
            | HierarchyError::SecondRoot { joint, .. }
            | HierarchyError::Cycle { joint }
            | HierarchyError::BoneLength { joint, .. } => Some(joint),
            HierarchyError::NoRoot => None,
        }
    }
}

/// Parents as given on the wire (`-1` for the root) → checked parent links of one tree.
pub fn parents_from_wire(parents: &[i32]) -> Result<Vec<Option<usize>>, HierarchyError> {
    let count = parents.len();
    let links = parents
        .iter()
        .enumerate()
        .map(|(joint, &p)| match p {
            -1 => Ok(None),
            p if p >= 0 && (p as usize) < count && p as usize != joint => Ok(Some(p as usize)),
            p => Err(HierarchyError::BadParent {
                joint,
                parent: p.into(),
                count,
            }),
        })
        .collect::<Result<Vec<_>, _>>()?;
    validate(&links)?;
    Ok(links)
}

/// One root, every parent in range, no cycles.
pub fn validate(parents: &[Option<usize>]) -> Result<(), HierarchyError> {
    let count = parents.len();
    let mut root = None;
    for (joint, p) in parents.iter().enumerate() {
        match (*p, root) {
            (Some(p), _) if p >= count || p == joint => {
                return Err(HierarchyError::BadParent {
                    joint,
                    parent: p as i64,
                    count,
                });
            }
            (Some(_), _) => {}
            (None, None) => root = Some(joint),
            (None, Some(first)) => return Err(HierarchyError::SecondRoot { joint, first }),
        }
    }
    if root.is_none() && count > 0 {
        return Err(HierarchyError::NoRoot);
    }
    // With one root, a chain longer than the joint count must loop.
    for start in 0..count {
        let (mut j, mut steps) = (start, 0);
        while let Some(p) = parents[j] {
            j = p;
            steps += 1;
            if steps > count {
                return Err(HierarchyError::Cycle { joint: start });
            }
        }
    }
    Ok(())
}

/// Every canonical bone whose two joints are mapped onto rig joints is at least
/// [`MIN_BONE_LENGTH`] long and finite in the bind pose (`bind`: rig joint positions).
pub fn check_bones(map: &JointMap, bind: &[Vec3]) -> Result<(), HierarchyError> {
    let mapped = |j: Joint| match map.sources[j.index()] {
        JointSource::Mapped(i) if i < bind.len() => Some(i),
        _ => None,
    };
    for j in Joint::ALL {
        let Some(parent) = j.parent() else { continue };
        if let (Some(i), Some(k)) = (mapped(j), mapped(parent)) {
            let length = (bind[i] - bind[k]).length();
            if !(length.is_finite() && length >= MIN_BONE_LENGTH) {
                return Err(HierarchyError::BoneLength {
                    joint: i,
                    canonical: j.name(),
                    length,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// An independent answer: one root, and every joint reached from it over child links.
    fn is_one_tree(parents: &[Option<usize>]) -> bool {
        let n = parents.len();
        if parents.iter().any(|p| p.is_some_and(|p| p >= n)) {
            return false;
        }
        let roots: Vec<usize> = (0..n).filter(|&j| parents[j].is_none()).collect();
        if n > 0 && roots.len() != 1 {
            return false;
        }
        let mut reached = vec![false; n];
        let mut todo = roots;
        while let Some(j) = todo.pop() {
            reached[j] = true;
            todo.extend((0..n).filter(|&c| parents[c] == Some(j) && !reached[c]));
        }
        reached.iter().all(|&r| r)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(crate::motion::proptest_cases(2048)))]
        /// `validate` accepts exactly the trees, on random parent arrays (out-of-range entries,
        /// self-parents, several roots and cycles included).
        #[test]
        fn validate_accepts_exactly_the_trees(
            raw in prop::collection::vec(prop::option::weighted(0.9, 0usize..12), 0..10),
        ) {
            prop_assert_eq!(validate(&raw).is_ok(), is_one_tree(&raw), "{:?}", raw);
        }
    }

    #[test]
    fn one_tree_with_one_root() {
        assert_eq!(
            parents_from_wire(&[-1, 0, 1, 2]).unwrap(),
            vec![None, Some(0), Some(1), Some(2)]
        );
        assert_eq!(
            parents_from_wire(&[-1, 0, 3, 2]),
            Err(HierarchyError::Cycle { joint: 2 })
        );
        assert_eq!(
            parents_from_wire(&[-1, 0, -1]),
            Err(HierarchyError::SecondRoot { joint: 2, first: 0 })
        );
        assert_eq!(parents_from_wire(&[1, 0]), Err(HierarchyError::NoRoot));
        assert!(matches!(
            parents_from_wire(&[-1, 5]),
            Err(HierarchyError::BadParent { joint: 1, .. })
        ));
        assert!(matches!(
            parents_from_wire(&[-1, 1]),
            Err(HierarchyError::BadParent { joint: 1, .. })
        ));
    }
}
