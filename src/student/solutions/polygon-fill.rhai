// Polygon fill with an edge table (§1.5), made precise by ERRATA 7: an edge holds its bottom
// y and not its top y, horizontal edges are left out, rows start at ceil(ymin) (and §1.8: on
// the screen), and each pair of crossings fills ceil(xa) <= X < xb: the even-odd rule.

// ceil of the edge's x at row y, decided exactly: the least whole X at or right of the edge
// from lo up to hi (points [x, y]). The x stepped row by row carries round-off, and where the
// edge crosses a row exactly at a pixel centre (whole-number vertices make that common) it can
// land on the wrong side: the float guess is checked with orient, the exact side-of-line test
// (1: left of lo -> hi).
fn exact_ceil(lo, hi, y, guess) {
    let x = guess;
    for k in 0..4 {
        if orient(lo, hi, [x - 1.0, y]) <= 0 {
            x -= 1.0; // x - 1 is at or right of the edge already
        }
    }
    for k in 0..4 {
        if orient(lo, hi, [x, y]) > 0 {
            x += 1.0; // x is still left of the edge
        }
    }
    x
}

// 1: the global edge table: every edge that is not horizontal, from its bottom end.
let n = points.len();
let global = [];
for k in 0..n {
    let a = points[k];
    let b = points[(k + 1) % n];
    if b[1] - a[1] == 0.0 {
        continue; // a horizontal edge is left out
    }
    let lo = a;
    let hi = b;
    if b[1] < a[1] {
        lo = b;
        hi = a;
    }
    global.push(#{
        ylo: lo[1],
        yhi: hi[1],
        x: lo[0],
        dxdy: (hi[0] - lo[0]) / (hi[1] - lo[1]),
        lo: lo,
        hi: hi,
    });
}
if global.is_empty() {
    return; // every edge is horizontal: no area
}
let ymin = global[0].ylo;
let ymax = global[0].yhi;
for e in global {
    ymin = min(ymin, e.ylo);
    ymax = max(ymax, e.yhi);
}

// 2: Y <= max(ceil(ymin), 0); the active edge table starts empty
let Y = max(ceiling(ymin), 0.0);
let active = [];
// 3: while Y < min(ymax, height)
while Y < min(ymax, height) {
    // 4: the edges with ylo <= Y become active, their x stepped up to row Y
    let waiting = [];
    for e in global {
        if Y < e.ylo {
            waiting.push(e);
        } else {
            e.x = e.x + (Y - e.ylo) * e.dxdy;
            active.push(e);
        }
    }
    global = waiting;
    // 5: drop the active edges with yhi <= Y
    let still = [];
    for e in active {
        if Y < e.yhi {
            still.push(e);
        }
    }
    active = still;
    // 6: the crossings, sorted; each kept as ceil(x), decided exactly, which is all the
    // spans below need (X >= xa exactly when X >= ceil(xa), and X < xb when X < ceil(xb))
    let crossings = [];
    for e in active {
        crossings.push(exact_ceil(e.lo, e.hi, Y, ceiling(e.x)));
    }
    crossings.sort();
    // 7: each pair (xa, xb): 1st and 2nd, 3rd and 4th, ...
    let k = 0;
    while k + 1 < crossings.len() {
        let xa = crossings[k];
        let xb = crossings[k + 1];
        // 8: plotPixel(X, Y) for ceil(xa) <= X < min(xb, width)
        let X = max(xa, 0.0);
        while X < min(xb, width) {
            plot(X, Y);
            X += 1.0;
        }
        k += 2;
    }
    // 9: Y <= Y + 1; each active edge's x <= x + dx/dy
    Y += 1.0;
    for i in 0..active.len() {
        active[i].x += active[i].dxdy;
    }
}
