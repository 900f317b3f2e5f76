// Ray–plane intersection (§2.3.1), with the two guards ERRATA 25 adds.
// The ray is ro + t·rd; the plane passes through p with normal n (neither rd nor n need be
// of unit length: their lengths cancel in t).
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let p = [px, py, pz];
let n = [nx, ny, nz];

// 1: dist ⇐ (ro − p)·n ÷ ‖n‖;  speed ⇐ rd·n ÷ ‖n‖
let dist = dot(sub(ro, p), n) / length(n);
let speed = dot(rd, n) / length(n);

// 2: if rd·n = 0 then
if dot(rd, n) == 0.0 {
    // 3: return no intersection — parallel (t would divide by 0)
    return ();
}

// 4: t ⇐ (p − ro)·n ÷ (rd·n)   (dividing dist by speed, ERRATA 25)
let t = dot(sub(p, ro), n) / dot(rd, n);

// 5: if t < 0 then
if t < 0.0 {
    // 6: return no intersection — behind the origin
    return ();
}

// 7: return t
t
