// Mistake: line 7 with the printed sign, T = (n1/n2)(−e − a·n) − c·n (ERRATA 41d); b and c are right.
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

// 4: if b ≥ 1 then
if b >= 1.0 {
    // 5: return 2(n·e)n − e
    let reflected = sub(scale(n, 2.0 * dot(n, e)), e);
    return #{ direction: reflected, reflected: true };
}

// 6: c ⇐ √(1 − (n1/n2)²(1 − a²))
let c = sqrt(max(1.0 - r * r * (1.0 - a * a), 0.0));

// 7: return T = (n1/n2)(−e − a·n) − c·n
let T = sub(scale(sub(scale(e, -1.0), scale(n, a)), r), scale(n, c));
#{ direction: T, reflected: false }
