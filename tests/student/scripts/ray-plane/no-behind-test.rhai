// Mistake: lines 5–6 left out: a plane behind the origin (t < 0) is not rejected, so the script returns a negative t.
// Ray–plane intersection (§2.3.1).
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let p = [px, py, pz];
let n = [nx, ny, nz];

// 1: dist ⇐ (ro − p)·n ÷ ‖n‖;  speed ⇐ rd·n ÷ ‖n‖
let dist = dot(sub(ro, p), n) / length(n);
let speed = dot(rd, n) / length(n);

// 2: if rd·n = 0 then
if dot(rd, n) == 0.0 {
    return (); // 3: parallel
}

// 4: t ⇐ (p − ro)·n ÷ (rd·n)
let t = dot(sub(p, ro), n) / dot(rd, n);

// 7: return t
t
