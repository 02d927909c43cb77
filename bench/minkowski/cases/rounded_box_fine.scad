// A rounded box with a fine sphere: both operands convex.
minkowski() { cube([40, 30, 10], center = true); sphere(3, $fn = 64); }
