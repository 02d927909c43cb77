// A rounded box with a rounded pocket: minkowski() of a box and a sphere rounds every edge
// and corner by the sphere's radius; hull() of four spheres and four cylinders makes the
// pocket's soft-bottomed shape.
//   coons render examples/rounded_box.scad -o rounded_box.png --ssaa 2
//   coons export examples/rounded_box.scad -o rounded_box.stl

size = [40, 28, 16];  // outer size
radius = 3;           // edge rounding
wall = 2.5;
$fn = 24;

camera(eye = [70, -80, 70], center = [0, 0, 6], fov = 35);

module rounded_box(s, r) {
  // The box shrunk by r on every side, grown back by the sphere.
  minkowski() {
    translate([-s.x / 2 + r, -s.y / 2 + r, r]) cube([s.x - 2 * r, s.y - 2 * r, s.z - 2 * r]);
    sphere(r);
  }
}

module pocket(s, r) {
  hull() for (x = [-1, 1], y = [-1, 1]) {
    translate([x * (s.x / 2 - r), y * (s.y / 2 - r), r]) sphere(r);
    translate([x * (s.x / 2 - r), y * (s.y / 2 - r), r]) cylinder(r = r, h = s.z);
  }
}

color("SteelBlue") difference() {
  rounded_box(size, radius);
  translate([0, 0, wall]) pocket([size.x - 2 * wall, size.y - 2 * wall, size.z], radius - 0.5);
}
