//! The script engine's vector helpers and its exact edge test (what the contracts' `HELPERS`
//! list describes).

use super::{fail, number, type_of};
use rhai::{Array, Dynamic, Engine, EvalAltResult, INT};

/// The small vector helpers: `dot`, `cross`, `length`, `normalize`, `add`, `sub`, `scale`,
/// and the exact edge test `orient`.
pub(super) fn register_vectors(engine: &mut Engine) {
    engine.register_fn("dot", |ctx: rhai::NativeCallContext, a: Array, b: Array| {
        let (a, b) = pair(&ctx, "dot", &a, &b)?;
        Ok::<_, Box<EvalAltResult>>(a.iter().zip(&b).map(|(p, q)| p * q).sum::<f64>())
    });
    engine.register_fn(
        "cross",
        |ctx: rhai::NativeCallContext, a: Array, b: Array| {
            let (a, b) = pair(&ctx, "cross", &a, &b)?;
            if a.len() != 3 {
                return Err(fail(
                    format!("cross: needs vectors of 3 numbers, not {}", a.len()),
                    ctx.call_position(),
                ));
            }
            Ok(array(&[
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]))
        },
    );
    engine.register_fn("length", |ctx: rhai::NativeCallContext, a: Array| {
        let a = numbers(&ctx, "length", &a)?;
        Ok::<_, Box<EvalAltResult>>(a.iter().map(|v| v * v).sum::<f64>().sqrt())
    });
    engine.register_fn("normalize", |ctx: rhai::NativeCallContext, a: Array| {
        let a = numbers(&ctx, "normalize", &a)?;
        let len = a.iter().map(|v| v * v).sum::<f64>().sqrt();
        Ok::<_, Box<EvalAltResult>>(array(&a.iter().map(|v| v / len).collect::<Vec<_>>()))
    });
    engine.register_fn("add", |ctx: rhai::NativeCallContext, a: Array, b: Array| {
        let (a, b) = pair(&ctx, "add", &a, &b)?;
        Ok::<_, Box<EvalAltResult>>(array(
            &a.iter().zip(&b).map(|(p, q)| p + q).collect::<Vec<_>>(),
        ))
    });
    engine.register_fn("sub", |ctx: rhai::NativeCallContext, a: Array, b: Array| {
        let (a, b) = pair(&ctx, "sub", &a, &b)?;
        Ok::<_, Box<EvalAltResult>>(array(
            &a.iter().zip(&b).map(|(p, q)| p - q).collect::<Vec<_>>(),
        ))
    });
    let scale = |ctx: rhai::NativeCallContext, a: Array, k: f64| {
        let a = numbers(&ctx, "scale", &a)?;
        Ok::<_, Box<EvalAltResult>>(array(&a.iter().map(|v| v * k).collect::<Vec<_>>()))
    };
    engine.register_fn("scale", scale);
    engine.register_fn(
        "scale",
        move |ctx: rhai::NativeCallContext, a: Array, k: INT| scale(ctx, a, k as f64),
    );
    engine.register_fn(
        "orient",
        |ctx: rhai::NativeCallContext, a: Array, b: Array, c: Array| {
            let pos = ctx.call_position();
            let mut p = [[0.0; 2]; 3];
            for (k, v) in [a, b, c].iter().enumerate() {
                let v = numbers(&ctx, "orient", v)?;
                let [x, y] = v[..] else {
                    return Err(fail(
                        format!("orient: a point is [x, y], not {} numbers", v.len()),
                        pos,
                    ));
                };
                p[k] = [x, y];
            }
            let o = crate::algo::exact::orient2d(p[0], p[1], p[2]);
            if !o.is_finite() {
                return Err(fail(
                    "orient: no sign for these points (a coordinate is not a finite number, or \
                     the products overflow)"
                        .to_owned(),
                    pos,
                ));
            }
            Ok::<INT, Box<EvalAltResult>>(if o > 0.0 {
                1
            } else if o < 0.0 {
                -1
            } else {
                0
            })
        },
    );
}

/// An array of floats.
pub(super) fn array(v: &[f64]) -> Array {
    v.iter().map(|&x| Dynamic::from_float(x)).collect()
}

/// The numbers of array `a`, for helper `f`.
fn numbers(
    ctx: &rhai::NativeCallContext,
    f: &str,
    a: &Array,
) -> Result<Vec<f64>, Box<EvalAltResult>> {
    a.iter()
        .map(|v| {
            number(v).ok_or_else(|| {
                fail(
                    format!("{f}: a vector holds numbers, not {}", type_of(v)),
                    ctx.call_position(),
                )
            })
        })
        .collect()
}

/// The numbers of two arrays of the same length, for helper `f`.
fn pair(
    ctx: &rhai::NativeCallContext,
    f: &str,
    a: &Array,
    b: &Array,
) -> Result<(Vec<f64>, Vec<f64>), Box<EvalAltResult>> {
    let (a, b) = (numbers(ctx, f, a)?, numbers(ctx, f, b)?);
    if a.len() != b.len() {
        return Err(fail(
            format!(
                "{f}: the vectors differ in length ({} and {})",
                a.len(),
                b.len()
            ),
            ctx.call_position(),
        ));
    }
    Ok((a, b))
}
