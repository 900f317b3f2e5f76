// Mistake: the loop tests the octant 0 ≤ y ≤ x, the right side's, while the walk starts at (−r, 0) on the left: y ≤ x fails at once and nothing is plotted.
// The midpoint circle (§1.6.6, Algorithm 1.3), corrected (ERRATA 18, 19), around the centre
// pixel (cx, cy). It walks the octant 0 ≤ y ≤ −x from (−r, 0) and plots each point with its
// seven mirror images. `variant` is "interior" (P = x² + y² − r² at the pixel: the border
// inside the circle) or "midpoint" (4P at the inward midpoint (x + ½, y): the nearest pixel).
// 1: (x, y) ⇐ (−r, 0)
let x = -r;
let y = 0;
// 2-4: P and its differences.
let P = 0;
let Px = 0;
let Py = 0;
let Pxx = 0;
let Pxy = 0;
let Pyy = 0;
if variant == "interior" {
    P = 0;              // P(−r, 0)
    Px = -2 * r + 1;
    Py = 1;
    Pxx = 2;
    Pyy = 2;
} else {
    P = 1 - 4 * r;      // 4·P(−r + ½, 0) (the booklet prints −r − 1)
    Px = 8 - 8 * r;     // (the booklet prints −8r)
    Py = 4;
    Pxx = 8;
    Pyy = 8;
}
// 5: while y ≤ x
while y <= x {
    // 6: plot the eight points (±x, ±y), (±y, ±x)
    plot(cx + x, cy + y);
    plot(cx - x, cy + y);
    plot(cx + x, cy - y);
    plot(cx - x, cy - y);
    plot(cx + y, cy + x);
    plot(cx - y, cy + x);
    plot(cx + y, cy - x);
    plot(cx - y, cy - x);
    // 7-9: increment y; add Py to P; add Pyy to Py
    y += 1;
    P += Py;
    Py += Pyy;
    // 10-13: if P > 0 (outside): increment x; add Px to P; add Pxx to Px
    if P > 0 {
        x += 1;
        P += Px;
        Px += Pxx;
    }
}
