// Ray–sphere intersection (§2.3.2, Algorithm 2.1), line 2 corrected (ERRATA 26).
// The ray is ro + t·rd (rd of any length: t counts units of rd); the sphere has centre c and
// radius r. With listing = "printed", line 2 divides by ‖rd‖ as the booklet prints it.
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let c = [cx, cy, cz];
if dot(rd, rd) == 0.0 {
    return (); // rd = 0: a ray needs a direction
}

// 1: inside ⇐ ‖c − ro‖² < r²
let inside = dot(sub(c, ro), sub(c, ro)) < r * r;

// 2: tc ⇐ (c − ro)·rd ÷ ‖rd‖²   (the booklet prints ÷ ‖rd‖, right only for a unit rd)
let tc = dot(sub(c, ro), rd) / dot(rd, rd);
if listing == "printed" {
    tc = dot(sub(c, ro), rd) / length(rd);
}

// 3: if not inside and tc < 0 then
if !inside && tc < 0.0 {
    // 4: return no intersection — behind the origin
    return ();
}

// 5: d² ⇐ ‖ro + tc·rd − c‖²
let closest = add(ro, scale(rd, tc));
let d2 = dot(sub(closest, c), sub(closest, c));

// 6: if not inside and d² > r² then
if !inside && d2 > r * r {
    // 7: return no intersection — passes by
    return ();
}

// 8: toffset ⇐ √(r² − d²) ÷ ‖rd‖   (from inside, round-off can make r² − d² a hair below 0)
let toffset = sqrt(max(r * r - d2, 0.0)) / length(rd);

// 9: if inside then
let t = 0.0;
if inside {
    t = tc + toffset; // 10: return t = tc + toffset — the exit
} else {
    t = tc - toffset; // 11–12: else return t = tc − toffset
}
t
