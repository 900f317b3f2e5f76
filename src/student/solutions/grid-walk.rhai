// DDA grid walking (§1.4.2): Algorithm 1.1 with line 16 replaced, corrected (ERRATA 5):
// every pixel whose square [x − ½, x + ½) × [y − ½, y + ½) holds a point of the segment
// [p1, p2), clipped to the screen as §1.8 asks. A point is [x, y, r, g, b].

// The rows are decided exactly for the segment from a to b, given as [i, j] with a_i < b_i:
// its j at lo and hi, computed from q_j, carries q_j's round-off, and a segment through a pixel
// corner lies exactly on a half there. orient(a, b, p) is the exact side-of-line test: 1 when
// p lies above the line.

// The row whose [m − ½, m + ½) holds the line's j at i = c: floor(j + 0.5), exactly.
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

// The last row the line reaches just below its j at i = c (an end left out): the largest m
// with m − ½ < j, exactly.
fn exact_last(a, b, c, guess) {
    let m = guess;
    for k in 0..4 {
        if orient(a, b, [c, m - 0.5]) >= 0 {
            m -= 1.0; // j is at or below m − ½: m is too high
        }
    }
    for k in 0..4 {
        if orient(a, b, [c, m + 0.5]) < 0 {
            m += 1.0; // j is above m + ½: m is too low
        }
    }
    m
}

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
let a = [p1[i], p1[j]];
let b = [p2[i], p2[j]];
while q[i] < end {
    // 15: offset ⇐ (½ − q_j + ⌊q_j⌋) ÷ dq_j, where the line crosses the row boundary
    // (only shown: the test below looks at the segment's own part of the column).
    let offset = (0.5 - q[j] + floor(q[j])) / dp[j];
    // 16: lo ⇐ max(q_i − ½, p1_i); hi ⇐ min(q_i + ½, p2_i)
    let lo = max(q[i] - 0.5, p1[i]);
    let hi = min(q[i] + 0.5, p2[i]);
    // 17: the rows j passes through on [lo, hi); rows are [Y − ½, Y + ½).
    let j_lo = q[j] + (lo - q[i]) * dp[j];
    let j_hi = q[j] + (hi - q[i]) * dp[j];
    let bottom = 0.0;
    let top = 0.0;
    if dp[j] >= 0.0 {
        // j goes up over [j_lo, j_hi): from j_lo's row to the row just below j_hi.
        bottom = exact_round(a, b, lo, floor(j_lo + 0.5));
        top = max(ceiling(j_hi + 0.5) - 1.0, bottom);
        if dp[j] > 0.0 {
            top = max(exact_last(a, b, hi, top), bottom);
        }
    } else {
        // j goes down over (j_hi, j_lo]: from the row just above j_hi to j_lo's row.
        bottom = exact_round(a, b, hi, floor(j_hi + 0.5));
        top = exact_round(a, b, lo, floor(j_lo + 0.5));
    }
    // q's colour, kept within 0..1: in an end column q (at the column's centre) can lie
    // beyond the end point, on the line's extension.
    let r = min(max(q[2], 0.0), 1.0);
    let g = min(max(q[3], 0.0), 1.0);
    let b = min(max(q[4], 0.0), 1.0);
    // 18-21: plot each of those rows (two where the segment crosses a row boundary here).
    let row = bottom;
    while row <= top {
        if i == 0 {
            plot(q[0], row, r, g, b);
        } else {
            plot(row, q[1], r, g, b);
        }
        row += 1.0;
    }
    // 22: q ⇐ q + dp
    q = add(q, dp);
}
