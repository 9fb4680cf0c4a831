//! Constant expressions that glsl-run itself must know the value of: array sizes (for layout and
//! locations), `const` globals they refer to, and uniform initializers (which OpenGL applies at
//! link time and glsl-run reports as defaults in the reflection).
//!
//! Covers literals, constructors (vectors, matrices, structs, arrays), `const` names, unary and
//! arithmetic operators, comparisons, swizzles and constant indexing: what initializers in
//! course shaders use. Anything else is an error naming the token, never a guess.

use crate::lex::Kind;
use crate::pp::Tok;
use crate::source::Span;
use crate::types::{GlType, Scalar, Structs};
use rustc_hash::FxHashMap;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Num {
    F(f64),
    I(i64),
    U(u64),
    B(bool),
}

impl Num {
    fn as_i64(self) -> i64 {
        match self {
            Num::F(v) => v as i64,
            Num::I(v) => v,
            Num::U(v) => v as u32 as i32 as i64,
            Num::B(b) => i64::from(b),
        }
    }
    fn as_f64(self) -> f64 {
        match self {
            Num::F(v) => v,
            Num::I(v) => v as f64,
            Num::U(v) => v as f64,
            Num::B(b) => f64::from(u8::from(b)),
        }
    }
    fn convert(self, to: Scalar) -> Num {
        match to {
            Scalar::Float | Scalar::Double => Num::F(self.as_f64()),
            Scalar::Int => Num::I(match self {
                Num::F(v) => v as i64,
                Num::I(v) => v,
                Num::U(v) => v as i32 as i64,
                Num::B(b) => i64::from(b),
            }),
            Scalar::Uint => Num::U(match self {
                Num::F(v) => v as u64,
                Num::I(v) => v as u32 as u64,
                Num::U(v) => v,
                Num::B(b) => u64::from(b),
            }),
            Scalar::Bool => Num::B(match self {
                Num::F(v) => v != 0.0,
                Num::I(v) => v != 0,
                Num::U(v) => v != 0,
                Num::B(b) => b,
            }),
        }
    }
    pub fn to_json(self) -> serde_json::Value {
        match self {
            Num::F(v) => serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, serde_json::Value::Number),
            Num::I(v) => v.into(),
            Num::U(v) => v.into(),
            Num::B(b) => b.into(),
        }
    }
}

/// A constant: its GL type and its components flattened (matrices column by column, arrays
/// element by element, structs member by member).
#[derive(Clone, Debug, PartialEq)]
pub struct Value {
    pub ty: GlType,
    pub data: Vec<Num>,
}

pub(crate) type Env = FxHashMap<crate::types::Name, Value>;
pub(crate) type EvalResult<T> = Result<T, (Span, String)>;

/// Evaluates `toks` as one constant expression.
pub(crate) fn eval(toks: &[Tok<'_>], env: &Env, structs: &Structs) -> EvalResult<Value> {
    let mut p = Eval { toks, pos: 0, env, structs, depth: 0 };
    let v = p.expr(0)?;
    if let Some(t) = toks.get(p.pos) {
        return Err((t.span, format!("unexpected `{}` in a constant expression", t.text)));
    }
    Ok(v)
}

/// Most elements in one array dimension (and in all dimensions of one array together): Tint's
/// limit for WebGPU, and far more than any uniform block or local variable glsl-run accepts can
/// hold (see `limits.rs`).
pub(crate) const MAX_ARRAY_ELEMENTS: u64 = 65_535;

/// Evaluates an array size: a positive integer constant.
pub(crate) fn eval_size(toks: &[Tok<'_>], env: &Env, structs: &Structs, span: Span) -> EvalResult<u32> {
    if toks.is_empty() {
        return Err((span, "array size is missing".into()));
    }
    let v = eval(toks, env, structs)?;
    let n = match (&v.ty, v.data.first()) {
        (GlType::Scalar(Scalar::Int), Some(Num::I(n))) => *n,
        (GlType::Scalar(Scalar::Uint), Some(Num::U(n))) => *n as i64,
        _ => return Err((span, format!("array size must be an integer constant, found {}", v.ty))),
    };
    if n <= 0 {
        return Err((span, format!("array size must be greater than zero, found {n}")));
    }
    if n as u64 > MAX_ARRAY_ELEMENTS {
        return Err((span, format!("array size {n} is too large (glsl-run allows arrays of up to {} elements)", MAX_ARRAY_ELEMENTS)));
    }
    Ok(n as u32)
}

/// Converts `v` to type `to` as GLSL's implicit conversions allow (int/uint to float, int to
/// uint); `None` if the shapes differ or the conversion is not implicit.
pub(crate) fn convert_implicit(v: &Value, to: &GlType, structs: &Structs) -> Option<Value> {
    if &v.ty == to {
        return Some(v.clone());
    }
    let same_shape = match (&v.ty, to) {
        (GlType::Scalar(_), GlType::Scalar(_)) => true,
        (GlType::Vector(_, a), GlType::Vector(_, b)) => a == b,
        (GlType::Matrix { cols: c1, rows: r1, .. }, GlType::Matrix { cols: c2, rows: r2, .. }) => c1 == c2 && r1 == r2,
        (GlType::Array(_, a), GlType::Array(_, b)) => a == b && v.ty.component_count(structs) == to.component_count(structs),
        _ => false,
    };
    let (from_s, to_s) = (v.ty.scalar()?, to.scalar()?);
    let ok =
        matches!((from_s, to_s), (Scalar::Int | Scalar::Uint, Scalar::Float | Scalar::Double) | (Scalar::Int, Scalar::Uint) | (Scalar::Float, Scalar::Double));
    (same_shape && ok).then(|| Value { ty: to.clone(), data: v.data.iter().map(|n| n.convert(to_s)).collect() })
}

struct Eval<'t, 'a, 'e> {
    toks: &'t [Tok<'a>],
    pos: usize,
    env: &'e Env,
    structs: &'e Structs,
    depth: usize,
}

fn prec(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "^^" => 2,
        "&&" => 3,
        "==" | "!=" => 4,
        "<" | ">" | "<=" | ">=" => 5,
        "+" | "-" => 6,
        "*" | "/" | "%" => 7,
        _ => return None,
    })
}

impl Eval<'_, '_, '_> {
    fn here(&self) -> Span {
        self.toks.get(self.pos).or(self.toks.last()).map_or(Span::default(), |t| t.span)
    }
    fn peek(&self) -> Option<&str> {
        self.toks.get(self.pos).map(|t| t.text)
    }
    /// A call's arguments after its `(`, up to and including the `)`.
    fn arguments(&mut self) -> EvalResult<Vec<Value>> {
        let mut args = Vec::new();
        if self.peek() != Some(")") {
            loop {
                args.push(self.expr(0)?);
                if self.peek() == Some(",") {
                    self.pos += 1;
                    continue;
                }
                break;
            }
        }
        self.expect(")")?;
        Ok(args)
    }

    fn expect(&mut self, s: &str) -> EvalResult<()> {
        if self.peek() == Some(s) {
            self.pos += 1;
            Ok(())
        } else {
            let found = self.peek().map_or("the end".to_string(), |t| format!("`{t}`"));
            Err((self.here(), format!("expected `{s}` in a constant expression, found {found}")))
        }
    }

    fn expr(&mut self, min: u8) -> EvalResult<Value> {
        self.depth += 1;
        if self.depth > 256 {
            return Err((self.here(), "constant expression nested too deeply".into()));
        }
        let mut lhs = self.unary()?;
        while let Some(op) = self.peek().map(str::to_string) {
            let Some(p) = prec(&op) else { break };
            if p < min {
                break;
            }
            let span = self.here();
            self.pos += 1;
            let rhs = self.expr(p + 1)?;
            lhs = binary(&op, &lhs, &rhs).ok_or_else(|| (span, format!("cannot apply `{op}` to {} and {}", lhs.ty, rhs.ty)))?;
        }
        // `c ? a : b`, right-associative and below every binary operator.
        if min == 0 && self.peek() == Some("?") {
            let span = self.here();
            self.pos += 1;
            let a = self.expr(0)?;
            self.expect(":")?;
            let b = self.expr(0)?;
            lhs = match (&lhs.ty, lhs.data.as_slice()) {
                (GlType::Scalar(Scalar::Bool), [Num::B(c)]) if a.ty == b.ty => {
                    if *c {
                        a
                    } else {
                        b
                    }
                }
                (GlType::Scalar(Scalar::Bool), _) => return Err((span, format!("the two sides of `?:` have types {} and {}", a.ty, b.ty))),
                _ => return Err((span, format!("the condition of `?:` is a {}, not a bool", lhs.ty))),
            };
        }
        self.depth -= 1;
        Ok(lhs)
    }

    fn unary(&mut self) -> EvalResult<Value> {
        let span = self.here();
        match self.peek() {
            Some("-") => {
                self.pos += 1;
                let v = self.unary()?;
                let data = v
                    .data
                    .iter()
                    .map(|n| match *n {
                        Num::F(x) => Ok(Num::F(-x)),
                        Num::I(x) => Ok(Num::I(x.wrapping_neg())),
                        Num::U(x) => Ok(Num::U((x as u32).wrapping_neg() as u64)),
                        Num::B(_) => Err((span, "cannot negate a bool".to_string())),
                    })
                    .collect::<EvalResult<Vec<_>>>()?;
                Ok(Value { ty: v.ty, data })
            }
            Some("+") => {
                self.pos += 1;
                self.unary()
            }
            Some("!") => {
                self.pos += 1;
                let v = self.unary()?;
                match (&v.ty, v.data.as_slice()) {
                    (GlType::Scalar(Scalar::Bool), [Num::B(b)]) => Ok(Value { ty: v.ty.clone(), data: vec![Num::B(!b)] }),
                    _ => Err((span, format!("`!` needs a bool, found {}", v.ty))),
                }
            }
            _ => self.postfix(),
        }
    }

    fn postfix(&mut self) -> EvalResult<Value> {
        let mut v = self.primary()?;
        loop {
            match self.peek() {
                Some(".") => {
                    self.pos += 1;
                    let t = self.toks.get(self.pos).ok_or_else(|| (self.here(), "expected a swizzle".to_string()))?;
                    let span = t.span;
                    let sw = t.text.to_string();
                    self.pos += 1;
                    // `a.length()` of an array, and a struct's member.
                    if sw == "length" && self.peek() == Some("(") && self.toks.get(self.pos + 1).is_some_and(|t| t.is(")")) {
                        let GlType::Array(_, n) = v.ty else { return Err((span, format!("`.length()` applies to arrays, not {}", v.ty))) };
                        self.pos += 2;
                        v = Value { ty: GlType::INT, data: vec![Num::I(i64::from(n))] };
                        continue;
                    }
                    if let GlType::Struct(name) = &v.ty {
                        let def = self.structs.get(name.as_str()).ok_or_else(|| (span, format!("unknown struct `{name}`")))?;
                        let mut start = 0;
                        let mut found = None;
                        for m in &def.members {
                            let k = m.ty.component_count(self.structs);
                            if m.name == sw.as_str() {
                                found = Some(Value { ty: m.ty.clone(), data: v.data.get(start..start + k).map(<[Num]>::to_vec).unwrap_or_default() });
                                break;
                            }
                            start += k;
                        }
                        v = found.ok_or_else(|| (span, format!("`{name}` has no member `{sw}`")))?;
                        continue;
                    }
                    v = swizzle(&v, &sw).ok_or_else(|| (span, format!("`.{sw}` is not a valid swizzle of {}", v.ty)))?;
                }
                Some("[") => {
                    let span = self.here();
                    self.pos += 1;
                    let i = self.expr(0)?;
                    self.expect("]")?;
                    let idx = match i.data.as_slice() {
                        [Num::I(n)] => *n,
                        [Num::U(n)] => *n as i64,
                        _ => return Err((span, "index must be an integer".into())),
                    };
                    v = index(&v, idx, self.structs).ok_or_else(|| (span, format!("index {idx} is out of range for {}", v.ty)))?;
                }
                _ => return Ok(v),
            }
        }
    }

    fn primary(&mut self) -> EvalResult<Value> {
        let Some(t) = self.toks.get(self.pos) else {
            return Err((self.here(), "expected a constant value".into()));
        };
        let span = t.span;
        let text = t.text.to_string();
        self.pos += 1;
        match t.kind {
            Kind::Int => parse_int(&text).ok_or_else(|| (span, format!("invalid integer `{text}`"))),
            Kind::Float => {
                let s = text.trim_end_matches(['f', 'F']).trim_end_matches(['l', 'L']);
                s.parse::<f64>().map(|f| Value { ty: GlType::FLOAT, data: vec![Num::F(f)] }).map_err(|_| (span, format!("invalid number `{text}`")))
            }
            Kind::Punct if text == "(" => {
                let v = self.expr(0)?;
                self.expect(")")?;
                Ok(v)
            }
            Kind::Ident if text == "true" || text == "false" => Ok(Value { ty: GlType::Scalar(Scalar::Bool), data: vec![Num::B(text == "true")] }),
            Kind::Ident => {
                let ty = GlType::from_keyword(&text).or_else(|| self.structs.contains_key(&*text).then(|| GlType::Struct(crate::types::Name::from(&*text))));
                if let Some(mut ty) = ty {
                    // Array constructor: T[N](...) or T[](...)
                    let mut sized: Option<Option<u32>> = None;
                    if self.peek() == Some("[") {
                        self.pos += 1;
                        if self.peek() == Some("]") {
                            sized = Some(None);
                        } else {
                            let n = self.expr(0)?;
                            match n.data.as_slice() {
                                [Num::I(k)] if *k > 0 => sized = Some(Some(*k as u32)),
                                [Num::U(k)] if *k > 0 => sized = Some(Some(*k as u32)),
                                _ => return Err((span, "array size must be a positive integer".into())),
                            }
                        }
                        self.expect("]")?;
                    }
                    self.expect("(")?;
                    let args = self.arguments()?;
                    if let Some(n) = sized {
                        let n = n.unwrap_or(args.len() as u32);
                        if args.len() as u32 != n {
                            return Err((span, format!("array constructor needs {n} elements, found {}", args.len())));
                        }
                        let mut data = Vec::new();
                        for a in &args {
                            let a = convert_implicit(a, &ty, self.structs)
                                .ok_or_else(|| (span, format!("array element of type {} where {ty} is expected", a.ty)))?;
                            data.extend(a.data);
                        }
                        ty = GlType::Array(Box::new(ty), n);
                        return Ok(Value { ty, data });
                    }
                    return construct(&ty, &args, self.structs).map_err(|m| (span, m));
                }
                if let Some((v, _)) = gl_constant(&text) {
                    return Ok(Value { ty: GlType::INT, data: vec![Num::I(v)] });
                }
                if self.peek() == Some("(") && !self.env.contains_key(&*text) {
                    self.pos += 1;
                    let args = self.arguments()?;
                    let ty = builtin_result(&text, &args).ok_or_else(|| (span, format!("`{text}(...)` is not a constant glsl-run can evaluate here")))?;
                    return builtin(&text, &ty, &args).ok_or_else(|| (span, format!("`{text}(...)` is not a constant glsl-run can evaluate here")));
                }
                match self.env.get(&*text) {
                    Some(v) => Ok(v.clone()),
                    None => Err((span, format!("`{text}` is not a constant glsl-run can evaluate here"))),
                }
            }
            _ => Err((span, format!("unexpected `{text}` in a constant expression"))),
        }
    }
}

fn parse_int(text: &str) -> Option<Value> {
    let (v, unsigned) = crate::lex::int_literal(text).ok()?;
    // Wider than 32 bits: its low 32 bits (an error from GLSL 1.30 on, which the parser reports).
    let v = v & u64::from(u32::MAX);
    Some(if unsigned {
        Value { ty: GlType::Scalar(Scalar::Uint), data: vec![Num::U(v)] }
    } else {
        Value { ty: GlType::INT, data: vec![Num::I(v as u32 as i32 as i64)] }
    })
}

fn swizzle(v: &Value, sw: &str) -> Option<Value> {
    let (s, n) = match v.ty {
        GlType::Vector(s, n) => (s, n),
        GlType::Scalar(s) => (s, 1),
        _ => return None,
    };
    let idx: Option<Vec<usize>> = sw
        .chars()
        .map(|c| {
            let i = "xyzw".find(c).or_else(|| "rgba".find(c)).or_else(|| "stpq".find(c))?;
            (i < usize::from(n)).then_some(i)
        })
        .collect();
    let idx = idx?;
    if idx.is_empty() || idx.len() > 4 {
        return None;
    }
    let data = idx.iter().map(|&i| v.data[i]).collect();
    let ty = if idx.len() == 1 { GlType::Scalar(s) } else { GlType::Vector(s, idx.len() as u8) };
    Some(Value { ty, data })
}

fn index(v: &Value, i: i64, structs: &Structs) -> Option<Value> {
    let (elem, n) = match &v.ty {
        GlType::Array(e, n) => ((**e).clone(), *n as i64),
        GlType::Vector(s, n) => (GlType::Scalar(*s), i64::from(*n)),
        GlType::Matrix { cols, rows, double } => {
            let s = if *double { Scalar::Double } else { Scalar::Float };
            (GlType::Vector(s, *rows), i64::from(*cols))
        }
        _ => return None,
    };
    if i < 0 || i >= n {
        return None;
    }
    let k = elem.component_count(structs);
    let start = i as usize * k;
    Some(Value { ty: elem, data: v.data.get(start..start + k)?.to_vec() })
}

fn binary(op: &str, a: &Value, b: &Value) -> Option<Value> {
    use GlType as T;
    if matches!(op, "&&" | "||" | "^^") {
        let (Num::B(x), Num::B(y)) = (a.data.first()?, b.data.first()?) else { return None };
        let r = match op {
            "&&" => *x && *y,
            "||" => *x || *y,
            _ => x != y,
        };
        return Some(Value { ty: T::Scalar(Scalar::Bool), data: vec![Num::B(r)] });
    }
    // Implicit conversion of the operands to a common scalar kind.
    let (sa, sb) = (a.ty.scalar()?, b.ty.scalar()?);
    let common = if sa == sb {
        sa
    } else if matches!(sa, Scalar::Float | Scalar::Double) || matches!(sb, Scalar::Float | Scalar::Double) {
        Scalar::Float
    } else if sa == Scalar::Uint || sb == Scalar::Uint {
        Scalar::Uint
    } else {
        return None;
    };
    let conv = |v: &Value| -> Vec<Num> { v.data.iter().map(|n| n.convert(common)).collect() };
    let (da, db) = (conv(a), conv(b));
    if matches!(op, "==" | "!=") {
        if a.data.len() != b.data.len() {
            return None;
        }
        let eq = da.iter().zip(&db).all(|(x, y)| x == y);
        return Some(Value { ty: T::Scalar(Scalar::Bool), data: vec![Num::B(eq == (op == "=="))] });
    }
    if matches!(op, "<" | ">" | "<=" | ">=") {
        if da.len() != 1 || db.len() != 1 {
            return None;
        }
        let (x, y) = (da[0].as_f64(), db[0].as_f64());
        let r = match op {
            "<" => x < y,
            ">" => x > y,
            "<=" => x <= y,
            _ => x >= y,
        };
        return Some(Value { ty: T::Scalar(Scalar::Bool), data: vec![Num::B(r)] });
    }
    if matches!(a.ty, T::Matrix { .. }) && matches!(b.ty, T::Matrix { .. } | T::Vector(..)) && op == "*" {
        return None; // linear algebra is not needed by initializers
    }
    // Component-wise with scalar broadcast.
    let ty_of = |v: &Value| match &v.ty {
        T::Scalar(_) => T::Scalar(common),
        T::Vector(_, n) => T::Vector(common, *n),
        other => other.clone(),
    };
    let (ty, n) = if da.len() == 1 {
        (ty_of(b), db.len())
    } else if db.len() == 1 || da.len() == db.len() {
        (ty_of(a), da.len())
    } else {
        return None;
    };
    let get = |d: &[Num], i: usize| if d.len() == 1 { d[0] } else { d[i] };
    let mut data = Vec::with_capacity(n);
    for i in 0..n {
        let (x, y) = (get(&da, i), get(&db, i));
        let r = match (x, y) {
            (Num::F(x), Num::F(y)) => Num::F(match op {
                "+" => x + y,
                "-" => x - y,
                "*" => x * y,
                "/" => x / y,
                _ => return None,
            }),
            (Num::I(x), Num::I(y)) => {
                let (x, y) = (x as i32, y as i32);
                Num::I(i64::from(match op {
                    "+" => x.wrapping_add(y),
                    "-" => x.wrapping_sub(y),
                    "*" => x.wrapping_mul(y),
                    "/" if y != 0 => x.wrapping_div(y),
                    "%" if y != 0 => x.wrapping_rem(y),
                    _ => return None,
                }))
            }
            (Num::U(x), Num::U(y)) => {
                let (x, y) = (x as u32, y as u32);
                Num::U(u64::from(match op {
                    "+" => x.wrapping_add(y),
                    "-" => x.wrapping_sub(y),
                    "*" => x.wrapping_mul(y),
                    "/" if y != 0 => x / y,
                    "%" if y != 0 => x % y,
                    _ => return None,
                }))
            }
            _ => return None,
        };
        data.push(r);
    }
    Some(Value { ty, data })
}

/// A constructor call `T(args...)` with GLSL's rules.
fn construct(ty: &GlType, args: &[Value], structs: &Structs) -> Result<Value, String> {
    match ty {
        GlType::Scalar(s) => {
            let a = args.first().ok_or_else(|| format!("{ty}() needs an argument"))?;
            let n = *a.data.first().ok_or_else(|| format!("{ty}() needs a value"))?;
            Ok(Value { ty: ty.clone(), data: vec![n.convert(*s)] })
        }
        GlType::Vector(s, n) => {
            let n = usize::from(*n);
            if let [a] = args
                && a.data.len() == 1
            {
                return Ok(Value { ty: ty.clone(), data: vec![a.data[0].convert(*s); n] });
            }
            let flat: Vec<Num> = args.iter().flat_map(|a| a.data.iter().map(|x| x.convert(*s))).collect();
            if flat.len() < n {
                return Err(format!("{ty} constructor needs {n} components, found {}", flat.len()));
            }
            Ok(Value { ty: ty.clone(), data: flat[..n].to_vec() })
        }
        GlType::Matrix { cols, rows, .. } => {
            let (c, r) = (usize::from(*cols), usize::from(*rows));
            let s = Scalar::Float;
            if let [a] = args {
                if a.data.len() == 1 {
                    let d = a.data[0].convert(s);
                    let data = (0..c * r).map(|i| if i / r == i % r { d } else { Num::F(0.0) }).collect();
                    return Ok(Value { ty: ty.clone(), data });
                }
                if let GlType::Matrix { cols: c2, rows: r2, .. } = a.ty {
                    let (c2, r2) = (usize::from(c2), usize::from(r2));
                    let data = (0..c * r)
                        .map(|i| {
                            let (ci, ri) = (i / r, i % r);
                            if ci < c2 && ri < r2 { a.data[ci * r2 + ri] } else { Num::F(if ci == ri { 1.0 } else { 0.0 }) }
                        })
                        .collect();
                    return Ok(Value { ty: ty.clone(), data });
                }
            }
            let flat: Vec<Num> = args.iter().flat_map(|a| a.data.iter().map(|x| x.convert(s))).collect();
            if flat.len() != c * r {
                return Err(format!("{ty} constructor needs {} components, found {}", c * r, flat.len()));
            }
            Ok(Value { ty: ty.clone(), data: flat })
        }
        GlType::Struct(name) => {
            let def = structs.get(name).ok_or_else(|| format!("unknown struct `{name}`"))?;
            if def.members.len() != args.len() {
                return Err(format!("{name} constructor needs {} arguments, found {}", def.members.len(), args.len()));
            }
            let mut data = Vec::new();
            for (m, a) in def.members.iter().zip(args) {
                let v = convert_implicit(a, &m.ty, structs).ok_or_else(|| format!("member `{}` of {name} is {}, found {}", m.name, m.ty, a.ty))?;
                data.extend(v.data);
            }
            Ok(Value { ty: ty.clone(), data })
        }
        _ => Err(format!("{ty} cannot be constructed in a constant expression")),
    }
}

/// Implementation limits glsl-run reports: OpenGL 3.3's minimums, which WebGPU's defaults
/// hold (texture units, varyings, draw buffers), so a program sized by them fits.
const GL_CONSTANTS: [(&str, i64, u32); 41] = [
    ("gl_MaxLights", 8, 110),
    ("gl_MaxClipPlanes", 8, 110),
    ("gl_MaxTextureUnits", 2, 110),
    ("gl_MaxTextureCoords", 8, 110),
    ("gl_MaxVertexAttribs", 16, 110),
    ("gl_MaxVertexUniformComponents", 1024, 110),
    ("gl_MaxVaryingFloats", 60, 110),
    ("gl_MaxVaryingComponents", 60, 130),
    ("gl_MaxVertexTextureImageUnits", 16, 110),
    ("gl_MaxCombinedTextureImageUnits", 48, 110),
    ("gl_MaxTextureImageUnits", 16, 110),
    ("gl_MaxFragmentUniformComponents", 1024, 110),
    ("gl_MaxDrawBuffers", 8, 110),
    ("gl_MaxClipDistances", 8, 130),
    ("gl_MaxVertexOutputComponents", 64, 150),
    ("gl_MaxFragmentInputComponents", 128, 150),
    ("gl_MaxGeometryInputComponents", 64, 150),
    ("gl_MaxGeometryOutputComponents", 128, 150),
    ("gl_MaxGeometryTextureImageUnits", 16, 150),
    ("gl_MaxGeometryOutputVertices", 256, 150),
    ("gl_MaxGeometryTotalOutputComponents", 1024, 150),
    ("gl_MaxGeometryUniformComponents", 1024, 150),
    ("gl_MaxGeometryVaryingComponents", 64, 150),
    // GLSL 4.20's (Mesa declares them from there).
    ("gl_MinProgramTexelOffset", -8, 420),
    ("gl_MaxProgramTexelOffset", 7, 420),
    // GL 4.0's and 4.1's minimums.
    ("gl_MaxTessControlInputComponents", 128, 400),
    ("gl_MaxTessControlOutputComponents", 128, 400),
    ("gl_MaxTessControlTextureImageUnits", 16, 400),
    ("gl_MaxTessControlUniformComponents", 1024, 400),
    ("gl_MaxTessControlTotalOutputComponents", 4096, 400),
    ("gl_MaxTessEvaluationInputComponents", 128, 400),
    ("gl_MaxTessEvaluationOutputComponents", 128, 400),
    ("gl_MaxTessEvaluationTextureImageUnits", 16, 400),
    ("gl_MaxTessEvaluationUniformComponents", 1024, 400),
    ("gl_MaxTessPatchComponents", 120, 400),
    ("gl_MaxPatchVertices", 32, 400),
    ("gl_MaxTessGenLevel", 64, 400),
    ("gl_MaxViewports", 16, 410),
    ("gl_MaxVertexUniformVectors", 256, 410),
    ("gl_MaxFragmentUniformVectors", 256, 410),
    ("gl_MaxVaryingVectors", 15, 410),
];

/// The value of a `gl_Max*` constant, and the GLSL version that has it.
pub(crate) fn gl_constant(name: &str) -> Option<(i64, u32)> {
    if !name.starts_with("gl_M") {
        return None;
    }
    GL_CONSTANTS.iter().find(|c| c.0 == name).map(|c| (c.1, c.2))
}

/// The type of a built-in's result on these arguments, for the functions [`builtin`] folds
/// (the analysis knows it from the overload; array sizes are evaluated before it runs).
fn builtin_result(name: &str, args: &[Value]) -> Option<GlType> {
    let first = args.first()?;
    let widest = args.iter().map(|a| &a.ty).max_by_key(|t| t.component_count(&Structs::default())).unwrap_or(&first.ty);
    let any_float = args.iter().any(|a| a.ty.scalar() == Some(Scalar::Float));
    let integer_forms = matches!(name, "abs" | "sign" | "min" | "max" | "clamp");
    let scalar = if any_float || !integer_forms { Scalar::Float } else { first.ty.scalar()? };
    Some(match name {
        "length" | "distance" | "dot" => GlType::FLOAT,
        "cross" => GlType::Vector(Scalar::Float, 3),
        _ => match widest {
            GlType::Scalar(_) => GlType::Scalar(scalar),
            GlType::Vector(_, n) => GlType::Vector(scalar, *n),
            t @ GlType::Matrix { .. } => t.clone(),
            _ => return None,
        },
    })
}

/// The value of built-in function `name` on constant arguments, as GL folds it, for a result of
/// type `ty`: float functions in single precision (`inversesqrt(0.0)` is +∞, not an error),
/// integer `min`/`max`/`abs`/`clamp`/`sign` exactly. `None` for functions that are not
/// constant expressions.
pub(crate) fn builtin(name: &str, ty: &GlType, args: &[Value]) -> Option<Value> {
    let f = |i: usize| -> Option<Vec<f64>> { Some(args.get(i)?.data.iter().map(|n| n.as_f64()).collect()) };
    let spread = |v: Vec<f64>, n: usize| if v.len() == 1 { vec![v[0]; n] } else { v };
    let n = match ty {
        GlType::Vector(_, n) => *n as usize,
        GlType::Matrix { cols, rows, .. } => (*cols as usize) * (*rows as usize),
        _ => 1,
    };
    let unary = |g: fn(f64) -> f64| -> Option<Vec<f64>> { Some(f(0)?.into_iter().map(|x| g(x as f32 as f64)).collect()) };
    let out: Vec<f64> = match name {
        // A constant does not vary across the primitive: its derivatives are 0 (Mesa folds
        // them; GLSL 1.20 section 4.3.3 makes every built-in call on constants but the
        // texture functions a constant expression).
        "dFdx" | "dFdy" | "fwidth" if f(0).is_some() => vec![0.0; n],
        "radians" => unary(f64::to_radians)?,
        "degrees" => unary(f64::to_degrees)?,
        "sin" => unary(f64::sin)?,
        "cos" => unary(f64::cos)?,
        "tan" => unary(f64::tan)?,
        "asin" => unary(f64::asin)?,
        "acos" => unary(f64::acos)?,
        "atan" if args.len() == 1 => unary(f64::atan)?,
        "atan" => f(0)?.into_iter().zip(f(1)?).map(|(y, x)| y.atan2(x)).collect(),
        "exp" => unary(f64::exp)?,
        "log" => unary(f64::ln)?,
        "exp2" => unary(f64::exp2)?,
        "log2" => unary(f64::log2)?,
        "sqrt" => unary(f64::sqrt)?,
        "inversesqrt" => unary(|x| 1.0 / x.sqrt())?,
        "abs" if ty.scalar() == Some(Scalar::Float) => unary(f64::abs)?,
        "floor" => unary(f64::floor)?,
        "ceil" => unary(f64::ceil)?,
        "fract" => unary(|x| x - x.floor())?,
        "trunc" => unary(f64::trunc)?,
        "round" => unary(f64::round)?,
        "sign" if ty.scalar() == Some(Scalar::Float) => unary(|x| {
            if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }
        })?,
        "pow" => f(0)?.into_iter().zip(f(1)?).map(|(x, y)| x.powf(y)).collect(),
        "mod" => {
            let (x, y) = (f(0)?, spread(f(1)?, n));
            x.into_iter().zip(y).map(|(x, y)| x - y * (x / y).floor()).collect()
        }
        "min" | "max" | "clamp" if ty.scalar() == Some(Scalar::Float) => {
            let x = f(0)?;
            let lo = spread(f(1)?, n);
            match name {
                "min" => x.into_iter().zip(lo).map(|(a, b)| a.min(b)).collect(),
                "max" => x.into_iter().zip(lo).map(|(a, b)| a.max(b)).collect(),
                _ => {
                    let hi = spread(f(2)?, n);
                    x.into_iter().zip(lo).zip(hi).map(|((a, l), h)| a.max(l).min(h)).collect()
                }
            }
        }
        "mix" => {
            let (x, y, a) = (f(0)?, f(1)?, spread(f(2)?, n));
            x.into_iter().zip(y).zip(a).map(|((x, y), a)| x * (1.0 - a) + y * a).collect()
        }
        "step" => {
            let (e, x) = (spread(f(0)?, n), f(1)?);
            e.into_iter().zip(x).map(|(e, x)| if x < e { 0.0 } else { 1.0 }).collect()
        }
        "length" => vec![f(0)?.iter().map(|x| x * x).sum::<f64>().sqrt()],
        "distance" => vec![f(0)?.iter().zip(f(1)?).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt()],
        "dot" => vec![f(0)?.iter().zip(f(1)?).map(|(a, b)| a * b).sum()],
        "cross" => {
            let (a, b) = (f(0)?, f(1)?);
            // Only of two vec3s (anything else is a type error the checker reports).
            let ([a0, a1, a2], [b0, b1, b2]) = (a.as_slice(), b.as_slice()) else { return None };
            vec![a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0]
        }
        "normalize" => {
            let a = f(0)?;
            let l = a.iter().map(|x| x * x).sum::<f64>().sqrt();
            a.into_iter().map(|x| x / l).collect()
        }
        "matrixCompMult" => f(0)?.into_iter().zip(f(1)?).map(|(a, b)| a * b).collect(),
        _ => {
            // Integer forms of min/max/abs/clamp.
            let i = |k: usize| -> Option<Vec<i64>> { Some(args.get(k)?.data.iter().map(|n| n.as_i64()).collect()) };
            let s = ty.scalar()?;
            let ints: Vec<i64> = match name {
                "abs" => i(0)?.into_iter().map(|x| (x as i32).wrapping_abs() as i64).collect(),
                "sign" => i(0)?.into_iter().map(i64::signum).collect(),
                "min" | "max" | "clamp" => {
                    let x = i(0)?;
                    let lo = i(1)?;
                    let lo = if lo.len() == 1 { vec![lo[0]; x.len()] } else { lo };
                    match name {
                        "min" => x.into_iter().zip(lo).map(|(a, b)| a.min(b)).collect(),
                        "max" => x.into_iter().zip(lo).map(|(a, b)| a.max(b)).collect(),
                        _ => {
                            let hi = i(2)?;
                            let hi = if hi.len() == 1 { vec![hi[0]; x.len()] } else { hi };
                            x.into_iter().zip(lo).zip(hi).map(|((a, l), h)| a.max(l).min(h)).collect()
                        }
                    }
                }
                _ => return None,
            };
            return Some(Value { ty: ty.clone(), data: ints.into_iter().map(|x| Num::I(x).convert(s)).collect() });
        }
    };
    let s = ty.scalar()?;
    Some(Value { ty: ty.clone(), data: out.into_iter().map(|x| Num::F(x as f32 as f64).convert(s)).collect() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceFile;

    fn ev(src: &str) -> EvalResult<Value> {
        let f = SourceFile::new("t", src);
        let mut d = Vec::new();
        let arena = bumpalo::Bump::new();
        let p = crate::pp::preprocess(&f, &arena, 0, &mut d);
        let mut env = Env::default();
        env.insert("MaxLights".into(), Value { ty: GlType::INT, data: vec![Num::I(10)] });
        eval(&p.toks, &env, &Structs::default())
    }

    #[test]
    fn values() {
        assert_eq!(ev("MaxLights * 2").map(|v| v.data), Ok(vec![Num::I(20)]));
        assert_eq!(ev("vec3(1, 0.5, -2.0)").map(|v| v.data), Ok(vec![Num::F(1.0), Num::F(0.5), Num::F(-2.0)]));
        assert_eq!(ev("vec4(0.25).xy").map(|v| v.ty.to_string()), Ok("vec2".into()));
        assert_eq!(ev("mat2(2.0)").map(|v| v.data), Ok(vec![Num::F(2.0), Num::F(0.0), Num::F(0.0), Num::F(2.0)]));
        assert_eq!(ev("float[2](1.0, 2.0)").map(|v| v.ty.to_string()), Ok("float[2]".into()));
        assert_eq!(ev("sqrt(16.0) + float(max(2, 3))").map(|v| v.data), Ok(vec![Num::F(7.0)]));
        assert_eq!(ev("inversesqrt(0.0)").map(|v| v.data), Ok(vec![Num::F(f64::INFINITY)]));
        assert_eq!(ev("gl_MaxDrawBuffers").map(|v| v.data), Ok(vec![Num::I(8)]));
        assert!(ev("texture(s, 1.0)").is_err());
        assert!(ev("unknownName").is_err());
    }
}
