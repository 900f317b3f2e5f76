// Mistake: line 5 tests y <= p2_y instead of y < p2_y, so the far end p2 is plotted too.
// The integer-only DDA (§1.6.4, "Bresenham"), both of the booklet's listings: `variant` is
// "divide" (listing 1) or "no-divide" (listing 2, corrected: ERRATA 16). Only whole numbers:
// the minor coordinate is kept as a + b/Δy with whole a and 0 ≤ b < Δy (ERRATA 14).
// Clipped to the screen as §1.8 asks: start at the first row on the screen, stop at its edge.

// Floor division and its remainder (0 ≤ remainder < d for d > 0). Rhai's / and % truncate
// toward zero, which gives a negative remainder when n < 0 (ERRATA 15).
fn floor_div(n, d) {
    let q = n / d;
    if n % d < 0 {
        q - 1
    } else {
        q
    }
}
fn floor_mod(n, d) {
    let m = n % d;
    if m < 0 {
        m + d
    } else {
        m
    }
}

let p1 = [x0, y0];
let p2 = [x1, y1];
// 1: pick the major axis as Algorithm 1.1 does; call it y (index major), the other x (minor).
let major = 1;
let minor = 0;
if abs(p2[0] - p1[0]) > abs(p2[1] - p1[1]) {
    major = 0;
    minor = 1;
}
// 2: order the ends so Δy = p2_y − p1_y > 0; Δx ⇐ p2_x − p1_x
if p2[major] < p1[major] {
    let t = p1;
    p1 = p2;
    p2 = t;
}
let dy = p2[major] - p1[major]; // Δy
let dx = p2[minor] - p1[minor]; // Δx
if dy == 0 {
    return; // a zero-length line has no pixels
}
// 3 (listing 1 only): (i, r) ⇐ (Δx div Δy, Δx mod Δy)
let i = 0;
let r = 0;
if variant == "divide" {
    i = floor_div(dx, dy);
    r = floor_mod(dx, dy);
}
// 4: (y, a, b) ⇐ (p1_y, p1_x, 0); with §1.8 start at row 0 if p1 is below the screen, where
// x = p1_x + skipped·Δx/Δy (one division).
let y = max(p1[major], 0);
let skipped = y - p1[major];
let a = p1[minor] + floor_div(skipped * dx, dy);
let b = floor_mod(skipped * dx, dy);
let size = if major == 0 { width } else { height };
// 5: while y ≤ min(p2_y, height)
while y <= min(p2[major], size) {
    // 6: plotPixel(a + [2b ≥ Δy], y), i.e. round(a + b/Δy)
    let x = a;
    if 2 * b >= dy {
        x += 1;
    }
    if major == 1 {
        plot(x, y);
    } else {
        plot(y, x);
    }
    // 7: y ⇐ y + 1
    y += 1;
    if variant == "divide" {
        // 8-12: b ⇐ b + r; a ⇐ a + i; if b ≥ Δy then a ⇐ a + 1, b ⇐ b − Δy
        b += r;
        a += i;
        if b >= dy {
            a += 1;
            b -= dy;
        }
    } else {
        // 8: b ⇐ b + Δx (corrected: the booklet prints a ⇐ a + Δx)
        b += dx;
        // 9-10: while b ≥ Δy do a ⇐ a + 1; b ⇐ b − Δy
        while b >= dy {
            a += 1;
            b -= dy;
        }
        // 11-12: while b < 0 do a ⇐ a − 1; b ⇐ b + Δy (a falling line borrows)
        while b < 0 {
            a -= 1;
            b += dy;
        }
    }
}
