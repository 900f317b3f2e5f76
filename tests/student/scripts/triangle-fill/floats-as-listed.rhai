// Algorithm 1.2 as listed, in floating point: each span from ceiling(l_x) to r_x as the edges were
// stepped. Right except where an edge passes exactly through a pixel centre and round-off
// puts the stepped x on its other side.
// A point is [x, y, r, g, b]: the DDA steps the colour along with the position.

// v ÷ k, component by component.
fn divide(v, k) {
    let out = [];
    for c in v {
        out.push(c / k);
    }
    out
}

// "Find dp and initial q" for the edge a → b (a the lower end), stepping in y (ERRATA 6a),
// from the first whole row at or above a_y that is on the screen (§1.8).
// [dp, q], or () for a flat edge (ERRATA 6b).
fn edge_start(a, b) {
    let dy = b[1] - a[1];
    if dy == 0.0 {
        return ();
    }
    let dp = divide(sub(b, a), dy);
    let start = max(ceiling(a[1]), 0.0);
    let q = add(a, scale(dp, start - a[1]));
    q[1] = start;
    [dp, q]
}

// DDA-Line(e1, e2) along one row, stepping in x: lines 11-16.
fn span(e1, e2, width) {
    // 11: (l, r) <= the ends ordered by x;  dp <= (r - l) / (r_x - l_x)
    let l = e1;
    let r = e2;
    if e2[0] < e1[0] {
        l = e2;
        r = e1;
    }
    let dx = r[0] - l[0];
    if dx == 0.0 {
        return; // an empty span
    }
    let dp = divide(sub(r, l), dx);
    // 12: dp0 <= (max(ceil(l_x), 0) - l_x) dp
    let start = max(ceiling(l[0]), 0.0);
    let dp0 = scale(dp, start - l[0]);
    // 13: q <= l + dp0
    let q = add(l, dp0);
    q[0] = start;
    q[1] = l[1];
    // 14: while q_x < min(r_x, width)
    let end = min(r[0], width);
    while q[0] < end {
        // 15: plotPixel(q_x, q_y, q colour): q_x and q_y are whole, nothing to round
        plot(q[0], q[1], q[2], q[3], q[4]);
        // 16: q <= q + dp
        q = add(q, dp);
    }
}

// Algorithm 1.2 on the triangle p (three points).
fn fill(p, width, height) {
    // 1: sort the vertices so that pb_y <= pm_y <= pt_y (ties stay in their order)
    if p[1][1] < p[0][1] { let t = p[0]; p[0] = p[1]; p[1] = t; }
    if p[2][1] < p[1][1] { let t = p[1]; p[1] = p[2]; p[2] = t; }
    if p[1][1] < p[0][1] { let t = p[0]; p[0] = p[1]; p[1] = t; }
    let pb = p[0];
    let pm = p[1];
    let pt = p[2];
    // 2: dqa and qa for (pb, pm)
    let lower = edge_start(pb, pm);
    // 3: dqc and qc for (pb, pt)
    let long = edge_start(pb, pt);
    if long == () {
        return; // pb_y = pt_y: no height, no pixels
    }
    let dqc = long[0];
    let qc = long[1];
    if lower != () {
        let dqa = lower[0];
        let qa = lower[1];
        // 4: while qa_y < min(pm_y, height)
        while qa[1] < min(pm[1], height) {
            // 5: DDA-Line(qa, qc)
            span(qa, qc, width);
            // 6: (qa, qc) <= (qa + dqa, qc + dqc)
            qa = add(qa, dqa);
            qc = add(qc, dqc);
        }
    }
    // 7: dqe and qe for (pm, pt)
    let upper = edge_start(pm, pt);
    if upper == () {
        return; // a flat top: lines 8-10 are skipped
    }
    let dqe = upper[0];
    let qe = upper[1];
    // 8: while qe_y < min(pt_y, height)
    while qe[1] < min(pt[1], height) {
        // 9: DDA-Line(qe, qc)
        span(qe, qc, width);
        // 10: (qe, qc) <= (qe + dqe, qc + dqc)
        qe = add(qe, dqe);
        qc = add(qc, dqc);
    }
}

let p0 = [x0, y0, c0[0], c0[1], c0[2]];
let p1 = [x1, y1, c1[0], c1[1], c1[2]];
let p2 = [x2, y2, c2[0], c2[1], c2[2]];
let p3 = [x3, y3, c3[0], c3[1], c3[2]];
fill([p0, p1, p2], width, height);
if second == "on" {
    // The neighbour (p1, p2, p3) shares the edge p1-p2.
    fill([p1, p2, p3], width, height);
}
