// Coons demo: the classic CSG example, written in OpenSCAD's flat .csg subset.
// A cube intersected with a sphere, drilled along all three axes, on a plate.
//   coons render examples/demo.scad -o out/demo.png
//   coons export examples/demo.scad -o out/demo.obj
color([0.85, 0.33, 0.18]) difference() {
  intersection() {
    cube(size = 20, center = true);
    sphere(r = 13.5, $fn = 64);
  }
  cylinder(h = 30, r = 6, center = true, $fn = 48);
  rotate([90, 0, 0]) cylinder(h = 30, r = 6, center = true, $fn = 48);
  rotate([0, 90, 0]) cylinder(h = 30, r = 6, center = true, $fn = 48);
}
color("steelblue") translate([0, 0, -12]) cube([36, 36, 2], center = true);
