//! GLSL's type rules for conversions and operators (GLSL 4.10 §4.1.10 and §5.9), per version:
//! which implicit conversions exist, and the type of each operator on each pair of operands,
//! or the reason there is none, in GLSL's words.

use crate::ast::{BinOp, UnOp};
pub(crate) use crate::types::Lang;
use crate::types::{GlType, Scalar};
use std::borrow::Cow;

/// Whether a value of type `from` converts implicitly to `to` in `lang`: none in 1.10; int →
/// float from 1.20; uint → float from 1.30; int → uint from 4.00; anything → double where
/// doubles exist.
pub(crate) fn converts(from: &GlType, to: &GlType, lang: Lang) -> bool {
    let version = lang.version;
    if from == to {
        return true;
    }
    if version < 120 {
        return false;
    }
    let scalar = |a: Scalar, b: Scalar| match (a, b) {
        (Scalar::Int, Scalar::Float) => true,
        (Scalar::Uint, Scalar::Float) => version >= 130,
        (Scalar::Int, Scalar::Uint) => version >= 400 || lang.gpu_shader5,
        (Scalar::Int | Scalar::Uint | Scalar::Float, Scalar::Double) => lang.doubles,
        _ => false,
    };
    match (from, to) {
        (GlType::Scalar(a), GlType::Scalar(b)) => scalar(*a, *b),
        (GlType::Vector(a, n), GlType::Vector(b, m)) => n == m && scalar(*a, *b),
        (GlType::Matrix { cols: c1, rows: r1, double: false }, GlType::Matrix { cols: c2, rows: r2, double: true }) => c1 == c2 && r1 == r2 && lang.doubles,
        _ => false,
    }
}

/// The type with scalar kind `s` and the shape of `t`.
pub(crate) fn with_scalar(t: &GlType, s: Scalar) -> GlType {
    match t {
        GlType::Scalar(_) => GlType::Scalar(s),
        GlType::Vector(_, n) => GlType::Vector(s, *n),
        GlType::Matrix { cols, rows, .. } => GlType::Matrix { cols: *cols, rows: *rows, double: s == Scalar::Double },
        other => other.clone(),
    }
}

fn scalar_of(t: &GlType) -> Option<Scalar> {
    match t {
        GlType::Scalar(s) | GlType::Vector(s, _) => Some(*s),
        GlType::Matrix { double, .. } => Some(if *double { Scalar::Double } else { Scalar::Float }),
        _ => None,
    }
}

fn numeric(s: Scalar) -> bool {
    s != Scalar::Bool
}

fn integer(s: Scalar) -> bool {
    matches!(s, Scalar::Int | Scalar::Uint)
}

/// The common scalar kind two operands convert to (the one converts to the other's): each
/// operand as it is (borrowed) or converted.
fn common<'t>(a: &'t GlType, b: &'t GlType, lang: Lang) -> Option<(Cow<'t, GlType>, Cow<'t, GlType>)> {
    let (sa, sb) = (scalar_of(a)?, scalar_of(b)?);
    if sa == sb {
        return Some((Cow::Borrowed(a), Cow::Borrowed(b)));
    }
    // A float matrix converts to a double one (GLSL 4.00 section 4.1.10).
    let convertible =
        |t: &GlType, to: Scalar| matches!(t, GlType::Scalar(_) | GlType::Vector(..)) || matches!(t, GlType::Matrix { .. }) && to == Scalar::Double;
    if converts(&with_scalar(a, sa), &with_scalar(a, sb), lang) && convertible(a, sb) {
        return Some((Cow::Owned(with_scalar(a, sb)), Cow::Borrowed(b)));
    }
    if converts(&with_scalar(b, sb), &with_scalar(b, sa), lang) && convertible(b, sa) {
        return Some((Cow::Borrowed(a), Cow::Owned(with_scalar(b, sa))));
    }
    // A float matrix with int scalars: the scalars convert.
    if matches!(a, GlType::Matrix { .. }) && matches!(b, GlType::Scalar(_) | GlType::Vector(..)) && converts(b, &with_scalar(b, sa), lang) {
        return Some((Cow::Borrowed(a), Cow::Owned(with_scalar(b, sa))));
    }
    if matches!(b, GlType::Matrix { .. }) && matches!(a, GlType::Scalar(_) | GlType::Vector(..)) && converts(a, &with_scalar(a, sb), lang) {
        return Some((Cow::Owned(with_scalar(a, sb)), Cow::Borrowed(b)));
    }
    None
}

/// What an operator needs, in words, for an error message.
fn mismatch(op: BinOp, a: &GlType, b: &GlType) -> String {
    format!("`{}` cannot be applied to `{a}` and `{b}`", op.text())
}

/// The result type of `a op b`, and the types the operands take (after implicit conversion).
pub(crate) fn binary(op: BinOp, a: &GlType, b: &GlType, lang: Lang) -> Result<GlType, String> {
    let version = lang.version;
    use BinOp::*;
    match op {
        And | Or | Xor => {
            if *a == GlType::Scalar(Scalar::Bool) && *b == GlType::Scalar(Scalar::Bool) {
                Ok(GlType::Scalar(Scalar::Bool))
            } else {
                Err(format!("`{}` needs two `bool` operands, found `{a}` and `{b}`", op.text()))
            }
        }
        Eq | Ne => {
            if a.is_sampler() || b.is_sampler() {
                return Err(format!("samplers cannot be compared with `{}`", op.text()));
            }
            if version < 120 && (matches!(a, GlType::Array(..)) || matches!(b, GlType::Array(..))) {
                return Err(format!("arrays are compared with `{}` from GLSL 1.20 on", op.text()));
            }
            if a == b || converts(a, b, lang) || converts(b, a, lang) {
                return Ok(GlType::Scalar(Scalar::Bool));
            }
            Err(mismatch(op, a, b))
        }
        Lt | Gt | Le | Ge => {
            let ok = |t: &GlType| matches!(t, GlType::Scalar(s) if numeric(*s));
            if !ok(a) || !ok(b) {
                return Err(format!("`{}` compares scalars (use lessThan() and friends for vectors), found `{a}` and `{b}`", op.text()));
            }
            common(a, b, lang).map(|_| GlType::Scalar(Scalar::Bool)).ok_or_else(|| mismatch(op, a, b))
        }
        Shl | Shr => {
            if version < 130 {
                return Err(format!("`{}` needs GLSL 1.30", op.text()));
            }
            let ia = scalar_of(a).is_some_and(integer) && !matches!(a, GlType::Matrix { .. });
            let ib = scalar_of(b).is_some_and(integer) && !matches!(b, GlType::Matrix { .. });
            if !ia || !ib {
                return Err(format!("`{}` needs integer operands, found `{a}` and `{b}`", op.text()));
            }
            match (a, b) {
                (GlType::Vector(_, n), GlType::Vector(_, m)) if n != m => Err(mismatch(op, a, b)),
                (GlType::Scalar(_), GlType::Vector(..)) => Err(format!("`{}`: a scalar cannot be shifted by a vector", op.text())),
                _ => Ok(a.clone()),
            }
        }
        Mod | BitAnd | BitOr | BitXor => {
            if version < 130 {
                return Err(format!("`{}` needs GLSL 1.30", op.text()));
            }
            let int_shaped = |t: &GlType| matches!(t, GlType::Scalar(s) | GlType::Vector(s, _) if integer(*s));
            if !int_shaped(a) || !int_shaped(b) {
                return Err(format!("`{}` needs integer operands, found `{a}` and `{b}`", op.text()));
            }
            let (a, b) = common(a, b, lang).ok_or_else(|| mismatch(op, a, b))?;
            shape(op, &a, &b)
        }
        Add | Sub | Mul | Div => {
            let num = |t: &GlType| scalar_of(t).is_some_and(numeric);
            if !num(a) || !num(b) {
                return Err(format!("`{}` needs numbers, found `{a}` and `{b}`", op.text()));
            }
            let (ca, cb) = common(a, b, lang).ok_or_else(|| mismatch(op, a, b))?;
            shape(op, &ca, &cb)
        }
    }
}

/// The shape of an arithmetic result once both operands have one scalar kind.
fn shape(op: BinOp, a: &GlType, b: &GlType) -> Result<GlType, String> {
    use GlType::*;
    match (a, b) {
        (Scalar(_), Scalar(_)) => Ok(a.clone()),
        (Scalar(_), Vector(..) | Matrix { .. }) => Ok(b.clone()),
        (Vector(..) | Matrix { .. }, Scalar(_)) => Ok(a.clone()),
        (Vector(_, n), Vector(_, m)) => {
            if n == m {
                Ok(a.clone())
            } else {
                Err(format!("`{}` needs vectors of one size, found `{a}` and `{b}`", op.text()))
            }
        }
        (Matrix { cols, rows, double }, Vector(s, n)) => {
            if op == BinOp::Mul && *n == *cols {
                Ok(Vector(*s, *rows))
            } else if op == BinOp::Mul {
                Err(format!("`{a} * {b}`: a {cols}-column matrix multiplies a {cols}-component vector"))
            } else {
                let _ = double;
                Err(format!("`{}` cannot be applied to a matrix and a vector", op.text()))
            }
        }
        (Vector(s, n), Matrix { cols, rows, .. }) => {
            if op == BinOp::Mul && *n == *rows {
                Ok(Vector(*s, *cols))
            } else if op == BinOp::Mul {
                Err(format!("`{a} * {b}`: a {rows}-component vector multiplies a matrix of {rows} rows"))
            } else {
                Err(format!("`{}` cannot be applied to a vector and a matrix", op.text()))
            }
        }
        (Matrix { cols: c1, rows: r1, double }, Matrix { cols: c2, rows: r2, .. }) => {
            if op == BinOp::Mul {
                if c1 == r2 {
                    Ok(Matrix { cols: *c2, rows: *r1, double: *double })
                } else {
                    Err(format!("`{a} * {b}`: the left matrix's {c1} columns must match the right matrix's {r2} rows"))
                }
            } else if c1 == c2 && r1 == r2 {
                Ok(a.clone())
            } else {
                Err(format!("`{}` needs matrices of one size, found `{a}` and `{b}`", op.text()))
            }
        }
        _ => Err(format!("`{}` cannot be applied to `{a}` and `{b}`", op.text())),
    }
}

/// The result type of a unary operator on `t`.
pub(crate) fn unary(op: UnOp, t: &GlType, lang: Lang) -> Result<GlType, String> {
    let version = lang.version;
    let s = scalar_of(t);
    match op {
        UnOp::Not => {
            if *t == GlType::Scalar(Scalar::Bool) {
                Ok(t.clone())
            } else {
                Err(format!("`!` needs a `bool`, found `{t}` (use not() for vectors)"))
            }
        }
        UnOp::BitNot => {
            if version < 130 {
                return Err("`~` needs GLSL 1.30".into());
            }
            if matches!(t, GlType::Scalar(s) | GlType::Vector(s, _) if integer(*s)) { Ok(t.clone()) } else { Err(format!("`~` needs an integer, found `{t}`")) }
        }
        _ => {
            if s.is_some_and(numeric) {
                Ok(t.clone())
            } else {
                Err(format!("`{}` needs a number, found `{t}`", op.text()))
            }
        }
    }
}

/// Scalar components of a scalar, vector or matrix type (`None` for others).
pub(crate) fn components(t: &GlType) -> Option<u32> {
    match t {
        GlType::Scalar(_) => Some(1),
        GlType::Vector(_, n) => Some(u32::from(*n)),
        GlType::Matrix { cols, rows, .. } => Some(u32::from(*cols) * u32::from(*rows)),
        _ => None,
    }
}

/// A swizzle's component indices (at most four, from one set of `xyzw`, `rgba`, `stpq`).
pub(crate) fn swizzle(text: &str, size: u8) -> Result<([u8; 4], u8), String> {
    if text.len() > 4 {
        return Err(format!("`.{text}` selects more than four components"));
    }
    let sets = ["xyzw", "rgba", "stpq"];
    let first = text.chars().next().unwrap_or('x');
    let Some(set) = sets.iter().find(|s| s.contains(first)) else { return Err(format!("`{text}` is not a swizzle")) };
    let mut out = [0u8; 4];
    for (k, c) in text.chars().enumerate() {
        let Some(i) = set.find(c) else {
            return Err(if sets.iter().any(|s| s.contains(c)) {
                format!("`.{text}` mixes component names from different sets")
            } else {
                format!("`{c}` in `.{text}` is not a component name")
            });
        };
        if i as u8 >= size {
            return Err(format!("`.{text}`: the vector has {size} components, `{c}` is component {}", i + 1));
        }
        out[k] = i as u8;
    }
    Ok((out, text.len() as u8))
}

#[cfg(test)]
mod every_operator;

#[cfg(test)]
mod tests {
    use super::*;

    fn t(k: &str) -> GlType {
        GlType::from_keyword(k).unwrap_or(GlType::Void)
    }

    #[test]
    fn conversions_by_version() {
        assert!(!converts(&t("int"), &t("float"), Lang::plain(110)));
        assert!(converts(&t("int"), &t("float"), Lang::plain(120)));
        assert!(!converts(&t("uint"), &t("float"), Lang::plain(120)));
        assert!(converts(&t("uvec3"), &t("vec3"), Lang::plain(130)));
        assert!(!converts(&t("int"), &t("uint"), Lang::plain(330)));
        assert!(converts(&t("int"), &t("uint"), Lang::plain(400)));
        assert!(!converts(&t("float"), &t("int"), Lang::plain(400)));
    }

    #[test]
    fn operators() {
        assert_eq!(binary(BinOp::Mul, &t("mat4"), &t("vec4"), Lang::plain(330)), Ok(t("vec4")));
        assert_eq!(binary(BinOp::Mul, &t("vec3"), &t("mat3"), Lang::plain(330)), Ok(t("vec3")));
        assert_eq!(binary(BinOp::Mul, &t("mat2x3"), &t("mat3x2"), Lang::plain(330)), Ok(t("mat3")));
        assert!(binary(BinOp::Mul, &t("mat3"), &t("vec4"), Lang::plain(330)).is_err());
        assert_eq!(binary(BinOp::Add, &t("vec3"), &t("int"), Lang::plain(330)), Ok(t("vec3")));
        assert!(binary(BinOp::Add, &t("vec3"), &t("int"), Lang::plain(110)).is_err());
        assert_eq!(binary(BinOp::Mod, &t("ivec3"), &t("int"), Lang::plain(330)), Ok(t("ivec3")));
        assert!(binary(BinOp::Mod, &t("ivec3"), &t("int"), Lang::plain(120)).is_err());
        assert!(binary(BinOp::Mod, &t("vec3"), &t("float"), Lang::plain(330)).is_err());
        assert_eq!(binary(BinOp::Lt, &t("int"), &t("float"), Lang::plain(330)), Ok(t("bool")));
        assert!(binary(BinOp::Lt, &t("vec2"), &t("vec2"), Lang::plain(330)).is_err());
        assert!(binary(BinOp::Add, &t("vec2"), &t("vec3"), Lang::plain(330)).is_err());
        assert_eq!(swizzle("zyx", 3), Ok(([2, 1, 0, 0], 3)));
        assert!(swizzle("w", 3).is_err());
        assert!(swizzle("xg", 4).is_err());
    }
}
