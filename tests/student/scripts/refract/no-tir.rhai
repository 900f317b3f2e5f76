// Mistake: lines 4–5 left out: past the critical angle (b ≥ 1) there is no refracted ray, but the script refracts anyway (c comes out √0 once clamped).
// Refraction by Snell's law (§2.6.3).
if length([ex, ey, ez]) == 0.0 || length([nx, ny, nz]) == 0.0 {
    return (); // e and n must not be zero: there is no direction
}
let e = normalize([ex, ey, ez]);
let n = normalize([nx, ny, nz]);

// 1: a ⇐ e·n
let a = dot(e, n);
// 2: if a < 0 then n ⇐ −n, a ⇐ −a
if a < 0.0 {
    n = scale(n, -1.0);
    a = -a;
}
let r = n1 / n2;

// 3: b ⇐ (n1/n2)·√(1 − a²)
let b = r * sqrt(max(1.0 - a * a, 0.0));

// 6: c ⇐ √(1 − (n1/n2)²(1 − a²))
let c = sqrt(max(1.0 - r * r * (1.0 - a * a), 0.0));

// 7: return T = (n1/n2)(−e + a·n) − c·n
let T = sub(scale(add(scale(e, -1.0), scale(n, a)), r), scale(n, c));
#{ direction: T, reflected: false }
