//! The variable lists of docs/INTERFACE.md, in Markdown, from a model's one variable table
//! (`fmu-package` writes them between the page's markers and `--check` compares them), so
//! the page cannot drift from the FMUs it describes.

use super::variables::{Start, VarType, Variable};
use super::xml::{causality_name, real, variability_name, with_prefix};

/// One row: the variables `prefix[k]suffix`, k = 1..n (or a single variable).
struct Group<'a> {
    prefix: &'a str,
    suffix: &'a str,
    /// The first and last index `k` of an indexed row.
    first: usize,
    last: Option<usize>,
    members: Vec<&'a Variable>,
}

/// `name` split at its first `[k]`: (before, k, after).
fn indexed(name: &str) -> Option<(&str, usize, &str)> {
    let open = name.find('[')?;
    let close = open + name[open..].find(']')?;
    let k = name[open + 1..close].parse().ok()?;
    Some((&name[..open], k, &name[close + 1..]))
}

fn same_kind(a: &Variable, b: &Variable) -> bool {
    a.causality == b.causality && a.variability == b.variability && a.var_type == b.var_type && a.unit.map(|u| u.name) == b.unit.map(|u| u.name)
}

/// Rows in order of first appearance; `x[k]…` joins the row of `x[k-1]…` of the same kind
/// (the plant's `state.leg[k].pA` are not adjacent in the table; `pose[4..6]` are rad
/// where `pose[1..3]` are m).
fn groups(variables: &[Variable]) -> Vec<Group<'_>> {
    let mut out: Vec<Group> = Vec::new();
    'next: for v in variables {
        if let Some((prefix, k, suffix)) = indexed(&v.name) {
            for g in out.iter_mut().rev() {
                if g.prefix == prefix && g.suffix == suffix && Some(k) == g.last.map(|l| l + 1) && same_kind(g.members[0], v) {
                    g.members.push(v);
                    g.last = Some(k);
                    continue 'next;
                }
            }
            out.push(Group { prefix, suffix, first: k, last: Some(k), members: vec![v] });
            continue;
        }
        out.push(Group { prefix: &v.name, suffix: "", first: 0, last: None, members: vec![v] });
    }
    out
}

fn start(v: &Variable) -> String {
    match &v.start {
        Some(Start::Real(x)) => real(*x),
        Some(Start::Integer(k)) => k.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(s)) => format!("\"{s}\""),
        None => "–".into(),
    }
}

fn range(v: &Variable) -> String {
    match (v.min, v.max) {
        (None, None) => "–".into(),
        (min, max) => format!("{} … {}", min.map_or("".into(), real), max.map_or("".into(), real)),
    }
}

/// One value for the group if all members agree, else each member's in order.
fn joined(members: &[&Variable], f: impl Fn(&Variable) -> String) -> String {
    let values: Vec<String> = members.iter().map(|v| f(v)).collect();
    if values.iter().all(|x| *x == values[0]) { values[0].clone() } else { values.join(", ") }
}

/// The members' descriptions as one text: with the index written `k` where each
/// member's is its own index there ("Servo-valve command, leg k"), else the part they
/// differ in listed ("True platform pose, x / y / z").
fn description(g: &Group) -> String {
    let texts: Vec<&str> = g.members.iter().map(|v| v.description.as_str()).collect();
    if texts.len() == 1 {
        return texts[0].to_string();
    }
    // A template from the second member, its index as a placeholder at word boundaries.
    const MARK: char = '\u{1}';
    let template = |k: usize, text: &str| -> String {
        let digits = k.to_string();
        let mut out = String::new();
        let mut rest = text;
        while let Some(i) = rest.find(&digits) {
            let before = rest[..i].chars().next_back();
            let after = rest[i + digits.len()..].chars().next();
            let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric());
            out += &rest[..i];
            out.push_str(if word(before) || word(after) { &digits } else { "\u{1}" });
            rest = &rest[i + digits.len()..];
        }
        out + rest
    };
    let t = template(g.first + 1, texts[1]);
    if t.contains(MARK) && texts.iter().enumerate().all(|(i, text)| t.replace(MARK, &(g.first + i).to_string()) == *text) {
        return t.replace(MARK, "k");
    }
    let prefix_len = texts.iter().skip(1).fold(texts[0].len(), |n, t| {
        texts[0].char_indices().zip(t.chars()).take_while(|((_, a), b)| a == b).map(|((i, a), _)| i + a.len_utf8()).last().unwrap_or(0).min(n)
    });
    let suffix_len = texts.iter().skip(1).fold(texts[0].len() - prefix_len, |n, t| {
        texts[0].chars().rev().zip(t.chars().rev()).take_while(|(a, b)| a == b).map(|(a, _)| a.len_utf8()).sum::<usize>().min(n).min(t.len() - prefix_len)
    });
    let middles: Vec<&str> = texts.iter().map(|t| &t[prefix_len..t.len() - suffix_len]).collect();
    format!("{}{}{}", &texts[0][..prefix_len], middles.join(" / "), &texts[0][texts[0].len() - suffix_len..])
}

fn cell(text: &str) -> String {
    with_prefix(text, "fmi2").replace('|', "\\|")
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A Markdown table of `variables` that `keep` accepts: one row per variable or per run of
/// `x[1..n]` of one kind (causality, variability, type, unit), in value-reference order.
pub fn variable_table(variables: &[Variable], keep: impl Fn(&Variable) -> bool) -> String {
    let kept: Vec<Variable> = variables.iter().filter(|v| keep(v)).cloned().collect();
    let mut out = String::from("| name | causality, variability | type | unit | start | range | description |\n|---|---|---|---|---|---|---|\n");
    for g in groups(&kept) {
        let first = g.members[0];
        let name = match g.last {
            Some(last) if last > g.first => format!("{}[{}..{last}]{}", g.prefix, g.first, g.suffix),
            _ => first.name.clone(),
        };
        let start = joined(&g.members, start);
        out += &format!(
            "| `{name}` | {}, {} | {} | {} | {} | {} | {} |\n",
            causality_name(first.causality),
            variability_name(first.variability),
            type_name(first.var_type),
            first.unit.map_or("–", |u| u.name),
            cell(&start),
            cell(&joined(&g.members, range)),
            cell(&description(&g)),
        );
    }
    out
}
