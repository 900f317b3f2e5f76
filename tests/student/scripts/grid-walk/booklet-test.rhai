// Mistake: the booklet's own test at line 17, |offset| < ½, tests the infinite line across the whole column, so an end column can get a pixel only the line's extension enters.
// DDA grid walking (§1.4.2): Algorithm 1.1 with line 16 replaced, corrected (ERRATA 5):
// every pixel whose square [x − ½, x + ½) × [y − ½, y + ½) holds a point of the segment
// [p1, p2), clipped to the screen as §1.8 asks. A point is [x, y, r, g, b].
let p1 = [x0, y0, c0[0], c0[1], c0[2]];
let p2 = [x1, y1, c1[0], c1[1], c1[2]];
// 1-11: as Algorithm 1.1.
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
// 12: dp0 ⇐ (max(round(p1_i), 0) − p1_i) dp: start in the column that holds p1.
let first = max(floor(p1[i] + 0.5), 0.0);
let q = add(p1, scale(dp, first - p1[i]));
q[i] = first;
// 14: while q_i < min(p2_i + ½, size_i): also visit the column that holds p2.
let end = min(p2[i] + 0.5, size);
while q[i] < end {
    // 15: offset ⇐ (½ − q_j + ⌊q_j⌋) ÷ dq_j, where the line crosses the row boundary.
    let offset = (0.5 - q[j] + floor(q[j])) / dp[j];
    let r = min(max(q[2], 0.0), 1.0);
    let g = min(max(q[3], 0.0), 1.0);
    let b = min(max(q[4], 0.0), 1.0);
    // 17: the booklet's test: the line crosses within half a column of q_i.
    if abs(offset) < 0.5 {
        // 18-19: ⌊q⌋ and ⌈q⌉ (q_i is whole: the rows below and above the crossing).
        plot(floor(q[0]), floor(q[1]), r, g, b);
        plot(ceiling(q[0]), ceiling(q[1]), r, g, b);
    } else {
        // 21: round(q)
        plot(floor(q[0] + 0.5), floor(q[1] + 0.5), r, g, b);
    }
    // 22: q ⇐ q + dp
    q = add(q, dp);
}
