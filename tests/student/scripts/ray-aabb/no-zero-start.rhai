// Mistake: line 1's interval starts as (−∞, ∞) instead of [0, ∞), so from inside the box (or beyond it) the hit can be behind the origin, at a negative t.
// Ray–box (AABB) intersection by slabs (§2.3.3), corrected as ERRATA 27 says.
let ro = [ox, oy, oz];
let rd = [dx, dy, dz];
let bmin = [minx, miny, minz];
let bmax = [maxx, maxy, maxz];
if dot(rd, rd) == 0.0 {
    return (); // rd = 0: a ray needs a direction
}
if minx > maxx || miny > maxy || minz > maxz {
    return (); // not a box
}

// 1: interval ⇐ (−∞, ∞)
let interval = [-1.0 / 0.0, 1.0 / 0.0];

// 2: for each axis k do
for k in 0..3 {
    let slab = [];
    if rd[k] == 0.0 {
        // 3: if rd_k = 0: slab ⇐ (−∞, ∞) if ro_k is in it, else miss
        if bmin[k] <= ro[k] && ro[k] <= bmax[k] {
            slab = [-1.0 / 0.0, 1.0 / 0.0];
        } else {
            return ();
        }
    } else {
        // 4: slab ⇐ [min(t₁, t₂), max(t₁, t₂)]
        let t1 = (bmin[k] - ro[k]) / rd[k];
        let t2 = (bmax[k] - ro[k]) / rd[k];
        slab = [min(t1, t2), max(t1, t2)];
    }
    // 5: interval ⇐ interval ∩ slab
    interval = [max(interval[0], slab[0]), min(interval[1], slab[1])];
    // 6: if the interval is empty: return no intersection
    if interval[0] > interval[1] {
        return ();
    }
}

// 7: return t = the interval's start
let t = interval[0];
t
