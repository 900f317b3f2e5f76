// DDA line drawing (§1.4.1, Algorithm 1.1), clipped to the screen as §1.8 asks.
// A point is [x, y, r, g, b]: the DDA steps the colour along with the position.

// round(v) = floor(v + 0.5) of the line's j at i = c, decided exactly. The line runs from a to
// b, given as [i, j] with a_i < b_i. q_j summed by q <= q + dp drifts by round-off, and where
// the line passes exactly through a half (whole-number end points make that common) the drift
// can round to the wrong pixel: the float guess is checked against the halves either side with
// orient, the exact side-of-line test (1: the point lies above this line).
fn exact_round(a, b, c, guess) {
    let m = guess;
    for k in 0..4 {
        if orient(a, b, [c, m - 0.5]) > 0 {
            m -= 1.0; // the half below m is above the line: m is too high
        }
    }
    for k in 0..4 {
        if orient(a, b, [c, m + 0.5]) <= 0 {
            m += 1.0; // the line reaches the half above m: m is too low
        }
    }
    m
}

let p1 = [x0, y0, c0[0], c0[1], c0[2]];
let p2 = [x1, y1, c1[0], c1[1], c1[2]];
let delta = sub(p2, p1);
let i = 1;
let j = 0;
if abs(delta[0]) > abs(delta[1]) {
    i = 0;
    j = 1;
}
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
// Start at the first whole i on the screen; stop at the far end or the screen's edge.
let first = max(ceiling(p1[i]), 0.0);
let q = add(p1, scale(dp, first - p1[i]));
q[i] = first;
let end = min(p2[i], size);
let a = [p1[i], p1[j]];
let b = [p2[i], p2[j]];
while q[i] < end {
    // q_i is whole; q_j is rounded, exactly.
    let m = exact_round(a, b, q[i], floor(q[j] + 0.5));
    if i == 0 {
        plot(q[0], m, q[2], q[3], q[4]);
    } else {
        plot(m, q[1], q[2], q[3], q[4]);
    }
    q = add(q, dp);
}
