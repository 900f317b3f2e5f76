// DDA line drawing (§1.4.1, Algorithm 1.1), on the
// screen (§1.8). A point is [x, y, r, g, b].

// round(j) of the line a -> b ([i, j], a_i < b_i)
// at i = c, exactly: the float's m, checked with
// orient (> 0: the point lies above the line).
fn exact_round(a, b, c, m) {
    while orient(a, b, [c, m - 0.5]) > 0 {
        m -= 1.0;
    }
    while orient(a, b, [c, m + 0.5]) <= 0 {
        m += 1.0;
    }
    m
}

let p1 = [x0, y0, c0[0], c0[1], c0[2]];
let p2 = [x1, y1, c1[0], c1[1], c1[2]];
let delta = sub(p2, p1);
let i = 1;
if abs(delta[0]) > abs(delta[1]) {
    i = 0;
}
let j = 1 - i;
if delta[i] < 0.0 {
    let t = p1;
    p1 = p2;
    p2 = t;
    delta = scale(delta, -1.0);
}
if delta[i] == 0.0 {
    return; // a zero-length line has no pixels
}
let dp = [];
for k in 0..5 {
    dp.push(delta[k] / delta[i]);
}
let size = if i == 0 { width } else { height };
// From the first whole i on the screen.
let first = max(ceiling(p1[i]), 0.0);
let q = add(p1, scale(dp, first - p1[i]));
q[i] = first;
let end = min(p2[i], size);
let a = [p1[i], p1[j]];
let b = [p2[i], p2[j]];
while q[i] < end {
    // q_i is whole; q_j is rounded exactly.
    let p = q;
    let m = floor(q[j] + 0.5);
    p[j] = exact_round(a, b, q[i], m);
    plot(p[0], p[1], p[2], p[3], p[4]);
    q = add(q, dp);
}
