// Mistake: the slabs written out one by one, and the swap for rd_k < 0 written for the x slab only (the booklet shows x): the y and z slabs stay [t₁, t₂], empty when rd_y < 0 or rd_z < 0.
// Ray–box (AABB) intersection by slabs (§2.3.3).
if dx == 0.0 && dy == 0.0 && dz == 0.0 {
    return (); // rd = 0: a ray needs a direction
}
if minx > maxx || miny > maxy || minz > maxz {
    return (); // not a box
}
let inf = 1.0 / 0.0;

// 1: interval ⇐ [0, ∞)
let lo = 0.0;
let hi = inf;

// x slab
let tx1 = -inf;
let tx2 = inf;
if dx == 0.0 {
    if ox < minx || ox > maxx {
        return (); // parallel to the x slab and outside it
    }
} else {
    tx1 = (minx - ox) / dx;
    tx2 = (maxx - ox) / dx;
    if dx < 0.0 {
        let swap = tx1;
        tx1 = tx2;
        tx2 = swap;
    }
}
lo = max(lo, tx1);
hi = min(hi, tx2);
if lo > hi {
    return ();
}

// y slab
let ty1 = -inf;
let ty2 = inf;
if dy == 0.0 {
    if oy < miny || oy > maxy {
        return ();
    }
} else {
    ty1 = (miny - oy) / dy;
    ty2 = (maxy - oy) / dy;
}
lo = max(lo, ty1);
hi = min(hi, ty2);
if lo > hi {
    return ();
}

// z slab
let tz1 = -inf;
let tz2 = inf;
if dz == 0.0 {
    if oz < minz || oz > maxz {
        return ();
    }
} else {
    tz1 = (minz - oz) / dz;
    tz2 = (maxz - oz) / dz;
}
lo = max(lo, tz1);
hi = min(hi, tz2);
if lo > hi {
    return ();
}

// 7: return t = the interval's start
let t = lo;
t
