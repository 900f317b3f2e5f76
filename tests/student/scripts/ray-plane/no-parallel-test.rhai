// Mistake: lines 2–3 left out: a ray parallel to the plane (rd·n = 0) divides by 0 at line 4.
// Ray–plane intersection (§2.3.1).
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let p = [px, py, pz];
let n = [nx, ny, nz];

// 1: dist ⇐ (ro − p)·n ÷ ‖n‖;  speed ⇐ rd·n ÷ ‖n‖
let dist = dot(sub(ro, p), n) / length(n);
let speed = dot(rd, n) / length(n);

// 4: t ⇐ (p − ro)·n ÷ (rd·n)
let t = dot(sub(p, ro), n) / dot(rd, n);

// 5: if t < 0 then
if t < 0.0 {
    return (); // 6: behind the origin
}

// 7: return t
t
