// A castle: modules with parameters and default values, for loops over ranges and vectors,
// if/else, and children() to put a roof on whatever a tower module is given.
//   coons render examples/castle.scad -o castle.png --ssaa 2
//   coons export examples/castle.scad -o castle.stl
//   coons dump examples/castle.scad

side = 40;     // distance between tower centres
wall_h = 10;   // height of the walls
thick = 3;     // thickness of the walls
$fn = 24;

camera(eye = [75, -95, 70], center = [side / 2, side / 2, 5], fov = 35);
light(position = [-40, -80, 100], intensity = 0.9);
light(position = [100, 20, 30], color = "lightblue", intensity = 0.35, shadows = false);
background("#dfe8f0");

// A wall from the origin along +x, `length` long, with merlons on top.
module wall(length, merlons = 8) {
  cube([length, thick, wall_h]);
  step = length / merlons;
  for (i = [0 : merlons - 1])
    translate([(i + 0.25) * step, 0, wall_h - 0.5]) cube([step / 2, thick, 2.5]);
}

// A round tower; its children (a roof) sit on top.
module tower(r = 5, h = 16) {
  cylinder(r = r, h = h);
  translate([0, 0, h - 0.01]) children();
}

module cone_roof(r) cylinder(r1 = r + 1, r2 = 0, h = 2 * r);

color("tan") difference() {
  union() {
    for (k = [0 : 3])
      translate([k == 1 || k == 2 ? side : 0, k >= 2 ? side : 0, 0])
        rotate([0, 0, 90 * k]) translate([0, -thick / 2, 0]) wall(side);
    for (x = [0, side], y = [0, side])
      translate([x, y, 0])
        if (x == y) tower(h = 18) cone_roof(5);  // the two taller towers
        else tower() cone_roof(5);
  }
  // The gate: an arch through the front wall.
  translate([side / 2, 0, 0]) {
    cube([8, 3 * thick, 9], center = true);
    translate([0, 0, 5]) rotate([90, 0, 0]) cylinder(r = 4, h = 3 * thick, center = true);
  }
}
color("darkolivegreen") translate([-15, -15, -1]) cube([side + 30, side + 30, 1]);
