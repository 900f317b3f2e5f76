// Mistake: no inside test: every origin is treated as outside, so from inside the sphere it returns tc − toffset (behind the origin) instead of the exit tc + toffset.
// Ray–sphere intersection (§2.3.2, Algorithm 2.1), line 2 corrected (ERRATA 26).
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let c = [cx, cy, cz];
if dot(rd, rd) == 0.0 {
    return (); // rd = 0: a ray needs a direction
}

// 2: tc ⇐ (c − ro)·rd ÷ ‖rd‖²
let tc = dot(sub(c, ro), rd) / dot(rd, rd);

// 3: if tc < 0 then
if tc < 0.0 {
    return (); // 4: no intersection — behind the origin
}

// 5: d² ⇐ ‖ro + tc·rd − c‖²
let closest = add(ro, scale(rd, tc));
let d2 = dot(sub(closest, c), sub(closest, c));

// 6: if d² > r² then
if d2 > r * r {
    return (); // 7: no intersection — passes by
}

// 8: toffset ⇐ √(r² − d²) ÷ ‖rd‖
let toffset = sqrt(max(r * r - d2, 0.0)) / length(rd);

// 12: return t = tc − toffset
let t = tc - toffset;
t
