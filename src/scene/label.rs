//! Furniture labels: the six categories of E^label (paper §3.1).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Number of label categories (one-hot width of E^label and c^f).
pub const LABEL_COUNT: usize = 6;

/// What a surface is. The discriminant is the one-hot index used on the wire and in datasets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum Label {
    Chair = 0,
    Desk = 1,
    Bed = 2,
    Board = 3,
    Ground = 4,
    Null = 5,
}

impl Label {
    pub const ALL: [Label; LABEL_COUNT] = [
        Label::Chair,
        Label::Desk,
        Label::Bed,
        Label::Board,
        Label::Ground,
        Label::Null,
    ];

    pub const fn index(self) -> usize {
        self as usize
    }

    pub fn from_index(i: usize) -> Option<Label> {
        Self::ALL.get(i).copied()
    }

    pub const fn name(self) -> &'static str {
        match self {
            Label::Chair => "chair",
            Label::Desk => "desk",
            Label::Bed => "bed",
            Label::Board => "board",
            Label::Ground => "ground",
            Label::Null => "null",
        }
    }

    /// One-hot encoding over the six categories.
    pub fn one_hot(self) -> [f32; LABEL_COUNT] {
        let mut v = [0.0; LABEL_COUNT];
        v[self.index()] = 1.0;
        v
    }

    /// Guess a label from a node, mesh, object or group name, as DCC tools name things:
    /// `Chair_01`, `office-desk.002`, `SM_Whiteboard`, `floor`. Matching is on lower-cased
    /// words; synonyms (stool, sofa, table, whiteboard, mattress, floor) map to the categories.
    pub fn from_name(name: &str) -> Option<Label> {
        let lower = name.to_ascii_lowercase();
        const SYNONYMS: &[(&str, Label)] = &[
            ("chair", Label::Chair),
            ("stool", Label::Chair),
            ("sofa", Label::Chair),
            ("couch", Label::Chair),
            ("bench", Label::Chair),
            ("seat", Label::Chair),
            ("desk", Label::Desk),
            ("table", Label::Desk),
            ("bed", Label::Bed),
            ("mattress", Label::Bed),
            ("board", Label::Board),
            ("ground", Label::Ground),
            ("floor", Label::Ground),
        ];
        SYNONYMS
            .iter()
            .find(|(word, _)| lower.contains(word))
            .map(|&(_, label)| label)
    }
}

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The text was not one of the six label names.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown label '{0}': expected one of chair, desk, bed, board, ground, null")]
pub struct UnknownLabel(pub String);

impl FromStr for Label {
    type Err = UnknownLabel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Label::ALL
            .into_iter()
            .find(|l| l.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| UnknownLabel(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_round_trips() {
        for l in Label::ALL {
            assert_eq!(Label::from_index(l.index()), Some(l));
            assert_eq!(l.name().parse::<Label>().unwrap(), l);
            assert_eq!(l.one_hot().iter().sum::<f32>(), 1.0);
        }
        assert!(Label::from_index(6).is_none());
        assert!("sofa".parse::<Label>().is_err());
    }

    #[test]
    fn names_map_to_labels() {
        assert_eq!(Label::from_name("SM_Office_Chair_01"), Some(Label::Chair));
        assert_eq!(Label::from_name("bar-stool.002"), Some(Label::Chair));
        assert_eq!(Label::from_name("WritingDesk"), Some(Label::Desk));
        assert_eq!(Label::from_name("Whiteboard"), Some(Label::Board));
        assert_eq!(Label::from_name("Floor"), Some(Label::Ground));
        assert_eq!(Label::from_name("lamp"), None);
    }
}
