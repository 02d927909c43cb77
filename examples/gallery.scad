// A small gallery of primitives and booleans (flat subset plus Coons' torus extension).
//   coons render examples/gallery.scad -o docs/images/gallery.png --ssaa 3 --shadows
color("gold") torus(r1 = 6, r2 = 1.6, $fn = 48);
color("mediumseagreen") translate([0, 0, 3]) difference() {
  sphere(r = 3.2, $fn = 48);
  cube([4, 4, 8], center = true);
}
color("tomato") translate([11, 0, 0]) intersection() {
  cube(5, center = true);
  rotate([30, 20, 10]) cylinder(h = 8, r = 3, center = true, $fn = 6);
}
color("slateblue") translate([-11, 0, -2.5]) cylinder(h = 6, r1 = 3, r2 = 0, $fn = 32);
color("lightgrey") translate([0, 0, -3]) cube([34, 16, 1], center = true);
