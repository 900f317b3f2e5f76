// Mistake: the loop runs while x <= xe instead of x < xe (line 6): column xe, which the booklet leaves out, is plotted too.
// A cubic y = a x³ + b x² + c x + d by forward differences (§1.6.2), line 4 corrected
// (ERRATA 11), clipped to the screen as §1.8 asks: the table starts at the first on-screen
// column and the loop stops at the screen's edge.

// The cubic at x, by Horner's rule: ((a x + b) x + c) x + d, the same polynomial.
fn cubic(a, b, c, d, x) {
    ((a * x + b) * x + c) * x + d
}

// §1.8: start no further left than column 0 (nor right of the screen), stop at its edge.
let xs = max(0, min(xs, width));
let xe = min(xe, width);
// 1: y_i <= a(xs + i)³ + b(xs + i)² + c(xs + i) + d,  i = 0 … 3
let y = [];
for i in 0..4 {
    y.push(cubic(a, b, c, d, to_float(xs + i)));
}
// 2: y′_i <= y_(i+1) − y_i,  i = 0 … 2
let d1 = [];
for i in 0..3 {
    d1.push(y[i + 1] - y[i]);
}
// 3: y″_i <= y′_(i+1) − y′_i,  i = 0, 1
let d2 = [d1[1] - d1[0], d1[2] - d1[1]];
// 4: y‴_0 <= y″_1 − y″_0  (always 6a)
let y0 = y[0];
let y1 = d1[0];
let y2 = d2[0];
let y3 = d2[1] - d2[0];
// 5: x <= xs
let x = xs;
// 6: while x <= min(xe, width)
while x <= xe { // MISTAKE: <= instead of <
    // 7: plot (x, round(y_0)), rounding as the app does: floor(v + 0.5)
    let row = floor(y0 + 0.5);
    if row >= 0.0 && row < height {
        plot(x, row);
    }
    // 8: x <= x + 1
    x += 1;
    // 9-11: each difference into the one above, the lowest order first
    y0 += y1;
    y1 += y2;
    y2 += y3;
}
