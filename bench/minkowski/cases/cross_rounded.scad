// Three crossing bars (non-convex), rounded by a cylinder and a sphere (both convex).
minkowski() {
  union() { cube([40, 6, 6], center = true); cube([6, 40, 6], center = true); cube([6, 6, 40], center = true); }
  cylinder(r = 1, h = 1, $fn = 16);
  sphere(1, $fn = 16);
}
