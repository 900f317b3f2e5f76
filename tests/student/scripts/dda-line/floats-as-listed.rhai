// Algorithm 1.1 as listed, in floating point: q_j summed by q <= q + dp and rounded as it is. Right
// except where the line passes exactly through a half and round-off sends q_j below it.
// A point is [x, y, r, g, b]: the DDA steps the colour along with the position.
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
while q[i] < end {
    plot(floor(q[0] + 0.5), floor(q[1] + 0.5), q[2], q[3], q[4]);
    q = add(q, dp);
}
