// Mistake: lines 3–4 left out: a sphere behind the origin (not inside and tc < 0) is not rejected, so the script returns a negative t.
// Ray–sphere intersection (§2.3.2, Algorithm 2.1), line 2 corrected (ERRATA 26).
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let c = [cx, cy, cz];
if dot(rd, rd) == 0.0 {
    return (); // rd = 0: a ray needs a direction
}

// 1: inside ⇐ ‖c − ro‖² < r²
let inside = dot(sub(c, ro), sub(c, ro)) < r * r;

// 2: tc ⇐ (c − ro)·rd ÷ ‖rd‖²
let tc = dot(sub(c, ro), rd) / dot(rd, rd);

// 5: d² ⇐ ‖ro + tc·rd − c‖²
let closest = add(ro, scale(rd, tc));
let d2 = dot(sub(closest, c), sub(closest, c));

// 6: if not inside and d² > r² then
if !inside && d2 > r * r {
    return (); // 7: no intersection — passes by
}

// 8: toffset ⇐ √(r² − d²) ÷ ‖rd‖
let toffset = sqrt(max(r * r - d2, 0.0)) / length(rd);

// 9: if inside then
let t = 0.0;
if inside {
    t = tc + toffset; // 10: the exit
} else {
    t = tc - toffset; // 12
}
t
