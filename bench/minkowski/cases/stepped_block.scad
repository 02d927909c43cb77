// A non-convex block (a cube with a corner and a slot cut away), rounded by a sphere.
minkowski() {
  difference() {
    cube([30, 20, 10]);
    translate([15, 10, 5]) cube([20, 20, 10]);
    translate([5, -1, 5]) cube([4, 30, 10]);
  }
  sphere(1.5, $fn = 24);
}
