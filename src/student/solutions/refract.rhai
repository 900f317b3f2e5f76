// Refraction by Snell's law (§2.6.3), corrected as ERRATA 41 says.
// e points back toward where the ray came from, n is the surface normal; the ray passes from
// index n1 into index n2. The booklet's ê and n̂ are unit vectors: normalise what is given.
// With listing = "printed", lines 3, 6 and 7 are the booklet's as printed (ERRATA 41 b–d).
if length([ex, ey, ez]) == 0.0 || length([nx, ny, nz]) == 0.0 {
    return (); // e and n must not be zero: there is no direction
}
let e = normalize([ex, ey, ez]);
let n = normalize([nx, ny, nz]);
let printed = listing == "printed";

// 1: a ⇐ e·n
let a = dot(e, n);
// 2: if a < 0 then n ⇐ −n, a ⇐ −a   (the ray leaves through the back: ERRATA 41f)
if a < 0.0 {
    n = scale(n, -1.0);
    a = -a;
}

let r = n1 / n2;
// 3: b ⇐ (n1/n2)·√(1 − a²) — sin θ2   (printed: √(1 − a), ERRATA 41b)
// (round-off can put 1 − a² a hair below 0: take 0 then)
let b = r * sqrt(max(1.0 - a * a, 0.0));
if printed {
    b = r * sqrt(max(1.0 - a, 0.0));
}

// 4: if b ≥ 1 then — total internal reflection (ERRATA 41e)
if b >= 1.0 {
    // 5: return 2(n·e)n − e — reflect
    let reflected = sub(scale(n, 2.0 * dot(n, e)), e);
    return #{ direction: reflected, reflected: true };
}

// 6: c ⇐ √(1 − (n1/n2)²(1 − a²)) — cos θ2   (printed: (1 − a), ERRATA 41c)
let c = sqrt(max(1.0 - r * r * (1.0 - a * a), 0.0));
if printed {
    c = sqrt(max(1.0 - r * r * (1.0 - a), 0.0));
}

// 7: return T = (n1/n2)(−e + a·n) − c·n   (printed: −e − a·n, ERRATA 41d)
let T = sub(scale(add(scale(e, -1.0), scale(n, a)), r), scale(n, c));
if printed {
    T = sub(scale(sub(scale(e, -1.0), scale(n, a)), r), scale(n, c));
}
#{ direction: T, reflected: false }
