// Mistake: Phong without the clamp, (r·e)^s rather than max(r·e, 0)^s: an even hardness makes a negative r·e a highlight.
// The specular term of §2.5 at the chosen pixel, for the model `specular` names.
// n, l and e are unit vectors, or () where the pixel is off the sphere.
if n == () {
    return;
}
// The Beckmann term of line 11 at x = n·h.
fn beckmann(m, x) {
    if x <= 0.0 {
        return 0.0;
    }
    let tan2 = (1.0 - x * x) / (x * x);
    m / (x ** 4.0) * exp(-m * tan2)
}
let nl = dot(n, l);
// Line 2: the mirror direction and the halfway vector (n where l + e is zero).
let r = sub(scale(n, 2.0 * nl), l);
let le = add(l, e);
let h = if length(le) > 0.0 { normalize(le) } else { n };
let nh = dot(n, h);
// No highlight where the light is behind the surface.
if nl <= 0.0 || specular == "none" {
    return 0.0;
}
if specular == "phong" {
    return dot(r, e) ** hardness;
}
if specular == "blinn-phong" {
    return max(nh, 0.0) ** hardness;
}
if specular == "gaussian" {
    let a = acos(min(max(nh, 0.0), 1.0));
    return exp(-m * a * a);
}
if specular == "beckmann" {
    return beckmann(m, nh);
}
// Cook–Torrance (line 12, as corrected): β F G ÷ (π (n·e)).
let ne = dot(n, e);
let eh = dot(e, h);
if ne <= 0.0 || eh <= 0.0 {
    return 0.0;
}
let f = f0 + (1.0 - f0) * (1.0 - eh) ** 5.0;
let g = min(1.0, min(2.0 * nh * ne / eh, 2.0 * nh * nl / eh));
beckmann(m, nh) * f * g / (PI() * ne)
