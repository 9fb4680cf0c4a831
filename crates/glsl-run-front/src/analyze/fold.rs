//! The values of constant expressions, computed on the AST as GL computes them: literals,
//! `const` variables and `gl_Max*` constants, operators (componentwise, with scalars spread
//! over vectors), constructors, indexing and swizzles, and the built-in functions GLSL allows in
//! constant expressions. Integer arithmetic wraps at 32 bits; float results follow IEEE 754
//! (`inversesqrt(0.0)` is +∞, as GL folds it, not an error).

use super::check::{Checker, Ref};
use crate::ast::{BinOp, Callee, ExprId, ExprKind, UnOp};
use crate::consteval::{Num, Value};
use crate::types::{GlType, Scalar};

fn scalar_ty(t: &GlType) -> Option<Scalar> {
    match t {
        GlType::Scalar(s) | GlType::Vector(s, _) => Some(*s),
        GlType::Matrix { .. } => Some(Scalar::Float),
        GlType::Array(e, _) => scalar_ty(e),
        _ => None,
    }
}

fn as_f64(n: Num) -> f64 {
    match n {
        Num::F(v) => v,
        Num::I(v) => v as f64,
        Num::U(v) => v as f64,
        Num::B(b) => f64::from(u8::from(b)),
    }
}

fn as_i64(n: Num) -> i64 {
    match n {
        Num::F(v) => v as i64,
        Num::I(v) => v,
        Num::U(v) => v as u32 as i32 as i64,
        Num::B(b) => i64::from(b),
    }
}

fn as_u64(n: Num) -> u64 {
    match n {
        Num::F(v) => v as u32 as u64,
        Num::I(v) => v as u32 as u64,
        Num::U(v) => v,
        Num::B(b) => u64::from(b),
    }
}

fn convert(n: Num, to: Scalar) -> Num {
    match to {
        Scalar::Float | Scalar::Double => Num::F(as_f64(n)),
        Scalar::Int => Num::I(as_i64(n) as i32 as i64),
        Scalar::Uint => Num::U(as_u64(n) as u32 as u64),
        Scalar::Bool => Num::B(match n {
            Num::F(v) => v != 0.0,
            Num::I(v) => v != 0,
            Num::U(v) => v != 0,
            Num::B(b) => b,
        }),
    }
}

/// `v` converted componentwise to the scalar kind of `ty`, with `ty`.
fn retype(v: Value, ty: &GlType) -> Option<Value> {
    let s = scalar_ty(ty)?;
    Some(Value { ty: ty.clone(), data: v.data.into_iter().map(|n| convert(n, s)).collect() })
}

pub(crate) fn value(c: &Checker<'_, '_, '_>, e: ExprId) -> Option<Value> {
    let ast = c.ast();
    let out = c.checked();
    let ex = ast.expr(e);
    // Copied only into a value found (most expressions checked for one are not constant).
    let ty = out.ty(e)?;
    match ex.kind {
        ExprKind::Int { value, unsigned } => {
            Some(Value { ty: ty.clone(), data: vec![if unsigned { Num::U(value & 0xffff_ffff) } else { Num::I(value as u32 as i32 as i64) }] })
        }
        ExprKind::Float { value, .. } => Some(Value { ty: ty.clone(), data: vec![Num::F(value as f32 as f64)] }),
        ExprKind::Bool(b) => Some(Value { ty: ty.clone(), data: vec![Num::B(b)] }),
        ExprKind::Ident(tok) => match out.reference(e) {
            Ref::Local(id) => out.locals[id as usize].value.clone(),
            Ref::Global => c.global_value(c.token_text(tok)).cloned(),
            Ref::Builtin => super::builtins::constant(c.token_text(tok)).map(|(v, _)| Value { ty: ty.clone(), data: vec![Num::I(v)] }),
            _ => None,
        },
        ExprKind::Unary(op, a) => {
            let v = value(c, a)?;
            let data = v
                .data
                .iter()
                .map(|n| match (op, *n) {
                    (UnOp::Neg, Num::F(x)) => Some(Num::F(-x)),
                    (UnOp::Neg, Num::I(x)) => Some(Num::I((x as i32).wrapping_neg() as i64)),
                    (UnOp::Neg, Num::U(x)) => Some(Num::U((x as u32).wrapping_neg() as u64)),
                    (UnOp::Plus, n) => Some(n),
                    (UnOp::Not, Num::B(b)) => Some(Num::B(!b)),
                    (UnOp::BitNot, Num::I(x)) => Some(Num::I(!(x as i32) as i64)),
                    (UnOp::BitNot, Num::U(x)) => Some(Num::U(!(x as u32) as u64)),
                    _ => None,
                })
                .collect::<Option<Vec<Num>>>()?;
            Some(Value { ty: ty.clone(), data })
        }
        ExprKind::Binary(op, a, b) => binary(op, value(c, a)?, value(c, b)?, ty.clone()),
        ExprKind::Ternary(k, a, b) => {
            let cond = value(c, k)?;
            let chosen = if matches!(cond.data.first(), Some(Num::B(true))) { a } else { b };
            retype(value(c, chosen)?, ty)
        }
        ExprKind::Index(base, index) => {
            let v = value(c, base)?;
            let i = as_i64(*value(c, index)?.data.first()?);
            let per = (v.data.len() as i64).checked_div(match &v.ty {
                GlType::Array(_, n) => i64::from(*n),
                GlType::Vector(_, n) => i64::from(*n),
                GlType::Matrix { cols, .. } => i64::from(*cols),
                _ => return None,
            })?;
            if i < 0 || per <= 0 {
                return None;
            }
            let start = (i * per) as usize;
            let data = v.data.get(start..start + per as usize)?.to_vec();
            Some(Value { ty: ty.clone(), data })
        }
        ExprKind::Field { base, .. } => {
            let v = value(c, base)?;
            match out.reference(e) {
                Ref::Swizzle(comps, n) => {
                    Some(Value { ty: ty.clone(), data: comps[..n as usize].iter().map(|k| v.data.get(*k as usize).copied()).collect::<Option<Vec<Num>>>()? })
                }
                Ref::Member(i) => {
                    let GlType::Struct(sname) = &v.ty else { return None };
                    let def = c.struct_def_pub(sname)?;
                    let structs = c.structs();
                    let start: usize = def.members[..i as usize].iter().map(|m| m.ty.component_count(structs)).sum();
                    let len = def.members[i as usize].ty.component_count(structs);
                    Some(Value { ty: ty.clone(), data: v.data.get(start..start + len)?.to_vec() })
                }
                _ => None,
            }
        }
        ExprKind::Length(base) => match out.ty(base)? {
            GlType::Array(_, n) => Some(Value { ty: ty.clone(), data: vec![Num::I(i64::from(*n))] }),
            _ => None,
        },
        ExprKind::Call { callee, args } => {
            let args: Vec<Value> = ast.list(args).iter().map(|a| value(c, *a)).collect::<Option<Vec<_>>>()?;
            match (callee, out.reference(e)) {
                (_, Ref::Construct) => construct(ty, args, c.structs()),
                (Callee::Name(t), Ref::BuiltinCall(_)) => crate::consteval::builtin(c.token_text(t), ty, &args),
                _ => None,
            }
        }
        ExprKind::Assign { .. } | ExprKind::Comma(..) => None,
    }
}

/// Componentwise `a op b` with a scalar spread over the other side; matrix products as
/// linear algebra.
fn binary(op: BinOp, a: Value, b: Value, ty: GlType) -> Option<Value> {
    use BinOp::*;
    if matches!(op, Eq | Ne) {
        let same = a.data.len() == b.data.len()
            && a.data.iter().zip(&b.data).all(|(x, y)| as_f64(*x) == as_f64(*y) || (matches!((x, y), (Num::B(p), Num::B(q)) if p == q)));
        return Some(Value { ty, data: vec![Num::B(if op == Eq { same } else { !same })] });
    }
    if matches!(op, And | Or | Xor) {
        let (Some(Num::B(x)), Some(Num::B(y))) = (a.data.first(), b.data.first()) else { return None };
        let r = match op {
            And => *x && *y,
            Or => *x || *y,
            _ => x != y,
        };
        return Some(Value { ty, data: vec![Num::B(r)] });
    }
    if op == Mul
        && (matches!(a.ty, GlType::Matrix { .. }) || matches!(b.ty, GlType::Matrix { .. }))
        && !(matches!(a.ty, GlType::Scalar(_)) || matches!(b.ty, GlType::Scalar(_)))
    {
        return linear_product(a, b, ty);
    }
    let s = match op {
        Lt | Gt | Le | Ge => {
            let (x, y) = (*a.data.first()?, *b.data.first()?);
            let (p, q) = (as_f64(x), as_f64(y));
            let r = match op {
                Lt => p < q,
                Gt => p > q,
                Le => p <= q,
                _ => p >= q,
            };
            return Some(Value { ty, data: vec![Num::B(r)] });
        }
        _ => scalar_ty(&ty)?,
    };
    let n = a.data.len().max(b.data.len());
    let get = |v: &Value, i: usize| if v.data.len() == 1 { v.data[0] } else { v.data.get(i).copied().unwrap_or(Num::I(0)) };
    let mut data = Vec::with_capacity(n);
    for i in 0..n {
        let (x, y) = (convert(get(&a, i), s), convert(get(&b, i), s));
        let r = match (x, y) {
            (Num::F(p), Num::F(q)) => Num::F(match op {
                Add => p + q,
                Sub => p - q,
                Mul => p * q,
                Div => p / q,
                _ => return None,
            } as f32 as f64),
            (Num::I(p), Num::I(q)) => {
                let (p, q) = (p as i32, q as i32);
                Num::I(match op {
                    Add => p.wrapping_add(q),
                    Sub => p.wrapping_sub(q),
                    Mul => p.wrapping_mul(q),
                    // By zero: undefined in GLSL; Mesa's constant folding gives 0.
                    Div => p.checked_div(q).unwrap_or(0),
                    Mod => p.checked_rem(q).unwrap_or(0),
                    Shl => p.wrapping_shl(q as u32),
                    Shr => p.wrapping_shr(q as u32),
                    BitAnd => p & q,
                    BitOr => p | q,
                    BitXor => p ^ q,
                    _ => return None,
                } as i64)
            }
            (Num::U(p), Num::U(q)) => {
                let (p, q) = (p as u32, q as u32);
                Num::U(match op {
                    Add => p.wrapping_add(q),
                    Sub => p.wrapping_sub(q),
                    Mul => p.wrapping_mul(q),
                    Div => p.checked_div(q).unwrap_or(0),
                    Mod => p.checked_rem(q).unwrap_or(0),
                    Shl => p.wrapping_shl(q),
                    Shr => p.wrapping_shr(q),
                    BitAnd => p & q,
                    BitOr => p | q,
                    BitXor => p ^ q,
                    _ => return None,
                } as u64)
            }
            _ => return None,
        };
        data.push(r);
    }
    Some(Value { ty, data })
}

fn linear_product(a: Value, b: Value, ty: GlType) -> Option<Value> {
    let dims = |t: &GlType| match t {
        GlType::Matrix { cols, rows, .. } => Some((*cols as usize, *rows as usize)),
        GlType::Vector(_, n) => Some((1, *n as usize)),
        _ => None,
    };
    let (fa, fb): (Vec<f64>, Vec<f64>) = (a.data.iter().map(|n| as_f64(*n)).collect(), b.data.iter().map(|n| as_f64(*n)).collect());
    let out: Vec<f64> = match (&a.ty, &b.ty) {
        (GlType::Matrix { .. }, GlType::Vector(..)) => {
            let (c, r) = dims(&a.ty)?;
            (0..r).map(|i| (0..c).map(|k| fa[k * r + i] * fb[k]).sum()).collect()
        }
        (GlType::Vector(..), GlType::Matrix { .. }) => {
            let (c, r) = dims(&b.ty)?;
            (0..c).map(|j| (0..r).map(|k| fa[k] * fb[j * r + k]).sum()).collect()
        }
        _ => {
            let (ca, ra) = dims(&a.ty)?;
            let (cb, _) = dims(&b.ty)?;
            let mut m = vec![0.0; cb * ra];
            for j in 0..cb {
                for i in 0..ra {
                    m[j * ra + i] = (0..ca).map(|k| fa[k * ra + i] * fb[j * ca + k]).sum();
                }
            }
            m
        }
    };
    Some(Value { ty, data: out.into_iter().map(|x| Num::F(x as f32 as f64)).collect() })
}

fn construct(ty: &GlType, args: Vec<Value>, structs: &crate::types::Structs) -> Option<Value> {
    match ty {
        GlType::Scalar(s) => Some(Value { ty: ty.clone(), data: vec![convert(*args.first()?.data.first()?, *s)] }),
        GlType::Vector(s, n) => {
            let n = usize::from(*n);
            if args.len() == 1 && args[0].data.len() == 1 {
                return Some(Value { ty: ty.clone(), data: vec![convert(args[0].data[0], *s); n] });
            }
            let data: Vec<Num> = args.iter().flat_map(|a| a.data.iter().copied()).take(n).map(|x| convert(x, *s)).collect();
            (data.len() == n).then(|| Value { ty: ty.clone(), data })
        }
        GlType::Matrix { cols, rows, .. } => {
            let (c, r) = (usize::from(*cols), usize::from(*rows));
            if args.len() == 1 && args[0].data.len() == 1 {
                let d = as_f64(args[0].data[0]);
                return Some(Value { ty: ty.clone(), data: (0..c * r).map(|i| Num::F(if i % r == i / r { d } else { 0.0 })).collect() });
            }
            if let [m] = args.as_slice()
                && let GlType::Matrix { cols: mc, rows: mr, .. } = m.ty
            {
                let (mc, mr) = (usize::from(mc), usize::from(mr));
                let data = (0..c * r)
                    .map(|i| {
                        let (j, k) = (i / r, i % r);
                        Num::F(if j < mc && k < mr {
                            as_f64(m.data[j * mr + k])
                        } else if j == k {
                            1.0
                        } else {
                            0.0
                        })
                    })
                    .collect();
                return Some(Value { ty: ty.clone(), data });
            }
            let data: Vec<Num> = args.iter().flat_map(|a| a.data.iter().copied()).take(c * r).map(|x| Num::F(as_f64(x))).collect();
            (data.len() == c * r).then(|| Value { ty: ty.clone(), data })
        }
        GlType::Struct(name) => {
            let def = structs.get(name)?;
            let mut data = Vec::new();
            for (m, a) in def.members.iter().zip(args) {
                data.extend(retype(a, &m.ty)?.data);
            }
            Some(Value { ty: ty.clone(), data })
        }
        GlType::Array(el, _) => {
            let mut data = Vec::new();
            for a in args {
                data.extend(retype(a, el)?.data);
            }
            Some(Value { ty: ty.clone(), data })
        }
        _ => None,
    }
}
