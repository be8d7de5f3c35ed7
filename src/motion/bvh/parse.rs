//! The BVH reader: a line tokenizer, the hierarchy and the motion section (module doc of
//! [`super`]). No recursion, no panic.

use super::{BvhError, BvhErrorKind, BvhFile, BvhJoint, Channel};
use glam::Vec3;

#[derive(Clone, Copy)]
struct Tok<'a> {
    s: &'a str,
    line: usize,
}

/// Split a hierarchy line into tokens; braces are tokens even when glued to a word.
fn tokenize_line<'a>(line: &'a str, number: usize, out: &mut Vec<Tok<'a>>) {
    for word in line.split_whitespace() {
        let mut rest = word;
        while !rest.is_empty() {
            match rest.find(['{', '}']) {
                Some(0) => {
                    out.push(Tok {
                        s: &rest[..1],
                        line: number,
                    });
                    rest = &rest[1..];
                }
                Some(i) => {
                    out.push(Tok {
                        s: &rest[..i],
                        line: number,
                    });
                    rest = &rest[i..];
                }
                None => {
                    out.push(Tok {
                        s: rest,
                        line: number,
                    });
                    rest = "";
                }
            }
        }
    }
}

struct Parser<'a> {
    file: &'a str,
    toks: Vec<Tok<'a>>,
    pos: usize,
    last_line: usize,
}

impl<'a> Parser<'a> {
    fn err(&self, line: usize, kind: BvhErrorKind) -> BvhError {
        BvhError {
            file: self.file.to_string(),
            line,
            kind,
        }
    }

    fn peek(&self) -> Option<Tok<'a>> {
        self.toks.get(self.pos).copied()
    }

    fn next(&mut self, expected: &'static str) -> Result<Tok<'a>, BvhError> {
        match self.peek() {
            Some(t) => {
                self.pos += 1;
                Ok(t)
            }
            None => Err(self.err(self.last_line, BvhErrorKind::UnexpectedEof { expected })),
        }
    }

    fn expect(&mut self, word: &'static str, expected: &'static str) -> Result<Tok<'a>, BvhError> {
        let t = self.next(expected)?;
        if t.s == word {
            Ok(t)
        } else {
            Err(self.err(
                t.line,
                BvhErrorKind::Expected {
                    expected,
                    found: t.s.to_string(),
                },
            ))
        }
    }

    fn number(&mut self, field: impl Fn() -> String) -> Result<f32, BvhError> {
        let t = self.next("a number")?;
        match t.s.parse::<f32>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.err(
                t.line,
                BvhErrorKind::BadNumber {
                    field: field(),
                    token: t.s.to_string(),
                },
            )),
        }
    }

    fn vec3(&mut self, what: &str, joint: &str) -> Result<Vec3, BvhError> {
        let mut v = [0.0; 3];
        for (i, c) in v.iter_mut().enumerate() {
            *c = self.number(|| format!("joint `{joint}` {what} {}", ["x", "y", "z"][i]))?;
        }
        Ok(Vec3::from_array(v))
    }

    /// The joint name: the remaining tokens on the keyword's line, up to a `{`.
    fn name(&mut self, keyword_tok: Tok<'a>, keyword: &'static str) -> Result<String, BvhError> {
        let mut parts = Vec::new();
        while let Some(t) = self.peek() {
            if t.line != keyword_tok.line || t.s == "{" || t.s == "}" {
                break;
            }
            parts.push(t.s);
            self.pos += 1;
        }
        if parts.is_empty() {
            return Err(self.err(keyword_tok.line, BvhErrorKind::MissingName { keyword }));
        }
        Ok(parts.join(" "))
    }
}

/// Parse a BVH file's text. `name` is used in error messages only.
pub fn parse(name: &str, text: &str) -> Result<BvhFile, BvhError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text.lines().collect();
    // Tokenise the hierarchy, up to the MOTION keyword.
    let mut toks = Vec::new();
    let mut motion_line = None;
    for (i, line) in lines.iter().enumerate() {
        let start = toks.len();
        tokenize_line(line, i + 1, &mut toks);
        // MOTION starts a line, as every exporter writes it (and Blender requires).
        if toks.get(start).is_some_and(|t| t.s == "MOTION") {
            if let Some(extra) = toks.get(start + 1) {
                return Err(BvhError {
                    file: name.to_string(),
                    line: i + 1,
                    kind: BvhErrorKind::Expected {
                        expected: "end of line after MOTION",
                        found: extra.s.to_string(),
                    },
                });
            }
            toks.truncate(start);
            motion_line = Some(i);
            break;
        }
    }
    let mut p = Parser {
        file: name,
        toks,
        pos: 0,
        last_line: motion_line.map_or(lines.len().max(1), |l| l + 1),
    };
    let joints = parse_hierarchy(&mut p, motion_line.is_some())?;
    let motion_line = motion_line.ok_or_else(|| p.err(p.last_line, BvhErrorKind::MissingMotion))?;
    let (frame_time, frames) = parse_motion(name, &lines, motion_line, &joints)?;
    Ok(BvhFile {
        joints,
        frame_time,
        frames,
    })
}

fn parse_hierarchy(p: &mut Parser<'_>, has_motion: bool) -> Result<Vec<BvhJoint>, BvhError> {
    p.expect("HIERARCHY", "HIERARCHY")?;
    let mut joints: Vec<BvhJoint> = Vec::new();
    let mut lines_of: Vec<usize> = Vec::new();
    let mut names = std::collections::HashMap::<String, usize>::new();
    // Open joints, innermost last.
    let mut stack: Vec<usize> = Vec::new();
    let mut offset_seen: Vec<bool> = Vec::new();
    let mut channels_seen: Vec<bool> = Vec::new();
    while let Some(t) = p.peek() {
        p.pos += 1;
        match t.s {
            "ROOT" | "JOINT" => {
                let keyword = if t.s == "ROOT" { "ROOT" } else { "JOINT" };
                let name = p.name(t, keyword)?;
                match (keyword, stack.last()) {
                    ("ROOT", Some(&open)) => {
                        return Err(p.err(
                            t.line,
                            BvhErrorKind::RootInsideJoint {
                                joint: name,
                                parent: joints[open].name.clone(),
                            },
                        ));
                    }
                    ("JOINT", None) => {
                        return Err(p.err(t.line, BvhErrorKind::OutsideJoint { keyword: "JOINT" }));
                    }
                    _ => {}
                }
                if let Some(&first) = names.get(&name) {
                    return Err(p.err(
                        t.line,
                        BvhErrorKind::DuplicateJoint {
                            joint: name,
                            first_line: lines_of[first],
                        },
                    ));
                }
                p.expect("{", "`{`")?;
                names.insert(name.clone(), joints.len());
                lines_of.push(t.line);
                joints.push(BvhJoint {
                    name,
                    parent: stack.last().copied(),
                    offset: Vec3::ZERO,
                    channels: Vec::new(),
                    end_site: None,
                });
                offset_seen.push(false);
                channels_seen.push(false);
                stack.push(joints.len() - 1);
            }
            "End" => {
                let &open = stack.last().ok_or_else(|| {
                    p.err(
                        t.line,
                        BvhErrorKind::OutsideJoint {
                            keyword: "End Site",
                        },
                    )
                })?;
                p.expect("Site", "`Site` after `End`")?;
                // Some exporters name the end site; skip words up to the brace.
                while let Some(n) = p.peek() {
                    if n.line != t.line || n.s == "{" {
                        break;
                    }
                    p.pos += 1;
                }
                let jname = joints[open].name.clone();
                if joints[open].end_site.is_some() {
                    return Err(p.err(
                        t.line,
                        BvhErrorKind::DuplicateField {
                            joint: jname,
                            field: "End Site",
                        },
                    ));
                }
                p.expect("{", "`{` after End Site")?;
                p.expect("OFFSET", "OFFSET in End Site")?;
                let v = p.vec3("End Site OFFSET", &jname)?;
                p.expect("}", "`}` closing End Site")?;
                joints[open].end_site = Some(v);
            }
            "OFFSET" => {
                let &open = stack.last().ok_or_else(|| {
                    p.err(t.line, BvhErrorKind::OutsideJoint { keyword: "OFFSET" })
                })?;
                let jname = joints[open].name.clone();
                if offset_seen[open] {
                    return Err(p.err(
                        t.line,
                        BvhErrorKind::DuplicateField {
                            joint: jname,
                            field: "OFFSET",
                        },
                    ));
                }
                joints[open].offset = p.vec3("OFFSET", &jname)?;
                offset_seen[open] = true;
            }
            "CHANNELS" => {
                let &open = stack.last().ok_or_else(|| {
                    p.err(
                        t.line,
                        BvhErrorKind::OutsideJoint {
                            keyword: "CHANNELS",
                        },
                    )
                })?;
                let jname = joints[open].name.clone();
                if channels_seen[open] {
                    return Err(p.err(
                        t.line,
                        BvhErrorKind::DuplicateField {
                            joint: jname,
                            field: "CHANNELS",
                        },
                    ));
                }
                channels_seen[open] = true;
                let n = p.next("a channel count")?;
                let count = match n.s.parse::<usize>() {
                    Ok(c) if c <= 6 => c,
                    _ => {
                        return Err(p.err(
                            n.line,
                            BvhErrorKind::ChannelCount {
                                joint: jname,
                                token: n.s.to_string(),
                            },
                        ));
                    }
                };
                let mut chans = Vec::with_capacity(count);
                for _ in 0..count {
                    let c = p.next("a channel name")?;
                    let ch = Channel::from_name(c.s).ok_or_else(|| {
                        p.err(
                            c.line,
                            BvhErrorKind::UnknownChannel {
                                joint: jname.clone(),
                                token: c.s.to_string(),
                            },
                        )
                    })?;
                    if chans.contains(&ch) {
                        return Err(p.err(
                            c.line,
                            BvhErrorKind::DuplicateChannel {
                                joint: jname,
                                channel: ch,
                            },
                        ));
                    }
                    chans.push(ch);
                }
                joints[open].channels = chans;
            }
            "}" => {
                let open = stack
                    .pop()
                    .ok_or_else(|| p.err(t.line, BvhErrorKind::UnmatchedBrace))?;
                if !offset_seen[open] {
                    return Err(p.err(
                        lines_of[open],
                        BvhErrorKind::MissingOffset {
                            joint: joints[open].name.clone(),
                        },
                    ));
                }
            }
            other => {
                return Err(p.err(
                    t.line,
                    BvhErrorKind::UnknownKeyword {
                        token: other.to_string(),
                    },
                ));
            }
        }
    }
    if let Some(&open) = stack.last() {
        return Err(p.err(
            p.last_line,
            BvhErrorKind::MissingBrace {
                joint: joints[open].name.clone(),
            },
        ));
    }
    if joints.is_empty() {
        let kind = if has_motion {
            BvhErrorKind::NoRoot
        } else {
            BvhErrorKind::MissingMotion
        };
        return Err(p.err(p.last_line, kind));
    }
    Ok(joints)
}

/// The value after a `Key:` prefix (`Frames: 3`, `Frame Time: 0.0333`).
fn header_value<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let words: Vec<&str> = key.split(' ').collect();
    let mut rest = line.trim_start();
    for (i, w) in words.iter().enumerate() {
        rest = rest.strip_prefix(w)?;
        if i + 1 < words.len() {
            let t = rest.trim_start();
            if t.len() == rest.len() {
                return None;
            }
            rest = t;
        }
    }
    Some(rest.trim_start().strip_prefix(':')?.trim())
}

fn parse_motion(
    name: &str,
    lines: &[&str],
    motion_line: usize,
    joints: &[BvhJoint],
) -> Result<(f32, Vec<Vec<f32>>), BvhError> {
    let err = |line: usize, kind| BvhError {
        file: name.to_string(),
        line,
        kind,
    };
    // (line number, text) of the non-empty lines after MOTION.
    let mut rest = lines
        .iter()
        .enumerate()
        .skip(motion_line + 1)
        .map(|(i, l)| (i + 1, *l))
        .filter(|(_, l)| !l.trim().is_empty());
    let eof = lines.len().max(1);

    let (line, text) = rest.next().ok_or_else(|| {
        err(
            eof,
            BvhErrorKind::UnexpectedEof {
                expected: "`Frames:`",
            },
        )
    })?;
    let declared = header_value(text, "Frames").ok_or_else(|| {
        err(
            line,
            BvhErrorKind::Expected {
                expected: "`Frames: <count>`",
                found: text.trim().to_string(),
            },
        )
    })?;
    let declared: usize = declared.parse().map_err(|_| {
        err(
            line,
            BvhErrorKind::BadNumber {
                field: "Frames".into(),
                token: declared.to_string(),
            },
        )
    })?;

    let (line, text) = rest.next().ok_or_else(|| {
        err(
            eof,
            BvhErrorKind::UnexpectedEof {
                expected: "`Frame Time:`",
            },
        )
    })?;
    let ft = header_value(text, "Frame Time").ok_or_else(|| {
        err(
            line,
            BvhErrorKind::Expected {
                expected: "`Frame Time: <seconds>`",
                found: text.trim().to_string(),
            },
        )
    })?;
    let frame_time = match ft.parse::<f32>() {
        Ok(v) if v.is_finite() && v > 0.0 => v,
        _ => {
            return Err(err(
                line,
                BvhErrorKind::FrameTime {
                    token: ft.to_string(),
                },
            ));
        }
    };

    // Channel index → (joint name, channel), for error messages.
    let labels: Vec<(&str, Channel)> = joints
        .iter()
        .flat_map(|j| j.channels.iter().map(move |&c| (j.name.as_str(), c)))
        .collect();
    let width = labels.len();
    let mut frames = Vec::with_capacity(declared.min(lines.len()));
    for (line, text) in rest {
        let frame = frames.len();
        let mut row = Vec::with_capacity(width);
        let mut found = 0;
        for tok in text.split_whitespace() {
            found += 1;
            if found > width {
                continue;
            }
            let (joint, kind) = labels[found - 1];
            let channel = found - 1;
            match tok.parse::<f32>() {
                Ok(v) if v.is_finite() => row.push(v),
                Ok(_) => {
                    return Err(err(
                        line,
                        BvhErrorKind::NonFiniteValue {
                            frame,
                            channel,
                            joint: joint.to_string(),
                            kind,
                            token: tok.to_string(),
                        },
                    ));
                }
                Err(_) => {
                    return Err(err(
                        line,
                        BvhErrorKind::BadValue {
                            frame,
                            channel,
                            joint: joint.to_string(),
                            kind,
                            token: tok.to_string(),
                        },
                    ));
                }
            }
        }
        if found != width {
            return Err(err(
                line,
                BvhErrorKind::RowLength {
                    frame,
                    expected: width,
                    found,
                },
            ));
        }
        frames.push(row);
    }
    if frames.len() != declared {
        return Err(err(
            eof,
            BvhErrorKind::FrameCount {
                declared,
                found: frames.len(),
            },
        ));
    }
    Ok((frame_time, frames))
}
